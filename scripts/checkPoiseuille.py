#!/usr/bin/env python3
"""Check a developed plane-channel flow against Poiseuille's profile
(cohesivehs.poiseuille says how; --help)."""

import argparse
import sys

from cohesivehs.poiseuille import PoiseuilleError, check_poiseuille, report


def main(argv=None):
    p = argparse.ArgumentParser(
        description="Compare the x-averaged U of a developed channel flow with "
        "Poiseuille's u = 6 U_mean (y/H)(1 - y/H); exit 1 when the centreline "
        "ratio u_c/U_mean is off 1.5 by more than the tolerance.")
    p.add_argument("case", help="case directory (with constant/polyMesh, <time>/U)")
    p.add_argument("--field", default="U",
                   help="velocity field (default U; DPMFoam's: U.air)")
    p.add_argument("--time", help="time directory (default: the latest with the field)")
    p.add_argument("--Umean", type=float,
                   help="mean velocity [m/s] (default: Ubar of system/fvOptions)")
    p.add_argument("--tolerance", type=float, default=0.01,
                   help="allowed relative error of the centreline ratio (default 0.01)")
    a = p.parse_args(argv)
    try:
        r = check_poiseuille(a.case, a.time, a.Umean, a.tolerance, a.field)
    except PoiseuilleError as err:
        print("checkPoiseuille.py: error: %s" % err, file=sys.stderr)
        return 2
    print("\n".join(report(r)))
    if not r["passed"]:
        print("checkPoiseuille.py: FAILED: centreline ratio %.6f is more than %g%% from 1.5: "
              "the flow is not developed Poiseuille flow"
              % (r["centreline_ratio"], 100 * a.tolerance), file=sys.stderr)
        return 1
    print("  passed       (centreline within %g%% of 1.5)" % (100 * a.tolerance))
    return 0


if __name__ == "__main__":
    sys.exit(main())
