"""The wall law's helpers that tests of several tiers use (from
test_walls.py): the walls' coefficients and their variants, the last
counters of a case, the deposit scene (deposit_gas) with its checks, and
the Fig. 4 box with one particle on a wall (wall_case; its walls moving,
sliding_walls; spinning, turntable_case), run serially
(cloud/test_walls_cloud.py) and decomposed (parallel/test_walls_parallel.py).
"""
import copy
import math
import os
import re
import shutil
import subprocess

import numpy as np

from cohesivehs import foamfile, materials, readers
from cohesivehs.cases import gas as hdg

from .cloud import D, TUTORIAL, set_entry


WALLS = materials.WALL_COEFFS
MATERIAL = materials.PARTICLE_MATERIAL
DOWN = (0.0, -1.0, 0.0)     # outward normal of a wall below


def pair_coeffs(walls=WALLS, **changes):
    c = copy.deepcopy(materials.PAPER_COEFFS)
    c.update(changes)
    c["walls"] = copy.deepcopy(walls)
    return c


def walls_with(**changes):
    w = copy.deepcopy(WALLS)
    for key, value in changes.items():
        if key in ("A", "E", "nu", "Dc", "Ct"):
            w["hamakerContactCoeffs"][key] = value
        elif key == "Jnc":
            w.setdefault("constantImpulseCoeffs", {})["Jnc"] = value
        else:
            w[key] = value
    return w


def collisions_dat(directory):
    """The last row of collisions.dat (of the latest start time) as a dict
    by column name."""
    base = os.path.join(directory, "postProcessing", "kinematicCloud", "cohesiveHardSphere")
    base = os.path.join(base, max(os.listdir(base), key=float))
    lines = open(os.path.join(base, "collisions.dat")).read().splitlines()
    names = [l for l in lines if l.startswith("#")][-1][1:].split()
    return dict(zip(names, map(float, lines[-1].split())))


# ---------------------------------------------------------------- deposits

JNC = 3e-14     # the pair's constant cohesive impulse, on deposits too
T_A, T_B, T_C = 2.6e-3, 3.55e-3, 5.3e-3


def deposit_gas(directory, steps, dt, x0=None):
    """Three spheres of 10 um over the bottom wall of a box with walls at
    y = 0 and L, adhesive with deposition on (the pair law: constantImpulse
    Jnc = 3e-14 N s, e 0.9): A falls at 1 cm/s and deposits at t = 2.6 ms;
    B falls onto A's deposit head-on at 7 cm/s and bounces at 3.55 ms; C
    meets it at 45 degrees at 1 cm/s at 5.3 ms and deposits onto it (all
    within steps of 0.5 ms, none at their ends). x0:
    where A touches (default the box's middle, the processor boundary of
    simple (2 1 1))."""
    coeffs = copy.deepcopy(materials.PAPER_COEFFS)
    coeffs.update(cohesion="constantImpulse", constantImpulseCoeffs={"Jnc": JNC})
    coeffs["walls"] = walls_with(deposition="on")
    gas = hdg.make_case(str(directory), n=3, phi=0.002, u_scale=0.01, seed=1,
                        coeffs=coeffs, delta_t=dt, end_time=steps * dt, write_interval=1,
                        walls=True, cells=10)
    set_entry(os.path.join(gas["directory"], "constant", "kinematicCloudProperties"),
              "patchInteractionModel", "cohesiveHardSphere")
    L, z = gas["L"], gas["positions"][0, 2]
    x0 = 0.5 * L + 1e-6 if x0 is None else x0
    r = D / 2
    s45 = math.sqrt(0.5)
    contact_c = np.array([x0 + D * s45, r + D * s45])
    c0 = contact_c + 0.01 * T_C * s45
    x = np.array([[x0, r + 0.01 * T_A, z], [x0, 3 * r + 0.07 * T_B, z],
                  [c0[0], c0[1], z]])
    U = np.array([[0, -0.01, 0], [0, -0.07, 0], [-0.01 * s45, -0.01 * s45, 0]])
    hdg.write_cloud(gas["directory"], x, U, D, gas["density"])
    gas["expected_deposits"] = np.array([[T_A, x0, r, z], [T_C, contact_c[0], contact_c[1], z]])
    return gas


def assert_deposit_run(gas, end):
    """Two deposits where and when they touched, on the bottom wall (C on
    A), B bounced off A at e 0.9 less Jnc/m, and the books: in flight plus
    deposited = initial."""
    dep = readers.read_deposits(gas["directory"])
    assert list(dep["patch"]) == ["bottom", "bottom"]
    np.testing.assert_allclose(dep["time"], gas["expected_deposits"][:, 0], rtol=1e-9)
    np.testing.assert_allclose(dep["x"], gas["expected_deposits"][:, 1:], rtol=0,
                               atol=1e-9 * gas["L"])
    np.testing.assert_allclose(dep["d"], D, rtol=1e-14)
    cloud = readers.read_cloud(gas["directory"], readers.cloud_times(gas["directory"])[-1])
    assert len(cloud["d"]) == 1
    m = gas["mass"]
    uB = 0.9 * 0.07 - JNC / m
    np.testing.assert_allclose(cloud["U"][0], [0, uB, 0], rtol=0, atol=1e-12)
    np.testing.assert_allclose(cloud["positions"][0, 1], 3 * D / 2 + uB * (end - T_B),
                               rtol=0, atol=1e-9 * gas["L"])
    dat = collisions_dat(gas["directory"])
    assert dat["bottomDepositions"] == 2 and dat["topDepositions"] == 0
    assert dat["parcels"] == 1 and dat["wallCaptures"] == 1
    # A's alone: the others meet deposits; per patch too (over a restart)
    assert dat["wallCollisions"] == dat["bottomWallCollisions"] == 1
    assert dat["topWallCollisions"] == 0
    in_flight = (cloud["rho"] * math.pi * cloud["d"] ** 3 / 6).sum()
    assert abs(in_flight + dat["bottomDepositedMass"] - 3 * m) <= 1e-12 * 3 * m


# ------------------------------------- the Fig. 4 box with one particle on a wall

R1 = 7.5e-6           # particle 1 of the Fig. 4 box, 15 um


def wall_case(directory, U, y0, dt, end, walls=WALLS, interaction="cohesiveHardSphere"):
    """The Fig. 4 box with particle 1 at (200, y0) um moving at U towards
    the bottom wall, particle 2 at rest far away, the walls law on."""
    shutil.copytree(os.path.join(TUTORIAL, "classic"), directory)
    props = os.path.join(directory, "constant", "kinematicCloudProperties")
    with open(props) as fh:
        text = fh.read()
    text = text.replace("U0              (0.07 0 0);", "U0              (%r %r 0);" % U)
    text = text.replace("U0              (-0.035 0 0);", "U0              (0 0 0);")
    text = text.replace("cohesion             none;",
                        "cohesion             none;\n        walls\n        {\n"
                        + foamfile.foam_dict(walls, "            ") + "\n        }")
    text = text.replace("patchInteractionModel standardWallInteraction;",
                        "patchInteractionModel %s;" % interaction)
    with open(props, "w") as fh:
        fh.write(text)
    for name, x in (("particle1Positions", (2e-4, y0, 2.5e-5)),
                    ("particle2Positions", (8e-4, 4.5e-4, 2.5e-5))):
        path = os.path.join(directory, "constant", name)
        with open(path) as fh:
            head = fh.read().split("1\n(")[0]
        with open(path, "w") as fh:
            fh.write(head + "1\n(\n(%r %r %r)\n)\n" % x)
    control = os.path.join(directory, "system", "controlDict")
    set_entry(control, "deltaT", repr(dt))
    set_entry(control, "endTime", repr(end))
    set_entry(control, "writeInterval", str(round(end / dt)))
    return directory


def sliding_walls(case, boundary):
    """The box's walls patch given the carrier velocity ``boundary`` (the
    body of its entry in 0.orig/U)."""
    path = os.path.join(case, "0.orig", "U")
    with open(path) as fh:
        text = fh.read()
    with open(path, "w") as fh:
        fh.write(text.replace("type            noSlip;", boundary))


def turntable_case(directory, x, U, dt, end, omega):
    """The box made 3-D (0.6 mm deep, 12 cells, walls all round), its walls
    spinning at omega about the vertical axis through its centre
    (rotatingWallVelocity), particle 1 at x moving at U (in x-y)."""
    case = wall_case(directory, U, x[1], dt, end)
    mesh = os.path.join(case, "system", "blockMeshDict")
    with open(mesh) as fh:
        text = fh.read()
    for old, new in (("5e-5)", "6e-4)"), ("(20 12 1)", "(20 12 12)"),
                     ("type empty;", "type wall;"), ("frontAndBack", "lids")):
        assert old in text
        text = text.replace(old, new)
    with open(mesh, "w") as fh:
        fh.write(text)
    sliding_walls(case, SPINNING % omega)
    path = os.path.join(case, "0.orig", "U")
    with open(path) as fh:
        text = fh.read()
    with open(path, "w") as fh:
        fh.write(re.sub(r"frontAndBack\s*\{[^}]*\}", "lids\n    {\n        " +
                        (SPINNING % omega).replace("\n", "\n    ") + "\n    }", text))
    with open(os.path.join(case, "constant", "particle1Positions")) as fh:
        head = fh.read().split("1\n(")[0]
    with open(os.path.join(case, "constant", "particle1Positions"), "w") as fh:
        fh.write(head + "1\n(\n(%r %r %r)\n)\n" % tuple(float(c) for c in x))
    return case


SPINNING = ("type            rotatingWallVelocity;\n        origin          (5e-4 0 3e-4);\n"
            "        axis            (0 1 0);\n        omega           %r;")


def spinning_wall_velocity(x, omega):
    """rotatingWallVelocity's surface velocity at x: -omega (x - origin) x axis."""
    return -omega * np.cross(np.asarray(x) - [5e-4, 0.0, 3e-4], [0.0, 1.0, 0.0])


# The tracking's books (cloud/test_tracking_books.py)

def books_case(tmp_path, name, books=None):
    """Particle 1 moving along x at 0.3 m/s from x = 0.2 mm, across the
    middle of the box; particle 2 at rest at x = 0.8 mm, injected at 1 ms."""
    case = wall_case(str(tmp_path / name), (0.3, 0.0), 3e-4, 1e-4, 4e-3)
    props = os.path.join(case, "constant", "kinematicCloudProperties")
    with open(props) as fh:
        text = fh.read()
    head, tail = text.split("particle2", 1)
    tail = tail.replace("SOI             0;", "SOI             1e-3;", 1)
    text = head + "particle2" + tail
    if books is not None:
        text = text.replace("cohesion             none;",
                            "cohesion             none;\n        trackingBooks        %s;" % books)
    with open(props, "w") as fh:
        fh.write(text)
    return case


def collector(case):
    """A particleCollector on the plane x = 0.65 mm across the box, removing
    what crosses it."""
    props = os.path.join(case, "constant", "kinematicCloudProperties")
    with open(props) as fh:
        text = fh.read()
    body = """cloudFunctions
{
    collector
    {
        type            particleCollector;
        mode            polygon;
        polygons        (((6.5e-4 0 0) (6.5e-4 6e-4 0) (6.5e-4 6e-4 5e-5) (6.5e-4 0 5e-5)));
        normal          (1 0 0);
        negateParcelsOppositeNormal no;
        removeCollected yes;
        surfaceFormat   vtk;
        resetOnWrite    no;
        log             yes;
    }
}
"""
    text = re.sub(r"cloudFunctions\s*\{\s*\}", body, text)
    assert "particleCollector" in text
    with open(props, "w") as fh:
        fh.write(text)


def outlet(case):
    """The box's right wall (x = 1 mm) an outlet patch."""
    mesh = os.path.join(case, "system", "blockMeshDict")
    with open(mesh) as fh:
        text = fh.read()
    text = text.replace("            (2 6 5 1)\n", "")
    text = text.replace("    frontAndBack\n", "    outlet\n    {\n        type patch;\n        faces ((2 6 5 1));"
                        "\n    }\n    frontAndBack\n")
    with open(mesh, "w") as fh:
        fh.write(text)
    path = os.path.join(case, "0.orig", "U")
    with open(path) as fh:
        text = fh.read()
    text = text.replace("boundaryField\n{", "boundaryField\n{\n    outlet\n    {\n"
                        "        type            zeroGradient;\n    }")
    with open(path, "w") as fh:
        fh.write(text)


def restore0(case):
    """The case cleaned (./Allclean: a tutorial copied after it ran has its
    results) and its 0/ restored from 0.orig, as its Allrun does, for a run
    by hand (cases.gas.run_case, decomposed)."""
    subprocess.run(["./Allclean"], cwd=case, check=True, capture_output=True)
    shutil.copytree(os.path.join(case, "0.orig"), os.path.join(case, "0"))


def run_allrun(case, solver="icoUncoupledKinematicParcelFoam"):
    """./Allclean, then ./Allrun, in a tutorial copy: (its exit status, the
    solver's log)."""
    subprocess.run(["./Allclean"], cwd=case, check=True, capture_output=True)
    proc = subprocess.run(["./Allrun"], cwd=case, capture_output=True, text=True)
    with open(os.path.join(case, "log." + solver)) as fh:
        return proc.returncode, fh.read()
