# SPDX-License-Identifier: GPL-3.0-or-later
"""cohesion hertzDMT through the calculator cohesiveCollide, against resolved
Hertz-DMT contacts integrated in Python.

Two references: scripts/resolvedContact.py, the resolved contact in SI units
by fixed-step RK4 with its own damping tuned to e (Tsuji's alpha on (4/3) E*
sqrt(r*) rather than on the tangent stiffness), independent of the law's
reduced units; and reference_hertz_dmt.py, the law's reduced contact
re-implemented, to check its damping, critical speed and table to their own
accuracy.

Tolerances: the issue's, critical speed within 0.5% and effective restitution
within 0.005 from 0.3 to 30 times the critical speed, never above e (the two
agree to ~1e-5, the RK4 reference's accuracy); the log's six digits (1e-5);
the table's logged interpolation error, which the re-implementation must find
again at the table's midpoints (within 5%: the two integrate to ~1e-9);
conservation and the paper's friction law to the 1e-10..1e-13 of test_law.py.
"""
import copy
import math
import os
import re
import subprocess
import sys

import numpy as np
import pytest

from cohesivehs import calculator as cc
from cohesivehs import materials
from cohesivehs.theory import contact as rc
from cohesivehs.theory import hard_sphere as hs

from support import reference_hertz_dmt as ref
from support import reference_law
from support.hertz_dmt import NUMBER, PAIR, dmt, pair_types
from test_law import (angular_momentum_before, angular_momentum_scale, assert_vec_close,
                      masses, momentum_after, random_pairs)

E = PAIR.e
SCRIPTS = os.path.join(os.path.dirname(__file__), "..", "..", "scripts")


def head_on(v, pair=PAIR):
    return rc.head_on(pair, v)


def e_eff(r, p):
    """-n.G/n.G0 of a bounce; 0 for an agglomerate."""
    if r["outcome"] == "agglomerate":
        return 0.0
    n = p["x2"] - p["x1"]
    n /= np.linalg.norm(n)
    return -(n @ (r["U1"] - r["U2"])) / (n @ (p["U1"] - p["U2"]))


def construction(log):
    m = re.search(r"hertzDMT: alpha = %s .*critical reduced approach speed %s;.*"
                  r"interpolation error %s" % (NUMBER, NUMBER, NUMBER), log)
    assert m, log
    return tuple(float(g) for g in m.groups())


@pytest.fixture(scope="module")
def logged():
    """alpha, critical reduced speed and table error of the default law."""
    return construction(cc.run(dmt(), [head_on(0.1)], log=True)[1])


@pytest.fixture(scope="module")
def reduced():
    """The re-implementation's alpha and critical reduced speed."""
    alpha = ref.damping_for(E)
    return alpha, ref.sticking_speed(alpha)


@pytest.fixture(scope="module")
def resolved_crit():
    """The SI-unit resolved contact's critical speed of the 10 um pair."""
    return rc.critical_speed(PAIR, rc.tuned_alpha(PAIR))


def speed_unit(pair=PAIR):
    return ref.speed_unit(pair.mEff, pair.rEff, pair.A, pair.E, pair.nu, pair.Dc)


# ------------------------------------------------- damping and the critical speed

def test_damping_and_critical_speed_against_the_reduced_contact(logged, reduced):
    alpha, v_crit, bound = logged
    assert alpha == pytest.approx(reduced[0], rel=1e-5)
    assert v_crit == pytest.approx(reduced[1], rel=1e-5)
    # The resolved reference's alpha is on (4/3) E* sqrt(r* delta), the
    # law's on the tangent stiffness 2 E* sqrt(r* delta): sqrt(3/2) apart
    assert rc.tuned_alpha(PAIR) == pytest.approx(alpha * math.sqrt(1.5), rel=1e-4)
    assert 0 < bound < 1e-5


OTHER = rc.Pair(d1=15e-6, d2=6e-6, rho1=2200.0, rho2=7800.0, E=2e11, nu=0.3, A=4e-19,
                Dc=3e-10, e=0.7)


@pytest.mark.parametrize("pair", [PAIR, OTHER], ids=["quartz 10-10 um", "mixed"])
def test_critical_speed_against_the_resolved_contact(pair, resolved_crit):
    """Within 0.5% (the issue's); the reduced scaling carries it to any pair."""
    v_resolved = resolved_crit if pair is PAIR else \
        rc.critical_speed(pair, rc.tuned_alpha(pair))
    coeffs = dmt(pair)
    v_sweep, width = cc.critical_speed_sweep(coeffs, pair.d1, pair.d2, pair.rho1, pair.rho2)
    assert abs(v_sweep / v_resolved - 1) < 5e-3
    # It is the logged critical reduced speed in the pair's speed unit
    _, log = cc.run(coeffs, [head_on(0.1, pair)], log=True)
    (_, _, v_logged), = pair_types(log)
    alpha, v_crit, _ = construction(log)
    assert v_logged == pytest.approx(v_sweep, rel=1e-5)
    assert v_crit * speed_unit(pair) == pytest.approx(v_sweep, rel=1e-5)
    assert width < 1e-6 * v_sweep


def test_critical_speed_of_quartz_below_hamaker_contacts(resolved_crit):
    """2.35 cm/s (validation/results) against hamakerContact's 5.22 cm/s."""
    v = cc.critical_speed_sweep(dmt(), PAIR.d1, PAIR.d2)[0]
    assert v == pytest.approx(0.02348, rel=1e-3)
    assert hs.critical_speed(PAIR.d1, PAIR.d2) == pytest.approx(0.0522, rel=1e-3)


# ------------------------------------------------------- effective restitution

def test_restitution_against_the_resolved_contact(resolved_crit):
    """From 0.3 to 30 times the critical speed: the same outcome, e_eff
    within 0.005 (the issue's), never above e."""
    speeds = resolved_crit * np.logspace(np.log10(0.3), np.log10(30), 15)
    results = cc.run(dmt(), [head_on(v) for v in speeds])
    for v, r in zip(speeds, results):
        contact = rc.collide(PAIR, v, rc.tuned_alpha(PAIR))
        assert r["outcome"] == contact.outcome, v
        assert abs(e_eff(r, head_on(v)) - contact.e_eff) < 0.005, v
        assert e_eff(r, head_on(v)) < E
        assert r["repeats"] == 0 and r["Jnc"] >= 0


def test_restitution_never_above_e_and_rising_with_speed():
    """1e-4 to 1e4 m/s, beyond the table (1e4 times the critical speed, 235 m/s)."""
    speeds = np.logspace(-4, 4, 241)
    results = cc.run(dmt(), [head_on(v) for v in speeds])
    e = np.array([e_eff(r, head_on(v)) for v, r in zip(speeds, results)])
    outcomes = [r["outcome"] for r in results]
    k = outcomes.index("bounce")
    assert set(outcomes[:k]) == {"agglomerate"} and set(outcomes[k:]) == {"bounce"}
    assert np.all(e < E) and np.all(np.diff(e) >= 0)
    assert all(r["Jnc"] >= 0 for r in results)
    assert E - e[-1] < 1e-6


def test_table_error_at_its_midpoints(logged, reduced):
    """The logged interpolation error is found again by direct integration at
    the table's midpoints (where it is largest), within 5%."""
    bound = logged[2]
    V = speed_unit()
    alpha, v_crit = reduced
    mids = ref.table_midpoints(v_crit)
    results = cc.run(dmt(), [head_on(v * V) for v in mids])
    errors = [abs(e_eff(r, head_on(v * V)) - ref.restitution(v, alpha))
              for v, r in zip(mids, results)]
    assert max(errors) == pytest.approx(bound, rel=0.05)
    assert int(np.argmax(errors)) == 0        # next to the critical speed


def test_beyond_the_table(logged, reduced):
    """The deficit e - e_eff continued as v^(-6/5) past 1e4 critical speeds."""
    bound = logged[2]
    alpha, v_crit = reduced
    V = speed_unit()
    for k in (1.5, 10.0, 100.0):
        v = k * ref.TABLE_SPAN * v_crit
        (r,) = cc.run(dmt(), [head_on(v * V)])
        assert abs(e_eff(r, head_on(v * V)) - ref.restitution(v, alpha)) <= bound


# ------------------------------------------------------ sticking and repeats

def test_a_stick_cancels_the_repulsion_and_agglomerates(resolved_crit):
    for v in resolved_crit * np.array([0.01, 0.5, 0.99]):
        (r,) = cc.run(dmt(), [head_on(v)])
        assert r["outcome"] == "agglomerate" and r["repeats"] == 0
        assert r["Jnc"] == pytest.approx(-r["Jna"], rel=1e-15)
        # Without agglomeration the pair keeps its normal approach (Jn = 0)
        (off,) = cc.run(dmt(agglomeration="off"), [head_on(v)])
        assert off["outcome"] == "bounce"
        assert (off["U1"] - off["U2"])[0] == pytest.approx(v, rel=1e-12)


def oblique(v_normal, v_tangential, spin=(0, 0, 0), d1=10e-6, d2=10e-6):
    return cc.pair_at_contact(d1, d2, (1, 0, 0), (v_normal, v_tangential, 0), (0, 0, 0),
                              omega1=spin)


def test_oblique_bounce_departs_as_head_on_without_repeats(resolved_crit):
    """Normal outcome as head-on, whatever the slip: separating at once."""
    rng = np.random.default_rng(3)
    pairs, heads = [], []
    for _ in range(40):
        vn = resolved_crit * 10 ** rng.uniform(0.01, 2)
        spin = rng.normal(size=3) * vn / 5e-6
        pairs.append(oblique(vn, vn * rng.uniform(0, 20), spin))
        heads.append(head_on(vn))
    regimes = set()
    for p, h, r, s in zip(pairs, heads, cc.run(dmt(), pairs), cc.run(dmt(), heads)):
        assert r["outcome"] == "bounce" and r["repeats"] == 0
        assert e_eff(r, p) == pytest.approx(e_eff(s, h), rel=1e-12)
        assert r["Jnc"] == pytest.approx(s["Jnc"], rel=1e-12)
        regimes.add(r["regime"])
    assert regimes == {"slide", "stick"}


def test_tangential_by_the_papers_friction_law_with_the_cohesive_load():
    """With frictionLoad hardSphere the calculator's whole collision is the
    paper's law (reference_law.py) with the Jn,c it got from hertzDMT: Eq. 7
    with the cohesive load (the resolved load: test_friction_load.py)."""
    rng = np.random.default_rng(5)
    pairs = random_pairs(rng, 60)
    outcomes = set()
    for p, r in zip(pairs, cc.run(dmt(frictionLoad="hardSphere"), pairs)):
        if r["repeats"]:
            continue
        given = dmt(cohesion="constantImpulse", constantImpulseCoeffs={"Jnc": r["Jnc"]})
        e = reference_law.collide(given, p)
        outcomes.add((r["outcome"], r["regime"]))
        assert (r["outcome"], r["regime"]) == (e["outcome"], e["regime"])
        assert r["Jt"] == pytest.approx(e["Jt"], rel=1e-10, abs=1e-12 * abs(e["Jna"]))
        if r["outcome"] == "bounce":
            v = np.linalg.norm(p["U1"]) + np.linalg.norm(p["U2"])
            assert_vec_close(r["U1"], e["U1"], 1e-10, v)
            assert_vec_close(r["omega2"], e["omega2"], 1e-10, v / p["d2"])
    assert len(outcomes) >= 3


def test_sliding_capture_repeats_until_it_sticks(resolved_crit):
    """On the hard sphere's load (frictionLoad hardSphere), under the
    paper's Eq. 21 a sliding pair that sticks normally repeats at its
    approach speed, each repeat taking 7 f (1 + e) n.G0 of slip, then
    sticks and agglomerates as with Eq. 20 alone; without friction the slip
    never goes and the cap agglomerates it."""
    vn = 0.5 * resolved_crit
    p = oblique(vn, 8 * vn)
    (paper,) = cc.run(dmt(frictionLoad="hardSphere"), [p])
    (none,) = cc.run(dmt(frictionLoad="hardSphere", tangentialCriterion="none"), [p])
    assert paper["regime"] == "slide" and paper["outcome"] == "agglomerate"
    # slip 8 vn, 2.0 vn taken per sliding exchange: three slide, the fourth sticks
    assert paper["repeats"] == math.ceil(8 / (7 * 0.15 * (1 + E))) - 1
    np.testing.assert_allclose(paper["U"], none["U"], rtol=1e-14)
    (frictionless,) = cc.run(dmt(f=0.0), [p])
    assert frictionless["outcome"] == "agglomerate"
    assert frictionless["repeats"] == reference_law.MAX_REPEATS


@pytest.mark.parametrize("option", [{}, {"agglomeration": "off"}, {"tangentialCriterion": "none"}])
def test_momentum_exact_and_angular_momentum_of_bounces(option):
    pairs = random_pairs(np.random.default_rng(7), 60)
    bounces = 0
    for p, r in zip(pairs, cc.run(dmt(**option), pairs)):
        m1, m2 = masses(p)
        scale = m1 * np.linalg.norm(p["U1"]) + m2 * np.linalg.norm(p["U2"])
        assert_vec_close(momentum_after(p, r), m1 * p["U1"] + m2 * p["U2"], 1e-13, scale)
        if r["outcome"] == "bounce":
            bounces += 1
            I1, I2 = 0.4 * m1 * (p["d1"] / 2) ** 2, 0.4 * m2 * (p["d2"] / 2) ** 2
            after = (np.cross(p["x1"], m1 * r["U1"]) + I1 * r["omega1"]
                     + np.cross(p["x2"], m2 * r["U2"]) + I2 * r["omega2"])
            assert_vec_close(after, angular_momentum_before(p), 1e-12,
                             angular_momentum_scale(p))
    assert bounces > 10


@pytest.mark.parametrize("change, why", [({"A": 0.0}, "no adhesion"),
                                          ({"e": 1.0}, "no damping")])
def test_without_adhesion_or_damping_every_pair_departs_at_e(change, why):
    pairs = [head_on(v) for v in (1e-3, 0.02, 1.0)]
    results, log = cc.run(dmt(**change), pairs, log=True)
    assert why in log
    e = change.get("e", E)
    for p, r in zip(pairs, results):
        assert r["Jnc"] == 0 and r["outcome"] == "bounce"
        assert e_eff(r, p) == pytest.approx(e, rel=1e-14)


# -------------------------------------------------------------- Tabor parameter

def test_tabor_parameter_reported_once_per_pair_type_and_warned():
    """mu = 1.02 for two 10 um quartz spheres: outside DMT's range (> 0.1),
    one warning per pair type; A = 1e-21 brings them to 0.05, no warning."""
    sizes = [(10e-6, 10e-6), (15e-6, 10e-6), (10e-6, 10e-6), (10e-6, 15e-6), (10e-6, 10e-6)]
    for A, warned in ((1e-19, True), (1e-21, False)):
        pairs = [cc.pair_at_contact(d1, d2, (1, 0, 0), (0.1, 0, 0), (0, 0, 0))
                 for d1, d2 in sizes]
        _, log = cc.run(dmt(A=A), pairs, log=True)
        types = pair_types(log)
        assert len(types) == 2
        for (rEff, mu, _), (d1, d2) in zip(types, sizes):
            r_star = materials.effective_properties(d1, d2, materials.RHO, materials.RHO)[1]
            assert rEff == pytest.approx(r_star, rel=1e-5)
            assert mu == pytest.approx(hs.tabor_parameter(rEff, A, PAIR.E, PAIR.nu),
                                       rel=1e-5)
            assert (mu > 0.1) == warned
        # A FOAM Warning from the law for each type outside the range
        assert log.count("tabulatedContact::report") == (2 if warned else 0)
        assert log.count("outside DMT's range") == (2 if warned else 0)
    assert hs.tabor_parameter(PAIR.rEff, PAIR.A, PAIR.E, PAIR.nu) == pytest.approx(1.02, abs=0.01)


# ------------------------------------ the regime map, the channel (the cloud: cloud/)

def test_regime_map_takes_hertz_dmt(tmp_path, resolved_crit):
    png = tmp_path / "map.png"
    out = subprocess.run(
        [sys.executable, os.path.join(SCRIPTS, "regimeMap.py"), "--cohesion", "hertzDMT",
         "--resolution", "12", "-o", str(png)],
        capture_output=True, text=True, check=True).stdout
    m = re.search(r"sweep %s m/s .*resolved contact %s m/s" % (NUMBER, NUMBER), out)
    sweep, resolved = float(m.group(1)), float(m.group(2))
    assert resolved == pytest.approx(resolved_crit, rel=1e-8)
    assert abs(sweep / resolved - 1) < 5e-3
    assert "largest effective normal restitution 0.8" in out       # below e
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_channel_takes_hertz_dmt(tmp_path):
    from support.channel import case_setup, entries, expand, tutorial_copy
    dest = tutorial_copy(tmp_path)
    assert case_setup(dest, "-quiet", "-cohesion", "hertzDMT", "-A", "2e-19").returncode == 0
    cloud = expand(dest / "particles", "constant/kinematicCloudProperties")
    assert entries(cloud, "cohesiveHardSphereCoeffs")["cohesion"] == "hertzDMT"
    law = entries(cloud, "hertzDMTCoeffs")
    assert {k: float(v) for k, v in law.items()} == {"A": 2e-19, "E": 7e10, "nu": 0.16}
    proc = case_setup(dest, "-cohesion", "hertzDMT", "-e", "0")
    assert proc.returncode == 2 and "needs e > 0" in proc.stderr


def test_coefficients_default_and_copy():
    """Dc defaults to 2e-10; the paper's coefficients are not changed."""
    c = dmt()
    before = copy.deepcopy(c)
    del c["hertzDMTCoeffs"]["Dc"]
    (a,), (b,) = cc.run(c, [head_on(0.05)]), cc.run(before, [head_on(0.05)])
    assert a["Jnc"] == b["Jnc"]
    assert materials.PAPER_COEFFS["cohesion"] == "hamakerContact"
