# SPDX-License-Identifier: GPL-3.0-or-later
"""pairModel hertzDMT, the soft sphere of pairCollision with hertzDMT's
resolved contact, in two-particle runs of icoUncoupledKinematicParcelFoam
at the particles' real 70 GPa (two 10 um quartz spheres, e = 0.9,
A = 1e-19 J), against the resolved contact integrated in Python.

References: reference_hertz_dmt.py (hertzDMT's reduced head-on contact by
adaptive Dormand-Prince, relative tolerance 1e-10: alpha(e), the critical
speed, the effective restitution) and, for the oblique impact, the same
reduced contact by fixed-step RK4 here, for the integral of the friction
load |F_rep| + F_adh over the contact.

Tolerances, set by the cloud's time resolution (collisionResolutionSteps N
steps per contact time scale; the error of the departure is first order in
the step, and largest near the critical speed, where a slow exit against the
pull must be resolved):

- effective restitution from 1.03 to 30 times the critical speed within
  2e-3 at N = 80 (9e-4 found), and converging: at N = 160 the summed error
  of the six speeds at most half that at N = 40 (a tenth found);
- sticking at 0.995 and bouncing at 1.005 times the critical speed (the
  issue's 0.5%) at N = 40 and 80, and the critical speed found by
  bisection within 0.5%;
- the sub-cycle count exactly as the Hertz duration and the bonded
  half-period say (both computed here);
- oblique, sliding throughout: the tangential impulse within 1% below
  mu times the integrated load (the spring's build-up at first touch before
  it slips), two or more times away from the other readings of the load;
  the normal departure in the exit frame within 2e-3 of head-on (the turn
  of the tie-line adds a centrifugal term); linear and angular momentum to
  1e-12 and 1e-9;
- every bad coefficient stops the solver with the keyword, value and range.

Each run takes about 0.4 s, most of it start-up.
"""
import math
import os
import re
import subprocess

import numpy as np
import pytest

from cohesivehs import foamfile, readers
from cohesivehs.benchmark import core
from cohesivehs.cases import gas as hdg
from cohesivehs.cases import models
from cohesivehs.theory import contact as rc
from cohesivehs.theory import hard_sphere as hs

from support import reference_hertz_dmt as ref

PAIR = rc.Pair()                # 10 um quartz at 70 GPa, e = 0.9, A = 1e-19 J
D, RHO = PAIR.d1, PAIR.rho1
MASS = RHO * math.pi * D**3 / 6
INERTIA = 0.1 * MASS * D**2     # (2/5) m r^2
MU = 0.15
SOLVER = core.SOLVER
NUMBER = r"([-\d.e+]+)"

# Speeds over the critical one where the restitution is compared
SPEEDS = (1.03, 1.1, 1.5, 3.0, 10.0, 30.0)
RESOLUTIONS = (40, 80, 160)


@pytest.fixture(scope="module")
def alpha():
    return ref.damping_for(PAIR.e)


@pytest.fixture(scope="module")
def v_crit(alpha):
    """The resolved contact's critical approach speed [m/s]."""
    return ref.sticking_speed(alpha) * speed_unit()


def speed_unit():
    return ref.speed_unit(PAIR.mEff, PAIR.rEff, PAIR.A, PAIR.E, PAIR.nu, PAIR.Dc)


def rest_overlap():
    return (PAIR.Fpull / PAIR.kHertz) ** (2 / 3)


def bonded_half_period():
    """pi sqrt(m*/k_n(delta0)), k_n = 2 E* sqrt(r* delta0)."""
    k_n = 2 * PAIR.EEff * math.sqrt(PAIR.rEff * rest_overlap())
    return math.pi * math.sqrt(PAIR.mEff / k_n)


# ---- cases ---------------------------------------------------------------------

def coeffs_block(steps, mu=MU, **changes):
    c = {"e": PAIR.e, "mu": mu, "A": PAIR.A, "Dc": PAIR.Dc,
         "collisionResolutionSteps": steps, "useEquivalentSize": "no"}
    c.update(changes)
    body = "".join("            %s %s;\n" % (k, foamfile.foam_value(v))
                   for k, v in c.items() if v is not None)
    # No walls in the periodic box; a soft wall model that never sets the
    # sub-cycles
    return ("collisionModel pairCollision;\n\n    pairCollisionCoeffs\n    {\n"
            "        maxInteractionDistance %r;\n        writeReferredParticleCloud no;\n"
            "        pairModel hertzDMT;\n        hertzDMTCoeffs\n        {\n%s        }\n"
            "        wallModel wallSpringSliderDashpot;\n"
            "        wallSpringSliderDashpotCoeffs\n        {\n"
            "            useEquivalentSize no; collisionResolutionSteps 1;\n"
            "            youngsModulus 1e3; poissonsRatio 0.16; alpha 0; b 1.5; mu 0;\n"
            "            cohesionEnergyDensity 0;\n        }\n    }\n" % (D, body))


def pair_case(directory, v, vt=0.0, steps=80, mu=MU, cloud_steps=20, **changes):
    """Two spheres approaching along x at v (each at half), sliding along y
    at vt, a quarter of Hertz's duration from touching, in the periodic
    two-particle box of benchmark.pair_case (no fluid force); run for 25
    bonded half-periods, 20 cloud steps."""
    t_hertz = rc.hertz_contact_time(PAIR, v)
    gap = 0.25 * v * t_hertz
    t_run = 0.25 * t_hertz + 25 * bonded_half_period()
    dt = t_run / cloud_steps
    gas = hdg.make_case(str(directory), n=2, diameter=D, density=RHO, phi=0.001,
                        u_scale=v, delta_t=dt, end_time=cloud_steps * dt,
                        write_interval=cloud_steps, overwrite=True)
    L, lz = gas["L"], gas["L"] / gas["cells"]
    x = np.array([[L / 2 - (D + gap) / 2, L / 2, lz / 2],
                  [L / 2 + (D + gap) / 2, L / 2, lz / 2]])
    U = np.array([[v / 2, vt / 2, 0.0], [-v / 2, -vt / 2, 0.0]])
    hdg.write_cloud(str(directory), x, U, D, RHO)
    props = os.path.join(str(directory), "constant", "kinematicCloudProperties")
    with open(props) as fh:
        text = models.with_contact_counter(fh.read())
    text = hdg.use_collision_model(str(directory), text, coeffs_block(steps, mu, **changes))
    with open(props, "w") as fh:
        fh.write(text)
    return {"directory": str(directory), "v": v, "vt": vt, "gap": gap, "deltaT": dt,
            "steps": steps}


def run_pair(case):
    """Run it; adds the final cloud (by origId), the contacts, the log."""
    core.run_case(case)
    d = case["directory"]
    last = max((t for t in os.listdir(d) if re.fullmatch(r"[-+.\de]+", t) and t != "0"),
               key=float)
    cloud = readers.read_cloud(d, last)
    order = np.argsort(cloud["origId"])
    case.update(x=cloud["positions"][order], U=cloud["U"][order],
                L=cloud["angularMomentum"][order], contacts=readers.read_contacts(d))
    with open(os.path.join(d, "log." + SOLVER)) as fh:
        case["logText"] = fh.read()
    return case


def restitution(case):
    """Head-on: the departure speed over the approach speed."""
    return (case["U"][1, 0] - case["U"][0, 0]) / case["v"]


def bound_energy(case):
    """The pair's normal energy at the end, 1/2 m* u^2 + 2/5 K delta^(5/2) -
    F delta: below zero it can never leave (damping only takes energy)."""
    delta = D - np.linalg.norm(case["x"][1] - case["x"][0])
    u = case["U"][1, 0] - case["U"][0, 0]
    d = max(delta, 0.0)
    return 0.5 * PAIR.mEff * u * u + 0.4 * PAIR.kHertz * d**2.5 - PAIR.Fpull * d


def outcome(case):
    """stick (in contact at the end, and bound), bounce (apart at the end,
    separating), or neither. Within a step's resolution of the critical
    speed a pair may part for a sub-step and be pulled back (two onsets):
    it sticks."""
    c = case["contacts"]
    if c["open"][-1] == 1 and bound_energy(case) < 0:
        return "stick"
    if c["open"][-1] == 0 and c["ends"][-1] >= 1 and restitution(case) > 0:
        return "bounce"
    return "undecided"


@pytest.fixture(scope="module")
def head_on(tmp_path_factory, v_crit):
    """The head-on runs at every speed and resolution."""
    base = tmp_path_factory.mktemp("headOn")
    runs = {}
    for f in SPEEDS:
        for steps in RESOLUTIONS:
            runs[f, steps] = run_pair(pair_case(base / ("v%g_N%d" % (f, steps)),
                                                f * v_crit, steps=steps))
            assert runs[f, steps]["contacts"]["onsets"][-1] == 1
    return runs


# ---- head-on ---------------------------------------------------------------------

def test_the_log_gives_hertz_dmts_damping(head_on, alpha):
    log = head_on[SPEEDS[0], 80]["logText"]
    m = re.search(r"pairModel hertzDMT: E\* = %s Pa, G\* = %s Pa; alpha = %s" % ((NUMBER,) * 3),
                  log)
    assert m, log
    E_star, G_star, a = (float(g) for g in m.groups())
    assert E_star == pytest.approx(PAIR.EEff, rel=1e-12)
    G = PAIR.E / (2 * (1 + PAIR.nu))
    assert G_star == pytest.approx(G / (2 * (2 - PAIR.nu)), rel=1e-12)
    # Both bisect to 1e-13
    assert a == pytest.approx(alpha, rel=1e-9)


def test_tabor_parameter_logged_with_a_warning_outside_dmt(head_on, tmp_path):
    """Once, for the largest parcels with themselves: the paper's pair at
    mu = 1.02 warns (above 0.1), A = 1e-21 J (mu = 0.047) does not."""
    pattern = r"pairModel hertzDMT: Tabor parameter mu = %s at r\* = %s m" % (NUMBER, NUMBER)
    log = head_on[SPEEDS[0], 80]["logText"]
    found = re.findall(pattern, log)
    assert len(found) == 1
    mu, r = (float(g) for g in found[0])
    assert r == pytest.approx(PAIR.rEff, rel=1e-12)
    assert mu == pytest.approx(hs.tabor_parameter(PAIR.rEff, PAIR.A, PAIR.E, PAIR.nu, PAIR.Dc),
                               rel=1e-12)
    assert "outside DMT's range" in log
    weak = run_pair(pair_case(tmp_path / "weak", 0.1, A=1e-21))
    mu = float(re.findall(pattern, weak["logText"])[0][0])
    assert mu == pytest.approx(hs.tabor_parameter(PAIR.rEff, 1e-21, PAIR.E, PAIR.nu, PAIR.Dc),
                               rel=1e-12)
    assert mu < 0.1 and "outside DMT's range" not in weak["logText"]


@pytest.mark.parametrize("f", SPEEDS)
def test_restitution_against_the_resolved_contact(head_on, alpha, v_crit, f):
    e_ref = ref.restitution(f * v_crit / speed_unit(), alpha)
    case = head_on[f, 80]
    assert outcome(case) == "bounce"
    assert restitution(case) == pytest.approx(e_ref, abs=2e-3)
    assert restitution(case) < PAIR.e


def test_restitution_converges_with_the_sub_cycles(head_on, alpha, v_crit):
    error = {steps: [abs(restitution(head_on[f, steps])
                         - ref.restitution(f * v_crit / speed_unit(), alpha))
                     for f in SPEEDS] for steps in RESOLUTIONS}
    assert sum(error[160]) <= 0.5 * sum(error[40])
    assert max(error[160]) < 1e-3


@pytest.mark.parametrize("f", [SPEEDS[0], SPEEDS[-1]])
def test_sub_cycles_resolve_the_shortest_contact_time(head_on, v_crit, f):
    """ceil(deltaT N / min(Hertz's duration at 2 max|U|, the bonded
    half-period)) at the first step: near the critical speed the bonded
    pair's oscillation is the shorter, at 30 times it Hertz's impact."""
    case = head_on[f, 80]
    t_hertz = rc.hertz_contact_time(PAIR, f * v_crit)
    t_min = min(t_hertz, bonded_half_period())
    assert (t_min == t_hertz) == (f > 10)
    sub = [int(s) for s in re.findall(r"(?m)^\s+(\d+) move-collide subCycles",
                                      case["logText"])]
    assert sub[0] == math.ceil(case["deltaT"] * 80 / t_min)


@pytest.mark.parametrize("steps", [40, 80])
def test_sticks_below_and_bounces_above_the_critical_speed(tmp_path, v_crit, steps):
    below = run_pair(pair_case(tmp_path / "below", 0.995 * v_crit, steps=steps))
    above = run_pair(pair_case(tmp_path / "above", 1.005 * v_crit, steps=steps))
    assert outcome(below) == "stick"
    assert outcome(above) == "bounce"
    # One contact each, the bond never broken
    assert below["contacts"]["onsets"][-1] == above["contacts"]["onsets"][-1] == 1
    assert below["contacts"]["ends"][-1] == 0


def test_critical_speed_by_bisection(tmp_path, v_crit):
    lo, hi = 0.99, 1.01
    for i in range(4):
        mid = 0.5 * (lo + hi)
        result = outcome(run_pair(pair_case(tmp_path / ("v%d" % i), mid * v_crit)))
        assert result in ("stick", "bounce")
        lo, hi = (mid, hi) if result == "stick" else (lo, mid)
    assert 0.995 <= lo and hi <= 1.005


# ---- oblique ---------------------------------------------------------------------

def normal_integrals(v, steps=40000):
    """The reduced head-on contact x'' = 1 - f, f = x^(3/2) + beta x^(1/4) x'
    (F_rep/F_adh), beta = alpha sqrt(3/2), from touch to separation by RK4
    in fixed steps of about 1/steps of it: (departure speed, int |f|,
    int |f - 1|, contact time), in the reduced units of
    reference_hertz_dmt."""
    beta = ref.damping_for(PAIR.e) * math.sqrt(1.5)

    def rhs(x, u):
        xp = max(x, 0.0)
        f = xp**1.5 + beta * xp**0.25 * u
        return u, 1 - f, abs(f), abs(f - 1)

    h = 3.0 * v**-0.2 / steps
    x, u, load, net, t = 0.0, v, 0.0, 0.0, 0.0
    while True:
        k1 = rhs(x, u)
        k2 = rhs(x + h / 2 * k1[0], u + h / 2 * k1[1])
        k3 = rhs(x + h / 2 * k2[0], u + h / 2 * k2[1])
        k4 = rhs(x + h * k3[0], u + h * k3[1])
        dx, du, dl, dn = ((a + 2 * b + 2 * c + d) * h / 6 for a, b, c, d in zip(k1, k2, k3, k4))
        if x + dx <= 0 and u + du < 0:
            s = x / -dx
            return -(u + s * du), load + s * dl, net + s * dn, t + s * h
        x, u, load, net, t = x + dx, u + du, load + dl, net + dn, t + h


@pytest.fixture(scope="module")
def sliding(tmp_path_factory, v_crit):
    """3 times the critical speed normally, 4 times that tangentially: the
    contact slides throughout."""
    v = 3 * v_crit
    return run_pair(pair_case(tmp_path_factory.mktemp("oblique") / "slide", v, vt=4 * v))


def test_friction_of_a_sliding_contact_is_mu_times_repulsion_plus_adhesion(sliding, alpha):
    V = speed_unit()
    T = rest_overlap() / V
    v = sliding["v"]
    v_out, load, net, t_contact = normal_integrals(v / V)
    # The reference against reference_hertz_dmt
    assert v_out / (v / V) == pytest.approx(ref.restitution(v / V, alpha), abs=1e-6)
    J_load = MU * PAIR.Fpull * T * (load + t_contact)        # int |F_rep| + F_adh
    J_net = MU * PAIR.Fpull * T * net                        # int |F_rep - F_adh|
    J_rep = MU * PAIR.Fpull * T * load                       # int |F_rep|
    U = sliding["U"]
    # Friction on A (moving +y over B) along -y
    Jt = 0.5 * MASS * ((U[1, 1] + sliding["vt"] / 2) - (U[0, 1] - sliding["vt"] / 2))
    assert 0.99 * J_load <= Jt <= 1.001 * J_load
    assert Jt > 1.3 * J_rep and Jt > 1.8 * J_net
    # It slid throughout: the contact points still slip the same way, as
    # fast as the impulse leaves them (on the centres and on the spins, the
    # lever arms r - delta/2 within 1%)
    omega = sliding["L"][:, 2] / INERTIA
    slip = (U[0, 1] - U[1, 1]) + D / 2 * (omega[0] + omega[1])
    assert slip > 0.25 * sliding["vt"]
    assert slip == pytest.approx(sliding["vt"] - 3.5 * Jt / PAIR.mEff, rel=1e-2)


def test_oblique_normal_departure_is_the_head_on_one(sliding, alpha):
    """In the exit frame: the tangential relative velocity from the relative
    angular momentum, which is constant once apart, at the centres' distance
    D; the normal one from the relative speed."""
    v, vt, gap = sliding["v"], sliding["vt"], sliding["gap"]
    rel_x = sliding["x"][0] - sliding["x"][1]
    rel_u = sliding["U"][0] - sliding["U"][1]
    vt_exit = (rel_x[0] * rel_u[1] - rel_x[1] * rel_u[0]) / D
    u_out = math.sqrt(rel_u @ rel_u - vt_exit**2)
    vt_touch = (D + gap) / D * vt
    vn_touch = math.sqrt(v * v + vt * vt - vt_touch**2)
    e_ref = ref.restitution(v / speed_unit(), alpha)
    assert u_out / vn_touch == pytest.approx(e_ref, abs=2e-3)


def test_oblique_contact_keeps_momentum_and_angular_momentum(sliding):
    U, x, L = sliding["U"], sliding["x"], sliding["L"]
    assert np.abs(MASS * U.sum(axis=0)).max() <= 1e-12 * MASS * sliding["vt"]
    com = x.mean(axis=0)
    Lz = sum(MASS * ((x[i, 0] - com[0]) * U[i, 1] - (x[i, 1] - com[1]) * U[i, 0])
             for i in range(2)) + L[:, 2].sum()
    L0 = -MASS * (D + sliding["gap"]) * sliding["vt"] / 2
    assert Lz == pytest.approx(L0, rel=1e-9)
    # and the spin took a visible part of it
    assert abs(L[:, 2].sum()) > 0.01 * abs(L0)


def test_oblique_contact_that_stops_sliding_stays_below_the_slider(tmp_path, v_crit, alpha):
    """Tangentially at twice the normal speed the slip stops and the spring
    recoils: the tangential impulse below mu times the load integral."""
    v = 3 * v_crit
    case = run_pair(pair_case(tmp_path / "stick", v, vt=2 * v))
    V = speed_unit()
    _, load, _, t_contact = normal_integrals(v / V)
    J_load = MU * PAIR.Fpull * rest_overlap() / V * (load + t_contact)
    U = case["U"]
    Jt = 0.5 * MASS * ((U[1, 1] + case["vt"] / 2) - (U[0, 1] - case["vt"] / 2))
    assert 0.5 * J_load < Jt < J_load
    omega = case["L"][:, 2] / INERTIA
    slip = (U[0, 1] - U[1, 1]) + D / 2 * (omega[0] + omega[1])
    assert slip < 0


# ---- bad coefficients ------------------------------------------------------------

BAD = [
    ("e", 0.0, "(0, 1]"),
    ("e", 1.5, "(0, 1]"),
    ("mu", -0.1, "[0, inf)"),
    ("A", -1e-19, "0 or [1e-25, 1e-16]"),
    ("Dc", 0.0, "[1e-11, 1e-08]"),
    ("collisionResolutionSteps", 0.5, "[1, inf)"),
    ("forceRampTime", 0.0, "(0, inf)"),
]


@pytest.fixture(scope="module")
def bad_case(tmp_path_factory):
    case = pair_case(tmp_path_factory.mktemp("bad") / "case", 0.1)
    subprocess.run(["blockMesh", "-case", case["directory"]], check=True,
                   stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    props = os.path.join(case["directory"], "constant", "kinematicCloudProperties")
    with open(props) as fh:
        case["properties"] = fh.read()
    return case


def solver_error(case, **changes):
    """Rewrite the pair model's coefficients (and the material) and return
    the solver's error, whitespace collapsed."""
    props = os.path.join(case["directory"], "constant", "kinematicCloudProperties")
    text = case["properties"]
    material = {k: changes.pop(k) for k in ("youngsModulus", "poissonsRatio") if k in changes}
    block = coeffs_block(80, **changes)
    text = re.sub(r"(?s)collisionModel pairCollision;.*?\n    \}\n", lambda m: block, text,
                  count=1)
    for key, value in material.items():
        text = re.sub(r"(?m)^(\s*%s\s+)[^;\n]*;" % key, lambda m: m.group(1) + repr(value) + ";",
                      text)
    with open(props, "w") as fh:
        fh.write(text)
    proc = subprocess.run([SOLVER, "-case", case["directory"]], capture_output=True, text=True,
                          timeout=120)
    assert proc.returncode != 0, text
    return " ".join((proc.stdout + proc.stderr).split())


def assert_out_of_range(err, key, value, interval):
    """The message names the keyword, the value (printed at the case's
    writePrecision) and the range."""
    m = re.search(r"%s = (\S+) is outside the allowed range %s" % (re.escape(key),
                                                                  re.escape(interval)), err)
    assert m, err
    assert float(m.group(1)) == pytest.approx(value, rel=1e-12, abs=0)


@pytest.mark.parametrize("key,value,interval", BAD)
def test_bad_coefficient_stops_with_keyword_value_and_range(bad_case, key, value, interval):
    err = solver_error(bad_case, **{key: value})
    assert "FOAM FATAL IO ERROR" in err
    assert "Bad value of keyword '%s'" % key in err and "hertzDMTCoeffs" in err
    assert_out_of_range(err, key, value, interval)


def test_bad_switch_and_volume_factor(bad_case):
    err = solver_error(bad_case, useEquivalentSize="maybe")
    assert "useEquivalentSize = maybe is not one of on/off, yes/no, true/false" in err
    err = solver_error(bad_case, useEquivalentSize="yes", volumeFactor=0.0)
    assert_out_of_range(err, "volumeFactor", 0.0, "(0, inf)")


@pytest.mark.parametrize("key,value,interval", [("youngsModulus", 0.0, "[1000, 1e+13]"),
                                                 ("poissonsRatio", 0.5, "(-1, 0.5)")])
def test_bad_material_stops_naming_constant_properties(bad_case, key, value, interval):
    err = solver_error(bad_case, **{key: value})
    assert "Bad value of keyword '%s'" % key in err and "constantProperties" in err
    assert_out_of_range(err, key, value, interval)


def test_missing_restitution_stops(bad_case):
    err = solver_error(bad_case, e=None)
    assert "FOAM FATAL" in err and "'e'" in err
