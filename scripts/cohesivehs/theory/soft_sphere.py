"""OpenFOAM's soft-sphere pairCollision (pairSpringSliderDashpot) set beside
the cohesive hard-sphere model: its head-on contact law, the damping alpha
that gives a restitution e, the cohesionEnergyDensity that gives a critical
sticking speed, and the dictionary block of a case.

The head-on law of PairSpringSliderDashpot::evaluatePair (v1912), overlap
delta, approach speed delta' > 0, reduced mass M, reduced radius R = d1 d2 /
(2 (d1 + d2)), E* = E / (2 (1 - nu^2)):

    M delta'' = -kN delta^b - etaN delta' + gamma A(delta)
    kN = (4/3) sqrt(R) E*,  etaN = alpha sqrt(M kN) delta^(1/4)

with A(delta) the area of the circle where the spheres intersect and gamma
the cohesionEnergyDensity [J/m3]. The cohesion term depends on delta alone,
so it is conservative: a pair sticks only when the damping takes away, in
its first pass, the kinetic energy it came with plus what the cohesive well
gave. For small overlaps A = 2 pi R delta and, with b = 3/2, the law scales:
delta in units of delta_eq = (2 pi gamma R / kN)^2 (where the Hertz and the
cohesive force balance) and time in units of sqrt(M / (kN delta_eq^(1/2)))
leave x'' = -x^(3/2) + x - alpha x^(1/4) x', which depends on alpha alone.
So the critical speed is v_crit = C(alpha) sqrt(kN delta_eq^(5/2) / M),
proportional to gamma^(5/2) as long as delta_eq << d (at the channel's
calibration delta_eq = 0.014 d, and doubling gamma multiplies v_crit by 5.40
rather than 2^2.5 = 5.66). critical_speed() integrates the dimensional law
itself (exact A(delta)); cohesion_for_speed() inverts it, iterating with that
scaling.
"""
import math

import numpy as np

from ..materials import D, NU, RHO, effective_modulus, sphere_mass

# The exponent b of the normal spring: Hertz
B_HERTZ = 1.5


def reduced(d1, d2, rho1, rho2):
    """Reduced mass and the R of PairSpringSliderDashpot."""
    m1, m2 = sphere_mass(d1, rho1), sphere_mass(d2, rho2)
    return m1 * m2 / (m1 + m2), 0.5 * d1 * d2 / (d1 + d2)


def overlap_area(r1, r2, dist):
    """PairSpringSliderDashpot::overlapArea: the intersection circle's area."""
    return (math.pi / 4 / dist ** 2
            * (-dist + r1 - r2) * (-dist - r1 + r2) * (-dist + r1 + r2) * (dist + r1 + r2))


def head_on(v0, E, nu, d, rho, alpha, gamma, steps_per_contact=4000):
    """Integrate head-on contacts of two equal spheres at approach speeds v0
    (an array) by RK4. Returns (stuck, vOut): whether each pair was trapped
    (total energy below zero while in contact: it can never leave) and the
    separation speed of those that left (nan for stuck)."""
    v0 = np.atleast_1d(np.asarray(v0, float))
    M, R = reduced(d, d, rho, rho)
    Es = effective_modulus(E, nu)
    kN = 4.0 / 3.0 * math.sqrt(R) * Es
    r = d / 2
    # Hertz contact duration 2.87 (M^2 / (R Es^2 v))^(1/5), per pair
    tc = 2.87 * (M ** 2 / (R * Es ** 2 * v0)) ** 0.2
    if gamma > 0:
        # The cohesive well's own time scale bounds the step of slow pairs
        delta_eq = (2 * math.pi * gamma * R / kN) ** 2
        tc = np.minimum(tc, 2 * math.pi * math.sqrt(M / (kN * math.sqrt(delta_eq))))
    h = tc / steps_per_contact

    def rhs(x, v, w):
        xp = np.maximum(x, 0.0)
        area = overlap_area(r, r, d - xp) if gamma > 0 else 0.0
        a = (-kN * xp ** B_HERTZ - alpha * math.sqrt(M * kN) * xp ** 0.25 * v
             + gamma * area) / M
        return v, a, gamma * area * v

    x = np.zeros_like(v0)
    v = v0.copy()
    w = np.zeros_like(v0)               # work of the cohesive force so far
    stuck = np.zeros(v0.shape, bool)
    done = np.zeros(v0.shape, bool)
    vout = np.full(v0.shape, np.nan)
    for _ in range(200 * steps_per_contact):
        k1 = rhs(x, v, w)
        k2 = rhs(x + h / 2 * k1[0], v + h / 2 * k1[1], w + h / 2 * k1[2])
        k3 = rhs(x + h / 2 * k2[0], v + h / 2 * k2[1], w + h / 2 * k2[2])
        k4 = rhs(x + h * k3[0], v + h * k3[1], w + h * k3[2])
        live = ~done
        x = np.where(live, x + h / 6 * (k1[0] + 2 * k2[0] + 2 * k3[0] + k4[0]), x)
        v = np.where(live, v + h / 6 * (k1[1] + 2 * k2[1] + 2 * k3[1] + k4[1]), v)
        w = np.where(live, w + h / 6 * (k1[2] + 2 * k2[2] + 2 * k3[2] + k4[2]), w)
        energy = 0.5 * M * v ** 2 + 0.4 * kN * np.maximum(x, 0) ** 2.5 - w
        left = live & (x <= 0) & (v < 0)
        vout[left] = -v[left]
        trapped = live & (x > 0) & (energy < 0)
        stuck |= trapped
        done |= left | trapped
        if done.all():
            return stuck, vout
    raise RuntimeError("head-on contacts neither left nor were trapped")


def alpha_for_restitution(e, E=1e6, nu=NU, d=D, rho=RHO):
    """The damping alpha of pairSpringSliderDashpot that gives the normal
    restitution e without cohesion (e does not depend on speed with b = 3/2
    and the delta^(1/4) damping; found by bisection, to 1e-6 in e)."""
    lo, hi = 0.0, 2.0
    while hi - lo > 1e-7:
        mid = 0.5 * (lo + hi)
        _, vout = head_on([0.1], E, nu, d, rho, mid, 0.0, steps_per_contact=2000)
        if vout[0] / 0.1 > e:
            lo = mid
        else:
            hi = mid
    return 0.5 * (lo + hi)


def restitution_for_alpha(alpha):
    """The normal restitution e of pairSpringSliderDashpot's (and
    wallSpringSliderDashpot's) damping alpha without cohesion: Tsuji et
    al.'s law (b = 3/2, a damping alpha sqrt(M kN) delta^(1/4)) scales to
    x'' = -x^(3/2) - alpha x^(1/4) x', so that e depends on alpha alone
    (not on speed, size, density or modulus; it has no closed form): the
    head-on contact integrated (head_on, to about 1e-6 in e)."""
    if alpha < 0:
        raise ValueError("alpha must be >= 0, not %r" % alpha)
    _, vout = head_on([0.1], 1e6, NU, D, RHO, alpha, 0.0, steps_per_contact=8000)
    return float(min(1.0, vout[0] / 0.1))


def critical_speed(gamma, E, nu, d, rho, alpha, lo=1e-5, hi=10.0, rounds=4, points=24):
    """The approach speed below which a head-on pair sticks (a grid of speeds,
    refined: relative bracket about 1e-5)."""
    for _ in range(rounds):
        speeds = np.geomspace(lo, hi, points)
        stuck, _ = head_on(speeds, E, nu, d, rho, alpha, gamma)
        if stuck[-1] or not stuck[0]:
            raise RuntimeError("no critical speed in [%g, %g] m/s" % (lo, hi))
        k = int(np.argmin(stuck))
        if stuck[k:].any():
            raise RuntimeError("sticking is not a single speed range")
        lo, hi = speeds[k - 1], speeds[k]
    return math.sqrt(lo * hi)


def cohesion_for_speed(v_target, E, nu, d, rho, alpha, gamma0=1e4, tol=1e-4):
    """cohesionEnergyDensity whose critical speed is v_target: iterate
    gamma <- gamma (v_target / v_crit(gamma))^(2/5), the small-overlap
    scaling, on the integrated law. Returns (gamma, v_crit(gamma))."""
    gamma = gamma0
    for _ in range(20):
        v = critical_speed(gamma, E, nu, d, rho, alpha)
        if abs(v / v_target - 1) < tol:
            return gamma, v
        gamma *= (v_target / v) ** 0.4
    raise RuntimeError("cohesionEnergyDensity did not converge")


def pair_collision_dict(d, alpha, gamma, mu, resolution, E_wall, nu_wall):
    """The pairCollision block of kinematicCloudProperties' subModels:
    pairSpringSliderDashpot between particles, wallSpringSliderDashpot with
    smooth elastic walls (alpha 0, mu 0, no cohesion), as the hard-sphere
    model's walls."""
    return """collisionModel pairCollision;

    pairCollisionCoeffs
    {
        // The largest particle diameter: pairs further apart never touch
        maxInteractionDistance  %(d)r;
        writeReferredParticleCloud no;
        pairModel       pairSpringSliderDashpot;
        pairSpringSliderDashpotCoeffs
        {
            useEquivalentSize   no;
            alpha               %(alpha)r;
            b                   1.5;
            mu                  %(mu)r;
            cohesionEnergyDensity %(gamma)r;
            collisionResolutionSteps %(res)r;
        }
        wallModel       wallSpringSliderDashpot;
        wallSpringSliderDashpotCoeffs
        {
            useEquivalentSize   no;
            collisionResolutionSteps %(res)r;
            youngsModulus       %(E)r;
            poissonsRatio       %(nu)r;
            alpha               0;
            b                   1.5;
            mu                  0;
            cohesionEnergyDensity 0;
        }
    }
""" % {"d": float(d), "alpha": float(alpha), "gamma": float(gamma), "mu": float(mu),
       "res": float(resolution), "E": float(E_wall), "nu": float(nu_wall)}
