"""The particle-wall law (cohesiveHardSphereWallLaw) in the cloud, serial: a
single particle on a wall giving the same rebound, spin, position and
capture from 0.1 to 10 radii per step, the patch interactions refused,
deposits over a restart and in a corner, a wall met after a deflection. The
law through the calculator: unit/test_walls_law.py; decomposed:
parallel/test_walls_parallel.py.

Tolerances: the cloud runs against each other to 1e-9 of the speeds and of
the box size.
"""
import copy
import math
import os
import re
import subprocess

import numpy as np
import pytest

from cohesivehs import calculator as cc
from cohesivehs import foamfile, materials, readers
from cohesivehs.cases import gas as hdg

from support.cloud import D, set_entry, spheres_of
from support.walls import (DOWN, JNC, R1, WALLS, assert_deposit_run, collisions_dat,
                           deposit_gas, pair_coeffs, sliding_walls, spinning_wall_velocity,
                           run_allrun, turntable_case, wall_case, walls_with)


# ------------------------------------------------------------------- cloud

def wall_hit_at_step(tmp_path, k, U, un, end, boundary=None):
    """Particle 1 moving at U, touching the wall after 25 radii of normal
    travel, at k radii of normal travel per step (the walls patch given
    the carrier velocity ``boundary``): its U, omega, position, wall
    collisions and captures at the end."""
    y0 = 26 * R1                    # 25 radii above its contact
    case = wall_case(str(tmp_path / ("k%g" % k)), U, y0, k * R1 / un, end)
    if boundary:
        sliding_walls(case, boundary)
    run_case(case)
    Us, omegas, xs = spheres_of(readers.read_cloud(case, "%g" % end))
    dat = collisions_dat(case)
    return Us[0], omegas[0], xs[0], dat["wallCollisions"], dat["wallCaptures"]


def assert_same_ends(ends, speed):
    """The ends at every step alike, to 1e-9 of the speed and of 1 mm."""
    for Uk, wk, xk, nk, ck in ends[1:]:
        np.testing.assert_allclose(Uk, ends[0][0], rtol=0, atol=1e-9 * speed)
        np.testing.assert_allclose(wk, ends[0][1], rtol=0, atol=1e-9 * speed / R1)
        np.testing.assert_allclose(xk, ends[0][2], rtol=0, atol=1e-9 * 1e-3)
        assert (nk, ck) == ends[0][3:]


def run_case(directory):
    code, log = run_allrun(directory)
    assert code == 0, log[-3000:]
    return log


# Bounce (0.3 m/s, far above the critical speed, with slip) and capture
# (1 cm/s, below 4.0 cm/s) of particle 1, touching 25 radii of normal
# travel after its injection
SCENES = {"bounce": ((0.1, -0.3), 0.3, 2e-3), "capture": ((0.01, -0.01), 0.01, 3e-2)}


@pytest.mark.parametrize("scene", sorted(SCENES))
def test_cloud_wall_hit_is_independent_of_the_step(tmp_path, scene):
    """From 0.1 to 10 radii per step (normal displacement), the cloud
    meets the wall at the true contact time with the same law: the same
    velocity, spin, position and capture at the end, to 1e-9, and the
    velocity and spin the calculator gives (the model undoes v1912's
    second move of a parcel in its injection step, so the parcel has
    travelled the run's time)."""
    U, un, end = SCENES[scene]
    t_contact = 25 * R1 / un
    speed = math.hypot(*U)
    ends = [wall_hit_at_step(tmp_path, k, U, un, end) for k in (0.1, 1, 4, 10)]
    assert_same_ends(ends, speed)
    assert ends[0][3] == 1 and ends[0][4] == (scene == "capture")
    law = cc.run_walls(pair_coeffs(), [cc.wall_hit(2 * R1, DOWN, (U[0], U[1], 0))])[0]
    np.testing.assert_allclose(ends[0][0], law["U"], rtol=0, atol=1e-12 * speed)
    np.testing.assert_allclose(ends[0][1], law["omega"], rtol=0, atol=1e-12 * speed / R1)
    # Where the law left it: from the contact point along its new path
    x_contact = np.array([2e-4 + U[0] * t_contact, R1, 2.5e-5])
    np.testing.assert_allclose(ends[0][2], x_contact + law["U"] * (end - t_contact),
                               rtol=0, atol=1e-12)


def test_cloud_refuses_a_patch_interaction_of_its_own_law(tmp_path):
    case = wall_case(str(tmp_path / "std"), (0.1, -0.3), 1e-4, 1e-5, 1e-4,
                     interaction="standardWallInteraction")
    log = " ".join(run_allrun(case)[1].split())
    assert "FOAM FATAL IO ERROR" in log
    assert "patchInteractionModel = standardWallInteraction" in log
    assert "use patchInteractionModel cohesiveHardSphere" in log


def test_cloud_refuses_an_override_of_no_wall_patch(tmp_path):
    case = wall_case(str(tmp_path / "typo"), (0.1, -0.3), 1e-4, 1e-5, 1e-4,
                     walls=walls_with(patches={"wals": {"e": 0.5}}))
    log = " ".join(run_allrun(case)[1].split())
    assert "Bad entry 'wals'" in log and "the wall patches are" in log


# ---------------------------------------------------------------- deposits

def test_cloud_deposits_survive_a_restart(tmp_path):
    """Stopped at 4 ms (A deposited, C not yet) and restarted: C still
    deposits onto A's deposit, and the run ends as an unbroken one."""
    steps, dt = 14, 0.5e-3
    gas = deposit_gas(tmp_path / "restart", steps, dt)
    control = os.path.join(gas["directory"], "system", "controlDict")
    set_entry(control, "endTime", repr(8 * dt))
    hdg.run_case(gas["directory"])
    set_entry(control, "endTime", repr(steps * dt))
    set_entry(control, "startFrom", "latestTime")
    subprocess.run(["icoUncoupledKinematicParcelFoam", "-case", gas["directory"]],
                   check=True, capture_output=True)
    assert_deposit_run(gas, steps * dt)


# ------------------------------------------------- a deposit in a corner

EPS = 1e-4 * D / 2    # the corner deposits' gap to the left wall [m]
T_CA, T_CB, T_CC, T_CD = 2.6e-3, 2.9e-3, 4.2e-3, 4.6e-3


def corner_gas(directory, steps, dt):
    """Four spheres of 10 um in a closed 2-D box (walls on all four
    sides), adhesive walls with deposition on, the pair law as
    deposit_gas's. A falls at 1 cm/s into the corner of the bottom and left
    walls, EPS from the left wall, and deposits on the bottom at 2.6 ms; B
    falls onto A at 1 cm/s and deposits on it at 2.9 ms: a column of two
    deposits on one wall touching the other. C comes in at 45 degrees
    (0.1 m/s), meets the bottom wall beside A at 4.2 ms (above the wall's
    critical speed: it bounces) and is thrown back into A's deposit; D comes
    in at 6 cm/s, meets B's deposit at its upper right at 4.6 ms and is
    thrown up against the left wall, slowly (the wall captures it). All
    within steps of 0.5 ms, none at their ends."""
    coeffs = copy.deepcopy(materials.PAPER_COEFFS)
    coeffs.update(cohesion="constantImpulse", constantImpulseCoeffs={"Jnc": JNC})
    coeffs["walls"] = walls_with(deposition="on")
    gas = hdg.make_case(str(directory), n=4, phi=0.002, u_scale=0.01, seed=1,
                        coeffs=coeffs, delta_t=dt, end_time=steps * dt, write_interval=1,
                        walls="box", cells=10)
    set_entry(os.path.join(gas["directory"], "constant", "kinematicCloudProperties"),
              "patchInteractionModel", "cohesiveHardSphere")
    z = gas["positions"][0, 2]
    r = D / 2
    s45 = math.sqrt(0.5)
    xa = r + EPS
    c_touch = np.array([3.2 * r, r])                  # C's centre on the bottom wall
    uc = 0.1 * np.array([-s45, -s45])
    d_touch = np.array([xa + r, 3 * r + math.sqrt(3) * r])   # on B, 60 degrees up
    ud = np.array([-0.06, -0.015])
    x = np.array([[xa, r + 0.01 * T_CA], [xa, 3 * r + 0.01 * T_CB],
                  c_touch - uc * T_CC, d_touch - ud * T_CD])
    U = np.array([[0, -0.01], [0, -0.01], uc, ud])
    hdg.write_cloud(gas["directory"], np.column_stack([x, np.full(4, z)]),
                    np.column_stack([U, np.zeros(4)]), D, gas["density"])
    gas["expected_deposits"] = np.array([[T_CA, xa, r, z], [T_CB, xa, 3 * r, z]])
    return gas


def output_deposits(directory, time):
    """The deposits' centres (k, 3) and patches in the cloud's output
    properties at ``time``."""
    path = os.path.join(directory, time, "uniform", "lagrangian", "kinematicCloud",
                        "kinematicCloudOutputProperties")
    text = open(path).read()
    m = re.search(r"depositPositions\s+\d+\s*\((.*?)\)\s*;", text, re.S)
    x = np.array(m.group(1).replace("(", " ").replace(")", " ").split(), float)
    patches = re.search(r"depositPatches\s+\d+\s*\(([^)]*)\)", text).group(1).split()
    return x.reshape(-1, 3), patches


def test_cloud_deposit_in_a_corner(tmp_path):
    """corner_gas, every step written: A and B deposit where and when they
    touched, a column on the bottom wall touching the left one; C bounces
    off the bottom wall and off A's deposit and stays in flight, moving
    away; D, thrown off B's deposit, is captured by the left wall, a
    deposit of that patch. At every write no particle in flight is in a
    wall or in a deposit, the deposits are where they were fixed (the
    output properties hold deposits.dat's numbers), each touches a wall or
    an earlier deposit and none overlaps another, and the books hold: in
    flight plus deposited is the four particles, their mass to 1e-12."""
    steps, dt = 14, 0.5e-3
    gas = corner_gas(tmp_path / "corner", steps, dt)
    hdg.run_case(gas["directory"])
    L, r, m = gas["L"], D / 2, gas["mass"]
    dep = readers.read_deposits(gas["directory"])
    assert list(dep["patch"]) == ["bottom", "bottom", "left"]
    np.testing.assert_allclose(dep["time"][:2], gas["expected_deposits"][:, 0], rtol=1e-9)
    np.testing.assert_allclose(dep["x"][:2], gas["expected_deposits"][:, 1:], rtol=0,
                               atol=1e-9 * L)
    # D on the left wall, above B
    assert abs(dep["x"][2, 0] - r) < 1e-9 * r and dep["x"][2, 1] > 5 * r
    for k, x in enumerate(dep["x"]):
        gap = min(x[0], x[1], L - x[0], L - x[1]) - r
        between = np.linalg.norm(dep["x"][:k] - x, axis=1) - 2 * r
        assert abs(gap) < 1e-9 * r or np.any(np.abs(between) < 1e-9 * r), k
        others = np.delete(np.linalg.norm(dep["x"] - x, axis=1), k)
        assert np.all(others >= 2 * r * (1 - 1e-9))
    dat = collisions_dat(gas["directory"])
    assert dat["bottomDepositions"] == 2 and dat["leftDepositions"] == 1
    assert dat["wallCollisions"] == 3 and dat["wallCaptures"] == 2
    # A and C on the bottom wall, D on the left one
    assert (dat["bottomWallCollisions"], dat["leftWallCollisions"]) == (2, 1)
    assert dat["topWallCollisions"] == dat["rightWallCollisions"] == 0
    times = readers.cloud_times(gas["directory"])
    assert len(times) == steps + 1
    for name in times[1:]:
        t = float(name)
        cloud = readers.read_cloud(gas["directory"], name)
        fixed = dep["time"] <= t + 1e-12
        x_out, patches = output_deposits(gas["directory"], name)
        np.testing.assert_array_equal(x_out, dep["x"][fixed])
        assert patches == list(dep["patch"][fixed])
        assert cloud["n"] + fixed.sum() == 4
        in_flight = (cloud["rho"] * math.pi * cloud["d"] ** 3 / 6).sum()
        assert abs(in_flight + m * fixed.sum() - 4 * m) <= 1e-12 * 4 * m
        for x in cloud["positions"]:
            assert min(x[0], x[1], L - x[0], L - x[1]) >= r * (1 - 1e-9), (name, x)
            assert np.all(np.linalg.norm(dep["x"][fixed] - x, axis=1) >= 2 * r * (1 - 1e-9))
    cloud = readers.read_cloud(gas["directory"], times[-1])
    # C, left in flight, moving away from the corner
    assert cloud["n"] == 1 and cloud["U"][0, 0] > 0 and cloud["U"][0, 1] > 0


def test_cloud_wall_met_after_a_deflection_several_cells_away(tmp_path):
    """A sphere far from the wall (its straight path ends six cells above
    it) is knocked towards it by another within the step and meets it
    before the step ends: each cell's wall faces must reach as far as a
    sphere travels in a step (here five cells' reach would lose the hit).
    One wall collision, on the bottom, and the sphere back above it,
    rising."""
    v = 0.1
    coeffs = copy.deepcopy(materials.PAPER_COEFFS)
    gas = hdg.make_case(str(tmp_path / "gas"), n=2, phi=4.4e-4, u_scale=0.01, seed=1,
                        coeffs=coeffs, delta_t=57 * D / v, end_time=57 * D / v,
                        write_interval=1, walls=True, cells=30)
    L, z = gas["L"], gas["positions"][0, 2]
    assert L / 30 == pytest.approx(2 * D, rel=0.01)
    # A along y = 11.5 D meets B at rest at (10 D, 12 D) off-centre, a
    # tenth of the step in: it leaves downwards at a quarter of v, and meets
    # the wall at 0.94 of the step
    x = np.array([[D, 11.5 * D, z], [10 * D, 12 * D, z]])
    U = np.array([[v, 0, 0], [0, 0, 0]])
    hdg.write_cloud(gas["directory"], x, U, D, gas["density"])
    hdg.run_case(gas["directory"])
    dat = collisions_dat(gas["directory"])
    assert dat["collisions"] == 1
    assert dat["wallCollisions"] == dat["bottomWallCollisions"] == 1
    cloud = readers.read_cloud(gas["directory"], readers.cloud_times(gas["directory"])[-1])
    low = np.argmin(cloud["positions"][:, 1])
    assert cloud["U"][low, 1] > 0 and cloud["positions"][low, 1] > D / 2


# --------------------------------------------------------- walls that move

SLIDING = {"bounce": ((0.1, -0.3), 0.3, 2e-3, 0.25), "capture": ((0.01, -0.01), 0.01, 3e-2, 0.02)}


@pytest.mark.parametrize("scene", sorted(SLIDING))
def test_cloud_wall_that_slides_collides_in_its_frame(tmp_path, scene):
    """The walls slide along x at V (the carrier's U on them, as a belt or
    a lid): the law acts on the particle's velocity relative to the
    wall's surface, U - V, the wall's velocity added back, and that from
    0.1 to 10 radii per step, to 1e-9; where it is captured (deposition
    off) it is carried along at the wall's speed plus what the law leaves
    it relative to the wall. The walls' normal part of V (the side walls')
    is the fluid's, through walls that stay in place."""
    U, un, end, V = SLIDING[scene]
    boundary = "type            fixedValue;\n        value           uniform (%r 0 0);" % V
    speed = math.hypot(*U) + V
    ends = [wall_hit_at_step(tmp_path, k, U, un, end, boundary) for k in (0.1, 1, 10)]
    assert_same_ends(ends, speed)
    assert ends[0][3] == 1 and ends[0][4] == (scene == "capture")
    law = cc.run_walls(pair_coeffs(), [cc.wall_hit(2 * R1, DOWN, (U[0] - V, U[1], 0))])[0]
    np.testing.assert_allclose(ends[0][0], law["U"] + [V, 0, 0], rtol=0, atol=1e-12 * speed)
    np.testing.assert_allclose(ends[0][1], law["omega"], rtol=0, atol=1e-12 * speed / R1)
    # It is not the wall at rest's outcome
    at_rest = cc.run_walls(pair_coeffs(), [cc.wall_hit(2 * R1, DOWN, (U[0], U[1], 0))])[0]
    assert np.linalg.norm(law["U"] + [V, 0, 0] - at_rest["U"]) > 0.01 * speed


@pytest.mark.parametrize("k", [0.1, 1, 10])
def test_cloud_turntable_strikes_with_its_velocity_where_it_is_touched(tmp_path, k):
    """The box's walls spin about its vertical axis (a turntable below, a
    drum around): a particle falling on the floor 0.26 mm from the axis,
    between face centres, leaves as the law gives in the frame of the
    floor's surface where it touches it (its speed there 0.105 m/s, at 400
    rad/s), and that from 0.1 to 10 radii per step, to 1e-9; with the
    velocity of the face's centre instead it would leave 2.6 mm/s apart."""
    omega, un = 400.0, 0.3
    x0 = np.array([2.93e-4, 26 * R1, 4.61e-4])
    end = 1.5e-3
    case = turntable_case(str(tmp_path / "case"), x0, (0.0, -un), k * R1 / un, end, omega)
    run_case(case)
    Us, omegas, xs = spheres_of(readers.read_cloud(case, "%g" % end))
    assert collisions_dat(case)["wallCollisions"] == 1
    contact = [x0[0], 0.0, x0[2]]
    V = spinning_wall_velocity(contact, omega)
    law = cc.run_walls(pair_coeffs(), [cc.wall_hit(2 * R1, DOWN, tuple([0.0, -un, 0.0] - V))])[0]
    speed = un + np.linalg.norm(V)
    np.testing.assert_allclose(Us[0], law["U"] + V, rtol=0, atol=1e-9 * speed)
    np.testing.assert_allclose(omegas[0], law["omega"], rtol=0, atol=1e-9 * speed / R1)
    # The floor's face centre under the contact (cells of 50 um)
    centre = [(math.floor(c / 5e-5) + 0.5) * 5e-5 for c in (x0[0], 0.0, x0[2])]
    centre[1] = 0.0
    Vc = spinning_wall_velocity(centre, omega)
    at_centre = cc.run_walls(pair_coeffs(),
                             [cc.wall_hit(2 * R1, DOWN, tuple([0.0, -un, 0.0] - Vc))])[0]
    assert np.linalg.norm(at_centre["U"] + Vc - (law["U"] + V)) > 2e-3


@pytest.mark.parametrize("what", ["not rigid", "depositing", "moving mesh"])
def test_cloud_walls_it_cannot_follow_stop_at_the_start(tmp_path, what):
    """A wall whose faces do not move as one body (a flow profile along
    it), a depositing wall that moves, and a mesh that moves stop the run
    before any event, naming what and the way out (a moving mesh's
    tracking hung in OpenFOAM's mixerVesselAMI2D)."""
    walls = walls_with(deposition="on") if what == "depositing" else WALLS
    case = wall_case(str(tmp_path / "case"), (0.1, -0.3), 40 * R1, 1e-5, 2e-5, walls=walls)
    if what == "not rigid":
        sliding_walls(case, "type            fixedProfile;\n        profile         table "
                      "((0 (0 0 0)) (1e-3 (0.2 0 0)));\n        direction       (1 0 0);\n"
                      "        origin          0;")
    elif what == "depositing":
        sliding_walls(case, "type            fixedValue;\n        value           uniform (0.2 0 0);")
    else:
        with open(os.path.join(case, "constant", "dynamicMeshDict"), "w") as fh:
            fh.write(foamfile.header("dictionary", "constant", "dynamicMeshDict")
                     + "dynamicFvMesh   dynamicMotionSolverFvMesh;\n"
                     "motionSolverLibs (fvMotionSolvers);\nsolver          solidBody;\n"
                     "solidBodyMotionFunction linearMotion;\nvelocity        (0.01 0 0);\n")
        set_entry(os.path.join(case, "system", "controlDict"), "application",
                  "icoUncoupledKinematicParcelDyMFoam")
    solver = "icoUncoupledKinematicParcel%sFoam" % ("DyM" if what == "moving mesh" else "")
    log = " ".join(run_allrun(case, solver)[1].split())
    assert "FOAM FATAL ERROR" in log, log[-3000:]
    expected = {"not rigid": "The wall of patch walls moves (U on it) at velocities along its "
                             "faces that are not one rigid motion: they depart by up to",
                "depositing": "rad/s; U on it) and deposits: a deposit is held where it "
                              "touched",
                "moving mesh": "moves: collisionModel cohesiveHardSphere takes its wall faces "
                               "where they start"}[what]
    assert expected in log, log[-3000:]
    assert "cumulative" not in log


def test_cloud_spinning_wall_whose_images_would_not_follow_stops(tmp_path):
    """A floor that spins about its normal in a box periodic along x: its
    images across the cyclic patches would not move as it does, and the
    run stops at the start naming the patch, its spin and the translation."""
    gas = hdg.make_case(str(tmp_path / "gas"), n=2, phi=0.002, u_scale=0.01, seed=1,
                        coeffs=pair_coeffs(), delta_t=1e-4, end_time=2e-4, write_interval=1,
                        walls=True, cells=10)
    set_entry(os.path.join(gas["directory"], "constant", "kinematicCloudProperties"),
              "patchInteractionModel", "cohesiveHardSphere")
    path = os.path.join(gas["directory"], "0", "U")
    with open(path) as fh:
        text = fh.read()
    old = "bottom\n    {\n        type            noSlip;"
    assert old in text
    with open(path, "w") as fh:
        fh.write(text.replace(old, "bottom\n    {\n        type            rotatingWallVelocity;\n"
                              "        origin          (%r 0 0);\n        axis            (0 1 0);\n"
                              "        omega           10;" % (gas["L"] / 2)))
    with pytest.raises(RuntimeError) as err:
        hdg.run_case(gas["directory"])
    log = " ".join(str(err.value).split())
    assert re.search(r"The wall of patch bottom spins at \(0 10[0-9.]* 0\) rad/s, and the mesh's "
                     r"cyclic patches translate by \(\S+ 0 0\) m, not along its axis", log), log
