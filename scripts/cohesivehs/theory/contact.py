# SPDX-License-Identifier: GPL-3.0-or-later
"""A resolved single contact against the cohesive hard-sphere law.

Two spheres meet head-on at approach speed v. The reference integrates their
normal overlap delta (> 0 in contact) in small steps from first touch to
separation:

    m* delta'' = -k delta^(3/2) - eta delta^(1/4) delta' + F_pull

with Hertz's k = (4/3) E* sqrt(r*), E* = E/(2(1 - nu^2)) and r*, m* as in the
law (src/core/collisionLaw/model.md); the Tsuji-type damping eta = alpha sqrt(m* k), alpha
tuned so that without adhesion the restitution is the dry e (speed independent
for this damping); and a DMT-style adhesion, the constant pull-off force
F_pull = A r*/(6 Dc^2) that hamakerContact applies, acting while in contact.
The effective restitution is the exit speed over v; a pair whose energy
(kinetic + elastic - F_pull delta) falls below zero can never reach
delta = 0 again and sticks (e_eff = 0: an agglomerate).

Against it, the hard-sphere law: the same head-on pairs through the
calculator cohesiveCollide (hamakerContact, Ct = 1.43), one exchange each,
and with hertzDMT, the law whose Jn,c reproduces this contact's outcome.
"""
import copy
import functools
import math
import os
import subprocess
import tempfile
import time
from dataclasses import dataclass
from typing import NamedTuple

from .. import calculator as cc
from .. import materials
from ..materials import PAPER_COEFFS, effective_modulus, effective_properties

# Hertz's impact duration t_c = HERTZ_TIME (m*^2/(E*^2 r* v))^(1/5), E* the
# Hertz modulus (the paper's E* for one material): t_c = 2 (delta_max/v)
# int_0^1 (1 - u^(5/2))^(-1/2) du, delta_max = (15 m* v^2/(16 E* sqrt(r*)))^(2/5)
HERTZ_INTEGRAL = 0.4 * math.gamma(0.4) * math.gamma(0.5) / math.gamma(0.9)
HERTZ_TIME = 2 * HERTZ_INTEGRAL * (15 / 16) ** 0.4          # 2.868, Johnson's 2.87

STEPS_PER_CONTACT = 4000
STICK_AFTER = 200           # contact times in contact without separating: stuck


@dataclass(frozen=True)
class Pair:
    """Two spheres of one material, the paper's 10 um quartz by default."""
    d1: float = materials.D
    d2: float = materials.D
    rho1: float = materials.RHO
    rho2: float = materials.RHO
    E: float = materials.E
    nu: float = materials.NU
    A: float = materials.A
    Dc: float = materials.DC
    e: float = materials.RESTITUTION

    @property
    def mEff(self):
        return effective_properties(self.d1, self.d2, self.rho1, self.rho2)[0]

    @property
    def rEff(self):
        return effective_properties(self.d1, self.d2, self.rho1, self.rho2)[1]

    @property
    def EEff(self):
        return effective_modulus(self.E, self.nu)

    @property
    def kHertz(self):
        return 4 / 3 * self.EEff * math.sqrt(self.rEff)

    @property
    def Fpull(self):
        return self.A * self.rEff / (6 * self.Dc**2)

    def coeffs(self, cohesion="hamakerContact"):
        """The calculator's coefficients for this pair and cohesion law."""
        c = copy.deepcopy(PAPER_COEFFS)
        c["e"] = self.e
        c["cohesion"] = cohesion
        for law in ("hamakerContactCoeffs", "hertzDMTCoeffs"):
            c[law].update(A=self.A, E=self.E, nu=self.nu, Dc=self.Dc)
        return c


def hertz_contact_time(pair, v):
    return HERTZ_TIME * (pair.mEff**2 / (pair.EEff**2 * pair.rEff * v)) ** 0.2


def hertz_max_overlap(pair, v):
    return (15 * pair.mEff * v**2 / (16 * pair.EEff * math.sqrt(pair.rEff))) ** 0.4


def well_speed(pair):
    """The approach speed whose kinetic energy is the depth of the adhesion
    well, -min(2/5 k delta^(5/2) - F_pull delta) = (3/5) F_pull delta_eq."""
    delta_eq = (pair.Fpull / pair.kHertz) ** (2 / 3)
    return math.sqrt(1.2 * pair.Fpull * delta_eq / pair.mEff)


class Contact(NamedTuple):
    outcome: str            # bounce | agglomerate, as the calculator says
    e_eff: float            # exit speed / approach speed; 0 for an agglomerate
    steps: int
    contact_time: float     # [s], to separation (or to when it was found stuck)
    max_overlap: float      # [m]
    seconds: float          # wall time of the integration
    slider_load: float      # [N s], int (k delta^(3/2) + F_pull) dt: the
                            # load that a Coulomb slider bears, the soft
                            # sphere's |F_rep| + F_adh (PairHertzDMT)


def collide(pair, v, alpha, adhesion=True, steps_per_contact=STEPS_PER_CONTACT):
    """One head-on contact at approach speed v, integrated by RK4."""
    start = time.perf_counter()
    m, k = pair.mEff, pair.kHertz
    eta = alpha * math.sqrt(m * k)
    F = pair.Fpull if adhesion else 0.0
    # The step resolves the faster of the approach and the fall into the well
    dt = hertz_contact_time(pair, max(v, well_speed(pair)) if adhesion else v) \
        / steps_per_contact

    def accel(delta, rate):
        # The in-contact force continued past delta = 0 (a final stage may
        # land just outside): constant F_pull, no Hertz or damping there
        d = max(delta, 0.0)
        root = math.sqrt(d)
        return (F - k * d * root - eta * math.sqrt(root) * rate) / m

    def load(delta):
        return k * max(delta, 0.0) ** 1.5 + F

    def rk4(delta, rate, h):
        # The slider's load integrated at the same stages, a third state
        a1 = accel(delta, rate)
        a2 = accel(delta + 0.5 * h * rate, rate + 0.5 * h * a1)
        r2 = rate + 0.5 * h * a1
        a3 = accel(delta + 0.5 * h * r2, rate + 0.5 * h * a2)
        r3 = rate + 0.5 * h * a2
        a4 = accel(delta + h * r3, rate + h * a3)
        r4 = rate + h * a3
        carried = h / 6 * (load(delta) + 2 * load(delta + 0.5 * h * rate)
                           + 2 * load(delta + 0.5 * h * r2) + load(delta + h * r3))
        return (delta + h / 6 * (rate + 2 * r2 + 2 * r3 + r4),
                rate + h / 6 * (a1 + 2 * a2 + 2 * a3 + a4), carried)

    delta, rate, t, steps, max_overlap, borne = 0.0, v, 0.0, 0, 0.0, 0.0
    max_steps = STICK_AFTER * steps_per_contact
    while steps < max_steps:
        new_delta, new_rate, carried = rk4(delta, rate, dt)
        steps += 1
        if new_delta <= 0.0:
            # Land on delta = 0 within the step: Newton on the partial step,
            # kept inside the bracket [a, b] where delta changes sign
            a, b, h = 0.0, dt, dt * delta / (delta - new_delta)
            for _ in range(60):
                end_delta, end_rate, end_carried = rk4(delta, rate, h)
                if abs(end_delta) <= 1e-14 * max_overlap:
                    break
                a, b = (h, b) if end_delta > 0 else (a, h)
                h -= end_delta / end_rate
                if not a < h < b:
                    h = 0.5 * (a + b)
            return Contact("bounce", -end_rate / v, steps, t + h, max_overlap,
                           time.perf_counter() - start, borne + end_carried)
        delta, rate, t, borne = new_delta, new_rate, t + dt, borne + carried
        max_overlap = max(max_overlap, delta)
        # Damping only removes energy: below zero the pair cannot get out
        energy = 0.5 * m * rate**2 + 0.4 * k * delta**2.5 - F * delta
        if energy < 0.0:
            break
    return Contact("agglomerate", 0.0, steps, t, max_overlap,
                   time.perf_counter() - start, math.inf)


@functools.lru_cache(maxsize=None)
def tuned_alpha(pair, v=0.1, steps_per_contact=STEPS_PER_CONTACT, tol=1e-10):
    """The damping alpha whose restitution without adhesion is pair.e, by
    bisection (restitution falls as alpha grows)."""
    def e_dry(alpha):
        return collide(pair, v, alpha, adhesion=False,
                       steps_per_contact=steps_per_contact).e_eff
    lo, hi = 0.0, 1.0
    while e_dry(hi) > pair.e:
        hi *= 2
    while hi - lo > tol:
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if e_dry(mid) > pair.e else (lo, mid)
    return 0.5 * (lo + hi)


def critical_speed(pair, alpha, lo=1e-4, hi=1.0, rel=1e-6,
                   steps_per_contact=STEPS_PER_CONTACT):
    """The resolved model's critical sticking speed, by bisection in log v:
    sticks at lo, bounces at hi."""
    def sticks(v):
        return collide(pair, v, alpha, steps_per_contact=steps_per_contact
                       ).outcome == "agglomerate"
    if not sticks(lo) or sticks(hi):
        raise RuntimeError(f"no sticking threshold in [{lo}, {hi}] m/s")
    while hi / lo - 1 > rel:
        mid = math.sqrt(lo * hi)
        lo, hi = (mid, hi) if sticks(mid) else (lo, mid)
    return math.sqrt(lo * hi)


def head_on(pair, v):
    """The calculator's head-on, spin-free pair approaching at v."""
    return cc.pair_at_contact(pair.d1, pair.d2, (1, 0, 0), (v, 0, 0), (0, 0, 0),
                              rho1=pair.rho1, rho2=pair.rho2)


def hard_sphere_curve(pair, speeds, cohesion="hamakerContact"):
    """(outcome, e_eff) of the hard-sphere law at each approach speed."""
    curve = []
    pairs = [head_on(pair, v) for v in speeds]
    for v, r in zip(speeds, cc.run(pair.coeffs(cohesion), pairs)):
        bounce = r["outcome"] == "bounce"
        curve.append((r["outcome"], (r["U2"] - r["U1"])[0] / v if bounce else 0.0))
    return curve


def calculator_seconds(pair, v, count, repeats=3):
    """Best-of-repeats wall time of one calculator run on count pairs."""
    text = cc.dictionary_text(pair.coeffs(), [head_on(pair, v)] * count)
    with tempfile.TemporaryDirectory() as tmp:
        path = os.path.join(tmp, "pairs.dict")
        with open(path, "w") as fh:
            fh.write(text)
        best = math.inf
        for _ in range(repeats):
            start = time.perf_counter()
            subprocess.run([cc.executable(), path], cwd=tmp, check=True,
                           stdout=subprocess.DEVNULL)
            best = min(best, time.perf_counter() - start)
    return best


def hard_sphere_cost(pair, v=0.1, many=10000, few=10):
    """Wall time per pair of the calculator, its start-up taken out by the
    difference of a large and a small batch. Reading each pair from the
    dictionary and writing its JSON line are in it: an upper bound of the law."""
    return (calculator_seconds(pair, v, many) - calculator_seconds(pair, v, few)) \
        / (many - few)


def rescaled_hamaker(E, A=materials.A):
    """The Hamaker constant that gives a Hertz-DMT contact of modulus E the
    critical speed it has at the paper's E with A: with delta0 = (F/K)^(2/3) and
    V = sqrt(F delta0/m*), the reduced contact depends on alpha alone and
    v_crit ~ V ~ F^(5/6) K^(-1/3), K ~ E*, so F ~ A must go as E^(2/5)."""
    return A * (E / materials.E) ** 0.4
