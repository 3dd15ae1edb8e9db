# SPDX-License-Identifier: GPL-3.0-or-later
"""The friction's load of hertzDMT and hertzJKR (frictionLoad resolved, the
default): the load that the soft sphere's Coulomb slider bears over the
resolved contact, |F_ne + 2 F_pulloff| (pairModel hertzDMT's |F_rep| + F_adh,
LAMMPS granular's), integrated in time.

References, sharing nothing with the C++ law's table of the contact's
duration: for DMT the SI-unit RK4 contact of scripts/cohesivehs/theory/
contact.py, its own damping tuned to e; for JKR support/reference_hertz_jkr.py
(SI units, fixed-step RK4 in delta). Both integrate int (F_ne + 2 F) dt as a
third state at RK4's stages. A pair that slides throughout the contact takes
the tangential impulse -f times that load.

Tolerances: 1e-5 relative (measured 1e-6 for DMT, 5e-7 for JKR; the law's
logged duration error is 1e-5 and 2e-4 at the table's worst midpoint, and
the speeds here are on nodes' sides where it is smaller).
"""
import copy
import math
import re

import numpy as np
import pytest

from cohesivehs import calculator as cc
from cohesivehs import materials
from cohesivehs.theory import contact as rc

from support import reference_hertz_dmt as ref_dmt
from support import reference_hertz_jkr as ref_jkr
from support.hertz_dmt import NUMBER, PAIR, dmt
from test_inputs import error_of

F = 0.15
SLIP = 50.0             # tangential over normal approach: slides throughout
QUARTZ = ref_jkr.JKR.of(PAIR.d1, PAIR.d2, PAIR.rho1, PAIR.rho2, PAIR.E, PAIR.nu,
                        PAIR.A, PAIR.Dc)


def oblique(vn, vt):
    return cc.pair_at_contact(PAIR.d1, PAIR.d2, (1, 0, 0), (vn, vt, 0), (0, 0, 0))


def jkr(**changes):
    c = dmt(f=F)
    c["cohesion"] = "hertzJKR"
    c["hertzJKRCoeffs"] = dict(c.pop("hertzDMTCoeffs"), **changes)
    return c


def critical_speed(coeffs):
    """The law's critical speed of the pair, from its log."""
    log = cc.run(coeffs, [oblique(0.1, 0.0)], log=True)[1]
    return float(re.search(r"critical normal approach speed %s m/s" % NUMBER, log).group(1))


def slide(coeffs, speeds):
    results = cc.run(coeffs, [oblique(v, SLIP * v) for v in speeds])
    assert all(r["regime"] == "slide" and r["outcome"] == "bounce" for r in results)
    return np.array([r["Jt"] for r in results])


@pytest.fixture(scope="module")
def dmt_alpha():
    return rc.tuned_alpha(PAIR)


def test_dmt_slider_bears_the_resolved_contacts_load(dmt_alpha):
    """Jt = -f int (F_hertz + F) dt of the SI contact, from 1.02 to 100 vc."""
    vc = critical_speed(dmt(f=F))
    speeds = vc * np.array([1.02, 1.1, 2.0, 10.0, 100.0])
    loads = np.array([rc.collide(PAIR, v, dmt_alpha).slider_load for v in speeds])
    np.testing.assert_allclose(slide(dmt(f=F), speeds), -F * loads, rtol=1e-5)


def test_jkr_slider_bears_the_resolved_contacts_load():
    """Jt = -f int (F_JKR + 2 F_c) dt of the resolved JKR contact: the
    stretched neck's damping (J_d, closed form in the law) included."""
    vc = critical_speed(jkr())
    alpha = ref_dmt.damping_for(PAIR.e)
    speeds = vc * np.array([1.05, 3.0, 30.0])
    loads = np.array([ref_jkr.contact(QUARTZ, v, alpha, steps=5000)[1] for v in speeds])
    np.testing.assert_allclose(slide(jkr(), speeds), -F * loads, rtol=1e-5)


def test_tail_loads_at_the_speed_the_well_gives(dmt_alpha):
    """With the attraction tail the contact starts at u_c = sqrt(u^2 + 2W/m*),
    W = A r*/(6 Dc): the load is the contact's at u_c (the tail acts apart)."""
    well = 2 * PAIR.A * PAIR.rEff / (6 * PAIR.Dc) / PAIR.mEff
    coeffs = dmt(f=F, attractionTail="on")
    speeds = critical_speed(coeffs) * np.array([1.05, 5.0])
    loads = [rc.collide(PAIR, math.sqrt(v * v + well), dmt_alpha).slider_load
             for v in speeds]
    np.testing.assert_allclose(slide(coeffs, speeds), -F * np.array(loads), rtol=1e-5)


@pytest.mark.parametrize("law", [dmt, jkr])
def test_near_the_critical_speed_the_load_is_several_times_the_hard_spheres(law):
    """The change that frictionLoad hardSphere keeps: near vc the contact's
    duration carries the load (measured 5.2x for DMT, 2.5x for JKR at
    1.02 vc); far above it both tend to Hertz's m* (1 + e) u."""
    key = "hertzDMTCoeffs" if law is dmt else "hertzJKRCoeffs"
    resolved = law(f=F) if law is dmt else law()
    hard = copy.deepcopy(resolved)
    hard[key]["frictionLoad"] = "hardSphere"
    speeds = critical_speed(resolved) * np.array([1.02, 1e3])
    ratio = slide(resolved, speeds) / slide(hard, speeds)
    assert ratio[0] > 2.0
    assert ratio[1] == pytest.approx(1.0, abs=0.01)


@pytest.mark.parametrize("law", [dmt, jkr])
def test_a_pair_that_sticks_never_slides(law):
    """Held in contact without end, the slider's load is unbounded: the slip
    stops in the first exchange (Eq. 8's -(2/7) m* |Gct|), and the pair
    agglomerates without the paper's Eq. 21 repeats; without friction it
    slides freely and the repeats' cap still agglomerates it."""
    coeffs = law(f=F) if law is dmt else law()
    vn = 0.5 * critical_speed(coeffs)
    (r,) = cc.run(coeffs, [oblique(vn, 8 * vn)])
    assert (r["regime"], r["outcome"], r["repeats"]) == ("stick", "agglomerate", 0)
    assert r["Jt"] == pytest.approx(-2 / 7 * PAIR.mEff * 8 * vn, rel=1e-12)
    coeffs["f"] = 0.0
    (free,) = cc.run(coeffs, [oblique(vn, 8 * vn)])
    assert free["regime"] == "slide" and free["Jt"] == 0.0


def test_the_log_names_the_load_and_its_table():
    log = cc.run(dmt(f=F), [oblique(0.1, 0.0)], log=True)[1]
    m = re.search(r"contact duration at vc %s, relative error %s; friction on the "
                  r"resolved contact's load" % (NUMBER, NUMBER), log)
    assert m, log
    assert float(m.group(2)) < 1e-4
    log = cc.run(dmt(f=F, frictionLoad="hardSphere"), [oblique(0.1, 0.0)], log=True)[1]
    assert "friction on the hard sphere's load, |Jn,a| + Jn,c" in log


def test_without_a_table_the_log_says_the_hard_spheres_load_is_used():
    """DMT at e = 1 departs every pair at e: no table of durations."""
    log = cc.run(dmt(f=F, e=1.0), [oblique(0.1, 0.0)], log=True)[1]
    assert "frictionLoad resolved has no table here" in log


def test_unknown_friction_load_names_keyword_value_and_choices():
    c = dmt(f=F)
    c["hertzDMTCoeffs"]["frictionLoad"] = "soft"
    msg = error_of(c)
    assert "keyword 'frictionLoad'" in msg and "frictionLoad = soft" in msg
    assert "resolved" in msg and "hardSphere" in msg
