"""The benchmark's shared pieces: the soft sphere's calibration, running a
case and reading its log and counters, the table's rows and CSV files, the
model's phases from OpenFOAM's profiling."""
import csv
import json
import math
import os
import re
import shutil

from .. import readers
from ..cases.models import E_SOFT
from ..materials import D, NU, PAPER_COEFFS, RESTITUTION, RHO
from ..run import run_application
from ..theory import soft_sphere
from ..theory.hard_sphere import critical_speed

SOLVER = "icoUncoupledKinematicParcelFoam"


MODELS = ("none", "cohesiveHardSphere", "pairCollision")


COLUMNS = ("scene", "model", "resolution", "N", "steps", "timedSteps", "subCycles",
           "sPerStep", "ratioToNone", "usPerParticleStep", "collisions", "collisionsPerStep",
           "agglomerations", "peakMB", "note")


def calibrate(cache=None):
    """alpha and cohesionEnergyDensity of the soft sphere at E_SOFT, from
    soft_sphere's integrated head-on law (cached in ``cache``, a JSON file)."""
    key = {"E": E_SOFT, "nu": NU, "d": D, "rho": RHO, "e": RESTITUTION}
    if cache and os.path.isfile(cache):
        with open(cache) as fh:
            cal = json.load(fh)
        if cal.get("key") == key:
            return cal
    v_hard = critical_speed(D, D, RHO, RHO, PAPER_COEFFS)
    alpha = soft_sphere.alpha_for_restitution(RESTITUTION, E_SOFT, NU, D, RHO)
    gamma, v_soft = soft_sphere.cohesion_for_speed(v_hard, E_SOFT, NU, D, RHO, alpha)
    cal = {"key": key, "alpha": alpha, "gamma": gamma, "vHard": v_hard, "vSoft": v_soft}
    if cache:
        os.makedirs(os.path.dirname(os.path.abspath(cache)), exist_ok=True)
        with open(cache, "w") as fh:
            json.dump(cal, fh, indent=1)
    return cal


# A benchmark run may take most of an hour (a 70 GPa reference under load)
RUN_TIMEOUT = 3600


def run_case(case):
    """blockMesh (unless there is a mesh) and the solver; adds peakMB."""
    d = case["directory"]
    if not os.path.isdir(os.path.join(d, "constant", "polyMesh")):
        run_application(d, ["blockMesh"], timeout=RUN_TIMEOUT)
    case["peakMB"] = run_application(d, [SOLVER], timeout=RUN_TIMEOUT)
    case["log"] = parse_log(os.path.join(d, "log." + SOLVER))
    return case


TIME_LINE = re.compile(r"^Time = (\S+)")
_EXEC = re.compile(r"^ExecutionTime = (\S+) s")
_SUB = re.compile(r"^\s+(\d+) move-collide subCycles")


def parse_log(path):
    """Per time step of a solver log: time, ExecutionTime [s] at its end, and
    move-collide sub-cycles (1 when not printed)."""
    steps = []
    current = None
    with open(path) as fh:
        for line in fh:
            m = TIME_LINE.match(line)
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


def counts(directory, model):
    """(collisions, agglomerations) at the end of a run: the hard sphere's
    counters; the soft sphere's contact onsets and the contacts still open."""
    if model == "cohesiveHardSphere":
        c = readers.read_collisions(directory)
        return int(c["collisions"][-1]), int(c["agglomerations"][-1])
    if model in ("pairCollision", "pairHertzDMT"):
        c = readers.read_contacts(directory)
        return int(c["onsets"][-1]), int(c["open"][-1])
    return 0, 0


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


def clean_fields(directory):
    """Drop a finished table case's written fields (large at 200 000)."""
    for name in os.listdir(directory):
        try:
            if float(name) > 0:
                shutil.rmtree(os.path.join(directory, name))
        except ValueError:
            pass


def last_time(directory):
    return readers.cloud_times(directory)[-1]


SCALING_PHASES = ("gather", "refer", "events", "scatter", "apply", "counters")
PROFILING = "\nprofiling { active true; }\n"


def phase_times(directory):
    """Mean milliseconds per step of each phase in OpenFOAM's profiling
    (<time>/uniform/profiling; the master's, processor0's, in a decomposed
    run): between the first and the last profile the run wrote, so that the
    steps up to the first are left out (all steps when it wrote one)."""
    root = os.path.join(directory, "processor0")
    if not os.path.isdir(root):
        root = directory
    profiles = []
    for name in os.listdir(root):
        path = os.path.join(root, name, "uniform", "profiling")
        try:
            profiles.append((readers.time_value(name), path))
        except ValueError:
            continue
    profiles = [path for _, path in sorted(profiles) if os.path.exists(path)]
    if not profiles:
        raise RuntimeError("no uniform/profiling written in %s" % root)
    first = readers.read_profile(profiles[0]) if len(profiles) > 1 else {}
    last = readers.read_profile(profiles[-1])
    steps = last.get("gather", (0, 0.0))[0] - first.get("gather", (0, 0.0))[0]
    return {ph: 1e3 * (last.get(ph, (0, 0.0))[1] - first.get(ph, (0, 0.0))[1]) / max(1, steps)
            for ph in SCALING_PHASES}
