"""An independent Python implementation of the cohesive hard-sphere law,
written from the paper's closed forms (Eqs. 8a-d, 14a-d, 20-27, 29-31) rather
than from the C++ code's impulse arithmetic, so that the two check each other.
"""
import math

import numpy as np

MAX_REPEATS = 100  # the C++ law's cap on immediate re-collisions


def jnc_hamaker(mEff, rEff, nG0, A, E, nu, Dc=2e-10, Ct=1.43):
    """Eq. 31 and Eq. 29: (Jnc, tc)."""
    EEff = 1.0 / (2 * (1 - nu**2) / E)
    tc = Ct * (mEff**2 / (EEff**2 * rEff * nG0)) ** 0.2
    return tc * A * rEff / (6 * Dc**2), tc


def cohesion_impulse(coeffs, mEff, rEff, nG0, material=None):
    """Jnc and tc of coeffs' law; with material (youngsModulus,
    poissonsRatio of the particle) coeffs are a wall's, whose E and nu are
    the wall's."""
    law = coeffs["cohesion"]
    if law == "none":
        return 0.0, 0.0
    if law == "constantImpulse":
        return coeffs["constantImpulseCoeffs"]["Jnc"], 0.0
    h = coeffs["hamakerContactCoeffs"]
    E, nu = h["E"], h["nu"]
    if material is not None:
        # The E, nu of one material that give the wall contact's E*
        EEff = 1 / ((1 - nu**2) / E + (1 - material["poissonsRatio"]**2)
                    / material["youngsModulus"])
        E, nu = 2 * EEff, 0.0
    return jnc_hamaker(mEff, rEff, nG0, A=h["A"], E=E, nu=nu,
                       Dc=h.get("Dc", 2e-10), Ct=h.get("Ct", 1.43))


class Sphere:
    def __init__(self, d, rho, x, U, omega):
        self.r = d / 2
        self.m = rho * math.pi * d**3 / 6
        self.I = 0.4 * self.m * self.r**2
        self.x = np.asarray(x, float)
        self.U = np.asarray(U, float)
        self.omega = np.asarray(omega, float)


def one_exchange(coeffs, s1, s2, n):
    """The paper's post-collision velocities of one exchange and the
    quantities that decide agglomeration."""
    e, f = coeffs["e"], coeffs["f"]
    M = s1.m + s2.m
    mEff = s1.m * s2.m / M
    rEff = s1.r * s2.r / (s1.r + s2.r)
    G0 = s1.U - s2.U
    nG0 = n @ G0
    Jnc, tc = cohesion_impulse(coeffs, mEff, rEff, nG0)
    Jna = -mEff * (1 + e) * nG0
    Gct0 = G0 - nG0 * n + s1.r * np.cross(s1.omega, n) + s2.r * np.cross(s2.omega, n)
    slip = np.linalg.norm(Gct0)
    t = Gct0 / slip if slip > 0 else np.zeros(3)
    # Eq. 12 form of the sliding criterion (with Eq. 9), cohesion included
    sliding = f * (-Jna + Jnc) < (2 / 7) * mEff * slip
    nxt = np.cross(n, t)
    if sliding:
        Jt = (Jna - Jnc) * f                                    # Eq. 7
        U1 = s1.U + Jnc / s1.m * (n - f * t) - s2.m / M * (1 + e) * nG0 * (n + f * t)
        U2 = s2.U - Jnc / s2.m * (n - f * t) + s1.m / M * (1 + e) * nG0 * (n + f * t)
        w1 = s1.omega + 5 / (2 * s1.r) * nxt * f * (-Jnc / s1.m - s2.m / M * (1 + e) * nG0)
        w2 = s2.omega + 5 / (2 * s2.r) * nxt * f * (-Jnc / s2.m - s1.m / M * (1 + e) * nG0)
    else:
        Jt = -(2 / 7) * mEff * slip                              # Eq. 13
        U1 = s1.U + (Jnc / s1.m - s2.m / M * (1 + e) * nG0) * n - 2 / 7 * s2.m / M * slip * t
        U2 = s2.U - (Jnc / s2.m - s1.m / M * (1 + e) * nG0) * n + 2 / 7 * s1.m / M * slip * t
        w1 = s1.omega - 5 / (7 * s1.r) * s2.m / M * slip * nxt
        w2 = s2.omega - 5 / (7 * s2.r) * s1.m / M * slip * nxt
    Jtl = -mEff * (t @ G0)                                       # Eq. 18
    captured_n = Jnc > mEff * e * nG0                            # Eq. 20
    captured_t = Jt < Jtl                                        # Eq. 21
    return dict(Jna=Jna, Jnc=Jnc, Jt=Jt, tc=tc, sliding=sliding,
                captured_n=captured_n, captured_t=captured_t,
                U1=U1, U2=U2, omega1=w1, omega2=w2)


def agglomerate(coeffs, s1, s2, n):
    """Eqs. 22-27. Eq. 24's centre x1 + a1 n, a1 = (r1 + r2) m2/M, is the
    centre of mass at contact; the centre of mass also for a pair that
    overlaps (the scheduler collides such pairs at once)."""
    M = s1.m + s2.m
    mEff = s1.m * s2.m / M
    a1 = np.linalg.norm(s2.x - s1.x) * s2.m / M
    a2 = np.linalg.norm(s2.x - s1.x) * s1.m / M
    x = s1.x + a1 * n
    U = (s1.m * s1.U + s2.m * s2.U) / M
    M1 = np.cross(-a1 * n, s1.m * s1.U) + s1.I * s1.omega
    M2 = np.cross(a2 * n, s2.m * s2.U) + s2.I * s2.omega
    Iagg = 0.4 * (s1.m * s1.r**2 + s2.m * s2.r**2) + mEff * (s1.r + s2.r) ** 2
    if coeffs["agglomerateInertia"] == "paper":
        omega = (M1 + M2) / Iagg
    else:
        Ialong = 0.4 * (s1.m * s1.r**2 + s2.m * s2.r**2)
        nn = np.outer(n, n)
        Itensor = Ialong * nn + Iagg * (np.eye(3) - nn)
        omega = np.linalg.solve(Itensor, M1 + M2)
    d = 2 * (s1.r**3 + s2.r**3) ** (1 / 3)
    return dict(d=d, x=x, U=U, omega=omega, m=M)


def collide_wall(coeffs, walls, material, hit):
    """A particle on a wall of infinite mass and radius at rest: the
    pair's closed forms (Eqs. 8a-d, 14a-d) in the limit m2 -> inf
    (s2.m/M -> 1, s1.m/M -> 0, m* = m, r* = r: Crowe et al.'s wall
    relations), with the paper reading's repeats; a captured particle keeps
    its velocity along the wall only."""
    e, f = walls["e"], walls["f"]
    r = hit["d"] / 2
    m = hit["rho"] * math.pi * hit["d"]**3 / 6
    n = np.asarray(hit["n"], float)
    n = n / np.linalg.norm(n)
    U = np.asarray(hit["U"], float)
    w = np.asarray(hit["omega"], float)
    paper = coeffs["tangentialCriterion"] == "paper"
    sums = dict(Jna=0.0, Jnc=0.0, Jt=0.0, tc=0.0)
    regime = None
    repeats = 0
    while True:
        U0 = U
        nU = n @ U0
        Jnc, tc = cohesion_impulse(walls, m, r, nU, material)
        Jna = -m * (1 + e) * nU
        Gct0 = U0 - nU * n + r * np.cross(w, n)
        slip = np.linalg.norm(Gct0)
        t = Gct0 / slip if slip > 0 else np.zeros(3)
        sliding = f * (-Jna + Jnc) < (2 / 7) * m * slip
        nxt = np.cross(n, t)
        if sliding:
            Jt = (Jna - Jnc) * f
            U = U0 + Jnc / m * (n - f * t) - (1 + e) * nU * (n + f * t)
            w = w + 5 / (2 * r) * nxt * f * (-Jnc / m - (1 + e) * nU)
        else:
            Jt = -(2 / 7) * m * slip
            U = U0 + (Jnc / m - (1 + e) * nU) * n - 2 / 7 * slip * t
            w = w - 5 / (7 * r) * slip * nxt
        regime = regime or ("slide" if sliding else "stick")
        for k, v in (("Jna", Jna), ("Jnc", Jnc), ("Jt", Jt), ("tc", tc)):
            sums[k] += v
        captured_n = Jnc > m * e * nU                             # Eq. 20
        captured_t = Jt < -m * (t @ U0)                           # Eq. 21
        if (captured_n and (not sliding or not paper or captured_t)) \
                or repeats == MAX_REPEATS:
            U = U - max(n @ U, 0.0) * n
            return dict(outcome="captured", regime=regime, repeats=repeats,
                        U=U, omega=w, **sums)
        if not captured_n:
            return dict(outcome="bounce", regime=regime, repeats=repeats,
                        U=U, omega=w, **sums)
        repeats += 1


def collide(coeffs, pair):
    """The whole collision, with the paper reading's immediate repeats."""
    s1 = Sphere(pair["d1"], pair["rho1"], pair["x1"], pair["U1"], pair["omega1"])
    s2 = Sphere(pair["d2"], pair["rho2"], pair["x2"], pair["U2"], pair["omega2"])
    n = (s2.x - s1.x) / np.linalg.norm(s2.x - s1.x)
    on = coeffs["agglomeration"] in ("on", "yes", "true")
    paper = coeffs["tangentialCriterion"] == "paper"
    sums = dict(Jna=0.0, Jnc=0.0, Jt=0.0, tc=0.0)
    regime = None
    repeats = 0
    while True:
        ex = one_exchange(coeffs, s1, s2, n)
        regime = regime or ("slide" if ex["sliding"] else "stick")
        for k in sums:
            sums[k] += ex[k]
        forms = on and ex["captured_n"] and (
            not ex["sliding"] or not paper or ex["captured_t"])
        if forms or repeats == MAX_REPEATS:
            out = dict(outcome="agglomerate", regime=regime, repeats=repeats, **sums)
            out.update(agglomerate(coeffs, s1, s2, n))
            return out
        s1.U, s2.U, s1.omega, s2.omega = ex["U1"], ex["U2"], ex["omega1"], ex["omega2"]
        if not on or not ex["captured_n"]:
            return dict(outcome="bounce", regime=regime, repeats=repeats,
                        U1=s1.U, U2=s2.U, omega1=s1.omega, omega2=s2.omega, **sums)
        repeats += 1
