# SPDX-License-Identifier: GPL-3.0-or-later
"""A Python implementation of hertzDMT's reduced resolved contact, written
from its equations (src/core/cohesionModels/hertzDMT/hertzDMT.H), to check the
C++ law's damping, critical speed and table to their own accuracy. It
shares nothing with the C++ code; of the package only E* (materials).

In units of the overlap delta0 = (F/K)^(2/3), K = (4/3) E* sqrt(r*),
F = A r*/(6 Dc^2), and the speed V = sqrt(F delta0/m*), the head-on contact is

    x'' = a - x^(3/2) - alpha sqrt(3/2) x^(1/4) x'      while x > 0,

a = 1 with adhesion and 0 without; alpha is Tsuji's, eta = alpha sqrt(m* k_n)
with k_n = 2 E* sqrt(r* delta). Integrated by adaptive Dormand-Prince 5(4)
(relative tolerance 1e-10 on overlap and speed), started with a tiny step and
kept to half the way out near x = 0, where x^(1/4) is singular.
"""
import math

from cohesivehs import materials

TOL = 1e-10
TABLE_SPAN = 1e4            # the table's last speed over the critical one
TABLE_INTERVALS = 128

_A = [[], [1 / 5], [3 / 40, 9 / 40], [44 / 45, -56 / 15, 32 / 9],
      [19372 / 6561, -25360 / 2187, 64448 / 6561, -212 / 729],
      [9017 / 3168, -355 / 33, 46732 / 5247, 49 / 176, -5103 / 18656]]
_B5 = [35 / 384, 0, 500 / 1113, 125 / 192, -2187 / 6784, 11 / 84, 0]
_B4 = [5179 / 57600, 0, 7571 / 16695, 393 / 640, -92097 / 339200, 187 / 2100, 1 / 40]


def _step(x, u, h, a, beta):
    """One step: fifth-order state and the difference to the fourth order."""
    def accel(x, u):
        return a if x <= 0 else a - x**1.5 - beta * x**0.25 * u
    kx, ku = [], []
    for row in _A + [_B5[:6]]:
        xi = x + h * sum(c * k for c, k in zip(row, kx))
        ui = u + h * sum(c * k for c, k in zip(row, ku))
        kx.append(ui)
        ku.append(accel(xi, ui))
    dx5 = h * sum(c * k for c, k in zip(_B5, kx))
    du5 = h * sum(c * k for c, k in zip(_B5, ku))
    dx4 = h * sum(c * k for c, k in zip(_B4, kx))
    du4 = h * sum(c * k for c, k in zip(_B4, ku))
    return x + dx5, u + du5, dx5 - dx4, du5 - du4


def departure(v, alpha, adhesion=True, floor=0.0):
    """Reduced departure speed at reduced approach speed v; 0 once the
    energy shows it will be below floor (floor 0: the pair is bound)."""
    a, beta = (1.0 if adhesion else 0.0), alpha * math.sqrt(1.5)
    u_scale = max(v, 1.0)
    x_scale = u_scale**0.8
    x, u, h = 0.0, v, 1e-10 * x_scale / u_scale
    for _ in range(100000):
        if u < 0 and x > 1e-13 * x_scale:
            h = min(h, 0.5 * x / -u)
        x5, u5, ex, eu = _step(x, u, h, a, beta)
        err = max(abs(ex) / (TOL * x_scale), abs(eu) / (TOL * u_scale))
        if err <= 1:
            if x5 <= 0:
                return -_landing_speed(x, u, h, x5, x_scale, a, beta)
            x, u = x5, u5
            if u * u + 0.8 * x**2.5 - 2 * a * x < floor * floor:
                return 0.0
        h *= min(5.0, max(0.2, 0.9 * err**-0.2)) if err > 0 else 5.0
    raise RuntimeError(f"contact at v = {v} did not end")


def _landing_speed(x, u, h, x_end, x_scale, a, beta):
    lo, hi, hh = 0.0, h, h * x / (x - x_end)
    for _ in range(100):
        xe, ue, _, _ = _step(x, u, hh, a, beta)
        if abs(xe) <= 1e-15 * x_scale:
            break
        lo, hi = (hh, hi) if xe > 0 else (lo, hh)
        newton = hh - xe / ue if ue < 0 else lo
        hh = newton if lo < newton < hi else 0.5 * (lo + hi)
    return ue


def damping_for(e):
    """alpha whose dry restitution is e, by bisection."""
    def restitutes(alpha):
        return departure(1.0, alpha, adhesion=False, floor=e) > e
    lo, hi = 0.0, 1.0
    while restitutes(hi):
        lo, hi = hi, 2 * hi
    while hi - lo > 1e-13 * hi:
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if restitutes(mid) else (lo, mid)
    return 0.5 * (lo + hi)


def sticking_speed(alpha):
    """Reduced critical approach speed, by bisection in log v."""
    def sticks(v):
        return departure(v, alpha) == 0
    lo = hi = 1.0
    while not sticks(lo):
        lo /= 2
    while sticks(hi):
        hi *= 2
    while hi / lo - 1 > 1e-12:
        mid = math.sqrt(lo * hi)
        lo, hi = (mid, hi) if sticks(mid) else (lo, mid)
    return math.sqrt(lo * hi)


def restitution(v, alpha):
    return departure(v, alpha) / v


def speed_unit(mEff, rEff, A, E, nu, Dc=2e-10):
    """V = sqrt(F delta0/m*) [m/s]."""
    F = A * rEff / (6 * Dc**2)
    K = 4 / 3 * materials.effective_modulus(E, nu) * math.sqrt(rEff)
    return math.sqrt(F * (F / K) ** (2 / 3) / mEff)


def table_midpoints(v_crit):
    """Reduced speeds half-way between the table's, evenly in
    q = sqrt(ln(v/v_crit))."""
    dq = math.sqrt(math.log(TABLE_SPAN)) / TABLE_INTERVALS
    return [v_crit * math.exp(((i + 0.5) * dq) ** 2) for i in range(TABLE_INTERVALS)]
