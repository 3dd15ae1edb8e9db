#!/usr/bin/env python3
"""Draw the deposition on the walls: its flux along each wall and in time, and the deposit.

Reads what the cohesiveHardSphere collision model writes with a `walls`
dictionary and `deposition on`:

    <case>/postProcessing/<cloud>/cohesiveHardSphere/<startTime>/deposits.dat
        one row per deposit as it is fixed: time, patch, x, y, z, d
    <case>/postProcessing/<cloud>/cohesiveHardSphere/<startTime>/collisions.dat
        the cumulative counters, with <patch>Depositions and
        <patch>DepositedMass for each depositing patch

A restarted run writes a folder per start time; they are joined in time
order, a later start replacing what an earlier folder has after it (as
plotCollisions.py joins the counters). Draws, for each depositing patch,

- the deposition flux along the wall against x: deposits per unit length of
  wall and per unit time [1/(m s)], over the run (from its first start to
  its last counter row), in --bins bins over the mesh's length;
- the cumulative deposits and the deposited mass against t;
- the deposit: the deposited spheres to scale (data units, equal aspect) in
  a --window wide stretch of the wall that holds the most of them, the wall
  drawn as a line. The walls are taken to be normal to y, at the mesh's
  lowest and highest y (the channel's); a patch whose deposits lie in the
  lower half is the lower wall.

Prints each patch's numbers.

    python3 scripts/plotDeposition.py [CASE] [-o deposition.png] [--bins 32]
                                      [--window 5e-4]

CASE defaults to the channel tutorial's particle case. Importable:
read_deposits(case) returns the deposits, deposition(case) everything drawn.
"""

import argparse
import os
import sys

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import plotCollisions as pc  # noqa: E402
import plotParticles as pp  # noqa: E402

DEFAULT_CASE = pc.DEFAULT_CASE
DEFAULT_WINDOW = 5e-4

__all__ = ["read_deposits", "deposition", "flux_along", "densest_window", "DepositionError"]


class DepositionError(RuntimeError):
    """A case without deposits.dat, or one that cannot be read."""


def _folders(case, cloud):
    """(start time, name) of the start-time folders holding deposits.dat, in time order."""
    base = os.path.join(case, "postProcessing", cloud, "cohesiveHardSphere")
    found = []
    if os.path.isdir(base):
        for name in os.listdir(base):
            try:
                t = float(name)
            except ValueError:
                continue
            if os.path.isfile(os.path.join(base, name, "deposits.dat")):
                found.append((t, name))
    return base, sorted(found)


def read_deposits(case, cloud="kinematicCloud"):
    """The deposits of ``case`` in the order they were fixed, over all start folders.

    Returns a dict: ``time`` (n,), ``patch`` (n,) patch names, ``x`` (n, 3)
    centres [m], ``d`` (n,) diameters [m], and ``folders`` (the start-time
    folders read). Raises DepositionError when the case has no deposits.dat.
    """
    if not os.path.isdir(case):
        raise DepositionError("no such case directory: %s" % case)
    base, folders = _folders(case, cloud)
    if not folders:
        raise DepositionError(
            "%s has no postProcessing/%s/cohesiveHardSphere/<startTime>/deposits.dat: "
            "run the case first with walls { deposition on; } in cohesiveHardSphereCoeffs"
            % (case, cloud))
    rows = []
    for start, name in folders:
        # A restart at start replaces whatever the earlier folders hold after it
        rows = [r for r in rows if r[0] <= start]
        path = os.path.join(base, name, "deposits.dat")
        with open(path) as fh:
            for line in fh:
                words = line.split()
                if not words or words[0].startswith("#"):
                    continue
                if len(words) != 6:
                    raise DepositionError("%s: cannot read the line %r" % (path, line.strip()))
                try:
                    values = [float(w) for w in words[:1] + words[2:]]
                except ValueError:
                    raise DepositionError("%s: cannot read the line %r" % (path, line.strip()))
                rows.append((values[0], words[1], values[1:4], values[4]))
    return {
        "time": np.array([r[0] for r in rows], dtype=float),
        "patch": np.array([r[1] for r in rows], dtype=object),
        "x": np.array([r[2] for r in rows], dtype=float).reshape(-1, 3),
        "d": np.array([r[3] for r in rows], dtype=float),
        "folders": [name for start, name in folders],
    }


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
    (read_deposits), ``counters`` (plotCollisions.read_collisions),
    ``length`` and ``duration`` of the flux, and ``walls``: per depositing
    patch (in the counters' order) a dict with ``patch``, ``count``,
    ``mass`` (the counters' last), ``x``/``flux`` (flux_along), ``mean_flux``,
    ``y_wall`` and ``side`` (+1 lower wall, -1 upper: towards the channel),
    ``window`` (its start) and ``sel`` (the patch's deposits, a mask)."""
    deposits = read_deposits(case, cloud)
    try:
        counters = pc.read_collisions(case, cloud)
    except pc.CollisionsError as err:
        raise DepositionError(str(err))
    patches = [c[:-len("Depositions")] for c in counters
               if c.endswith("Depositions") and c[:-len("Depositions")] + "DepositedMass"
               in counters]
    if not patches:
        raise DepositionError("%s: collisions.dat has no <patch>Depositions columns" % case)
    bounds, _ = pp.mesh_bounds(case)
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


def summary(r):
    """The lines printed for a deposition result."""
    c = r["counters"]
    lines = ["At t = %g s (start folders %s): %d deposits listed, %d parcels in flight"
             % (c["time"][-1], " ".join(c["folders"]), len(r["deposits"]["d"]),
                int(c["parcels"][-1]))]
    for w in r["walls"]:
        lines.append("  %s: %d depositions, %.4g kg; mean flux %.4g per m and s "
                     "(over %g s)" % (w["patch"], w["count"], w["mass"], w["mean_flux"],
                                     r["duration"]))
    return lines


def draw(r, output, unit=1e-3):
    """The deposition figure from a deposition result, saved to ``output``."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.collections import EllipseCollection

    walls, dep, c = r["walls"], r["deposits"], r["counters"]
    nw = len(walls)
    fig = plt.figure(figsize=(8, 6.5 + 1.6 * nw))
    grid = fig.add_gridspec(2 + nw, 1, height_ratios=[2, 2] + [1.2] * nw)
    ax = fig.add_subplot(grid[0])
    for k, w in enumerate(walls):
        ax.step(w["x"] / unit, w["flux"], where="mid", color="C%d" % k,
                label="%s (mean %.3g)" % (w["patch"], w["mean_flux"]))
    ax.set_xlabel("x [mm]")
    ax.set_ylabel("deposits per m and s")
    ax.set_ylim(bottom=0)
    ax.set_title("Deposition flux along each wall, over %g s" % r["duration"])
    ax.legend(loc="upper right", fontsize=8)
    ax.grid(alpha=0.3)

    bx = fig.add_subplot(grid[1])
    mx = bx.twinx()
    for k, w in enumerate(walls):
        bx.plot(c["time"], c[w["patch"] + "Depositions"], "-", color="C%d" % k,
                label="%s: deposits" % w["patch"])
        mx.plot(c["time"], c[w["patch"] + "DepositedMass"], "--", color="C%d" % k,
                label="%s: deposited mass" % w["patch"])
    bx.set_xlabel("t [s]")
    bx.set_ylabel("cumulative deposits (solid)")
    mx.set_ylabel("deposited mass [kg] (dashed)")
    bx.set_ylim(bottom=0)
    mx.set_ylim(bottom=0)
    bx.set_xlim(float(c["folders"][0]), c["time"][-1])
    bx.grid(alpha=0.3)
    bx.legend(loc="upper left", fontsize=8)

    width = r["window_width"]
    for k, w in enumerate(walls):
        px = fig.add_subplot(grid[2 + k])
        x, d = dep["x"][w["sel"]], dep["d"][w["sel"]]
        height = max(width / 8, (np.abs(x[:, 1] - w["y_wall"]) + d).max()) if len(d) else width / 8
        a = w["window"] - (d.max() if len(d) else 0)     # its first sphere whole
        inside = (x[:, 0] >= a - d) & (x[:, 0] <= a + width + d)
        if np.any(inside):
            dd = d[inside] / unit
            px.add_collection(EllipseCollection(
                dd, dd, np.zeros_like(dd), units="xy", offsets=x[inside, :2] / unit,
                transOffset=px.transData, facecolors="C%d" % k, edgecolors="none"))
        px.axhline(w["y_wall"] / unit, color="k", lw=2)
        ylim = sorted([w["y_wall"] - 0.1 * height * w["side"],
                       w["y_wall"] + height * w["side"]])
        px.set_xlim(a / unit, (a + width) / unit)
        px.set_ylim(ylim[0] / unit, ylim[1] / unit)
        px.set_aspect("equal")
        px.set_ylabel("y [mm]")
        px.set_title("%s: the deposit to scale, %d of its %d spheres in this stretch"
                     % (w["patch"], int(np.sum(inside)), len(d)), fontsize=9)
    px.set_xlabel("x [mm]")
    fig.tight_layout()
    fig.savefig(output, dpi=200)
    plt.close(fig)


def main(argv=None):
    p = argparse.ArgumentParser(
        description="Draw the deposition on the walls from the cohesiveHardSphere "
        "output (deposits.dat and collisions.dat under "
        "postProcessing/<cloud>/cohesiveHardSphere/<startTime>/): the flux along "
        "each wall, the cumulative deposits and deposited mass in time, and the "
        "deposit to scale; prints each patch's numbers.")
    p.add_argument("case", nargs="?", default=DEFAULT_CASE,
                   help="case directory (default: %(default)s)")
    p.add_argument("-o", "--output", default="deposition.png",
                   help="PNG to write (default: %(default)s)")
    p.add_argument("--cloud", default="kinematicCloud", help="cloud name (default: %(default)s)")
    p.add_argument("--bins", type=int, default=32,
                   help="bins of the flux along the wall (default: %(default)s)")
    p.add_argument("--window", type=float, default=DEFAULT_WINDOW,
                   help="width of the stretch of wall drawn to scale [m] (default: %(default)s)")
    a = p.parse_args(argv)
    if a.bins < 1 or not a.window > 0:
        p.error("--bins must be >= 1 and --window > 0")
    try:
        r = deposition(a.case, a.cloud, a.bins, a.window)
    except (DepositionError, OSError) as err:
        print("plotDeposition.py: error: %s" % err, file=sys.stderr)
        return 1
    print("\n".join(summary(r)))
    draw(r, a.output)
    print("Wrote %s" % a.output)
    return 0


if __name__ == "__main__":
    sys.exit(main())
