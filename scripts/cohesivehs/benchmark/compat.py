"""OpenFOAM's colliding-cloud tutorials (cases.compat) with the hard sphere
against their stock pairCollision over the same steps, in interleaved runs
(hard, stock, stock, hard, ...), the fastest of each: compat.csv and the
table of validation/results/README.md (doc/compatibility.md)."""
import os

from ..cases import compat
from .core import parse_log, step_cost, write_csv

COMPAT_COLUMNS = ("tutorial", "steps", "runs", "sHard", "sStock", "ratio", "hardSpread",
                  "stockSpread", "contactOverFreeTime", "cappedContacts",
                  "contactVerdictStep", "collapseStep", "verdict", "recommends", "note")
# name: steps, note
ROWS = {
    "hopperInitialState": (100, "from the tutorial's lattice"),
    "hopperEmptying": (100, "from hopperInitialState after its steps (mapFields)"),
    "mixerVesselAMI2D": (20, "not supported: moving mesh (stops at step 1)"),
    "Goldschmidt": (50, "of its 250 000 steps: its loose bed, no collision yet"),
}


def _cost(case):
    """Seconds per step from the log's ExecutionTime (after the first 3
    steps; with fewer, the whole run's over its steps)."""
    logged = parse_log(os.path.join(case["directory"], "log." + case["solver"]))
    return step_cost(logged, 3 if len(logged) > 3 else 0)


def part_compat(out, quick):
    """The table's rows: for each tutorial the hard sphere and the stock
    pairCollision, ``runs`` each, interleaved, over the same steps."""
    runs = 1 if quick else 3
    base = os.path.join(out, "cases", "compat")
    packed = {}
    rows = []
    for name, (steps, note) in ROWS.items():
        steps = min(steps, 20) if quick else steps
        times = {"hard": [], "stock": []}
        hard = None
        for r in range(runs):
            for model in (("hard", "stock") if r % 2 == 0 else ("stock", "hard")):
                case = compat.prepare(
                    name, os.path.join(base, "%s_%s" % (name, model)), steps,
                    model="cohesiveHardSphere" if model == "hard" else "pairCollision",
                    packed=packed.get("hard"))
                try:
                    compat.run(case, timeout=3600)
                except RuntimeError:
                    if model == "stock":
                        raise
                    times["hard"].append(float("nan"))
                    hard = case
                    continue
                times[model].append(_cost(case))
                if model == "hard":
                    hard = case
        if name == "hopperInitialState":
            packed["hard"] = hard["directory"]
        row = {"tutorial": name, "steps": steps, "runs": runs, "note": note,
               "sStock": min(times["stock"]),
               "stockSpread": max(times["stock"]) / min(times["stock"])}
        try:
            v = compat.verdict(hard)
        except Exception:
            v = None
        if v is None or v["steps"] < 1:
            row.update(verdict="not supported", recommends="-", sHard=float("nan"),
                       ratio=float("nan"), hardSpread=float("nan"))
        else:
            row.update({k: v[k] for k in ("contactOverFreeTime", "cappedContacts",
                                          "contactVerdictStep", "collapseStep")})
            soft = v["recommends"].startswith("soft")
            row["verdict"] = "soft sphere from step %d" % min(
                s for s in (v["contactVerdictStep"], v["collapseStep"]) if s >= 0) \
                if soft else "hard sphere holds"
            row["recommends"] = v["recommends"]
            ok = [t for t in times["hard"] if t == t]
            row.update(sHard=min(ok), ratio=min(ok) / row["sStock"],
                       hardSpread=max(ok) / min(ok))
        rows.append(row)
        print("%-18s %4d steps x %d: hard %.4g s, stock %.4g s per step, ratio %.3g; %s"
              % (name, steps, runs, row["sHard"], row["sStock"], row["ratio"],
                 row["verdict"]), flush=True)
    write_csv(os.path.join(out, "compat.csv"), rows, COMPAT_COLUMNS)
    print()
    print(format_compat(rows))
    return rows


def format_compat(rows):
    """The rows as the Markdown table of validation/results/README.md."""
    def num(x, fmt):
        return "-" if x != x else fmt % x
    lines = ["| tutorial | steps | cost / stock pairCollision | scene verdict | recommends |"
             " note |", "|---|---|---|---|---|---|"]
    for r in rows:
        lines.append("| %s | %d | %s (spread %s / %s) | %s | %s | %s |" % (
            r["tutorial"], r["steps"], num(r["ratio"], "%.3g"), num(r["hardSpread"], "%.2f"),
            num(r["stockSpread"], "%.2f"), r["verdict"], r["recommends"], r["note"]))
    return "\n".join(lines)
