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
(Kosinski & Hoffmann 2010 find about 25%, drawn dotted). Prints the final
numbers.

    python3 scripts/plotCollisions.py [CASE] [-o collisions.png]

CASE defaults to the channel tutorial's particle case. Importable:
read_collisions(case) returns the arrays.
"""

import argparse
import os
import sys

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
DEFAULT_CASE = os.path.join(os.path.dirname(HERE), "tutorials", "channelAgglomeration",
                            "particles")
COLUMNS = ("Time", "collisions", "bounces", "agglomerations", "repeats",
           "wallCollisions", "parcels")
PAPER_FRACTION = 0.25

__all__ = ["read_collisions", "CollisionsError", "COLUMNS"]


class CollisionsError(RuntimeError):
    """A case without counters, or counters that cannot be read."""


def _read_one(path):
    """The columns of one collisions.dat as a dict of arrays (possibly empty)."""
    names = None
    rows = []
    with open(path) as fh:
        for line in fh:
            s = line.strip()
            if not s:
                continue
            if s.startswith("#"):
                words = s.lstrip("#").split()
                if words and words[0] == "Time":
                    names = words
                continue
            try:
                rows.append([float(w) for w in s.split()])
            except ValueError:
                raise CollisionsError("%s: cannot read the line %r" % (path, s))
    names = names or list(COLUMNS)
    missing = [c for c in COLUMNS if c not in names]
    if missing:
        raise CollisionsError("%s: no column(s) %s in the header" % (path, ", ".join(missing)))
    if rows and any(len(r) != len(names) for r in rows):
        raise CollisionsError("%s: rows of %d values for %d columns"
                              % (path, len(rows[0]), len(names)))
    data = np.array(rows, dtype=float).reshape(-1, len(names))
    return {c: data[:, k] for k, c in enumerate(names)}


def read_collisions(case, cloud="kinematicCloud"):
    """The counters of ``case`` in time order, over all start-time folders.

    Returns a dict of float arrays keyed by the column names (``Time``,
    ``collisions``, ``bounces``, ``agglomerations``, ``repeats``,
    ``wallCollisions``, ``parcels``, and any further columns that every
    folder's header names: ``wallCaptures``, ``<patch>Depositions``,
    ``<patch>DepositedMass``), plus ``time`` (= ``Time``) and
    ``fraction`` (agglomerations/collisions, NaN where there are none yet)
    and ``folders`` (the start-time folders read). Raises CollisionsError
    when the case has no collisions.dat.
    """
    if not os.path.isdir(case):
        raise CollisionsError("no such case directory: %s" % case)
    base = os.path.join(case, "postProcessing", cloud, "cohesiveHardSphere")
    folders = []
    if os.path.isdir(base):
        for name in os.listdir(base):
            try:
                t = float(name)
            except ValueError:
                continue
            if os.path.isfile(os.path.join(base, name, "collisions.dat")):
                folders.append((t, name))
    if not folders:
        raise CollisionsError(
            "%s has no postProcessing/%s/cohesiveHardSphere/<startTime>/collisions.dat: "
            "run the case first (with collisionModel cohesiveHardSphere)" % (case, cloud))
    folders.sort()
    parts = []
    for t, name in folders:
        part = _read_one(os.path.join(base, name, "collisions.dat"))
        # A restart at t replaces whatever the earlier folders hold after t.
        parts = [{c: p[c][p["Time"] <= t] for c in p} for p in parts]
        parts.append(part)
    # Columns beyond COLUMNS (wallCaptures, <patch>Depositions, ...) when
    # every folder has them
    names = [c for c in parts[-1] if all(c in p for p in parts)]
    out = {c: np.concatenate([p[c] for p in parts]) for c in names}
    if len(out["Time"]) == 0:
        raise CollisionsError("%s: the collisions.dat files hold no rows yet" % base)
    out["time"] = out["Time"]
    with np.errstate(invalid="ignore", divide="ignore"):
        out["fraction"] = np.where(out["collisions"] > 0,
                                   out["agglomerations"] / np.maximum(out["collisions"], 1),
                                   np.nan)
    out["folders"] = [name for t, name in folders]
    return out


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


def draw(c, output, title=None):
    """Fig. 7 from a read_collisions result, saved to ``output``."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    t = c["time"]
    fig, (ax, bx) = plt.subplots(2, 1, sharex=True, figsize=(7, 6.5),
                                 gridspec_kw={"height_ratios": (2, 1)})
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
    draw(c, a.output, a.title)
    print("Wrote %s" % a.output)
    return 0


if __name__ == "__main__":
    sys.exit(main())
