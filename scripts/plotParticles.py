#!/usr/bin/env python3
"""Draw the paper's Fig. 6: a snapshot of primary particles and agglomerates.

Reads the cloud at one time of a case (the Lagrangian ``positions`` and
``d`` files, through scripts/foam_lagrangian.py; ASCII, written with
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
mesh. Importable: snapshot(case, time, centre, size) returns the arrays.
"""

import argparse
import os
import re
import sys

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import foam_lagrangian as fl  # noqa: E402

DEFAULT_CASE = os.path.join(os.path.dirname(HERE), "tutorials", "channelAgglomeration",
                            "particles")
DEFAULT_SIZE = (2e-3, 1e-3)
# Colours of the classes: primaries, then agglomerates of 2, 3-4, 5-8, >8.
CLASSES = ((1, 1, "primary particles", "#4a7fb5"),
           (2, 2, "agglomerates of 2", "#e07b00"),
           (3, 4, "agglomerates of 3-4", "#c0282d"),
           (5, 8, "agglomerates of 5-8", "#7b2a8c"),
           (9, None, "agglomerates of more than 8", "#222222"))

__all__ = ["snapshot", "mesh_bounds", "ParticlesError"]


class ParticlesError(RuntimeError):
    """A case or time without Lagrangian data, or a bad window."""


def mesh_bounds(case):
    """(lo, hi) of constant/polyMesh/points, and whether the boundary has cyclics.

    Returns None for the bounds when the mesh cannot be read.
    """
    mesh = os.path.join(case, "constant", "polyMesh")
    bounds = None
    try:
        pts = fl.read_foam_list(os.path.join(mesh, "points"), 3)
        bounds = (pts.min(axis=0), pts.max(axis=0))
    except (fl.FoamFileError, OSError, ValueError):
        pass
    cyclic = False
    path = os.path.join(mesh, "boundary")
    if os.path.isfile(path):
        with open(path) as fh:
            cyclic = re.search(r"\btype\s+cyclic\s*;", fh.read()) is not None
    return bounds, cyclic


def snapshot(case, time=None, centre=None, size=DEFAULT_SIZE, cloud="kinematicCloud",
             d_primary=None, period=None):
    """The particles of ``case`` at ``time`` inside a window.

    ``time``: a time name or number (default: the latest with cloud data).
    ``centre`` (x, y) [m]: default the middle of the mesh. ``size`` (w, h) [m].
    ``d_primary``: default the smallest d of the cloud at that time.
    ``period``: the cyclic length along x for periodic images (default: the
    mesh's x-length when its boundary has cyclic patches, else none).
    Returns a dict: ``time`` (name), ``centre``, ``size``, ``bounds`` (mesh
    lo, hi or None), ``d_primary``, ``n_total``, ``n_agglomerates_total``
    (parcels with d > d_primary in the whole cloud), and for the particles
    in the window (circles touching it, images included): ``x`` (k, 2),
    ``d`` (k,), ``n`` (k,) primaries per particle, ``primary`` (k,) bool.
    Raises ParticlesError for a case or time without cloud data.
    """
    if not os.path.isdir(case):
        raise ParticlesError("no such case directory: %s" % case)
    try:
        times = fl.cloud_times(case, cloud)
    except fl.FoamFileError as err:
        raise ParticlesError(str(err))
    if not times:
        raise ParticlesError("%s has no Lagrangian data of cloud '%s' at any time "
                             "(<time>/lagrangian/%s/positions): run the case first"
                             % (case, cloud, cloud))
    if time is None:
        name = times[-1]
    else:
        try:
            time = float(time)
        except ValueError:
            raise ParticlesError("not a time: %r" % time)
        match = [t for t in times
                 if abs(fl.time_value(t) - float(time)) <= 1e-9 * max(1.0, abs(float(time)))]
        if not match:
            raise ParticlesError("%s has no cloud data at t = %s; times with data: %s"
                                 % (case, time, " ".join(times)))
        name = match[0]
    try:
        c = fl.read_cloud(case, name, cloud)
    except fl.FoamFileError as err:
        raise ParticlesError(str(err))
    if c["n"] == 0 or "d" not in c:
        raise ParticlesError("%s: the cloud has no particles (or no 'd' file) at t = %s"
                             % (case, name))
    bounds, cyclic = mesh_bounds(case)
    if centre is None:
        if bounds is not None:
            centre = 0.5 * (bounds[0][:2] + bounds[1][:2])
        else:
            centre = 0.5 * (c["positions"][:, :2].min(axis=0) + c["positions"][:, :2].max(axis=0))
    centre = np.asarray(centre, dtype=float)
    size = np.asarray(size, dtype=float)
    if size.shape != (2,) or not np.all(size > 0):
        raise ParticlesError("the window size must be two positive lengths, got %s" % size)
    if period is None and cyclic and bounds is not None:
        period = float(bounds[1][0] - bounds[0][0])
    d = c["d"]
    dp = float(d.min()) if d_primary is None else float(d_primary)
    if not dp > 0:
        raise ParticlesError("the primary diameter must be positive, got %g" % dp)
    x = c["positions"][:, :2]
    shifts = [0.0] if not period else [-period, 0.0, period]
    xs, ds = [], []
    lo, hi = centre - size / 2, centre + size / 2
    for s in shifts:
        xi = x + np.array([s, 0.0])
        r = d / 2
        inside = np.all((xi + r[:, None] >= lo) & (xi - r[:, None] <= hi), axis=1)
        xs.append(xi[inside])
        ds.append(d[inside])
    xw = np.concatenate(xs) if xs else np.zeros((0, 2))
    dw = np.concatenate(ds) if ds else np.zeros(0)
    n = np.maximum(1, np.rint((dw / dp) ** 3)).astype(int)
    primary = dw <= dp * (1 + 1e-6)
    n[primary] = 1
    return {
        "case": case, "time": name, "centre": centre, "size": size, "bounds": bounds,
        "period": period, "d_primary": dp, "n_total": int(c["n"]),
        "n_agglomerates_total": int(np.sum(d > dp * (1 + 1e-6))),
        "x": xw, "d": dw, "n": n, "primary": primary,
    }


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
