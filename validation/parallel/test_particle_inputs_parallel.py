"""Overlaps where particles start, decomposed: a pair split by a processor
boundary is found where the events run, stopped with the same listing, and
moved apart exactly as in serial (validation/cloud/test_particle_inputs.py)."""
import os

import numpy as np
import pytest

from cohesivehs import readers

from support.inputs import D, box, fatal, overlapping_pair, run


def test_overlap_across_processors_is_an_error(tmp_path):
    gas = box(tmp_path / "case", mode="error")
    x = overlapping_pair(gas, 0.5, U1=(0.01, 0, 0), U2=(-0.01, 0, 0))
    assert x[0, 0] < gas["L"] / 2 < x[1, 0]          # one on each processor
    ok, log = run(gas, ranks=2)
    assert not ok
    text = fatal(log)
    assert "1 pairs of particles overlap where they start" in text, text
    assert "(origProc origId) (0 0) at" in text and "and (0 1) at" in text, text


def test_overlap_resolve_across_processors_is_serial(tmp_path):
    positions = {}
    for ranks in (1, 2):
        gas = box(tmp_path / ("r%d" % ranks), mode="resolve")
        overlapping_pair(gas, 0.3, U1=(-0.002, 0, 0))     # separating: no collision
        ok, log = run(gas, ranks=ranks)
        assert ok, log[-3000:]
        assert "2 particles moved apart" in log
        cloud = readers.read_cloud(gas["directory"], 2 * gas["deltaT"])
        assert sorted(cloud["origId"]) == list(range(len(cloud["origId"])))
        positions[ranks] = cloud["positions"][np.argsort(cloud["origId"])]
    # The same events from the same spheres: serial to 1e-9 of a diameter
    assert np.allclose(positions[2], positions[1], rtol=0, atol=1e-9 * D)
