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
- stability: where each method breaks (stability_*.csv and .png);
- compat (not in all): OpenFOAM's colliding-cloud tutorials (hopper,
  mixerVesselAMI2D, Goldschmidt) with the hard sphere against their stock
  pairCollision over the same steps, interleaved, and the scene report's
  verdict: compat.csv and the table it prints (doc/compatibility.md).

    source scripts/env.sh
    python3 scripts/benchmark.py                       # all parts, about 25 minutes
    python3 scripts/benchmark.py --quick               # all parts, about 2 minutes
    python3 scripts/benchmark.py --part table --out /tmp/bench

Every run is an ordinary OpenFOAM case under <out>/cases/, one after the
other on this machine (icoUncoupledKinematicParcelFoam, serial).
"""
import argparse
import os
import shutil
import sys

from cohesivehs.benchmark.accuracy import part_accuracy, part_accuracy_channel
from cohesivehs.benchmark.calibrate import part_calibrate
from cohesivehs.benchmark.compat import part_compat
from cohesivehs.benchmark.core import SOLVER, calibrate, format_table
from cohesivehs.benchmark.scaling import part_scaling
from cohesivehs.benchmark.speed import part_speed
from cohesivehs.benchmark.stability import part_stability
from cohesivehs.benchmark.table import part_table
from cohesivehs.cases.models import E_SOFT
from cohesivehs.materials import RESTITUTION
from cohesivehs.paths import checkout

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
    p.add_argument("--out", default=os.path.join(checkout(), "validation", "results"),
                   help="where the CSV/PNG go (cases under OUT/cases)")
    p.add_argument("--part", choices=("all", "calibrate", "table", "accuracy",
                                      "accuracy-channel", "stability",
                                      "scaling", "speed", "compat"),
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
    p.add_argument("--candidates", default=None, metavar="LIST",
                   help="accuracy parts: rerun only these candidates (comma-separated "
                   "names, for example hardHertzDMT), the reference and the others' "
                   "rows kept from OUT's earlier runs CSV")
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
    only = a.candidates.split(",") if a.candidates else None
    if a.part in ("all", "accuracy"):
        part_accuracy(a.out, a.quick, cal, only)
    if a.part == "accuracy-channel":     # not in all: a CPU hour
        part_accuracy_channel(a.out, a.quick, cal, only)
    if a.part in ("all", "stability"):
        part_stability(a.out, a.quick, cal)
    if a.part in ("all", "scaling"):
        part_scaling(a.out, a.quick)
    if a.part == "compat":               # not in all: OpenFOAM's tutorials
        part_compat(a.out, a.quick)
    if a.part in ("all", "speed"):
        part_speed(a.out, a.quick, a.speed_scenes.split(",") if a.speed_scenes else None)
    return 0


if __name__ == "__main__":
    sys.exit(main())
