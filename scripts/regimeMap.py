#!/usr/bin/env python3
"""Regime map of the cohesive hard-sphere law for one pair of spheres.

Sweeps the impact speed |G0| and the impact angle (between the relative
velocity and the line of centres; 0 = head-on) of two spin-free spheres
through the calculator cohesiveCollide, and draws where the pair bounces or
agglomerates, sliding or sticking, and the effective normal restitution
-n.G/n.G0 of the bounces. Prints the critical normal approach speed found
by a head-on sweep and the closed form of model.md (hamakerContact) or the
resolved contact's (hertzDMT, scripts/resolvedContact.py).

Needs the project's environment: source scripts/env.sh first.
"""
import argparse
import copy
import sys

import numpy as np

from cohesivehs import calculator as cc
from cohesivehs import materials
from cohesivehs.theory import contact as rc
from cohesivehs.theory.hard_sphere import critical_speed


def parse_args(argv=None):
    p = argparse.ArgumentParser(description=__doc__,
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--d1", type=float, default=materials.D, help="diameter 1 [m] (10e-6)")
    p.add_argument("--d2", type=float, default=materials.D, help="diameter 2 [m] (10e-6)")
    p.add_argument("--rho", type=float, default=materials.RHO, help="density [kg/m3] (2200)")
    p.add_argument("--e", type=float, default=materials.RESTITUTION,
                   help="normal restitution (0.9)")
    p.add_argument("--f", type=float, default=materials.FRICTION,
                   help="friction coefficient (0.15)")
    p.add_argument("--A", type=float, default=materials.A, help="Hamaker constant [J] (1e-19)")
    p.add_argument("--E", type=float, default=materials.E, help="Young's modulus [Pa] (7e10)")
    p.add_argument("--nu", type=float, default=materials.NU, help="Poisson ratio (0.16)")
    p.add_argument("--Ct", type=float, default=1.43, help="contact-time coefficient (1.43)")
    p.add_argument("--Dc", type=float, default=materials.DC, help="contact separation [m] (2e-10)")
    p.add_argument("--tangentialCriterion", choices=["paper", "none"], default="paper")
    p.add_argument("--cohesion", choices=["hamakerContact", "hertzDMT"],
                   default="hamakerContact", help="cohesion law (hamakerContact)")
    p.add_argument("--speeds", type=float, nargs=2, default=[1e-3, 1.0],
                   metavar=("MIN", "MAX"), help="impact speed range [m/s] (1e-3 1)")
    p.add_argument("--resolution", type=int, default=120,
                   help="points along each axis (120)")
    p.add_argument("-o", "--output", default="regimeMap.png", help="PNG file (regimeMap.png)")
    return p.parse_args(argv)


def main(argv=None):
    args = parse_args(argv)
    coeffs = copy.deepcopy(materials.PAPER_COEFFS)
    coeffs.update(e=args.e, f=args.f, tangentialCriterion=args.tangentialCriterion,
                  cohesion=args.cohesion)
    coeffs["hamakerContactCoeffs"] = dict(A=args.A, E=args.E, nu=args.nu,
                                          Ct=args.Ct, Dc=args.Dc)
    coeffs["hertzDMTCoeffs"] = dict(A=args.A, E=args.E, nu=args.nu, Dc=args.Dc)
    hamaker = args.cohesion == "hamakerContact"

    if hamaker:
        v_ref = critical_speed(args.d1, args.d2, args.rho, args.rho, coeffs)
        reference = "closed form"
    else:
        pair = rc.Pair(d1=args.d1, d2=args.d2, rho1=args.rho, rho2=args.rho, E=args.E,
                       nu=args.nu, A=args.A, Dc=args.Dc, e=args.e)
        v_ref = rc.critical_speed(pair, rc.tuned_alpha(pair))
        reference = "resolved contact"
    v_sweep, width = cc.critical_speed_sweep(coeffs, args.d1, args.d2, args.rho, args.rho)
    law = f"Ct = {args.Ct:g}" if hamaker else "hertzDMT"
    print(f"pair d1 = {args.d1:g} m, d2 = {args.d2:g} m, rho = {args.rho:g} kg/m3, "
          f"e = {args.e:g}, f = {args.f:g}, A = {args.A:g} J, {law}")
    print(f"critical normal approach speed: sweep {v_sweep:.9g} m/s "
          f"(bracket {width:.2g}), {reference} {v_ref:.9g} m/s, "
          f"relative difference {abs(v_sweep - v_ref) / v_ref:.2g}")

    speeds = np.logspace(np.log10(args.speeds[0]), np.log10(args.speeds[1]), args.resolution)
    angles = np.linspace(0.0, 89.0, args.resolution)
    pairs = []
    for a in np.radians(angles):
        for v in speeds:
            G0 = v * np.array([np.cos(a), np.sin(a), 0.0])
            pairs.append(cc.pair_at_contact(args.d1, args.d2, (1, 0, 0), G0, (0, 0, 0),
                                            rho1=args.rho, rho2=args.rho))
    results = cc.run(coeffs, pairs)

    shape = (len(angles), len(speeds))
    code = {("bounce", "slide"): 0, ("bounce", "stick"): 1,
            ("agglomerate", "stick"): 2, ("agglomerate", "slide"): 3}
    regime = np.array([code[(r["outcome"], r["regime"])] for r in results]).reshape(shape)
    restitution = np.full(len(results), np.nan)
    for i, (p, r) in enumerate(zip(pairs, results)):
        if r["outcome"] == "bounce":
            nG0 = (p["U1"] - p["U2"])[0]
            restitution[i] = -(r["U1"] - r["U2"])[0] / nG0
    restitution = restitution.reshape(shape)
    agglomerated = regime >= 2
    print(f"{agglomerated.mean():.1%} of the map agglomerates; "
          f"{sum(r['repeats'] > 0 for r in results)} of {len(results)} collisions repeat; "
          f"largest effective normal restitution {np.nanmax(restitution, initial=0):.3g}")

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.colors import ListedColormap

    fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(12, 4.8), constrained_layout=True)
    cmap = ListedColormap(["#9ecae1", "#3182bd", "#e6550d", "#fdae6b"])
    ax1.pcolormesh(speeds, angles, regime, cmap=cmap, vmin=-0.5, vmax=3.5, shading="nearest")
    vn = np.linspace(0, 89, 200)
    ax1.plot(v_ref / np.cos(np.radians(vn)), vn, "k--", lw=1,
             label=f"n.G0 = critical {100 * v_ref:.2f} cm/s")
    handles = [plt.Rectangle((0, 0), 1, 1, color=cmap(i)) for i in range(4)]
    ax1.legend(handles + ax1.get_lines(),
               ["bounce, slide", "bounce, stick", "agglomerate, stick",
                "agglomerate, slide", ax1.get_lines()[0].get_label()],
               loc="upper left", fontsize=8)
    ax1.set(xscale="log", xlim=(speeds[0], speeds[-1]), ylim=(angles[0], angles[-1]),
            xlabel="impact speed |G0| [m/s]", ylabel="impact angle from the normal [deg]",
            title=f"outcome (regime of the first exchange), "
                  f"tangentialCriterion {args.tangentialCriterion}")
    # Red where a repeat rebounds faster than the pair came (above e): the
    # Hertz-timed Jn,c of hamakerContact for a slow approach exceeds
    # m*(1 + e) n.G0; hertzDMT never departs above e
    viridis = plt.get_cmap("viridis").copy()
    viridis.set_over("red")
    mesh = ax2.pcolormesh(speeds, angles, restitution, cmap=viridis,
                          vmin=0, vmax=max(args.e, 1e-12), shading="nearest")
    fig.colorbar(mesh, ax=ax2, extend="max",
                 label="-n.G / n.G0 (bounces); red: above e")
    ax2.set(xscale="log", xlim=(speeds[0], speeds[-1]), ylim=(angles[0], angles[-1]),
            xlabel="impact speed |G0| [m/s]", ylabel="impact angle from the normal [deg]",
            title=f"effective normal restitution (e = {args.e:g}); white: agglomerates")
    fig.suptitle(f"d1 = {args.d1 * 1e6:g} um, d2 = {args.d2 * 1e6:g} um, "
                 f"rho = {args.rho:g} kg/m3, f = {args.f:g}, A = {args.A:g} J, "
                 f"E = {args.E:g} Pa, nu = {args.nu:g}, {law}")
    fig.savefig(args.output, dpi=120)
    print(f"wrote {args.output}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
