#!/usr/bin/env python3
"""Draw the paper's Fig. 7: particle-particle collisions and agglomerations in time.

Reads the cumulative counters that the cohesiveHardSphere collision model
writes every step,

    <case>/postProcessing/<cloud>/cohesiveHardSphere/<startTime>/collisions.dat

(columns Time, collisions, bounces, agglomerations, repeats, wallCollisions,
parcels; a '#' header names them). A restarted run writes a folder per start
time; they are joined in time order, a later start replacing what an earlier
folder has after it. Draws the cumulative number of particle-particle
collisions (solid) and of those that formed agglomerates (dashed) against
time, and below them the agglomerating fraction agglomerations/collisions
(Kosinski & Hoffmann 2010 find about 25%, drawn dotted). Where the run has
the agglomerateSizes cloud function (as the channel tutorial does), draws
beside them the share of the primaries in singlets, doublets, triplets and
clusters of 4 or more at every write. Prints the final numbers.

    python3 scripts/plotCollisions.py [CASE] [-o collisions.png]

CASE defaults to the channel tutorial's particle case. The counters are
read by cohesivehs.readers.read_collisions.
"""

import argparse
import os
import sys

from cohesivehs.paths import tutorial
from cohesivehs.readers import CollisionsError, read_agglomerate_shares, read_collisions

DEFAULT_CASE = os.path.join(tutorial("channelAgglomeration"), "particles")
PAPER_FRACTION = 0.25


def summary(c):
    """The lines printed for a read_collisions result."""
    n, a = int(c["collisions"][-1]), int(c["agglomerations"][-1])
    frac = "%.2f%%" % (100.0 * a / n) if n else "n/a"
    return [
        "At t = %g s (%d steps, start folders %s):"
        % (c["time"][-1], len(c["time"]), " ".join(c["folders"])),
        "  particle-particle collisions %d, agglomerations %d (%s of the collisions; "
        "paper ~%d%%), bounces %d" % (n, a, frac, 100 * PAPER_FRACTION, int(c["bounces"][-1])),
        "  repeats %d, wall collisions %d, parcels %d"
        % (int(c["repeats"][-1]), int(c["wallCollisions"][-1]), int(c["parcels"][-1])),
    ]


def draw(c, output, title=None, shares=None):
    """Fig. 7 from a read_collisions result, saved to ``output``; beside it,
    with a read_agglomerate_shares result, the primaries' shares by cluster
    size at the writes."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    t = c["time"]
    if shares is None:
        fig, (ax, bx) = plt.subplots(2, 1, sharex=True, figsize=(7, 6.5),
                                     gridspec_kw={"height_ratios": (2, 1)})
    else:
        fig = plt.figure(figsize=(12, 6.5))
        grid = fig.add_gridspec(2, 2, height_ratios=(2, 1))
        ax = fig.add_subplot(grid[0, 0])
        bx = fig.add_subplot(grid[1, 0], sharex=ax)
        plt.setp(ax.get_xticklabels(), visible=False)
        sx = fig.add_subplot(grid[:, 1], sharex=ax)
        sx.set_xlabel("t [s]")
        ts = shares["Time"]
        for k, (name, label) in enumerate((("share1", "singlets"), ("share2", "doublets"),
                                          ("share3", "triplets"), ("share4plus", "4 or more"))):
            sx.plot(ts, shares[name], "o-", color="C%d" % k, ms=3, label=label)
        sx.set_ylim(0, 1.05)
        sx.set_ylabel("share of the primaries")
        sx.set_title("Agglomerate sizes (agglomerateSizes)")
        sx.legend(loc="center right")
        sx.grid(alpha=0.3)
    ax.plot(t, c["collisions"], "k-", label="particle-particle collisions")
    ax.plot(t, c["agglomerations"], "k--", label="collisions that formed agglomerates")
    ax.set_ylabel("cumulative number")
    ax.set_ylim(bottom=0)
    ax.legend(loc="upper left")
    ax.grid(alpha=0.3)
    ax.set_title(title or "Collisions and agglomerations (Kosinski & Hoffmann 2010, Fig. 7)")
    bx.plot(t, c["fraction"], "C0-", label="agglomerations / collisions")
    bx.axhline(PAPER_FRACTION, color="0.4", ls=":", label="paper: about 25%")
    bx.set_ylim(0, 1.05)
    bx.set_xlabel("t [s]")
    bx.set_ylabel("agglomerating fraction")
    bx.legend(loc="upper right")
    bx.grid(alpha=0.3)
    bx.set_xlim(0, max(t[-1], 1e-300))
    fig.tight_layout()
    fig.savefig(output, dpi=120)
    plt.close(fig)


def main(argv=None):
    p = argparse.ArgumentParser(
        description="Draw the paper's Fig. 7 from the cohesiveHardSphere counters "
        "(postProcessing/<cloud>/cohesiveHardSphere/<startTime>/collisions.dat): "
        "cumulative collisions (solid) and agglomerations (dashed) against time, "
        "and the agglomerating fraction; prints the final numbers.")
    p.add_argument("case", nargs="?", default=DEFAULT_CASE,
                   help="case directory (default: %(default)s)")
    p.add_argument("-o", "--output", default="collisions.png",
                   help="PNG to write (default: %(default)s)")
    p.add_argument("--cloud", default="kinematicCloud", help="cloud name (default: %(default)s)")
    p.add_argument("--title", default=None, help="title of the figure")
    a = p.parse_args(argv)
    try:
        c = read_collisions(a.case, a.cloud)
    except (CollisionsError, OSError) as err:
        print("plotCollisions.py: error: %s" % err, file=sys.stderr)
        return 1
    print("\n".join(summary(c)))
    shares = read_agglomerate_shares(a.case, a.cloud)
    if shares is not None and len(shares["Time"]):
        print("  agglomerates %d of %d parcels; shares of the primaries in sizes 1, 2, 3, "
              "4+: %.3f %.3f %.3f %.3f" % tuple([shares[k][-1] for k in (
                  "agglomerates", "parcels", "share1", "share2", "share3", "share4plus")]))
    else:
        shares = None
    draw(c, a.output, a.title, shares)
    print("Wrote %s" % a.output)
    return 0


if __name__ == "__main__":
    sys.exit(main())
