"""collisionModel cohesiveHardSphere's gathered positions (tetPositions)
against OpenFOAM's, bit for bit, serial and on four ranks (from
test_cloud.py; the function runs both, so it is in the parallel tier).
"""
import copy
import os

import pytest

from cohesivehs import materials, readers
from cohesivehs.benchmark import core as bm
from cohesivehs.cases import gas as hdg


@pytest.mark.parametrize("dims,ranks", [(2, 1), (3, 1), (3, 4)])
def test_gathered_positions_are_openfoams_to_the_bit(tmp_path, dims, ranks):
    """The model reads the parcels' positions from its own per-face table of
    the tet decomposition (tetPositions), not particle::position(): with the
    debug switch at 2 every gathered position is compared with OpenFOAM's,
    bit for bit, and a difference stops the run. A dense gas between walls,
    moving about a diameter a step, so that the parcels sit in every kind of
    tet of the cells they cross (owner and neighbour sides of the faces),
    serial and in four ranks (2 2 1), whose parcels cross the processor
    patches."""
    gas = hdg.make_case(str(tmp_path / "gas"), n=300 if dims == 2 else 200, phi=0.2,
                        u_scale=0.5, seed=4, delta_t=2e-5, end_time=2e-4,
                        write_interval=10, walls=True, dims=dims,
                        coeffs=copy.deepcopy(materials.PAPER_COEFFS))
    control = os.path.join(gas["directory"], "system", "controlDict")
    with open(control, "a") as fh:
        fh.write("\nDebugSwitches { cohesiveHardSphere 2; }\n" + bm.PROFILING)
    hdg.run_case(gas["directory"], ranks=ranks, n=(2, 2, 1) if ranks > 1 else None)
    log = open(os.path.join(gas["directory"], "log.icoUncoupledKinematicParcelFoam")).read()
    assert "tetPositions gives" not in log
    # the check ran, in every step: the switch's line, and OpenFOAM's
    # profiling of the phases (the master's; the serial run has no scatter)
    assert "cohesiveHardSphere: debug 2: every gathered position" in log
    last = readers.cloud_times(gas["directory"])[-1]
    root = os.path.join(gas["directory"], "processor0" if ranks > 1 else "")
    profile = readers.read_profile(os.path.join(root, last, "uniform", "profiling"))
    phases = ("gather", "refer", "events") + (("scatter",) if ranks > 1 else ()) + (
        "apply", "counters")
    assert {ph: calls for ph, (calls, _) in profile.items()} == {ph: 10 for ph in phases}
    assert readers.read_collisions(gas["directory"])["collisions"][-1] > 50
