#!/usr/bin/env python3
"""Draw the paper's Fig. 6: a snapshot of primary particles and agglomerates.

Reads the cloud at one time of a case (the Lagrangian ``positions`` and
``d`` files, through cohesivehs.readers.snapshot; ASCII, written with
``writeLagrangianPositions 1``) and draws the particles in a window of the
x-y plane as circles of their true diameter (data units, equal aspect):
primary particles (d = the primary diameter, by default the smallest in the
cloud) in one colour and agglomerates (larger d) in others, by the number
of primaries they hold, n = (d/d_primary)^3 rounded (an agglomerate has the
summed volume of its parents). Walls inside the window are drawn; a window
across a cyclic x-end shows the particles' periodic images when --period
(default: the mesh's length along x, when the case's boundary has cyclic
patches) is given.

    python3 scripts/plotParticles.py [CASE] [--time T] [--centre X Y]
                                     [--size W H] [-o particles.png]

CASE defaults to the channel tutorial's particle case, the time to the
latest with cloud data, the window to 2 mm x 1 mm around the middle of the
mesh.
"""

import argparse
import os
import sys

import numpy as np

from cohesivehs.paths import tutorial
from cohesivehs.readers import DEFAULT_SIZE, ParticlesError, snapshot

DEFAULT_CASE = os.path.join(tutorial("channelAgglomeration"), "particles")
# Colours of the classes: primaries, then agglomerates of 2, 3-4, 5-8, >8.
CLASSES = ((1, 1, "primary particles", "#4a7fb5"),
           (2, 2, "agglomerates of 2", "#e07b00"),
           (3, 4, "agglomerates of 3-4", "#c0282d"),
           (5, 8, "agglomerates of 5-8", "#7b2a8c"),
           (9, None, "agglomerates of more than 8", "#222222"))


def draw(s, output, unit=1e-3):
    """Fig. 6 from a snapshot result, saved to ``output`` (axes in mm)."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.collections import EllipseCollection
    from matplotlib.lines import Line2D

    w, h = s["size"]
    lo, hi = s["centre"] - s["size"] / 2, s["centre"] + s["size"] / 2
    width = 8.0
    fig, ax = plt.subplots(figsize=(width, max(2.5, width * h / w + 1.2)))
    handles = []
    for nlo, nhi, label, colour in CLASSES:
        if nlo == 1:
            sel = s["primary"]
        else:
            sel = (~s["primary"]) & (s["n"] >= nlo) & ((s["n"] <= nhi) if nhi else True)
        if not np.any(sel):
            continue
        dd = s["d"][sel] / unit
        ax.add_collection(EllipseCollection(
            dd, dd, np.zeros_like(dd), units="xy", offsets=s["x"][sel] / unit,
            transOffset=ax.transData, facecolors=colour, edgecolors="none"))
        text = "%s (%d)" % (label, int(np.sum(sel)))
        if nlo == 1:
            text = "primary particles, d = %.3g \u00b5m (%d)" % (s["d_primary"] * 1e6, int(np.sum(sel)))
        handles.append(Line2D([], [], ls="", marker="o", color=colour, label=text))
    if s["bounds"] is not None:
        for yw in (s["bounds"][0][1], s["bounds"][1][1]):
            if lo[1] <= yw <= hi[1]:
                ax.axhline(yw / unit, color="k", lw=2)
                if not any(getattr(hd, "get_label", lambda: "")() == "wall" for hd in handles):
                    handles.append(Line2D([], [], color="k", lw=2, label="wall"))
    ax.set_xlim(lo[0] / unit, hi[0] / unit)
    ax.set_ylim(lo[1] / unit, hi[1] / unit)
    ax.set_aspect("equal")
    ax.set_xlabel("x [mm]")
    ax.set_ylabel("y [mm]")
    ax.set_title("t = %s s: %d particles drawn to size in the window; %d parcels, "
                 "%d of them agglomerates, in the cloud"
                 % (s["time"], len(s["d"]), s["n_total"], s["n_agglomerates_total"]),
                 fontsize=9)
    if handles:
        fig.legend(handles=handles, loc="lower center", ncol=min(3, len(handles)),
                   fontsize=8, frameon=False)
    fig.tight_layout(rect=(0, 0.08 if len(handles) <= 3 else 0.13, 1, 1))
    fig.savefig(output, dpi=200)
    plt.close(fig)


def main(argv=None):
    p = argparse.ArgumentParser(
        description="Draw the paper's Fig. 6: particles of a cloud at one time in a "
        "window of the x-y plane, to size, primaries and agglomerates in colours.")
    p.add_argument("case", nargs="?", default=DEFAULT_CASE,
                   help="case directory (default: %(default)s)")
    p.add_argument("--time", default=None,
                   help="time (default: the latest with cloud data)")
    p.add_argument("--centre", nargs=2, type=float, metavar=("X", "Y"), default=None,
                   help="window centre [m] (default: the middle of the mesh)")
    p.add_argument("--size", nargs=2, type=float, metavar=("W", "H"),
                   default=list(DEFAULT_SIZE),
                   help="window width and height [m] (default: 2e-3 1e-3)")
    p.add_argument("--d-primary", type=float, default=None,
                   help="primary diameter [m] (default: the smallest d in the cloud)")
    p.add_argument("--period", type=float, default=None,
                   help="cyclic length along x for periodic images [m] (default: the "
                   "mesh's x-length if it has cyclic patches)")
    p.add_argument("--cloud", default="kinematicCloud", help="cloud name (default: %(default)s)")
    p.add_argument("-o", "--output", default="particles.png",
                   help="PNG to write (default: %(default)s)")
    a = p.parse_args(argv)
    try:
        s = snapshot(a.case, a.time, a.centre, a.size, a.cloud, a.d_primary, a.period)
    except ParticlesError as err:
        print("plotParticles.py: error: %s" % err, file=sys.stderr)
        return 1
    agg = ~s["primary"]
    print("t = %s s: %d parcels in the cloud, %d agglomerates (d_primary = %.4g m); "
          "window %.3g x %.3g mm at (%.4g, %.4g) mm: %d primaries, %d agglomerates%s"
          % (s["time"], s["n_total"], s["n_agglomerates_total"], s["d_primary"],
             s["size"][0] * 1e3, s["size"][1] * 1e3, s["centre"][0] * 1e3,
             s["centre"][1] * 1e3, int(np.sum(s["primary"])), int(np.sum(agg)),
             " (largest of %d primaries)" % s["n"][agg].max() if np.any(agg) else ""))
    draw(s, a.output)
    print("Wrote %s" % a.output)
    return 0


if __name__ == "__main__":
    sys.exit(main())
