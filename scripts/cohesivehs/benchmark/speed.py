"""The model's own cost, side by side with collisionModel none from the
same start (speed.csv)."""
import os
import re
import shutil

from ..cases import channel
from ..cases.channel import channel_case
from ..cases.gas import gas_case
from ..foamfile import exact, replace_entries, replace_one, set_entries
from ..materials import D
from ..run import run_application
from .core import (PROFILING, RUN_TIMEOUT, SCALING_PHASES, SOLVER, parse_log, phase_times,
                   run_case, step_cost, write_csv)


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
        fh.write(replace_one(r"(?m)^\s*collisionModel\s+\S+;", model_line, text,
                             "collisionModel line"))
    return directory


def _timed_restart(directory, start, steps, dt, profile=False):
    """Run the solver in ``directory`` from time ``start`` for ``steps``
    steps; returns (s per step after the first 3, peak MB, log path, and
    with ``profile`` the phase_times of its second half: written at its
    middle and end, as few writes as that, whose scene reports the counters
    phase times); the times it wrote are removed, so that the next run
    starts alike. A timed run writes once, as a user's does, in one more
    step that is not timed: a write is not a step's work, and with
    agglomerates the cloud's diameters, densities and angular momenta are
    no longer uniform lists (at 200 000 particles a write takes about a
    second longer than none's, which in the mean of 17 steps would be 7%
    of a step)."""
    control = os.path.join(directory, "system", "controlDict")
    with open(control) as fh:
        text = fh.read()
    run = steps if profile else steps + 1
    # runTime counts from the start: writes after half the steps and at the
    # end, or at the end
    entries = {"startFrom": "latestTime", "endTime": exact(start + run * dt),
               "writeControl": "runTime",
               "writeInterval": exact(run * dt / 2 if profile else run * dt)}
    text = replace_entries(text, entries, where=control).replace(PROFILING, "")
    if profile:
        text += PROFILING
    with open(control, "w") as fh:
        fh.write(text)
    peak = run_application(directory, [SOLVER], timeout=RUN_TIMEOUT)
    log = os.path.join(directory, "log." + SOLVER)
    logged = parse_log(log)
    cost = step_cost(logged if profile else logged[:-1], 3)
    phases = phase_times(directory) if profile else None
    for name in os.listdir(directory):
        try:
            if float(name) > start * (1 + 1e-9):
                shutil.rmtree(os.path.join(directory, name))
        except ValueError:
            pass
    return cost, peak, log, phases


def part_speed(out, quick, only=None):
    """The model's own cost: cohesiveHardSphere against collisionModel none
    from the same start, in runs interleaved none/hard/hard/none/..., the
    fastest of each reported (this machine scatters by 20-30% from run to
    run) with the spread (slowest/fastest), peak memory, and the phases of
    one more run with OpenFOAM's profiling. The channel of 1 cm (Re 1000,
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
            dt0 = channel.derive(channel.parser().parse_args(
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
                set_entries(os.path.join(d, "system", "controlDict"), {"deltaT": exact(dt)})
        else:
            # written at t = 0 as it starts, no injection
            dt = factor * 0.02 * D / 0.05
            t0 = 0.0
            cases = {model: gas_case(base + "_" + model, n, name, steps=3,
                                     delta_t=dt)["directory"]
                     for model, name in (("none", "none"), ("hard", "cohesiveHardSphere"))}
            for d in cases.values():
                run_application(d, ["blockMesh"], timeout=RUN_TIMEOUT)
        per_run = (2e5 if quick else 4e6) / (n * factor)
        steps = int(min(200, max(10, per_run)))
        runs = 3 if (quick or n > 20000) else 5
        times = {"none": [], "hard": []}
        peaks = {"none": [], "hard": []}
        for r in range(runs):
            for model in (("none", "hard") if r % 2 == 0 else ("hard", "none")):
                cost, peak, _, _ = _timed_restart(cases[model], t0, steps, dt)
                times[model].append(cost)
                peaks[model].append(peak)
        _, _, log, phases = _timed_restart(cases["hard"], t0, steps, dt, profile=True)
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
