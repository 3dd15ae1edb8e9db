"""What the resume tests of the cloud and parallel tiers share
(cloud/test_resume.py, parallel/test_resume_parallel.py): the gas they
run, a run killed by SIGKILL while it writes, the oracle that tells a torn
write from a whole one (the unbroken run's own files, byte for byte), and
the comparisons of a resumed run with an unbroken one.

The gas: 1000 spheres of 10 um at area fraction 0.25, the paper's
cohesive coefficients, u_scale 3 cm/s, steps of 0.2 d/u_scale, 60 steps,
written every 5 (12 writes of about 30 files each): 1122 collisions and
829 agglomerations, 171 parcels at the end, the same counters at every
step serial and decomposed in 2 and in 4 (2 2 1). Serial it runs in about
a second.
"""
import copy
import os
import signal
import subprocess
import time

import numpy as np

from cohesivehs import foamfile, materials, readers, resume
from cohesivehs.cases import gas as hdg
from cohesivehs.run import mpirun, run_application

from support.cloud import assert_agglomeration_books, counters, set_entry

SOLVER = "icoUncoupledKinematicParcelFoam"
CLOUD = "kinematicCloud"
N, STEPS, EVERY = 1000, 60, 5


def gas(directory, steps=STEPS):
    """The gas (module docstring) with its mesh, not run."""
    coeffs = copy.deepcopy(materials.PAPER_COEFFS)
    u = 0.03
    dt = 0.2 * materials.D / u
    g = hdg.make_case(str(directory), n=N, phi=0.25, u_scale=u, seed=3, coeffs=coeffs,
                      delta_t=dt, end_time=steps * dt, write_interval=EVERY, omega_scale=1000)
    run_application(g["directory"], ["blockMesh"])
    return g


def set_end(g, steps):
    """endTime of the gas's controlDict at ``steps`` steps."""
    set_entry(os.path.join(g["directory"], "system", "controlDict"), "endTime",
              repr(steps * g["deltaT"]))


def decompose_dict(directory, ranks, n, name="decomposeParDict"):
    """A system/<name> of the simple method in n = (a b c)."""
    path = os.path.join(directory, "system", name)
    with open(path, "w") as fh:
        fh.write(foamfile.header("dictionary", "system", name))
        fh.write("\nnumberOfSubdomains %d;\nmethod simple;\ncoeffs\n{\n    n (%d %d %d);\n}\n"
                 % ((ranks,) + tuple(n)))
        fh.write(foamfile.FOOTER)
    return path


def _children(pid):
    """The pids of the children of ``pid`` (Linux /proc)."""
    found = []
    for task in os.listdir("/proc/%d/task" % pid):
        try:
            with open("/proc/%d/task/%s/children" % (pid, task)) as fh:
                found += [int(w) for w in fh.read().split()]
        except OSError:
            pass
    return found


def run_killed(case, roots, at_write, ranks=1, timeout=120):
    """Run the gas's solver in ``case`` (serial, or on ``ranks`` by mpirun)
    and SIGKILL it the moment the at_write-th new time directory appears
    in any of ``roots`` (the case, or its processor directories), while
    it is written: polled as fast as os.listdir allows, the kill lands
    within the write (of the solver's ranks themselves, as a lost node
    would; mpirun then ends). Returns the name of that time directory, or
    None when the run ended first."""
    known = set()
    for r in roots:
        known |= set(os.listdir(r)) if os.path.isdir(r) else set()
    command = [SOLVER, "-case", case]
    if ranks > 1:
        command = mpirun(ranks) + command + ["-parallel"]
    log = open(os.path.join(case, "log.%s.killed" % SOLVER), "w")
    proc = subprocess.Popen(command, stdout=log, stderr=subprocess.STDOUT)
    seen, name = 0, None
    start = time.time()
    try:
        while name is None and proc.poll() is None and time.time() - start < timeout:
            for r in roots:
                if not os.path.isdir(r):
                    continue
                new = [n for n in os.listdir(r) if n not in known and resume.is_time(n)]
                if not new:
                    continue
                known |= set(new)
                seen += 1
                if seen >= at_write:
                    name = new[0]
                    break
        if name is not None:
            victims = _children(proc.pid) if ranks > 1 else [proc.pid]
            for pid in victims:
                try:
                    os.kill(pid, signal.SIGKILL)
                except ProcessLookupError:
                    pass
    finally:
        try:
            proc.wait(timeout=30)
        except subprocess.TimeoutExpired:
            proc.kill()
            proc.wait()
        log.close()
    return name


def _files(directory):
    out = {}
    for top, dirs, files in os.walk(directory):
        for f in files:
            path = os.path.join(top, f)
            out[os.path.relpath(path, directory)] = path
    return out


def torn_files(directory, whole):
    """The files of the time directory ``whole`` (the unbroken run's) that
    ``directory`` (the same time of a killed run) lacks or holds otherwise
    than byte for byte: empty when the write is whole. The runs are
    deterministic, so a whole write is the unbroken run's files exactly."""
    mine, theirs = _files(directory), _files(whole)
    torn = []
    for rel, path in sorted(theirs.items()):
        if rel not in mine:
            torn.append(rel + " missing")
            continue
        with open(path, "rb") as a, open(mine[rel], "rb") as b:
            if a.read() != b.read():
                torn.append(rel + " differs")
    return torn


def whole_times(roots, whole_roots):
    """The times whole (torn_files empty) on every one of ``roots``,
    against the unbroken run's ``whole_roots``."""
    names = None
    for r, w in zip(roots, whole_roots):
        ok = {n for n in os.listdir(r) if resume.is_time(n)
              and os.path.isdir(os.path.join(w, n)) and not torn_files(os.path.join(r, n),
                                                                       os.path.join(w, n))}
        names = ok if names is None else names & ok
    return sorted(names, key=float)


def cloud_by_id(case, name=None):
    """The last (or ``name``) write of the case's cloud: {(origProc, origId):
    row}, the row positions (3), U (3), d, rho, angularMomentum (3)."""
    name = name or readers.cloud_times(case)[-1]
    c = readers.read_cloud(case, name)
    rows = np.column_stack([c["positions"], c["U"], c["d"], c["rho"], c["angularMomentum"]])
    return {(int(p), int(i)): row for p, i, row in zip(c["origProc"], c["origId"], rows)}


def counters_table(case):
    """collisions.dat over all start folders (restarts joined): (times,
    the other columns as an array)."""
    c = readers.read_collisions(case, CLOUD)
    names = [k for k in ("collisions", "bounces", "agglomerations", "repeats",
                         "wallCollisions", "parcels", "wallCaptures") if k in c]
    return c["Time"], np.column_stack([c[k] for k in names])


def assert_same_counters(case, unbroken):
    """Every step's counters exactly the unbroken run's; the times to 1e-9
    (a restart takes its start time from the directory's name, which
    timePrecision rounds: 0.003333333334 for 0.003333333333), and the last
    output properties' counters the same."""
    ta, a = counters_table(unbroken)
    tb, b = counters_table(case)
    assert a.shape == b.shape, (a.shape, b.shape)
    np.testing.assert_allclose(tb, ta, rtol=1e-9, atol=0)
    np.testing.assert_array_equal(b, a)
    pa = output_counters(unbroken)
    pb = output_counters(case)
    assert pa and pa == pb, (pa, pb)


def output_counters(case):
    """The model's counters in the output properties of the case's last
    write (cohesivehs.resume.model_counters)."""
    name = readers.cloud_times(case)[-1]
    return resume.model_counters(os.path.join(case, name, "uniform", "lagrangian", CLOUD,
                                              CLOUD + "OutputProperties"))


def assert_same_cloud(case, unbroken):
    """The last write's parcels exactly the unbroken run's, by (origProc,
    origId): both continue from the same written state, which 17 digits
    carry exactly, by the same arithmetic."""
    a, b = cloud_by_id(unbroken), cloud_by_id(case)
    assert sorted(a) == sorted(b)
    for key in a:
        np.testing.assert_array_equal(b[key], a[key], err_msg=str(key))


def assert_books(g, case=None):
    """The books at every step and write: parcels N0 - agglomerations in
    collisions.dat, and at every write the cloud's parcels those counted
    and its mass the initial mass to 1e-12."""
    case = case or g["directory"]
    dat = counters(case)
    assert np.all(dat[:, 6] == g["n"] - dat[:, 3])
    assert np.all(np.diff(dat[:, 1:6], axis=0) >= 0)
    assert_agglomeration_books(dict(g, directory=case), dat)
    return dat
