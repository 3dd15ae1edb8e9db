"""cohesion hertzJKR through the calculator against a resolved JKR contact
integrated here (support.reference_hertz_jkr: SI units, fixed-step RK4, the
contact radius by Newton on the JKR overlap; nothing shared with the C++
law's reduced Dormand-Prince integration), and against closed forms.

Tolerances: without damping (e = 1) the law's critical speed is the neck's
work, sqrt(2 W/m*), to 1e-5, and its e_eff sqrt(1 - (vc/v)^2) to 1e-5 (the
table's interpolation error is 5e-5 at its worst); with damping (e = 0.9,
the damping of support.reference_hertz_dmt) the critical speed is the
resolved contact's to 1e-3 and e_eff to 1e-3 (measured 2e-5 and 4e-5; the
issue asks 0.5% and 0.005).
"""
import copy
import math
import re

import numpy as np
import pytest

from cohesivehs import calculator as cc
from cohesivehs import materials

from support import reference_hertz_dmt as ref_dmt
from support import reference_hertz_jkr as ref

D = materials.D
QUARTZ = ref.JKR.of(D, D, materials.RHO, materials.RHO, materials.E, materials.NU,
                    materials.A, materials.DC)
SPEEDS = (1.05, 2.0, 10.0, 100.0)          # over the critical speed


def jkr_coeffs(e, law="hertzJKR"):
    c = copy.deepcopy(materials.PAPER_COEFFS)
    c.update(e=e, cohesion=law)
    c[law + "Coeffs"] = {"A": materials.A, "E": materials.E, "nu": materials.NU}
    return c


def head_on(v):
    return cc.pair_at_contact(D, D, (1, 0, 0), (v, 0, 0), (0, 0, 0))


def e_eff(coeffs, speeds):
    results = cc.run(coeffs, [head_on(v) for v in speeds])
    return [0.0 if r["outcome"] == "agglomerate" else -(r["U1"][0] - r["U2"][0]) / v
            for r, v in zip(results, speeds)]


def test_undamped_contact_sticks_below_the_necks_work():
    """e = 1: no damping, yet the pair sticks below the speed whose energy
    the neck's pull takes from delta = 0 to its breaking point; above it
    the pair departs with what is left, e_eff = sqrt(1 - (vc/v)^2)."""
    coeffs = jkr_coeffs(1.0)
    vc = QUARTZ.critical_speed_undamped()
    law, width = cc.critical_speed_sweep(coeffs, D, D, lo=0.5 * vc, hi=2 * vc)
    assert width < 1e-6 * vc
    assert law == pytest.approx(vc, rel=1e-5)
    speeds = [f * vc for f in SPEEDS]
    expected = [math.sqrt(1 - (vc / v) ** 2) for v in speeds]
    np.testing.assert_allclose(e_eff(coeffs, speeds), expected, rtol=0, atol=1e-5)


def test_undamped_jkr_sticks_where_dmt_never_does():
    """At half the critical speed, e = 1: JKR's hysteresis agglomerates the
    pair; DMT's constant pull does no net work, and it rebounds at e."""
    v = 0.5 * QUARTZ.critical_speed_undamped()
    (jkr,) = cc.run(jkr_coeffs(1.0), [head_on(v)])
    (dmt,) = cc.run(jkr_coeffs(1.0, "hertzDMT"), [head_on(v)])
    assert jkr["outcome"] == "agglomerate" and dmt["outcome"] == "bounce"


@pytest.fixture(scope="module")
def damped():
    alpha = ref_dmt.damping_for(0.9)
    return alpha, ref.critical_speed(QUARTZ, alpha, rel=1e-5, steps=2000)


def test_damped_contact_against_the_resolved_one(damped):
    alpha, vc = damped
    coeffs = jkr_coeffs(0.9)
    law, _ = cc.critical_speed_sweep(coeffs, D, D, lo=0.5 * vc, hi=2 * vc)
    assert law == pytest.approx(vc, rel=1e-3)
    # Damped, the critical speed is above the undamped one
    assert vc > 1.2 * QUARTZ.critical_speed_undamped()
    speeds = [f * vc for f in SPEEDS]
    resolved = [ref.departure(QUARTZ, v, alpha, steps=2000) / v for v in speeds]
    np.testing.assert_allclose(e_eff(coeffs, speeds), resolved, rtol=0, atol=1e-3)
    # Far above it the deficit is the damping's alone: e
    assert resolved[-1] == pytest.approx(0.9, abs=0.01)


def test_wall_hit_is_the_particle_against_a_wall_of_infinite_mass_and_radius(damped):
    """At a wall (quartz on steel, e 0.9) the law is the contact of the
    particle's mass and radius with the wall's and particle's E*."""
    alpha, _ = damped
    walls = {"e": 0.9, "f": 0.15, "cohesion": "hertzJKR",
             "hertzJKRCoeffs": {"A": materials.A, "E": 2e11, "nu": 0.3},
             "deposition": "off", "roughness": 0}
    coeffs = jkr_coeffs(0.9)
    coeffs["walls"] = walls
    m = math.pi / 6 * materials.RHO * D**3
    E = 1 / ((1 - 0.3**2) / 2e11 + (1 - materials.NU**2) / materials.E)
    wall = ref.JKR(0.5 * D, m, E, QUARTZ.w)
    vc = ref.critical_speed(wall, alpha, rel=1e-5, steps=2000)
    hits = [cc.wall_hit(D, (0, -1, 0), (0, -f * vc, 0)) for f in (0.999, 1.001, 2.0)]
    results = cc.run_walls(coeffs, hits)
    assert [r["outcome"] for r in results] == ["captured", "bounce", "bounce"]
    resolved = ref.departure(wall, 2 * vc, alpha, steps=2000) / (2 * vc)
    assert results[2]["U"][1] / (2 * vc) == pytest.approx(resolved, abs=1e-3)


def test_the_log_gives_the_damping_and_warns_outside_jkrs_range(damped):
    """The log gives hertzDMT's damping (the dry contact is Hertz's in both)
    and the pair type's critical speed; the paper's quartz has a Tabor
    parameter of 1.02, between DMT's range (below 0.1) and JKR's (above 5):
    hertzJKR warns of it, as hertzDMT does from the other side."""
    alpha, vc = damped
    _, log = cc.run(jkr_coeffs(0.9), [head_on(0.1)], log=True)
    text = " ".join(log.split())
    m = re.search(r"hertzJKR: alpha = (\S+) \(eta = alpha sqrt\(m\* k_n\), k_n = 2 E\* a\)",
                  text)
    assert m and float(m.group(1)) == pytest.approx(alpha, rel=1e-5), text
    m = re.search(r"critical normal approach speed (\S+) m/s", text)
    assert m and float(m.group(1)) == pytest.approx(vc, rel=1e-3), text
    assert "hertzJKR: pair type r* = 2.5e-06 m: Tabor parameter mu = 1.02" in text
    assert "mu < 5: outside JKR's range" in text


def test_no_damping_without_restitution_and_no_adhesion_without_a():
    with pytest.raises(cc.CalculatorError) as info:
        cc.run(jkr_coeffs(0.0), [head_on(0.1)])
    assert "e = 0 is outside the allowed range (0, 1]" in " ".join(info.value.stderr.split())
    coeffs = jkr_coeffs(0.9)
    coeffs["hertzJKRCoeffs"]["A"] = 0.0
    assert e_eff(coeffs, [1e-3, 1.0]) == pytest.approx([0.9, 0.9], abs=1e-12)
