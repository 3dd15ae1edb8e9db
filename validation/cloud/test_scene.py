"""The scene report of collisionModel cohesiveHardSphere (SceneReport): its
numbers against hand calculations on the hard-disk gas, and its warnings
raised exactly when their thresholds are crossed.

The report is read from postProcessing/kinematicCloud/cohesiveHardSphere/0/
scene (a dictionary with the sub-dictionaries scene and measured); the
warnings from the solver's log.
"""
import copy
import math
import os
import re

import numpy as np
import pytest

from cohesivehs import materials
from cohesivehs.cases import gas as hdg
from cohesivehs.theory import hard_sphere as hs

from support.cloud import counters, set_entry
from support.scenes import log_of, packed_bed, read_scene

RHO_F, NU_F = 1.2, 1.5e-5          # the template's fluid


def gas(directory, coeffs=None, rho_f=RHO_F, nu_f=NU_F, E=None, steps=100, n=400):
    """The hard-disk gas with the paper's coefficients (or coeffs), the
    fluid's density and viscosity, and the particles' youngsModulus."""
    g = hdg.make_case(str(directory), n=n, phi=0.2, seed=2,
                      coeffs=copy.deepcopy(coeffs or materials.PAPER_COEFFS),
                      end_time=steps * 0.02 * 10e-6 / 0.05)
    props = os.path.join(g["directory"], "constant", "transportProperties")
    set_entry(props, "rhoInf", repr(rho_f))
    set_entry(props, "nu", repr(nu_f))
    if E is not None:
        set_entry(os.path.join(g["directory"], "constant", "kinematicCloudProperties"),
                  "youngsModulus", repr(E))
    hdg.run_case(g["directory"])
    return g


@pytest.fixture(scope="module")
def paper_gas(tmp_path_factory):
    g = gas(tmp_path_factory.mktemp("scene") / "gas")
    return g, read_scene(g["directory"]), counters(g["directory"])


def test_scene_numbers_against_hand_calculations(paper_gas):
    """Fractions, loading, relaxation time, the law's critical speed and
    Tabor parameter, to 1e-9 relative."""
    g, (scene, _), _ = paper_gas
    n, d, rho = g["n"], g["diameter"], g["density"]
    V = g["L"] ** 2 * g["Lz"]
    mass = n * rho * math.pi * d ** 3 / 6
    mu = RHO_F * NU_F
    expected = {
        "particles": n, "meanDiameter": d, "particleDensity": rho,
        "fluidDensity": RHO_F, "fluidViscosity": mu, "meshVolume": V,
        "meshDepth": g["Lz"],
        "volumeFraction": n * math.pi * d ** 3 / 6 / V,
        "massLoading": mass / (RHO_F * V),
        "relaxationTime": rho * d ** 2 / (18 * mu),
        "deltaTOverRelaxationTime": g["deltaT"] / (rho * d ** 2 / (18 * mu)),
        "criticalSpeed": hs.critical_speed(d, d, rho, rho),
        "maxShearRate": 0.0, "stokesNumber": 0.0, "shearApproachSpeed": 0.0,
    }
    for key, value in expected.items():
        assert scene[key] == pytest.approx(value, rel=1e-9, abs=1e-300), key
    # The Hamaker adhesion's Tabor parameter of an equal pair, r* = d/4
    k = materials.PAPER_COEFFS["hamakerContactCoeffs"]
    w = k["A"] / (12 * math.pi * k["Dc"] ** 2)
    E_star = materials.effective_modulus(k["E"], k["nu"])
    tabor = (0.25 * d * w ** 2 / (E_star ** 2 * k["Dc"] ** 3)) ** (1 / 3)
    assert scene["taborParameter"] == pytest.approx(tabor, rel=1e-9)
    assert scene["coupled"] == "false"


def test_measured_numbers_against_the_counters(paper_gas):
    """Collisions per particle per step and the mean free time from the
    counters of collisions.dat: 2 C / (sum of the parcels of each step) and
    sum of parcels x deltaT / (2 C); the Hertz contact time at the mean
    approach speed from the cloud's youngsModulus."""
    g, (_, measured), dat = paper_gas
    C = dat[-1, 1]
    parcels_before = np.concatenate([[g["n"]], dat[:-1, 6]])
    assert measured["steps"] == len(dat)
    assert measured["collisions"] == C and measured["agglomerations"] == dat[-1, 3]
    assert measured["collisionsPerParticleStep"] == pytest.approx(
        2 * C / parcels_before.sum(), rel=1e-9)
    assert measured["meanFreeTime"] == pytest.approx(
        parcels_before.sum() * g["deltaT"] / (2 * C), rel=1e-9)
    # Approaches in a gas at 5 cm/s per component: of that order
    v = measured["meanApproachSpeed"]
    assert 0.01 < v < 0.2
    m_eff, r_eff = 0.5 * g["mass"], 0.25 * g["diameter"]
    E_star = materials.effective_modulus(7e10, 0.16)
    tc = 2.87 * (m_eff ** 2 / (E_star ** 2 * r_eff * v)) ** 0.2
    assert measured["contactTime"] == pytest.approx(tc, rel=1e-9)
    assert measured["contactOverFreeTime"] == pytest.approx(tc / measured["meanFreeTime"],
                                                            rel=1e-9)


def test_share_below_the_critical_speed_holds_every_agglomerate(paper_gas):
    """Every agglomerate came below its pair's critical speed (Eq. 20 in the
    first exchange); a few slow sliding pairs bounce all the same, sent
    away faster than they came by the paper's Eq. 21 repeats (law.md). The
    share is the count over the collisions, and the log says it."""
    g, (_, measured), dat = paper_gas
    slow = measured["collisionsBelowCriticalSpeed"]
    assert dat[-1, 3] <= slow <= 1.1 * dat[-1, 3]
    assert measured["shareBelowCriticalSpeed"] == pytest.approx(slow / dat[-1, 1], rel=1e-12)
    log = " ".join(log_of(g["directory"]).split())
    said = re.findall(r"share of collisions below the critical speed ([\d.e+-]+) ?: these stick",
                      log)
    assert said and float(said[-1]) == pytest.approx(measured["shareBelowCriticalSpeed"],
                                                     rel=1e-3)


@pytest.mark.parametrize("change, slow", [({"tangentialCriterion": "none"}, "all stick"),
                                          ({"agglomeration": "off"}, "none stick"),
                                          ({"cohesion": "none"}, "none slow")],
                         ids=["Eq. 20 alone", "agglomeration off", "cohesion none"])
def test_share_below_the_critical_speed_against_the_agglomerates(tmp_path, change, slow):
    """By Eq. 20 alone a pair agglomerates exactly when it came below its
    critical speed: the count is collisions.dat's agglomerations. Without
    agglomeration the slow collisions are counted still (they would stick);
    without cohesion none is below the critical speed, and the report says
    that no agglomerate forms."""
    coeffs = copy.deepcopy(materials.PAPER_COEFFS)
    coeffs.update(change)
    g = gas(tmp_path / "gas", coeffs=coeffs, steps=40)
    measured = read_scene(g["directory"])[1]
    below, agglomerated = measured["collisionsBelowCriticalSpeed"], measured["agglomerations"]
    assert measured["collisions"] > 50
    assert counters(g["directory"])[-1, 3] == agglomerated
    if slow == "all stick":
        assert below == agglomerated > 0
    else:
        assert agglomerated == 0 and (below > 0) == (slow == "none stick")
    log = " ".join(log_of(g["directory"]).split())
    assert ("none slow enough to stick: no agglomerate forms" in log) == (slow == "none slow")


def test_paper_quartz_is_outside_dmt_and_one_way_warns(paper_gas):
    """The paper's quartz pair has a Tabor parameter near 1: outside rigid
    (DMT) adhesion, which warns; a mass loading of ~90 in a one-way cloud
    warns; the step is far below the relaxation time, which does not."""
    g, (scene, measured), _ = paper_gas
    log = log_of(g["directory"])
    assert scene["taborParameter"] > 0.1 and "Tabor parameter" in log
    assert scene["massLoading"] > 0.1 and "One-way coupling at a mass loading" in log
    assert "particle relaxation times" not in log
    assert measured["contactOverFreeTime"] < 0.1 and "contacts overlap in time" not in log


@pytest.mark.parametrize("side", [0.99, 1.01], ids=["below", "above"])
def test_warnings_exactly_at_their_thresholds(tmp_path, side):
    """The fluid's density set for a mass loading of 0.1 x side, its
    viscosity for deltaT/tau_p = 0.1 x side, the Hamaker constant for a
    Tabor parameter of 0.1 x side: the three warnings exactly above."""
    probe = hdg.make_case(str(tmp_path / "probe"), n=400, phi=0.2, seed=2)
    d, rho = probe["diameter"], probe["density"]
    mass = probe["n"] * probe["mass"]
    V = probe["L"] ** 2 * probe["Lz"]
    rho_f = mass / (0.1 * side * V)
    tau_p = probe["deltaT"] / (0.1 * side)
    nu_f = rho * d ** 2 / (18 * tau_p) / rho_f
    coeffs = copy.deepcopy(materials.PAPER_COEFFS)
    k = coeffs["hamakerContactCoeffs"]
    E_star = materials.effective_modulus(k["E"], k["nu"])
    # mu^3 = r* w^2/(E*^2 Dc^3), w = A/(12 pi Dc^2)
    w = math.sqrt((0.1 * side) ** 3 * E_star ** 2 * k["Dc"] ** 3 / (0.25 * d))
    k["A"] = w * 12 * math.pi * k["Dc"] ** 2
    g = gas(tmp_path / "gas", coeffs=coeffs, rho_f=rho_f, nu_f=nu_f, steps=20)
    scene, _ = read_scene(g["directory"])
    assert scene["massLoading"] == pytest.approx(0.1 * side, rel=1e-9)
    assert scene["deltaTOverRelaxationTime"] == pytest.approx(0.1 * side, rel=1e-9)
    assert scene["taborParameter"] == pytest.approx(0.1 * side, rel=1e-9)
    log = log_of(g["directory"])
    above = side > 1
    assert ("One-way coupling at a mass loading" in log) == above
    assert ("particle relaxation times" in log) == above
    assert ("Tabor parameter" in log and "outside the range" in log) == above


@pytest.mark.parametrize("E, warns", [(7e10, False), (1e3, True)], ids=["quartz", "jelly"])
def test_contact_time_warning_follows_the_measured_ratio(tmp_path, E, warns):
    """A particle modulus of 1 kPa makes the Hertz contact last longer than
    a tenth of the mean free time: the end of the run warns that the hard
    sphere's instantaneous collisions do not hold; quartz does not."""
    g = gas(tmp_path / "gas", E=E, steps=60, coeffs=dict(materials.PAPER_COEFFS, cohesion="none"))
    _, measured = read_scene(g["directory"])
    assert (measured["contactOverFreeTime"] > 0.1) == warns
    log = log_of(g["directory"])
    assert ("contacts overlap in time" in log) == warns
    # As the run goes: at the step that closes the first block of 100
    # collisions (the jelly's ratio, 0.42 over the run, is four times the
    # threshold: the block's 10% noise cannot hide it)
    assert ("From step" in log) == warns
    assert measured["contactVerdictStep"] == (first_block_step(g["directory"]) if warns else -1)
    if warns:
        assert "From step %d of this run" % measured["contactVerdictStep"] in log


def first_block_step(directory):
    """The step at which the cumulative collisions first reach the report's
    block of 100 (the first block, from the run's first step)."""
    c = counters(directory)
    return int(np.argmax(c[:, 1] >= 100)) + 1


def test_on_invalid_scene_stop_stops_at_the_verdict(tmp_path):
    """onInvalidScene stop: the jelly gas stops at the step of the verdict
    with a FatalError that says why and what the scene needs, its report
    written there; warn (above) carries on to the end."""
    coeffs = dict(materials.PAPER_COEFFS, cohesion="none", onInvalidScene="stop")
    with pytest.raises(RuntimeError):
        gas(tmp_path / "gas", E=1e3, steps=60, coeffs=coeffs)
    directory = str(tmp_path / "gas")
    log = " ".join(log_of(directory).split())
    step = first_block_step(directory)
    assert re.search(r"FOAM FATAL ERROR.*At step %d of this run .*contacts overlap in time.*"
                     r"The scene needs a soft sphere \(collisionModel pairCollision\)\. "
                     r"onInvalidScene stop: the run stops here" % step, log), log[-2000:]
    _, measured = read_scene(directory)
    assert measured["steps"] == step and measured["contactVerdictStep"] == step
    assert len(counters(directory)) == step


def test_bad_on_invalid_scene_word_is_named(tmp_path):
    coeffs = dict(materials.PAPER_COEFFS, onInvalidScene="halt")
    with pytest.raises(RuntimeError):
        gas(tmp_path / "gas", steps=2, n=20, coeffs=coeffs)
    log = " ".join(log_of(str(tmp_path / "gas")).split())
    assert "Bad value of keyword 'onInvalidScene'" in log and "halt is not one of 2(warn stop)" in log



@pytest.fixture(scope="module")
def collapsed_bed(tmp_path_factory):
    g = packed_bed(tmp_path_factory.mktemp("bed") / "case")
    hdg.run_case(g["directory"])
    return g, read_scene(g["directory"])[1], log_of(g["directory"])


def test_inelastic_collapse_is_said_at_its_step(collapsed_bed):
    """The packed bed's first capped step is said at once ("From step N"),
    before the run's end, and recorded in the report (collapseStep); the
    contact-time verdict holds too, within the same fourteen steps."""
    g, measured, log = collapsed_bed
    step = int(measured["collapseStep"])
    assert 1 <= step < 14 and measured["cappedContacts"] > 0
    text = " ".join(log.split())
    assert re.search(r"From step %d of this run \(t = \S+ s\) \d+ contacts were skipped in this "
                     r"step at the cap of 1000 collisions per particle and step: an inelastic "
                     r"collapse" % step, text), text[-3000:]
    assert 1 <= measured["contactVerdictStep"] <= 14
    assert text.index("From step %d" % step) < text.index("End")


def test_inelastic_collapse_stops_with_on_invalid_scene_stop(tmp_path, collapsed_bed):
    """onInvalidScene stop: the same bed stops at the step of the first
    verdict, the collapse's or the contact time's, whichever comes first."""
    _, warned, _ = collapsed_bed
    first = int(min(s for s in (warned["collapseStep"], warned["contactVerdictStep"]) if s > 0))
    g = packed_bed(tmp_path / "case", action="stop")
    with pytest.raises(RuntimeError):
        hdg.run_case(g["directory"])
    text = " ".join(log_of(g["directory"]).split())
    assert re.search(r"FOAM FATAL ERROR.*At step %d of this run .*The scene needs a soft sphere"
                     r".*onInvalidScene stop: the run stops here" % first, text), text[-3000:]
    _, measured = read_scene(g["directory"])
    assert measured["steps"] == first


@pytest.mark.parametrize("law, E, warns", [("hertzJKR", materials.E, "JKR"),
                                           ("hertzJKR", 1e7, None),
                                           ("hertzDMT", 1e7, "DMT")],
                         ids=["quartz JKR", "soft JKR", "soft DMT"])
def test_tabor_parameter_recommends_dmt_or_jkr(tmp_path, law, E, warns):
    """The Tabor parameter names the law of its range: hertzDMT below 0.1,
    hertzJKR above 5. The paper's quartz (1.02) is outside JKR's range; a
    1e7 Pa solid (about 370) is inside it, and outside DMT's, whose
    warning names hertzJKR."""
    coeffs = copy.deepcopy(materials.PAPER_COEFFS)
    coeffs.update(cohesion=law)
    coeffs[law + "Coeffs"] = {"A": materials.A, "E": E, "nu": materials.NU}
    g = gas(tmp_path / "gas", coeffs=coeffs, E=E, steps=3, n=100)
    scene, _ = read_scene(g["directory"])
    log = " ".join(log_of(g["directory"]).split())
    mu = scene["taborParameter"]
    assert (mu > 5) == (E < materials.E)
    verdict = ("adhesion deforms the contact (JKR): cohesion hertzJKR" if mu > 5
               else "between DMT and JKR (Maugis): hertzDMT and hertzJKR approximate")
    assert verdict in log
    assert ("outside the range of the deforming (JKR) adhesion" in log) == (warns == "JKR")
    assert ("outside the range of the rigid (DMT) adhesion of cohesion hertzDMT (above 5: "
            "cohesion hertzJKR)" in log) == (warns == "DMT")
