"""Small boxes of the hard-disk gas whose cloud, read at t = 0, is
rewritten particle by particle: the tests of the particles the cloud is
given (validation/cloud/test_particle_inputs.py, and decomposed in
validation/parallel)."""
import copy
import os
import re

import numpy as np

from cohesivehs import materials
from cohesivehs.cases import gas as hdg
from cohesivehs.foamfile import set_entries

D = materials.D
RHO = materials.RHO
N = 6


def box(directory, mode=None, steps=2):
    """A periodic box of N far-apart spheres at rest, the paper's law with
    cohesion; initialOverlaps ``mode`` (None: the default)."""
    coeffs = copy.deepcopy(materials.PAPER_COEFFS)
    if mode is not None:
        coeffs["initialOverlaps"] = mode
    dt = 0.02 * D / 0.05
    gas = hdg.make_case(str(directory), n=N, phi=0.001, u_scale=0.05, seed=4, coeffs=coeffs,
                        delta_t=dt, end_time=steps * dt, write_interval=1)
    set_entries(os.path.join(gas["directory"], "system", "controlDict"),
                {"writeFormat": "ascii", "writePrecision": "17"})
    return gas


def rewrite(gas, positions=None, U=None, d=D, rho=RHO, angular_momentum=None):
    x = gas["positions"] if positions is None else np.asarray(positions, float)
    hdg.write_cloud(gas["directory"], x, np.zeros((N, 3)) if U is None else U, d, rho,
                    angular_momentum)


def run(gas, ranks=1):
    """(ok, the solver's log), on ``ranks`` processors (a simple split
    along x)."""
    try:
        hdg.run_case(gas["directory"], timeout=120, ranks=ranks, n=(ranks, 1, 1))
        ok = True
    except RuntimeError:
        ok = False
    with open(os.path.join(gas["directory"], "log.icoUncoupledKinematicParcelFoam")) as fh:
        return ok, fh.read()


def fatal(log):
    """The FOAM FATAL ERROR's text, one line."""
    m = re.search(r"FOAM FATAL (IO )?ERROR", log)
    assert m, log[-3000:]
    return " ".join(log[m.start():].split())


def overlapping_pair(gas, depth, U1=(0, 0, 0), U2=(0, 0, 0)):
    """Spheres 0 and 1 overlapping by ``depth`` diameters along x at the
    box's centre; the others on a diagonal, far from them and each other."""
    L = gas["L"]
    z = gas["positions"][0, 2]
    x = np.array([[L * (0.1 + 0.8 * k / N), L * (0.1 + 0.8 * k / N), z] for k in range(N)])
    c = np.array([L / 2, L / 4, z])
    x[0] = c - [(1 - depth) * D / 2, 0, 0]
    x[1] = c + [(1 - depth) * D / 2, 0, 0]
    assert np.linalg.norm(x[2:, None, :2] - c[:2], axis=-1).min() > 10 * D
    U = np.zeros((N, 3))
    U[0], U[1] = U1, U2
    rewrite(gas, positions=x, U=U)
    return x
