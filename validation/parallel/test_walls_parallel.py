"""The particle-wall law (cohesiveHardSphereWallLaw) in the cloud,
decomposed against serial: the rough walls' tilts drawn alike, deposits on
the processor boundary in two and in four ranks. Serial:
cloud/test_walls_cloud.py.
"""
import copy
import os

import numpy as np

from cohesivehs import materials, readers
from cohesivehs.cases import gas as hdg

from support.cloud import D, set_entry, spheres_of
from support.walls import (R1, assert_deposit_run, collisions_dat, deposit_gas, restore0,
                           turntable_case, walls_with)
from test_decomposition import assert_books
from test_parallel import assert_same_state, final_state


# ------------------------------------------------------------- rough walls

def rough_wall_gas(directory, steps, dt, first=None):
    """Six spheres of 10 um on both sides of x = L/2 (where simple (2 1 1)
    cuts the box), moving at 3 to 6 cm/s towards the walls at y = 0 and
    y = L (cyclic in x) at assorted angles, apart: rough (5 deg), adhesive,
    frictional walls; about the critical speed, so that some bounce and
    some are captured. They never meet: two held by a wall would make an
    agglomerate whose centre of mass is less than its radius from it.
    first: another (x, y, Ux, Uy) of the first sphere."""
    spheres = [(-150e-6, 30e-6, 0.03, -0.04), (-60e-6, 20e-6, 0.02, -0.05),
               (80e-6, 25e-6, 0.01, -0.06), (160e-6, 40e-6, 0.03, -0.03),
               (-100e-6, -30e-6, 0.02, 0.05), (120e-6, -25e-6, -0.01, 0.04)]
    if first is not None:
        spheres[0] = first
    coeffs = copy.deepcopy(materials.PAPER_COEFFS)
    coeffs["walls"] = walls_with(roughness=5, seed="3")
    gas = hdg.make_case(str(directory), n=len(spheres), phi=0.002, u_scale=0.01, seed=1,
                        coeffs=coeffs, delta_t=dt, end_time=steps * dt, write_interval=1,
                        walls=True, cells=10)
    set_entry(os.path.join(gas["directory"], "constant", "kinematicCloudProperties"),
              "patchInteractionModel", "cohesiveHardSphere")
    L, z = gas["L"], gas["positions"][0, 2]
    s = np.asarray(spheres, float)
    x = np.column_stack([s[:, 0] + 0.5 * L, s[:, 1] % L, np.full(len(s), z)])
    U = np.column_stack([s[:, 2], s[:, 3], np.zeros(len(s))])
    hdg.write_cloud(gas["directory"], x, U, D, gas["density"])
    return gas


def ends_by_key(gas):
    """(origProc, origId) -> (x, y, Ux, Uy) of the parcels at the last write."""
    c = readers.read_cloud(gas["directory"], readers.cloud_times(gas["directory"])[-1])
    return {(int(p), int(i)): (*x[:2], *U[:2])
            for p, i, x, U in zip(c["origProc"], c["origId"], c["positions"], c["U"])}


def test_cloud_rough_wall_tilts_follow_from_the_particle_alone(tmp_path):
    """A collision's tilts follow from the particle's key and its own
    collisions alone (normalDeviates), not from one stream drawn in the
    event order: when the first sphere no longer reaches a wall, the five
    others end exactly where they did, serial and on two ranks; in the
    stream of the event order its draws were gone and every later tilt
    moved."""
    steps, dt = 6, 0.5e-3
    given = rough_wall_gas(tmp_path / "given", steps, dt)
    hdg.run_case(given["directory"])
    want = ends_by_key(given)
    assert collisions_dat(given["directory"])["wallCollisions"] >= 6
    for ranks in (1, 2):
        away = rough_wall_gas(tmp_path / ("away%d" % ranks), steps, dt,
                              first=(-150e-6, 30e-6, 0.0, 0.001))
        hdg.run_case(away["directory"], ranks=ranks, n=(ranks, 1, 1))
        got = ends_by_key(away)
        first = min(want)
        assert got[first] != want[first]
        assert {k: v for k, v in got.items() if k != first} == \
            {k: v for k, v in want.items() if k != first}


def test_cloud_rough_walls_restart_as_unbroken(tmp_path):
    """The tilts need nothing kept over a restart: a collision's stream is
    keyed by the step's index, which the restart continues. Six steps
    unbroken against one and five more from the write at the first
    (startFrom latestTime; the walls are met from the second step on),
    serial and on two ranks: the same ends and the same cumulative wall
    collisions and captures."""
    steps, dt = 6, 0.5e-3
    whole = rough_wall_gas(tmp_path / "whole", steps, dt)
    hdg.run_case(whole["directory"])
    want = collisions_dat(whole["directory"])
    for ranks in (1, 2):
        broken = rough_wall_gas(tmp_path / ("broken%d" % ranks), steps, dt)
        control = os.path.join(broken["directory"], "system", "controlDict")
        set_entry(control, "endTime", repr(dt))
        hdg.run_case(broken["directory"], ranks=ranks, n=(ranks, 1, 1))
        set_entry(control, "endTime", repr(steps * dt))
        set_entry(control, "startFrom", "latestTime")
        hdg.run_case(broken["directory"], ranks=ranks, n=(ranks, 1, 1))
        assert_same_state(final_state(whole), final_state(broken), whole["L"])
        got = collisions_dat(broken["directory"])
        assert [got[k] for k in ("wallCollisions", "wallCaptures")] == \
            [want[k] for k in ("wallCollisions", "wallCaptures")]


def test_cloud_rough_walls_decomposed_as_serial(tmp_path):
    """The rough walls draw the same tilts decomposed as in serial (the
    master draws them in the serial event order): the final spheres equal
    to 1e-9 (test_parallel's assert_same_state), the wall collisions and
    captures counted alike, none through a wall; and the walls are rough
    (the same case smooth ends elsewhere)."""
    steps, dt = 6, 0.5e-3
    serial = rough_wall_gas(tmp_path / "serial", steps, dt)
    hdg.run_case(serial["directory"])
    decomposed = rough_wall_gas(tmp_path / "decomposed", steps, dt)
    hdg.run_case(decomposed["directory"], ranks=2, n=(2, 1, 1))
    ends = []
    for gas in (serial, decomposed):
        assert_books(gas, steps=steps)
        ends.append(collisions_dat(gas["directory"]))
    assert ends[0]["wallCollisions"] >= 6 and ends[0]["wallCaptures"] >= 1
    assert ends[0] == ends[1]
    a = final_state(serial)
    assert_same_state(a, final_state(decomposed), serial["L"])
    smooth = rough_wall_gas(tmp_path / "smooth", steps, dt)
    set_entry(os.path.join(smooth["directory"], "constant", "kinematicCloudProperties"),
              "roughness", "0")
    hdg.run_case(smooth["directory"])
    assert np.abs(final_state(smooth)[:, 3:5] - a[:, 3:5]).max() > 1e-4


# ---------------------------------------------------------------- deposits

def test_cloud_deposits_grow_and_never_move(tmp_path):
    """A deposits on the wall where it touched; B bounces off the deposit
    as off an immovable sphere; C deposits onto it; the list and the
    counters per patch; serial, and decomposed with A's deposit on the
    processor boundary, in two and in four (two of them empty), alike."""
    steps, dt = 14, 0.5e-3
    serial = deposit_gas(tmp_path / "serial", steps, dt)
    hdg.run_case(serial["directory"])
    assert_deposit_run(serial, steps * dt)
    a = readers.read_deposits(serial["directory"])
    for ranks, n in ((2, (2, 1, 1)), (4, (2, 2, 1))):
        decomposed = deposit_gas(tmp_path / ("decomposed%d" % ranks), steps, dt)
        hdg.run_case(decomposed["directory"], ranks=ranks, n=n)
        assert_deposit_run(decomposed, steps * dt)
        b = readers.read_deposits(decomposed["directory"])
        assert list(a["patch"]) == list(b["patch"])
        for key in ("time", "x", "d"):
            np.testing.assert_allclose(b[key], a[key], rtol=1e-12)


# ------------------------------------------------------ walls that slide

def couette_gas(directory, steps, dt, V):
    """The rough-wall gas's spheres between smooth-law walls that slide, the
    bottom at +V along x and the top at -V (a Couette cell): every sphere
    meets a wall in the frame of its surface."""
    gas = rough_wall_gas(directory, steps, dt)
    set_entry(os.path.join(gas["directory"], "constant", "kinematicCloudProperties"),
              "roughness", "0")
    path = os.path.join(gas["directory"], "0", "U")
    with open(path) as fh:
        text = fh.read()
    for name, v in (("bottom", V), ("top", -V)):
        text = text.replace("%s\n    {\n        type            noSlip;" % name,
                            "%s\n    {\n        type            fixedValue;\n"
                            "        value           uniform (%r 0 0);" % (name, v))
    with open(path, "w") as fh:
        fh.write(text)
    return gas


def test_cloud_sliding_walls_decomposed_as_serial(tmp_path):
    """The walls' velocities are the patches' over all processors: split
    across y (1 2 1), the master holds no face of the top wall, and the
    spheres end as in serial to 1e-9, with the same wall collisions and
    captures; walls at rest end elsewhere."""
    steps, dt = 6, 0.5e-3
    ends, states = [], []
    for ranks in (1, 2):
        gas = couette_gas(tmp_path / ("r%d" % ranks), steps, dt, 0.04)
        hdg.run_case(gas["directory"], ranks=ranks, n=(1, ranks, 1))
        assert_books(gas, steps=steps)
        ends.append(collisions_dat(gas["directory"]))
        states.append(final_state(gas))
    assert ends[0]["wallCollisions"] >= 6 and ends[0] == ends[1]
    assert_same_state(states[0], states[1], gas["L"])
    still = couette_gas(tmp_path / "still", steps, dt, 0.0)
    hdg.run_case(still["directory"])
    assert np.abs(final_state(still)[:, 3:5] - states[0][:, 3:5]).max() > 1e-3


def test_cloud_walls_the_flow_crosses_are_at_rest(tmp_path):
    """Walls whose U is the fluid's, not a wall's motion: the bottom under
    zeroGradient of a flow at 5 cm/s along it, the top under a fixed flow
    through it (0.2 m/s along its normal). Both are at rest: the spheres
    end exactly as between walls under noSlip, on 2 ranks."""
    steps, dt = 6, 0.5e-3
    ends = []
    for name in ("crossed", "still"):
        gas = couette_gas(tmp_path / name, steps, dt, 0.0)
        if name == "crossed":
            path = os.path.join(gas["directory"], "0", "U")
            with open(path) as fh:
                text = fh.read()
            text = text.replace("internalField   uniform (0 0 0);",
                                "internalField   uniform (0.05 0 0);")
            text = text.replace("bottom\n    {\n        type            fixedValue;\n"
                                "        value           uniform (0.0 0 0);",
                                "bottom\n    {\n        type            zeroGradient;")
            text = text.replace("value           uniform (-0.0 0 0);",
                                "value           uniform (0 0.2 0);")
            assert text.count("zeroGradient") == 1 and "(0 0.2 0)" in text
            with open(path, "w") as fh:
                fh.write(text)
        hdg.run_case(gas["directory"], ranks=2, n=(1, 2, 1))
        ends.append((collisions_dat(gas["directory"]), final_state(gas)))
    assert ends[0][0] == ends[1][0] and ends[0][0]["wallCollisions"] >= 6
    np.testing.assert_array_equal(ends[0][1], ends[1][1])


def test_cloud_turntable_decomposed_as_serial(tmp_path):
    """The spinning box's strike (cloud/test_walls_cloud.py) on 2 ranks,
    its floor's faces split between them (2 1 1): the walls' rigid motion
    fitted over both processors' faces, the particle leaves as serially,
    to 1e-12 of the speeds."""
    un = 0.3
    x0 = (2.93e-4, 26 * R1, 4.61e-4)
    ends = []
    for ranks in (1, 2):
        case = turntable_case(str(tmp_path / ("np%d" % ranks)), x0, (0.0, -un), R1 / un,
                              1.5e-3, 400.0)
        restore0(case)
        hdg.run_case(case, ranks=ranks, n=(2, 1, 1))
        assert collisions_dat(case)["wallCollisions"] == 1
        ends.append(spheres_of(readers.read_cloud(case, "0.0015")))
    # U, omega and the position, each to 1e-12 of its scale
    for serial, decomposed, scale in zip(*ends, (0.5, 0.5 / R1, 1e-3)):
        np.testing.assert_allclose(decomposed, serial, rtol=0, atol=1e-12 * scale)
