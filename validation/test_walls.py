"""The particle-wall law (cohesiveHardSphereWallLaw): through the calculator
against closed forms (head-on restitution, the critical wall-sticking speed
of the pair formula with m* = m, r* = r, Crowe et al.'s oblique slide and
stick) and the independent implementation (reference_law.collide_wall); its
bad inputs; and in the cloud, a single particle on a wall giving the same
rebound, spin, position and capture from 0.1 to 10 radii per step.

Tolerances: as test_law.py (1e-14 for one or two operations, 1e-10 against
the independent implementation); the cloud runs against each other to 1e-9
of the speeds and of the box size.
"""
import copy
import math
import os
import re
import shutil
import subprocess

import numpy as np
import pytest

from cohesivehs import calculator as cc
from cohesivehs import foamfile, materials, readers
from cohesivehs.cases import gas as hdg
from cohesivehs.theory import hard_sphere as hs

import reference_law as ref
from test_cloud import D, TUTORIAL, set_entry, spheres_of
from test_decomposition import assert_books
from test_parallel import assert_same_state, final_state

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


def one(walls, hit, **changes):
    return cc.run_walls(pair_coeffs(walls, **changes), [hit])[0]


# ------------------------------------------------------------ closed forms

@pytest.mark.parametrize("e", [0.0, 0.5, 1.0])
def test_head_on_rebound_is_e_without_cohesion(e):
    walls = walls_with(cohesion="none", e=e)
    r = one(walls, cc.wall_hit(10e-6, DOWN, (0, -0.2, 0)))
    # e = 0 leaves it at rest on the wall: Eq. 20's equality, no capture
    assert r["outcome"] == "bounce"
    np.testing.assert_allclose(r["U"], [0, 0.2 * e, 0], rtol=1e-14, atol=1e-17)
    np.testing.assert_array_equal(r["omega"], [0, 0, 0])


def test_head_on_rebound_with_a_constant_cohesive_impulse():
    """U'n = -e un + Jnc/m (Eq. 4 with m* = m)."""
    Jnc = 1e-13
    walls = walls_with(cohesion="constantImpulse", Jnc=Jnc)
    m = materials.sphere_mass(D, materials.RHO)
    r = one(walls, cc.wall_hit(10e-6, DOWN, (0, -0.2, 0)))
    assert r["outcome"] == "bounce"
    np.testing.assert_allclose(r["U"][1], 0.8 * 0.2 - Jnc / m, rtol=1e-13)
    assert r["Jnc"] == Jnc


@pytest.mark.parametrize("d", [10e-6, 15e-6])
def test_critical_wall_sticking_speed_is_the_pair_formula_with_m_and_r(d):
    """Head-on (no slip: Eq. 20 alone decides): captured below the pair's
    closed form with m* = m, r* = r, the sphere-plane force A r/(6 Dc^2)
    and E* of particle against wall; bounced above."""
    v = hs.wall_critical_speed(d, materials.RHO)
    hits = [cc.wall_hit(d, DOWN, (0, -s * v, 0)) for s in (1 - 1e-6, 1 + 1e-6)]
    below, above = cc.run_walls(pair_coeffs(), hits)
    assert below["outcome"] == "captured" and above["outcome"] == "bounce"
    # Captured: it stays in flight at rest on the wall (deposition off)
    np.testing.assert_allclose(below["U"], 0, atol=1e-15)
    # The particle's own E and nu enter: a softer particle sticks faster
    soft = dict(MATERIAL, youngsModulus=MATERIAL["youngsModulus"] / 10)
    coeffs = pair_coeffs()
    coeffs["hamakerContactCoeffs"]["E"] = soft["youngsModulus"]
    r = cc.run_walls(coeffs, hits[1:], material=soft)[0]
    assert r["outcome"] == "captured"
    assert hs.wall_critical_speed(d, materials.RHO, material=soft) > (1 + 1e-6) * v


def crowe(u, v, omega, r, e, f):
    """Crowe et al.'s 2-D particle-wall relations for a wall below, slip
    u + r omega of the contact point: (sliding, u', v', omega')."""
    slip = u + r * omega
    eps = math.copysign(1.0, slip)
    if 2 * abs(slip) > 7 * f * (1 + e) * v:
        return True, u - eps * f * (1 + e) * v, e * v, omega - 2.5 * eps * f * (1 + e) * v / r
    u2 = 5.0 / 7.0 * (u - 0.4 * r * omega)
    return False, u2, e * v, -u2 / r


@pytest.mark.parametrize("u,omega", [(0.5, 0.0), (0.02, 0.0), (-0.4, 3e4), (0.01, -1e3)])
def test_oblique_slide_and_stick_are_crowes_wall_relations(u, omega):
    e, f, d, v = 0.7, 0.3, 10e-6, 0.1
    walls = walls_with(cohesion="none", e=e, f=f)
    r = one(walls, cc.wall_hit(d, DOWN, (u, -v, 0), (0, 0, omega)))
    sliding, u2, v2, w2 = crowe(u, v, omega, d / 2, e, f)
    assert r["regime"] == ("slide" if sliding else "stick")
    np.testing.assert_allclose(r["U"], [u2, v2, 0], rtol=1e-13, atol=1e-15)
    np.testing.assert_allclose(r["omega"], [0, 0, w2], rtol=1e-12, atol=1e-9)


def random_hits(rng, count):
    hits = []
    for _ in range(count):
        n = rng.normal(size=3)
        n /= np.linalg.norm(n)
        speed = 10 ** rng.uniform(-3, 0)
        U = rng.normal(size=3) * speed
        U += (abs(n @ U) + 0.1 * speed - n @ U) * n    # approaching
        hits.append(cc.wall_hit(rng.uniform(2e-6, 40e-6), n, U,
                                rng.normal(size=3) * speed / 10e-6,
                                rho=rng.uniform(1000, 8000)))
    return hits


WALL_SETS = [
    walls_with(),
    walls_with(cohesion="none"),
    walls_with(cohesion="constantImpulse", Jnc=1e-13),
    walls_with(f=0.0),
    walls_with(e=0.3, f=0.5, Ct=2.87),
]


@pytest.mark.parametrize("criterion", ["paper", "none"])
@pytest.mark.parametrize("walls", WALL_SETS, ids=range(len(WALL_SETS)))
def test_against_independent_implementation(walls, criterion):
    rng = np.random.default_rng(7)
    hits = random_hits(rng, 40)
    coeffs = pair_coeffs(walls, tangentialCriterion=criterion)
    outcomes = set()
    for hit, got in zip(hits, cc.run_walls(coeffs, hits)):
        want = ref.collide_wall(coeffs, walls, MATERIAL, hit)
        outcomes.add(got["outcome"])
        assert got["outcome"] == want["outcome"]
        assert got["regime"] == want["regime"] and got["repeats"] == want["repeats"]
        for k in ("Jna", "Jnc", "Jt", "tc"):
            assert got[k] == pytest.approx(want[k], rel=1e-10, abs=1e-30)
        scale = np.linalg.norm(hit["U"])
        np.testing.assert_allclose(got["U"], want["U"], rtol=0, atol=1e-10 * scale)
        np.testing.assert_allclose(got["omega"], want["omega"], rtol=0,
                                   atol=1e-10 * scale / (hit["d"] / 2))
    if walls["cohesion"] == "hamakerContact":
        assert outcomes == {"bounce", "captured"}


def test_patch_override_replaces_the_walls_coefficients():
    walls = walls_with(patches={"lowerWall": {"e": 0.5}})
    hit = cc.wall_hit(10e-6, DOWN, (0, -1.0, 0))
    plain, lower = cc.run_walls(pair_coeffs(walls), [hit, dict(hit, patch="lowerWall")])
    m = materials.sphere_mass(D, materials.RHO)
    assert plain["Jna"] == pytest.approx(-m * 1.8, rel=1e-14)
    assert lower["Jna"] == pytest.approx(-m * 1.5, rel=1e-14)


# -------------------------------------------------------------- bad inputs

def error_of(coeffs, material=MATERIAL):
    with pytest.raises(cc.CalculatorError) as info:
        cc.run_walls(coeffs, [cc.wall_hit(10e-6, DOWN, (0, -0.1, 0))], material=material)
    assert info.value.returncode == 1 and "FOAM FATAL" in info.value.stderr
    return " ".join(info.value.stderr.split())


@pytest.mark.parametrize("key,value,allowed", [
    ("e", 1.2, "[0, 1]"), ("f", -0.1, "[0, inf)"), ("roughness", -1, "[0, 90]"),
    ("A", -1e-19, "[0, inf)"), ("E", 0.0, "(0, inf)"), ("nu", 0.5, "(-1, 0.5)"),
])
def test_bad_wall_values_name_keyword_value_and_range(key, value, allowed):
    msg = error_of(pair_coeffs(walls_with(**{key: value})))
    assert f"Bad value of keyword '{key}'" in msg and allowed in msg


@pytest.mark.parametrize("where,key", [
    ((), "walls_"), (("walls",), "restitution"), (("walls", "hamakerContactCoeffs"), "Ctt"),
    (("hamakerContactCoeffs",), "Dcc"),
])
def test_unknown_keywords_are_refused(where, key):
    coeffs = pair_coeffs()
    d = coeffs
    for k in where:
        d = d[k]
    d[key] = 1.0
    msg = error_of(coeffs)
    assert f"Unknown keyword '{key}'" in msg and "allowed are" in msg


def test_unknown_keyword_of_a_patch_override_is_refused():
    msg = error_of(pair_coeffs(walls_with(patches={"lowerWall": {"ee": 0.5}})))
    assert "Unknown keyword 'ee'" in msg


@pytest.mark.parametrize("key,value,text", [
    ("deposition", "maybe", "is not one of on/off"),
])
def test_bad_words_are_refused(key, value, text):
    assert text in error_of(pair_coeffs(walls_with(**{key: value})))


@pytest.mark.parametrize("key", ["youngsModulus", "poissonsRatio"])
def test_particle_material_disagreeing_with_the_pair_law_is_refused(key):
    material = dict(MATERIAL)
    material[key] *= 1.01
    msg = error_of(pair_coeffs(), material)
    assert f"The particles' {key}" in msg and "disagrees with" in msg


def test_wall_law_without_particle_material_is_refused():
    msg = error_of(pair_coeffs(), material={})
    assert "youngsModulus" in msg


# ------------------------------------------------------------------- cloud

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


def run_case(directory):
    subprocess.run(["./Allclean"], cwd=directory, check=True, capture_output=True)
    proc = subprocess.run(["./Allrun"], cwd=directory, capture_output=True, text=True)
    log = open(os.path.join(directory, "log.icoUncoupledKinematicParcelFoam")).read()
    assert proc.returncode == 0, log[-3000:]
    return log


def collisions_dat(directory):
    """The last row of collisions.dat (of the latest start time) as a dict
    by column name."""
    base = os.path.join(directory, "postProcessing", "kinematicCloud", "cohesiveHardSphere")
    base = os.path.join(base, max(os.listdir(base), key=float))
    lines = open(os.path.join(base, "collisions.dat")).read().splitlines()
    names = [l for l in lines if l.startswith("#")][-1][1:].split()
    return dict(zip(names, map(float, lines[-1].split())))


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
    y0 = R1 + un * t_contact
    ends = []
    for k in (0.1, 1, 4, 10):
        dt = k * R1 / un
        case = wall_case(str(tmp_path / ("k%g" % k)), U, y0, dt, end)
        run_case(case)
        Us, omegas, xs = spheres_of(readers.read_cloud(case, "%g" % end))
        dat = collisions_dat(case)
        ends.append((Us[0], omegas[0], xs[0], dat["wallCollisions"],
                     dat["wallCaptures"]))
    speed = math.hypot(*U)
    for Uk, wk, xk, nk, ck in ends[1:]:
        np.testing.assert_allclose(Uk, ends[0][0], rtol=0, atol=1e-9 * speed)
        np.testing.assert_allclose(wk, ends[0][1], rtol=0, atol=1e-9 * speed / R1)
        np.testing.assert_allclose(xk, ends[0][2], rtol=0, atol=1e-9 * 1e-3)
        assert (nk, ck) == ends[0][3:]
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
    subprocess.run(["./Allclean"], cwd=case, check=True, capture_output=True)
    proc = subprocess.run(["./Allrun"], cwd=case, capture_output=True, text=True)
    log = " ".join(open(os.path.join(case, "log.icoUncoupledKinematicParcelFoam")).read().split())
    assert "FOAM FATAL IO ERROR" in log
    assert "patchInteractionModel = standardWallInteraction" in log
    assert "use patchInteractionModel cohesiveHardSphere" in log


def test_cloud_refuses_an_override_of_no_wall_patch(tmp_path):
    case = wall_case(str(tmp_path / "typo"), (0.1, -0.3), 1e-4, 1e-5, 1e-4,
                     walls=walls_with(patches={"wals": {"e": 0.5}}))
    subprocess.run(["./Allclean"], cwd=case, check=True, capture_output=True)
    subprocess.run(["./Allrun"], cwd=case, capture_output=True, text=True)
    log = " ".join(open(os.path.join(case, "log.icoUncoupledKinematicParcelFoam")).read().split())
    assert "Bad entry 'wals'" in log and "the wall patches are" in log


# ------------------------------------------------------------- rough walls

def rough_walls(sigma, seed=1):
    """An elastic, frictionless, cohesionless rough wall: what the rebound
    direction does is the virtual wall's tilt alone."""
    return walls_with(cohesion="none", e=1.0, f=0.0, roughness=sigma, seed=str(seed))


def rough_run(alpha, sigma, n=4000, seed=1):
    """n particles meeting a wall below at the impact angle alpha [deg]
    (moving along +x): the tilts (gamma1 in the plane of impact, gamma2
    across it) of the first virtual wall [rad] and the results."""
    a = math.radians(alpha)
    hits = [cc.wall_hit(10e-6, DOWN, (0.1 * math.cos(a), -0.1 * math.sin(a), 0))] * n
    results = cc.run_walls(pair_coeffs(rough_walls(sigma, seed)), hits)
    nw = np.array([r["nWall"] for r in results])
    normal = nw @ np.array(DOWN)
    return (np.arctan(nw[:, 0] / normal), np.arctan(nw[:, 2] / normal), results)


def test_rough_wall_tilts_and_rebound_for_a_small_deviation():
    """Steep impact (30 deg, 2 deg roughness): no shadow; both tilts are
    normal with the given deviation (mean within 4 standard errors, the
    deviation within 4 of its own), and the elastic rebound angle spreads
    by twice it (5%, the small-angle closed form alpha + 2 gamma1)."""
    sigma = math.radians(2)
    n = 4000
    g1, g2, results = rough_run(30, 2, n)
    for g in (g1, g2):
        assert abs(g.mean()) < 4 * sigma / math.sqrt(n)
        assert abs(g.std() - sigma) < 4 * sigma / math.sqrt(2 * n)
    U = np.array([r["U"] for r in results])
    rebound = np.arcsin(U[:, 1] / np.linalg.norm(U, axis=1))
    assert abs(rebound.mean() - math.radians(30)) < 4 * 2 * sigma / math.sqrt(n) + sigma**2
    assert rebound.std() == pytest.approx(2 * sigma, rel=0.05)
    np.testing.assert_allclose(np.linalg.norm(U, axis=1), 0.1, rtol=1e-12)


def test_rough_wall_shadow_effect_truncates_the_tilts():
    """Grazing impact (2 deg, 5 deg roughness): the virtual walls the
    particle cannot see (gamma1 below -2 deg) are redrawn, so gamma1 is the
    normal distribution truncated there: its mean sigma phi(a)/Phi(a) and
    deviation sigma sqrt(1 - a phi/Phi - (phi/Phi)^2), a = alpha/sigma."""
    alpha, sigma, n = math.radians(2), math.radians(5), 4000
    g1, g2, results = rough_run(2, 5, n)
    a = alpha / sigma
    phi = math.exp(-a * a / 2) / math.sqrt(2 * math.pi)
    Phi = 0.5 * (1 + math.erf(a / math.sqrt(2)))
    mean = sigma * phi / Phi
    std = sigma * math.sqrt(1 - a * phi / Phi - (phi / Phi) ** 2)
    assert g1.min() > -alpha
    assert abs(g1.mean() - mean) < 4 * std / math.sqrt(n)
    assert abs(g1.std() - std) < 4 * std / math.sqrt(2 * n)
    # The lateral tilt does not change what the particle sees
    assert abs(g2.std() - sigma) < 4 * sigma / math.sqrt(2 * n)
    # Every particle leaves the real wall (another virtual wall at once
    # when the first leaves it approaching)
    U = np.array([r["U"] for r in results])
    assert (U[:, 1] > 0).all()


def test_rough_wall_is_reproducible_from_its_seed():
    one = rough_run(10, 3, 50, seed=5)[0]
    np.testing.assert_array_equal(one, rough_run(10, 3, 50, seed=5)[0])
    assert not np.array_equal(one, rough_run(10, 3, 50, seed=6)[0])


@pytest.mark.parametrize("key", ["d", "rho"])
def test_wall_hit_size_and_density_positive(key):
    hit = cc.wall_hit(10e-6, DOWN, (0, -0.1, 0))
    hit[key] = 0.0
    with pytest.raises(cc.CalculatorError) as info:
        cc.run_walls(pair_coeffs(), [hit], material=MATERIAL)
    msg = " ".join(info.value.stderr.split())
    assert f"Bad value of keyword '{key}'" in msg and "wallHits/0" in msg
    assert "outside the allowed range (0, inf)" in msg


def test_rough_wall_needs_a_seed():
    walls = rough_walls(3)
    del walls["seed"]
    assert "needs the keyword 'seed'" in error_of(pair_coeffs(walls))


def rough_wall_gas(directory, steps, dt):
    """Six spheres of 10 um on both sides of x = L/2 (where simple (2 1 1)
    cuts the box), moving at 3 to 6 cm/s towards the walls at y = 0 and
    y = L (cyclic in x) at assorted angles, apart: rough (5 deg), adhesive,
    frictional walls; about the critical speed, so that some bounce and
    some are captured. They never meet: two held by a wall would make an
    agglomerate whose centre of mass is less than its radius from it."""
    spheres = [(-150e-6, 30e-6, 0.03, -0.04), (-60e-6, 20e-6, 0.02, -0.05),
               (80e-6, 25e-6, 0.01, -0.06), (160e-6, 40e-6, 0.03, -0.03),
               (-100e-6, -30e-6, 0.02, 0.05), (120e-6, -25e-6, -0.01, 0.04)]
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
