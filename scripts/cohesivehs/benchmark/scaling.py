"""Parallel scaling: the channel with cohesiveHardSphere on 1, 2 (and 4)
processors, against the serial run (scaling.csv)."""
import os
import shutil
import subprocess
import time

from ..cases.channel import channel_case
from ..foamfile import replace_one
from ..run import check_exit, run_application
from .core import (PROFILING, RUN_TIMEOUT, SCALING_PHASES, SOLVER, TIME_LINE, counts,
                   phase_times, write_csv)


SCALING_SIZES = (20000, 200000)
SCALING_COLUMNS = (("N", "ranks", "split", "steps", "timedSteps", "wallPerStep", "speedUp")
                   + tuple("ms_" + ph for ph in SCALING_PHASES)
                   + ("collisions", "agglomerations", "sameAsSerial"))


def run_timed(command, directory, log):
    """Run ``command`` in ``directory`` writing its output to ``log``, and
    return the wall-clock instant [s] at which each 'Time = ' line came."""
    stamps = []
    with open(log, "w") as fh:
        proc = subprocess.Popen(command + ["-case", directory], stdout=subprocess.PIPE,
                                stderr=subprocess.STDOUT, text=True)
        for line in proc.stdout:
            if TIME_LINE.match(line):
                stamps.append(time.monotonic())
            fh.write(line)
        proc.wait()
    check_exit(command[0], proc.returncode, directory, log)
    return stamps


def part_scaling(out, quick):
    """Wall time per step of the channel with cohesiveHardSphere on 1 and 2
    processors (decomposePar in two slabs along the channel, mpirun), at
    20000 and 200000 particles; speed-up against the serial run, whose
    counters the decomposed one must repeat, and each phase's time from
    OpenFOAM's profiling over the run's second half, written at its middle
    and end (the exchanges are 'refer' and 'scatter'). At 20000 also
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
            case = channel_case(directory, n, "cohesiveHardSphere", steps=steps, ranks=ranks,
                                velocity="zero")
            control = os.path.join(directory, "system", "controlDict")
            with open(control) as fh:
                text = fh.read()
            text = replace_one(r"(?m)^writeInterval\s+.*;",
                               "writeInterval   %r;" % (steps * case["deltaT"] / 2), text,
                               "controlDict writeInterval")
            with open(control, "w") as fh:
                fh.write(text + PROFILING)
            if split:
                dictionary = os.path.join(directory, "system", "decomposeParDict")
                with open(dictionary) as fh:
                    text = fh.read()
                text = replace_one(r"n\s+\(\$nProcs 1 1\);", "n (%d %d %d);" % split, text,
                            "decomposeParDict n")
                with open(dictionary, "w") as fh:
                    fh.write(text)
            log = os.path.join(directory, "log." + SOLVER)
            if ranks == 1:
                stamps = run_timed([SOLVER], directory, log)
            else:
                run_application(directory, ["decomposePar"], timeout=RUN_TIMEOUT)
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
            row.update(("ms_" + ph, t) for ph, t in phase_times(directory).items())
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
