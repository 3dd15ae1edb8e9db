"""Python front end of the single-collision calculator `cohesiveCollide`.

Writes the calculator's dictionary file from Python values, runs it, and
reads its JSON lines back: pairs, and particle-wall hits by the walls law;
run_text runs any of the project's applications that take a dictionary
file and write JSON lines (Test-stepCollisions too).
"""
import json
import math
import os
import shutil
import subprocess
import tempfile

import numpy as np

from .foamfile import foam_dict, foam_list
from .materials import PARTICLE_MATERIAL, RHO


class CalculatorError(RuntimeError):
    """cohesiveCollide (or another of the project's applications) stopped
    with an error; its message is in stderr."""

    def __init__(self, returncode, stderr, app="cohesiveCollide"):
        super().__init__(f"{app} exited {returncode}:\n{stderr}")
        self.returncode = returncode
        self.stderr = stderr


def pair_at_contact(d1, d2, n, U1, U2, omega1=(0, 0, 0), omega2=(0, 0, 0),
                    rho1=RHO, rho2=RHO, x1=(0, 0, 0)):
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


def wall_hit(d, n, U, omega=(0, 0, 0), rho=RHO, patch=None):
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


def critical_speed_sweep(coeffs, d1, d2, rho1=RHO, rho2=RHO,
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
