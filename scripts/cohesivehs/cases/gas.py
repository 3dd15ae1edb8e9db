"""Periodic 2-D hard-disk gas cases for icoUncoupledKinematicParcelFoam.

make_case() copies the package's template templates/hardDiskGas (a box that
is cyclic in x and in y, one cell thick with empty front and back, no walls,
no fluid force, g = 0) to a directory and writes N equal spheres in its
mid-plane: random non-overlapping positions (random sequential placement,
overlaps checked with the periodic images) and random Maxwellian velocities
in x-y (zero total momentum, no z velocity), one particle per parcel.

Variants (make_case arguments): ``walls=True`` makes the y-ends (patches
bottom, top) walls instead of a cyclic pair, still periodic in x, with the
particles placed a radius (plus min_gap) clear of them; ``dims=3`` makes a
3-D periodic box of several cells in z as in x and y (patches back and
front a third cyclic pair instead of empty), spheres placed and moving in
3-D. The two combine. decompose() / run_case(ranks=...) split a case by
decomposePar's simple, hierarchical or scotch method.

The parcels are not injected: they are written as the cloud's initial state
in 0/lagrangian/kinematicCloud/, in the pre-v1706 "positions" format
"(x y z) -1" (OpenFOAM finds the cell) with every field a CollidingParcel
reads, and 0/uniform/lagrangian/kinematicCloud/cloudProperties carries the
particle count (so that parcels made later, e.g. agglomerates, get new
origIds). That way the parcels are exactly at the given positions with the
given velocities at t = 0. (v1912's injection moves a parcel injected in a
step over that step twice, once when injected and once with the cloud;
cohesiveHardSphere undoes the second move, which other collision models
do not, and KinematicLookupTableInjection spreads its parcels over the
injection interval.)

    from cohesivehs.cases import gas
    g = gas.make_case("/tmp/gas", n=400, phi=0.2, seed=1)
    gas.run_case(g["directory"])        # blockMesh + the solver

gas_case() makes the benchmark's gas: of any size (tiles of a base gas),
with collisionModel none, cohesiveHardSphere, or pairCollision (the soft
sphere or pairModel hertzDMT). scripts/hardDiskGas.py makes a gas from the
shell (--help). run_case needs the OpenFOAM environment (source
scripts/env.sh).
"""

import math
import os
import re
import shutil

import numpy as np

from ..foamfile import FOOTER, exact, header, replace_entries, set_entries, vector
from ..materials import D, E, RHO
from ..paths import template
from ..run import mpirun, run_application
from .models import (E_SOFT, hard_coeffs, hertz_dmt_block, soft_block, use_cohesive_hard_sphere,
                     use_collision_model, with_contact_counter, with_young)

TEMPLATE = template("hardDiskGas")
CLOUD = "kinematicCloud"


class GasError(ValueError):
    """Bad parameters, or a packing that random placement cannot reach."""


def box_side(n, diameter, phi, dims=2):
    """Side L [m] of the square box in which n disks of ``diameter`` cover
    area fraction phi (dims 2), or of the cube in which n spheres fill
    volume fraction phi (dims 3)."""
    if dims == 3:
        return (n * math.pi * diameter ** 3 / 6.0 / phi) ** (1.0 / 3.0)
    return math.sqrt(n * math.pi * diameter ** 2 / 4.0 / phi)


def place_spheres(n, diameter, box, rng, min_gap=0.0, periodic=None, max_tries=1000):
    """Random sequential placement of n spheres in a box of sides ``box``
    (2 or 3 of them), periodic along the axes where ``periodic`` (default:
    all) is true and bounded by walls at 0 and the side along the others.

    Returns an (n, len(box)) array of centres in the box, every pair of
    which is more than ``diameter + min_gap`` apart (with the periodic
    images, minimum image, along the periodic axes); along a bounded axis
    every centre is at least ``diameter / 2 + min_gap`` from both ends.
    Each sphere gets up to ``max_tries`` uniform candidates; GasError if one
    finds no room.
    """
    box = np.asarray(box, float)
    k = len(box)
    periodic = np.ones(k, bool) if periodic is None else np.asarray(periodic, bool)
    if periodic.shape != (k,):
        raise GasError("periodic needs one flag per side of the box")
    clear = 0.5 * diameter + min_gap
    lo = np.where(periodic, 0.0, clear)
    hi = np.where(periodic, box, box - clear)
    if np.any(periodic & (box <= diameter + min_gap)) or np.any(hi <= lo):
        raise GasError("box %s too small for spheres of %g"
                       % (" x ".join("%g" % x for x in box), diameter))
    span = hi - lo
    dmin2 = (diameter + min_gap) ** 2
    every = bool(periodic.all())
    per = box[periodic]
    placed = np.empty((n, k))
    for i in range(n):
        for _ in range(max_tries):
            c = lo + rng.random(k) * span
            if i == 0:
                break
            dx = placed[:i] - c
            if every:
                dx -= box * np.round(dx / box)
            else:
                dx[:, periodic] -= per * np.round(dx[:, periodic] / per)
            if np.min(np.einsum("ij,ij->i", dx, dx)) > dmin2:
                break
        else:
            raise GasError(
                "no room for sphere %d of %d after %d tries: lower phi or N"
                % (i + 1, n, max_tries)
            )
        placed[i] = c
    return placed


def place_disks(n, diameter, lx, ly, rng, min_gap=0.0, max_tries=1000, periodic=(True, True)):
    """Random sequential placement of n disks in a periodic lx x ly box.

    Returns an (n, 2) array of centres in [0, lx) x [0, ly), every pair of
    which, with the periodic images (minimum image), is more than
    ``diameter + min_gap`` apart. Each disk gets up to ``max_tries``
    uniform candidates; GasError if one finds no room (random sequential
    placement jams near phi = 0.547; it is quick up to about phi = 0.35).
    ``periodic``: (x, y) flags; an axis that is not periodic has walls at
    its ends (place_spheres).
    """
    return place_spheres(n, diameter, (lx, ly), rng, min_gap=min_gap, periodic=periodic,
                         max_tries=max_tries)


def maxwell_velocities(n, u_scale, rng, exact=True, dims=2):
    """Random Maxwellian velocities, (n, dims), zero mean (dims 2: in x-y).

    Each component is normal with standard deviation ``u_scale``
    (u_scale^2 = kT/m); the mean is removed. With ``exact`` the result is
    rescaled so that the sum of |u|^2 is exactly dims n u_scale^2 (n >= 2).
    """
    u = rng.normal(0.0, u_scale, size=(n, dims))
    u -= u.mean(axis=0)
    if exact and n > 1 and u_scale > 0:
        u *= math.sqrt(dims * n * u_scale ** 2 / np.sum(u * u))
    return u


def _write_list(case, name, cls, items):
    """Write 0/lagrangian/<cloud>/<name>, one item string per line."""
    loc = os.path.join("0", "lagrangian", CLOUD)
    path = os.path.join(case, loc, name)
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, "w") as fh:
        fh.write(header(cls, loc, name) + "\n")
        fh.write("%d\n(\n" % len(items))
        for item in items:
            fh.write(item + "\n")
        fh.write(")\n" + FOOTER)


def number_parcels(case, orig_proc, orig_id):
    """Rewrite the keys (origProcId, origId) of the initial cloud's parcels,
    as the processors that injected them would have numbered them."""
    _write_list(case, "origProcId", "labelField", [str(int(p)) for p in orig_proc])
    _write_list(case, "origId", "labelField", [str(int(i)) for i in orig_id])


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
                ["%s -1" % vector(p) for p in positions])
    _write_list(case, "origProcId", "labelField", ["0"] * n)
    _write_list(case, "origId", "labelField", [str(i) for i in range(n)])
    _write_list(case, "active", "labelField", ["1"] * n)
    _write_list(case, "typeId", "labelField", ["-1"] * n)
    _write_list(case, "nParticle", "scalarField", ["1"] * n)
    _write_list(case, "d", "scalarField", [exact(x) for x in d])
    _write_list(case, "dTarget", "scalarField", ["0"] * n)
    _write_list(case, "U", "vectorField", [vector(u) for u in U])
    _write_list(case, "rho", "scalarField", [exact(x) for x in rho])
    _write_list(case, "age", "scalarField", ["0"] * n)
    _write_list(case, "tTurb", "scalarField", ["0"] * n)
    _write_list(case, "UTurb", "vectorField", zero_v)
    _write_list(case, "f", "vectorField", zero_v)
    _write_list(case, "angularMomentum", "vectorField", [vector(a) for a in am])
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
        fh.write(header("dictionary", loc, "cloudProperties") + "\n")
        fh.write("geometry        positions;\n\nprocessor0\n{\n"
                 "    particleCount   %d;\n}\n" % n)
        fh.write(FOOTER)


def _patch_block(text, name):
    """The match of the patch block ``name { ... }`` (no nested braces) in
    a blockMeshDict or field file text."""
    m = re.search(r"(?m)^([ \t]*)%s\s*\{[^{}]*\}" % re.escape(name), text)
    if m is None:
        raise RuntimeError("no patch block '%s' to rewrite" % name)
    return m


def _patch_faces(block):
    """The face vertex lists "(a b c d)" of a blockMeshDict patch block."""
    m = re.search(r"faces\s*\((.*)\)\s*;", block, re.S)
    if m is None:
        raise RuntimeError("no faces in the patch block %r" % block)
    return re.findall(r"\(\s*\d+\s+\d+\s+\d+\s+\d+\s*\)", m.group(1))


def _rewrite_mesh(directory, walls, dims, L, cells):
    """Rewrite system/blockMeshDict and 0.orig/U of a copied template: with
    ``walls`` the patches bottom and top become walls (noSlip), with
    ``walls="box"`` left and right too, with dims 3
    the block gets ``cells`` cells in z and frontAndBack becomes the cyclic
    pair back (z = 0) and front (z = Lz = L)."""
    path = os.path.join(directory, "system", "blockMeshDict")
    with open(path) as fh:
        text = fh.read()
    ufile = os.path.join(directory, "0.orig", "U")
    with open(ufile) as fh:
        utext = fh.read()
    if walls:
        for name in ("bottom", "top") + (("left", "right") if walls == "box" else ()):
            m = _patch_block(text, name)
            ind = m.group(1)
            faces = " ".join(_patch_faces(m.group(0)))
            text = text[:m.start()] + (
                "%s%s\n%s{\n%s    type            wall;\n%s    faces           (%s);\n%s}"
                % (ind, name, ind, ind, ind, faces, ind)) + text[m.end():]
            m = _patch_block(utext, name)
            ind = m.group(1)
            utext = utext[:m.start()] + (
                "%s%s\n%s{\n%s    type            noSlip;\n%s}"
                % (ind, name, ind, ind, ind)) + utext[m.end():]
    if dims == 3:
        text, count = re.subn(r"\(\s*\$nx\s+\$ny\s+1\s*\)", "($nx $ny %d)" % cells, text)
        if count != 1:
            raise RuntimeError("%s: no block of ($nx $ny 1) cells" % path)
        m = _patch_block(text, "frontAndBack")
        ind = m.group(1)
        back, front = _patch_faces(m.group(0))
        pair = []
        for name, other, face, sign in (("back", "front", back, ""), ("front", "back", front, "-")):
            pair.append(
                "%s%s\n%s{\n%s    type            cyclic;\n%s    neighbourPatch  %s;\n"
                "%s    transform       translational;\n%s    separationVector (0 0 %s);\n"
                "%s    faces           (%s);\n%s}"
                % (ind, name, ind, ind, ind, other, ind, ind,
                   exact(L) if not sign else exact(-L), ind, face, ind))
        text = text[:m.start()] + "\n".join(pair) + text[m.end():]
        m = _patch_block(utext, "frontAndBack")
        ind = m.group(1)
        utext = utext[:m.start()] + "\n".join(
            "%s%s\n%s{\n%s    type            cyclic;\n%s}" % (ind, name, ind, ind, ind)
            for name in ("back", "front")) + utext[m.end():]
    with open(path, "w") as fh:
        fh.write(text)
    with open(ufile, "w") as fh:
        fh.write(utext)


def make_case(directory, n=400, diameter=D, density=RHO, phi=0.2,
              u_scale=0.05, seed=0, end_time=None, delta_t=None,
              write_interval=None, cells=None, omega_scale=0.0, min_gap=0.0,
              exact_temperature=True, overwrite=False, template=TEMPLATE,
              coeffs=None, walls=False, dims=2):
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
    - walls: the y-ends (patches bottom at y = 0, top at y = L) are walls
      instead of a cyclic pair (the box stays periodic in x, and in z with
      dims 3); the centres are then at least d/2 + min_gap from both walls,
      and periodic images are checked along x (and z) only; walls="box"
      makes the x-ends (left at x = 0, right at x = L) walls too;
    - dims: 2 (the template's one-cell-thick box, disks in its mid-plane,
      phi an area fraction) or 3 (a cube of side L, cyclic in z too with
      ``cells`` cells in z, spheres placed and moving in 3-D, phi the volume
      fraction n pi d^3 / 6 / L^3; omega_scale spins about all three axes).

    Writes 0/U (from 0.orig), 0/lagrangian/kinematicCloud/ (write_cloud)
    and sets the box and the times in system/blockMeshDict and
    system/controlDict; the mesh is not made (run_case does that). Returns a
    dict: directory, n, diameter, density, phi, L, Lz (L with dims 3),
    cells, deltaT, endTime, writeInterval (steps), positions (n, 3), U
    (n, 3), omega (n, 3), mass (of one particle), seed, dims, walls.
    """
    if n < 1 or diameter <= 0 or density <= 0 or not 0 < phi < 0.9:
        raise GasError("need n >= 1, diameter > 0, density > 0, 0 < phi < 0.9")
    if u_scale < 0 or omega_scale < 0:
        raise GasError("u_scale and omega_scale must be >= 0")
    if dims not in (2, 3):
        raise GasError("dims must be 2 or 3, not %r" % (dims,))
    if os.path.exists(directory):
        if not overwrite:
            raise GasError("%s exists (overwrite=True replaces it)" % directory)
        shutil.rmtree(directory)
    shutil.copytree(template, directory)

    L = box_side(n, diameter, phi, dims)
    if cells is None:
        cells = max(3, int(L // (2.5 * diameter)))
    lz = L / cells if dims == 2 else L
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
    periodic = [walls != "box", not walls] + ([True] if dims == 3 else [])
    x = place_spheres(n, diameter, [L] * dims, rng, min_gap=min_gap, periodic=periodic)
    u = maxwell_velocities(n, u_scale, rng, exact=exact_temperature, dims=dims)
    if dims == 2:
        positions = np.column_stack([x, np.full(n, 0.5 * lz)])
        U = np.column_stack([u, np.zeros(n)])
    else:
        positions, U = x, u
    mass = density * math.pi * diameter ** 3 / 6.0
    omega = np.zeros((n, 3))
    if omega_scale > 0:
        if dims == 2:
            omega[:, 2] = rng.normal(0.0, omega_scale, size=n)
        else:
            omega = rng.normal(0.0, omega_scale, size=(n, 3))
    angular_momentum = 0.1 * mass * diameter ** 2 * omega

    set_entries(os.path.join(directory, "system", "blockMeshDict"), {
        "Lx": exact(L), "Ly": exact(L), "Lz": exact(lz),
        "nx": str(cells), "ny": str(cells), "mLx": exact(-L), "mLy": exact(-L),
    })
    if walls or dims == 3:
        _rewrite_mesh(directory, walls, dims, L, cells)
    set_entries(os.path.join(directory, "system", "controlDict"), {
        "endTime": exact(end_time), "deltaT": exact(delta_t),
        "writeInterval": str(int(write_interval)),
    })
    props = os.path.join(directory, "constant", "kinematicCloudProperties")
    with open(props) as fh:
        text = fh.read()
    text = replace_entries(text, {"rho0": exact(density)}, indented=True, where=props)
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
        "dims": dims, "walls": bool(walls),
    }


METHODS = ("simple", "hierarchical", "scotch", "manual")


def cell_indices(gas):
    """(i, j, k) block indices of the cells of a make_case mesh, (nCells, 3),
    in blockMesh's order (i fastest): cell c is at i = c % nx, ..."""
    nz = gas["cells"] if gas.get("dims", 2) == 3 else 1
    c = gas["cells"]
    k, j, i = np.meshgrid(np.arange(nz), np.arange(c), np.arange(c), indexing="ij")
    return np.column_stack([i.ravel(), j.ravel(), k.ravel()])


def decompose(directory, ranks, method="simple", n=None, cell_ranks=None):
    """Split the case in ``ranks`` subdomains by decomposePar, the initial
    cloud with it: ``method`` simple (n = (a b c) subdomains along x, y, z,
    default (ranks 1 1): slabs across x), hierarchical (n likewise, order
    xyz), scotch (n unused; needs an OpenFOAM built with scotch: Debian's
    libscotchDecomp is a stub that stops decomposePar) or manual
    (``cell_ranks``, the rank of every cell in the mesh's order, written to
    constant/cellDecomposition)."""
    if method not in METHODS:
        raise GasError("method must be one of %s, not %r" % (", ".join(METHODS), method))
    lines = ["numberOfSubdomains %d;" % ranks, "method %s;" % method]
    if method in ("simple", "hierarchical"):
        n = (ranks, 1, 1) if n is None else tuple(int(k) for k in n)
        if len(n) != 3 or min(n) < 1 or n[0] * n[1] * n[2] != ranks:
            raise GasError("n = %s does not split the case in %d" % (n, ranks))
        lines += ["coeffs", "{", "    n (%d %d %d);" % n]
        if method == "hierarchical":
            lines.append("    order xyz;")
        lines.append("}")
    elif method == "manual":
        if cell_ranks is None:
            raise GasError("method manual needs cell_ranks")
        cell_ranks = np.asarray(cell_ranks, int)
        if cell_ranks.min() < 0 or cell_ranks.max() >= ranks \
                or len(np.unique(cell_ranks)) != ranks:
            raise GasError("cell_ranks must use every rank 0..%d" % (ranks - 1))
        loc = "constant"
        with open(os.path.join(directory, loc, "cellDecomposition"), "w") as fh:
            fh.write(header("labelList", loc, "cellDecomposition") + "\n")
            fh.write("%d\n(\n%s\n)\n" % (len(cell_ranks),
                                           "\n".join(str(r) for r in cell_ranks)))
            fh.write(FOOTER)
        lines += ["coeffs", "{", '    dataFile "cellDecomposition";', "}"]
    with open(os.path.join(directory, "system", "decomposeParDict"), "w") as fh:
        fh.write(header("dictionary", "system", "decomposeParDict") + "\n")
        fh.write("\n".join(lines) + "\n")
        fh.write(FOOTER)
    run_application(directory, ["decomposePar", "-force"], "decomposePar")
    # decomposePar writes the processors' clouds as barycentric coordinates
    # but copies the cloudProperties that announced global positions (a
    # case whose cloud is all injected has none)
    for proc in range(ranks):
        props = os.path.join(directory, "processor%d" % proc, "0", "uniform",
                             "lagrangian", "kinematicCloud", "cloudProperties")
        if os.path.exists(props):
            set_entries(props, {"geometry": "coordinates"})


def run_case(directory, solver="icoUncoupledKinematicParcelFoam", timeout=600, ranks=1,
             method="simple", n=None, cell_ranks=None):
    """Run blockMesh and the solver in ``directory``, logs in log.<application>;
    with ranks > 1 decomposed (decompose, by ``method``, ``n`` or
    ``cell_ranks``), by mpirun --oversubscribe -np ranks, then reconstructPar.

    Needs the OpenFOAM environment (source scripts/env.sh). Raises
    RuntimeError, with the log's tail, when an application fails.
    """
    run_application(directory, ["blockMesh"], "blockMesh", timeout)
    if ranks == 1:
        run_application(directory, [solver], solver, timeout)
        return
    decompose(directory, ranks, method, n, cell_ranks)
    run_application(directory, mpirun(ranks) + [solver, "-parallel"], solver, timeout)
    run_application(directory, ["reconstructPar"], "reconstructPar", timeout)


def tiles(count):
    """Near-square factors (tx, ty), tx >= ty, of a tile count."""
    ty = max(k for k in range(1, int(math.isqrt(count)) + 1) if count % k == 0)
    return count // ty, ty


def gas_case(directory, n, model, cal=None, resolution=12, steps=50, delta_t=None,
             phi=0.2, u_scale=0.05, seed=1, base=2000, coeffs=None, soft=None,
             young=E):
    """The periodic hard-disk gas (make_case) of n particles,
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
    gas = make_case(directory, n=base, diameter=D, density=RHO, phi=phi,
                        u_scale=u_scale, seed=seed, delta_t=delta_t,
                        end_time=steps * delta_t, write_interval=steps, overwrite=True)
    tx, ty = tiles(n // base)
    if n > base:
        L, cells = gas["L"], gas["cells"]
        shift = np.array([[i * L, j * L, 0.0] for j in range(ty) for i in range(tx)])
        positions = (gas["positions"][None, :, :] + shift[:, None, :]).reshape(-1, 3)
        rng = np.random.default_rng(seed + 1)
        uv = maxwell_velocities(n, u_scale, rng)
        set_entries(os.path.join(directory, "system", "blockMeshDict"), {
            "Lx": repr(tx * L), "Ly": repr(ty * L), "mLx": repr(-tx * L),
            "mLy": repr(-ty * L), "nx": str(tx * cells), "ny": str(ty * cells)})
        write_cloud(directory, positions, np.column_stack([uv, np.zeros(n)]), D, RHO)
    props = os.path.join(directory, "constant", "kinematicCloudProperties")
    with open(props) as fh:
        text = fh.read()
    if model == "cohesiveHardSphere":
        text = use_cohesive_hard_sphere(directory, text, coeffs or hard_coeffs())
    elif model == "pairCollision":
        text = with_contact_counter(with_young(text, E_SOFT))
        text = use_collision_model(directory, text, soft_block(cal, resolution, **(soft or {})))
    elif model == "pairHertzDMT":
        text = with_contact_counter(with_young(text, young))
        text = use_collision_model(directory, text, hertz_dmt_block(young, resolution))
    elif model != "none":
        raise ValueError("unknown model %s" % model)
    with open(props, "w") as fh:
        fh.write(text)
    return {"directory": directory, "n": n, "deltaT": delta_t, "steps": steps,
            "L": (tx * gas["L"], ty * gas["L"])}
