"""The benchmark table: none, cohesiveHardSphere and pairCollision on the
channel and the gas at 2 000, 20 000 and 200 000 particles (benchmark.csv)."""
import os

from ..cases.channel import channel_case
from ..cases.gas import gas_case
from .core import MODELS, clean_fields, counts, format_table, run_case, step_cost, write_csv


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
                    clean_fields(directory)
    write_csv(os.path.join(out, "benchmark.csv"), rows)
    return rows
