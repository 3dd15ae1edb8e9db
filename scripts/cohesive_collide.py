"""Python front end of the single-collision calculator `cohesiveCollide`.

Writes the calculator's dictionary file from Python values, runs it, and
reads its JSON lines back: pairs, and particle-wall hits by the walls law.
Also the closed forms of src/collisionLaw/model.md that scripts and tests
compare the calculator with.
"""
import json
import math
import os
import shutil
import subprocess
import tempfile

import numpy as np

# The paper's material and collision coefficients (Section 7).
PAPER_COEFFS = {
    "e": 0.9,
    "f": 0.15,
    "tangentialCriterion": "paper",
    "agglomerateInertia": "paper",
    "agglomeration": "on",
    "cohesion": "hamakerContact",
    "hamakerContactCoeffs": {"A": 1e-19, "E": 7e10, "nu": 0.16,
                             "Dc": 2e-10, "Ct": 1.43},
    "hertzDMTCoeffs": {"A": 1e-19, "E": 7e10, "nu": 0.16, "Dc": 2e-10},
    "constantImpulseCoeffs": {"Jnc": 1e-14},
}


# The particles' material as a cloud's constantProperties gives it, which
# the walls law reads (the paper's quartz).
PARTICLE_MATERIAL = {"youngsModulus": 7e10, "poissonsRatio": 0.16}

# A walls dictionary: adhesive steel walls (E, nu of the wall).
WALL_COEFFS = {
    "e": 0.8,
    "f": 0.2,
    "cohesion": "hamakerContact",
    "hamakerContactCoeffs": {"A": 1e-19, "E": 2e11, "nu": 0.3},
    "deposition": "off",
    "roughness": 0,
}


class CalculatorError(RuntimeError):
    """cohesiveCollide (or another of the project's applications) stopped
    with an error; its message is in stderr."""

    def __init__(self, returncode, stderr, app="cohesiveCollide"):
        super().__init__(f"{app} exited {returncode}:\n{stderr}")
        self.returncode = returncode
        self.stderr = stderr


def foam_value(v):
    """One value in OpenFOAM dictionary syntax."""
    if isinstance(v, str):
        return v
    if isinstance(v, (list, tuple, np.ndarray)):
        return "(" + " ".join(foam_value(x) for x in v) + ")"
    return repr(float(v))


def foam_dict(d, indent=""):
    """The entries of a (nested) mapping in OpenFOAM dictionary syntax."""
    lines = []
    for key, value in d.items():
        if isinstance(value, dict):
            lines.append(f"{indent}{key}\n{indent}{{")
            lines.append(foam_dict(value, indent + "    "))
            lines.append(f"{indent}}}")
        else:
            lines.append(f"{indent}{key} {foam_value(value)};")
    return "\n".join(lines)


def sphere_mass(d, rho):
    return rho * math.pi * d**3 / 6


def pair_at_contact(d1, d2, n, U1, U2, omega1=(0, 0, 0), omega2=(0, 0, 0),
                    rho1=2200.0, rho2=2200.0, x1=(0, 0, 0)):
    """A pair entry with particle 2 touching particle 1 along unit normal n."""
    n = np.asarray(n, float)
    n = n / np.linalg.norm(n)
    x1 = np.asarray(x1, float)
    return {
        "d1": d1, "d2": d2, "rho1": rho1, "rho2": rho2,
        "x1": x1, "x2": x1 + 0.5 * (d1 + d2) * n,
        "U1": np.asarray(U1, float), "U2": np.asarray(U2, float),
        "omega1": np.asarray(omega1, float), "omega2": np.asarray(omega2, float),
    }


def wall_hit(d, n, U, omega=(0, 0, 0), rho=2200.0, patch=None):
    """A wallHits entry: a particle touching the wall of outward unit
    normal n (the calculator normalises it)."""
    hit = {"d": d, "rho": rho, "U": np.asarray(U, float),
           "omega": np.asarray(omega, float), "n": np.asarray(n, float)}
    if patch:
        hit["patch"] = patch
    return hit


def executable(app="cohesiveCollide"):
    exe = shutil.which(app)
    if exe is None:
        raise FileNotFoundError(
            f"{app} is not on PATH: run scripts/setup.sh, then "
            "'source scripts/env.sh'")
    return exe


def foam_list(name, entries):
    """A list of dictionaries called name, in OpenFOAM dictionary syntax."""
    body = [name, "("]
    for entry in entries:
        body += ["    {", foam_dict(entry, "        "), "    }"]
    body.append(");")
    return "\n".join(body)


def dictionary_text(coeffs, pairs, wall_hits=(), material=None):
    """The calculator's input file: coefficients, pairs, and wall hits
    with the particles' material."""
    body = [foam_dict({"cohesiveHardSphereCoeffs": coeffs})]
    if material is not None:
        body.append(foam_dict({"constantProperties": material}))
    body += [foam_list("pairs", pairs), foam_list("wallHits", wall_hits)]
    return "\n".join(body) + "\n"


def run_text(text, log=False, app="cohesiveCollide", options=()):
    """Run the calculator (or another application that takes a dictionary
    file and writes JSON lines) on a dictionary file's text; a list of
    results, and with log=True also the text it wrote besides them."""
    with tempfile.TemporaryDirectory() as tmp:
        path = os.path.join(tmp, "input.dict")
        with open(path, "w") as fh:
            fh.write(text)
        proc = subprocess.run([executable(app), path, *options], cwd=tmp,
                              capture_output=True, text=True)
    if proc.returncode != 0:
        raise CalculatorError(proc.returncode, proc.stderr + proc.stdout, app)
    results = [json.loads(line) for line in proc.stdout.splitlines()
               if line.startswith("{")]
    for r in results:
        for key in ("U1", "U2", "omega1", "omega2", "x", "U", "omega", "shift", "nWall"):
            if key in r:
                r[key] = np.array(r[key])
    if log:
        return results, "".join(line + "\n" for line in proc.stdout.splitlines()
                                if not line.startswith("{"))
    return results


def run(coeffs, pairs, log=False):
    """Collide each pair once; one result mapping per pair, in order (and
    with log=True the calculator's other output)."""
    out = run_text(dictionary_text(coeffs, pairs), log)
    results = out[0] if log else out
    if len(results) != len(pairs):
        raise RuntimeError(f"{len(pairs)} pairs in, {len(results)} results out")
    return out


def run_walls(coeffs, hits, material=PARTICLE_MATERIAL, log=False):
    """Collide each wall hit once by the walls law of coeffs; one result
    mapping per hit, in order."""
    out = run_text(dictionary_text(coeffs, (), hits, material), log)
    results = out[0] if log else out
    if len(results) != len(hits):
        raise RuntimeError(f"{len(hits)} wall hits in, {len(results)} results out")
    return out


def effective_properties(d1, d2, rho1, rho2):
    m1, m2 = sphere_mass(d1, rho1), sphere_mass(d2, rho2)
    r1, r2 = d1 / 2, d2 / 2
    return m1 * m2 / (m1 + m2), r1 * r2 / (r1 + r2)


def effective_modulus(E, nu):
    """E* of two spheres of one material, [2 (1 - nu^2)/E]^-1 (model.md)."""
    return E / (2 * (1 - nu**2))


def tabor_parameter(rEff, A, E, nu, Dc=2e-10):
    """Tabor's mu = (r* w^2/(E*^2 z0^3))^(1/3), with the work of adhesion
    w = A/(12 pi Dc^2) and z0 = Dc, as hertzDMT logs it."""
    w = A / (12 * math.pi * Dc**2)
    return (rEff * w**2 / (effective_modulus(E, nu) ** 2 * Dc**3)) ** (1 / 3)


def critical_speed(d1, d2, rho1=2200.0, rho2=2200.0, coeffs=PAPER_COEFFS):
    """Closed-form critical normal approach speed of hamakerContact
    (model.md): below it Eq. 20 holds and a sticking pair agglomerates."""
    h = coeffs["hamakerContactCoeffs"]
    mEff, rEff = effective_properties(d1, d2, rho1, rho2)
    EEff = effective_modulus(h["E"], h["nu"])
    K = (h.get("Ct", 1.43) / 6) * (mEff**2 / EEff**2) ** 0.2 \
        * h["A"] * rEff**0.8 / h.get("Dc", 2e-10) ** 2
    return (K / (mEff * coeffs["e"])) ** (5 / 6)


def wall_modulus(E, nu, Ep, nup):
    """E* of a particle (Ep, nup) against a wall (E, nu),
    [(1 - nu^2)/E + (1 - nup^2)/Ep]^-1 (model.md)."""
    return 1 / ((1 - nu**2) / E + (1 - nup**2) / Ep)


def wall_critical_speed(d, rho, walls=WALL_COEFFS, material=PARTICLE_MATERIAL):
    """The pair formula of critical_speed with m* = m, r* = r, the
    sphere-plane force A r/(6 Dc^2) and E* of particle against wall:
    below it Eq. 20 holds at the wall."""
    h = walls["hamakerContactCoeffs"]
    m, r = sphere_mass(d, rho), d / 2
    EEff = wall_modulus(h["E"], h["nu"], material["youngsModulus"],
                        material["poissonsRatio"])
    K = (h.get("Ct", 1.43) / 6) * (m**2 / EEff**2) ** 0.2 \
        * h["A"] * r**0.8 / h.get("Dc", 2e-10) ** 2
    return (K / (m * walls["e"])) ** (5 / 6)


def critical_speed_sweep(coeffs, d1, d2, rho1=2200.0, rho2=2200.0,
                         lo=1e-4, hi=1.0, rounds=5, points=65):
    """The critical normal approach speed found through the calculator:
    head-on, spin-free pairs (which stick, so Eq. 20 alone decides) on ever
    finer speed grids. Returns (speed, bracket width); raises if the outcome
    is not agglomerate below and bounce above a single threshold."""
    n = np.array([1.0, 1.0, 0.0]) / math.sqrt(2)
    for _ in range(rounds):
        speeds = np.linspace(lo, hi, points)
        pairs = [pair_at_contact(d1, d2, n, v * n, (0, 0, 0), rho1=rho1, rho2=rho2)
                 for v in speeds]
        outcome = [r["outcome"] for r in run(coeffs, pairs)]
        if "bounce" not in outcome or outcome[0] != "agglomerate":
            raise RuntimeError(f"no threshold in [{lo}, {hi}] m/s")
        k = outcome.index("bounce")
        if any(o != "bounce" for o in outcome[k:]):
            raise RuntimeError("the outcome changes more than once with speed")
        lo, hi = speeds[k - 1], speeds[k]
    return 0.5 * (lo + hi), hi - lo
