"""cohesion hertzDMT and hertzJKR with attractionTail on: the Hamaker
attraction A r*/(6 D^2) of Eq. 28 outside contact (D > Dc), which equals
DMT's pull 2 pi w r* at contact. It is conservative, a well of depth
W = A r*/(6 Dc) around the resolved contact: the pair reaches contact at
u_c = sqrt(u^2 + 2 W/m*) and leaves the well at sqrt(u_out^2 - 2 W/m*),
or is held. The references are the resolved contacts (support's
reference_hertz_dmt in its reduced units, reference_hertz_jkr in SI),
entered and left through the well.

Tolerances (the issue's): the critical speed within 0.5%, e_eff within
0.005; the law is held to 1e-3 and 1e-3 (measured 1e-6 and 2e-6).
"""
import copy
import math
import re

import numpy as np
import pytest

from cohesivehs import calculator as cc
from cohesivehs import materials

from support import reference_hertz_dmt as ref_dmt
from support import reference_hertz_jkr as ref_jkr
from test_hertz_jkr import e_eff, head_on

D = materials.D
R_STAR = D / 4                                   # two spheres of diameter D
M_STAR = math.pi / 6 * materials.RHO * D**3 / 2
WELL = 2 * materials.A * R_STAR / (6 * materials.DC) / M_STAR   # 2 W/m* [m^2/s^2]
SPEEDS = (1.05, 2.0, 10.0, 100.0)                # over the critical speed


def coeffs(law, e=0.9, tail="on"):
    c = copy.deepcopy(materials.PAPER_COEFFS)
    c.update(e=e, cohesion=law)
    c[law + "Coeffs"] = {"A": materials.A, "E": materials.E, "nu": materials.NU}
    if tail is not None:
        c[law + "Coeffs"]["attractionTail"] = tail
    return c


def through_the_well(contact):
    """The departure speed at approach speed u of a contact departing at
    contact(u_c) from contact speed u_c, through the tail's well."""
    def departure(u):
        out = contact(math.sqrt(u * u + WELL))
        away = out * out - WELL
        return math.sqrt(away) if out > 0 and away > 0 else 0.0
    return departure


def sticking_speed(departure, guess):
    lo = hi = guess
    while departure(lo) > 0:
        lo /= 2
    while departure(hi) == 0:
        hi *= 2
    while hi / lo - 1 > 1e-7:
        mid = math.sqrt(lo * hi)
        lo, hi = (mid, hi) if departure(mid) == 0 else (lo, mid)
    return math.sqrt(lo * hi)


def dmt_reference(alpha):
    V = ref_dmt.speed_unit(M_STAR, R_STAR, materials.A, materials.E, materials.NU,
                           materials.DC)
    return through_the_well(lambda u: V * ref_dmt.departure(u / V, alpha))


def jkr_reference(alpha):
    quartz = ref_jkr.JKR.of(D, D, materials.RHO, materials.RHO, materials.E, materials.NU,
                            materials.A, materials.DC)
    assert quartz.m == pytest.approx(M_STAR, rel=1e-12)
    assert quartz.R == pytest.approx(R_STAR, rel=1e-12)
    return through_the_well(lambda u: ref_jkr.departure(quartz, u, alpha, steps=2000))


@pytest.mark.parametrize("law", ["hertzDMT", "hertzJKR"])
def test_tail_against_the_resolved_contact_through_its_well(law):
    alpha = ref_dmt.damping_for(0.9)
    departure = (dmt_reference if law == "hertzDMT" else jkr_reference)(alpha)
    vc = sticking_speed(departure, 0.05)
    found, width = cc.critical_speed_sweep(coeffs(law), D, D, lo=0.5 * vc, hi=2 * vc)
    assert width < 1e-5 * vc
    assert found == pytest.approx(vc, rel=1e-3)
    # The log's critical speed of the pair type is the tail's
    _, log = cc.run(coeffs(law), [head_on(vc)], log=True)
    logged = re.search(r"critical normal approach speed (\S+) m/s \(m\* = \S+ kg, with the "
                       r"attraction tail\)", log)
    assert logged and float(logged.group(1)) == pytest.approx(vc, rel=1e-3)
    speeds = [f * vc for f in SPEEDS]
    np.testing.assert_allclose(e_eff(coeffs(law), speeds), [departure(v) / v for v in speeds],
                               rtol=0, atol=1e-3)
    # The tail raises the critical speed (the paper's quartz: by 21% for
    # DMT, as the issue found, by 10% for JKR)
    without, _ = cc.critical_speed_sweep(coeffs(law, tail=None), D, D, lo=0.2 * vc, hi=2 * vc)
    assert found / without == pytest.approx({"hertzDMT": 1.21, "hertzJKR": 1.10}[law], abs=0.01)


def test_tail_without_damping_changes_nothing():
    """e = 1: the contact loses nothing, and the well gives back on the way
    out what it lent on the way in: DMT departs every pair at its approach
    speed, JKR as without the tail (its neck holds the slow pairs), to the
    table's interpolation (1e-5)."""
    speeds = [0.2 * math.sqrt(WELL), 3.0 * math.sqrt(WELL), 30.0 * math.sqrt(WELL)]
    assert e_eff(coeffs("hertzDMT", e=1.0), speeds) == pytest.approx([1.0] * 3, abs=1e-14)
    jkr = e_eff(coeffs("hertzJKR", e=1.0), speeds)
    assert jkr[0] == 0.0 and 0.9 < jkr[1] < jkr[2] < 1
    np.testing.assert_allclose(jkr, e_eff(coeffs("hertzJKR", e=1.0, tail=None), speeds),
                               rtol=0, atol=1e-5)


def test_tail_off_is_the_law_without_it():
    """attractionTail off (and absent) leaves every outcome as it was, bit for bit."""
    speeds = [0.01, 0.03, 0.1, 1.0]
    for law in ("hertzDMT", "hertzJKR"):
        assert e_eff(coeffs(law, tail="off"), speeds) == e_eff(coeffs(law, tail=None), speeds)
        assert e_eff(coeffs(law), speeds) != e_eff(coeffs(law, tail=None), speeds)


def test_tail_at_a_wall_is_the_particle_against_an_infinite_sphere():
    """A wall hit takes r* = r and m* = m: its well is A r/(6 Dc), and the
    hit departs as a pair of those r* and m* would."""
    r, m = D / 2, math.pi / 6 * materials.RHO * D**3
    c = coeffs("hertzDMT")
    c["walls"] = {"e": 0.9, "f": 0.3, "cohesion": "hertzDMT", "deposition": "off",
                  "roughness": 0,
                  "hertzDMTCoeffs": copy.deepcopy(c["hertzDMTCoeffs"])}
    alpha = ref_dmt.damping_for(0.9)
    V = ref_dmt.speed_unit(m, r, materials.A, materials.E, materials.NU, materials.DC)
    well = 2 * materials.A * r / (6 * materials.DC) / m
    for u in (0.02, 0.05, 0.2):
        out = V * ref_dmt.departure(math.sqrt(u * u + well) / V, alpha)
        away = math.sqrt(max(out * out - well, 0.0)) if out > 0 else 0.0
        (hit,) = cc.run_walls(c, [cc.wall_hit(D, (0.0, -1.0, 0.0), (0.0, -u, 0.0))],
                              material={"youngsModulus": materials.E,
                                        "poissonsRatio": materials.NU})
        assert hit["U"][1] == pytest.approx(away, abs=1e-3 * u)
