"""The scene report's verdicts as the run goes, decomposed: the counts they
are judged on are the step's over all processors, so every rank says the
same verdict at the same step as serial, and onInvalidScene stop stops
every rank there (validation/cloud/test_scene.py)."""
import copy
import re

import pytest

from cohesivehs import materials
from cohesivehs.cases import gas as hdg

from support.cloud import counters
from support.scenes import log_of, packed_bed, read_scene


def test_collapse_verdict_on_two_ranks(tmp_path):
    """The packed bed split between the floor's processor and the lid's.
    Its collapse starts at the step it starts serially. Events at one time
    go by key, so the split orders no tie otherwise (measured: the same
    collisions as serial to the thirteenth step, 14 of 63 150 apart at the
    fourteenth, where the spheres differ in round-off); the block
    of the contact-time verdict may differ by a step. onInvalidScene stop
    stops both ranks at the first verdict of the same decomposition's warn
    run."""
    steps = {}
    for ranks in (1, 2):
        g = packed_bed(tmp_path / ("warn%d" % ranks))
        hdg.run_case(g["directory"], ranks=ranks, n=(1, ranks, 1))
        m = read_scene(g["directory"])[1]
        steps[ranks] = (int(m["collapseStep"]), int(m["contactVerdictStep"]))
    assert steps[1][0] > 0 and steps[2][0] == steps[1][0]
    assert steps[2][1] > 0 and abs(steps[2][1] - steps[1][1]) <= 1
    first = min(steps[2])
    g = packed_bed(tmp_path / "stop2", action="stop")
    with pytest.raises(RuntimeError):
        hdg.run_case(g["directory"], ranks=2, n=(1, 2, 1))
    text = " ".join(log_of(g["directory"]).split())
    assert re.search(r"At step %d of this run .*onInvalidScene stop: the run stops here" % first,
                     text), text[-3000:]
    assert read_scene(g["directory"])[1]["steps"] == first


def test_share_below_the_critical_speed_is_summed_over_ranks(tmp_path):
    """By Eq. 20 alone every collision below the critical speed
    agglomerates, on any split: the report's count, summed over the ranks,
    is the counters' agglomerations (validation/cloud/test_scene.py)."""
    coeffs = copy.deepcopy(materials.PAPER_COEFFS)
    coeffs["tangentialCriterion"] = "none"
    g = hdg.make_case(str(tmp_path / "gas"), n=400, phi=0.2, seed=2, coeffs=coeffs,
                      end_time=40 * 0.02 * 10e-6 / 0.05)
    hdg.run_case(g["directory"], ranks=2, n=(2, 1, 1))
    measured = read_scene(g["directory"])[1]
    assert measured["collisionsBelowCriticalSpeed"] == measured["agglomerations"] \
        == counters(g["directory"])[-1, 3] > 0
