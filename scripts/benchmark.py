#!/usr/bin/env python3
"""Speed, accuracy and stability of the cohesive hard-sphere model against
collisionModel none and OpenFOAM's soft-sphere pairCollision, side by side.

Parts (--part, default all):

- calibrate: the soft sphere's damping alpha (restitution e = 0.9) and the
  cohesionEnergyDensity that gives it the hard-sphere law's critical
  sticking speed at the softened Young's modulus, checked with two-particle
  pairCollision runs just below and above that speed;
- table: the same particle problem with none, cohesiveHardSphere and
  pairCollision at several collisionResolutionSteps, on the channel and on
  the periodic hard-disk gas, at 2 000, 20 000 and 200 000 particles at
  constant number density; time per step from the solver's log
  (ExecutionTime, its CPU time, differences over the timed steps: mesh
  reading, injection and the first steps left out) and its ratio to none,
  collisions, agglomerations, peak memory: benchmark.csv;
- accuracy: error in collisions, agglomerated fraction and agglomerate sizes
  against cost (CPU seconds per simulated second) of the hard sphere
  (hamakerContact, hertzDMT) and the softened soft spheres, against
  pairCollision with pairModel hertzDMT at the particles' 70 GPa, resolved,
  over several initial gases: accuracy.csv, accuracy_runs.csv, accuracy.png;
- accuracy-channel (not in all): the same in the tutorial's channel, short
  and at the gas's area fraction: accuracy_channel.csv,
  accuracy_channel_runs.csv, accuracy.png's second row;
- stability: where each method breaks (stability_*.csv and .png).

    source scripts/env.sh
    python3 scripts/benchmark.py                       # all parts, about 25 minutes
    python3 scripts/benchmark.py --quick               # all parts, about 2 minutes
    python3 scripts/benchmark.py --part table --out /tmp/bench

Every run is an ordinary OpenFOAM case under <out>/cases/, one after the
other on this machine (icoUncoupledKinematicParcelFoam, serial).
"""
import argparse
import csv
import json
import math
import os
import re
import shutil
import subprocess
import sys
import threading
import time

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
TOP = os.path.dirname(HERE)
CHANNEL = os.path.join(TOP, "tutorials", "channelAgglomeration")
sys.path[:0] = [HERE, os.path.join(TOP, "validation"), CHANNEL]

import caseSetup                                    # noqa: E402
import cohesive_collide as cc                       # noqa: E402
import foam_lagrangian as fl                        # noqa: E402
import hard_disk_gas as hdg                         # noqa: E402
import kinetic_theory as kt                         # noqa: E402
import plotCollisions                               # noqa: E402
import soft_sphere                                  # noqa: E402

SOLVER = "icoUncoupledKinematicParcelFoam"

# The channel's particles (caseSetup.py's defaults), in the gas too
D = 10e-6
RHO = 2200.0
NU_P = 0.16
E_HARD = 7e10
E_SOFT = 1e6            # the soft sphere's softened Young's modulus [Pa]
RESTITUTION = 0.9
FRICTION = 0.15

MODELS = ("none", "cohesiveHardSphere", "pairCollision")

COLUMNS = ("scene", "model", "resolution", "N", "steps", "timedSteps", "subCycles",
           "sPerStep", "ratioToNone", "usPerParticleStep", "collisions", "collisionsPerStep",
           "agglomerations", "peakMB", "note")


# ---- the soft sphere's calibration -----------------------------------------

def calibrate(cache=None):
    """alpha and cohesionEnergyDensity of the soft sphere at E_SOFT, from
    soft_sphere's integrated head-on law (cached in ``cache``, a JSON file)."""
    key = {"E": E_SOFT, "nu": NU_P, "d": D, "rho": RHO, "e": RESTITUTION}
    if cache and os.path.isfile(cache):
        with open(cache) as fh:
            cal = json.load(fh)
        if cal.get("key") == key:
            return cal
    v_hard = cc.critical_speed(D, D, RHO, RHO, cc.PAPER_COEFFS)
    alpha = soft_sphere.alpha_for_restitution(RESTITUTION, E_SOFT, NU_P, D, RHO)
    gamma, v_soft = soft_sphere.cohesion_for_speed(v_hard, E_SOFT, NU_P, D, RHO, alpha)
    cal = {"key": key, "alpha": alpha, "gamma": gamma, "vHard": v_hard, "vSoft": v_soft}
    if cache:
        os.makedirs(os.path.dirname(os.path.abspath(cache)), exist_ok=True)
        with open(cache, "w") as fh:
            json.dump(cal, fh, indent=1)
    return cal


def hard_coeffs(**changes):
    """The channel's cohesiveHardSphereCoeffs (the paper's), with changes."""
    coeffs = json.loads(json.dumps(cc.PAPER_COEFFS))
    for k, v in changes.items():
        coeffs[k] = v
    return coeffs


def soft_block(cal, resolution, alpha=None, gamma=None, mu=FRICTION):
    """The pairCollision block of a case: calibrated unless told otherwise."""
    return soft_sphere.pair_collision_dict(
        D, cal["alpha"] if alpha is None else alpha,
        cal["gamma"] if gamma is None else gamma, mu, resolution, E_SOFT, NU_P)


def _sub(pattern, repl, text, what):
    text, count = re.subn(pattern, repl, text)
    if count != 1:
        raise RuntimeError("expected one %s, found %d" % (what, count))
    return text


def with_contact_counter(text):
    """kinematicCloudProperties text with the contactCounter cloud function."""
    return _sub(r"(?m)^cloudFunctions\s*\{\s*\}",
                "cloudFunctions\n{\n    contacts\n    {\n        type    contactCounter;\n"
                "    }\n}", text, "empty cloudFunctions")


def with_young(text, E):
    """kinematicCloudProperties text with constantProperties' youngsModulus E."""
    return _sub(r"(?m)^(\s*youngsModulus\s+)[^;\n]*;", lambda m: m.group(1) + repr(E) + ";",
                text, "youngsModulus")


# ---- cases -----------------------------------------------------------------

def _tiles(count):
    """Near-square factors (tx, ty), tx >= ty, of a tile count."""
    ty = max(k for k in range(1, int(math.isqrt(count)) + 1) if count % k == 0)
    return count // ty, ty


def gas_case(directory, n, model, cal=None, resolution=12, steps=50, delta_t=None,
             phi=0.2, u_scale=0.05, seed=1, base=2000, coeffs=None, soft=None,
             young=E_HARD):
    """The periodic hard-disk gas (validation/hard_disk_gas.py) of n particles,
    the channel's spheres, at area fraction phi. Above ``base`` particles the
    box is a tx x ty tiling of the base box's random positions (apart
    across the tiles' faces, as the base box is periodic) with velocities
    drawn anew for all, so that the number density and the statistics are
    those of the base gas. ``model``: none, cohesiveHardSphere (``coeffs``,
    default the channel's with cohesion), pairCollision (calibrated,
    ``resolution``; ``soft`` a dict of alpha/gamma to override) or
    pairHertzDMT (pairCollision with pairModel hertzDMT at Young's modulus
    ``young``, the adhesion rescaled to keep its critical speed)."""
    base = min(base, n)
    if n % base:
        raise ValueError("n = %d is not a multiple of %d" % (n, base))
    delta_t = delta_t or 0.02 * D / u_scale
    gas = hdg.make_case(directory, n=base, diameter=D, density=RHO, phi=phi,
                        u_scale=u_scale, seed=seed, delta_t=delta_t,
                        end_time=steps * delta_t, write_interval=steps, overwrite=True)
    tx, ty = _tiles(n // base)
    if n > base:
        L, cells = gas["L"], gas["cells"]
        shift = np.array([[i * L, j * L, 0.0] for j in range(ty) for i in range(tx)])
        positions = (gas["positions"][None, :, :] + shift[:, None, :]).reshape(-1, 3)
        rng = np.random.default_rng(seed + 1)
        uv = hdg.maxwell_velocities(n, u_scale, rng)
        hdg._set_entries(os.path.join(directory, "system", "blockMeshDict"), {
            "Lx": repr(tx * L), "Ly": repr(ty * L), "mLx": repr(-tx * L),
            "mLy": repr(-ty * L), "nx": str(tx * cells), "ny": str(ty * cells)})
        hdg.write_cloud(directory, positions, np.column_stack([uv, np.zeros(n)]), D, RHO)
    props = os.path.join(directory, "constant", "kinematicCloudProperties")
    with open(props) as fh:
        text = fh.read()
    if model == "cohesiveHardSphere":
        text = hdg.use_cohesive_hard_sphere(directory, text, coeffs or hard_coeffs())
    elif model == "pairCollision":
        text = with_contact_counter(with_young(text, E_SOFT))
        text = hdg.use_collision_model(directory, text, soft_block(cal, resolution, **(soft or {})))
    elif model == "pairHertzDMT":
        text = with_contact_counter(with_young(text, young))
        text = hdg.use_collision_model(directory, text, hertz_dmt_block(young, resolution))
    elif model != "none":
        raise ValueError("unknown model %s" % model)
    with open(props, "w") as fh:
        fh.write(text)
    return {"directory": directory, "n": n, "deltaT": delta_t, "steps": steps,
            "L": (tx * gas["L"], ty * gas["L"])}


def channel_case(directory, n, model, cal=None, resolution=12, steps=20, delta_t=None,
                 coeffs=None, ranks=1, velocity="fluid", height=None, nx=None, options=()):
    """The paper's channel (tutorials/channelAgglomeration) with n particles at
    the tutorial's number density (20000 in 128 x 32 cells): a channel of
    round(128 n/20000) cells along x (density within 2% of the tutorial's),
    the analytic Poiseuille profile at the cell centres as the frozen flow
    (write_poiseuille), particles started with the fluid's velocity (so the
    soft sphere's sub-cycle count, set by the fastest particle, is steady
    from the first step). ``height``: the channel's H [m] (caseSetup's
    default if None); ``nx``: the cells along x, for another density;
    ``options``: more of caseSetup's options. Runs blockMesh."""
    nx = nx or max(4, int(round(caseSetup.N_CELLS_X * n / 20000)))
    common = ["-particles", str(n), "-velocity", velocity] + list(options)
    if height:
        common += ["-H", repr(height)]
    v0 = caseSetup.derive(caseSetup.parser().parse_args(common))
    dt = delta_t or v0["cloudDeltaT"]
    args = caseSetup.parser().parse_args(
        common + ["-deltaT", repr(dt), "-endTime", repr(steps * dt),
                  "-writeInterval", repr(steps * dt)])
    v = caseSetup.derive(args)
    v["nCellsX"] = nx
    v["L"] = nx * v["dz"]
    v["minusL"] = -v["L"]
    v["areaFraction"] = n * math.pi * D ** 2 / 4 / (v["L"] * v["H"])
    v["nProcs"] = ranks
    if model == "pairCollision":
        v["youngsModulus"] = E_SOFT
    if os.path.exists(directory):
        shutil.rmtree(directory)
    src = os.path.join(CHANNEL, "particles")
    for part in ("constant", "system"):
        shutil.copytree(os.path.join(src, part), os.path.join(directory, part),
                        ignore=shutil.ignore_patterns("polyMesh"))
    shutil.copy(os.path.join(CHANNEL, "flow", "system", "blockMeshDict"),
                os.path.join(directory, "system"))
    with open(os.path.join(directory, "system", "caseParameters"), "w") as fh:
        fh.write(caseSetup.parameters_text(v, "benchmark.py: %d particles, %d cells along x"
                                           % (n, nx), particles=True))
    props = os.path.join(directory, "constant", "kinematicCloudProperties")
    with open(props) as fh:
        text = fh.read()
    if model == "none":
        text = _sub(r"(?m)^(\s*)collisionModel\s+cohesiveHardSphere;", r"\1collisionModel none;",
                    text, "collisionModel line")
    elif model == "pairCollision":
        text = with_contact_counter(text)
        text = _sub(r"(?m)^\s*collisionModel\s+cohesiveHardSphere;\n",
                    "    " + soft_block(cal, resolution), text, "collisionModel line")
    elif coeffs is not None:
        raise ValueError("the channel takes its coefficients from caseSetup")
    with open(props, "w") as fh:
        fh.write(text)
    _run_app("blockMesh", directory)
    write_poiseuille(directory, nx, v["nCellsY"], v["dz"], v["Umean"])
    return {"directory": directory, "n": n, "deltaT": dt, "steps": steps, "nx": nx,
            "areaFraction": v["areaFraction"]}


def poiseuille_cells(nx, ny, dy, Umean):
    """u(y) = 6 U_mean (y/H)(1 - y/H) at the centres of blockMesh's nx x ny
    cells (x fastest), as an (nx ny,) array."""
    y = (np.arange(ny) + 0.5) / ny
    return np.tile(6 * Umean * y * (1 - y), (nx, 1)).T.reshape(-1)


def write_poiseuille(directory, nx, ny, dy, Umean):
    """0/U of the channel: the analytic profile, boundaries as ../flow's."""
    u = poiseuille_cells(nx, ny, dy, Umean)
    os.makedirs(os.path.join(directory, "0"), exist_ok=True)
    with open(os.path.join(directory, "0", "U"), "w") as fh:
        fh.write(caseSetup.HEADER % ("volVectorField", "0", "U"))
        fh.write("dimensions      [0 1 -1 0 0 0 0];\n\ninternalField   nonuniform "
                 "List<vector>\n%d\n(\n" % len(u))
        fh.write("".join("(%r 0 0)\n" % float(x) for x in u))
        fh.write(")\n;\n\nboundaryField\n{\n    walls { type noSlip; }\n"
                 "    left { type cyclic; }\n    right { type cyclic; }\n"
                 "    frontAndBack { type empty; }\n}\n" + caseSetup.FOOTER)


def pair_case(directory, speed, cal, gamma=None, resolution=12, young=None):
    """Two of the channel's spheres head-on under pairCollision with the
    contactCounter: a gas box of 2 (area fraction 0.001, about 40 d wide),
    centres 2 d apart along x, approaching at ``speed`` (each at half),
    in contact after about d/speed; 4 d/speed long, so they cannot meet
    again across the periodic box. pairSpringSliderDashpot, or with
    ``young`` pairModel hertzDMT at that modulus (adhesion rescaled)."""
    t_end = 4 * D / speed
    case = gas_case(directory, 2, "pairCollision" if young is None else "pairHertzDMT", cal,
                    resolution=resolution, steps=100, delta_t=t_end / 100, phi=0.001,
                    u_scale=speed, soft=None if gamma is None else {"gamma": gamma},
                    young=young)
    L = case["L"][0]
    x = np.array([[L / 2 - D, L / 2, 0.0], [L / 2 + D, L / 2, 0.0]])
    lz = L / max(3, int(L // (2.5 * D)))
    x[:, 2] = 0.5 * lz
    U = np.array([[speed / 2, 0, 0], [-speed / 2, 0, 0]])
    hdg.write_cloud(directory, x, U, D, RHO)
    return case


# ---- running and reading ---------------------------------------------------

def _check_exit(app, returncode, directory, log):
    """Raise with the log's tail when an application failed."""
    if returncode != 0:
        with open(log) as fh:
            tail = "".join(fh.readlines()[-20:])
        raise RuntimeError("%s failed (exit %d) in %s:\n%s"
                           % (app, returncode, directory, tail))


def _run_app(app, directory, timeout=3600):
    """Run an OpenFOAM application in ``directory`` (log.<app>); returns its
    peak resident memory [MB] (os.wait4's own rusage of the child)."""
    log = os.path.join(directory, "log." + app)
    with open(log, "w") as fh:
        proc = subprocess.Popen([app, "-case", directory], stdout=fh,
                                stderr=subprocess.STDOUT)
        timer = threading.Timer(timeout, proc.kill)
        timer.start()
        _, status, usage = os.wait4(proc.pid, 0)
        timer.cancel()
        proc.returncode = os.waitstatus_to_exitcode(status)
    _check_exit(app, proc.returncode, directory, log)
    return usage.ru_maxrss / 1024.0


def run_case(case):
    """blockMesh (unless there is a mesh) and the solver; adds peakMB."""
    d = case["directory"]
    if not os.path.isdir(os.path.join(d, "constant", "polyMesh")):
        _run_app("blockMesh", d)
    case["peakMB"] = _run_app(SOLVER, d)
    case["log"] = parse_log(os.path.join(d, "log." + SOLVER))
    return case


_TIME = re.compile(r"^Time = (\S+)")
_EXEC = re.compile(r"^ExecutionTime = (\S+) s")
_SUB = re.compile(r"^\s+(\d+) move-collide subCycles")


def parse_log(path):
    """Per time step of a solver log: time, ExecutionTime [s] at its end, and
    move-collide sub-cycles (1 when not printed)."""
    steps = []
    current = None
    with open(path) as fh:
        for line in fh:
            m = _TIME.match(line)
            if m:
                current = {"time": float(m.group(1)), "subCycles": 1, "nan": False}
                continue
            if current is None:
                continue
            m = _SUB.match(line)
            if m:
                current["subCycles"] = int(m.group(1))
            if "nan" in line.lower().split():
                current["nan"] = True
            m = _EXEC.match(line)
            if m:
                current["exec"] = float(m.group(1))
                steps.append(current)
                current = None
    return steps


def step_cost(steps, skip):
    """Mean ExecutionTime per step over the steps after the first ``skip``."""
    if len(steps) <= skip:
        raise ValueError("%d steps logged, %d to skip" % (len(steps), skip))
    t = [s["exec"] for s in steps]
    return (t[-1] - t[skip - 1]) / (len(t) - skip) if skip else t[-1] / len(t)


def read_contacts(case, cloud="kinematicCloud"):
    """contactCounter's counts, a dict of arrays (Time, onsets, ends, open)."""
    base = os.path.join(case, "postProcessing", cloud, "contactCounter")
    folders = sorted(os.listdir(base), key=float)
    data = np.atleast_2d(np.loadtxt(os.path.join(base, folders[-1], "contacts.dat")))
    return dict(zip(("Time", "onsets", "ends", "open"), data.T))


def counts(directory, model):
    """(collisions, agglomerations) at the end of a run: the hard sphere's
    counters; the soft sphere's contact onsets and the contacts still open."""
    if model == "cohesiveHardSphere":
        c = plotCollisions.read_collisions(directory)
        return int(c["collisions"][-1]), int(c["agglomerations"][-1])
    if model in ("pairCollision", "pairHertzDMT"):
        c = read_contacts(directory)
        return int(c["onsets"][-1]), int(c["open"][-1])
    return 0, 0


# ---- the table ---------------------------------------------------------------

def format_table(rows):
    """The rows (dicts with COLUMNS) as an aligned text table."""
    def cell(row, col):
        v = row.get(col, "")
        if isinstance(v, float):
            return "%.4g" % v if math.isfinite(v) else "-"
        return str(v)
    cols = [c for c in COLUMNS]
    width = {c: max(len(c), *(len(cell(r, c)) for r in rows)) if rows else len(c) for c in cols}
    lines = ["  ".join(c.ljust(width[c]) for c in cols)]
    lines += ["  ".join(cell(r, c).ljust(width[c]) for c in cols) for r in rows]
    return "\n".join(lines)


def write_csv(path, rows, columns=COLUMNS):
    """Rows (dicts) as CSV with the given columns; missing values empty."""
    os.makedirs(os.path.dirname(os.path.abspath(path)), exist_ok=True)
    with open(path, "w", newline="") as fh:
        w = csv.DictWriter(fh, fieldnames=list(columns), extrasaction="ignore")
        w.writeheader()
        for r in rows:
            w.writerow({c: ("" if isinstance(r.get(c), float) and not math.isfinite(r[c])
                            else r.get(c, "")) for c in columns})


def table_row(scene, model, resolution, case, skip, note=""):
    """A table row from a finished run."""
    cost = step_cost(case["log"], skip)
    coll, agg = counts(case["directory"], model)
    return {"scene": scene, "model": model,
            "resolution": resolution if model == "pairCollision" else "",
            "N": case["n"], "steps": len(case["log"]), "timedSteps": len(case["log"]) - skip,
            "subCycles": case["log"][-1]["subCycles"], "sPerStep": cost,
            "ratioToNone": float("nan"), "usPerParticleStep": 1e6 * cost / case["n"],
            "collisions": coll, "collisionsPerStep": coll / len(case["log"]),
            "agglomerations": agg, "peakMB": case["peakMB"],
            "note": note}


def table_steps(model, n, quick):
    """Timed steps of a table run: about 1-2 CPU seconds or more of timed
    steps (ExecutionTime ticks by 0.01 s), fewer for the soft sphere."""
    if model == "pairCollision":
        return max(2, int((2e4 if quick else 2e5) / n))
    return max(10 if quick else 20, int((2e5 if quick else 8e5) / n))


def part_table(out, quick, sizes, resolutions, soft_budget, cal):
    """The benchmark table: each scene and size, none then the hard sphere
    then the soft sphere at each resolution, one after the other."""
    skip = {"none": 3, "cohesiveHardSphere": 3, "pairCollision": 2}
    makers = {"channel": channel_case, "gas": gas_case}
    rows = []
    for scene in ("channel", "gas"):
        soft_seen = {}      # soft sphere: resolution -> (N, s per step) measured
        for n in sizes:
            none_cost = None
            for model in MODELS:
                steps = skip[model] + table_steps(model, n, quick)
                for res in (resolutions if model == "pairCollision" else [None]):
                    tag = "%s_%s%s_%d" % (scene, model, "" if res is None else "_%g" % res, n)
                    directory = os.path.join(out, "cases", "table", tag)
                    make = makers[scene]
                    note = ""
                    if model == "pairCollision":
                        note = "%d steps timed at the steady sub-cycle count; " \
                               "per-step cost extrapolates to longer runs" \
                               % (steps - skip[model])
                        if res in soft_seen:
                            # pairCollision's cost per particle and sub-cycle
                            # grows with N: about 2x per tenfold N
                            # (peer-pairCollision.md), hence the power 1.3
                            n0, cost0 = soft_seen[res]
                            est = cost0 * (n / n0) ** 1.3 * steps
                            if est > soft_budget:
                                row = {"scene": scene, "model": model, "resolution": res,
                                       "N": n, "steps": steps, "note": "skipped: estimated "
                                       "%.0f s for %d steps from N = %d (over --soft-budget "
                                       "%.0f s)" % (est, steps, n0, soft_budget)}
                                rows.append(row)
                                print(format_table([row]).splitlines()[1], flush=True)
                                continue
                    case = make(directory, n, model, cal, resolution=res or 12,
                                steps=steps)
                    run_case(case)
                    row = table_row(scene, model, res, case, skip[model], note)
                    if model == "none":
                        none_cost = row["sPerStep"]
                    if none_cost:
                        row["ratioToNone"] = row["sPerStep"] / none_cost
                    if model == "pairCollision":
                        soft_seen[res] = (n, row["sPerStep"])
                    rows.append(row)
                    print(format_table([row]).splitlines()[1], flush=True)
                    _clean_fields(directory)
    write_csv(os.path.join(out, "benchmark.csv"), rows)
    return rows


# ---- parallel scaling --------------------------------------------------------

SCALING_SIZES = (20000, 200000)
SCALING_PHASES = ("gather", "refer", "events", "scatter", "apply", "counters")
SCALING_COLUMNS = (("N", "ranks", "split", "steps", "timedSteps", "wallPerStep", "speedUp")
                   + tuple("ms_" + ph for ph in SCALING_PHASES)
                   + ("collisions", "agglomerations", "sameAsSerial"))
_PHASES = re.compile(r"^\s*cohesiveHardSphere: ms((?: [a-z]+ \S+)+)\s*$")


def run_timed(command, directory, log):
    """Run ``command`` in ``directory`` writing its output to ``log``, and
    return the wall-clock instant [s] at which each 'Time = ' line came."""
    stamps = []
    with open(log, "w") as fh:
        proc = subprocess.Popen(command + ["-case", directory], stdout=subprocess.PIPE,
                                stderr=subprocess.STDOUT, text=True)
        for line in proc.stdout:
            if _TIME.match(line):
                stamps.append(time.monotonic())
            fh.write(line)
        proc.wait()
    _check_exit(command[0], proc.returncode, directory, log)
    return stamps


def phase_times(log, skip):
    """Mean milliseconds per step of each phase the debug switch prints
    (the master's, in a decomposed run), the first ``skip`` steps left out."""
    steps = []
    with open(log) as fh:
        for line in fh:
            m = _PHASES.match(line)
            if m:
                words = m.group(1).split()
                steps.append(dict(zip(words[::2], map(float, words[1::2]))))
    steps = steps[skip:]
    return {ph: sum(st.get(ph, 0.0) for st in steps) / max(1, len(steps))
            for ph in SCALING_PHASES}


def part_scaling(out, quick):
    """Wall time per step of the channel with cohesiveHardSphere on 1 and 2
    processors (decomposePar in two slabs along the channel, mpirun), at
    20000 and 200000 particles; speed-up against the serial run, whose
    counters the decomposed one must repeat, and each phase's time from the
    debug switch (the exchanges are 'refer' and 'scatter'). At 20000 also
    on 4 processors (2 2 1), oversubscribed on this 2-core machine: a
    correctness row, its time is not a measurement. The particles start at
    rest: v1912's injection moves a parcel injected with a velocity within
    the injection, stopping it at a processor patch, so that decomposed and
    serial runs would start apart."""
    rows = []
    for n in SCALING_SIZES[:1] if quick else SCALING_SIZES:
        skip = 5
        steps = skip + max(100, int((6e6 if not quick else 1e6) / n))
        serial = None
        splits = [(1, None), (2, (2, 1, 1))]
        if n == SCALING_SIZES[0]:
            splits.append((4, (2, 2, 1)))
        for ranks, split in splits:
            directory = os.path.join(out, "cases", "scaling", "channel_%d_np%d" % (n, ranks))
            channel_case(directory, n, "cohesiveHardSphere", steps=steps, ranks=ranks,
                         velocity="zero")
            with open(os.path.join(directory, "system", "controlDict"), "a") as fh:
                fh.write("\nDebugSwitches { cohesiveHardSphere 1; }\n")
            if split:
                dictionary = os.path.join(directory, "system", "decomposeParDict")
                with open(dictionary) as fh:
                    text = fh.read()
                text = _sub(r"n\s+\(\$nProcs 1 1\);", "n (%d %d %d);" % split, text,
                            "decomposeParDict n")
                with open(dictionary, "w") as fh:
                    fh.write(text)
            log = os.path.join(directory, "log." + SOLVER)
            if ranks == 1:
                stamps = run_timed([SOLVER], directory, log)
            else:
                _run_app("decomposePar", directory)
                stamps = run_timed(["mpirun", "--oversubscribe", "-np", str(ranks), SOLVER,
                                    "-parallel"], directory, log)
            wall = (stamps[-1] - stamps[skip]) / (len(stamps) - 1 - skip)
            coll, agg = counts(directory, "cohesiveHardSphere")
            row = {"N": n, "ranks": ranks,
                   "split": "" if split is None else "(%d %d %d)" % split,
                   "steps": len(stamps), "timedSteps": len(stamps) - 1 - skip,
                   "wallPerStep": wall,
                   "speedUp": 1.0 if serial is None else serial["wallPerStep"] / wall,
                   "collisions": coll, "agglomerations": agg,
                   "sameAsSerial": "" if serial is None else
                   str(coll == serial["collisions"] and agg == serial["agglomerations"])}
            row.update(("ms_" + ph, t) for ph, t in phase_times(log, skip).items())
            serial = serial or row
            rows.append(row)
            print("scaling: N %6d  ranks %d  %.4f s per step  speed-up %.2f  collisions %d"
                  "  agglomerations %d  phases [ms] %s" % (
                      n, ranks, wall, row["speedUp"], coll, agg,
                      " ".join("%s %.1f" % (ph, row["ms_" + ph]) for ph in SCALING_PHASES)),
                  flush=True)
            shutil.rmtree(directory)
    write_csv(os.path.join(out, "scaling.csv"), rows, columns=SCALING_COLUMNS)
    return rows



# ---- the model's own cost, side by side with none --------------------------

SPEED_HEIGHT = 0.01     # the channel of issue 15: 1 cm, about 9 d a step
SPEED_COLUMNS = (("scene", "N", "stepFactor", "deltaT", "steps", "runs", "sNone", "sHard",
                  "ratio", "noneSpread", "hardSpread", "peakMBNone", "peakMBHard",
                  "memRatio") + tuple("ms_" + ph for ph in SCALING_PHASES)
                 + ("collisions", "agglomerations"))


def _restart_copy(source, directory, model_line):
    """A copy of the case ``source`` that starts from its latest time with
    ``model_line`` as its collisionModel line (the fields, mesh, settings)."""
    if os.path.exists(directory):
        shutil.rmtree(directory)
    shutil.copytree(source, directory, ignore=shutil.ignore_patterns("log.*", "postProcessing"))
    props = os.path.join(directory, "constant", "kinematicCloudProperties")
    with open(props) as fh:
        text = fh.read()
    with open(props, "w") as fh:
        fh.write(_sub(r"(?m)^\s*collisionModel\s+\S+;", model_line, text, "collisionModel line"))
    return directory


def _timed_restart(directory, start, steps, dt, debug=False):
    """Run the solver in ``directory`` from time ``start`` for ``steps``
    steps; returns (s per step after the first 3, peak MB, log path); the
    times it wrote are removed, so that the next run starts alike."""
    control = os.path.join(directory, "system", "controlDict")
    with open(control) as fh:
        text = fh.read()
    text = re.sub(r"(?m)^startFrom\s+\S+;", "startFrom latestTime;", text)
    text = re.sub(r"(?m)^endTime\s+.*;", "endTime %r;" % (start + steps * dt), text)
    text = re.sub(r"(?m)^writeControl\s+.*;", "writeControl    timeStep;", text)
    text = re.sub(r"(?m)^writeInterval\s+.*;", "writeInterval   %d;" % steps, text)
    text = re.sub(r"\nDebugSwitches \{[^}]*\}\n", "\n", text)
    if debug:
        text += "\nDebugSwitches { cohesiveHardSphere 1; }\n"
    with open(control, "w") as fh:
        fh.write(text)
    peak = _run_app(SOLVER, directory)
    log = os.path.join(directory, "log." + SOLVER)
    cost = step_cost(parse_log(log), 3)
    for name in os.listdir(directory):
        try:
            if float(name) > start * (1 + 1e-9):
                shutil.rmtree(os.path.join(directory, name))
        except ValueError:
            pass
    return cost, peak, log


def part_speed(out, quick, only=None):
    """The model's own cost: cohesiveHardSphere against collisionModel none
    from the same start, in runs interleaved none/hard/hard/none/..., the
    fastest of each reported (this machine scatters by 20-30% from run to
    run) with the spread (slowest/fastest), peak memory, and the phases of
    one more run with the debug switch. The channel of 1 cm (Re 1000,
    frozen Poiseuille flow, particles with the fluid's velocity) at 2000,
    20000 and 200000 particles, at the tutorial's step (about 9 diameters at
    the centreline) and at ten times it; the gas at 20000. The start is
    written once by a few steps of none (the injection is not timed).
    ``only``: the scenes to run, as "scene:N:factor" strings."""
    rows = []
    sizes = (2000, 20000) if quick else (2000, 20000, 200000)
    scenes = [("channel", n, f) for n in sizes for f in (1, 10)] + [("gas", 20000, 1)]
    if only:
        scenes = [sc for sc in scenes if "%s:%d:%d" % sc in only]
    starts = {}
    for scene, n, factor in scenes:
        base = os.path.join(out, "cases", "speed", "%s_%d_x%d" % (scene, n, factor))
        if scene == "channel":
            dt0 = caseSetup.derive(caseSetup.parser().parse_args(
                ["-H", repr(SPEED_HEIGHT), "-particles", str(n)]))["cloudDeltaT"]
            dt = factor * dt0
            if n not in starts:
                starts[n] = channel_case(os.path.join(out, "cases", "speed", "start_%d" % n),
                                         n, "none", steps=3, delta_t=dt0,
                                         height=SPEED_HEIGHT)
                run_case(starts[n])
            t0 = 3 * dt0
            cases = {model: _restart_copy(starts[n]["directory"], base + "_" + model,
                                          "    collisionModel  %s;" % name)
                     for model, name in (("none", "none"), ("hard", "cohesiveHardSphere"))}
            for d in cases.values():
                control = os.path.join(d, "system", "controlDict")
                with open(control) as fh:
                    text = fh.read()
                with open(control, "w") as fh:
                    fh.write(re.sub(r"(?m)^deltaT\s+.*;", "deltaT          %r;" % dt, text))
        else:
            # written at t = 0 as it starts, no injection
            dt = factor * 0.02 * D / 0.05
            t0 = 0.0
            cases = {model: gas_case(base + "_" + model, n, name, steps=3,
                                     delta_t=dt)["directory"]
                     for model, name in (("none", "none"), ("hard", "cohesiveHardSphere"))}
            for d in cases.values():
                _run_app("blockMesh", d)
        per_run = (2e5 if quick else 4e6) / (n * factor)
        steps = int(min(200, max(10, per_run)))
        runs = 3 if (quick or n > 20000) else 5
        times = {"none": [], "hard": []}
        peaks = {"none": [], "hard": []}
        for r in range(runs):
            for model in (("none", "hard") if r % 2 == 0 else ("hard", "none")):
                cost, peak, _ = _timed_restart(cases[model], t0, steps, dt)
                times[model].append(cost)
                peaks[model].append(peak)
        _, _, log = _timed_restart(cases["hard"], t0, steps, dt, debug=True)
        phases = phase_times(log, 3)
        coll, agg = 0, 0
        with open(log) as fh:
            for line in fh:
                m = re.search(r"cumulative (\d+) collisions, (\d+) agglomerations", line)
                if m:
                    coll, agg = int(m.group(1)), int(m.group(2))
        row = {"scene": scene, "N": n, "stepFactor": factor, "deltaT": dt, "steps": steps,
               "runs": runs, "sNone": min(times["none"]), "sHard": min(times["hard"]),
               "noneSpread": max(times["none"]) / min(times["none"]),
               "hardSpread": max(times["hard"]) / min(times["hard"]),
               "peakMBNone": max(peaks["none"]), "peakMBHard": max(peaks["hard"]),
               "collisions": coll, "agglomerations": agg}
        row["ratio"] = row["sHard"] / row["sNone"]
        row["memRatio"] = row["peakMBHard"] / row["peakMBNone"]
        row.update({"ms_" + ph: v for ph, v in phases.items()})
        rows.append(row)
        print("%-7s N %6d  x%-2d dt %.3g  %d steps x %d runs: none %.4g s, hard %.4g s per step,"
              " ratio %.3f (spread %.2f / %.2f), memory %.2f; phases [ms] %s; %d collisions"
              % (scene, n, factor, dt, steps, runs, row["sNone"], row["sHard"], row["ratio"],
                 row["noneSpread"], row["hardSpread"], row["memRatio"],
                 " ".join("%s %.2f" % (ph, phases[ph]) for ph in SCALING_PHASES), coll),
              flush=True)
        for d in cases.values():
            shutil.rmtree(d)
    for start in starts.values():
        shutil.rmtree(start["directory"])
    write_csv(os.path.join(out, "speed.csv"), rows, columns=SPEED_COLUMNS)
    return rows


def _clean_fields(directory):
    """Drop a finished table case's written fields (large at 200 000)."""
    for name in os.listdir(directory):
        try:
            if float(name) > 0:
                shutil.rmtree(os.path.join(directory, name))
        except ValueError:
            pass


# ---- accuracy against a resolved reference ---------------------------------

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


def rescaled_hamaker(E, A=1e-19):
    """The Hamaker constant that gives a Hertz-DMT contact of modulus E the
    critical speed it has at E_HARD with A: with delta0 = (F/K)^(2/3) and
    V = sqrt(F delta0/m*), the reduced contact depends on alpha alone and
    v_crit ~ V ~ F^(5/6) K^(-1/3), K ~ E*, so F ~ A must go as E^(2/5)."""
    return A * (E / E_HARD) ** 0.4


def hertz_dmt_block(E, resolution, mu=FRICTION):
    """pairCollision with pairModel hertzDMT (e, mu, the Hamaker constant
    rescaled to E) and a wall model that never sets the sub-cycles (the gas
    has no walls)."""
    return """collisionModel pairCollision;

    pairCollisionCoeffs
    {
        maxInteractionDistance  %(d)r;
        writeReferredParticleCloud no;
        pairModel       hertzDMT;
        hertzDMTCoeffs
        {
            e                   %(e)r;
            mu                  %(mu)r;
            A                   %(A)r;
            Dc                  2e-10;
            collisionResolutionSteps %(res)r;
            useEquivalentSize   no;
        }
        wallModel       wallSpringSliderDashpot;
        wallSpringSliderDashpotCoeffs
        {
            useEquivalentSize   no;
            collisionResolutionSteps 1;
            youngsModulus       1e3;
            poissonsRatio       %(nu)r;
            alpha               0;
            b                   1.5;
            mu                  0;
            cohesionEnergyDensity 0;
        }
    }
""" % {"d": D, "e": RESTITUTION, "mu": float(mu), "A": rescaled_hamaker(E),
       "res": float(resolution), "nu": NU_P}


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
    E_eff = (young or E_SOFT) / (2 * (1 - NU_P ** 2))
    K = 4.0 / 3.0 * E_eff * math.sqrt(r_eff)
    if model == "pairHertzDMT":
        F = rescaled_hamaker(young) * r_eff / (6 * 2e-10 ** 2)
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
    c = fl.read_cloud(directory, _last_time(directory))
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


def accuracy_runs(folder, make, seeds, resolution, quick, cal):
    """Every run of a scene's accuracy part, one after the other, as rows:
    the reference (pairHertzDMT at E_HARD, collisionResolutionSteps
    ``resolution``) at half and twice the resolution on the first seed,
    then on every seed, then each candidate on every seed. ``make(directory,
    model, seed, kwargs)`` builds a case (gas_case or channel_accuracy_case)."""
    rows = []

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
        _clean_fields(d)

    ref_kw = {"young": E_HARD, "resolution": resolution}
    for res in (resolution / 2, 2 * resolution):
        run("reference_res%g" % res, "reference at resolution %g" % res, "pairHertzDMT",
            seeds[0], dict(ref_kw, resolution=res))
    for seed in seeds:
        run("reference", "pairCollision hertzDMT, E = 70 GPa (reference)", "pairHertzDMT",
            seed, ref_kw)
    for name, label, model, kw in accuracy_candidates(quick):
        for seed in seeds:
            run(name, label, model, seed, kw)
    return rows


def part_accuracy(out, quick, cal):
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
                         quick, cal)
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
                           label="reference's standard error (%d seeds)" % ref["seeds"])
            ax.axvline(ref["cost"], color="k", ls=":", lw=0.8,
                       label="reference's cost (70 GPa, resolution %g)" % resolution)
            for s in summary:
                if s["name"].startswith("reference_res"):
                    ax.plot([s["cost"]], [max(s[q + "Error"], floor)], "kx", ms=6,
                            label="reference, one seed, %s" % s["label"].split(" at ")[1])
            ax.set_xscale("log")
            ax.set_yscale("log")
            ax.set_xlabel("cost: CPU s per simulated s")
            ax.set_ylabel(title + " (floor %g)" % floor)
            ax.grid(True, which="both", alpha=0.3)
        axes[1].set_title(scene, fontsize=9)
    handles, labels = rows[0][0].get_legend_handles_labels()
    fig.legend(handles, labels, loc="lower center", ncol=4, fontsize=7.5)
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
            runs = next(s for s in summary if s["name"] == "reference")
            scenes.append((summary, "%s (reference over %d seeds)" % (scene, runs["seeds"]),
                           resolution))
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
                          young=E_HARD):
    """channel_case nx cells long with the particles for area fraction phi
    written at t = 0 (random, apart, clear of the walls, from ``seed``; with
    the Poiseuille profile's velocity), for the accuracy part's models: cohesiveHardSphere
    (``coeffs``: the paper's but for the cohesion law), pairCollision (the
    calibrated pairSpringSliderDashpot) or pairHertzDMT (at Young's modulus
    ``young``, the adhesion rescaled; its wall model as the gas's, too soft
    to matter, so that every candidate's walls are the tutorial's rebound of
    the centre). The case's "box" is (L, 1e3): periodic along x only."""
    options = []
    if coeffs is not None:
        if hard_coeffs(cohesion=coeffs["cohesion"]) != coeffs:
            raise ValueError("the channel takes only the cohesion law of the coefficients")
        options += ["-cohesion", coeffs["cohesion"]]
    dx = caseSetup.parser().parse_args([]).H / caseSetup.N_CELLS_Y
    n = int(round(phi * nx * dx * caseSetup.N_CELLS_Y * dx / (math.pi * D ** 2 / 4)))
    case = channel_case(directory, n, "cohesiveHardSphere" if model == "pairHertzDMT" else model,
                        cal, resolution=resolution, steps=steps, nx=nx, options=options)
    # The spheres written at t = 0, as the gas's, not injected: after an
    # injection step the soft sphere at 1 GPa throws spheres at 40 m/s (its
    # sub-cycles, set by the fastest, then follow and the tracking of fast
    # spheres costs 25 times more); written, it does not
    props = os.path.join(directory, "constant", "kinematicCloudProperties")
    with open(props) as fh:
        text = fh.read()
    text = _sub(r"(?ms)^(\s*)injectionModels\s*\{.*?^\1\}", r"\1injectionModels\n\1{\n\1}",
                text, "injectionModels")
    if model == "pairHertzDMT":
        text = with_contact_counter(with_young(text, young))
        text = _sub(r"(?m)^\s*collisionModel\s+cohesiveHardSphere;\n",
                    "    " + hertz_dmt_block(young, resolution), text, "collisionModel line")
    with open(props, "w") as fh:
        fh.write(text)
    L, H = nx * dx, caseSetup.N_CELLS_Y * dx
    xy = hdg.place_disks(n, D, L, H, np.random.default_rng(seed), periodic=(True, False))
    u = 6 * caseSetup.derive(caseSetup.parser().parse_args([]))["Umean"] * xy[:, 1] / H * \
        (1 - xy[:, 1] / H)
    hdg.write_cloud(directory, np.column_stack([xy, np.full(n, 0.5 * dx)]),
                    np.column_stack([u, np.zeros((n, 2))]), D, RHO)
    case["L"] = (L, 1e3)
    return case


def part_accuracy_channel(out, quick, cal):
    """Error against cost in the channel (channel_accuracy_case: ACC_CH_NX
    cell long, area fraction ACC_CH_PHI, 716 particles), over ACC_CH_T
    (quick: a fifth) from ACC_CH_SEEDS initial positions (quick: 2), the same candidates as the gas's
    (accuracy_candidates) against pairCollision hertzDMT at 70 GPa,
    collisionResolutionSteps ACC_CH_RESOLUTION, checked at half and twice
    that on the first seed. accuracy_channel_runs.csv, accuracy_channel.csv,
    and accuracy.png with the gas's accuracy.csv beside it."""
    dt = caseSetup.derive(caseSetup.parser().parse_args([]))["cloudDeltaT"]
    steps = int(round((0.2 if quick else 1) * ACC_CH_T / dt))
    seeds = ACC_CH_SEEDS[:2] if quick else ACC_CH_SEEDS

    def make(d, model, seed, kwargs):
        return channel_accuracy_case(d, model, cal, steps=steps, seed=seed, **kwargs)
    rows = accuracy_runs(os.path.join(out, "cases", "accuracyChannel"), make, seeds,
                         ACC_CH_RESOLUTION, quick, cal)
    summary = write_accuracy(out, "accuracy_channel", rows)
    plot_accuracy_scenes(out, channel=summary)
    return summary


# ---- stability -------------------------------------------------------------

def kinetic_energy(directory, time_name):
    """Total translational kinetic energy [J] and the smallest centre
    distance over d (periodic images ignored: pairs across the box's faces
    are not seen) of the cloud at a time; nan energy when any value is."""
    c = fl.read_cloud(directory, time_name)
    m = c["rho"] * math.pi * c["d"] ** 3 / 6
    ke = float(np.sum(0.5 * m * np.einsum("ij,ij->i", c["U"], c["U"])))
    x = c["positions"][:, :2]
    best = float("inf")
    for i in range(len(x) - 1):
        best = min(best, float(np.min(np.hypot(*(x[i + 1:] - x[i]).T))))
    return ke, best / D


def _last_time(directory):
    return fl.cloud_times(directory)[-1]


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
        c = plotCollisions.read_collisions(d)
        ke0, _ = kinetic_energy(d, "0")
        ke, gap = kinetic_energy(d, _last_time(d))
        log = open(os.path.join(d, "log." + SOLVER)).read()
        rows.append({"displacementPerStep": disp, "deltaT": dt, "steps": steps,
                     "collisions": int(c["collisions"][-1]),
                     "ratePerParticle": 2 * c["collisions"][-1] / n / (steps * dt),
                     "energyRatio": ke / ke0, "minDistanceOverD": gap,
                     "rangeGrowths": log.count("neighbour range"),
                     "warnings": log.count("Warning")})
        print(rows[-1], flush=True)
    phi = 0.2
    rate = kt.enskog_collision_frequency(4 * phi / (math.pi * D ** 2), D,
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
            ke, gap = kinetic_energy(d, _last_time(d))
            nan = any(s["nan"] for s in case["log"])
            status = "ran"
        except (RuntimeError, fl.FoamFileError) as err:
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
        c = plotCollisions.read_collisions(d)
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
            c = plotCollisions.read_collisions(d)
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


# ---- the calibration check -------------------------------------------------

def part_calibrate(out, cal):
    """Two-particle pairCollision runs at 0.9 and 1.1 times the calibrated
    critical speed: the slower must stay in contact, the faster leave."""
    rows = []
    for factor in (0.9, 1.1):
        d = os.path.join(out, "cases", "calibration", "pair_%g" % factor)
        run_case(pair_case(d, factor * cal["vHard"], cal))
        c = read_contacts(d)
        rows.append({"speedFactor": factor, "speed": factor * cal["vHard"],
                     "onsets": int(c["onsets"][-1]), "ends": int(c["ends"][-1]),
                     "open": int(c["open"][-1])})
        print(rows[-1], flush=True)
    write_csv(os.path.join(out, "calibration.csv"), rows, list(rows[0]))
    return rows


FULL_SIZES = "2000,20000,200000"
QUICK_SIZES = "2000,20000"
FULL_RESOLUTIONS = "4,12,36"
QUICK_RESOLUTIONS = "4,12"


class _Help(argparse.ArgumentDefaultsHelpFormatter, argparse.RawDescriptionHelpFormatter):
    """The module's text as written, and the options' defaults."""


def parse_args(argv=None):
    p = argparse.ArgumentParser(description=__doc__, formatter_class=_Help)
    p.add_argument("--quick", action="store_true",
                   help="fewer steps, sizes 2000 and 20000, fewer sweep points")
    p.add_argument("--out", default=os.path.join(TOP, "validation", "results"),
                   help="where the CSV/PNG go (cases under OUT/cases)")
    p.add_argument("--part", choices=("all", "calibrate", "table", "accuracy",
                                      "accuracy-channel", "stability", "scaling", "speed"),
                   default="all", help="what to run")
    p.add_argument("--sizes", default=FULL_SIZES,
                   help="particle counts of the table, comma-separated; with --quick "
                   "the default is " + QUICK_SIZES)
    p.add_argument("--resolutions", default=FULL_RESOLUTIONS,
                   help="collisionResolutionSteps of the soft sphere in the table; "
                   "with --quick the default is " + QUICK_RESOLUTIONS)
    p.add_argument("--speed-scenes", default=None, metavar="LIST",
                   help="the speed part's scenes to run, comma-separated scene:N:factor "
                   "(for example channel:20000:1,gas:20000:1); default all")
    p.add_argument("--soft-budget", type=float, default=180.0, metavar="S",
                   help="skip a soft-sphere table run estimated to take longer")
    return p.parse_args(argv)


def main(argv=None):
    a = parse_args(argv)
    if shutil.which(SOLVER) is None:
        print("benchmark.py: %s not found: source scripts/env.sh first" % SOLVER,
              file=sys.stderr)
        return 2
    os.makedirs(a.out, exist_ok=True)
    cal = calibrate(os.path.join(a.out, "calibration.json"))
    print("soft sphere at E = %g Pa: alpha %.6g (e = %g), cohesionEnergyDensity %.6g J/m3 "
          "(critical speed %.6g m/s, the hard sphere's %.6g m/s)"
          % (E_SOFT, cal["alpha"], RESTITUTION, cal["gamma"], cal["vSoft"], cal["vHard"]))
    sizes = [int(s) for s in (QUICK_SIZES if a.quick and a.sizes == FULL_SIZES
                              else a.sizes).split(",")]
    resolutions = [float(r) for r in (QUICK_RESOLUTIONS if a.quick and a.resolutions ==
                                      FULL_RESOLUTIONS else a.resolutions).split(",")]
    if a.part in ("all", "calibrate"):
        part_calibrate(a.out, cal)
    if a.part in ("all", "table"):
        rows = part_table(a.out, a.quick, sizes, resolutions, a.soft_budget, cal)
        print()
        print(format_table(rows))
    if a.part in ("all", "accuracy"):
        part_accuracy(a.out, a.quick, cal)
    if a.part == "accuracy-channel":     # not in all: its reference is not affordable yet
        part_accuracy_channel(a.out, a.quick, cal)
    if a.part in ("all", "stability"):
        part_stability(a.out, a.quick, cal)
    if a.part in ("all", "scaling"):
        part_scaling(a.out, a.quick)
    if a.part in ("all", "speed"):
        part_speed(a.out, a.quick, a.speed_scenes.split(",") if a.speed_scenes else None)
    return 0


if __name__ == "__main__":
    sys.exit(main())
