"""The books of the cloud's tracking between steps (TrackingBooks): the
parcels at a step's start are the last step's, less those escaped through
a patch (patchInteractionModel cohesiveHardSphere counts them), plus those
injected since. On the Fig. 4 box (support.walls.wall_case): a particle
that leaves through an outlet and one injected later keep them; one that a
cloud function object removes (particleCollector, removeCollected) stops
the run at the next step, named, unless trackingBooks is off.
"""
import re

import pytest

from cohesivehs import readers

from support.walls import R1, books_case, collector, outlet, run_allrun


def run(case):
    """The case run by its Allrun: its exit status and the solver's log,
    its whitespace collapsed."""
    code, log = run_allrun(case)
    return code, " ".join(log.split())


def test_cloud_escapes_and_later_injections_keep_the_tracking_books(tmp_path):
    """Particle 1 leaves through the outlet at 2.7 ms, particle 2 comes in
    at 1 ms: the run ends with particle 2 alone, the books held at every
    step (the tracking's default, on)."""
    case = books_case(tmp_path, "outlet")
    outlet(case)
    code, log = run(case)
    assert code == 0, log[-3000:]
    parcels = [int(n) for n in re.findall(r"Current number of parcels = (\d+)", log)]
    assert 2 in parcels and parcels[-1] == 1
    cloud = readers.read_cloud(case, "0.004")
    assert len(cloud["positions"]) == 1 and abs(cloud["positions"][0, 0] - 8e-4) < R1


def test_cloud_particle_a_function_object_removes_stops_the_run_named(tmp_path):
    """The collector takes particle 1 as it crosses x = 0.65 mm (at 1.5 ms):
    the next step stops, naming it (0 0) and the way out."""
    case = books_case(tmp_path, "removed")
    collector(case)
    code, log = run(case)
    assert code != 0
    assert re.search(r"FOAM FATAL ERROR.*the books of the cloud's tracking before step \d+ "
                     r"\(time \S+\) do not hold: 2 parcels after the last step's collisions, 0 "
                     r"escaped through patches since, 0 injected, 1 parcels now \(expected 2\)\. "
                     r"Particles \(origProc origId\) missing, with the processor that held them: "
                     r"\(0 0\) on 0 They left the cloud in its tracking other than through a "
                     r"patch.*set trackingBooks off in cohesiveHardSphereCoeffs", log), log[-3000:]


@pytest.mark.parametrize("value", ["off", "maybe"])
def test_cloud_tracking_books_off_lets_the_collector_remove(tmp_path, value):
    """trackingBooks off: the collector removes particle 1 and the run goes
    on to its end; a value that is not a switch is named."""
    case = books_case(tmp_path, value, books=value)
    collector(case)
    code, log = run(case)
    if value == "off":
        assert code == 0, log[-3000:]
        assert len(readers.read_cloud(case, "0.004")["positions"]) == 1
    else:
        assert code != 0 and "trackingBooks" in log and "maybe" in log, log[-3000:]
