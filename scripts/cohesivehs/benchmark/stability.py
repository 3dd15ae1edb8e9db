"""Stability: where each method breaks (stability_*.csv and .png)."""
import math
import os

import numpy as np

from .. import readers
from ..cases.gas import gas_case
from ..cases.models import hard_coeffs
from ..materials import D, RHO
from ..theory import kinetic
from .core import SOLVER, last_time, counts, run_case, write_csv


def kinetic_energy(directory, time_name):
    """Total translational kinetic energy [J] and the smallest centre
    distance over d (periodic images ignored: pairs across the box's faces
    are not seen) of the cloud at a time; nan energy when any value is."""
    c = readers.read_cloud(directory, time_name)
    m = c["rho"] * math.pi * c["d"] ** 3 / 6
    ke = float(np.sum(0.5 * m * np.einsum("ij,ij->i", c["U"], c["U"])))
    x = c["positions"][:, :2]
    best = float("inf")
    for i in range(len(x) - 1):
        best = min(best, float(np.min(np.hypot(*(x[i + 1:] - x[i]).T))))
    return ke, best / D


def part_stability(out, quick, cal):
    """Each method where it breaks; CSV and PNG per study."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    n = 500
    u = 0.05
    elastic = hard_coeffs(e=1.0, f=0.0, cohesion="none")
    results = {}

    # (a) the hard sphere at large steps: displacement per step up to 20 d
    T = 0.2 * D / u * 100
    rows = []
    for disp in ([0.02, 0.2, 1, 3, 10] if quick else [0.02, 0.1, 0.5, 1, 2, 5, 10, 20]):
        dt = disp * D / u
        steps = max(5, int(round(T / dt)))
        d = os.path.join(out, "cases", "stability", "hardStep_%g" % disp)
        case = run_case(gas_case(d, n, "cohesiveHardSphere", coeffs=elastic, steps=steps,
                                 delta_t=dt, base=n, u_scale=u))
        c = readers.read_collisions(d)
        ke0, _ = kinetic_energy(d, "0")
        ke, gap = kinetic_energy(d, last_time(d))
        log = open(os.path.join(d, "log." + SOLVER)).read()
        rows.append({"displacementPerStep": disp, "deltaT": dt, "steps": steps,
                     "collisions": int(c["collisions"][-1]),
                     "ratePerParticle": 2 * c["collisions"][-1] / n / (steps * dt),
                     "energyRatio": ke / ke0, "minDistanceOverD": gap,
                     "rangeGrowths": log.count("neighbour range"),
                     "warnings": log.count("Warning")})
        print(rows[-1], flush=True)
    phi = 0.2
    rate = kinetic.enskog_collision_frequency(4 * phi / (math.pi * D ** 2), D,
                                         RHO * math.pi * D ** 3 / 6 * u ** 2,
                                         RHO * math.pi * D ** 3 / 6, phi)
    write_csv(os.path.join(out, "stability_hardStep.csv"), rows, list(rows[0]))
    results["hardStep"] = (rows, rate)

    # (b) the soft sphere below its resolution: elastic (alpha 0), frictionless
    # (translational energy is then all there is), no cohesion
    rows = []
    for res in ([0.1, 0.3, 1, 3, 12] if quick else [0.1, 0.2, 0.3, 0.5, 1, 2, 4, 12]):
        d = os.path.join(out, "cases", "stability", "softRes_%g" % res)
        steps = 100
        case = gas_case(d, n, "pairCollision", cal, resolution=res, steps=steps, base=n,
                        u_scale=u, soft={"alpha": 0.0, "gamma": 0.0, "mu": 0.0})
        try:
            run_case(case)
            ke0, _ = kinetic_energy(d, "0")
            ke, gap = kinetic_energy(d, last_time(d))
            nan = any(s["nan"] for s in case["log"])
            status = "ran"
        except (RuntimeError, readers.FoamFileError) as err:
            ke0, ke, gap, nan, status = 1.0, float("nan"), float("nan"), True, \
                "failed: %s" % str(err).splitlines()[0]
        onsets = counts(d, "pairCollision")[0] if os.path.isdir(
            os.path.join(d, "postProcessing")) else 0
        log = case.get("log", [{}])
        rows.append({"resolution": res, "subCyclesFirst": log[0].get("subCycles"),
                     "subCyclesLast": log[-1].get("subCycles"),
                     "onsets": onsets, "energyRatio": ke / ke0, "minDistanceOverD": gap,
                     "nan": nan, "status": status})
        print(rows[-1], flush=True)
    write_csv(os.path.join(out, "stability_softResolution.csv"), rows, list(rows[0]))
    results["softRes"] = rows

    # (c) a dense inelastic hard-sphere gas: e = 0.3 at area fraction 0.35
    rows = []
    for e in (0.3, 0.1):
        d = os.path.join(out, "cases", "stability", "collapse_%g" % e)
        steps = 150 if quick else 400
        case = run_case(gas_case(d, n, "cohesiveHardSphere", phi=0.35,
                                 coeffs=hard_coeffs(e=e, f=0.0, cohesion="none"),
                                 steps=steps, delta_t=0.2 * D / u, base=n, u_scale=u))
        c = readers.read_collisions(d)
        log = open(os.path.join(d, "log." + SOLVER)).read()
        per_step = np.diff(np.concatenate([[0], c["collisions"]]))
        cpu = np.diff(np.concatenate([[0], [s["exec"] for s in case["log"]]]))
        for k in range(len(per_step)):
            rows.append({"e": e, "step": k + 1, "collisions": int(per_step[k]),
                         "cpuSeconds": cpu[k] if k < len(cpu) else float("nan")})
        results.setdefault("collapse", {})[e] = {
            "perStep": per_step, "cpu": cpu,
            "capWarnings": log.count("collisions in one step"),
            "overlapping": log.count("collided while overlapping")}
        print("collapse e=%g: max %d collisions in a step, %d cap warnings" % (
            e, per_step.max(), results["collapse"][e]["capWarnings"]), flush=True)
    write_csv(os.path.join(out, "stability_collapse.csv"), rows, list(rows[0]))

    # (d) the paper reading of Eq. 21: repeats, paper against none, f = 0.15 and 0
    rows = []
    for f in (0.15, 0.0):
        for crit in ("paper", "none"):
            d = os.path.join(out, "cases", "stability", "eq21_%s_%g" % (crit, f))
            case = run_case(gas_case(d, n, "cohesiveHardSphere", steps=100 if quick else 200,
                                     coeffs=hard_coeffs(f=f, tangentialCriterion=crit),
                                     base=n, u_scale=u))
            c = readers.read_collisions(d)
            rows.append({"f": f, "tangentialCriterion": crit,
                         "collisions": int(c["collisions"][-1]),
                         "agglomerations": int(c["agglomerations"][-1]),
                         "repeats": int(c["repeats"][-1]),
                         "cpuSeconds": case["log"][-1]["exec"]})
            print(rows[-1], flush=True)
    write_csv(os.path.join(out, "stability_eq21.csv"), rows, list(rows[0]))
    results["eq21"] = rows

    _plot_stability(os.path.join(out, "stability.png"), results, plt)
    return results


def _plot_stability(path, results, plt):
    fig, ax = plt.subplots(2, 2, figsize=(11, 8))
    rows, rate = results["hardStep"]
    a = ax[0, 0]
    a.semilogx([r["displacementPerStep"] for r in rows],
               [r["ratePerParticle"] / rate for r in rows], "o-", label="collision rate / Enskog")
    a.semilogx([r["displacementPerStep"] for r in rows], [r["energyRatio"] for r in rows],
               "s--", label="kinetic energy end/start")
    a.axhline(1, color="k", lw=0.5)
    a.set_xlabel("displacement per step at u_scale [diameters]")
    a.set_title("hard sphere, elastic gas: large steps", fontsize=9)
    a.legend(fontsize=8)
    rows = results["softRes"]
    a = ax[0, 1]
    res = [r["resolution"] for r in rows]
    a.loglog(res, [r["energyRatio"] if math.isfinite(r["energyRatio"]) else np.nan
                   for r in rows], "o-", label="kinetic energy end/start")
    a.loglog(res, [max(1 - r["minDistanceOverD"], 1e-6) if math.isfinite(r["minDistanceOverD"])
                   else np.nan for r in rows], "s--", label="largest overlap / d (at the end)")
    a.set_xlabel("collisionResolutionSteps")
    a.set_title("soft sphere, elastic frictionless gas: below resolution", fontsize=9)
    a.legend(fontsize=8)
    a = ax[1, 0]
    cpu_axis = a.twinx()
    for e, c in results["collapse"].items():
        line, = a.semilogy(np.arange(1, len(c["perStep"]) + 1), np.maximum(c["perStep"], 0.5),
                           label="e = %g: collisions per step (%d cap warnings)"
                           % (e, c["capWarnings"]))
        cpu_axis.plot(np.arange(1, len(c["cpu"]) + 1), np.cumsum(c["cpu"]), ":",
                      color=line.get_color(), label="e = %g: CPU s, cumulative" % e)
    cpu_axis.set_ylabel("CPU s, cumulative (dotted)")
    cpu_axis.legend(fontsize=7, loc="lower right")
    a.set_xlabel("step")
    a.set_title("hard sphere, dense inelastic gas (area fraction 0.35)", fontsize=9)
    a.legend(fontsize=7)
    a = ax[1, 1]
    rows = results["eq21"]
    labels = ["f=%g\n%s" % (r["f"], r["tangentialCriterion"]) for r in rows]
    x = np.arange(len(rows))
    for k, (q, w) in enumerate((("collisions", -0.27), ("agglomerations", 0), ("repeats", 0.27))):
        a.bar(x + w, [r[q] for r in rows], 0.27, label=q)
    a.set_xticks(x)
    a.set_xticklabels(labels, fontsize=8)
    a.set_title("hard sphere, cohesive gas: Eq. 21 paper vs none", fontsize=9)
    a.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
