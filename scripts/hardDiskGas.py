#!/usr/bin/env python3
"""Write (and with --run, run) a periodic 2-D hard-disk gas case for
icoUncoupledKinematicParcelFoam (cohesivehs.cases.gas; --help)."""
import argparse
import sys

from cohesivehs.cases.gas import GasError, make_case, run_case
from cohesivehs.materials import D, RHO


def main(argv=None):
    """Command line: write (and with --run, run) a hard-disk gas case."""
    p = argparse.ArgumentParser(description=__doc__,
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("directory")
    p.add_argument("--n", type=int, default=400)
    p.add_argument("--diameter", type=float, default=D)
    p.add_argument("--density", type=float, default=RHO)
    p.add_argument("--phi", type=float, default=0.2)
    p.add_argument("--u-scale", type=float, default=0.05)
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--end-time", type=float, default=None)
    p.add_argument("--delta-t", type=float, default=None)
    p.add_argument("--write-interval", type=int, default=None, help="in time steps")
    p.add_argument("--cells", type=int, default=None, help="cells per side")
    p.add_argument("--walls", action="store_true", help="walls at the y-ends")
    p.add_argument("--dims", type=int, default=2, choices=(2, 3))
    p.add_argument("--overwrite", action="store_true")
    p.add_argument("--run", action="store_true", help="run blockMesh and the solver")
    a = p.parse_args(argv)
    try:
        gas = make_case(a.directory, n=a.n, diameter=a.diameter, density=a.density,
                        phi=a.phi, u_scale=a.u_scale, seed=a.seed, end_time=a.end_time,
                        delta_t=a.delta_t, write_interval=a.write_interval,
                        cells=a.cells, overwrite=a.overwrite, walls=a.walls,
                        dims=a.dims)
    except GasError as err:
        print("hardDiskGas.py: error: %s" % err, file=sys.stderr)
        return 2
    print("%s: N = %d, L = %.6g m, %s cells, deltaT = %.6g s, endTime = %.6g s"
          % (gas["directory"], gas["n"], gas["L"],
             " x ".join([str(gas["cells"])] * gas["dims"]), gas["deltaT"], gas["endTime"]))
    if a.run:
        run_case(a.directory)
    return 0


if __name__ == "__main__":
    sys.exit(main())
