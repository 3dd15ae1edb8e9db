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

CASE defaults to the channel tutorial's particle case. The deposits are
read by cohesivehs.readers.read_deposits, the flux and the stretch drawn
computed by cohesivehs.deposition.
"""

import argparse
import os
import sys

import numpy as np

from cohesivehs.deposition import DEFAULT_WINDOW, deposition
from cohesivehs.paths import tutorial
from cohesivehs.readers import DepositionError

DEFAULT_CASE = os.path.join(tutorial("channelAgglomeration"), "particles")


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
