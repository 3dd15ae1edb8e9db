"""collisionModel cohesiveHardSphere in OpenFOAM's cloud, case by case:
the two-particle tutorial against the calculator, a periodic hard-disk gas
against kinetic theory, agglomeration's bookkeeping, restarts, and the cases
the model refuses. Decomposed runs: parallel/test_parallel.py (and
parallel/test_cloud_parallel.py, the gathered positions serial and on four
ranks).

Tolerances: the tutorial's velocities and spins come from the same law in
double precision, so they agree with the calculator to 1e-9 relative (and
in fact to ~1e-13). The gas statistics are Poisson counts: a measured rate
is checked to 3/sqrt(collisions) plus 3% for Henderson's approximation of
chi; Haff's law to 10% (its homogeneous cooling ignores the Sonine
correction and the slow clustering of a finite box).
"""
import copy
import math
import os
import re
import shutil
import subprocess

import numpy as np
import pytest

from cohesivehs import calculator as cc
from cohesivehs import foamfile, materials, readers
from cohesivehs.benchmark import speed
from cohesivehs.cases import channel
from cohesivehs.cases import gas as hdg
from cohesivehs.run import run_application
from cohesivehs.theory import kinetic as kt

from support.cloud import (D, TOP, TUTORIAL, agglomerating_gas, assert_agglomeration_books,
                           counters, elastic_coeffs, gas_run, set_entry, spheres_of)

S45 = math.sqrt(0.5)


# --------------------------------------------------------- two particles

@pytest.fixture(scope="module")
def fig4_cases(tmp_path_factory):
    top = tmp_path_factory.mktemp("fig4") / "twoParticleCollision"
    shutil.copytree(TUTORIAL, top)
    subprocess.run(["./Allclean"], cwd=top, check=True, capture_output=True)
    subprocess.run(["./Allrun"], cwd=top, check=True, capture_output=True)
    return top


def fig4_calculator(cohesion):
    coeffs = copy.deepcopy(materials.PAPER_COEFFS)
    coeffs["cohesion"] = cohesion
    p = cc.pair_at_contact(15e-6, 10e-6, (S45, S45, 0), (0.07, 0, 0), (-0.035, 0, 0))
    (r,) = cc.run(coeffs, [p])
    return r


@pytest.mark.parametrize("case,cohesion", [("classic", "none"), ("cohesive", "hamakerContact"),
                                           ("cyclic", "none")])
def test_two_particle_case_matches_calculator(fig4_cases, case, cohesion):
    directory = str(fig4_cases / case)
    expected = fig4_calculator(cohesion)
    before = readers.read_cloud(directory, "0.001")
    after = readers.read_cloud(directory, "0.0011")
    last = readers.read_cloud(directory, "0.002")
    U, omega, _ = spheres_of(after)
    for i, key in enumerate(("1", "2")):
        np.testing.assert_allclose(U[i], expected["U" + key], rtol=1e-9, atol=1e-9 * 0.07)
        np.testing.assert_allclose(omega[i], expected["omega" + key], rtol=1e-9,
                                   atol=1e-9 * np.abs(expected["omega2"]).max())
    # Contact solved within the step (t_c = 1.005 ms): the particles leave
    # the contact point on straight lines with their new velocities
    U0, _, x0 = spheres_of(before)
    _, _, x2 = spheres_of(last)
    t_c = 1.005e-3
    for i in range(2):
        at_contact = x0[i] + U0[i] * (t_c - 1e-3)
        expected_end = at_contact + U[i] * (2e-3 - t_c)
        if case == "cyclic":   # may have crossed the 1 mm periodic length
            shift = np.round((x2[i] - expected_end)[0] / 1e-3) * 1e-3
            expected_end[0] += shift
        np.testing.assert_allclose(x2[i], expected_end, rtol=0, atol=1e-12)
    dat = counters(directory)
    assert dat[-1, 1] == 1 and dat[-1, 2] == 1 and dat[-1, 3] == 0 and dat[-1, 6] == 2


def test_cyclic_pair_collides_as_the_direct_pair(fig4_cases):
    direct = spheres_of(readers.read_cloud(str(fig4_cases / "classic"), "0.0011"))
    cyclic = spheres_of(readers.read_cloud(str(fig4_cases / "cyclic"), "0.0011"))
    np.testing.assert_allclose(cyclic[0], direct[0], rtol=1e-9, atol=1e-11)
    np.testing.assert_allclose(cyclic[1], direct[1], rtol=1e-9, atol=1e-6)


# ----------------------------------------------------- periodic disk gas

def collision_frequency(gas):
    dat = counters(gas["directory"])
    t, collisions = dat[-1, 0], dat[-1, 1]
    return 2 * collisions / (gas["n"] * t), collisions


def min_distance_over_sigma(positions, L):
    d = positions[:, None, :2] - positions[None, :, :2]
    d -= L * np.round(d / L)
    r = np.sqrt((d**2).sum(-1))
    np.fill_diagonal(r, np.inf)
    return r.min() / D


@pytest.mark.parametrize("phi", [0.1, 0.3])
def test_hard_disk_gas_collision_frequency_is_enskogs(tmp_path, phi):
    gas = gas_run(tmp_path / "gas", elastic_coeffs(), phi=phi, t_over=60 if phi < 0.2 else 30)
    m = gas["mass"]
    T = m * 0.05**2   # exact: the initial velocities are scaled to it, e = 1
    omega = kt.enskog_collision_frequency(gas["n"] / gas["L"] ** 2, D, T, m, phi)
    measured, collisions = collision_frequency(gas)
    assert collisions > 4000
    assert measured == pytest.approx(omega, rel=3 / math.sqrt(collisions) + 0.03)
    # Elastic, frictionless: kinetic energy constant; no pair left overlapping
    for name in readers.cloud_times(gas["directory"]):
        cloud = readers.read_cloud(gas["directory"], name)
        energy = 0.5 * m * (cloud["U"] ** 2).sum()
        assert energy == pytest.approx(gas["n"] * m * 0.05**2, rel=1e-12)
        assert min_distance_over_sigma(cloud["positions"], gas["L"]) > 1 - 1e-9
        assert len(cloud["d"]) == gas["n"]


def test_hard_disk_gas_cools_by_haffs_law(tmp_path):
    e, phi, n, u = 0.9, 0.1, 1000, 0.05
    L = hdg.box_side(n, D, phi)
    m = materials.sphere_mass(D, materials.RHO)
    T0 = m * u**2
    omega0 = kt.enskog_collision_frequency(n / L**2, D, T0, m, phi)
    tau = 4 / ((1 - e**2) * omega0)
    gas = gas_run(tmp_path / "haff", elastic_coeffs(e), n=n, phi=phi, seed=2, dt_over=0.1,
                  t_over=3 * tau * u / D, writes=10)
    checked = 0
    for name in readers.cloud_times(gas["directory"])[1:]:
        cloud = readers.read_cloud(gas["directory"], name)
        T = 0.5 * m * (cloud["U"][:, :2] ** 2).sum(1).mean()
        t = readers.time_value(name)
        assert T == pytest.approx(kt.haff_temperature(t, T0, e, omega0), rel=0.10)
        checked += 1
    assert checked >= 8 and T < 0.2 * T0


def test_collision_count_independent_of_time_step(tmp_path):
    """From 0.02 to 5 d/u per step (several diameters of relative
    displacement): the same initial gas gives the same count within
    statistics."""
    counts = {}
    for dt_over in (0.02, 0.5, 2.0, 5.0):
        gas = gas_run(tmp_path / ("dt%g" % dt_over), elastic_coeffs(), phi=0.3,
                      dt_over=dt_over, t_over=40, writes=1)
        counts[dt_over] = collision_frequency(gas)[1]
    reference = counts[0.02]
    assert reference > 15000
    for dt_over, c in counts.items():
        assert c == pytest.approx(reference, rel=3 * math.sqrt(2 / reference)), counts


# ----------------------------------------------------------- agglomeration

def test_agglomeration_conserves_mass_and_counts_parcels(tmp_path):
    gas = agglomerating_gas(tmp_path / "agg")
    hdg.run_case(gas["directory"])
    dat = counters(gas["directory"])
    assert np.all(np.diff(dat[:, 1:6], axis=0) >= 0)
    assert np.all(dat[:, 3] <= dat[:, 1])
    assert dat[-1, 3] > 100                       # it does agglomerate
    assert_agglomeration_books(gas, dat)


def test_restart_continues_the_same_counts(tmp_path):
    full = agglomerating_gas(tmp_path / "full")
    hdg.run_case(full["directory"])
    split = agglomerating_gas(tmp_path / "split")
    control = os.path.join(split["directory"], "system", "controlDict")
    set_entry(control, "endTime", repr(50 * split["deltaT"]))
    hdg.run_case(split["directory"])
    set_entry(control, "endTime", repr(100 * split["deltaT"]))
    set_entry(control, "startFrom", "latestTime")
    subprocess.run(["icoUncoupledKinematicParcelFoam", "-case", split["directory"]],
                   check=True, capture_output=True)
    a, b = counters(full["directory"]), counters(split["directory"])
    assert a.shape == b.shape
    np.testing.assert_array_equal(a[:, 1:], b[:, 1:])
    assert a[-1, 3] > 100


# ------------------------------------------------------------ refusals

def failing_run(directory, *command):
    proc = subprocess.run(list(command), cwd=directory, capture_output=True, text=True)
    assert proc.returncode != 0
    return " ".join((proc.stdout + proc.stderr).split())


def test_parcels_of_several_particles_are_refused(tmp_path):
    gas = hdg.make_case(str(tmp_path / "np"), n=20, phi=0.1, coeffs=elastic_coeffs(), seed=4)
    path = os.path.join(gas["directory"], "0", "lagrangian", "kinematicCloud", "nParticle")
    with open(path) as fh:
        text = fh.read()
    with open(path, "w") as fh:
        fh.write(text.replace("\n1\n", "\n2\n", 1))
    subprocess.run(["blockMesh"], cwd=gas["directory"], check=True, capture_output=True)
    msg = failing_run(gas["directory"], "icoUncoupledKinematicParcelFoam")
    assert "nParticle = 2" in msg and "one particle" in msg


def test_steady_cloud_is_refused(tmp_path):
    gas = hdg.make_case(str(tmp_path / "steady"), n=20, phi=0.1, coeffs=elastic_coeffs(), seed=4)
    set_entry(os.path.join(gas["directory"], "constant", "kinematicCloudProperties"),
              "transient", "no; calcFrequency 1; maxTrackTime 1e-3")
    subprocess.run(["blockMesh"], cwd=gas["directory"], check=True, capture_output=True)
    msg = failing_run(gas["directory"], "icoUncoupledKinematicParcelFoam")
    assert "needs a transient cloud" in msg


# ------------------------------------------------------------------ walls

def test_wall_is_touched_by_the_surface(tmp_path):
    """Particle 1 of the Fig. 4 box sent at the bottom wall (y = 0): it
    rebounds smoothly with restitution 1 when its surface touches, its
    centre one radius from the wall."""
    case = tmp_path / "wall"
    shutil.copytree(os.path.join(TUTORIAL, "classic"), case)
    props = case / "constant" / "kinematicCloudProperties"
    text = props.read_text()
    text = text.replace("U0              (0.07 0 0);", "U0              (0.1 -0.3 0);")
    text = text.replace("U0              (-0.035 0 0);", "U0              (0 0 0);")
    props.write_text(text)
    subprocess.run(["./Allclean"], cwd=case, check=True, capture_output=True)
    subprocess.run(["./Allrun"], cwd=case, check=True, capture_output=True)
    first = spheres_of(readers.read_cloud(str(case), "0.0001"))
    last = spheres_of(readers.read_cloud(str(case), "0.002"))
    r = 7.5e-6
    x1 = first[2][0]
    t_wall = 1e-4 + (x1[1] - r) / 0.3
    assert 1e-4 < t_wall < 2e-3
    expected = np.array([x1[0] + 0.1 * (2e-3 - 1e-4), r + 0.3 * (2e-3 - t_wall), x1[2]])
    np.testing.assert_allclose(last[2][0], expected, rtol=0, atol=1e-12)
    np.testing.assert_allclose(last[0][0], [0.1, 0.3, 0], rtol=1e-14, atol=1e-15)
    np.testing.assert_array_equal(last[1][0], [0, 0, 0])
    dat = counters(str(case))
    assert dat[-1, 5] == 1 and dat[-1, 1] == 0


# ------------------------------------------- randomNonOverlappingInjection

def injection_case(directory, source="classic", n=2000, seed=1, velocity="zero",
                   fluid=None, end_steps=1):
    """A Fig. 4 box (walls all round, or cyclic in x) filled by
    randomNonOverlappingInjection; returns the cloud after end_steps."""
    case = directory / source
    shutil.copytree(os.path.join(TUTORIAL, source), case)
    props = case / "constant" / "kinematicCloudProperties"
    text = props.read_text()
    a, b = text.index("    injectionModels"), text.index("    dispersionModel")
    injection = {
        "type": "randomNonOverlappingInjection", "SOI": "0", "massTotal": "0",
        "parcelBasisType": "fixed", "nParticle": "1", "nParticles": str(n),
        "seed": str(seed), "velocity": velocity, "minGap": "0",
        "sizeDistribution": {"type": "fixedValue",
                             "fixedValueDistribution": {"value": "10e-6"}},
    }
    text = text[:a] + foamfile.foam_dict({"injectionModels": {"particles": injection}}, "    ") \
        + "\n\n" + text[b:]
    props.write_text(text)
    control = case / "system" / "controlDict"
    set_entry(str(control), "endTime", repr(end_steps * 1e-5))
    set_entry(str(control), "writeInterval", "1")
    if fluid is not None:
        u = case / "0.orig" / "U"
        u.write_text(re.sub(r"internalField\s+uniform\s+\([^)]*\);",
                            "internalField uniform (%g %g %g);" % tuple(fluid), u.read_text()))
    subprocess.run(["./Allclean"], cwd=case, check=True, capture_output=True)
    proc = subprocess.run(["./Allrun"], cwd=case, capture_output=True, text=True)
    log = (case / "log.icoUncoupledKinematicParcelFoam").read_text()
    return case, log


def test_random_injection_places_exactly_n_apart_and_clear_of_walls(tmp_path):
    case, log = injection_case(tmp_path / "a", n=2000)
    cloud = readers.read_cloud(str(case), "1e-05")
    x = cloud["positions"]
    assert len(x) == 2000 and np.all(cloud["nParticle"] == 1)
    gap = np.sqrt(((x[:, None, :2] - x[None, :, :2]) ** 2).sum(-1))
    np.fill_diagonal(gap, np.inf)
    assert gap.min() >= D * (1 - 1e-12)
    # The box is 1 mm x 0.6 mm with walls: centres one radius clear of them
    r = D / 2
    assert x[:, 0].min() >= r and x[:, 0].max() <= 1e-3 - r
    assert x[:, 1].min() >= r and x[:, 1].max() <= 0.6e-3 - r
    # 2000 particles fill the box: about 26% of its area, spread over it
    assert np.histogram(x[:, 0], bins=4, range=(0, 1e-3))[0].min() > 400
    # Reproducible from the seed, and the seed matters
    again, _ = injection_case(tmp_path / "b", n=2000)
    other, _ = injection_case(tmp_path / "c", n=2000, seed=2)
    np.testing.assert_array_equal(readers.read_cloud(str(again), "1e-05")["positions"], x)
    assert not np.array_equal(readers.read_cloud(str(other), "1e-05")["positions"], x)


def test_random_injection_respects_periodic_images_and_fluid_velocity(tmp_path):
    case, _ = injection_case(tmp_path / "p", source="cyclic", n=2500, velocity="fluid",
                             fluid=(0.02, 0, 0))
    cloud = readers.read_cloud(str(case), "1e-05")
    x = cloud["positions"]
    assert len(x) == 2500
    d = x[:, None, :2] - x[None, :, :2]
    d[..., 0] -= 1e-3 * np.round(d[..., 0] / 1e-3)      # cyclic in x, 1 mm
    gap = np.sqrt((d**2).sum(-1))
    np.fill_diagonal(gap, np.inf)
    assert gap.min() >= D * (1 - 1e-12)
    np.testing.assert_allclose(cloud["U"], np.tile([0.02, 0, 0], (2500, 1)), atol=1e-15)


def test_random_injection_refuses_what_it_cannot_do(tmp_path):
    _, log = injection_case(tmp_path / "dense", n=7000)
    assert "Placed only" in log and "nParticles = 7000" in log
    _, log = injection_case(tmp_path / "word", n=10, velocity="flow")
    assert "keyword 'velocity'" in log and "velocity = flow" in log


# ------------------------------------------------------ overlapping pairs

def test_overlapping_pairs_collide_if_approaching_and_are_left_if_not(tmp_path):
    """Pairs found overlapping by 10% of a diameter: the approaching one is
    collided at once (e = 1, f = 0, head-on, equal masses: the velocities
    swap, no explosion), the separating one is left to separate."""
    gas = hdg.make_case(str(tmp_path / "overlap"), n=4, phi=0.01, coeffs=elastic_coeffs(),
                        seed=5, delta_t=1e-5, end_time=1e-5, write_interval=1)
    L, z = gas["L"], gas["positions"][0, 2]
    x = np.array([[0.2 * L, 0.3 * L, z], [0.2 * L + 0.9 * D, 0.3 * L, z],
                  [0.7 * L, 0.7 * L, z], [0.7 * L + 0.9 * D, 0.7 * L, z]])
    U = np.array([[0.01, 0, 0], [-0.01, 0, 0], [-0.01, 0, 0], [0.01, 0, 0]])
    # Start one step back along their paths: the cloud takes x - U dt as
    # where each particle began the step it is collided in
    hdg.write_cloud(gas["directory"], x - U * 1e-5, U, D, materials.RHO)
    hdg.run_case(gas["directory"])
    cloud = readers.read_cloud(gas["directory"], "1e-05")
    Uafter = cloud["U"][np.argsort(cloud["origId"])]
    np.testing.assert_allclose(Uafter, [[-0.01, 0, 0], [0.01, 0, 0], [-0.01, 0, 0],
                                        [0.01, 0, 0]], rtol=0, atol=1e-15)
    log = open(os.path.join(gas["directory"], "log.icoUncoupledKinematicParcelFoam")).read()
    assert "1 pairs collided while overlapping" in log
    assert counters(gas["directory"])[-1, 1] == 1


# ----------------------------------------------------------------- DPMFoam

def test_dpmfoam_runs_the_model(tmp_path):
    """OpenFOAM's own DPMFoam tutorial Goldschmidt (24750 particles of one
    particle each, 3-D, walls; from Debian's source package, which
    scripts/setup.sh keeps) with collisionModel cohesiveHardSphere in place
    of pairCollision: it runs, writes its counters every step, and keeps
    the particles."""
    tarball = os.path.join(TOP, ".openfoam", "noLink", "download",
                           "openfoam_1912.200626.orig.tar.bz2")
    subprocess.run(["tar", "-xjf", tarball, "-C", str(tmp_path), "--strip-components=4",
                    "--wildcards", "--no-wildcards-match-slash",
                    "*/tutorials/lagrangian/DPMFoam/Goldschmidt"], check=True)
    case = tmp_path / "Goldschmidt"
    props = case / "constant" / "kinematicCloudProperties"
    text = props.read_text()
    a, b = text.index("    collisionModel pairCollision;"), \
        text.index("    stochasticCollisionModel none;")
    props.write_text(text[:a] + "    collisionModel cohesiveHardSphere;\n"
                     + foamfile.foam_dict({"cohesiveHardSphereCoeffs": materials.PAPER_COEFFS},
                                          "    ")
                     + "\n\n" + text[b:])
    control = case / "system" / "controlDict"
    set_entry(str(control), "endTime", "0.001")
    set_entry(str(control), "writeInterval", "0.001")
    control.write_text(control.read_text().replace(
        "application", 'libs ("libcohesiveHardSphere.so");\n\napplication', 1))
    subprocess.run(["blockMesh"], cwd=case, check=True, capture_output=True)
    proc = subprocess.run(["DPMFoam"], cwd=case, capture_output=True, text=True)
    assert proc.returncode == 0, proc.stdout[-2000:] + proc.stderr
    assert "Selecting collision model cohesiveHardSphere" in proc.stdout
    dat = counters(str(case))
    assert len(dat) == 50 and np.all(dat[:, 6] == 24750 - dat[:, 3])


def test_neighbour_range_has_a_fifth_over_the_fluids_paths(tmp_path):
    """InteractionLists' range (updateInteractionLists): the step's reach,
    twice the largest radius plus four times the largest displacement, with
    50% headroom on the radii and on the particles' paths beyond the
    fluid's and 20% on the paths the fluid's largest speed bounds (its cell
    pairs, which the constructor builds for every cell, grow as the square
    of the range on the channel's mesh: at 50% on all they were the peak
    memory, 1.35 times none's, at 200 000 particles and ten times the
    tutorial's step). The channel of issue 15 at ten times the step, its
    particles started with the fluid's velocity, never above its largest
    at the cell centres: 3 r + 1.2 (4 U_max dt), to round-off."""
    dt0 = channel.derive(channel.parser().parse_args(
        ["-H", repr(speed.SPEED_HEIGHT), "-particles", "2000"]))["cloudDeltaT"]
    case = channel.channel_case(str(tmp_path / "channel"), 2000, "cohesiveHardSphere",
                                steps=2, delta_t=10 * dt0, height=speed.SPEED_HEIGHT)
    run_application(case["directory"], ["icoUncoupledKinematicParcelFoam"])
    log = open(os.path.join(case["directory"], "log.icoUncoupledKinematicParcelFoam")).read()
    ranges = [float(r) for r in re.findall(r"cohesiveHardSphere: neighbour range (\S+) m", log)]
    text = open(os.path.join(case["directory"], "0", "U")).read()
    body = text[text.index("internalField"):text.index("boundaryField")]
    u_max = max(float(u) for u in re.findall(r"\(([^ ()]+) 0 0\)", body))
    expected = 3 * materials.D / 2 + 1.2 * 4 * u_max * 10 * dt0
    assert len(ranges) == 1 and ranges[0] == pytest.approx(expected, rel=1e-12)
