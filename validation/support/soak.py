"""Long runs of small gases (validation/cloud/test_soak.py, and decomposed
in validation/parallel): 10^5 steps each, the solver's resident memory
sampled as it runs."""
import copy
import os
import subprocess
import threading
import time

import numpy as np

from cohesivehs import materials, readers
from cohesivehs.cases import gas as hdg
from cohesivehs.foamfile import set_entries
from cohesivehs.run import run_application

from .cloud import D, set_entry
from .walls import walls_with

STEPS = 100000
N = 60
SOLVER = "icoUncoupledKinematicParcelFoam"


def _full_precision(gas):
    set_entries(os.path.join(gas["directory"], "system", "controlDict"),
                {"writeFormat": "ascii", "writePrecision": "17"})
    return gas


def elastic_gas(directory):
    """A periodic box of N spheres, e = 1, f = 0, no cohesion, no forces:
    the kinetic energy is an invariant."""
    coeffs = copy.deepcopy(materials.PAPER_COEFFS)
    coeffs.update(e=1.0, f=0.0, cohesion="none")
    dt = 0.2 * D / 0.05
    return _full_precision(hdg.make_case(
        str(directory), n=N, phi=0.2, u_scale=0.05, seed=1, coeffs=coeffs, delta_t=dt,
        end_time=STEPS * dt, write_interval=STEPS, omega_scale=1000))


def walled_gas(directory):
    """A dense agglomerating gas of N spheres (the paper's law, cohesive,
    spinning) between adhesive walls, at twice the critical sticking speed:
    it bounces at first and agglomerates as it cools; the bottom wall
    deposits what it captures, the top one holds it in flight, so that
    agglomerates fly, and meet the deposits, to the end."""
    coeffs = copy.deepcopy(materials.PAPER_COEFFS)
    coeffs["walls"] = walls_with(deposition="on", patches={"top": {"deposition": "off"}})
    u = 0.1
    dt = 0.2 * D / u
    gas = _full_precision(hdg.make_case(
        str(directory), n=N, phi=0.25, u_scale=u, seed=3, coeffs=coeffs, delta_t=dt,
        end_time=STEPS * dt, write_interval=STEPS // 2, omega_scale=1000, walls=True))
    set_entry(os.path.join(gas["directory"], "constant", "kinematicCloudProperties"),
              "patchInteractionModel", "cohesiveHardSphere")
    return gas


def run_sampled(gas, timeout=900):
    """blockMesh and the solver (serial), the solver's resident memory
    [MB] sampled every 20 ms: the (seconds from its start, MB) samples."""
    directory = gas["directory"]
    run_application(directory, ["blockMesh"])
    samples = []
    with open(os.path.join(directory, "log." + SOLVER), "w") as log:
        proc = subprocess.Popen([SOLVER, "-case", directory], stdout=log,
                                stderr=subprocess.STDOUT)
        start = time.monotonic()

        def sample():
            status = "/proc/%d/status" % proc.pid
            while proc.poll() is None:
                try:
                    with open(status) as fh:
                        for line in fh:
                            if line.startswith("VmRSS:"):
                                samples.append((time.monotonic() - start,
                                                int(line.split()[1]) / 1024.0))
                except OSError:
                    break
                time.sleep(0.02)

        sampler = threading.Thread(target=sample)
        sampler.start()
        try:
            proc.wait(timeout=timeout)
        finally:
            if proc.poll() is None:
                proc.kill()
            sampler.join()
    assert proc.returncode == 0, open(os.path.join(directory, "log." + SOLVER)).read()[-3000:]
    return samples


def kinetic_energy(gas, time_name):
    """Translational and rotational kinetic energy of the cloud [J]."""
    cloud = readers.read_cloud(gas["directory"], time_name)
    m = cloud["rho"] * np.pi * cloud["d"] ** 3 / 6
    omega = readers.angular_velocity(cloud)
    inertia = 0.1 * m * cloud["d"] ** 2
    return float(0.5 * (m * (cloud["U"] ** 2).sum(axis=1)).sum()
                 + 0.5 * (inertia * (omega ** 2).sum(axis=1)).sum())


def assert_books(gas):
    """At the end: parcels = N - agglomerations - depositions, and the mass
    in flight plus the deposited mass the initial (1e-12); the model itself
    stops the run at the first step whose books do not hold."""
    c = readers.read_collisions(gas["directory"])
    cloud = readers.read_cloud(gas["directory"], STEPS * gas["deltaT"])
    deposited = sum(c[k][-1] for k in c if k.endswith("DepositedMass"))
    depositions = sum(c[k][-1] for k in c if k.endswith("Depositions"))
    assert len(c["Time"]) == STEPS
    assert cloud["n"] == c["parcels"][-1] == N - c["agglomerations"][-1] - depositions
    m0 = N * gas["mass"]
    in_flight = float((cloud["rho"] * np.pi * cloud["d"] ** 3 / 6).sum())
    assert abs(in_flight + deposited - m0) <= 1e-12 * m0
    return c
