"""Two of the channel's spheres head-on in a gas box (the soft sphere's
calibration check and tests of pairCollision)."""
import numpy as np

from ..materials import D, RHO
from .gas import gas_case, write_cloud


def pair_case(directory, speed, cal, gamma=None, resolution=12, young=None):
    """Two of the channel's spheres head-on under pairCollision with the
    contactCounter: a gas box of 2 (area fraction 0.001, about 40 d wide),
    centres 2 d apart along x, approaching at ``speed`` (each at half),
    in contact after about d/speed; 4 d/speed long, so they cannot meet
    again across the periodic box. pairSpringSliderDashpot, or with
    ``young`` pairModel hertzDMT at that modulus (adhesion rescaled)."""
    t_end = 4 * D / speed
    case = gas_case(directory, 2, "pairCollision" if young is None else "pairHertzDMT", cal,
                    resolution=resolution, steps=100, delta_t=t_end / 100, phi=0.001,
                    u_scale=speed, soft=None if gamma is None else {"gamma": gamma},
                    young=young)
    L = case["L"][0]
    x = np.array([[L / 2 - D, L / 2, 0.0], [L / 2 + D, L / 2, 0.0]])
    lz = L / max(3, int(L // (2.5 * D)))
    x[:, 2] = 0.5 * lz
    U = np.array([[speed / 2, 0, 0], [-speed / 2, 0, 0]])
    write_cloud(directory, x, U, D, RHO)
    return case
