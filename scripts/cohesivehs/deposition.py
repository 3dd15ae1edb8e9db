"""The deposition on the walls, from the model's output: the flux along each
wall, each wall's counts and deposited mass, and the densest stretch of its
deposit (what scripts/plotDeposition.py draws)."""

import numpy as np

from cohesivehs.readers import (CollisionsError, DepositionError, mesh_bounds,
                                read_collisions, read_deposits)

DEFAULT_WINDOW = 5e-4

__all__ = ["deposition", "flux_along", "densest_window", "DEFAULT_WINDOW"]


def flux_along(x, length, duration, bins):
    """(bin centres, deposits per unit length and time [1/(m s)]) of the
    deposits at positions ``x`` along a wall of ``length`` over ``duration``."""
    counts, edges = np.histogram(np.mod(x, length), bins=bins, range=(0.0, length))
    return 0.5 * (edges[1:] + edges[:-1]), counts / (length / bins) / duration


def densest_window(x, width):
    """The start of the stretch [a, a + width) holding the most of the
    positions ``x`` (the first such, at a position; 0 when there are none)."""
    x = np.sort(np.asarray(x, dtype=float))
    if len(x) == 0:
        return 0.0
    inside = np.searchsorted(x, x + width, side="left") - np.arange(len(x))
    return float(x[int(np.argmax(inside))])


def deposition(case, cloud="kinematicCloud", bins=32, window=DEFAULT_WINDOW):
    """Everything plotDeposition draws, as a dict: ``deposits``
    (read_deposits), ``counters`` (readers.read_collisions),
    ``length`` and ``duration`` of the flux, and ``walls``: per depositing
    patch (in the counters' order) a dict with ``patch``, ``count``,
    ``mass`` (the counters' last), ``x``/``flux`` (flux_along), ``mean_flux``,
    ``y_wall`` and ``side`` (+1 lower wall, -1 upper: towards the channel),
    ``window`` (its start) and ``sel`` (the patch's deposits, a mask)."""
    deposits = read_deposits(case, cloud)
    try:
        counters = read_collisions(case, cloud)
    except CollisionsError as err:
        raise DepositionError(str(err))
    patches = [c[:-len("Depositions")] for c in counters
               if c.endswith("Depositions") and c[:-len("Depositions")] + "DepositedMass"
               in counters]
    if not patches:
        raise DepositionError("%s: collisions.dat has no <patch>Depositions columns" % case)
    bounds, _ = mesh_bounds(case)
    if bounds is None:
        raise DepositionError("%s: cannot read constant/polyMesh/points" % case)
    lo, hi = bounds
    length = hi[0] - lo[0]
    duration = counters["time"][-1] - float(counters["folders"][0])
    if duration <= 0:
        raise DepositionError("%s: the counters span no time" % case)
    walls = []
    for patch in patches:
        sel = deposits["patch"] == patch
        x = deposits["x"][sel]
        lower = len(x) == 0 or x[:, 1].mean() < 0.5 * (lo[1] + hi[1])
        xc, flux = flux_along(x[:, 0] - lo[0], length, duration, bins)
        walls.append({
            "patch": patch, "sel": sel,
            "count": int(counters[patch + "Depositions"][-1]),
            "mass": float(counters[patch + "DepositedMass"][-1]),
            "x": xc + lo[0], "flux": flux, "mean_flux": len(x) / length / duration,
            "y_wall": lo[1] if lower else hi[1], "side": 1 if lower else -1,
            "window": densest_window(x[:, 0], window),
        })
    return {"deposits": deposits, "counters": counters, "walls": walls,
            "length": length, "duration": duration, "window_width": window}
