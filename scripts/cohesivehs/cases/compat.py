"""OpenFOAM's colliding-cloud tutorials with collisionModel cohesiveHardSphere:
the compatibility suite's cases (doc/compatibility.md).

The tutorials come from Debian's openfoam-examples package (EXAMPLES):
the hopper (hopperInitialState, which packs 3300 spheres of 6 mm from a
lattice, and hopperEmptying, which empties that packing through an outlet),
mixerVesselAMI2D (icoUncoupledKinematicParcelDyMFoam, a rotating AMI mesh)
and DPMFoam's Goldschmidt (a fluidised column of 24 750 spheres of 2.5 mm).
copy_tutorial() copies one, gunzipping its .gz files and making the mixer's
blockMeshDict from its m4 file; use_hard_sphere() swaps pairCollision for
the hard sphere with the tutorial's own coefficients (coefficients()): the
dashpot's damping alpha of pairSpringSliderDashpot and of the wall model
becomes a restitution e through the Tsuji contact law integrated
(soft_sphere.restitution_for_alpha), its mu the friction f, the walls
without cohesion or deposition; limit_steps() bounds a run; run() runs
it, serially or decomposed as the tutorial is, with a wall-time bound;
books() compares the parcel count the tracking reports with the model's
counters.

    from cohesivehs.cases import compat
    case = compat.prepare("hopperInitialState", "/tmp/hopper", steps=100)
    compat.run(case)
    print(compat.books(case), compat.verdict(case))

Needs the OpenFOAM environment (source scripts/env.sh) to run.
"""
import gzip
import os
import re
import shutil
import subprocess
import time

from .. import readers
from ..foamfile import exact, replace_entries, replace_one
from ..run import mpirun, run_application
from ..theory import soft_sphere

EXAMPLES = "/usr/share/doc/openfoam-examples/examples/lagrangian"
CLOUD = "kinematicCloud"
LIBS = 'libs            ("libcohesiveHardSphere.so");'

# name: (folder below EXAMPLES, solver, ranks of the tutorial's decomposition)
TUTORIALS = {
    "hopperInitialState": ("icoUncoupledKinematicParcelFoam/hopper/hopperInitialState",
                           "icoUncoupledKinematicParcelFoam", 4),
    "hopperEmptying": ("icoUncoupledKinematicParcelFoam/hopper/hopperEmptying",
                       "icoUncoupledKinematicParcelFoam", 4),
    "mixerVesselAMI2D": ("icoUncoupledKinematicParcelDyMFoam/mixerVesselAMI2D",
                         "icoUncoupledKinematicParcelDyMFoam", 1),
    "Goldschmidt": ("DPMFoam/Goldschmidt", "DPMFoam", 6),
}

# The model's refusal of a moving mesh (WallFaces), said at its first step
MOVING_MESH = "moves: collisionModel cohesiveHardSphere takes its wall faces where they start"


class CompatError(RuntimeError):
    """A tutorial that is missing or whose dictionaries are not as expected."""


def source(name):
    """The folder of tutorial ``name`` in the openfoam-examples package."""
    if name not in TUTORIALS:
        raise CompatError("no tutorial %r: one of %s" % (name, ", ".join(TUTORIALS)))
    path = os.path.join(EXAMPLES, TUTORIALS[name][0])
    if not os.path.isdir(path):
        raise CompatError("%s is missing: install Debian's openfoam-examples "
                          "(scripts/setup.sh does)" % path)
    return path


def copy_tutorial(name, directory):
    """Copy tutorial ``name`` to ``directory`` (replaced), its .gz files
    gunzipped, 0.orig copied to 0 where there is no 0 (as the Allrun's
    restore0Dir), the mixer's system/blockMeshDict made by m4 (its Allrun)."""
    src = source(name)
    if os.path.exists(directory):
        shutil.rmtree(directory)
    for root, _, files in os.walk(src):
        dest = os.path.join(directory, os.path.relpath(root, src))
        os.makedirs(dest, exist_ok=True)
        for f in files:
            if f.endswith(".gz"):
                with gzip.open(os.path.join(root, f)) as fin, \
                        open(os.path.join(dest, f[:-3]), "wb") as fout:
                    shutil.copyfileobj(fin, fout)
            else:
                shutil.copy(os.path.join(root, f), os.path.join(dest, f))
    zero, orig = os.path.join(directory, "0"), os.path.join(directory, "0.orig")
    if os.path.isdir(orig) and not os.path.isdir(zero):
        shutil.copytree(orig, zero)
    m4 = os.path.join(directory, "system", "blockMeshDict.m4")
    if os.path.isfile(m4):
        with open(m4[:-3], "w") as fh:
            subprocess.run(["m4", m4], stdout=fh, check=True)
    return directory


def _props_path(directory):
    return os.path.join(directory, "constant", "kinematicCloudProperties")


def _read(path):
    with open(path) as fh:
        return fh.read()


def _write(path, text):
    with open(path, "w") as fh:
        fh.write(text)


def block(text, name):
    """(start, end, body) of the dictionary ``name { ... }`` in ``text``
    (its first, nested braces matched; end past a ';' after it), or None."""
    m = re.search(r"(?m)^[ \t]*%s\s*\{" % re.escape(name), text)
    if m is None:
        return None
    depth, i = 0, m.end() - 1
    while True:
        if text[i] == "{":
            depth += 1
        elif text[i] == "}":
            depth -= 1
            if depth == 0:
                break
        i += 1
    end = i + 1
    tail = re.match(r"[ \t]*;?[ \t]*\n?", text[end:])
    return m.start(), end + tail.end(), text[m.end():i]


def _scalar(body, key, where):
    m = re.search(r"(?m)^\s*%s\s+([-+0-9.eE]+)\s*;" % re.escape(key), body)
    if m is None:
        raise CompatError("no %s in %s" % (key, where))
    return float(m.group(1))


def _law(body, where):
    """(alpha, mu) of a spring-slider-dashpot dictionary as e, f."""
    return (soft_sphere.restitution_for_alpha(_scalar(body, "alpha", where)),
            _scalar(body, "mu", where))


def coefficients(text):
    """The tutorial's pairSpringSliderDashpot and wall model as the hard
    sphere's: {"e", "f", "alpha", "mu", "walls": {"e", "f", "alpha", "mu",
    "patches": {patch: {...}}}} from the kinematicCloudProperties text
    (wallSpringSliderDashpot: one law; wallLocalSpringSliderDashpot: one a
    patch, the first the walls' law, the others overrides where they differ)."""
    pair = block(text, "pairSpringSliderDashpotCoeffs")
    if pair is None:
        raise CompatError("no pairSpringSliderDashpotCoeffs: not a colliding tutorial")
    alpha, mu = _scalar(pair[2], "alpha", "pair"), _scalar(pair[2], "mu", "pair")
    out = {"alpha": alpha, "mu": mu, "e": soft_sphere.restitution_for_alpha(alpha), "f": mu}
    single = block(text, "wallSpringSliderDashpotCoeffs")
    local = block(text, "wallLocalSpringSliderDashpotCoeffs")
    if single is not None:
        laws = {None: single[2]}
    elif local is not None:
        # its sub-dictionaries are named after the wall patches
        laws = {m.group(1): block(local[2], m.group(1))[2]
                for m in re.finditer(r"(?m)^[ \t]*(\w+)\s*\{", local[2])}
    else:
        raise CompatError("no wallSpringSliderDashpot or wallLocalSpringSliderDashpot")
    rows = {}
    for patch, body in laws.items():
        a, f = _scalar(body, "alpha", "wall %s" % patch), _scalar(body, "mu", "wall %s" % patch)
        rows[patch] = {"alpha": a, "mu": f, "e": soft_sphere.restitution_for_alpha(a), "f": f}
    first = next(iter(rows.values()))
    out["walls"] = dict(first, patches={
        p: {k: v for k, v in r.items() if k in ("e", "f") and v != first[k]}
        for p, r in list(rows.items())[1:] if (r["e"], r["f"]) != (first["e"], first["f"])})
    return out


def hard_sphere_block(coeffs, on_invalid_scene="warn"):
    """collisionModel cohesiveHardSphere and its coefficients (from
    coefficients()): no cohesion, no agglomeration, walls that neither hold
    nor collect (cohesion none, deposition off, smooth)."""
    w = coeffs["walls"]
    patches = "".join("                %s { %s }\n" % (p, " ".join(
        "%s %s;" % (k, exact(v)) for k, v in sorted(o.items())))
        for p, o in w["patches"].items())
    return ("collisionModel cohesiveHardSphere;\n\n"
            "    cohesiveHardSphereCoeffs\n    {\n"
            "        e                   %s;   // pairSpringSliderDashpot alpha %g\n"
            "        f                   %s;\n"
            "        tangentialCriterion paper;\n"
            "        agglomerateInertia  paper;\n"
            "        agglomeration       off;\n"
            "        cohesion            none;\n"
            "        onInvalidScene      %s;\n"
            "        walls\n        {\n"
            "            e %s; f %s; cohesion none; deposition off; roughness 0;\n"
            "%s"
            "        }\n    }\n"
            % (exact(coeffs["e"]), coeffs["alpha"], exact(coeffs["f"]), on_invalid_scene,
               exact(w["e"]), exact(w["f"]),
               ("            patches\n            {\n%s            }\n" % patches)
               if patches else ""))


def _load_library(directory):
    control = os.path.join(directory, "system", "controlDict")
    text = _read(control)
    if "libcohesiveHardSphere.so" not in text:
        text = replace_one(r"(?m)^(application\s+[^;]+;\n)", r"\1\n" + LIBS + "\n", text,
                           "application line")
    _write(control, text)


def one_particle_per_parcel(text):
    """The kinematicCloudProperties text with every injection's
    parcelBasisType fixed and nParticle 1 (the hard sphere's requirement;
    the four tutorials have them already), and the changes made."""
    changes = []
    for key, value in (("parcelBasisType", "fixed"), ("nParticle", "1")):
        for m in re.finditer(r"(?m)^\s*%s\s+([^;]+);" % key, text):
            if m.group(1).strip() != value:
                changes.append("%s %s -> %s" % (key, m.group(1).strip(), value))
        text = re.sub(r"(?m)^(\s*%s\s+)[^;]+;" % key, r"\g<1>%s;" % value, text)
    return text, changes


def use_hard_sphere(directory, on_invalid_scene="warn"):
    """Swap the copied tutorial's pairCollision for cohesiveHardSphere with
    its own coefficients and its patch interaction for the hand-off
    (patchInteractionModel cohesiveHardSphere); load the library. Returns
    the coefficients() and the changes one_particle_per_parcel made."""
    path = _props_path(directory)
    text = _read(path)
    coeffs = coefficients(text)
    start, end, _ = block(text, "pairCollisionCoeffs")
    text = text[:start] + text[end:]
    text = replace_one(r"(?m)^([ \t]*)collisionModel\s+pairCollision;",
                       lambda m: m.group(1) + hard_sphere_block(coeffs, on_invalid_scene)
                       .rstrip("\n"), text, "collisionModel pairCollision line")
    text = replace_one(r"(?m)^([ \t]*patchInteractionModel\s+)\w+;",
                       r"\1cohesiveHardSphere;", text, "patchInteractionModel line")
    text, changes = one_particle_per_parcel(text)
    _write(path, text)
    _load_library(directory)
    return coeffs, changes


def limit_steps(directory, steps):
    """Run ``steps`` steps of the tutorial's deltaT from its start, written
    once at the end, in ASCII (the readers') and in full precision (the
    tutorials' writePrecision 6 moves touching spheres into each other for
    the run that starts from the write, hopperEmptying). Returns (deltaT,
    endTime)."""
    control = os.path.join(directory, "system", "controlDict")
    text = _read(control)
    dt = float(re.search(r"(?m)^deltaT\s+([^;]+);", text).group(1))
    t0 = float(re.search(r"(?m)^startTime\s+([^;]+);", text).group(1))
    end = t0 + steps * dt
    text = replace_entries(text, {
        "endTime": "%.12g" % end, "writeControl": "timeStep",
        "writeInterval": str(steps), "writeFormat": "ascii", "startFrom": "startTime",
        "writePrecision": "17"},
        where=control)
    _write(control, text)
    return dt, end


def decompose(directory, ranks, n=None):
    """decomposePar with the tutorial's own decomposeParDict, at ``ranks``
    (its numberOfSubdomains) by its method simple, or in ``ranks`` by ``n``
    (a b c) subdomains instead of its own."""
    path = os.path.join(directory, "system", "decomposeParDict")
    text = _read(path)
    if n is not None:
        if n[0] * n[1] * n[2] != ranks:
            raise CompatError("n = %s does not split the case in %d" % (n, ranks))
        text = replace_one(r"(?m)^(\s*n\s+)\([^)]*\);", r"\g<1>(%d %d %d);" % tuple(n), text,
                           "n of the simple decomposition")
        text = replace_entries(text, {"numberOfSubdomains": str(ranks)}, where=path)
        _write(path, text)
    if int(re.search(r"(?m)^numberOfSubdomains\s+(\d+);", text).group(1)) != ranks:
        raise CompatError("%s decomposes otherwise than in %d" % (path, ranks))
    run_application(directory, ["decomposePar", "-force"], "decomposePar")


def prepare(name, directory, steps, on_invalid_scene="warn", model="cohesiveHardSphere",
            packed=None):
    """Copy tutorial ``name`` to ``directory`` for ``steps`` steps with
    ``model`` (cohesiveHardSphere, or the tutorial's own pairCollision).
    hopperEmptying starts from ``packed``, a run hopperInitialState case
    (reconstructed) whose latest time mapFields maps, as its Allrun does.
    Returns a dict: name, directory, solver, ranks, steps, deltaT, endTime,
    coeffs, changes, model."""
    copy_tutorial(name, directory)
    _, solver, ranks = TUTORIALS[name]
    coeffs, changes = (use_hard_sphere(directory, on_invalid_scene)
                       if model == "cohesiveHardSphere" else (None, []))
    run_application(directory, ["blockMesh"], "blockMesh")
    if name == "hopperEmptying":
        if packed is None:
            raise CompatError("hopperEmptying starts from a run hopperInitialState: packed")
        run_application(directory, ["mapFields", packed, "-sourceTime", "latestTime"],
                        "mapFields")
        start = max(readers.cloud_times(directory, CLOUD), key=readers.time_value)
        control = os.path.join(directory, "system", "controlDict")
        _write(control, replace_entries(_read(control), {"startTime": start}, where=control))
    dt, end = limit_steps(directory, steps)
    return {"name": name, "directory": directory, "solver": solver, "ranks": ranks,
            "steps": steps, "deltaT": dt, "endTime": end, "coeffs": coeffs,
            "changes": changes, "model": model}


def run(case, ranks=1, timeout=300, n=None, reconstruct=True):
    """Run the case's solver, serially or decomposed on ``ranks`` (the
    tutorial's decomposition, or ``n`` subdomains along x, y, z) by mpirun,
    killed after ``timeout`` s (a hang is a RuntimeError like a failure);
    reconstructPar after a decomposed run. Returns the wall time [s]."""
    d, solver = case["directory"], case["solver"]
    t = time.time()
    if ranks == 1:
        run_application(d, [solver], solver, timeout)
    else:
        decompose(d, ranks, n)
        run_application(d, mpirun(ranks) + [solver, "-parallel"], solver, timeout)
        if reconstruct:
            run_application(d, ["reconstructPar"], "reconstructPar", timeout)
    return time.time() - t


def log_text(case):
    return _read(os.path.join(case["directory"], "log." + case["solver"]))


def tracked_parcels(log):
    """The tracking's parcel count at the end of each step of a solver log
    ("Current number of parcels"; summed over processors by OpenFOAM)."""
    counts, last = [], None
    for line in log.splitlines():
        if line.startswith("Time = "):
            if last is not None:
                counts.append(last)
            last = None
        m = re.match(r"\s*Current number of parcels\s*=\s*(\d+)", line)
        if m:
            last = int(m.group(1))
    if last is not None:
        counts.append(last)
    return counts


def books(case):
    """The parcel books of a run: {"tracked": the tracking's counts per
    step, "counted": collisions.dat's parcels per step, "collisions",
    "wallCollisions", "agglomerations" at the end}."""
    c = readers.read_collisions(case["directory"], CLOUD)
    return {"tracked": tracked_parcels(log_text(case)),
            "counted": [int(round(p)) for p in c["parcels"]],
            "collisions": int(c["collisions"][-1]),
            "wallCollisions": int(c["wallCollisions"][-1]),
            "agglomerations": int(c["agglomerations"][-1])}


def verdict(case):
    """The scene report's verdict: its measured block (contactOverFreeTime,
    cappedContacts, contactVerdictStep, collapseStep, ...) and the model it
    recommends: "soft sphere" where a soft-sphere verdict held, else
    "hard sphere"."""
    _, measured = readers.read_scene(case["directory"], CLOUD)
    soft = measured["contactVerdictStep"] >= 0 or measured["collapseStep"] >= 0
    return dict(measured, recommends="soft sphere (pairCollision)" if soft
                else "hard sphere (cohesiveHardSphere)")
