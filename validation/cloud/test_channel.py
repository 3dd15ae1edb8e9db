"""The channel tutorial (tutorials/channelAgglomeration) and its scripts:
caseSetup.py's options and the dictionaries it feeds,
scripts/checkPoiseuille.py against an analytic profile, plotCollisions.py
and plotParticles.py on made-up output, and the whole chain, short: the
adhesive walls and two-way coupled (one-way and decomposed:
parallel/test_channel_parallel.py).

Tolerances: an analytic Poiseuille field written with 17 digits reads back
to 1e-12; positions are compared with the exact separation d (1e-12
relative); the counters are integers and compare exactly.
"""
import os
import re
import shutil
import subprocess
import sys

import numpy as np
import pytest

from cohesivehs import deposition, materials, readers
from cohesivehs import poiseuille as cp

# reduced_channel: the module fixture (one run of the reduced chain)
from support.channel import (D, N0, REDUCED, TOP, case_setup, check_books, entries,
                             entries_text, expand, reduced_channel, tutorial_copy)

SCRIPTS = os.path.join(TOP, "scripts")


# ------------------------------------------------------------- caseSetup.py

def test_case_setup_refuses_bad_options(tmp_path):
    dest = tutorial_copy(tmp_path)
    for options, words in ((["-particles", "2500000"], "jams"),
                           (["-Re", "9000"], "stability"),
                           (["-tangentialCriterion", "maybe"], "invalid choice"),
                           (["-d", "-1"], "positive"),
                           (["-writeInterval", "1"], "nothing")):
        proc = case_setup(dest, *options)
        assert proc.returncode == 2 and words in proc.stderr, (options, proc.stderr)
        assert "Traceback" not in proc.stderr


def test_dictionaries_take_the_options(tmp_path):
    """foamDictionary -expand: the defaults are the paper's and the
    two-particle tutorial's coefficients; options reach every dictionary."""
    dest = tutorial_copy(tmp_path)
    assert case_setup(dest, "-quiet").returncode == 0
    part, flow = dest / "particles", dest / "flow"
    cloud = expand(part, "constant/kinematicCloudProperties")
    ours = entries(cloud, "cohesiveHardSphereCoeffs")
    theirs = entries(expand(os.path.join(TOP, "tutorials", "twoParticleCollision", "cohesive"),
                            "constant/kinematicCloudProperties"), "cohesiveHardSphereCoeffs")
    assert {k: float(v) if re.match(r"[-\d.]", v) else v for k, v in ours.items()} == \
        {k: float(v) if re.match(r"[-\d.]", v) else v for k, v in theirs.items()}
    inj = entries(entries_text(cloud, "injectionModels"), "particles")
    assert inj["type"] == "randomNonOverlappingInjection" and inj["nParticle"] == "1"
    assert inj["nParticles"] == "20000" and inj["velocity"] == "zero"
    assert float(entries(cloud, "fixedValueDistribution")["value"]) == D
    assert entries_text(cloud, "particleForces").split() == ["sphereDrag", ";"]
    assert "(5 0 0)" in re.sub(r"\s+", " ", expand(flow, "system/fvOptions")).replace("( ", "(").replace(" )", ")")
    control = expand(part, "system/controlDict")
    # 0.29 cells per step at the centreline, 1.5 U_mean = 7.5 m/s, cells of
    # H/32, a whole number of steps per write (every endTime/5 = 1 ms)
    deltaT = float(re.search(r"\bdeltaT\s+([^;]+);", control).group(1))
    assert deltaT == pytest.approx(0.001 / round(0.001 / (0.29 * 0.003 / 32 / 7.5)), rel=1e-5)
    assert re.search(r"\bendTime\s+0.005;", control)
    assert case_setup(dest, "-quiet", "-H", "0.02", "-Re", "500", "-nu", "1e-5", "-rhoInf", "1",
                 "-d", "12e-6", "-tangentialCriterion", "none", "-particles", "10",
                 "-deltaT", "2e-5").returncode == 0
    cloud = expand(part, "constant/kinematicCloudProperties")
    assert entries(cloud, "cohesiveHardSphereCoeffs")["tangentialCriterion"] == "none"
    assert float(entries(cloud, "fixedValueDistribution")["value"]) == 12e-6
    fv = re.sub(r"\s+", " ", expand(flow, "system/fvOptions"))
    assert re.search(r"Ubar \( ?0.25 0 0 ?\)", fv)                 # 500 * 1e-5 / 0.02
    tp = expand(part, "constant/transportProperties")
    assert re.search(r"\bnu\s+1e-05;", tp) and re.search(r"\brhoInf\s+1;", tp)
    mesh = expand(flow, "system/blockMeshDict")
    assert "0.08" in mesh and "0.02" in mesh                          # L = 4 H
    assert re.search(r"\bdeltaT\s+2e-05;", expand(part, "system/controlDict"))


def test_coupled_case_is_the_particle_case_coupled(tmp_path):
    """-coupled (listed by ./Allrun -help): the coupled case's particles,
    model and run are the particle case's, its cloud coupled; caseSetup
    writes the coupling and the mass loading, particle mass over
    rhoInf L H dz (dz = H/32, or -depth)."""
    dest = tutorial_copy(tmp_path)
    proc = subprocess.run(["./Allrun", "-help"], cwd=dest, capture_output=True, text=True)
    assert proc.returncode == 0 and "-coupled" in proc.stdout and "-depth" in proc.stdout
    proc = case_setup(dest, "-coupled")
    assert proc.returncode == 0, proc.stderr
    mass = 20000 * materials.sphere_mass(D, materials.RHO)
    loading = mass / (1.2 * 0.012 * 0.003 * 0.003 / 32)
    assert "Mass loading %.3g " % loading in proc.stdout and "two-way" in proc.stdout
    part, coupled = dest / "particles", dest / "coupled"
    assert re.search(r"\bcoupling\s+twoWay;", (coupled / "system" / "caseParameters").read_text())
    one, two = (expand(case, "constant/kinematicCloudProperties") for case in (part, coupled))
    assert entries_text(one, "subModels") == entries_text(two, "subModels")
    assert entries(one, "solution")["coupled"] == "false"
    assert entries(two, "solution")["coupled"] == "true"
    assert entries(two, "constantProperties") == dict(entries(one, "constantProperties"),
                                                       alphaMax="0.99")
    runs = [dict(re.findall(r"^(\w+)\s+([^;{}]+);", expand(case, "system/controlDict"), re.M))
            for case in (part, coupled)]
    assert runs[1].pop("application") == "DPMFoam"
    assert runs[0].pop("application") == "icoUncoupledKinematicParcelFoam"
    assert runs[0] == runs[1]
    assert entries(expand(coupled, "system/controlDict"), "meanVelocity")["U"] == "U.air"
    proc = case_setup(dest, "-coupled", "-depth", str(100 * 0.003 / 32))
    assert "Mass loading %.3g " % (loading / 100) in proc.stdout
    assert "( 0 0 0.009375 )" in expand(dest / "flow", "system/blockMeshDict")


def test_walls_option_selects_the_wall_law(tmp_path):
    """-walls adhesive (default elastic: the paper's walls, no walls
    dictionary, standardWallInteraction as before): the walls dictionary of
    10 um quartz on steel with the pair's cohesion law, the hand-off patch
    interaction, deposition on; the options reach it."""
    dest = tutorial_copy(tmp_path)
    part = dest / "particles"
    assert case_setup(dest, "-quiet").returncode == 0
    cloud = expand(part, "constant/kinematicCloudProperties")
    assert not re.search(r"\bwalls\s*\{", entries_text(cloud, "cohesiveHardSphereCoeffs"))
    assert entries(cloud, "subModels")["patchInteractionModel"] == "standardWallInteraction"
    assert entries(cloud, "standardWallInteractionCoeffs") == {"type": "rebound", "e": "1",
                                                                "mu": "0"}
    assert case_setup(dest, "-quiet", "-walls", "adhesive", "-cohesion", "hertzDMT",
                      "-wallA", "2e-19").returncode == 0
    cloud = expand(part, "constant/kinematicCloudProperties")
    assert entries(cloud, "subModels")["patchInteractionModel"] == "cohesiveHardSphere"
    assert "standardWallInteractionCoeffs" not in cloud
    walls = entries(cloud, "walls")
    assert walls == {"e": "0.9", "f": "0.15", "cohesion": "hertzDMT", "deposition": "on",
                     "roughness": "0"}
    law = entries(entries_text(cloud, "walls"), "hertzDMTCoeffs")
    assert {k: float(v) for k, v in law.items()} == {"A": 2e-19, "E": 2e11, "nu": 0.3}
    proc = case_setup(dest, "-walls", "adhesive", "-wallPoisson", "0.5")
    assert proc.returncode == 2 and "wall Poisson ratio" in proc.stderr


# --------------------------------------------------------- checkPoiseuille

@pytest.fixture(scope="module")
def flow_mesh(tmp_path_factory):
    dest = tutorial_copy(tmp_path_factory.mktemp("mesh"))
    assert case_setup(dest, "-quiet", "-H", "0.01").returncode == 0     # U_mean 1.5 m/s
    flow = dest / "flow"
    subprocess.run(["blockMesh"], cwd=flow, check=True, capture_output=True)
    return flow


def write_profile(flow, time, u_of_eta):
    geom = cp.cell_geometry(str(flow))
    eta = geom["centres"][:, 1] / 0.01
    u = u_of_eta(eta)
    d = flow / time
    d.mkdir(exist_ok=True)
    body = "\n".join("(%.17g 0 0)" % v for v in u)
    (d / "U").write_text(
        "FoamFile { version 2.0; format ascii; class volVectorField; object U; }\n"
        "dimensions [0 1 -1 0 0 0 0];\ninternalField nonuniform List<vector>\n"
        "%d\n(\n%s\n)\n;\nboundaryField { }\n" % (len(u), body))


def test_check_poiseuille_on_the_analytic_profile(flow_mesh):
    write_profile(flow_mesh, "1", lambda eta: 6 * 1.5 * eta * (1 - eta))
    r = cp.check_poiseuille(str(flow_mesh), "1")
    assert r["Umean"] == 1.5 and abs(r["H"] - 0.01) < 1e-15 and len(r["y"]) == 32
    assert abs(r["centreline_ratio"] - 1.5) < 1e-12
    assert r["max_deviation"] < 1e-12 and r["passed"]
    # The midpoint rule on a parabola: 1 + (1/2)(1/32)^2
    assert abs(r["bulk_ratio"] - (1 + 0.5 / 32 ** 2)) < 1e-12
    proc = subprocess.run([sys.executable, os.path.join(SCRIPTS, "checkPoiseuille.py"),
                           str(flow_mesh), "--time", "1"], capture_output=True, text=True)
    assert proc.returncode == 0 and "u_c/U_mean = 1.500000" in proc.stdout


def test_check_poiseuille_fails_a_flat_profile(flow_mesh):
    write_profile(flow_mesh, "2", lambda eta: 1.5 + 0.9 * eta * (1 - eta))
    proc = subprocess.run([sys.executable, os.path.join(SCRIPTS, "checkPoiseuille.py"),
                           str(flow_mesh), "--time", "2"], capture_output=True, text=True)
    assert proc.returncode == 1 and "FAILED" in proc.stderr
    proc = subprocess.run([sys.executable, os.path.join(SCRIPTS, "checkPoiseuille.py"),
                           str(flow_mesh), "--time", "7"], capture_output=True, text=True)
    assert proc.returncode == 2 and "no time 7" in proc.stderr and "Traceback" not in proc.stderr


# --------------------------------------------------------- plotCollisions

def write_counters(case, start, rows):
    d = case / "postProcessing" / "kinematicCloud" / "cohesiveHardSphere" / start
    d.mkdir(parents=True)
    text = "# cohesiveHardSphere collisions, cumulative\n# Time\tcollisions\tbounces\t" \
           "agglomerations\trepeats\twallCollisions\tparcels\n"
    text += "".join("\t".join("%g" % v for v in r) + "\n" for r in rows)
    (d / "collisions.dat").write_text(text)


def test_collisions_are_joined_over_restarts(tmp_path):
    case = tmp_path / "case"
    write_counters(case, "0", [(t, 2 * k, k, k, 0, 0, 100 - k)
                               for k, t in enumerate([1, 2, 3, 4, 5])])
    # restarted from the write at t = 3: its rows after 3 replace the first run's
    write_counters(case, "3", [(4, 8, 4, 4, 0, 1, 96), (5, 10, 6, 4, 0, 1, 96),
                               (6, 12, 6, 6, 0, 1, 94)])
    c = readers.read_collisions(str(case))
    np.testing.assert_array_equal(c["time"], [1, 2, 3, 4, 5, 6])
    np.testing.assert_array_equal(c["collisions"], [0, 2, 4, 8, 10, 12])
    np.testing.assert_array_equal(c["agglomerations"], [0, 1, 2, 4, 4, 6])
    assert np.isnan(c["fraction"][0]) and c["fraction"][-1] == 0.5
    out = tmp_path / "fig7.png"
    proc = subprocess.run([sys.executable, os.path.join(SCRIPTS, "plotCollisions.py"),
                           str(case), "-o", str(out)], capture_output=True, text=True)
    assert proc.returncode == 0 and out.stat().st_size > 10000
    assert "collisions 12, agglomerations 6 (50.00%" in proc.stdout


def test_plot_collisions_without_counters_says_so(tmp_path):
    proc = subprocess.run([sys.executable, os.path.join(SCRIPTS, "plotCollisions.py"),
                           str(tmp_path)], capture_output=True, text=True)
    assert proc.returncode == 1 and "collisions.dat" in proc.stderr
    assert "Traceback" not in proc.stderr


# ---------------------------------------------------------- plotDeposition

def write_deposition(case, start, counters, deposits):
    """collisions.dat with the columns of depositing patches top and bottom,
    and deposits.dat, in the start folder ``start``."""
    d = case / "postProcessing" / "kinematicCloud" / "cohesiveHardSphere" / start
    d.mkdir(parents=True)
    names = ["collisions", "bounces", "agglomerations", "repeats", "wallCollisions", "parcels",
             "wallCaptures", "topDepositions", "topDepositedMass", "bottomDepositions",
             "bottomDepositedMass"]
    (d / "collisions.dat").write_text(
        "# cohesiveHardSphere collisions, cumulative\n# Time\t" + "\t".join(names) + "\n"
        + "".join("\t".join("%.17g" % v for v in r) + "\n" for r in counters))
    (d / "deposits.dat").write_text(
        "# Deposits of cloud kinematicCloud as they were fixed\n# time\tpatch\tx\ty\tz\td\n"
        + "".join("%.17g\t%s\t%.17g\t%.17g\t%.17g\t%.17g\n" % r for r in deposits))


def test_deposition_is_read_over_restarts_and_drawn(tmp_path):
    """Made-up output of a 1 mm x 0.25 mm channel (walls at y = 0 and
    0.25 mm) restarted at t = 2: the restart's deposits and counters replace
    the first run's after 2; the flux per unit length and time by hand."""
    case = tmp_path / "case"
    mesh = case / "constant" / "polyMesh"
    mesh.mkdir(parents=True)
    corners = [(x, y, z) for z in (0, 1e-5) for y in (0, 2.5e-4) for x in (0, 1e-3)]
    (mesh / "points").write_text(
        "FoamFile { version 2.0; format ascii; class vectorField; object points; }\n"
        "%d\n(\n%s)\n" % (len(corners), "".join("(%g %g %g)\n" % c for c in corners)))
    m = 2200 * np.pi / 6 * D ** 3
    r = D / 2
    write_deposition(case, "0", [(1, 0, 0, 0, 0, 1, 2, 9, 0, 0, 1, m), (2, 0, 0, 0, 0, 2, 2, 8, 0, 0, 2, 2 * m),
                                 (3, 0, 0, 0, 0, 3, 3, 7, 1, m, 2, 2 * m)],
                     [(0.5, "bottom", 1e-4, r, 5e-6, D), (1.5, "bottom", 1.2e-4, r, 5e-6, D),
                      (2.5, "top", 9e-4, 2.5e-4 - r, 5e-6, D)])
    # restarted from the write at t = 2: a deposit on the top wall at 2.2
    write_deposition(case, "2", [(3, 0, 0, 0, 0, 3, 3, 7, 1, m, 2, 2 * m),
                                 (4, 0, 0, 0, 0, 3, 3, 7, 1, m, 2, 2 * m)],
                     [(2.2, "top", 8e-4, 2.5e-4 - r, 5e-6, D)])
    dep = readers.read_deposits(str(case))
    np.testing.assert_array_equal(dep["time"], [0.5, 1.5, 2.2])
    assert list(dep["patch"]) == ["bottom", "bottom", "top"] and dep["folders"] == ["0", "2"]
    res = deposition.deposition(str(case), bins=4, window=5e-5)
    assert res["duration"] == 4 and res["length"] == 1e-3
    top, bottom = res["walls"]
    assert (top["patch"], top["count"], top["mass"], top["side"]) == ("top", 1, m, -1)
    assert (bottom["patch"], bottom["count"], bottom["side"]) == ("bottom", 2, 1)
    assert top["y_wall"] == 2.5e-4 and bottom["y_wall"] == 0
    # two deposits in the first quarter (0.25 mm) over 4 s: 2/(2.5e-4 * 4)
    np.testing.assert_allclose(bottom["flux"], [2 / (2.5e-4 * 4), 0, 0, 0], rtol=1e-12)
    np.testing.assert_allclose(top["flux"], [0, 0, 0, 1 / (2.5e-4 * 4)], rtol=1e-12)
    assert bottom["mean_flux"] == pytest.approx(2 / (1e-3 * 4), rel=1e-12)
    assert bottom["window"] == 1e-4 and top["window"] == 8e-4
    assert deposition.densest_window([0.0, 0.7, 0.8, 0.9, 2.0], 0.25) == 0.7
    out = tmp_path / "deposition.png"
    proc = subprocess.run([sys.executable, os.path.join(SCRIPTS, "plotDeposition.py"),
                           str(case), "--bins", "4", "-o", str(out)],
                          capture_output=True, text=True)
    assert proc.returncode == 0 and out.stat().st_size > 10000, proc.stderr
    assert "bottom: 2 depositions" in proc.stdout and "top: 1 depositions" in proc.stdout
    proc = subprocess.run([sys.executable, os.path.join(SCRIPTS, "plotDeposition.py"),
                           str(tmp_path)], capture_output=True, text=True)
    assert proc.returncode == 1 and "deposits.dat" in proc.stderr
    assert "Traceback" not in proc.stderr


# ----------------------------------------------------------- plotParticles

def write_cloud(case, time, x, d):
    cdir = case / time / "lagrangian" / "kinematicCloud"
    cdir.mkdir(parents=True)
    head = "FoamFile { version 2.0; format ascii; class %s; object %s; }\n"
    (cdir / "positions").write_text(
        head % ("Cloud<basicKinematicCollidingParcel>", "positions") + "%d\n(\n" % len(x)
        + "".join("(%.17g %.17g 1e-4) -1\n" % tuple(p) for p in x) + ")\n")
    (cdir / "d").write_text(head % ("scalarField", "d") + "%d\n(\n" % len(d)
                            + "".join("%.17g\n" % v for v in d) + ")\n")


def test_snapshot_tells_agglomerates_from_primaries(tmp_path):
    case = tmp_path / "case"
    x = [(0.020, 0.005), (0.0201, 0.005), (0.0202, 0.005), (0.03998, 0.005), (1e-5, 0.005)]
    d = [D, D * 2 ** (1 / 3), D * 5 ** (1 / 3), D, D * 3 ** (1 / 3)]
    write_cloud(case, "0.01", x, d)
    s = readers.snapshot(str(case), period=0.04, centre=(0.0201, 0.005), size=(1e-3, 1e-3))
    assert s["time"] == "0.01" and s["d_primary"] == D and s["n_total"] == 5
    np.testing.assert_array_equal(s["n"], [1, 2, 5])
    np.testing.assert_array_equal(s["primary"], [True, False, False])
    assert s["n_agglomerates_total"] == 3
    # across the cyclic end: the particle at x = 10 um and the image of the
    # one at L - 20 um
    s = readers.snapshot(str(case), period=0.04, centre=(0.0, 0.005), size=(1e-4, 1e-4))
    np.testing.assert_allclose(sorted(s["x"][:, 0]), [-2e-5, 1e-5], rtol=1e-9)
    np.testing.assert_array_equal(sorted(s["n"]), [1, 3])
    out = tmp_path / "fig6.png"
    proc = subprocess.run([sys.executable, os.path.join(SCRIPTS, "plotParticles.py"),
                           str(case), "--centre", "0.0201", "0.005", "-o", str(out)],
                          capture_output=True, text=True)
    assert proc.returncode == 0 and out.stat().st_size > 10000, proc.stderr
    for args, words in (([str(tmp_path / "none")], "no such case"),
                        ([str(tmp_path)], "no Lagrangian data"),
                        ([str(case), "--time", "0.5"], "no cloud data at t = 0.5")):
        proc = subprocess.run([sys.executable, os.path.join(SCRIPTS, "plotParticles.py")]
                              + args + ["-o", str(tmp_path / "x.png")],
                              capture_output=True, text=True)
        assert proc.returncode == 1 and words in proc.stderr, proc.stderr
        assert "Traceback" not in proc.stderr


# --------------------------------------------------------------- the chain

def test_the_reduced_adhesive_channel_keeps_its_books(reduced_channel):
    """./Allrun -walls adhesive, reduced (REDUCED, from the same developed
    flow): the wall law's hand-off patch interaction leaves the cyclic ends
    to the tracking (it once removed every particle that crossed them) and
    the run keeps its books with deposits counted (check_books); the
    deposition figure is drawn (no deposits yet at 1 ms: the first of the
    full channel come after 1 ms)."""
    dest, _ = reduced_channel
    proc = subprocess.run(["./Allrun"] + REDUCED + ["-walls", "adhesive"], cwd=dest,
                          capture_output=True, text=True)
    assert proc.returncode == 0, proc.stdout + proc.stderr
    case = str(dest / "particles")
    log = open(os.path.join(case, "log.icoUncoupledKinematicParcelFoam")).read()
    assert "Selecting patch interaction model cohesiveHardSphere" in log
    c, times = check_books(case, N0, proc)
    assert "topDepositions" in c and "bottomDepositions" in c
    assert (dest / "deposition.png").stat().st_size > 10000
    assert "top: %d depositions" % c["topDepositions"][-1] in proc.stdout


def assert_resumes_with_its_drive(case, times):
    """The coupled run continued from its write at 0.6 ms by
    scripts/resume.sh continues its drive: g from the unbroken run's after
    the written step, exactly, and the U it reads (written before that
    step's correction) corrected to Ubar, so that the first step's mean
    velocity is the unbroken run's to 2e-6 of it (DPMFoam's own restart is
    not exact: the first step after it differs at 1e-6; without the
    correction of U the mean starts 2e-5 above Ubar)."""
    copy = case + "Resumed"                # beside it: it includes ../particles
    shutil.copytree(case, copy)
    for t in times:
        if float(t) > 0.0006 + 1e-12:
            shutil.rmtree(os.path.join(copy, t))
    proc = subprocess.run([os.path.join(TOP, "scripts", "resume.sh"), copy],
                          capture_output=True, text=True)
    assert proc.returncode == 0, proc.stdout + proc.stderr
    steps = re.findall(r"meanVelocity: uncorrected Umean = (\S+), g = (\S+)\n",
                       open(os.path.join(case, "log.DPMFoam")).read())
    resumed = open(os.path.join(copy, "log.DPMFoam.resume-1")).read()
    written = round(0.0006 / 0.001 * len(steps)) - 1         # the step written at 0.6 ms
    g0 = re.search(r"meanVelocity: g = \((\S+) 0 0\) at the start", resumed).group(1)
    assert float(g0) == float(steps[written][1])
    Uread = re.search(r"restarted: the written step's correction of U, uncorrected Umean = "
                      r"(\S+)\n", resumed).group(1)
    assert float(Uread) == float(steps[written][0]) and abs(float(Uread) / 5 - 1) > 1e-5
    first = re.search(r"meanVelocity: uncorrected Umean = (\S+), g", resumed).group(1)
    assert abs(float(first) / float(steps[written + 1][0]) - 1) < 2e-6
    shutil.rmtree(copy)


def test_the_reduced_coupled_channel_keeps_its_books(reduced_channel):
    """./Allrun -coupled, reduced (REDUCED, from the same developed flow):
    DPMFoam with the same particles keeps the same books (check_books) and
    draws both figures. The drive starts from the developed flow's gradient
    and holds the mean velocity: every step's, before its correction, within
    1e-3 of U_mean after the first 10 (in the first, the particles put in at
    rest take their momentum from the fluid faster than the drive has
    learnt). The particles' momentum comes from the fluid: the drive's
    impulse beyond the developed gradient, per fluid mass, is the particles'
    momentum per fluid mass plus the extra wall friction of the profile they
    flattened (5% measured; 20% allowed). ./Allclean removes both runs and
    the flow."""
    dest, _ = reduced_channel
    proc = subprocess.run(["./Allrun"] + REDUCED + ["-coupled"], cwd=dest,
                          capture_output=True, text=True)
    assert proc.returncode == 0, proc.stdout + proc.stderr
    assert "developed before" in proc.stdout and "coupled: 275 steps" in proc.stdout
    case = str(dest / "coupled")
    log = open(os.path.join(case, "log.DPMFoam")).read()
    assert "Selecting collision model cohesiveHardSphere" in log
    c, times = check_books(case, N0, proc)
    assert (dest / "collisionsCoupled.png").stat().st_size > 10000
    assert (dest / "particlesCoupled.png").stat().st_size > 10000

    gradient = float(re.search(r"\bgradient\s+([^;]+);", (
        dest / "flow" / cp.time_dirs(str(dest / "flow"))[-1] / "uniform"
        / "momentumSourceProperties").read_text()).group(1))
    g0 = float(re.search(r"meanVelocity: g = \(([^ ]+) 0 0\) at the start", log).group(1))
    assert abs(g0 / gradient - 1) < 1e-12
    t, Umean, g = np.loadtxt(os.path.join(case, "postProcessing", "meanVelocity", "0",
                                          "meanVelocity.dat")).T
    np.testing.assert_allclose(t, c["time"], rtol=0, atol=1e-12)
    assert np.all(np.abs(Umean[10:] / 5 - 1) < 1e-3), np.abs(Umean / 5 - 1).max()

    cloud = readers.read_cloud(case, times[-1])
    momentum = (cloud["rho"] * np.pi * cloud["d"] ** 3 / 6 * cloud["U"][:, 0]).sum()
    fluidMass = 1.2 * 0.012 * 0.003 * 0.003 / 32
    # Every step's g (the next step's force) and its correction of U, which
    # adds to U what it adds to g dt: their impulse beyond g0 is sum(g - g0) dt
    impulse = np.sum(g - g0) * (t[1] - t[0])
    assert momentum / fluidMass <= impulse <= 1.2 * momentum / fluidMass
    assert_resumes_with_its_drive(case, times)

    subprocess.run(["./Allclean"], cwd=dest, check=True, capture_output=True)
    for path in ("flow/constant/polyMesh", "coupled/constant/polyMesh", "coupled/0",
                 "collisionsCoupled.png"):
        assert not (dest / path).exists(), path
