"""Closed forms of the cohesive hard-sphere law (src/core/collisionLaw/model.md)
that scripts and tests compare the calculator with: the critical sticking
speeds of hamakerContact, pair and wall, and hertzDMT's Tabor parameter.
"""
import math

from ..materials import (DC, PAPER_COEFFS, PARTICLE_MATERIAL, RHO, WALL_COEFFS,
                         effective_modulus, effective_properties, sphere_mass, wall_modulus)


def tabor_parameter(rEff, A, E, nu, Dc=DC):
    """Tabor's mu = (r* w^2/(E*^2 z0^3))^(1/3), with the work of adhesion
    w = A/(12 pi Dc^2) and z0 = Dc, as hertzDMT logs it."""
    w = A / (12 * math.pi * Dc**2)
    return (rEff * w**2 / (effective_modulus(E, nu) ** 2 * Dc**3)) ** (1 / 3)


def critical_speed(d1, d2, rho1=RHO, rho2=RHO, coeffs=PAPER_COEFFS):
    """Closed-form critical normal approach speed of hamakerContact
    (model.md): below it Eq. 20 holds and a sticking pair agglomerates."""
    h = coeffs["hamakerContactCoeffs"]
    mEff, rEff = effective_properties(d1, d2, rho1, rho2)
    EEff = effective_modulus(h["E"], h["nu"])
    K = (h.get("Ct", 1.43) / 6) * (mEff**2 / EEff**2) ** 0.2 \
        * h["A"] * rEff**0.8 / h.get("Dc", DC) ** 2
    return (K / (mEff * coeffs["e"])) ** (5 / 6)


def wall_critical_speed(d, rho, walls=WALL_COEFFS, material=PARTICLE_MATERIAL):
    """The pair formula of critical_speed with m* = m, r* = r, the
    sphere-plane force A r/(6 Dc^2) and E* of particle against wall:
    below it Eq. 20 holds at the wall."""
    h = walls["hamakerContactCoeffs"]
    m, r = sphere_mass(d, rho), d / 2
    EEff = wall_modulus(h["E"], h["nu"], material["youngsModulus"],
                        material["poissonsRatio"])
    K = (h.get("Ct", 1.43) / 6) * (m**2 / EEff**2) ** 0.2 \
        * h["A"] * r**0.8 / h.get("Dc", DC) ** 2
    return (K / (m * walls["e"])) ** (5 / 6)
