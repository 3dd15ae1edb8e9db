"""scripts/resume.sh (cohesivehs.resume) on decomposed runs: a run on 2
ranks killed by SIGKILL while it writes, resumed on its processor
directories; and a run on 2 ranks reconstructed by plain reconstructPar,
whose restart OpenFOAM refuses (its CollidingParcel reads pairCollision's
collision records, which reconstructPar leaves out), continued serially
and decomposed anew on 4 ranks (simple (2 2 1)) from the same write.

Against (support.resume_runs' gas, 1000 spheres, 60 steps, 12 writes):

- the killed run against the unbroken run on 2 ranks, exactly: every
  step's counters, the last output properties' counters, and every parcel
  of the last write by origProc and origId (the decomposed run is
  deterministic and continues from a write the unbroken one also made);
  the times to 1e-9 (the restart's start time is its directory's rounded
  name);
- the continuations of the reconstructed write against the unbroken serial
  run and the unbroken run on 2 ranks: every step's counters exactly (the
  model gives the serial events on every decomposition, and this gas's
  events are the same serial, on 2 and on 4, counted step by step); the
  last write's parcels, sorted (an agglomerate's ids depend on which
  processor made it), d exactly and positions and velocities to round-off
  (1e-12 of the box, 1e-9 of u_scale: tracking on a processor's mesh
  rounds otherwise; measured 2e-17 m and 1e-14 m/s); the books (parcels
  N0 - agglomerations every step, the mass at every write to 1e-12), which
  the model also checks every step and would stop the run otherwise.
"""
import io
import os
import re
import shutil
import subprocess

import numpy as np
import pytest

from cohesivehs import readers, resume
from cohesivehs.cases import gas as hdg
from cohesivehs.run import mpirun, run_application

from support.cloud import set_entry
from support.resume_runs import (CLOUD, SOLVER, assert_books, assert_same_cloud, cloud_by_id,
                                 assert_same_counters, counters_table, decompose_dict, gas,
                                 run_killed, set_end, torn_files, whole_times)

RANKS = 2
HALF = 30                         # the reconstructed write: step 30 of 60
ATTEMPTS = 6


def run_decomposed(g, ranks=RANKS):
    hdg.decompose(g["directory"], ranks)
    run_application(g["directory"], mpirun(ranks) + [SOLVER, "-parallel"], SOLVER)


@pytest.fixture(scope="module")
def serial(tmp_path_factory):
    g = gas(tmp_path_factory.mktemp("serial") / "gas")
    run_application(g["directory"], [SOLVER])
    assert_books(g)
    return g


@pytest.fixture(scope="module")
def two_ranks(tmp_path_factory):
    g = gas(tmp_path_factory.mktemp("two") / "gas")
    run_decomposed(g)
    run_application(g["directory"], ["reconstructPar"])
    assert_books(g)
    return g


@pytest.fixture(scope="module")
def reconstructed(tmp_path_factory):
    """The gas on 2 ranks to step 30, reconstructed by plain reconstructPar
    (no -lagrangianFields), endTime set back to step 60."""
    g = gas(tmp_path_factory.mktemp("reconstructed") / "gas")
    set_end(g, HALF)
    run_decomposed(g)
    run_application(g["directory"], ["reconstructPar"])
    set_end(g, 60)
    last = readers.cloud_times(g["directory"])[-1]
    assert abs(float(last) - HALF * g["deltaT"]) < 1e-9 * float(last)
    cloud = os.path.join(g["directory"], last, "lagrangian", CLOUD)
    assert not [f for f in os.listdir(cloud) if f.startswith("collisionRecords")]
    return g


def copy_of(g, directory):
    shutil.copytree(g["directory"], str(directory))
    return dict(g, directory=str(directory))


# --------------------------------------------- a SIGKILL on two ranks

def test_sigkill_on_two_ranks_during_a_write_resumes_to_the_unbroken_run(tmp_path, two_ranks):
    """Both ranks killed the moment a time directory appears on either
    processor (retried until a write is torn on some processor); the
    resume takes the last time whole on every processor, sets the later
    ones aside on both, continues on 2 ranks and reconstructs."""
    whole = [os.path.join(two_ranks["directory"], "processor%d" % k) for k in range(RANKS)]
    for attempt in range(ATTEMPTS):
        g = gas(tmp_path / ("attempt%d" % attempt))
        case = g["directory"]
        hdg.decompose(case, RANKS)
        roots = [os.path.join(case, "processor%d" % k) for k in range(RANKS)]
        name = run_killed(case, roots, at_write=3 + attempt, ranks=RANKS)
        assert name is not None, "the run ended before its %d-th write" % (3 + attempt)
        torn = [t for r, w in zip(roots, whole)
                for t in torn_files(os.path.join(r, name), os.path.join(w, name))]
        if torn:
            break
    else:
        pytest.fail("no torn write in %d attempts" % ATTEMPTS)
    expected = whole_times(roots, whole)[-1]
    assert float(expected) < float(name)
    kept = {r: sorted(os.listdir(os.path.join(r, name))) for r in roots
            if os.path.isdir(os.path.join(r, name))}

    out = io.StringIO()
    p = resume.resume(case, reconstruct=True, out=out)
    assert p.mode == "parallel" and p.ranks == RANKS, out.getvalue()
    assert p.survey.name == expected, out.getvalue()
    # the torn time set aside as it was on every processor that had it
    assert kept and {r: sorted(os.listdir(os.path.join(r, name + ".incomplete-1")))
                     for r in kept} == kept, out.getvalue()
    assert_same_counters(case, two_ranks["directory"])
    assert_same_cloud(case, two_ranks["directory"])
    assert_books(g)


# ------------------------------------------- a reconstructed run

def test_a_reconstructed_run_is_refused_by_openfoams_restart(tmp_path, reconstructed):
    """The premise: restarted as it is, the reconstructed write stops
    OpenFOAM's CollidingParcel, which reads pairCollision's records."""
    g = copy_of(reconstructed, tmp_path / "gas")
    set_entry(os.path.join(g["directory"], "system", "controlDict"), "startFrom", "latestTime")
    proc = subprocess.run([SOLVER, "-case", g["directory"]], capture_output=True, text=True)
    assert proc.returncode != 0
    assert re.search(r"cannot find file \S*/lagrangian/%s/collisionRecordsPair" % CLOUD,
                     proc.stdout + proc.stderr)


def assert_continues_the_unbroken_runs(g, serial, two_ranks):
    """Every step's counters exactly the unbroken serial run's and the
    unbroken 2-rank run's; the books; the last write's parcels to
    round-off of the unbroken serial run's (module docstring)."""
    for unbroken in (serial, two_ranks):
        assert_same_counters(g["directory"], unbroken["directory"])
    assert_books(g)
    # By key: an agglomerate's is its parents' smaller, whatever the split
    a, b = cloud_by_id(serial["directory"]), cloud_by_id(g["directory"])
    assert sorted(a) == sorted(b)
    L = max(g["L"], g["Lz"])
    for key in a:
        assert b[key][6] == a[key][6], key
        assert np.abs(b[key][:3] - a[key][:3]).max() <= 1e-12 * L, key
        assert np.abs(b[key][3:6] - a[key][3:6]).max() <= 1e-9 * 0.03, key


def test_a_reconstructed_run_continues_serially(tmp_path, reconstructed, serial, two_ranks):
    g = copy_of(reconstructed, tmp_path / "gas")
    start = readers.cloud_times(g["directory"])[-1]
    out = io.StringIO()
    p = resume.resume(g["directory"], mode="serial", out=out)
    assert p.mode == "serial" and p.survey.name == start, out.getvalue()
    assert "wrote 7 empty collision records of %d parcels" % readers.read_cloud(
        g["directory"], start)["n"] in out.getvalue()
    assert_continues_the_unbroken_runs(g, serial, two_ranks)


def test_a_reconstructed_run_continues_decomposed_anew_on_four(tmp_path, reconstructed, serial,
                                                                 two_ranks):
    """The reconstructed write decomposed in (2 2 1) by -decomposeParDict:
    the old processor directories moved aside whole, the counters in
    every new processor's output properties at every new write those of
    collisions.dat."""
    g = copy_of(reconstructed, tmp_path / "gas")
    case = g["directory"]
    start = readers.cloud_times(case)[-1]
    old = {k: sorted(os.listdir(os.path.join(case, "processor%d" % k))) for k in range(RANKS)}
    dictionary = decompose_dict(case, 4, (2, 2, 1), "decomposeParDict.4")
    out = io.StringIO()
    p = resume.resume(case, mode="decompose", decompose_dict=dictionary, reconstruct=True,
                      out=out)
    assert p.mode == "decompose" and p.ranks == 4 and p.survey.name == start, out.getvalue()
    assert "wrote 7 empty collision records" in out.getvalue()
    assert {k: sorted(os.listdir(os.path.join(case, "processor%d.superseded-1" % k)))
            for k in range(RANKS)} == old
    assert len(resume.processors(case)) == 4
    assert_continues_the_unbroken_runs(g, serial, two_ranks)

    times, table = counters_table(case)
    checked = 0
    for proc in resume.processors(case):
        for name in resume.times(proc)[1:]:
            k = int(np.argmin(np.abs(times - float(name))))
            got = resume.model_counters(os.path.join(proc, name, "uniform", "lagrangian", CLOUD,
                                                     CLOUD + "OutputProperties"))
            assert got["collisions"] == table[k, 0] and got["agglomerations"] == table[k, 2]
            checked += 1
    assert checked == 4 * 6


def test_four_two_four_keeps_every_parcel_id_unique(tmp_path, serial):
    """4 ranks to step 20, reconstructed, decomposed anew in 2 to step 40,
    reconstructed, decomposed anew in 4 to the end, the parcels numbered as
    four processors number those they inject (origProcId i % 4, origId
    i / 4). A run keeps the particle counters (the next origId) of its own
    processors only, so after the 2-rank run processors 2 and 3 have none
    while parcels they numbered live on; OpenFOAM would count them from 0
    again. The resume raises each counter beyond its processor's parcels'
    ids: the ids stay unique, and the counters are the serial run's at
    every step."""
    g = gas(tmp_path / "gas")
    case = g["directory"]
    hdg.number_parcels(case, np.arange(g["n"]) % 4, np.arange(g["n"]) // 4)
    set_end(g, 20)
    hdg.decompose(case, 4, n=(2, 2, 1))
    run_application(case, mpirun(4) + [SOLVER, "-parallel"], SOLVER)
    run_application(case, ["reconstructPar"])
    set_end(g, 40)
    resume.resume(case, mode="decompose", decompose_dict=decompose_dict(
        case, 2, (2, 1, 1), "decomposeParDict.2"), reconstruct=True, out=io.StringIO())
    last = readers.cloud_times(case)[-1]
    with open(os.path.join(case, last, "uniform", "lagrangian", CLOUD, "cloudProperties")) as fh:
        counts = dict(re.findall(r"processor(\d+)\s*\{\s*particleCount\s+(\d+)", fh.read()))
    cloud = readers.read_cloud(case, last)
    assert sorted(counts) == ["0", "1"] and {2, 3} <= set(cloud["origProc"].tolist())

    set_end(g, 60)
    out = io.StringIO()
    resume.resume(case, mode="decompose", decompose_dict=decompose_dict(
        case, 4, (2, 2, 1), "decomposeParDict.4"), reconstruct=True, out=out)
    for p in (2, 3):
        top = int(cloud["origId"][cloud["origProc"] == p].max())
        assert "processor%d's particleCount 0 -> %d" % (p, top + 1) in out.getvalue()
    for name in readers.cloud_times(case):
        c = readers.read_cloud(case, name)
        keys = set(zip(c["origProc"].tolist(), c["origId"].tolist()))
        assert len(keys) == c["n"], name
    assert_same_counters(case, serial["directory"])
    assert_books(g)
