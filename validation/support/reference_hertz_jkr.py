# SPDX-License-Identifier: GPL-3.0-or-later
"""A resolved JKR contact: the reference of cohesion hertzJKR.

Two spheres of effective radius R = r* and mass m* meet head-on at approach
speed v. Johnson, Kendall and Roberts' contact of radius a, with the work of
adhesion w = A/(12 pi Dc^2) (Hamaker's, as hertzDMT's) and E* of
materials.effective_modulus, has the repulsive force and the overlap

    F(a) = 4 E* a^3/(3 R) - sqrt(8 pi w E* a^3),
    delta(a) = a^2/R - sqrt(2 pi w a/E*).

The contact forms at first touch (delta = 0) with the radius a(0) at which
delta vanishes, holds on the branch a >= a_c (d delta/da > 0) and breaks at
a_c = (pi w R^2/(8 E*))^(1/3), delta_c = -3 a_c^2/R, where the overlap is
least: the pair departs at the speed it has there, and no force acts
beyond. Damping as hertzDMT's, Tsuji's eta = alpha sqrt(m* k_n) with the
contact's stiffness k_n = 2 E* a. A pair whose energy cannot take it to
delta_c is bound and sticks.

Integrated here in SI units by fixed-step RK4 in delta, a(delta) by
bisection on the branch: independent of the law's reduced-unit
Dormand-Prince integration (src/core/cohesionModels/hertzJKR).
"""
import math
from typing import NamedTuple

from cohesivehs.materials import effective_modulus

STEPS = 20000           # per the contact's time scale sqrt(m* delta_1/F_c)


class JKR(NamedTuple):
    """A pair's JKR constants [SI]."""
    R: float
    m: float
    E: float            # E*
    w: float

    @classmethod
    def of(cls, d1, d2, rho1, rho2, E, nu, A, Dc):
        m1, m2 = (math.pi / 6 * rho * d**3 for rho, d in ((rho1, d1), (rho2, d2)))
        R = 0.5 * d1 * 0.5 * d2 / (0.5 * d1 + 0.5 * d2)
        return cls(R, m1 * m2 / (m1 + m2), effective_modulus(E, nu),
                   A / (12 * math.pi * Dc**2))

    @property
    def pull_off(self):
        """F_c = 1.5 pi w R, the pull-off force under a fixed load [N]."""
        return 1.5 * math.pi * self.w * self.R

    @property
    def a_c(self):
        return (math.pi * self.w * self.R**2 / (8 * self.E)) ** (1 / 3)

    @property
    def a_touch(self):
        """The contact radius at delta = 0."""
        return (2 * math.pi * self.w * self.R**2 / self.E) ** (1 / 3)

    @property
    def delta_c(self):
        return -3 * self.a_c**2 / self.R

    def overlap(self, a):
        return a * a / self.R - math.sqrt(2 * math.pi * self.w * a / self.E)

    def force(self, a):
        return 4 * self.E * a**3 / (3 * self.R) - math.sqrt(8 * math.pi * self.w * self.E * a**3)

    def radius(self, delta):
        """a(delta) on the branch a >= a_c: Newton from above the root (the
        overlap is convex in a, so the iterates fall to it monotonically)."""
        lo = self.a_c
        if delta <= self.delta_c:
            return lo
        c = math.sqrt(2 * math.pi * self.w / self.E)
        a = max(2 * lo, 2 * math.sqrt(self.R * max(delta, 0.0)) + lo)
        while self.overlap(a) < delta:
            a *= 2
        for _ in range(200):
            step = (self.overlap(a) - delta) / (2 * a / self.R - 0.5 * c / math.sqrt(a))
            a = max(a - step, lo)
            if step <= 1e-15 * a:
                break
        return a

    def work(self, a):
        """The contact's potential energy at radius a on the branch from
        first touch, int F d delta [J] (m* delta'' = -F): F d delta is a
        polynomial in sqrt(a)."""
        R, E, w = self.R, self.E, self.w
        c1 = 4 * E / (3 * R)
        c2 = math.sqrt(8 * math.pi * w * E)
        b1 = 2 / R
        b2 = 0.5 * math.sqrt(2 * math.pi * w / E)
        # F dd/da = (c1 a^3 - c2 a^1.5)(b1 a - b2 a^-0.5)
        def primitive(x):
            return (c1 * b1 * x**5 / 5 - c1 * b2 * x**3.5 / 3.5 - c2 * b1 * x**3.5 / 3.5
                    + c2 * b2 * x**2 / 2)
        return primitive(a) - primitive(self.a_touch)

    def critical_speed_undamped(self):
        """Without damping the energy the breakage takes, work(a_c) > 0 (the
        pull on the way out from delta = 0 to delta_c), sets the sticking
        speed: sqrt(2 work(a_c)/m*)."""
        return math.sqrt(2 * self.work(self.a_c) / self.m)


def departure(p, v, alpha, steps=STEPS):
    """Departure speed of a head-on contact at approach speed v (0: it
    sticks), by RK4 in delta with a fixed step."""
    return contact(p, v, alpha, steps)[0]


def contact(p, v, alpha, steps=STEPS):
    """(departure speed, slider load) of a head-on contact at approach speed
    v: the load int (F(a) + 2 F_c) dt [N s] that a Coulomb slider bears (the
    soft sphere's |F_ne + 2 F_pulloff|), integrated at RK4's stages as a
    third state; inf for a pair that sticks."""
    scale = math.sqrt(p.m * (p.a_c**2 / p.R) / p.pull_off)
    hertz = (p.m**2 / (p.E**2 * p.R * max(v, 1e-300))) ** 0.2
    dt = min(scale, hertz) / steps

    def accel(delta, rate):
        a = p.radius(delta)
        eta = alpha * math.sqrt(p.m * 2 * p.E * a)
        return (-p.force(a) - eta * rate) / p.m

    def load(delta):
        return p.force(p.radius(delta)) + 2 * p.pull_off

    def rk4(delta, rate, h):
        a1 = accel(delta, rate)
        r2 = rate + 0.5 * h * a1
        a2 = accel(delta + 0.5 * h * rate, r2)
        r3 = rate + 0.5 * h * a2
        a3 = accel(delta + 0.5 * h * r2, r3)
        r4 = rate + h * a3
        a4 = accel(delta + h * r3, r4)
        carried = h / 6 * (load(delta) + 2 * load(delta + 0.5 * h * rate)
                           + 2 * load(delta + 0.5 * h * r2) + load(delta + h * r3))
        return (delta + h / 6 * (rate + 2 * r2 + 2 * r3 + r4),
                rate + h / 6 * (a1 + 2 * a2 + 2 * a3 + a4), carried)

    end = p.delta_c
    delta, rate, borne = 0.0, v, 0.0
    for _ in range(1000 * steps):
        new_delta, new_rate, carried = rk4(delta, rate, dt)
        if new_delta <= end and new_rate < 0:
            # The breakage within the step: bisection on the partial step
            lo, hi = 0.0, dt
            for _ in range(100):
                h = 0.5 * (lo + hi)
                d, r, _ = rk4(delta, rate, h)
                lo, hi = (h, hi) if d > end else (lo, h)
            _, r, carried = rk4(delta, rate, 0.5 * (lo + hi))
            return -r, borne + carried
        delta, rate, borne = new_delta, new_rate, borne + carried
        # Damping only removes energy: short of the breakage's, it sticks
        if 0.5 * p.m * rate**2 + p.work(p.radius(delta)) - p.work(p.a_c) < 0:
            return 0.0, math.inf
    raise RuntimeError("the JKR contact at %g m/s did not end" % v)


def critical_speed(p, alpha, rel=1e-7, steps=STEPS):
    """The sticking speed of the resolved contact, by bisection in log v."""
    def sticks(v):
        return departure(p, v, alpha, steps) == 0
    lo = hi = p.critical_speed_undamped()
    while not sticks(lo):
        lo /= 2
    while sticks(hi):
        hi *= 2
    while hi / lo - 1 > rel:
        mid = math.sqrt(lo * hi)
        lo, hi = (mid, hi) if sticks(mid) else (lo, mid)
    return math.sqrt(lo * hi)
