"""scripts/resume.sh (cohesivehs.resume) on serial runs: a run killed by
SIGKILL while it writes, and writes torn by hand in each way a kill can
tear them, resumed and run to the end, against the unbroken run of the
same case (support.resume_runs: a cohesive gas of 1000 spheres, 60 steps,
12 writes). Decomposed and reconstructed runs: parallel/test_resume_parallel.py.

Tolerances: none. The resumed run continues from a write the unbroken run
also made, which writePrecision 17 carries exactly, by the same arithmetic:
every step's counters (collisions.dat's rows) and the last output
properties' counters are the unbroken run's exactly, and so is every
parcel of the last write (position, U, d, rho, angular momentum, by
origProc and origId). Only the times may differ, by 1e-9: a restart takes
its start time from the directory's name, which timePrecision rounds.

Which write is whole is told apart from resume.sh's own checks by an
oracle: the unbroken run's files at the same time, byte for byte (the runs
are deterministic).
"""
import io
import os
import re
import shutil
import subprocess

import pytest

from cohesivehs import readers, resume

from support.cloud import TOP
from support.resume_runs import (CLOUD, EVERY, STEPS, SOLVER, assert_books, assert_same_cloud,
                                 assert_same_counters, gas, run_killed, torn_files, whole_times)

ATTEMPTS = 8


@pytest.fixture(scope="module")
def unbroken(tmp_path_factory):
    g = gas(tmp_path_factory.mktemp("unbroken") / "gas")
    subprocess.run([SOLVER, "-case", g["directory"]], check=True, capture_output=True)
    assert_books(g)
    return g


def listing(case):
    """Every path under the case, for 'nothing changed'."""
    return sorted(os.path.relpath(os.path.join(top, f), case)
                  for top, dirs, files in os.walk(case) for f in dirs + files)


# ------------------------------------------------- a genuine SIGKILL

def test_sigkill_during_a_write_resumes_to_the_unbroken_run(tmp_path, unbroken):
    """The solver killed the moment a time directory appears, while it is
    being written (retried on a fresh case until the oracle sees the write
    torn); scripts/resume.sh then picks the last whole write, renames the
    torn one, and the continuation ends as the unbroken run did."""
    whole = unbroken["directory"]
    for attempt in range(ATTEMPTS):
        g = gas(tmp_path / ("attempt%d" % attempt))
        case = g["directory"]
        name = run_killed(case, [case], at_write=3 + attempt)
        assert name is not None, "the run ended before its %d-th write" % (3 + attempt)
        torn = torn_files(os.path.join(case, name), os.path.join(whole, name))
        if torn:
            break
    else:
        pytest.fail("no torn write in %d attempts" % ATTEMPTS)
    expected = whole_times([case], [whole])[-1]
    assert float(expected) < float(name)
    kept = listing(os.path.join(case, name))

    proc = subprocess.run([os.path.join(TOP, "scripts", "resume.sh"), case],
                          capture_output=True, text=True)
    assert proc.returncode == 0, proc.stdout + proc.stderr
    assert "last complete write: %s\n" % expected in proc.stdout, proc.stdout
    assert "incomplete: %s:" % name in proc.stdout, proc.stdout
    # the torn write set aside as it was, nothing deleted
    aside = os.path.join(case, name + ".incomplete-1")
    assert os.path.isdir(aside) and listing(aside) == kept
    assert os.path.isfile(os.path.join(case, "log.%s.resume-1" % SOLVER))
    assert_same_counters(case, whole)
    assert_same_cloud(case, whole)
    assert_books(g)


# ------------------------------------------------ writes torn by hand

def _lagrangian(case, name, *parts):
    return os.path.join(case, name, "lagrangian", CLOUD, *parts)


def _cut(path, fraction):
    with open(path, "rb") as fh:
        data = fh.read()
    with open(path, "wb") as fh:
        fh.write(data[:int(len(data) * fraction)])


def _one_parcel_short(case, name):
    """Every field of the cloud one parcel shorter, each file whole: only
    the counters (parcels counted at that time) tell."""
    d = _lagrangian(case, name)
    for f in os.listdir(d):
        path = os.path.join(d, f)
        with open(path) as fh:
            text = fh.read()
        m = re.search(r"(?m)^(\d+)(\{|\n\(\n)", text)
        n = int(m.group(1))
        if m.group(2) == "{":                           # uniform: N{value}
            text = text[:m.start()] + "%d{" % (n - 1) + text[m.end():]
        else:
            body = text[m.end():].split("\n")
            assert body[n] == ")", (f, body[n])
            text = text[:m.start()] + "%d\n(\n" % (n - 1) + "\n".join(body[:n - 1] + body[n:])
        with open(path, "w") as fh:
            fh.write(text)


def _writes(case):
    return [n for n in resume.times(case)][1:]


# name: (damage(case, writes), the index of the write killed in, the write
# expected to be resumed from, as an index into the writes)
DAMAGES = {
    "cloud field missing": (lambda c, w: os.remove(_lagrangian(c, w[7], "d")), 7, 6),
    "cloud field cut short": (lambda c, w: _cut(_lagrangian(c, w[7], "U"), 0.5), 7, 6),
    "positions cut short": (lambda c, w: _cut(_lagrangian(c, w[7], "coordinates"), 0.9), 7, 6),
    "flow field cut short": (lambda c, w: _cut(os.path.join(c, w[7], "U"), 0.6), 7, 6),
    "collision records cut short": (
        lambda c, w: _cut(_lagrangian(c, w[7], "collisionRecordsPairData"), 0.5), 7, 6),
    "counters missing": (lambda c, w: os.remove(os.path.join(
        c, w[7], "uniform", "lagrangian", CLOUD, CLOUD + "OutputProperties")), 7, 6),
    "uniform/time missing": (lambda c, w: os.remove(os.path.join(c, w[7], "uniform", "time")),
                             7, 6),
    "a parcel short": (lambda c, w: _one_parcel_short(c, w[7]), 7, 6),
    "two writes torn": (lambda c, w: (os.remove(_lagrangian(c, w[7], "d")),
                                      shutil.rmtree(os.path.join(c, w[8], "lagrangian"))), 8, 6),
    "only the collision records missing": (
        lambda c, w: [os.remove(_lagrangian(c, w[7], f)) for f in resume.RECORD_NAMES], 7, 7),
}


@pytest.mark.parametrize("damage", sorted(DAMAGES))
def test_torn_write_is_set_aside_and_the_run_continues_exactly(tmp_path, unbroken, damage):
    """The unbroken run as a kill while writing write k would leave it (the
    later writes gone, the counters' rows kept to the end), write k torn
    as named: -check changes nothing; the resume starts from the write
    expected, renames the torn ones and ends as the unbroken run. With
    only the collision records missing the write is whole: they are
    written, empty, and the run continues from it."""
    hurt, killed, expected = DAMAGES[damage]
    case = str(tmp_path / "gas")
    shutil.copytree(unbroken["directory"], case)
    writes = _writes(case)
    assert len(writes) == STEPS // EVERY
    for name in writes[killed + 1:]:
        shutil.rmtree(os.path.join(case, name))
    hurt(case, writes)

    before = listing(case)
    p = resume.resume(case, check=True, out=io.StringIO())
    assert listing(case) == before
    assert p.survey.name == writes[expected], resume.describe(p)

    out = io.StringIO()
    p = resume.resume(case, out=out)
    assert p.survey.name == writes[expected], out.getvalue()
    for name in writes[expected + 1:killed + 1]:
        assert os.path.isdir(os.path.join(case, name + ".incomplete-1")), out.getvalue()
    if damage == "only the collision records missing":
        assert "wrote 7 empty collision records" in out.getvalue()
    assert_same_counters(case, unbroken["directory"])
    assert_same_cloud(case, unbroken["directory"])


def test_a_complete_run_is_left_as_it_is(tmp_path, unbroken):
    case = str(tmp_path / "gas")
    shutil.copytree(unbroken["directory"], case)
    before = listing(case)
    out = io.StringIO()
    p = resume.resume(case, out=out)
    assert p.done and "the run is complete" in out.getvalue()
    assert [f for f in listing(case) if f not in before] == ["log.resume"]


def test_the_run_killed_in_its_first_write_starts_over(tmp_path, unbroken):
    """No whole write: the run starts again from its first time, and the
    counters' folder of that start is set aside, not appended to."""
    case = str(tmp_path / "gas")
    shutil.copytree(unbroken["directory"], case)
    writes = _writes(case)
    for name in writes[1:]:
        shutil.rmtree(os.path.join(case, name))
    os.remove(_lagrangian(case, writes[0], "U"))
    out = io.StringIO()
    p = resume.resume(case, out=out)
    assert p.survey.first and p.survey.name == "0", out.getvalue()
    base = os.path.join(case, "postProcessing", CLOUD, "cohesiveHardSphere")
    assert os.path.isdir(os.path.join(base, "0.superseded-1"))
    assert_same_counters(case, unbroken["directory"])
    assert_same_cloud(case, unbroken["directory"])


def test_written_collision_records_are_the_solvers_own(tmp_path, unbroken):
    """write_collision_records gives the files a write of the solver holds
    (after the banner): the same classes, one empty list per parcel."""
    whole = unbroken["directory"]
    name = _writes(whole)[5]
    d = str(tmp_path / "cloud")
    os.makedirs(d)
    n = readers.read_cloud(whole, name)["n"]
    written = resume.write_collision_records(d, n, "%s/lagrangian/%s" % (name, CLOUD))
    assert sorted(written) == sorted(resume.RECORD_NAMES)

    def body(path):
        with open(path) as fh:
            text = fh.read()
        return text[text.index("FoamFile"):]

    for f in written:
        assert body(os.path.join(d, f)) == body(_lagrangian(whole, name, f)), f
        problem, head, count = resume.check_file(os.path.join(d, f))
        assert problem is None and count == n


def test_check_file_tells_whole_files_from_cut_ones(tmp_path, unbroken):
    """Every file of a write is whole; each cut short at any of a few
    places is not, nor a list with an entry too many."""
    whole = unbroken["directory"]
    name = _writes(whole)[3]
    files = [os.path.join(top, f) for top, dirs, fs in os.walk(os.path.join(whole, name))
             for f in fs]
    assert len(files) > 25
    for path in files:
        assert resume.check_file(path)[0] is None, path
        with open(path, "rb") as fh:
            data = fh.read()
        for fraction in (0.1, 0.5, 0.97):
            cut = str(tmp_path / "cut")
            with open(cut, "wb") as fh:
                fh.write(data[:int(len(data) * fraction)])
            assert resume.check_file(cut)[0] is not None, (path, fraction)
    path = _lagrangian(whole, name, "d")
    with open(path) as fh:
        text = fh.read()
    extra = str(tmp_path / "extra")
    with open(extra, "w") as fh:
        fh.write(text.replace("\n)\n", "\n1e-05\n)\n", 1))
    assert "entries for a list" in resume.check_file(extra)[0]
