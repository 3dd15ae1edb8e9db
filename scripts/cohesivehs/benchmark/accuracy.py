"""Accuracy against a resolved reference: error against cost on the
cohesive gas, against pairCollision with pairModel hertzDMT at 70 GPa
(accuracy.csv, accuracy_runs.csv, accuracy.png)."""
import csv
import math
import os

import numpy as np

from .. import readers
from ..cases import channel as channel_cases
from ..cases import gas as gas_cases
from ..cases.gas import gas_case
from ..cases.models import (E_SOFT, hard_coeffs, hertz_dmt_block, with_contact_counter,
                            with_young)
from ..foamfile import replace_one
from ..materials import DC, D, E, NU, RHO, effective_modulus
from ..theory.contact import rescaled_hamaker
from .core import clean_fields, last_time, counts, run_case, write_csv


# The reference: pairCollision with pairModel hertzDMT at the particles' real
# modulus, resolved (collisionResolutionSteps ACC_RESOLUTION, checked at half
# and twice that); the gas of the table, 1000 particles, ACC_SEEDS initial
# gases
ACC_N = 1000
ACC_RESOLUTION = 5
ACC_SEEDS = (1, 2, 3, 4, 5, 6)
ACC_T = 0.1e-3
ACC_SOFT_E = (1e6, 1e8, 1e10)
ACC_SIZES = ("2", "3", "4+")


def bound_energy(model, young=None, cal=None):
    """The normal energy of a touching pair of the gas's spheres under a
    soft-sphere model, from its overlap delta and approach speed vn
    (arrays): kinetic, elastic, less the adhesion's work. Below zero the
    pair is bound: damping only takes energy away, so it cannot leave (the
    criterion of soft_sphere and resolvedContact). hertzDMT: the constant
    DMT pull F (A rescaled to ``young``); pairSpringSliderDashpot: its
    cohesionEnergyDensity gamma over the intersection circle,
    pi/4 (2 d delta - delta^2), whose work is gamma pi/4 (d delta^2 - delta^3/3)."""
    m_eff = 0.5 * RHO * math.pi * D ** 3 / 6
    r_eff = D / 4
    E_eff = effective_modulus(young or E_SOFT, NU)
    K = 4.0 / 3.0 * E_eff * math.sqrt(r_eff)
    if model == "pairHertzDMT":
        F = rescaled_hamaker(young) * r_eff / (6 * DC ** 2)
        return lambda delta, vn: 0.5 * m_eff * vn ** 2 + 0.4 * K * delta ** 2.5 - F * delta
    gamma = cal["gamma"]
    return lambda delta, vn: (0.5 * m_eff * vn ** 2 + 0.4 * K * delta ** 2.5
                              - gamma * math.pi / 4 * (D * delta ** 2 - delta ** 3 / 3))


def clusters(directory, model, box, energy=None):
    """Primary particles per agglomerate or single particle at the end of a
    run: the hard sphere's parcels by their volume (an agglomerate is one
    sphere of the summed volume), the soft sphere's by the connected groups
    of bound pairs: touching (centres closer than d, minimum image in the
    periodic box of sides ``box``) with ``energy`` (bound_energy) below
    zero, so that pairs in the middle of a bounce are not agglomerates."""
    c = readers.read_cloud(directory, last_time(directory))
    if model == "cohesiveHardSphere":
        return np.rint((c["d"] / D) ** 3).astype(int)
    x = c["positions"][:, :2]
    U = c["U"][:, :2]
    L = np.asarray(box, float)
    root = np.arange(len(x))

    def find(i):
        while root[i] != i:
            root[i] = root[root[i]]
            i = root[i]
        return i
    for i in range(len(x) - 1):
        dx = x[i + 1:] - x[i]
        dx -= L * np.round(dx / L)
        dist = np.sqrt(np.einsum("ij,ij->i", dx, dx))
        near = np.nonzero(dist < D)[0]
        if energy is not None and len(near):
            vn = np.einsum("ij,ij->i", U[i + 1:][near] - U[i], dx[near]) / dist[near]
            near = near[energy(D - dist[near], vn) < 0]
        for j in near + i + 1:
            root[find(i)] = find(j)
    return np.unique([find(i) for i in range(len(x))], return_counts=True)[1]


def size_distribution(sizes):
    """Share of the agglomerates (2 or more primaries) with 2, 3 and 4 or
    more primaries."""
    sizes = np.asarray(sizes)
    agg = sizes[sizes > 1]
    if not len(agg):
        return np.zeros(3)
    return np.array([np.mean(agg == 2), np.mean(agg == 3), np.mean(agg >= 4)])


def accuracy_outcome(case, model, box, energy=None):
    """Collisions, agglomerations (primaries less agglomerates and singles:
    the hard sphere's count; for the soft sphere its bound pairs less
    closed loops), agglomerated fraction, size distribution and CPU s per
    simulated s (the first step, with the start-up, left out) of a run."""
    log = case["log"]
    coll = counts(case["directory"], model)[0]
    sizes = clusters(case["directory"], model, box, energy)
    agg = int(sizes.sum() - len(sizes))
    cost = (log[-1]["exec"] - log[0]["exec"]) / (log[-1]["time"] - log[0]["time"])
    dist = size_distribution(sizes)
    row = {"collisions": coll, "agglomerations": agg,
           "fraction": agg / coll if coll else float("nan"), "cost": cost,
           "subCycles": log[-1]["subCycles"], "steps": len(log)}
    row.update(("share" + k, v) for k, v in zip(ACC_SIZES, dist))
    return row


def accuracy_candidates(quick):
    """(name, label, model, gas_case arguments) of every candidate."""
    paper = hard_coeffs()
    dmt = hard_coeffs(cohesion="hertzDMT")
    out = [("hardHamaker", "hard sphere, hamakerContact (the paper)", "cohesiveHardSphere",
            {"coeffs": paper}),
           ("hardHertzDMT", "hard sphere, hertzDMT", "cohesiveHardSphere", {"coeffs": dmt})]
    for E in ACC_SOFT_E[:2] if quick else ACC_SOFT_E:
        out.append(("pairHertzDMT_%g" % E, "pairCollision hertzDMT, E = %g Pa" % E,
                    "pairHertzDMT", {"young": E, "resolution": ACC_RESOLUTION}))
    out.append(("pairSSD", "pairCollision pairSpringSliderDashpot, E = 1e6 Pa (calibrated)",
                "pairCollision", {"resolution": 4}))
    return out


def accuracy_runs(folder, make, seeds, resolution, quick, cal, only=None, kept=()):
    """Every run of a scene's accuracy part, one after the other, as rows:
    the reference (pairHertzDMT at 70 GPa, collisionResolutionSteps
    ``resolution``) at half and twice the resolution on the first seed,
    then on every seed, then each candidate on every seed. ``make(directory,
    model, seed, kwargs)`` builds a case (gas_case or channel_accuracy_case).
    With ``only`` (candidate names) just those run, and the rows ``kept``
    (an earlier run's) stand for the rest, in their order."""
    rows = [] if only is None else [r for r in kept if r["name"] not in only]

    def run(name, label, model, seed, kwargs):
        d = os.path.join(folder, "%s_seed%d" % (name, seed))
        case = make(d, model, seed, kwargs)
        run_case(case)
        energy = None if model == "cohesiveHardSphere" else \
            bound_energy(model, kwargs.get("young"), cal)
        row = dict(name=name, label=label, model=model, seed=seed, N=case["n"],
                   T=case["steps"] * case["deltaT"], resolution=kwargs.get("resolution", ""),
                   **accuracy_outcome(case, model, case["L"], energy))
        rows.append(row)
        print({k: row[k] for k in ("name", "seed", "collisions", "agglomerations",
                                   "fraction", "cost", "subCycles")}, flush=True)
        clean_fields(d)

    if only is None:
        ref_kw = {"young": E, "resolution": resolution}
        for res in (resolution / 2, 2 * resolution):
            run("reference_res%g" % res, "reference at resolution %g" % res, "pairHertzDMT",
                seeds[0], dict(ref_kw, resolution=res))
        for seed in seeds:
            run("reference", "pairCollision hertzDMT, E = 70 GPa (reference)", "pairHertzDMT",
                seed, ref_kw)
    for name, label, model, kw in accuracy_candidates(quick):
        if only is None or name in only:
            for seed in seeds:
                run(name, label, model, seed, kw)
    order = [c[0] for c in accuracy_candidates(quick)]
    rows.sort(key=lambda r: (r["name"] in order, order.index(r["name"])
                             if r["name"] in order else 0))
    return rows


def read_runs(out, stem, only):
    """The rows of OUT/<stem>_runs.csv (numbers as numbers) that a rerun of
    the candidates ``only`` keeps; none without ``only``."""
    if only is None:
        return []
    path = os.path.join(out, stem + "_runs.csv")
    if not os.path.isfile(path):
        raise SystemExit("--candidates reruns some candidates beside an earlier run's "
                         "rows, and %s has none" % path)
    with open(path) as fh:
        rows = list(csv.DictReader(fh))
    names = {c[0] for c in accuracy_candidates(False)}
    for name in only:
        if name not in names:
            raise SystemExit("--candidates: no candidate %s (the candidates: %s)"
                             % (name, " ".join(sorted(names))))
    for r in rows:
        for k, v in r.items():
            if k in ("name", "label", "model", "resolution"):
                continue
            if v == "":
                continue
            number = float(v)
            r[k] = int(number) if number.is_integer() and k in (
                "seed", "N", "collisions", "agglomerations", "subCycles", "steps") else number
    return rows


def part_accuracy(out, quick, cal, only=None):
    """Error against cost on the cohesive gas (area fraction 0.2, u_scale
    5 cm/s, step 4e-6 s), ACC_N particles (quick: 300) over ACC_T
    (quick: 0.4 of it), against a truth: pairCollision with pairModel hertzDMT
    at E = 70 GPa resolved (collisionResolutionSteps ACC_RESOLUTION; half
    and twice that on the first seed show its convergence), over ACC_SEEDS
    initial gases (quick: 2) for its statistical error. Candidates on the
    same gases: the hard sphere with hamakerContact and with hertzDMT,
    pairCollision hertzDMT softened to 1 MPa, 100 MPa, 10 GPa with the
    Hamaker constant rescaled to keep the critical speed, and the
    calibrated pairSpringSliderDashpot at 1 MPa. Errors: collisions
    (relative), agglomerated fraction (absolute), agglomerate size
    distribution (total variation distance over 2, 3, 4+ primaries).
    accuracy_runs.csv (every run), accuracy.csv (means, errors), accuracy.png."""
    n = 300 if quick else ACC_N
    dt = 0.02 * D / 0.05
    steps = int(round((0.4 if quick else 1) * ACC_T / dt))
    seeds = ACC_SEEDS[:2] if quick else ACC_SEEDS

    def make(d, model, seed, kwargs):
        return gas_case(d, n, model, cal, steps=steps, delta_t=dt, seed=seed, base=n, **kwargs)
    rows = accuracy_runs(os.path.join(out, "cases", "accuracy"), make, seeds, ACC_RESOLUTION,
                         quick, cal, only, read_runs(out, "accuracy", only))
    summary = write_accuracy(out, "accuracy", rows)
    plot_accuracy_scenes(out, gas=summary)
    return summary


def write_accuracy(out, stem, rows):
    """<stem>_runs.csv (the rows) and <stem>.csv (their summary), printed;
    returns the summary."""
    write_csv(os.path.join(out, stem + "_runs.csv"), rows, list(rows[-1]))
    summary = accuracy_summary(rows)
    write_csv(os.path.join(out, stem + ".csv"), summary, list(summary[0]))
    print(format_accuracy(summary))
    return summary


def accuracy_summary(rows):
    """Per candidate (and the reference at each resolution): the means over
    its seeds, their standard errors, and its errors against the
    reference's means with their standard errors (the candidate's and the
    reference's combined)."""
    names = list(dict.fromkeys(r["name"] for r in rows))
    out = []
    for name in names:
        mine = [r for r in rows if r["name"] == name]
        s = {"name": name, "label": mine[0]["label"], "seeds": len(mine)}
        for q in ("collisions", "fraction", "cost"):
            v = np.array([r[q] for r in mine], float)
            s[q] = float(v.mean())
            s[q + "SE"] = float(v.std(ddof=1) / math.sqrt(len(v))) if len(v) > 1 else \
                float("nan")
        dist = np.array([[r["share" + k] for k in ACC_SIZES] for r in mine])
        for k, col, se in zip(ACC_SIZES, dist.mean(axis=0),
                              dist.std(axis=0, ddof=1) / math.sqrt(len(mine))
                              if len(mine) > 1 else [float("nan")] * 3):
            s["share" + k] = float(col)
            s["share" + k + "SE"] = float(se)
        s["agglomerations"] = float(np.mean([r["agglomerations"] for r in mine]))
        s["subCycles"] = mine[-1]["subCycles"]
        out.append(s)
    ref = next(s for s in out if s["name"] == "reference")
    for s in out:
        if s["name"].startswith("reference_res"):
            # The same gas at another resolution: against the reference's
            # run of that seed, no statistical error
            one = next(r for r in rows if r["name"] == "reference"
                       and r["seed"] == next(m["seed"] for m in rows if m["name"] == s["name"]))
            s["collisionError"] = abs(s["collisions"] / one["collisions"] - 1)
            s["fractionError"] = abs(s["fraction"] - one["fraction"])
            s["sizeError"] = 0.5 * sum(abs(s["share" + k] - one["share" + k])
                                       for k in ACC_SIZES)
            for q in ("collision", "fraction", "size"):
                s[q + "ErrorSE"] = float("nan")
            continue

        def both(a, b):
            return a if s is ref else math.sqrt(a * a + b * b)
        s["collisionError"] = abs(s["collisions"] / ref["collisions"] - 1)
        s["collisionErrorSE"] = both(s["collisionsSE"], ref["collisionsSE"]) / ref["collisions"]
        s["fractionError"] = abs(s["fraction"] - ref["fraction"])
        s["fractionErrorSE"] = both(s["fractionSE"], ref["fractionSE"])
        s["sizeError"] = 0.5 * sum(abs(s["share" + k] - ref["share" + k]) for k in ACC_SIZES)
        s["sizeErrorSE"] = 0.5 * sum(both(s["share" + k + "SE"], ref["share" + k + "SE"])
                                     for k in ACC_SIZES)
    return out


def format_accuracy(summary):
    """The summary as a markdown table (as validation/results/README.md)."""
    lines = ["| candidate | CPU s per simulated s | collisions | error | agglomerated "
             "fraction | error | sizes 2 / 3 / 4+ | error |",
             "|---|---|---|---|---|---|---|---|"]
    for s in summary:
        lines.append("| %s | %.3g | %.0f +- %.0f | %.3f +- %.3f | %.4f +- %.4f | %.4f +- %.4f"
                     " | %.2f / %.2f / %.2f | %.2f +- %.2f |" % (
                         s["label"], s["cost"], s["collisions"], s["collisionsSE"],
                         s["collisionError"], s["collisionErrorSE"], s["fraction"],
                         s["fractionSE"], s["fractionError"], s["fractionErrorSE"],
                         s["share2"], s["share3"], s["share4+"], s["sizeError"],
                         s["sizeErrorSE"]))
    return "\n".join(lines)


def _plot_accuracy(path, scenes):
    """Error against cost, a row of three panels per scene: scenes is a list
    of (summary, title, the reference's resolution)."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, rows = plt.subplots(len(scenes), 3, figsize=(15, 0.6 + 4.8 * len(scenes)),
                             squeeze=False)
    markers = dict(hardHamaker="o", hardHertzDMT="D", pairSSD="s")
    # a candidate's colour the same in every scene, whichever ran
    colours = {c[0]: "C%d" % i for i, c in enumerate(accuracy_candidates(False))}
    for axes, (summary, scene, resolution) in zip(rows, scenes):
        ref = next(s for s in summary if s["name"] == "reference")
        for ax, q, title in ((axes[0], "collision", "relative error in collisions"),
                             (axes[1], "fraction", "error in agglomerated fraction"),
                             (axes[2], "size", "error in agglomerate sizes (total variation)")):
            floor = 1e-4
            for s in summary:
                if s["name"].startswith("reference"):
                    continue
                err = max(s[q + "Error"], floor)
                ax.errorbar([s["cost"]], [err],
                            yerr=[[min(s[q + "ErrorSE"], err - floor * 0.5)],
                                  [s[q + "ErrorSE"]]],
                            fmt=markers.get(s["name"], "^"), color=colours.get(s["name"]),
                            capsize=3, label=s["label"])
            se = {"collision": ref["collisionsSE"] / ref["collisions"],
                  "fraction": ref["fractionSE"], "size": ref["sizeErrorSE"]}[q]
            if se > 0:      # (two seeds can agree exactly)
                ax.axhline(se, color="k", ls="--", lw=0.8,
                           label="reference's standard error (over its seeds)")
            ax.axvline(ref["cost"], color="k", ls=":", lw=0.8,
                       label="reference's cost")
            for s in summary:
                if s["name"].startswith("reference_res"):
                    ax.plot([s["cost"]], [max(s[q + "Error"], floor)], "kx", ms=6,
                            label="reference, one seed, at half and twice its resolution")
            ax.set_xscale("log")
            ax.set_yscale("log")
            ax.set_xlabel("cost: CPU s per simulated s")
            ax.set_ylabel(title + " (floor %g)" % floor)
            ax.grid(True, which="both", alpha=0.3)
        axes[1].set_title("%s (reference over %d seeds at resolution %g)"
                          % (scene, ref["seeds"], resolution), fontsize=9)
    handles, labels = rows[0][0].get_legend_handles_labels()
    unique = dict(zip(labels, handles))
    fig.legend(unique.values(), unique.keys(), loc="lower center", ncol=4, fontsize=7.5)
    fig.suptitle("error against cost, against pairCollision hertzDMT at 70 GPa", fontsize=10)
    fig.tight_layout(rect=(0, 0.6 / (0.6 + 4.8 * len(scenes)) + 0.04, 1, 1))
    fig.savefig(path, dpi=110)
    plt.close(fig)


def read_accuracy(path):
    """accuracy.csv or accuracy_channel.csv back as a summary (numbers as
    floats), or None when there is none."""
    if not os.path.isfile(path):
        return None
    with open(path) as fh:
        rows = list(csv.DictReader(fh))
    for r in rows:
        for k, v in r.items():
            if k not in ("name", "label"):
                r[k] = float(v) if v != "" else float("nan")
    return rows


def plot_accuracy_scenes(out, gas=None, channel=None):
    """accuracy.png with each scene whose summary is given or in out."""
    scenes = []
    gas = gas or read_accuracy(os.path.join(out, "accuracy.csv"))
    channel = channel or read_accuracy(os.path.join(out, "accuracy_channel.csv"))
    for summary, scene, resolution in (
            (gas, "the cohesive gas: %d particles, area fraction 0.2, %g ms"
             % (ACC_N, 1e3 * ACC_T), ACC_RESOLUTION),
            (channel, "the channel: H = 3 mm, Re 1000, %d cell long, area fraction %g, %g ms"
             % (ACC_CH_NX, ACC_CH_PHI, 1e3 * ACC_CH_T), ACC_CH_RESOLUTION)):
        if summary:
            scenes.append((summary, scene, resolution))
    _plot_accuracy(os.path.join(out, "accuracy.png"), scenes)


# ---- accuracy in the channel -------------------------------------------------

# The tutorial's channel (H = 3 mm, Re 1000, frozen Poiseuille flow, the
# particles at the fluid's velocity) at the gas's area fraction, ACC_CH_NX
# cells (9.4 d) long: collisions per CPU second go as the number density
# (the soft sphere's sub-cycles cost per particle, its collisions go as the
# density times the particles), so the tutorial's 0.044 would cost 4.5
# times more per collision; the short periodic length is exact for the
# flow, which does not depend on x, and the hard sphere collides and
# agglomerates in it as in 4 cells (within 1.3 standard errors)
ACC_CH_NX = 1
ACC_CH_PHI = 0.2
ACC_CH_T = 0.1e-3
ACC_CH_SEEDS = (1, 2, 3, 4)
ACC_CH_RESOLUTION = 2.5


def channel_accuracy_case(directory, model, cal=None, nx=ACC_CH_NX, phi=ACC_CH_PHI,
                          steps=10, seed=1, resolution=ACC_CH_RESOLUTION, coeffs=None,
                          young=E):
    """channel_case nx cells long with the particles for area fraction phi
    written at t = 0 (random, apart, clear of the walls, from ``seed``; with
    the Poiseuille profile's velocity), for the accuracy part's models:
    cohesiveHardSphere (``coeffs``: the paper's but for the cohesion law), pairCollision (the
    calibrated pairSpringSliderDashpot) or pairHertzDMT (at Young's modulus
    ``young``, the adhesion rescaled; its wall model as the gas's, too soft
    to matter, so that every candidate's walls are the tutorial's rebound of
    the centre). The case's "box" is (L, 1e3): periodic along x only."""
    options = []
    if coeffs is not None:
        if hard_coeffs(cohesion=coeffs["cohesion"]) != coeffs:
            raise ValueError("the channel takes only the cohesion law of the coefficients")
        options += ["-cohesion", coeffs["cohesion"]]
    dx = channel_cases.parser().parse_args([]).H / channel_cases.N_CELLS_Y
    n = int(round(phi * nx * dx * channel_cases.N_CELLS_Y * dx / (math.pi * D ** 2 / 4)))
    case = channel_cases.channel_case(
        directory, n, "cohesiveHardSphere" if model == "pairHertzDMT" else model, cal,
        resolution=resolution, steps=steps, nx=nx, options=options)
    # The spheres written at t = 0, as the gas's, not injected: after an
    # injection step the soft sphere at 1 GPa throws spheres at 40 m/s (its
    # sub-cycles, set by the fastest, then follow and the tracking of fast
    # spheres costs 25 times more); written, it does not
    props = os.path.join(directory, "constant", "kinematicCloudProperties")
    with open(props) as fh:
        text = fh.read()
    text = replace_one(r"(?ms)^(\s*)injectionModels\s*\{.*?^\1\}",
                       r"\1injectionModels\n\1{\n\1}", text, "injectionModels")
    if model == "pairHertzDMT":
        text = with_contact_counter(with_young(text, young))
        text = replace_one(r"(?m)^\s*collisionModel\s+cohesiveHardSphere;\n",
                           "    " + hertz_dmt_block(young, resolution), text,
                           "collisionModel line")
    with open(props, "w") as fh:
        fh.write(text)
    L, H = nx * dx, channel_cases.N_CELLS_Y * dx
    xy = gas_cases.place_disks(n, D, L, H, np.random.default_rng(seed), periodic=(True, False))
    Umean = channel_cases.derive(channel_cases.parser().parse_args([]))["Umean"]
    u = 6 * Umean * xy[:, 1] / H * (1 - xy[:, 1] / H)
    gas_cases.write_cloud(directory, np.column_stack([xy, np.full(n, 0.5 * dx)]),
                          np.column_stack([u, np.zeros((n, 2))]), D, RHO)
    case["L"] = (L, 1e3)
    return case


def part_accuracy_channel(out, quick, cal, only=None):
    """Error against cost in the channel (channel_accuracy_case: ACC_CH_NX
    cell long, area fraction ACC_CH_PHI, 716 particles), over ACC_CH_T
    (quick: a fifth) from ACC_CH_SEEDS initial positions (quick: 2), the
    same candidates as the gas's (accuracy_candidates) against pairCollision hertzDMT at 70 GPa,
    collisionResolutionSteps ACC_CH_RESOLUTION, checked at half and twice
    that on the first seed. accuracy_channel_runs.csv, accuracy_channel.csv,
    and accuracy.png with the gas's accuracy.csv beside it."""
    dt = channel_cases.derive(channel_cases.parser().parse_args([]))["cloudDeltaT"]
    steps = int(round((0.2 if quick else 1) * ACC_CH_T / dt))
    seeds = ACC_CH_SEEDS[:2] if quick else ACC_CH_SEEDS

    def make(d, model, seed, kwargs):
        return channel_accuracy_case(d, model, cal, steps=steps, seed=seed, **kwargs)
    rows = accuracy_runs(os.path.join(out, "cases", "accuracyChannel"), make, seeds,
                         ACC_CH_RESOLUTION, quick, cal, only,
                         read_runs(out, "accuracy_channel", only))
    summary = write_accuracy(out, "accuracy_channel", rows)
    plot_accuracy_scenes(out, channel=summary)
    return summary
