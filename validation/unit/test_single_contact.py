# SPDX-License-Identifier: GPL-3.0-or-later
"""scripts/resolvedContact.py: the resolved Hertz-DMT contact against Hertz's
closed forms and its own step, and the hard-sphere curve it compares with
against the closed-form critical speed.

Tolerances: Hertz's contact time and maximum overlap to 1% and the elastic
restitution to 1e-4 (the brief's; RK4 at 4000 steps a contact time meets them
by orders of magnitude); the tuned damping's restitution to 1e-3 of e at
every speed; halving the step moves e_eff by less than 1e-4; the calculator's
numbers (17 digits) to 1e-9 relative.
"""
import csv
import os
import re
import subprocess
import sys

import numpy as np
import pytest

from cohesivehs import calculator as cc
from cohesivehs.theory import contact as rc
from cohesivehs.theory import hard_sphere as hs

PAIR = rc.Pair()
SCRIPT = os.path.join(os.path.dirname(__file__), "..", "..", "scripts", "resolvedContact.py")


@pytest.fixture(scope="module")
def alpha():
    return rc.tuned_alpha(PAIR)


@pytest.fixture(scope="module")
def v_crit(alpha):
    return rc.critical_speed(PAIR, alpha)


def test_hertz_time_coefficient_is_johnsons():
    # Johnson (Contact Mechanics, 11.2) prints 2.87 with the Hertz modulus
    assert rc.HERTZ_TIME == pytest.approx(2.87, abs=0.005)
    # The paper's E* for one material is the Hertz modulus of model.md
    assert PAIR.EEff == pytest.approx(1 / (2 * (1 - PAIR.nu**2) / PAIR.E), rel=1e-15)


@pytest.mark.parametrize("v", [1e-3, 1e-2, 1.0])
def test_elastic_contact_matches_hertz(v):
    c = rc.collide(PAIR, v, alpha=0.0, adhesion=False)
    assert c.outcome == "bounce"
    assert c.e_eff == pytest.approx(1.0, abs=1e-4)
    assert c.contact_time == pytest.approx(rc.hertz_contact_time(PAIR, v), rel=0.01)
    assert c.max_overlap == pytest.approx(rc.hertz_max_overlap(PAIR, v), rel=0.01)


def test_same_quantities_as_hamaker_contact():
    """The calculator's hamakerContact with Ct = 2.868 times the impact as the
    resolved contact does, and its Jn,c/tc is the reference's pull-off force:
    the same m*, r* and E*."""
    v = 0.1
    coeffs = PAIR.coeffs()
    coeffs["hamakerContactCoeffs"]["Ct"] = rc.HERTZ_TIME
    r = cc.run(coeffs, [rc.head_on(PAIR, v)])[0]
    elastic = rc.collide(PAIR, v, alpha=0.0, adhesion=False)
    assert r["tc"] == pytest.approx(elastic.contact_time, rel=1e-4)
    assert r["Jnc"] / r["tc"] == pytest.approx(PAIR.Fpull, rel=1e-9)


@pytest.mark.parametrize("v", [1e-3, 1e-2, 1.0])
def test_tuned_damping_gives_dry_restitution_at_every_speed(alpha, v):
    c = rc.collide(PAIR, v, alpha, adhesion=False)
    assert c.outcome == "bounce"
    assert c.e_eff == pytest.approx(PAIR.e, abs=1e-3)


@pytest.mark.parametrize("v, adhesion", [(1e-2, False), (0.03, True), (0.1, True),
                                         (1.0, True)])
def test_halving_the_step_changes_little(alpha, v, adhesion):
    coarse = rc.collide(PAIR, v, alpha, adhesion, steps_per_contact=rc.STEPS_PER_CONTACT)
    fine = rc.collide(PAIR, v, alpha, adhesion, steps_per_contact=2 * rc.STEPS_PER_CONTACT)
    assert fine.steps > 1.9 * coarse.steps
    assert abs(fine.e_eff - coarse.e_eff) < 1e-4


def test_adhesion_sticks_below_critical_and_rises_above(alpha, v_crit):
    speeds = np.logspace(-3, 0, 13)
    contacts = [rc.collide(PAIR, v, alpha) for v in speeds]
    below = speeds < v_crit
    assert 0 < below.sum() < len(speeds)
    assert all(c.outcome == "agglomerate" and c.e_eff == 0
               for c, b in zip(contacts, below) if b)
    e_above = [c.e_eff for c, b in zip(contacts, below) if not b]
    assert all(c.outcome == "bounce" for c, b in zip(contacts, below) if not b)
    assert np.all(np.diff(e_above) > 0)
    # The constant force does no net work over the contact; the deeper
    # overlap it causes is damped more: never above the dry e
    assert 0 < e_above[0] and e_above[-1] < PAIR.e
    assert rc.collide(PAIR, 0.99 * v_crit, alpha).outcome == "agglomerate"
    assert rc.collide(PAIR, 1.01 * v_crit, alpha).outcome == "bounce"


def test_hard_sphere_curve_follows_closed_form_critical_speed():
    """Head-on, Eq. 20 decides, and the bounces have e_eff = e - Jn,c/(m* v)
    = e (1 - (v_crit/v)^(6/5)) since Jn,c ~ v^(-1/5) equals m* e v_crit there."""
    v_crit = hs.critical_speed(PAIR.d1, PAIR.d2, PAIR.rho1, PAIR.rho2, PAIR.coeffs())
    speeds = np.concatenate([np.logspace(-3, 0, 13), [0.999 * v_crit, 1.001 * v_crit]])
    for v, (outcome, e_eff) in zip(speeds, rc.hard_sphere_curve(PAIR, speeds)):
        if v < v_crit:
            assert (outcome, e_eff) == ("agglomerate", 0.0)
        else:
            assert outcome == "bounce"
            assert e_eff == pytest.approx(PAIR.e * (1 - (v_crit / v) ** 1.2),
                                          rel=1e-9, abs=1e-12)


def test_script_writes_table_and_plot(tmp_path):
    out = subprocess.run([sys.executable, SCRIPT, "--out", str(tmp_path), "--points", "4"],
                         capture_output=True, text=True, check=True).stdout
    with open(tmp_path / "singleContact.csv") as fh:
        rows = list(csv.DictReader(fh))
    assert [float(r["v"]) for r in rows] == pytest.approx([1e-3, 1e-2, 1e-1, 1.0])
    assert [r["outcome_resolved"] for r in rows] == ["agglomerate"] * 2 + ["bounce"] * 2
    assert all(int(r["steps_resolved"]) > 0 and float(r["cost_resolved_s"]) > 0
               and float(r["cost_hard_sphere_s"]) > 0 for r in rows)
    # hertzDMT reproduces the resolved outcome (test_hertz_dmt.py in full)
    for r in rows:
        assert r["outcome_hertzDMT"] == r["outcome_resolved"]
        assert abs(float(r["e_eff_hertzDMT"]) - float(r["e_eff_resolved"])) < 1e-4
    png = tmp_path / "singleContact.png"
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n" and png.stat().st_size > 20000
    m = re.search(r"resolved ([\d.e+-]+) m/s, hard sphere ([\d.e+-]+) m/s", out)
    assert float(m.group(2)) == pytest.approx(hs.critical_speed(PAIR.d1, PAIR.d2),
                                              rel=1e-3)  # 4 digits printed
    assert float(m.group(1)) < float(m.group(2))
