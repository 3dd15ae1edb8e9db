"""Periodic 2-D hard-disk gas cases for icoUncoupledKinematicParcelFoam.

make_case() copies the template validation/cases/hardDiskGas (a box that is
cyclic in x and in y, one cell thick with empty front and back, no walls, no
fluid force, g = 0) to a directory and writes N equal spheres in its
mid-plane: random non-overlapping positions (random sequential placement,
overlaps checked with the periodic images) and random Maxwellian velocities
in x-y (zero total momentum, no z velocity), one particle per parcel.

The parcels are not injected: they are written as the cloud's initial state
in 0/lagrangian/kinematicCloud/, in the pre-v1706 "positions" format
"(x y z) -1" (OpenFOAM finds the cell) with every field a CollidingParcel
reads, and 0/uniform/lagrangian/kinematicCloud/cloudProperties carries the
particle count (so that parcels made later, e.g. agglomerates, get new
origIds). That way the parcels are exactly at the given positions with the
given velocities at t = 0. (An injection model would do worse in v1912: a
parcel injected in a step is moved over that step twice, once when injected
and once with the cloud, so it starts at x0 + U deltaT, which can overlap
pairs; KinematicLookupTableInjection also spreads its parcels over the
injection interval.)

    import hard_disk_gas as hdg
    gas = hdg.make_case("/tmp/gas", n=400, phi=0.2, seed=1)
    hdg.run_case(gas["directory"])        # blockMesh + the solver

Run as a script for the same from the shell (--help). run_case needs the
OpenFOAM environment (source scripts/env.sh).
"""

import argparse
import math
import os
import re
import shutil
import subprocess
import sys

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
TEMPLATE = os.path.join(HERE, "cases", "hardDiskGas")
CLOUD = "kinematicCloud"

_BANNER = r"""/*--------------------------------*- C++ -*----------------------------------*\
| =========                 |                                                 |
| \\      /  F ield         | OpenFOAM: The Open Source CFD Toolbox           |
|  \\    /   O peration     | Version:  v1912                                 |
|   \\  /    A nd           | Website:  www.openfoam.com                      |
|    \\/     M anipulation  |                                                 |
\*---------------------------------------------------------------------------*/
FoamFile
{
    version     2.0;
    format      ascii;
    class       %s;
    location    "%s";
    object      %s;
}
// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

"""
_FOOT = "\n// ************************************************************************* //\n"


class GasError(ValueError):
    """Bad parameters, or a packing that random placement cannot reach."""


def box_side(n, diameter, phi):
    """Side L [m] of the square box in which n disks of ``diameter`` cover area fraction phi."""
    return math.sqrt(n * math.pi * diameter ** 2 / 4.0 / phi)


def place_disks(n, diameter, lx, ly, rng, min_gap=0.0, max_tries=1000):
    """Random sequential placement of n disks in a periodic lx x ly box.

    Returns an (n, 2) array of centres in [0, lx) x [0, ly), every pair of
    which, with the periodic images (minimum image), is more than
    ``diameter + min_gap`` apart. Each disk gets up to ``max_tries``
    uniform candidates; GasError if one finds no room (random sequential
    placement jams near phi = 0.547; it is quick up to about phi = 0.35).
    """
    if lx <= diameter + min_gap or ly <= diameter + min_gap:
        raise GasError("box %g x %g too small for disks of %g" % (lx, ly, diameter))
    dmin2 = (diameter + min_gap) ** 2
    box = np.array([lx, ly])
    placed = np.empty((n, 2))
    for i in range(n):
        for _ in range(max_tries):
            c = rng.random(2) * box
            if i == 0:
                break
            dx = placed[:i] - c
            dx -= box * np.round(dx / box)
            if np.min(np.einsum("ij,ij->i", dx, dx)) > dmin2:
                break
        else:
            raise GasError(
                "no room for disk %d of %d after %d tries: lower phi or N"
                % (i + 1, n, max_tries)
            )
        placed[i] = c
    return placed


def maxwell_velocities(n, u_scale, rng, exact=True):
    """Random 2-D Maxwellian velocities, (n, 2), zero mean.

    Each component is normal with standard deviation ``u_scale``
    (u_scale^2 = kT/m); the mean is removed. With ``exact`` the result is
    rescaled so that sum(ux^2 + uy^2) = 2 n u_scale^2 exactly (n >= 2).
    """
    u = rng.normal(0.0, u_scale, size=(n, 2))
    u -= u.mean(axis=0)
    if exact and n > 1 and u_scale > 0:
        u *= math.sqrt(2.0 * n * u_scale ** 2 / np.sum(u * u))
    return u


def _set_entries(path, values):
    """Rewrite the top-level ``key value;`` lines of a dictionary file."""
    with open(path) as fh:
        text = fh.read()
    for key, value in values.items():
        text, count = re.subn(
            r"(?m)^(%s\s+)[^;\n]*;" % re.escape(key),
            lambda m: m.group(1) + value + ";",
            text,
        )
        if count != 1:
            raise RuntimeError("%s: expected one '%s' entry, found %d" % (path, key, count))
    with open(path, "w") as fh:
        fh.write(text)


def _num(x):
    """A float in full (round-trip) precision."""
    return repr(float(x))


def _vec(v):
    return "(%s %s %s)" % tuple(_num(x) for x in v)


def _write_list(case, name, cls, items):
    """Write 0/lagrangian/<cloud>/<name>, one item string per line."""
    loc = os.path.join("0", "lagrangian", CLOUD)
    path = os.path.join(case, loc, name)
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, "w") as fh:
        fh.write(_BANNER % (cls, loc, name))
        fh.write("%d\n(\n" % len(items))
        for item in items:
            fh.write(item + "\n")
        fh.write(")\n" + _FOOT)


def write_cloud(case, positions, U, d, rho, angular_momentum=None):
    """Write the initial cloud of ``case`` in 0/lagrangian/kinematicCloud/.

    positions, U, angular_momentum: (n, 3); d, rho: (n,) or scalars. Writes
    "positions" in the "(x y z) -1" format and every field
    CollidingParcel::readFields needs (one particle per parcel, origId
    0..n-1, origProcId 0, typeId -1, age 0, no forces, empty collision
    records), and 0/uniform/lagrangian/kinematicCloud/cloudProperties.
    """
    positions = np.asarray(positions, float)
    n = len(positions)
    U = np.asarray(U, float)
    d = np.broadcast_to(np.asarray(d, float), (n,))
    rho = np.broadcast_to(np.asarray(rho, float), (n,))
    am = np.zeros((n, 3)) if angular_momentum is None else np.asarray(angular_momentum, float)
    zero_v = ["(0 0 0)"] * n
    empty = ["0()"] * n
    _write_list(case, "positions", "Cloud<basicKinematicCollidingParcel>",
                ["%s -1" % _vec(p) for p in positions])
    _write_list(case, "origProcId", "labelField", ["0"] * n)
    _write_list(case, "origId", "labelField", [str(i) for i in range(n)])
    _write_list(case, "active", "labelField", ["1"] * n)
    _write_list(case, "typeId", "labelField", ["-1"] * n)
    _write_list(case, "nParticle", "scalarField", ["1"] * n)
    _write_list(case, "d", "scalarField", [_num(x) for x in d])
    _write_list(case, "dTarget", "scalarField", ["0"] * n)
    _write_list(case, "U", "vectorField", [_vec(u) for u in U])
    _write_list(case, "rho", "scalarField", [_num(x) for x in rho])
    _write_list(case, "age", "scalarField", ["0"] * n)
    _write_list(case, "tTurb", "scalarField", ["0"] * n)
    _write_list(case, "UTurb", "vectorField", zero_v)
    _write_list(case, "f", "vectorField", zero_v)
    _write_list(case, "angularMomentum", "vectorField", [_vec(a) for a in am])
    _write_list(case, "torque", "vectorField", zero_v)
    for name in ("collisionRecordsPairAccessed", "collisionRecordsPairOrigProcOfOther",
                 "collisionRecordsPairOrigIdOfOther", "collisionRecordsWallAccessed"):
        _write_list(case, name, "labelFieldField", empty)
    for name in ("collisionRecordsPairData", "collisionRecordsWallPRel",
                 "collisionRecordsWallData"):
        _write_list(case, name, "vectorFieldField", empty)

    loc = os.path.join("0", "uniform", "lagrangian", CLOUD)
    os.makedirs(os.path.join(case, loc), exist_ok=True)
    with open(os.path.join(case, loc, "cloudProperties"), "w") as fh:
        fh.write(_BANNER % ("dictionary", loc, "cloudProperties"))
        fh.write("geometry        positions;\n\nprocessor0\n{\n"
                 "    particleCount   %d;\n}\n" % n)
        fh.write(_FOOT)


def use_collision_model(directory, cloud_properties, block):
    """Replace the line 'collisionModel none;' of the kinematicCloudProperties
    text by ``block`` (a collisionModel line and its coefficients) and load
    the library in system/controlDict; returns the new text."""
    text, count = re.subn(r"(?m)^\s*collisionModel\s+none;\n", "    " + block,
                          cloud_properties)
    if count != 1:
        raise RuntimeError("no 'collisionModel none;' line to replace")
    control = os.path.join(directory, "system", "controlDict")
    with open(control) as fh:
        ctext = fh.read()
    ctext, count = re.subn(r'(?m)^//\s*libs\s+\("libcohesiveHardSphere.so"\);',
                           'libs            ("libcohesiveHardSphere.so");', ctext)
    if count != 1:
        raise RuntimeError("no commented libs line in %s" % control)
    with open(control, "w") as fh:
        fh.write(ctext)
    return text


def use_cohesive_hard_sphere(directory, cloud_properties, coeffs):
    """Switch a case to collisionModel cohesiveHardSphere with the given
    coefficients: returns the new kinematicCloudProperties text and loads
    the library in system/controlDict."""
    import cohesive_collide as cc
    block = "collisionModel cohesiveHardSphere;\n" + cc.foam_dict(
        {"cohesiveHardSphereCoeffs": coeffs}, "    ") + "\n"
    return use_collision_model(directory, cloud_properties, block)


def make_case(directory, n=400, diameter=10e-6, density=2200.0, phi=0.2,
              u_scale=0.05, seed=0, end_time=None, delta_t=None,
              write_interval=None, cells=None, omega_scale=0.0, min_gap=0.0,
              exact_temperature=True, overwrite=False, template=TEMPLATE,
              coeffs=None):
    """Copy the hard-disk gas template to ``directory`` and write its initial gas.

    Parameters (SI units):

    - n, diameter, density: number of equal spheres, their diameter and
      density (one particle per parcel);
    - phi: area fraction n pi d^2 / 4 / L^2 of the square box of side L;
    - u_scale: the temperature-like velocity scale, the standard deviation
      of each in-plane velocity component, u_scale^2 = kT/m; with
      exact_temperature the kinetic energy is exactly n m u_scale^2;
    - seed: of numpy's default_rng, for positions and velocities;
    - delta_t (default 0.02 d / u_scale), end_time (default 200 delta_t),
      write_interval in time steps (default: about 4 writes);
    - cells: cells per side (default L / (2.5 d), at least 3);
    - omega_scale: standard deviation of a random initial spin omega_z
      [rad/s] (default 0: no spin);
    - min_gap: centres at least d + min_gap apart (periodic images too);
    - overwrite: replace an existing ``directory``;
    - coeffs: the cohesiveHardSphereCoeffs (a mapping, as
      cohesive_collide.PAPER_COEFFS) to collide with collisionModel
      cohesiveHardSphere; None keeps collisionModel none.

    Writes 0/U (from 0.orig), 0/lagrangian/kinematicCloud/ (write_cloud)
    and sets the box and the times in system/blockMeshDict and
    system/controlDict; the mesh is not made (run_case does that). Returns a
    dict: directory, n, diameter, density, phi, L, Lz, cells, deltaT,
    endTime, writeInterval (steps), positions (n, 3), U (n, 3), omega
    (n, 3), mass (of one particle), seed.
    """
    if n < 1 or diameter <= 0 or density <= 0 or not 0 < phi < 0.9:
        raise GasError("need n >= 1, diameter > 0, density > 0, 0 < phi < 0.9")
    if u_scale < 0 or omega_scale < 0:
        raise GasError("u_scale and omega_scale must be >= 0")
    if os.path.exists(directory):
        if not overwrite:
            raise GasError("%s exists (overwrite=True replaces it)" % directory)
        shutil.rmtree(directory)
    shutil.copytree(template, directory)

    L = box_side(n, diameter, phi)
    if cells is None:
        cells = max(3, int(L // (2.5 * diameter)))
    lz = L / cells
    if delta_t is None:
        if u_scale == 0:
            raise GasError("give delta_t when u_scale = 0")
        delta_t = 0.02 * diameter / u_scale
    if end_time is None:
        end_time = 200 * delta_t
    steps = int(round(end_time / delta_t))
    if write_interval is None:
        write_interval = max(1, steps // 4)

    rng = np.random.default_rng(seed)
    xy = place_disks(n, diameter, L, L, rng, min_gap=min_gap)
    uv = maxwell_velocities(n, u_scale, rng, exact=exact_temperature)
    positions = np.column_stack([xy, np.full(n, 0.5 * lz)])
    U = np.column_stack([uv, np.zeros(n)])
    mass = density * math.pi * diameter ** 3 / 6.0
    omega = np.zeros((n, 3))
    if omega_scale > 0:
        omega[:, 2] = rng.normal(0.0, omega_scale, size=n)
    angular_momentum = 0.1 * mass * diameter ** 2 * omega

    _set_entries(os.path.join(directory, "system", "blockMeshDict"), {
        "Lx": _num(L), "Ly": _num(L), "Lz": _num(lz),
        "nx": str(cells), "ny": str(cells), "mLx": _num(-L), "mLy": _num(-L),
    })
    _set_entries(os.path.join(directory, "system", "controlDict"), {
        "endTime": _num(end_time), "deltaT": _num(delta_t),
        "writeInterval": str(int(write_interval)),
    })
    props = os.path.join(directory, "constant", "kinematicCloudProperties")
    with open(props) as fh:
        text = fh.read()
    text, count = re.subn(r"(?m)^(\s*rho0\s+)[^;]*;", lambda m: m.group(1) + _num(density) + ";", text)
    if count != 1:
        raise RuntimeError("%s: no rho0 entry" % props)
    if coeffs is not None:
        text = use_cohesive_hard_sphere(directory, text, coeffs)
    with open(props, "w") as fh:
        fh.write(text)

    zero = os.path.join(directory, "0")
    if os.path.exists(zero):
        shutil.rmtree(zero)
    shutil.copytree(os.path.join(directory, "0.orig"), zero)
    write_cloud(directory, positions, U, diameter, density, angular_momentum)

    return {
        "directory": directory, "n": n, "diameter": diameter, "density": density,
        "phi": phi, "L": L, "Lz": lz, "cells": cells, "deltaT": delta_t,
        "endTime": end_time, "writeInterval": int(write_interval),
        "positions": positions, "U": U, "omega": omega, "mass": mass, "seed": seed,
    }


def decompose(directory, ranks):
    """Split the case in ``ranks`` slabs across x (decomposePar, simple), the
    initial cloud with it."""
    with open(os.path.join(directory, "system", "decomposeParDict"), "w") as fh:
        fh.write(_BANNER % ("dictionary", "system", "decomposeParDict"))
        fh.write("numberOfSubdomains %d;\nmethod simple;\n"
                 "coeffs\n{\n    n (%d 1 1);\n}\n" % (ranks, ranks))
        fh.write(_FOOT)
    _run(directory, ["decomposePar", "-force"], "decomposePar")
    # decomposePar writes the processors' clouds as barycentric coordinates
    # but copies the cloudProperties that announced global positions
    for proc in range(ranks):
        props = os.path.join(directory, "processor%d" % proc, "0", "uniform",
                             "lagrangian", "kinematicCloud", "cloudProperties")
        _set_entries(props, {"geometry": "coordinates"})


def _run(directory, command, name, timeout=600):
    log = os.path.join(directory, "log." + name)
    with open(log, "w") as fh:
        rc = subprocess.call(command + ["-case", directory], stdout=fh,
                             stderr=subprocess.STDOUT, timeout=timeout)
    if rc != 0:
        with open(log) as fh:
            tail = "".join(fh.readlines()[-30:])
        raise RuntimeError("%s failed (exit %d) in %s:\n%s" % (name, rc, directory, tail))


def run_case(directory, solver="icoUncoupledKinematicParcelFoam", timeout=600, ranks=1):
    """Run blockMesh and the solver in ``directory``, logs in log.<application>;
    with ranks > 1 decomposed (decompose), by mpirun, then reconstructPar.

    Needs the OpenFOAM environment (source scripts/env.sh). Raises
    RuntimeError, with the log's tail, when an application fails.
    """
    _run(directory, ["blockMesh"], "blockMesh", timeout)
    if ranks == 1:
        _run(directory, [solver], solver, timeout)
        return
    decompose(directory, ranks)
    _run(directory, ["mpirun", "-np", str(ranks), solver, "-parallel"], solver, timeout)
    _run(directory, ["reconstructPar"], "reconstructPar", timeout)


def main(argv=None):
    """Command line: write (and with --run, run) a hard-disk gas case."""
    p = argparse.ArgumentParser(description=__doc__,
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("directory")
    p.add_argument("--n", type=int, default=400)
    p.add_argument("--diameter", type=float, default=10e-6)
    p.add_argument("--density", type=float, default=2200.0)
    p.add_argument("--phi", type=float, default=0.2)
    p.add_argument("--u-scale", type=float, default=0.05)
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--end-time", type=float, default=None)
    p.add_argument("--delta-t", type=float, default=None)
    p.add_argument("--write-interval", type=int, default=None, help="in time steps")
    p.add_argument("--cells", type=int, default=None, help="cells per side")
    p.add_argument("--overwrite", action="store_true")
    p.add_argument("--run", action="store_true", help="run blockMesh and the solver")
    a = p.parse_args(argv)
    try:
        gas = make_case(a.directory, n=a.n, diameter=a.diameter, density=a.density,
                        phi=a.phi, u_scale=a.u_scale, seed=a.seed, end_time=a.end_time,
                        delta_t=a.delta_t, write_interval=a.write_interval,
                        cells=a.cells, overwrite=a.overwrite)
    except GasError as err:
        print("hard_disk_gas.py: error: %s" % err, file=sys.stderr)
        return 2
    print("%s: N = %d, L = %.6g m, %d x %d cells, deltaT = %.6g s, endTime = %.6g s"
          % (gas["directory"], gas["n"], gas["L"], gas["cells"], gas["cells"],
             gas["deltaT"], gas["endTime"]))
    if a.run:
        run_case(a.directory)
    return 0


if __name__ == "__main__":
    sys.exit(main())
