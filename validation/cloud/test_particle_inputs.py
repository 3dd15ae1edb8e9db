"""Particles the cloud is given: a bad one stops the run at its first step
with an error naming it (origProc, origId, position) and the fix; pairs that
overlap where they start are, by initialOverlaps, an error, counted and
collided as they are (warn, the default), or moved apart along their centre
line with their centre of mass kept (resolve); coincident centres are an
error in every mode.

Each case is a small 2-D box of the hard-disk gas (cohesivehs.cases.gas)
whose cloud, read at t = 0, is rewritten particle by particle."""
import glob
import os
import re

import numpy as np
import pytest

from cohesivehs import readers
from cohesivehs.foamfile import set_entries

from support.inputs import D, N, RHO, box, fatal, overlapping_pair, rewrite, run


@pytest.mark.parametrize("field, value, words", [
    ("d", -1e-5, r"has diameter d = -1(\.0*1)?e-05 m\. Every particle needs a positive, "
                 r"finite diameter"),
    ("d", 0.0, r"has diameter d = 0 m"),
    ("rho", 0.0, r"has density rho = 0 kg/m3\. Every particle needs a positive, finite density"),
    ("rho", -2200.0, r"has density rho = -2200 kg/m3"),
])
def test_bad_size_or_density_is_named(tmp_path, field, value, words):
    gas = box(tmp_path / "case")
    values = {"d": np.full(N, D), "rho": np.full(N, RHO)}
    values[field][3] = value
    rewrite(gas, d=values["d"], rho=values["rho"])
    ok, log = run(gas)
    assert not ok
    text = fatal(log)
    assert "the particle (origProc 0, origId 3) at" in text, text
    assert re.search(words, text), text
    # Stopped before any event: no step's counters in the log
    assert "cumulative" not in log


def test_non_finite_spin_is_named(tmp_path):
    gas = box(tmp_path / "case")
    am = np.zeros((N, 3))
    am[2, 2] = 1e200              # OpenFOAM reads no inf: a spin whose square overflows
    rewrite(gas, angular_momentum=am)
    ok, log = run(gas)
    assert not ok
    text = fatal(log)
    assert "the particle (origProc 0, origId 2) at" in text, text
    assert "kg m2), not all finite" in text and "check the injection's values" in text, text


def test_overlap_error_lists_the_pairs_and_stops(tmp_path):
    gas = box(tmp_path / "case", mode="error")
    overlapping_pair(gas, 0.5, U1=(0.01, 0, 0), U2=(-0.01, 0, 0))
    ok, log = run(gas)
    assert not ok
    text = fatal(log)
    assert "1 pairs of particles overlap where they start" in text, text
    assert "(origProc origId) (0 0) at" in text and "and (0 1) at" in text, text
    m = re.search(r"overlap (\S+) m, (\S+) of the smaller diameter", text)
    assert m and float(m.group(1)) == pytest.approx(0.5 * D, rel=1e-9), text
    assert float(m.group(2)) == pytest.approx(0.5, rel=1e-9), text
    assert "initialOverlaps warn" in text and "initialOverlaps resolve" in text, text


@pytest.mark.parametrize("mode", [None, "warn"])
def test_overlap_warn_collides_as_before(tmp_path, mode):
    gas = box(tmp_path / "case", mode=mode)
    overlapping_pair(gas, 0.5, U1=(0.01, 0, 0), U2=(-0.01, 0, 0))
    ok, log = run(gas)
    assert ok, log[-3000:]
    assert re.search(r"1 pairs of particles overlap where they start \(initialOverlaps warn", log)
    # The law as without the check: the approaching pair agglomerates at once
    assert "1 pairs collided while overlapping" in log
    c = readers.read_collisions(gas["directory"])
    assert c["agglomerations"][-1] == 1 and c["parcels"][-1] == N - 1
    [path] = glob.glob(os.path.join(gas["directory"], "postProcessing", "kinematicCloud",
                                    "cohesiveHardSphere", "*", "scene"))
    with open(path) as fh:
        scene = fh.read()
    assert re.search(r"initialOverlaps\s+1;", scene), scene


@pytest.mark.parametrize("mode", ["error", "warn", "resolve"])
def test_coincident_centres_are_an_error_in_every_mode(tmp_path, mode):
    gas = box(tmp_path / "case", mode=mode)
    overlapping_pair(gas, 1.0)
    ok, log = run(gas)
    assert not ok
    text = fatal(log)
    assert "two particles start at one point" in text and "(0 0) at" in text, text


def test_overlap_resolve_separates_along_the_centre_line(tmp_path):
    gas = box(tmp_path / "case", mode="resolve")
    x0 = overlapping_pair(gas, 0.3)
    ok, log = run(gas)
    assert ok, log[-3000:]
    assert "1 pairs of particles overlapped where they start (initialOverlaps resolve):" \
        " 2 particles moved apart" in log
    cloud = readers.read_cloud(gas["directory"], gas["deltaT"])
    order = np.argsort(cloud["origId"])
    x = cloud["positions"][order]
    # At rest and equal: each moved half the overlap along x, the centre of
    # mass where it was, at contact (to 1e-9 of a diameter, the separation's
    # margin); the others untouched; nothing collided
    tol = 1e-9 * D
    assert np.linalg.norm(x[1] - x[0]) == pytest.approx(D, abs=2 * tol)
    assert np.allclose(0.5 * (x[0] + x[1]), 0.5 * (x0[0] + x0[1]), rtol=0, atol=tol)
    assert np.allclose((x[1] - x[0])[1:], 0, atol=tol)
    assert np.allclose(x[2:], x0[2:], rtol=0, atol=tol)
    c = readers.read_collisions(gas["directory"])
    assert c["collisions"][-1] == 0 and c["parcels"][-1] == N


def test_bad_initial_overlaps_word_is_named(tmp_path):
    gas = box(tmp_path / "case", mode="ignore")
    ok, log = run(gas)
    assert not ok
    text = fatal(log)
    assert "Bad value of keyword 'initialOverlaps'" in text and "ignore" in text, text


@pytest.mark.parametrize("key, value, allowed", [
    ("youngsModulus", 1e200, "[1000, 1e+13]"), ("poissonsRatio", 1.0, "(-1, 0.5)")])
def test_material_the_scene_report_reads_is_checked(tmp_path, key, value, allowed):
    """The cloud's constantProperties that only the scene report reads (its
    Hertz contact time), with a pair law that has its own E: checked as the
    laws check them, not overflowing E*^2 or dividing by 1 - nu^2 = 0."""
    gas = box(tmp_path / "case")
    props = os.path.join(gas["directory"], "constant", "kinematicCloudProperties")
    set_entries(props, {key: repr(value)}, indented=True)
    ok, log = run(gas)
    assert not ok
    text = fatal(log)
    assert "Bad value of keyword '%s'" % key in text and "constantProperties" in text, text
    assert "outside the allowed range " + allowed in text, text
