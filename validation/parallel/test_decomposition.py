"""collisionModel cohesiveHardSphere decomposed in the ways that stress the
bookkeeping across processors: four ranks meeting at a corner (simple
(2 2 1)), 3-D boxes cut in y and z, hierarchical, a staircase cut of
cells and a periodic Voronoi partition with many corners (manual, in
place of scotch, which Debian's OpenFOAM ships as a stub), walls beside processor
patches and walls beyond cyclic and processorCyclic patches, decomposed
restarts.

Every run is checked against what it must keep whatever the decomposition,
or against the serial run of the same start:

- the books, exactly: total particle mass at every write equal to the
  initial one to 1e-12 relative (a sum of doubles), parcels = N0 -
  agglomerations as counted (collisions.dat) at every step and write,
  every parcel one particle, every centre inside the box, and with walls
  no sphere's surface beyond a wall (centre at least a radius (1 - 1e-6)
  from it);
- the dense gases, which are chaotic (round-off in a different order
  decides later collisions), against serial within 3/sqrt(n) for n
  collisions or agglomerations counted in serial;
- the constructed pairs against serial to 1e-9 relative
  (test_parallel.assert_same_state), and serial against the kinematics
  worked out by hand here (momentum conservation, a smooth elastic wall)
  to 1e-9 relative of the box;
- a decomposed run split by a restart against the unbroken one exactly, and
  every processor's output properties against collisions.dat exactly.

The dense gas (dense_gas): 10 um spheres, density 2200, e = 0.5, the
paper's friction and hamakerContact cohesion (critical approach speed 8.5
cm/s at e = 0.5), u_scale 20 cm/s, steps of half a diameter per u_scale;
about 30% of the collisions agglomerate. Particle counts and steps are
small so that the file runs in a few minutes on two cores (mpirun
--oversubscribe for four ranks).
"""
import copy
import math
import os
import re

import numpy as np
import pytest

from cohesivehs import materials, readers
from cohesivehs.cases import gas as hdg
from cohesivehs.run import mpirun, run_application

from support.cloud import D, assert_agglomeration_books, counters, set_entry
from test_parallel import assert_same_state, final_state

SOLVER = "icoUncoupledKinematicParcelFoam"
SEEDS = tuple(range(1, 9))


# ------------------------------------------------------------------ helpers

def dense_coeffs(e=0.5):
    coeffs = copy.deepcopy(materials.PAPER_COEFFS)
    coeffs["e"] = e
    return coeffs


def dense_gas(directory, seed=1, n=600, phi=0.35, u=0.2, steps=60, dt_over=0.5, writes=4,
              dims=2, walls=False, e=0.5):
    """A dense, fast, inelastic, agglomerating gas (make_case): n spheres of
    D at area (dims 2) or volume (dims 3) fraction phi, Maxwellian at
    u_scale u with random spins (1000 rad/s), steps of dt_over D/u, writes
    evenly spread."""
    dt = dt_over * D / u
    return hdg.make_case(str(directory), n=n, phi=phi, u_scale=u, seed=seed,
                         coeffs=dense_coeffs(e), delta_t=dt, end_time=steps * dt,
                         write_interval=max(1, steps // writes), omega_scale=1000,
                         dims=dims, walls=walls)


def dense_3d(directory, seed=1):
    """The 3-D dense gas: 1500 spheres at volume fraction 0.15 (a box of 6
    cells a side, 17 diameters), u_scale 40 cm/s, quarter-diameter steps
    (the neighbour range stays below half the box), 40 steps."""
    return dense_gas(directory, seed=seed, n=1500, phi=0.15, u=0.4, steps=40, dt_over=0.25,
                     dims=3)


def books_report(gas, dat):
    """A table of the books at every write, for failure messages: time,
    parcels in the cloud, N0 - agglomerations counted, the parcels column,
    mass / initial mass - 1, least wall clearance / radius (walls)."""
    m0 = gas["n"] * gas["mass"]
    lines = ["books of %s (N0 = %d):" % (gas["directory"], gas["n"]),
             "%12s %8s %8s %8s %12s %8s" % ("time", "cloud", "N0-agg", "column", "dm/m0",
                                            "wall/r")]
    for name in readers.cloud_times(gas["directory"]):
        cloud = readers.read_cloud(gas["directory"], name)
        t = readers.time_value(name)
        row = dat[np.argmin(np.abs(dat[:, 0] - t))] if t > 0 and len(dat) else None
        mass = (cloud["rho"] * math.pi * cloud["d"] ** 3 / 6).sum()
        clearance = float("nan")
        if gas.get("walls") and len(cloud["d"]):
            y, r = cloud["positions"][:, 1], 0.5 * cloud["d"]
            clearance = min((y / r).min(), ((gas["L"] - y) / r).min())
        lines.append("%12s %8d %8d %8d %12.3e %8.4f" % (
            name, len(cloud["d"]), gas["n"] - (row[3] if row is not None else 0),
            row[6] if row is not None else gas["n"], mass / m0 - 1, clearance))
    return "\n".join(lines)


def assert_books(gas, steps=None):
    """The books of a run (module docstring), with the table of
    books_report on failure; returns its counters."""
    dat = counters(gas["directory"])
    try:
        if steps is not None:
            assert len(dat) == steps, "%d rows of counters for %d steps" % (len(dat), steps)
        # Cumulative counters never fall; parcels = N0 - agglomerations every step
        assert np.all(np.diff(dat[:, 1:6], axis=0) >= 0), "a cumulative counter fell"
        wrong = np.flatnonzero(dat[:, 6] != gas["n"] - dat[:, 3])
        assert not len(wrong), "parcels != N0 - agglomerations from t = %g (%d steps)" \
            % (dat[wrong[0], 0], len(wrong))
        # mass, parcels, nParticle, x and y in the box at every write
        assert_agglomeration_books(gas, dat)
        L = gas["L"]
        for name in readers.cloud_times(gas["directory"]):
            cloud = readers.read_cloud(gas["directory"], name)
            x = cloud["positions"]
            if gas.get("dims", 2) == 3:
                assert np.all((x[:, 2] >= 0) & (x[:, 2] <= L)), "z outside the box at " + name
            if gas.get("walls"):
                r = 0.5 * cloud["d"]
                assert np.all(x[:, 1] >= r * (1 - 1e-6)), "a sphere through the bottom wall"
                assert np.all(L - x[:, 1] >= r * (1 - 1e-6)), "a sphere through the top wall"
    except AssertionError as err:
        raise AssertionError("%s\n%s\nlast counters %s" % (err, books_report(gas, dat),
                                                          dat[-1].tolist())) from None
    return dat


def assert_counts_near(serial, decomposed, columns=(1, 3)):
    """Counters at the end within 3/sqrt(n) of serial's n."""
    for c in columns:
        n = serial[-1, c]
        assert n > 0
        assert decomposed[-1, c] == pytest.approx(n, rel=3 / math.sqrt(n)), \
            (c, serial[-1].tolist(), decomposed[-1].tolist())


def staircase(gas, ranks=2):
    """Cell ranks of a diagonal staircase cut: rank 1 where i + j + k is
    above its middle value (two equal halves, each bounded by two staircase
    surfaces, one of them across the periodic ends)."""
    ijk = hdg.cell_indices(gas)
    s = ijk.sum(axis=1)
    return (s > 0.5 * s.max()).astype(int) * (ranks - 1)


def voronoi(gas, ranks=4, seed=5):
    """Cell ranks of a periodic Voronoi partition about ``ranks`` random
    points: irregular processor patches with many corners, as a graph
    partitioner (scotch) makes them (Debian's OpenFOAM ships scotch as a
    stub); every rank gets at least a tenth of the cells."""
    ijk = hdg.cell_indices(gas)
    cells = ijk.max(axis=0) + 1
    rng = np.random.default_rng(seed)
    while True:
        centres = rng.random((ranks, 3)) * cells
        d = (ijk[:, None, :] + 0.5) - centres[None, :, :]
        d -= cells * np.round(d / cells)
        owner = np.argmin((d ** 2).sum(axis=2), axis=1)
        if np.bincount(owner, minlength=ranks).min() >= 0.1 * len(owner):
            return owner


@pytest.fixture(scope="module")
def serial_3d(tmp_path_factory):
    gas = dense_3d(tmp_path_factory.mktemp("dense3d") / "serial")
    hdg.run_case(gas["directory"])
    return gas, assert_books(gas, steps=40)


@pytest.fixture(scope="module")
def serial_walls(tmp_path_factory):
    gas = dense_gas(tmp_path_factory.mktemp("walls") / "serial", walls=True)
    hdg.run_case(gas["directory"])
    return gas, assert_books(gas, steps=60)


# ------------------------------------------------- a. dense 2-D gas, 2 x 2

@pytest.mark.parametrize("seed", SEEDS)
def test_dense_gas_on_four_ranks_keeps_the_books_and_the_serial_counts(tmp_path, seed):
    """600 spheres at area fraction 0.35, cyclic both ways, 60 steps,
    decomposed in 2 x 2 (four processors meet at the centre and, across
    the cyclic patches, at the corners and edge middles)."""
    serial = dense_gas(tmp_path / "serial", seed=seed)
    hdg.run_case(serial["directory"])
    a = assert_books(serial, steps=60)
    # The scenario: a dense gas that agglomerates a good share of collisions
    assert a[-1, 1] > 1000 and a[-1, 3] > 0.2 * a[-1, 1]

    decomposed = dense_gas(tmp_path / "decomposed", seed=seed)
    hdg.run_case(decomposed["directory"], ranks=4, n=(2, 2, 1))
    b = assert_books(decomposed, steps=60)
    assert_counts_near(a, b)


# ---------------------------------------------------- b. dense 3-D gas

DECOMPOSITIONS_3D = [
    pytest.param(dict(ranks=4, method="simple", n=(1, 2, 2)), id="simple-1x2x2"),
    pytest.param(dict(ranks=4, method="simple", n=(2, 1, 2)), id="simple-2x1x2"),
    pytest.param(dict(ranks=2, method="manual", cells=staircase), id="staircase-2"),
    pytest.param(dict(ranks=4, method="manual", cells=voronoi), id="voronoi-4"),
    pytest.param(dict(ranks=4, method="hierarchical", n=(2, 2, 1)), id="hierarchical-2x2x1"),
]


@pytest.mark.parametrize("decomposition", DECOMPOSITIONS_3D)
def test_dense_3d_gas_decomposed_keeps_the_books(tmp_path, serial_3d, decomposition):
    """The 3-D periodic gas (1500 spheres, cyclic in x, y and z) decomposed
    five ways: the books exactly, the counts within 3/sqrt(n) of serial."""
    gas = dense_3d(tmp_path / "decomposed")
    kw = dict(decomposition)
    if kw["method"] == "manual":
        kw["cell_ranks"] = kw.pop("cells")(gas, kw["ranks"])
    hdg.run_case(gas["directory"], **kw)
    b = assert_books(gas, steps=40)
    serial, a = serial_3d
    assert a[-1, 1] > 3000 and a[-1, 3] > 0.05 * a[-1, 1]
    assert_counts_near(a, b)


# --------------------------------------------- c. dense gas between walls

@pytest.mark.parametrize("ranks, n", [(2, (2, 1, 1)), (4, (2, 2, 1))], ids=["2x1", "2x2"])
def test_dense_gas_between_walls_decomposed_keeps_the_books(tmp_path, serial_walls, ranks, n):
    """The dense 2-D gas between walls at y = 0 and y = L (cyclic in x):
    processor patches meet the walls. Books exactly (no sphere through a
    wall), collisions, agglomerations and wall collisions within
    3/sqrt(n) of serial."""
    gas = dense_gas(tmp_path / "decomposed", walls=True)
    hdg.run_case(gas["directory"], ranks=ranks, n=n)
    b = assert_books(gas, steps=60)
    serial, a = serial_walls
    assert a[-1, 5] > 20 and a[-1, 3] > 0.2 * a[-1, 1]
    assert_counts_near(a, b, columns=(1, 3, 5))


# ------------------------------- d. a wall beside the processor patch

def wall_case(directory, spheres, steps, dt=0.5e-3, phi=0.002, cells=10):
    """A box with walls at y = 0 and y = L (cyclic in x), ``cells`` (even)
    cells a side so that simple (2 1 1) cuts it at x = L/2; ``spheres``:
    (x - L/2, y, Ux, Uy) of each sphere of D; one write per step."""
    gas = hdg.make_case(str(directory), n=len(spheres), phi=phi, u_scale=0.01, seed=1,
                        coeffs=copy.deepcopy(materials.PAPER_COEFFS), delta_t=dt,
                        end_time=steps * dt, write_interval=1, walls=True, cells=cells)
    L, z = gas["L"], gas["positions"][0, 2]
    s = np.asarray(spheres, float)
    x = np.column_stack([s[:, 0] + 0.5 * L, s[:, 1], np.full(len(s), z)])
    U = np.column_stack([s[:, 2], s[:, 3], np.zeros(len(s))])
    hdg.write_cloud(gas["directory"], x, U, D, gas["density"])
    return gas


def serial_and_decomposed(tmp_path, name, builder, **decomposition):
    serial = builder(tmp_path / (name + "_serial"))
    hdg.run_case(serial["directory"])
    decomposed = builder(tmp_path / (name + "_decomposed"))
    hdg.run_case(decomposed["directory"], **decomposition)
    return serial, decomposed


def closest_approach(x1, U1, x2, U2, t):
    """Least distance of two straight paths over [0, t]."""
    d, w = np.subtract(x2, x1), np.subtract(U2, U1)
    s = min(max(-np.dot(d, w) / np.dot(w, w), 0.0), t)
    return np.linalg.norm(d + w * s)


def test_pair_beside_the_processor_patch_bounces_off_the_wall_and_agglomerates(tmp_path):
    """Sphere h, on rank 0, 10 um left of the processor patch x = L/2 and
    7 um above the bottom wall (2 um gap), U = (2, -1) cm/s; sphere l on
    rank 1 at rest 6 um right of the patch, 13 um above the wall. Steps of
    0.5 ms: h touches the wall at 0.2 ms (x = L/2 - 6 um), rebounds to
    (2, 1) cm/s and meets l at 0.4 ms (their straight paths never meet:
    only h's rebound, from a wall face of rank 0 only, brings them
    together) at 2.2 cm/s normal, below the critical 5.2 cm/s: they
    agglomerate on the processor boundary. Serial and decomposed end alike
    (1e-9 relative); serial as worked out here (1e-9 of the box)."""
    h, l = (-10e-6, 7e-6, 0.02, -0.01), (6e-6, 13e-6, 0.0, 0.0)
    steps, dt = 4, 0.5e-3
    # Without the wall they would not touch within the step
    assert closest_approach(h[:2], h[2:], l[:2], l[2:], dt) > 1.05 * D

    def builder(directory):
        return wall_case(directory, [h, l], steps, dt)
    serial, decomposed = serial_and_decomposed(tmp_path, "pair", builder, ranks=2, n=(2, 1, 1))
    L = serial["L"]
    for gas in (serial, decomposed):
        dat = assert_books(gas, steps=steps)
        # The scenario, in the first step: one wall collision, then one pair
        # collision, which agglomerates
        assert dat[0, [1, 3, 5, 6]].tolist() == [1, 1, 1, 1], dat[0]
        assert dat[-1, [1, 3, 5, 6]].tolist() == [1, 1, 1, 1], dat[-1]

    # By hand: contact at t = 0.4 ms with h at (-2, 7) um, l at (6, 13) um;
    # the agglomerate leaves their centre of mass (2, 10) um at their mean
    # velocity (1, 0.5) cm/s
    a = final_state(serial)
    assert a.shape == (1, 6)
    assert a[0, 0] == pytest.approx(2 ** (1 / 3) * D, rel=1e-12)
    t_after = steps * dt - 0.4e-3
    expected = np.array([0.5 * L + 2e-6 + 0.01 * t_after, 10e-6 + 0.005 * t_after])
    assert np.abs(a[0, 1:3] - expected).max() <= 1e-9 * L
    np.testing.assert_allclose(a[0, 3:5], [0.01, 0.005], rtol=1e-9, atol=1e-12)
    assert_same_state(a, final_state(decomposed), L)


@pytest.mark.parametrize("sign", [1, -1], ids=["to-rank-1", "to-rank-0"])
def test_wall_touched_on_one_rank_by_a_sphere_ending_on_the_other(tmp_path, sign):
    """A sphere 28 um from the processor patch and 7 um above the wall,
    crossing the patch at (8, -1) cm/s: it touches the wall at 0.2 ms, 12 um
    before the patch (on a wall face of the rank it starts on, more than a
    radius from the other rank's faces) and ends the step 12 um beyond the
    patch, 8 um above the wall, on the other rank; a second sphere at rest
    far away. Serial, by hand: rebound to (8, 1) cm/s, at (x0 + 80 um,
    13 um) after two steps; decomposed the same (1e-9), the wall collision
    counted once."""
    steps, dt = 2, 0.5e-3
    spheres = [(-sign * 28e-6, 7e-6, sign * 0.08, -0.01), (-sign * 60e-6, 100e-6, 0.0, 0.0)]

    def builder(directory):
        # 20 cells of 28 um: the neighbour range stays below half the period
        return wall_case(directory, spheres, steps, dt, phi=5e-4, cells=20)
    serial, decomposed = serial_and_decomposed(tmp_path, "cross", builder, ranks=2,
                                               n=(2, 1, 1))
    L = serial["L"]
    for gas in (serial, decomposed):
        dat = assert_books(gas, steps=steps)
        assert dat[-1, [1, 5, 6]].tolist() == [0, 1, 2], dat[-1]
    a = final_state(serial)
    moving = np.argmax(np.abs(a[:, 3]))
    np.testing.assert_allclose(a[moving, 3:5], [sign * 0.08, 0.01], rtol=1e-9, atol=1e-12)
    expected = [0.5 * L + sign * 52e-6, 13e-6]
    assert np.abs(a[moving, 1:3] - expected).max() <= 1e-9 * L
    assert_same_state(a, final_state(decomposed), L)


# ---------------------------------------- e. a wall beyond a cyclic patch

@pytest.mark.parametrize("sign", [1, -1], ids=["+x", "-x"])
@pytest.mark.parametrize("ranks", [1, 2], ids=["serial", "processorCyclic"])
def test_wall_beyond_the_cyclic_patch_is_touched(tmp_path, ranks, sign):
    """A channel, cyclic in x, walls at y = 0 and L: one sphere 30 um
    before the cyclic end (x = L - 30 um moving +x, or x = 30 um moving
    -x), centre 6.5 um above the bottom wall, U = (+-2, -0.2) cm/s, steps
    of 2 ms. It touches the wall at 0.75 ms, 15 um before the cyclic patch,
    and ends the step 10 um beyond it: in the frame of its end, across the
    periodic end, the wall face it touched is one of the other end's. It
    must rebound smoothly and elastically: U = (+-2, +0.2) cm/s (1e-9),
    at y = 7.5 um after the step and 11.5 um after two (1e-9 of the box),
    never closer to the wall than a radius, one wall collision counted. On
    two ranks (2 1 1) the cyclic patch is a processorCyclic one."""
    steps, dt = 2, 2e-3
    # 20 cells of 31 um a side: the neighbour range (4 displacements) stays
    # below half the period
    L = hdg.box_side(1, D, 2e-4)
    x0 = L - 30e-6 if sign > 0 else 30e-6
    gas = wall_case(tmp_path / "channel", [(x0 - 0.5 * L, 6.5e-6, sign * 0.02, -0.002)],
                    steps, dt, phi=2e-4, cells=20)
    assert gas["L"] == L
    hdg.run_case(gas["directory"], ranks=ranks, n=(ranks, 1, 1))
    dat = assert_books(gas, steps=steps)
    assert dat[0, 5] == 1 and dat[-1, 5] == 1 and dat[-1, 1] == 0, dat
    for k, name in enumerate(readers.cloud_times(gas["directory"])[1:], start=1):
        cloud = readers.read_cloud(gas["directory"], name)
        assert len(cloud["d"]) == 1
        x, U = cloud["positions"][0], cloud["U"][0]
        assert x[1] >= 0.5 * D * (1 - 1e-9), (name, x)
        np.testing.assert_allclose(U[:2], [sign * 0.02, 0.002], rtol=1e-9, atol=1e-13)
        expected = np.array([(x0 + sign * 0.02 * k * dt) % L,
                             0.5 * D + 0.002 * (k * dt - 0.75e-3)])
        dx = x[:2] - expected
        dx[0] -= L * np.round(dx[0] / L)
        assert np.abs(dx).max() <= 1e-9 * L, (name, x, expected)


# ----------------------------------------------- f. a decomposed restart

def property_counters(path):
    """The cohesiveHardSphere counters of a kinematicCloudOutputProperties."""
    with open(path) as fh:
        text = fh.read()
    # to the block's own closing line: a list inside it may be written
    # uniform, in braces (patchWallCollisions 9{0})
    block = re.search(r"\bcohesiveHardSphere\s*\{(.*?)^\s*\}\s*$", text, re.M | re.S)
    assert block, path
    return {key: int(value) for key, value in re.findall(r"(\w+)\s+(-?\d+);", block.group(1))}


def assert_processor_properties(gas, dat, ranks):
    """Every processor's output properties at every write after the start
    hold the counters of collisions.dat at that time."""
    directory = gas["directory"]
    checked = 0
    names = [t for t in os.listdir(os.path.join(directory, "processor0"))
             if re.fullmatch(r"[0-9.eE+-]+", t) and float(t) > 0]
    assert names
    for name in names:
        row = dat[np.argmin(np.abs(dat[:, 0] - float(name)))]
        assert row[0] == pytest.approx(float(name), rel=1e-9)
        expected = {"collisions": row[1], "bounces": row[2], "agglomerations": row[3],
                    "repeats": row[4], "wallCollisions": row[5]}
        for proc in range(ranks):
            path = os.path.join(directory, "processor%d" % proc, name, "uniform", "lagrangian",
                                "kinematicCloud", "kinematicCloudOutputProperties")
            assert os.path.isfile(path), path
            got = property_counters(path)
            assert {k: got.get(k) for k in expected} == expected, (path, got, expected)
            checked += 1
    return checked


def test_decomposed_restart_on_four_ranks_continues_the_same_counts(tmp_path):
    """The dense 2-D gas on 2 x 2 processors for 40 steps, unbroken (twice:
    the decomposed run is deterministic) and split at step 20 by a
    decomposed restart (startFrom latestTime): the counters exactly equal
    at every step, the books kept, and every processor's output
    properties at every write equal to collisions.dat."""
    ranks, n, steps = 4, (2, 2, 1), 40
    runs = []
    for k in range(2):
        gas = dense_gas(tmp_path / ("run%d" % k), seed=3, steps=steps)
        hdg.run_case(gas["directory"], ranks=ranks, n=n)
        runs.append(counters(gas["directory"]))
        assert_processor_properties(gas, runs[-1], ranks)
    np.testing.assert_array_equal(runs[0], runs[1])
    assert runs[0][-1, 3] > 100

    split = dense_gas(tmp_path / "split", seed=3, steps=steps)
    control = os.path.join(split["directory"], "system", "controlDict")
    set_entry(control, "endTime", repr(steps // 2 * split["deltaT"]))
    hdg.run_case(split["directory"], ranks=ranks, n=n)
    set_entry(control, "endTime", repr(steps * split["deltaT"]))
    set_entry(control, "startFrom", "latestTime")
    run_application(split["directory"], mpirun(ranks) + [SOLVER, "-parallel"], SOLVER + ".restart")
    run_application(split["directory"], ["reconstructPar", "-newTimes"], "reconstructPar.restart")
    b = counters(split["directory"])
    assert b.shape == runs[0].shape
    np.testing.assert_array_equal(b[:, 1:], runs[0][:, 1:])
    assert_books(split, steps=steps)
    assert assert_processor_properties(split, b, ranks) == ranks * 4
