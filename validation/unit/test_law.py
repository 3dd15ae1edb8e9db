"""The cohesive hard-sphere law, through the calculator cohesiveCollide,
against closed forms, conservation laws and an independent Python
implementation (reference_law.py).

Tolerances: the calculator prints 17 significant digits, so quantities it
computes in one or two operations agree with exact arithmetic to ~1e-15
relative; sums of terms of different size (momentum, angular momentum) are
checked to 1e-12 of the terms' magnitude; the independent implementation,
which uses other but algebraically equal formulas, to 1e-10.
"""
import copy
import math

import numpy as np
import pytest

from cohesivehs import calculator as cc
from cohesivehs import materials
from cohesivehs.theory import hard_sphere as hs

from support import reference_law as ref

PAPER = materials.PAPER_COEFFS
S45 = math.sqrt(0.5)


def coeffs(**changes):
    c = copy.deepcopy(PAPER)
    for key, value in changes.items():
        if key in ("A", "E", "nu", "Dc", "Ct"):
            c["hamakerContactCoeffs"][key] = value
        elif key == "Jnc":
            c["constantImpulseCoeffs"]["Jnc"] = value
        else:
            c[key] = value
    return c


NO_COHESION = coeffs(cohesion="none")


def masses(p):
    return materials.sphere_mass(p["d1"], p["rho1"]), materials.sphere_mass(p["d2"], p["rho2"])


def inertias(p):
    m1, m2 = masses(p)
    return 0.4 * m1 * (p["d1"] / 2) ** 2, 0.4 * m2 * (p["d2"] / 2) ** 2


def normal(p):
    d = p["x2"] - p["x1"]
    return d / np.linalg.norm(d)


def random_pairs(rng, count, spin=True):
    """Approaching pairs at contact of assorted sizes, densities, speeds and
    spins, in arbitrary 3-D orientation."""
    pairs = []
    for _ in range(count):
        d1, d2 = rng.uniform(2e-6, 50e-6, 2)
        n = rng.normal(size=3)
        n /= np.linalg.norm(n)
        speed = 10 ** rng.uniform(-3, 0)
        U1 = rng.normal(size=3) * speed + rng.normal(size=3)
        U2 = rng.normal(size=3) * speed + U1 - speed * 2 * n * rng.uniform(0.05, 1)
        if n @ (U1 - U2) <= 0:
            U1, U2 = U2, U1
        w = (speed / 2e-5) if spin else 0.0
        pairs.append(cc.pair_at_contact(
            d1, d2, n, U1, U2,
            omega1=rng.normal(size=3) * w, omega2=rng.normal(size=3) * w,
            rho1=rng.uniform(1000, 8000), rho2=rng.uniform(1000, 8000),
            x1=rng.normal(size=3) * 1e-3))
    return pairs


def momentum_after(p, r):
    m1, m2 = masses(p)
    if r["outcome"] == "bounce":
        return m1 * r["U1"] + m2 * r["U2"]
    return (m1 + m2) * r["U"]


def angular_momentum_before(p):
    m1, m2 = masses(p)
    I1, I2 = inertias(p)
    return (np.cross(p["x1"], m1 * p["U1"]) + I1 * p["omega1"]
            + np.cross(p["x2"], m2 * p["U2"]) + I2 * p["omega2"])


def angular_momentum_scale(p):
    m1, m2 = masses(p)
    I1, I2 = inertias(p)
    return (np.linalg.norm(p["x1"]) * m1 * np.linalg.norm(p["U1"])
            + np.linalg.norm(p["x2"]) * m2 * np.linalg.norm(p["U2"])
            + I1 * np.linalg.norm(p["omega1"]) + I2 * np.linalg.norm(p["omega2"])
            + (m1 + m2) * (p["d1"] + p["d2"]) * np.linalg.norm(p["U1"] - p["U2"]))


def kinetic_energy(m1, m2, I1, I2, U1, U2, w1, w2):
    return 0.5 * (m1 * U1 @ U1 + m2 * U2 @ U2 + I1 * w1 @ w1 + I2 * w2 @ w2)


def assert_vec_close(a, b, rel, scale):
    assert np.linalg.norm(np.asarray(a) - np.asarray(b)) <= rel * scale, (a, b)


# ---------------------------------------------------------------- conservation

OPTION_SETS = [
    coeffs(),
    coeffs(tangentialCriterion="none"),
    coeffs(agglomerateInertia="tensor"),
    coeffs(agglomeration="off"),
    coeffs(cohesion="none", e=0.5, f=0.4),
    coeffs(cohesion="constantImpulse", Jnc=1e-13, e=0.3),
    coeffs(Ct=2.87, e=1.0, f=0.0),
]


@pytest.mark.parametrize("c", OPTION_SETS, ids=range(len(OPTION_SETS)))
def test_linear_momentum_is_exact(c):
    pairs = random_pairs(np.random.default_rng(1), 60)
    for p, r in zip(pairs, cc.run(c, pairs)):
        m1, m2 = masses(p)
        before = m1 * p["U1"] + m2 * p["U2"]
        scale = m1 * np.linalg.norm(p["U1"]) + m2 * np.linalg.norm(p["U2"])
        assert_vec_close(momentum_after(p, r), before, 1e-13, scale)


@pytest.mark.parametrize("c", OPTION_SETS, ids=range(len(OPTION_SETS)))
def test_angular_momentum_about_origin_for_bounces(c):
    pairs = random_pairs(np.random.default_rng(2), 60)
    bounces = 0
    for p, r in zip(pairs, cc.run(c, pairs)):
        if r["outcome"] != "bounce":
            continue
        bounces += 1
        m1, m2 = masses(p)
        I1, I2 = inertias(p)
        after = (np.cross(p["x1"], m1 * r["U1"]) + I1 * r["omega1"]
                 + np.cross(p["x2"], m2 * r["U2"]) + I2 * r["omega2"])
        assert_vec_close(after, angular_momentum_before(p), 1e-12,
                         angular_momentum_scale(p))
    assert bounces > 10


def test_kinetic_energy_never_rises_without_cohesion():
    rng = np.random.default_rng(3)
    for e, f in [(1.0, 0.0), (1.0, 0.5), (0.9, 0.15), (0.0, 1.0), (0.5, 5.0)]:
        pairs = random_pairs(rng, 50)
        for p, r in zip(pairs, cc.run(coeffs(cohesion="none", e=e, f=f), pairs)):
            m1, m2 = masses(p)
            I1, I2 = inertias(p)
            before = kinetic_energy(m1, m2, I1, I2, p["U1"], p["U2"],
                                    p["omega1"], p["omega2"])
            after = kinetic_energy(m1, m2, I1, I2, r["U1"], r["U2"],
                                   r["omega1"], r["omega2"])
            assert r["outcome"] == "bounce"
            assert after <= before * (1 + 1e-13)
            if e == 1.0 and f == 0.0:
                assert after == pytest.approx(before, rel=1e-12)


# ------------------------------------------------------------- closed forms

@pytest.mark.parametrize("e", [0.0, 0.3, 0.9, 1.0])
def test_classic_limit_head_on_restitution_is_e(e):
    p = cc.pair_at_contact(10e-6, 20e-6, (0, 1, 0), (0.3, 0.5, 0), (0.3, -0.2, 0))
    for law in (coeffs(cohesion="none", e=e),
                coeffs(cohesion="none", e=e, f=0.0),
                coeffs(cohesion="constantImpulse", Jnc=0.0, e=e)):
        (r,) = cc.run(law, [p])
        n = normal(p)
        nG0 = n @ (p["U1"] - p["U2"])
        nG = n @ (r["U1"] - r["U2"])
        assert r["outcome"] == "bounce" and r["Jnc"] == 0
        assert nG == pytest.approx(-e * nG0, abs=1e-14 * nG0)
        # Head-on without spin: no slip, so no tangential impulse, no spin,
        # and the regime is stick (also when f = 0 makes both Jt candidates 0)
        assert r["Jt"] == 0 and r["regime"] == "stick"
        assert np.all(r["omega1"] == 0) and np.all(r["omega2"] == 0)


@pytest.mark.parametrize("Jnc", [0.0, 2e-14])
def test_both_sides_of_the_slide_stick_boundary(Jnc):
    e, f, vn = 0.9, 0.15, 0.2
    d1, d2 = 12e-6, 8e-6
    m1, m2 = materials.sphere_mass(d1, materials.RHO), materials.sphere_mass(d2, materials.RHO)
    mEff = m1 * m2 / (m1 + m2)
    # Eq. 9 with Eq. 7: slide when f(m*(1+e)vn + Jnc) < (2/7) m* |Gct0|
    boundary = 3.5 * f * ((1 + e) * vn + Jnc / mEff)
    law = coeffs(cohesion="constantImpulse", Jnc=Jnc, e=e, f=f, agglomeration="off")
    for factor, regime in [(1 - 1e-6, "stick"), (1 + 1e-6, "slide")]:
        vt = factor * boundary
        p = cc.pair_at_contact(d1, d2, (1, 0, 0), (vn, vt, 0), (0, 0, 0))
        (r,) = cc.run(law, [p])
        assert r["regime"] == regime
        Jt = (-f * (mEff * (1 + e) * vn + Jnc) if regime == "slide"
              else -(2 / 7) * mEff * vt)
        assert r["Jt"] == pytest.approx(Jt, rel=1e-14)
        # Sticking leaves the contact point without slip; sliding keeps some
        slip = (r["U1"] - r["U2"])[1] + d1 / 2 * r["omega1"][2] + d2 / 2 * r["omega2"][2]
        if regime == "stick":
            assert abs(slip) <= 1e-12 * vt
        else:
            assert slip > 0


def test_cohesive_impulse_scales_as_approach_speed_to_minus_one_fifth():
    speeds = np.logspace(-3, 0, 13)
    d1, d2 = 10e-6, 14e-6
    pairs = [cc.pair_at_contact(d1, d2, (0, 0, 1), (0, 0, v), (0, 0, 0)) for v in speeds]
    results = cc.run(coeffs(agglomeration="off"), pairs)
    Jnc = np.array([r["Jnc"] for r in results])
    slope = np.polyfit(np.log(speeds), np.log(Jnc), 1)[0]
    assert slope == pytest.approx(-0.2, abs=1e-12)
    # Eq. 31 with the paper's numbers: 0.238 = Ct/6 = 1.43/6
    h = PAPER["hamakerContactCoeffs"]
    mEff, rEff = materials.effective_properties(d1, d2, materials.RHO, materials.RHO)
    EEff = h["E"] / (2 * (1 - h["nu"] ** 2))
    eq31 = (1.43 / 6) * (mEff**2 / (EEff**2 * speeds)) ** 0.2 * h["A"] * rEff**0.8 / 2e-10**2
    np.testing.assert_allclose(Jnc, eq31, rtol=1e-14)
    tc = np.array([r["tc"] for r in results])
    np.testing.assert_allclose(tc, 1.43 * (mEff**2 / (EEff**2 * rEff * speeds)) ** 0.2,
                               rtol=1e-14)


def test_contact_time_coefficient_and_defaults():
    p = cc.pair_at_contact(10e-6, 10e-6, (1, 0, 0), (0.2, 0, 0), (0, 0, 0))
    default = coeffs()
    del default["hamakerContactCoeffs"]["Dc"], default["hamakerContactCoeffs"]["Ct"]
    (r_default,) = cc.run(default, [p])
    (r_paper,) = cc.run(coeffs(), [p])
    (r_johnson,) = cc.run(coeffs(Ct=2.87), [p])
    (r_dc,) = cc.run(coeffs(Dc=4e-10), [p])
    assert r_default["Jnc"] == r_paper["Jnc"]
    assert r_johnson["Jnc"] == pytest.approx(r_paper["Jnc"] * 2.87 / 1.43, rel=1e-14)
    assert r_dc["Jnc"] == pytest.approx(r_paper["Jnc"] / 4, rel=1e-14)


@pytest.mark.parametrize("d1,d2,expected", [(10e-6, 10e-6, 0.052), (15e-6, 10e-6, 0.047)])
def test_critical_approach_speed_closed_form_against_sweep(d1, d2, expected):
    v_sweep, width = cc.critical_speed_sweep(coeffs(), d1, d2)
    v_closed = hs.critical_speed(d1, d2)
    assert width < 1e-7 * v_closed
    assert v_sweep == pytest.approx(v_closed, rel=1e-6)
    # model.md: about 5.2 cm/s for two 10 um spheres, 4.7 cm/s for Fig. 4's
    assert v_closed == pytest.approx(expected, abs=0.0005)


# ----------------------------------------------------------------- symmetry

def swapped(p):
    q = dict(p)
    for a, b in [("d1", "d2"), ("rho1", "rho2"), ("x1", "x2"), ("U1", "U2"),
                 ("omega1", "omega2")]:
        q[a], q[b] = p[b], p[a]
    return q


@pytest.mark.parametrize("c", OPTION_SETS[:4], ids=range(4))
def test_label_swap_and_galilean_invariance(c):
    pairs = random_pairs(np.random.default_rng(4), 40)
    boost = np.array([0.7, -1.3, 0.4])
    boosted = [dict(p, U1=p["U1"] + boost, U2=p["U2"] + boost) for p in pairs]
    base = cc.run(c, pairs)
    for r, s, b, p in zip(base, cc.run(c, [swapped(p) for p in pairs]),
                          cc.run(c, boosted), pairs):
        v = np.linalg.norm(p["U1"]) + np.linalg.norm(p["U2"]) + np.linalg.norm(boost)
        w = v / min(p["d1"], p["d2"]) + np.linalg.norm(p["omega1"]) + np.linalg.norm(p["omega2"])
        for other in (s, b):
            assert other["outcome"] == r["outcome"] and other["regime"] == r["regime"]
            assert other["repeats"] == r["repeats"]
            for k in ("Jna", "Jnc", "Jt", "tc"):
                assert other[k] == pytest.approx(r[k], rel=1e-9, abs=1e-12 * abs(r["Jna"]))
        if r["outcome"] == "bounce":
            pairs_of_keys = [("U1", "U2", v), ("omega1", "omega2", w)]
            for k1, k2, scale in pairs_of_keys:
                assert_vec_close(s[k1], r[k2], 1e-9, scale)
                assert_vec_close(s[k2], r[k1], 1e-9, scale)
            assert_vec_close(b["U1"], r["U1"] + boost, 1e-9, v)
            assert_vec_close(b["omega1"], r["omega1"], 1e-9, w)
        else:
            for other in (s, b):
                assert_vec_close(other["x"], r["x"], 1e-12, np.linalg.norm(r["x"]))
                assert_vec_close(other["omega"], r["omega"], 1e-9, w)
            assert_vec_close(s["U"], r["U"], 1e-12, v)
            assert_vec_close(b["U"], r["U"] + boost, 1e-12, v)


# -------------------------------------------------------------- agglomerate

def agglomerating_pairs(rng, count):
    """Slow approaches (below the critical speed) with spin, in 3-D."""
    pairs = []
    for _ in range(count):
        d1, d2 = rng.uniform(5e-6, 30e-6, 2)
        n = rng.normal(size=3)
        n /= np.linalg.norm(n)
        vn = rng.uniform(0.05, 0.9) * hs.critical_speed(d1, d2)
        U2 = rng.normal(size=3) * 0.1
        # Some tangential relative velocity too: without it t.G0 is zero up
        # to rounding and Eq. 21 an ill-conditioned tie when f = 0
        Ut = rng.normal(size=3) * 0.02
        U1 = U2 + vn * n + Ut - (Ut @ n) * n
        pairs.append(cc.pair_at_contact(
            d1, d2, n, U1, U2, omega1=rng.normal(size=3) * 300,
            omega2=rng.normal(size=3) * 300, x1=rng.normal(size=3) * 1e-3))
    return pairs


@pytest.mark.parametrize("inertia", ["paper", "tensor"])
def test_agglomerate_mass_volume_momentum_centre(inertia):
    pairs = agglomerating_pairs(np.random.default_rng(5), 40)
    results = cc.run(coeffs(agglomerateInertia=inertia, tangentialCriterion="none"), pairs)
    for p, r in zip(pairs, results):
        assert r["outcome"] == "agglomerate"
        m1, m2 = masses(p)
        M = m1 + m2
        # Volume: d^3 = d1^3 + d2^3; mass is then rho*volume for equal rho
        assert r["d"] ** 3 == pytest.approx(p["d1"] ** 3 + p["d2"] ** 3, rel=1e-14)
        assert materials.sphere_mass(r["d"], materials.RHO) == pytest.approx(M, rel=1e-14)
        assert_vec_close(M * r["U"], m1 * p["U1"] + m2 * p["U2"], 1e-13,
                         m1 * np.linalg.norm(p["U1"]) + m2 * np.linalg.norm(p["U2"]))
        a1 = 0.5 * (p["d1"] + p["d2"]) * m2 / M      # Eq. 24
        assert_vec_close(r["x"], p["x1"] + a1 * normal(p), 1e-14,
                         np.linalg.norm(p["x1"]) + p["d1"])


def dumbbell_inertia(p):
    m1, m2 = masses(p)
    I1, I2 = inertias(p)
    n = normal(p)
    across = I1 + I2 + m1 * m2 / (m1 + m2) * (0.5 * (p["d1"] + p["d2"])) ** 2
    nn = np.outer(n, n)
    return (I1 + I2) * nn + across * (np.eye(3) - nn)


def test_agglomerate_angular_momentum_with_tensor():
    pairs = agglomerating_pairs(np.random.default_rng(6), 40)
    for p, r in zip(pairs, cc.run(coeffs(agglomerateInertia="tensor",
                                         tangentialCriterion="none"), pairs)):
        m1, m2 = masses(p)
        after = np.cross(r["x"], (m1 + m2) * r["U"]) + dumbbell_inertia(p) @ r["omega"]
        assert_vec_close(after, angular_momentum_before(p), 1e-12,
                         angular_momentum_scale(p))


def test_scalar_inertia_is_exact_in_2d_only():
    rng = np.random.default_rng(7)
    pairs = []
    for _ in range(20):
        angle = rng.uniform(0, 2 * np.pi)
        n = (np.cos(angle), np.sin(angle), 0)
        d1, d2 = rng.uniform(5e-6, 30e-6, 2)
        U2 = np.array([*rng.normal(size=2) * 0.1, 0])
        pairs.append(cc.pair_at_contact(
            d1, d2, n, U2 + 0.3 * hs.critical_speed(d1, d2) * np.array(n), U2,
            omega1=(0, 0, rng.normal() * 500), omega2=(0, 0, rng.normal() * 500)))
    law = dict(tangentialCriterion="none")
    paper = cc.run(coeffs(agglomerateInertia="paper", **law), pairs)
    tensor = cc.run(coeffs(agglomerateInertia="tensor", **law), pairs)
    for a, b in zip(paper, tensor):
        assert_vec_close(a["omega"], b["omega"], 1e-14, np.linalg.norm(b["omega"]))
    # Spin about the tie-line: the scalar Eq. 26 inertia is too large there
    p = cc.pair_at_contact(10e-6, 10e-6, (1, 0, 0), (0.01, 0, 0), (0, 0, 0),
                           omega1=(1000, 0, 0), omega2=(1000, 0, 0))
    (a,) = cc.run(coeffs(agglomerateInertia="paper", **law), [p])
    (b,) = cc.run(coeffs(agglomerateInertia="tensor", **law), [p])
    assert b["omega"][0] == pytest.approx(1000, rel=1e-13)
    # across/along = (2 I + m/2 d^2)/(2 I) = 1 + (m/2 d^2)/(0.2 m d^2) = 3.5
    assert a["omega"][0] == pytest.approx(1000 / 3.5, rel=1e-13)


# -------------------------------------------------- the paper reading of Eq. 21

def test_sliding_capture_repeats_until_it_sticks():
    # Oblique impact of two 10 um quartz spheres below the critical normal
    # speed: Eq. 20 holds and the pair slides, so Eq. 21 fails
    p = cc.pair_at_contact(10e-6, 10e-6, (1, 0, 0), (0.04, 0.1, 0), (0, 0, 0))
    (paper,) = cc.run(coeffs(), [p])
    (none,) = cc.run(coeffs(tangentialCriterion="none"), [p])
    expected = ref.collide(coeffs(), p)
    assert paper["regime"] == "slide" and none["regime"] == "slide"
    assert none["outcome"] == "agglomerate" and none["repeats"] == 0
    assert paper["outcome"] == "agglomerate"
    assert paper["repeats"] >= 1 and paper["repeats"] == expected["repeats"]
    # The repeats exchange internal impulses only: the pair's momentum and
    # angular momentum, and so the agglomerate, are those without repeats
    assert paper["Jnc"] > none["Jnc"]
    np.testing.assert_allclose(paper["U"], none["U"], rtol=1e-14)
    np.testing.assert_allclose(paper["omega"], none["omega"], rtol=1e-12)


def test_slow_sliding_capture_can_rebound_on_the_repeat():
    # At 1 cm/s the Hertz-timed Jn,c is so large (Jn,c/m* > (1 + e) n.G0) that
    # the first exchange leaves the pair approaching at 5.6 cm/s, above the
    # critical speed: the repeat sticks and bounces. The model as printed.
    p = cc.pair_at_contact(10e-6, 10e-6, (1, 0, 0), (0.01, 0.05, 0), (0, 0, 0))
    (r,) = cc.run(coeffs(), [p])
    assert r["outcome"] == "bounce" and r["repeats"] == 1
    n = normal(p)
    assert n @ (r["U1"] - r["U2"]) < 0
    assert ref.collide(coeffs(), p)["outcome"] == "bounce"


def test_sliding_pair_never_passes_eq21_without_spin():
    rng = np.random.default_rng(8)
    pairs = []
    for _ in range(50):
        vn = rng.uniform(0.05, 0.95) * hs.critical_speed(10e-6, 10e-6)
        pairs.append(cc.pair_at_contact(10e-6, 10e-6, (1, 0, 0),
                                        (vn, rng.uniform(0.2, 2), 0), (0, 0, 0)))
    single = cc.run(coeffs(agglomeration="off"), pairs)
    assert all(r["regime"] == "slide" for r in single)
    for r, p in zip(cc.run(coeffs(), pairs), pairs):
        assert r["repeats"] >= 1
        assert r["outcome"] == ref.collide(coeffs(), p)["outcome"]


def test_frictionless_sliding_capture_stops_at_the_cap():
    # No friction never stops the slip, a constant Jn,c always recaptures
    p = cc.pair_at_contact(10e-6, 10e-6, (1, 0, 0), (0.01, 0.05, 0), (0, 0, 0))
    (r,) = cc.run(coeffs(f=0.0, cohesion="constantImpulse", Jnc=1e-13), [p])
    assert r["outcome"] == "agglomerate" and r["repeats"] == ref.MAX_REPEATS


# --------------------------------------------- independent implementation

@pytest.mark.parametrize("c", OPTION_SETS, ids=range(len(OPTION_SETS)))
def test_against_independent_implementation(c):
    rng = np.random.default_rng(9)
    pairs = random_pairs(rng, 80) + agglomerating_pairs(rng, 40)
    outcomes = set()
    for p, r in zip(pairs, cc.run(c, pairs)):
        e = ref.collide(c, p)
        outcomes.add((r["outcome"], r["regime"]))
        assert (r["outcome"], r["regime"], r["repeats"]) == \
            (e["outcome"], e["regime"], e["repeats"])
        for k in ("Jna", "Jnc", "Jt", "tc"):
            assert r[k] == pytest.approx(e[k], rel=1e-10, abs=1e-12 * abs(e["Jna"]))
        v = np.linalg.norm(p["U1"]) + np.linalg.norm(p["U2"])
        w = v / min(p["d1"], p["d2"]) + np.linalg.norm(p["omega1"]) + np.linalg.norm(p["omega2"])
        if r["outcome"] == "bounce":
            for k, scale in (("U1", v), ("U2", v), ("omega1", w), ("omega2", w)):
                assert_vec_close(r[k], e[k], 1e-10, scale)
        else:
            assert r["d"] == pytest.approx(e["d"], rel=1e-14)
            assert_vec_close(r["x"], e["x"], 1e-13, np.linalg.norm(e["x"]) + p["d1"])
            assert_vec_close(r["U"], e["U"], 1e-10, v)
            assert_vec_close(r["omega"], e["omega"], 1e-10, w)
    assert len(outcomes) >= 2


# ------------------------------------------------------------ the Fig. 4 pair

def fig4_pair():
    # The collision plane at 45 degrees to x: the normal too
    return cc.pair_at_contact(15e-6, 10e-6, (S45, S45, 0), (0.07, 0, 0), (-0.035, 0, 0))


def test_fig4_without_cohesion_slides_just_and_restitutes_e():
    p = fig4_pair()
    (r,) = cc.run(NO_COHESION, [p])
    m1, m2 = masses(p)
    mEff = m1 * m2 / (m1 + m2)
    n = normal(p)
    nG0 = n @ (p["U1"] - p["U2"])
    slip = np.linalg.norm((p["U1"] - p["U2"]) - nG0 * n)
    assert r["outcome"] == "bounce" and r["regime"] == "slide"
    # f(1 + e) = 0.285 against 2/7 = 0.2857: 0.25% from the boundary
    ratio = 0.15 * mEff * 1.9 * nG0 / ((2 / 7) * mEff * slip)
    assert 1 - ratio == pytest.approx(0.0025, abs=0.0001)
    assert n @ (r["U1"] - r["U2"]) == pytest.approx(-0.9 * nG0, rel=1e-14)


def test_fig4_with_cohesion_bounces_sticking_with_low_restitution():
    p = fig4_pair()
    (r,) = cc.run(coeffs(), [p])
    m1, m2 = masses(p)
    mEff = m1 * m2 / (m1 + m2)
    n = normal(p)
    nG0 = n @ (p["U1"] - p["U2"])
    assert r["Jnc"] < mEff * 0.9 * nG0
    assert r["outcome"] == "bounce" and r["regime"] == "stick"
    e_eff = -(n @ (r["U1"] - r["U2"])) / nG0
    assert e_eff == pytest.approx(0.9 - r["Jnc"] / (mEff * nG0), rel=1e-13)
    assert e_eff < 0.5
