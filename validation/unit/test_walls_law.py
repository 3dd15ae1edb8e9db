"""The particle-wall law (cohesiveHardSphereWallLaw) through the calculator:
against closed forms (head-on restitution, the critical wall-sticking speed
of the pair formula with m* = m, r* = r, Crowe et al.'s oblique slide and
stick) and the independent implementation (reference_law.collide_wall); its
bad inputs; the rough walls' tilts. In the cloud: cloud/test_walls_cloud.py
and parallel/test_walls_parallel.py.

Tolerances: as test_law.py (1e-14 for one or two operations, 1e-10 against
the independent implementation).
"""
import math

import numpy as np
import pytest

from cohesivehs import calculator as cc
from cohesivehs import materials
from cohesivehs.theory import hard_sphere as hs

from support import reference_law as ref
from support.cloud import D
from support.walls import DOWN, MATERIAL, pair_coeffs, walls_with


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
    ("A", -1e-19, "0 or [1e-25, 1e-16]"), ("E", 0.0, "[1000, 1e+13]"), ("nu", 0.5, "(-1, 0.5)"),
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
