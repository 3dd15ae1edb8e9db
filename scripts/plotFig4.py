#!/usr/bin/env python3
"""Draw the paper's Fig. 4 from the OpenFOAM runs of the two-particle collision.

Reads the Lagrangian output of tutorials/twoParticleCollision/classic (column
A) and .../cohesive (column B) and draws, for each, three snapshots as rows:
the output time nearest to t_c/2 (before the contact time t_c), the first
after it, and the last output time. Each particle is a circle of its true
size in the x-y plane, with an arrow for its velocity (its displacement over
--arrow-time) from its rim, and a radius line showing its orientation.

The orientation is the accumulated rotation angle about z of a radius that
points along +x at t = 0. With no fluid torque the spin is constant between
collisions, so the angle is integrated piecewise, not from the snapshots:
theta(t) = omega_z0 t before t_c, and theta(t_c) + omega_z (t - t_c) after
it, where omega_z0 is the particle's spin at the first output time and
omega_z its spin at t, omega = angularMomentum / (0.1 m d^2),
m = rho pi d^3 / 6. A particle that appears after t_c (an agglomerate) starts
at theta = 0 at t_c. This is exact for a single collision event at t_c.

t_c is, unless --tc gives it, where the straight lines of the two particles
of the first output time come to contact, |x2 - x1| = (d1 + d2)/2.

Run the cases first (tutorials/twoParticleCollision/Allrun).
"""
import argparse
import math
import os
import sys

import numpy as np

from cohesivehs import readers
from cohesivehs.paths import tutorial

TUTORIAL = tutorial("twoParticleCollision")


class Fig4Error(RuntimeError):
    """A problem with the input that the user can fix; printed without a traceback."""


def parse_args(argv=None):
    """Command line options (see --help)."""
    p = argparse.ArgumentParser(
        description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    p.add_argument("--classic", default=os.path.join(TUTORIAL, "classic"),
                   help="case of column A (default: %(default)s)")
    p.add_argument("--cohesive", default=os.path.join(TUTORIAL, "cohesive"),
                   help="case of column B (default: %(default)s)")
    p.add_argument("--cloud", default="kinematicCloud",
                   help="cloud name (default: %(default)s)")
    p.add_argument("--tc", type=float, default=None,
                   help="contact time [s] (default: from the first output time's "
                        "straight lines)")
    p.add_argument("--times", nargs=3, metavar=("BEFORE", "AFTER", "LAST"),
                   default=None,
                   help="three time directory names to draw instead of the "
                        "automatic choice (same for both cases)")
    p.add_argument("--arrow-time", type=float, default=1e-4,
                   help="velocity arrows are U times this [s] (default: %(default)s; "
                        "0: no arrows)")
    p.add_argument("-o", "--output", default="fig4.png",
                   help="output PNG (default: %(default)s)")
    return p.parse_args(argv)


def load_case(case, cloud):
    """All snapshots of a case: list of read_cloud dicts, by time; Fig4Error if none."""
    if not os.path.isdir(case):
        raise Fig4Error("no such case directory: %s" % case)
    try:
        times = readers.cloud_times(case, cloud)
    except readers.FoamFileError as err:
        raise Fig4Error(str(err))
    if not times:
        raise Fig4Error(
            "no Lagrangian data of cloud '%s' in %s: run the case first "
            "(its Allrun)" % (cloud, case)
        )
    try:
        return [readers.read_cloud(case, t, cloud) for t in times]
    except readers.FoamFileError as err:
        raise Fig4Error(str(err))


def contact_time(snaps, case):
    """Straight-line contact time of the pair of the first snapshot with 2 parcels."""
    for s in snaps:
        if s["n"] == 2:
            r = s["positions"][1] - s["positions"][0]
            g = s["U"][1] - s["U"][0]
            big_r = 0.5 * (s["d"][0] + s["d"][1])
            a, b, c = g @ g, 2.0 * (r @ g), r @ r - big_r ** 2
            disc = b * b - 4.0 * a * c
            if a == 0.0 or disc < 0.0:
                break
            tau = (-b - math.sqrt(disc)) / (2.0 * a)
            return s["time"] + tau
    raise Fig4Error(
        "%s: cannot find the contact time from the first output time (not "
        "two parcels on a colliding course): give --tc" % case
    )


def choose(snaps, tc, case, names=None):
    """The (before, after, last) snapshots: explicit names, or around tc."""
    if names:
        by_name = {s["timeName"]: s for s in snaps}
        missing = [n for n in names if n not in by_name]
        if missing:
            raise Fig4Error("%s has no cloud data at time(s) %s (it has %s)"
                            % (case, " ".join(missing),
                               " ".join(by_name)))
        return [by_name[n] for n in names]
    before = [s for s in snaps if s["time"] < tc]
    after = [s for s in snaps if s["time"] > tc]
    if not before or not after:
        raise Fig4Error(
            "%s: need output times before and after t_c = %.6g s (has %s to %s)"
            % (case, tc, snaps[0]["timeName"], snaps[-1]["timeName"])
        )
    # "Before" about half-way to the contact, so that the pair is seen apart
    first = min(before, key=lambda s: abs(s["time"] - tc / 2))
    return [first, after[0], snaps[-1]]


def angles(snap, snaps, tc):
    """Rotation angle about z [rad] of each parcel of ``snap`` (see the module doc)."""
    first = snaps[0]
    key0 = {(p, i): k for k, (p, i) in
            enumerate(zip(first["origProc"], first["origId"]))}
    omega0_all = readers.angular_velocity(first)[:, 2]
    omega = readers.angular_velocity(snap)[:, 2]
    t = snap["time"]
    out = np.zeros(snap["n"])
    for k, ident in enumerate(zip(snap["origProc"], snap["origId"])):
        if ident in key0:
            w0 = omega0_all[key0[ident]]
            out[k] = w0 * min(t, tc) + (omega[k] * (t - tc) if t > tc else 0.0)
        else:
            out[k] = omega[k] * max(t - tc, 0.0)
    return out


def draw(args, cases):
    """Draw the 3 x 2 figure of ``cases`` [(label, case, snaps, tc, chosen)]."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.patches import Circle

    um = 1e6
    fig, axes = plt.subplots(3, 2, figsize=(9, 11), squeeze=False)
    rows = ["before", "just after", "long after"]
    colours = ["tab:blue", "tab:orange", "tab:green", "tab:red", "tab:purple"]
    for row in range(3):
        # Common window for the row: both cases, same scale.
        lo = np.array([np.inf, np.inf])
        hi = -lo
        for _, _, _, _, chosen in cases:
            s = chosen[row]
            if s["n"]:
                r = 0.5 * s["d"][:, None]
                lo = np.minimum(lo, (s["positions"][:, :2] - r).min(axis=0))
                hi = np.maximum(hi, (s["positions"][:, :2] + r).max(axis=0))
        if not np.all(np.isfinite(lo)):
            lo, hi = np.zeros(2), np.ones(2) * 1e-5
        centre = 0.5 * (lo + hi)
        half = 0.5 * (hi - lo).max() + 8e-6 + 0.07 * args.arrow_time
        for col, (label, case, snaps, tc, chosen) in enumerate(cases):
            ax = axes[row][col]
            s = chosen[row]
            theta = angles(s, snaps, tc)
            omega = readers.angular_velocity(s)[:, 2] if s["n"] else []
            for k in range(s["n"]):
                x, y = s["positions"][k, :2] * um
                rad = 0.5 * s["d"][k] * um
                c = colours[int(s["origId"][k]) % len(colours)]
                ax.add_patch(Circle((x, y), rad, facecolor=c, alpha=0.35,
                                    edgecolor=c, linewidth=1.5))
                ax.plot([x, x + rad * math.cos(theta[k])],
                        [y, y + rad * math.sin(theta[k])], color="k", lw=1.5)
                u = s["U"][k, :2] * args.arrow_time * um
                speed = np.hypot(u[0], u[1])
                if args.arrow_time > 0 and speed > 0:
                    # From the rim, so as not to hide the orientation line.
                    x0, y0 = x + rad * u[0] / speed, y + rad * u[1] / speed
                    ax.annotate("", xy=(x0 + u[0], y0 + u[1]), xytext=(x0, y0),
                                arrowprops=dict(arrowstyle="->", color=c, lw=1.2))
                ax.text(x, y - rad - 1.0, "%d" % (s["origId"][k] + 1),
                        ha="center", va="top", fontsize=8, color=c)
            ax.set_xlim((centre[0] - half) * um, (centre[0] + half) * um)
            ax.set_ylim((centre[1] - half) * um, (centre[1] + half) * um)
            ax.set_aspect("equal")
            ax.grid(True, lw=0.3, alpha=0.5)
            ax.set_title("%s, %s: t = %.4g ms (t_c = %.4g ms)"
                         % (label, rows[row], s["time"] * 1e3, tc * 1e3), fontsize=9)
            if s["n"]:
                spin = ", ".join("%.4g" % w for w in omega)
                speed = ", ".join("%.4g" % np.linalg.norm(u) for u in s["U"])
                ax.text(0.02, 0.02, "|U| [m/s]: %s\nomega_z [rad/s]: %s"
                        % (speed, spin), transform=ax.transAxes, fontsize=7,
                        va="bottom")
            else:
                ax.text(0.5, 0.5, "no parcels", transform=ax.transAxes,
                        ha="center")
            if row == 2:
                ax.set_xlabel("x [um]")
            if col == 0:
                ax.set_ylabel("y [um]")
    fig.suptitle("Two-particle collision (Kosinski & Hoffmann 2010, Fig. 4)\n"
                 "circles to scale; black line: orientation; arrows: U x %.3g s"
                 % args.arrow_time, fontsize=10)
    fig.tight_layout()
    fig.savefig(args.output, dpi=120)
    plt.close(fig)


def main(argv=None):
    """Entry point: returns the exit status."""
    args = parse_args(argv)
    try:
        cases = []
        for label, case in (("A: classic", args.classic),
                            ("B: cohesive", args.cohesive)):
            snaps = load_case(case, args.cloud)
            tc = args.tc if args.tc is not None else contact_time(snaps, case)
            chosen = choose(snaps, tc, case, args.times)
            cases.append((label, case, snaps, tc, chosen))
        draw(args, cases)
    except Fig4Error as err:
        print("plotFig4.py: error: %s" % err, file=sys.stderr)
        return 2
    for label, case, _, tc, chosen in cases:
        print("%s (%s): t_c = %.6g s, times %s" % (
            label, case, tc, " ".join(s["timeName"] for s in chosen)))
    print("wrote %s" % args.output)
    return 0


if __name__ == "__main__":
    sys.exit(main())
