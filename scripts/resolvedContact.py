#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Both critical sticking speeds, e_eff over speeds and the wall time per contact
of each go to singleContact.csv and singleContact.png.

    python3 scripts/resolvedContact.py --out validation/results

Needs the project's environment (source scripts/env.sh) for the calculator.
Its pieces (Pair, collide, tuned_alpha, ...) are cohesivehs.theory.contact,
whose text opens this help.
"""
import argparse
import csv
import os
import sys

import numpy as np

from cohesivehs.theory import contact
from cohesivehs.theory.contact import (STEPS_PER_CONTACT, Pair, collide, critical_speed,
                                       hard_sphere_cost, hard_sphere_curve, tuned_alpha)
from cohesivehs.theory.hard_sphere import critical_speed as hard_critical_speed


def plot(path, speeds, resolved, hard, dmt, v_crit_resolved, v_crit_hard, e,
         cost_hard):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, (ax1, ax2) = plt.subplots(2, 1, figsize=(7, 7.5), sharex=True,
                                   constrained_layout=True)
    ax1.plot(speeds, [c.e_eff for c in resolved], "o-", ms=4,
             label="resolved Hertz-DMT, Tsuji damping")
    ax1.plot(speeds, [h[1] for h in hard], "s-", ms=4,
             label="hard-sphere law (cohesiveCollide, Ct = 1.43)")
    ax1.plot(speeds, [h[1] for h in dmt], "x", ms=6, color="C2",
             label="hard-sphere law, cohesion hertzDMT")
    ax1.axvline(v_crit_resolved, color="C0", ls="--", lw=1,
                label=f"critical, resolved: {100 * v_crit_resolved:.3g} cm/s")
    ax1.axvline(v_crit_hard, color="C1", ls="--", lw=1,
                label=f"critical, hard sphere: {100 * v_crit_hard:.3g} cm/s")
    ax1.axhline(e, color="gray", ls=":", lw=1, label=f"dry e = {e:g}")
    ax1.set(xscale="log", ylim=(-0.03, 1.0), ylabel="effective restitution e_eff",
            title="two 10 um quartz spheres, head-on (0: agglomerate)")
    ax1.legend(fontsize=8, loc="center right")
    ax2.plot(speeds, [c.seconds for c in resolved], "o-", ms=4,
             label="resolved (Python RK4)")
    ax2.axhline(cost_hard, color="C1", label="hard sphere (C++ calculator, per pair)")
    ax2.set(xscale="log", yscale="log", xlabel="approach speed v [m/s]",
            ylabel="wall time per contact [s]")
    ax2.legend(fontsize=8)
    fig.savefig(path, dpi=120)


def parse_args(argv=None):
    p = argparse.ArgumentParser(description=contact.__doc__ + __doc__,
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--out", default="validation/results",
                   help="folder for singleContact.csv and .png (validation/results)")
    p.add_argument("--points", type=int, default=25, help="speeds, log-spaced (25)")
    p.add_argument("--speeds", type=float, nargs=2, default=[1e-3, 1.0],
                   metavar=("MIN", "MAX"), help="approach speed range [m/s] (1e-3 1)")
    p.add_argument("--steps", type=int, default=STEPS_PER_CONTACT,
                   help=f"steps per contact time ({STEPS_PER_CONTACT})")
    return p.parse_args(argv)


def main(argv=None):
    args = parse_args(argv)
    pair = Pair()
    speeds = np.logspace(np.log10(args.speeds[0]), np.log10(args.speeds[1]), args.points)

    alpha = tuned_alpha(pair, steps_per_contact=args.steps)
    resolved = [collide(pair, v, alpha, steps_per_contact=args.steps) for v in speeds]
    v_crit_resolved = critical_speed(pair, alpha, steps_per_contact=args.steps)
    hard = hard_sphere_curve(pair, speeds)
    dmt = hard_sphere_curve(pair, speeds, "hertzDMT")
    v_crit_hard = hard_critical_speed(pair.d1, pair.d2, pair.rho1, pair.rho2, pair.coeffs())
    cost_hard = hard_sphere_cost(pair)

    os.makedirs(args.out, exist_ok=True)
    with open(os.path.join(args.out, "singleContact.csv"), "w", newline="") as fh:
        w = csv.writer(fh)
        w.writerow(["v", "e_eff_resolved", "outcome_resolved", "steps_resolved",
                    "cost_resolved_s", "e_eff_hard_sphere", "outcome_hard_sphere",
                    "cost_hard_sphere_s", "e_eff_hertzDMT", "outcome_hertzDMT"])
        for v, c, (outcome, e_hard), (outcome_dmt, e_dmt) in zip(speeds, resolved,
                                                                  hard, dmt):
            w.writerow([f"{v:.6g}", f"{c.e_eff:.6g}", c.outcome, c.steps,
                        f"{c.seconds:.4g}", f"{e_hard:.6g}", outcome, f"{cost_hard:.4g}",
                        f"{e_dmt:.6g}", outcome_dmt])
    plot(os.path.join(args.out, "singleContact.png"), speeds, resolved, hard, dmt,
         v_crit_resolved, v_crit_hard, pair.e, cost_hard)

    cost_resolved = np.mean([c.seconds for c in resolved])
    steps = np.mean([c.steps for c in resolved])
    print(f"tuned damping alpha = {alpha:.6g} (eta = alpha sqrt(m* k)), "
          f"{args.steps} steps per contact time")
    print(f"critical sticking speed: resolved {v_crit_resolved:.4g} m/s, "
          f"hard sphere {v_crit_hard:.4g} m/s (closed form)")
    for v, c, (_, e_hard), (_, e_dmt) in zip(speeds, resolved, hard, dmt):
        print(f"v = {v:.3g} m/s: e_eff resolved {c.e_eff:.4f} ({c.outcome}, "
              f"{c.steps} steps, {c.seconds * 1e3:.3g} ms), hard sphere {e_hard:.4f}, "
              f"hertzDMT {e_dmt:.4f}")
    print(f"cost per contact: resolved {cost_resolved:.3g} s ({steps:.0f} steps, "
          f"{cost_resolved / steps:.3g} s a step), hard sphere {cost_hard:.3g} s; "
          f"ratio {cost_resolved / cost_hard:.3g}")
    print(f"wrote {args.out}/singleContact.csv and singleContact.png")
    return 0


if __name__ == "__main__":
    sys.exit(main())
