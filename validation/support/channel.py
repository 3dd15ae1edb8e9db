"""The channel tests' helpers that tests of several tiers use (from
test_channel.py): a copy of the tutorial and caseSetup.py on it, expanded
dictionaries, and the reduced run of the tutorial (the module fixture
reduced_channel, imported by the modules that use it: one run a module)
with its books.
"""
import os
import re
import shutil
import subprocess
import sys

import numpy as np
import pytest

from cohesivehs import materials, readers

TOP = os.path.abspath(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", ".."))
CHANNEL = os.path.join(TOP, "tutorials", "channelAgglomeration")
D = materials.D


def tutorial_copy(tmp_path):
    """A copy of the tutorial's input files (no run output)."""
    dest = tmp_path / "channelAgglomeration"
    patterns = shutil.ignore_patterns("log.*", "postProcessing", "polyMesh", "*.png",
                                      "__pycache__")

    def ignore(directory, names):
        skip = set(patterns(directory, names))
        for name in names:
            try:
                float(name)                       # a time directory
                skip.add(name)
            except ValueError:
                pass
        return skip

    shutil.copytree(CHANNEL, dest, ignore=ignore)
    return dest


def case_setup(dest, *options):
    return subprocess.run([sys.executable, str(dest / "caseSetup.py")] + list(options),
                          capture_output=True, text=True)


def expand(case, path):
    """foamDictionary -expand of a case file, as text."""
    proc = subprocess.run(["foamDictionary", "-case", str(case), "-expand",
                           os.path.join(str(case), path)],
                          capture_output=True, text=True, check=True)
    return proc.stdout


def entries_text(text, block):
    """The text of the first sub-dictionary ``block`` in text."""
    m = re.search(r"\b%s\s*\{" % block, text)
    assert m, block
    depth, i = 1, m.end()
    while depth:
        depth += {"{": 1, "}": -1}.get(text[i], 0)
        i += 1
    return text[m.end():i - 1]


def entries(text, block):
    """The 'key value;' entries of the first sub-dictionary ``block`` in text."""
    body = entries_text(text, block)
    while "{" in body:                              # its own entries only
        body = re.sub(r"\w+\s*\{[^{}]*\}", " ", body)
    return dict(re.findall(r"(\w+)\s+([^;{}]+);", body))


N0 = 5000
# The tutorial, reduced: flow to 0.06 s (0.1 H^2/nu, 1334 steps, developed to
# 0.1%), 5000 particles for 1 ms (275 steps), written every 0.2 ms
REDUCED = ["-flowEndTime", "0.06", "-particles", str(N0), "-endTime", "0.001",
           "-writeInterval", "0.0002"]


@pytest.fixture(scope="module")
def reduced_channel(tmp_path_factory):
    """A copy of the tutorial and its reduced one-way run: (copy, the run)."""
    dest = tutorial_copy(tmp_path_factory.mktemp("reduced"))
    proc = subprocess.run(["./Allrun"] + REDUCED, cwd=dest, capture_output=True, text=True)
    assert proc.returncode == 0, proc.stdout + proc.stderr
    return dest, proc


def check_books(case, n0, proc):
    """The particle run's invariants: particle mass conserved to 1e-12 and
    the parcels N0 - agglomerations at every write (less the deposits, and
    the mass in flight plus the deposited mass, when the walls deposit);
    counters that never decrease, agglomerations never above collisions; no
    particle lost or outside the channel; the printed totals (of the
    figures) the run's own. Returns the counters and the write times."""
    c = readers.read_collisions(case)
    deposited = np.zeros_like(c["time"])
    deposited_mass = np.zeros_like(c["time"])
    for patch in ("top", "bottom"):
        if patch + "Depositions" in c:
            deposited += c[patch + "Depositions"]
            deposited_mass += c[patch + "DepositedMass"]
    books = np.column_stack([c["collisions"], c["bounces"], c["agglomerations"],
                             c["repeats"], c["wallCollisions"]])
    assert np.all(np.diff(books, axis=0) >= 0)
    assert np.all(c["agglomerations"] <= c["collisions"])
    assert c["collisions"][-1] > 20 and c["agglomerations"][-1] > 10
    mass0 = n0 * materials.sphere_mass(D, materials.RHO)
    L, H = 0.012, 0.003
    times = readers.cloud_times(case)
    assert len(times) >= 5
    for name in times:
        cloud = readers.read_cloud(case, name)
        t = readers.time_value(name)
        k = np.argmin(np.abs(c["time"] - t))
        assert abs(c["time"][k] - t) < 1e-9
        assert cloud["n"] == n0 - c["agglomerations"][k] - deposited[k] == c["parcels"][k]
        mass = (cloud["rho"] * np.pi * cloud["d"] ** 3 / 6).sum()
        assert abs((mass + deposited_mass[k]) / mass0 - 1) < 1e-12
        x, r = cloud["positions"], cloud["d"] / 2
        assert np.all((x[:, 0] >= 0) & (x[:, 0] <= L))
        assert np.all((x[:, 1] >= r * (1 - 1e-9)) & (x[:, 1] <= H - r * (1 - 1e-9)))
    assert ("collisions %d, agglomerations %d" % (c["collisions"][-1], c["agglomerations"][-1])
            in proc.stdout)
    # agglomerateSizes at the writes: the primaries in flight, the parcels
    shares = readers.read_agglomerate_shares(case)
    for row in zip(*(shares[k] for k in ("Time", "parcels", "primaries"))):
        k = np.argmin(np.abs(c["time"] - row[0]))
        assert row[1] == c["parcels"][k] and row[2] == n0 - deposited[k]
    assert len(shares["Time"]) >= 4
    return c, times
