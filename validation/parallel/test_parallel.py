"""collisionModel cohesiveHardSphere decomposed: decomposePar into two slabs
across x, mpirun -np 2 ... -parallel, reconstructPar, against the same case
in serial.

The processor boundary of a periodic box is twice a boundary: the middle
slab face (processor patch) and the cyclic x faces (processorCyclic). A
pair across either collides on both processors from the same states, so the
velocities and spins agree with the serial run to round-off (checked to
1e-9 relative); gas statistics to 3/sqrt(collisions); conservation of mass
and of the parcel count exactly (to 1e-12 for the mass summed in double).
"""
import copy
import math
import os
import re
import subprocess

import numpy as np
import pytest

from cohesivehs import materials, readers
from cohesivehs.cases import gas as hdg
from cohesivehs.theory import kinetic as kt

from support.cloud import (D, agglomerating_gas, assert_agglomeration_books, counters, elastic_coeffs, gas_run, set_entry)

RANKS = 2


def pair_case(directory, coeffs, x, U, omega, u=0.05, steps=12):
    """Two spheres of diameter D at x (2, 2) in the mid-plane of a periodic
    box, with velocities U and spins omega about z, steps of 0.25 D/u."""
    dt = 0.25 * D / u
    gas = hdg.make_case(str(directory), n=2, phi=0.01, u_scale=u, seed=1, coeffs=coeffs,
                        delta_t=dt, end_time=steps * dt, write_interval=steps)
    mass = gas["mass"]
    z = gas["positions"][0, 2]
    positions = np.column_stack([np.asarray(x, float), [z, z]])
    velocities = np.column_stack([np.asarray(U, float), [0, 0]])
    spin = np.zeros((2, 3))
    spin[:, 2] = omega
    hdg.write_cloud(gas["directory"], positions, velocities, D, gas["density"],
                    0.1 * mass * D**2 * spin)
    return gas


def final_state(gas):
    """The parcels at the last write: rows of (d, x, y, Ux, Uy, omega_z),
    positions folded into the box, sorted."""
    directory = gas["directory"]
    cloud = readers.read_cloud(directory, readers.cloud_times(directory)[-1])
    x = cloud["positions"][:, :2] % gas["L"]
    w = readers.angular_velocity(cloud)[:, 2]
    rows = np.column_stack([cloud["d"], x, cloud["U"][:, :2], w])
    return rows[np.lexsort(rows.T[::-1])]


def assert_same_state(a, b, L):
    """Rows of final_state equal to 1e-9 relative, positions up to the
    period."""
    assert a.shape == b.shape
    np.testing.assert_allclose(b[:, [0, 3, 4, 5]], a[:, [0, 3, 4, 5]], rtol=1e-9, atol=1e-12)
    dx = b[:, 1:3] - a[:, 1:3]
    dx -= L * np.round(dx / L)
    assert np.abs(dx).max() <= 1e-9 * L


def serial_and_parallel(tmp_path, name, **pair):
    serial = pair_case(tmp_path / (name + "_serial"), **pair)
    hdg.run_case(serial["directory"])
    parallel = pair_case(tmp_path / (name + "_parallel"), **pair)
    hdg.run_case(parallel["directory"], ranks=RANKS)
    return serial, parallel


def cohesive_coeffs():
    return copy.deepcopy(materials.PAPER_COEFFS)


def pair_across(L, at, u, offset=0.3):
    """Two spheres meeting head-on, slightly off-centre, at x = at (folded
    into the box)."""
    y = 0.5 * L
    return dict(x=[[(at - 1.6 * D) % L, y], [(at + 1.6 * D) % L, y + offset * D]],
                U=[[u, 0.2 * u], [-u, 0.0]], omega=[2e3, -5e3], u=u)


@pytest.mark.parametrize("where", ["processor", "cyclic"])
@pytest.mark.parametrize("u, parcels", [(0.5, 2), (0.01, 1)], ids=["bounce", "agglomerate"])
def test_pair_across_the_boundary_collides_as_in_serial(tmp_path, where, u, parcels):
    """Bouncing at 0.5 m/s, agglomerating at 1 cm/s (below the critical
    5.2 cm/s), across the middle processor patch or the processorCyclic one;
    each side counts the collision once, the agglomerate exists once."""
    L = hdg.box_side(2, D, 0.01)
    at = 0.5 * L if where == "processor" else 0.0
    serial, parallel = serial_and_parallel(tmp_path, "pair_" + where, coeffs=cohesive_coeffs(),
                                           **pair_across(L, at, u=u))
    a, b = final_state(serial), final_state(parallel)
    assert a.shape == (parcels, 6)
    assert_same_state(a, b, L)
    # The agglomerate takes its parents' smaller key, (0 0), whichever
    # processor makes it (across the cyclic patch: the second one)
    for gas in (serial, parallel) if parcels == 1 else ():
        cloud = readers.read_cloud(gas["directory"], readers.cloud_times(gas["directory"])[-1])
        assert (int(cloud["origProc"][0]), int(cloud["origId"][0])) == (0, 0)
    if parcels == 1:
        assert a[0, 0] == pytest.approx(2 ** (1 / 3) * D, rel=1e-12)
    for gas in (serial, parallel):
        dat = counters(gas["directory"])
        assert dat[-1, [1, 3, 6]].tolist() == [1, 2 - parcels, parcels]


def test_gas_collision_rate_on_two_ranks_is_serials_and_enskogs(tmp_path):
    rates = {}
    for ranks in (1, RANKS):
        gas = gas_run(tmp_path / ("gas%d" % ranks), elastic_coeffs(), n=600, phi=0.2,
                      t_over=30, ranks=ranks)
        dat = counters(gas["directory"])
        collisions = dat[-1, 1]
        rates[ranks] = 2 * collisions / (gas["n"] * dat[-1, 0])
        m = gas["mass"]
        omega = kt.enskog_collision_frequency(gas["n"] / gas["L"] ** 2, D, m * 0.05**2, m,
                                              gas["phi"])
        assert collisions > 4000
        assert rates[ranks] == pytest.approx(omega, rel=3 / math.sqrt(collisions) + 0.03)
        for name in readers.cloud_times(gas["directory"]):
            cloud = readers.read_cloud(gas["directory"], name)
            assert len(cloud["d"]) == gas["n"]
            energy = 0.5 * m * (cloud["U"] ** 2).sum()
            assert energy == pytest.approx(gas["n"] * m * 0.05**2, rel=1e-12)
    assert rates[RANKS] == pytest.approx(rates[1], rel=3 / math.sqrt(collisions))


def test_agglomeration_on_two_ranks_conserves_mass_and_parcels(tmp_path):
    gas = agglomerating_gas(tmp_path / "agg")
    hdg.run_case(gas["directory"], ranks=RANKS)
    dat = counters(gas["directory"])
    assert dat[-1, 3] > 100
    assert_agglomeration_books(gas, dat)


def test_two_rank_runs_are_deterministic_and_restart_exactly(tmp_path):
    """The same decomposition twice gives the same counters, and so does a
    run split by a parallel restart; reconstructPar keeps them."""
    runs = []
    for k in range(2):
        gas = agglomerating_gas(tmp_path / ("run%d" % k))
        hdg.run_case(gas["directory"], ranks=RANKS)
        runs.append(counters(gas["directory"]))
    np.testing.assert_array_equal(runs[0], runs[1])

    split = agglomerating_gas(tmp_path / "split")
    control = os.path.join(split["directory"], "system", "controlDict")
    set_entry(control, "endTime", repr(50 * split["deltaT"]))
    hdg.run_case(split["directory"], ranks=RANKS)
    set_entry(control, "endTime", repr(100 * split["deltaT"]))
    set_entry(control, "startFrom", "latestTime")
    subprocess.run(["mpirun", "-np", str(RANKS), "icoUncoupledKinematicParcelFoam",
                    "-parallel", "-case", split["directory"]], check=True, capture_output=True)
    subprocess.run(["reconstructPar", "-latestTime", "-case", split["directory"]],
                   check=True, capture_output=True)
    b = counters(split["directory"])
    np.testing.assert_array_equal(runs[0][:, 1:], b[:, 1:])
    assert b[-1, 3] > 100
    # reconstructPar carries the counters the next run starts from
    last = readers.cloud_times(split["directory"])[-1]
    props = os.path.join(split["directory"], last, "uniform", "lagrangian", "kinematicCloud",
                         "kinematicCloudOutputProperties")
    with open(props) as fh:
        text = fh.read()
    for column, key in ((1, "collisions"), (3, "agglomerations"), (4, "repeats")):
        assert re.search(r"\b%s\s+(\d+);" % key, text).group(1) == "%d" % b[-1, column]
