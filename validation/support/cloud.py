"""The cloud tests' helpers that tests of several tiers use (from
test_cloud.py): the two-particle tutorial, the counters of a case, an entry
of a case's dictionary, the spheres of a read cloud, the elastic and the
agglomerating periodic gases and the books of an agglomerating gas.
"""
import copy
import math
import os

import numpy as np
import pytest

from cohesivehs import foamfile, materials, readers
from cohesivehs.cases import gas as hdg

TOP = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..")
TUTORIAL = os.path.join(TOP, "tutorials", "twoParticleCollision")
D = materials.D


COLUMNS = ("time", "collisions", "bounces", "agglomerations", "repeats", "wallCollisions",
           "parcels")


def counters(case):
    """collisions.dat of a case over all its start times, as plotCollisions
    reads it: columns time, collisions, bounces, agglomerations, repeats,
    wallCollisions, parcels."""
    c = readers.read_collisions(case)
    return np.column_stack([c[k] for k in COLUMNS])


def set_entry(path, key, value):
    foamfile.set_entries(path, {key: str(value)}, indented=True)


def spheres_of(cloud):
    """(origId order) U, omega of the parcels of a read cloud."""
    order = np.argsort(cloud["origId"])
    return cloud["U"][order], readers.angular_velocity(cloud)[order], cloud["positions"][order]


def elastic_coeffs(e=1.0):
    c = copy.deepcopy(materials.PAPER_COEFFS)
    c.update(e=e, f=0.0, cohesion="none")
    return c


def gas_run(directory, coeffs, n=400, phi=0.2, u=0.05, dt_over=0.2, t_over=40, seed=1,
            writes=4, ranks=1, **kw):
    """A gas of n disks of 10 um, steps of dt_over d/u to t_over d/u, on
    ranks processors."""
    dt = dt_over * D / u
    steps = int(round(t_over / dt_over))
    gas = hdg.make_case(str(directory), n=n, phi=phi, u_scale=u, seed=seed, coeffs=coeffs,
                        delta_t=dt, end_time=steps * dt,
                        write_interval=max(1, steps // writes), **kw)
    hdg.run_case(gas["directory"], ranks=ranks)
    return gas


def agglomerating_gas(directory, end_steps=100):
    coeffs = copy.deepcopy(materials.PAPER_COEFFS)
    u = 0.03
    dt = 0.2 * D / u
    return hdg.make_case(str(directory), n=400, phi=0.25, u_scale=u, seed=3, coeffs=coeffs,
                         delta_t=dt, end_time=end_steps * dt, write_interval=25,
                         omega_scale=1000)


def assert_agglomeration_books(gas, dat):
    """At every write of the gas: its initial mass (1e-12), N0 -
    agglomerations parcels as counted, one particle each, all in the box."""
    m0 = gas["n"] * gas["mass"]
    L = gas["L"]
    for name in readers.cloud_times(gas["directory"]):
        cloud = readers.read_cloud(gas["directory"], name)
        t = readers.time_value(name)
        row = dat[np.argmin(np.abs(dat[:, 0] - t))] if t > 0 else [0, 0, 0, 0, 0, 0, gas["n"]]
        mass = (cloud["rho"] * math.pi * cloud["d"] ** 3 / 6).sum()
        assert mass == pytest.approx(m0, rel=1e-12)
        assert len(cloud["d"]) == gas["n"] - row[3] == row[6]
        assert np.all(cloud["nParticle"] == 1)
        x = cloud["positions"]
        assert np.all((x[:, :2] >= 0) & (x[:, :2] <= L))
