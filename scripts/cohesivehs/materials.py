"""The paper's particles and coefficients (Kosinski & Hoffmann 2010,
Section 7: 10 um quartz spheres, e = 0.9, f = 0.15, A = 1e-19 J), the
steel walls the tests use, and the effective quantities of a pair
(src/core/collisionLaw/model.md): m*, r*, E*.
"""
import math

# The paper's quartz particles
D = 10e-6               # primary diameter [m]
RHO = 2200.0            # density [kg/m3]
E = 7e10                # Young's modulus [Pa]
NU = 0.16               # Poisson ratio [-]
A = 1e-19               # Hamaker constant [J]
DC = 2e-10              # surface separation at contact [m]
RESTITUTION = 0.9
FRICTION = 0.15

# The paper's material and collision coefficients (Section 7).
PAPER_COEFFS = {
    "e": RESTITUTION,
    "f": FRICTION,
    "tangentialCriterion": "paper",
    "agglomerateInertia": "paper",
    "agglomeration": "on",
    "cohesion": "hamakerContact",
    "hamakerContactCoeffs": {"A": A, "E": E, "nu": NU, "Dc": DC, "Ct": 1.43},
    "hertzDMTCoeffs": {"A": A, "E": E, "nu": NU, "Dc": DC},
    "constantImpulseCoeffs": {"Jnc": 1e-14},
}

# The particles' material as a cloud's constantProperties gives it, which
# the walls law reads (the paper's quartz).
PARTICLE_MATERIAL = {"youngsModulus": E, "poissonsRatio": NU}

# A walls dictionary: adhesive steel walls (E, nu of the wall).
WALL_COEFFS = {
    "e": 0.8,
    "f": 0.2,
    "cohesion": "hamakerContact",
    "hamakerContactCoeffs": {"A": A, "E": 2e11, "nu": 0.3},
    "deposition": "off",
    "roughness": 0,
}


def sphere_mass(d, rho):
    return rho * math.pi * d**3 / 6


def effective_properties(d1, d2, rho1, rho2):
    """m* and r* of a pair."""
    m1, m2 = sphere_mass(d1, rho1), sphere_mass(d2, rho2)
    r1, r2 = d1 / 2, d2 / 2
    return m1 * m2 / (m1 + m2), r1 * r2 / (r1 + r2)


def effective_modulus(E, nu):
    """E* of two spheres of one material, [2 (1 - nu^2)/E]^-1 (model.md)."""
    return E / (2 * (1 - nu**2))


def wall_modulus(E, nu, Ep, nup):
    """E* of a particle (Ep, nup) against a wall (E, nu),
    [(1 - nu^2)/E + (1 - nup^2)/Ep]^-1 (model.md)."""
    return 1 / ((1 - nu**2) / E + (1 - nup**2) / Ep)
