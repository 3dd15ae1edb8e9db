"""The benchmark's pieces (cohesivehs.benchmark, cohesivehs.cases) and the
contactCounter cloud function.

- contactCounter (pairCollision's contacts from the collision records), on
  two particles that meet once head-on: without cohesion 1 onset and 1 end;
  with strong cohesion 1 onset, 0 ends, 1 open; moving apart, none.
- soft_sphere's head-on law: the restitution of the calibrated alpha at two
  speeds a hundredfold apart; the calibrated cohesionEnergyDensity sticks
  just below the hard sphere's critical speed and bounces just above, and
  the critical speed scales as gamma^(5/2).
- benchmark's helpers on small inputs: the log parser and the per-step
  cost, the table and CSV writers, the gas tiling, the channel's Poiseuille
  cells and its scaled case.
- the accuracy part's pieces: the softened pairModel hertzDMT with its
  Hamaker constant rescaled as E^(2/5) keeps the 70 GPa contact's critical
  speed (the reduced speed unit to 1e-12; two-particle runs at 1 MPa and
  100 MPa, collisionResolutionSteps 40, stick at 0.98 and bounce at 1.02
  times it, where the unscaled adhesion at 1 MPa would stick pairs more
  than 5 times faster); the agglomerates
  of touching spheres across the periodic box; the errors and their
  standard errors of the summary against hand values.
- the channel's accuracy scene: its density, its spheres written at t = 0
  from the seed (apart, clear of the walls, at the flow's velocity), the
  cohesion law and softened pairModel hertzDMT written, other coefficients
  refused; its agglomerates wrapped along the channel only; a few steps of
  it counted as each model counts.
"""
import csv
import math
import os
import re

import numpy as np
import pytest

from cohesivehs import materials, readers
from cohesivehs.materials import D, NU, PAPER_COEFFS, RESTITUTION, RHO
from cohesivehs.benchmark import accuracy, core
from cohesivehs.cases import channel, models, pair
from cohesivehs.cases import gas as hdg
from cohesivehs.theory import contact as rc
from cohesivehs.theory import hard_sphere as hs
from cohesivehs.theory import soft_sphere

from support import reference_hertz_dmt as ref

# calibrate() for E = 1e6 Pa, e = 0.9 and the channel's spheres (written in
# validation/results/calibration.json by benchmark.py); not recomputed here,
# checked against the law it came from
ALPHA = 0.0749511
GAMMA = 26040.3


def pair_contacts(directory, speed, gamma):
    case = pair.pair_case(str(directory), speed, {"alpha": ALPHA, "gamma": gamma})
    core.run_case(case)
    c = readers.read_contacts(str(directory))
    return int(c["onsets"][-1]), int(c["ends"][-1]), int(c["open"][-1])


def test_contact_counter_counts_one_bounce(tmp_path):
    assert pair_contacts(tmp_path / "pair", 0.1, 0.0) == (1, 1, 0)


def test_contact_counter_keeps_a_bonded_pair_open(tmp_path):
    # 10 x the calibrated cohesion: critical speed 300 x 5 cm/s
    assert pair_contacts(tmp_path / "pair", 0.1, 10 * GAMMA) == (1, 0, 1)


def test_contact_counter_sees_no_contact_of_a_pair_moving_apart(tmp_path):
    case = pair.pair_case(str(tmp_path / "pair"), 0.1, {"alpha": ALPHA, "gamma": 0.0})
    c = readers.read_cloud(case["directory"], "0")
    hdg.write_cloud(case["directory"], c["positions"], -c["U"], D, RHO)
    core.run_case(case)
    c = readers.read_contacts(case["directory"])
    assert (c["onsets"][-1], c["ends"][-1], c["open"][-1]) == (0, 0, 0)


def test_calibrated_alpha_gives_the_restitution_at_any_speed():
    stuck, vout = soft_sphere.head_on([0.01, 1.0], models.E_SOFT, NU, D, RHO,
                                      ALPHA, 0.0, steps_per_contact=2000)
    assert not stuck.any()
    assert np.allclose(vout / [0.01, 1.0], RESTITUTION, atol=1e-5)


def test_calibrated_cohesion_sticks_below_the_hard_sphere_critical_speed():
    v = hs.critical_speed(D, D, RHO, RHO, PAPER_COEFFS)
    assert v == pytest.approx(0.0522, abs=1e-4)
    stuck, _ = soft_sphere.head_on([0.99 * v, 1.01 * v], models.E_SOFT, NU, D, RHO,
                                   ALPHA, GAMMA)
    assert list(stuck) == [True, False]
    # v_crit ~ gamma^(5/2) for small overlaps (delta_eq = 0.014 d here, 1.2%
    # off at half gamma): half gamma, 2^-2.5 times the speed, within 3%
    stuck, _ = soft_sphere.head_on(2 ** -2.5 * np.array([0.97 * v, 1.03 * v]), models.E_SOFT,
                                   NU, D, RHO, ALPHA, GAMMA / 2)
    assert list(stuck) == [True, False]


LOG = """\
Create time

Time = 1e-06

Evolving kinematicCloud
    12 move-collide subCycles
ExecutionTime = 0.5 s  ClockTime = 1 s

Time = 2e-06

    12 move-collide subCycles
    nan here
ExecutionTime = 0.75 s  ClockTime = 1 s

Time = 3e-06

ExecutionTime = 1.25 s  ClockTime = 2 s

End
"""


def test_parse_log_and_step_cost(tmp_path):
    path = tmp_path / "log"
    path.write_text(LOG)
    steps = core.parse_log(str(path))
    assert [s["time"] for s in steps] == [1e-6, 2e-6, 3e-6]
    assert [s["subCycles"] for s in steps] == [12, 12, 1]
    assert [s["nan"] for s in steps] == [False, True, False]
    assert core.step_cost(steps, 1) == pytest.approx(0.375)
    assert core.step_cost(steps, 0) == pytest.approx(1.25 / 3)
    with pytest.raises(ValueError):
        core.step_cost(steps, 3)


def test_table_and_csv(tmp_path):
    rows = [{"scene": "gas", "model": "none", "N": 2000, "sPerStep": 0.0021,
             "ratioToNone": 1.0},
            {"scene": "gas", "model": "pairCollision", "resolution": 12, "N": 2000,
             "ratioToNone": float("nan"), "note": "skipped"}]
    text = core.format_table(rows).splitlines()
    assert text[0].split()[:3] == ["scene", "model", "resolution"]
    assert "0.0021" in text[1] and "skipped" in text[2] and " - " in text[2]
    path = tmp_path / "t.csv"
    core.write_csv(str(path), rows)
    back = list(csv.DictReader(open(path)))
    assert list(back[0]) == list(core.COLUMNS)
    assert back[0]["sPerStep"] == "0.0021" and back[1]["ratioToNone"] == ""
    assert back[1]["note"] == "skipped" and back[0]["note"] == ""


def test_tiles():
    assert [hdg.tiles(k) for k in (1, 10, 100, 7)] == [(1, 1), (5, 2), (10, 10), (7, 1)]


def test_gas_tiling_keeps_the_disks_apart(tmp_path):
    case = hdg.gas_case(str(tmp_path / "gas"), 60, "none", steps=2, base=10)
    p = readers.read_positions(os.path.join(case["directory"], "0", "lagrangian",
                                       "kinematicCloud", "positions"))[0][:, :2]
    box = np.array(case["L"])
    assert len(p) == 60 and (p >= 0).all() and (p < box).all()
    dx = p[:, None, :] - p[None, :, :]
    dx -= box * np.round(dx / box)
    dist = np.hypot(dx[..., 0], dx[..., 1]) + np.eye(60)
    assert dist.min() > D
    # the same number density as the base box
    assert box[0] / box[1] == pytest.approx(3 / 2)


def test_poiseuille_cells():
    u = channel.poiseuille_cells(5, 32, 1e-4, 5.0)
    assert u.shape == (160,)
    rows = u.reshape(32, 5)
    assert np.all(rows == rows[:, :1])
    # the midpoint rule of 6 y (1 - y): U_mean (1 + 1/(2 ny^2))
    assert u.mean() == pytest.approx(5.0 * (1 + 1 / (2 * 32 ** 2)), rel=1e-12)
    assert rows[15, 0] == rows[16, 0] == u.max()


def test_channel_case_scales_the_length_with_the_count(tmp_path):
    case = channel.channel_case(str(tmp_path / "ch"), 2000, "pairCollision",
                           {"alpha": ALPHA, "gamma": GAMMA}, steps=2)
    assert case["nx"] == 13
    # within 2% of the tutorial's 20000 particles in 128 x 32 cells
    assert case["areaFraction"] == pytest.approx(20000 * math.pi * 1e-10 / 4 / 0.012 / 0.003,
                                                 rel=0.02)
    text = open(os.path.join(case["directory"], "system", "caseParameters")).read()
    assert "nCellsX             13;" in text and "youngsModulus       1e+06;" in text
    props = open(os.path.join(case["directory"], "constant",
                              "kinematicCloudProperties")).read()
    assert "collisionModel pairCollision;" in props and "contactCounter" in props
    assert "cohesionEnergyDensity %r;" % GAMMA in props
    U = open(os.path.join(case["directory"], "0", "U")).read()
    assert "\n%d\n(" % (13 * 32) in U


# ---- the accuracy part ---------------------------------------------------------

def dmt_critical_speed(E, A):
    m = RHO * math.pi * D ** 3 / 6
    return ref.sticking_speed(ref.damping_for(RESTITUTION)) * ref.speed_unit(
        m / 2, D / 4, A, E, NU)


def test_rescaled_hamaker_keeps_the_critical_speed():
    v = dmt_critical_speed(materials.E, 1e-19)
    assert v == pytest.approx(0.023484, rel=1e-4)
    for E in accuracy.ACC_SOFT_E:
        assert dmt_critical_speed(E, rc.rescaled_hamaker(E)) == pytest.approx(v, rel=1e-12)
    # unscaled, the 1 MPa contact would stick far faster pairs
    assert dmt_critical_speed(1e6, 1e-19) > 5 * v


@pytest.mark.parametrize("E", [1e6, 1e8])
def test_softened_hertz_dmt_sticks_below_and_bounces_above(tmp_path, E):
    v = dmt_critical_speed(materials.E, 1e-19)
    for factor, bonded in ((0.98, 1), (1.02, 0)):
        case = pair.pair_case(str(tmp_path / ("pair_%g" % factor)), factor * v, None,
                            resolution=40, young=E)
        core.run_case(case)
        c = readers.read_contacts(case["directory"])
        assert (c["onsets"][-1], c["open"][-1]) == (1, bonded), (E, factor)


def test_clusters_of_touching_spheres_across_the_periodic_box(tmp_path):
    case = hdg.gas_case(str(tmp_path / "gas"), 10, "none", steps=2, base=10, phi=0.01)
    L = np.array(case["L"])
    z = 0.5 * L[0] / max(3, int(L[0] // (2.5 * D)))
    x = [[0.3 * D, 0.5 * L[1]], [L[0] - 0.69 * D, 0.5 * L[1]],    # across x
         [0.5 * L[0], 0.5 * L[1]], [0.5 * L[0] + 0.999 * D, 0.5 * L[1]],
         [0.5 * L[0] + 1.998 * D, 0.5 * L[1]],                      # a chain of 3
         [0.5 * L[0], 0.2 * L[1]], [0.5 * L[0] + 1.001 * D, 0.2 * L[1]]]  # apart
    x = np.column_stack([x, np.full(len(x), z)])
    hdg.write_cloud(case["directory"], x, np.zeros_like(x), D, RHO)
    sizes = accuracy.clusters(case["directory"], "pairHertzDMT", L)
    assert sorted(sizes) == [1, 1, 2, 3]
    assert list(accuracy.size_distribution(sizes)) == [0.5, 0.5, 0.0]
    # the hard sphere's agglomerates by volume
    d = D * np.cbrt([1, 2, 5])
    hdg.write_cloud(case["directory"], x[:3], np.zeros((3, 3)), d, RHO)
    assert list(accuracy.clusters(case["directory"], "cohesiveHardSphere", L)) == [1, 2, 5]


def test_accuracy_summary_errors():
    def row(name, seed, coll, agg, shares):
        return {"name": name, "label": name, "seed": seed, "collisions": coll,
                "agglomerations": agg, "fraction": agg / coll, "cost": 10.0 * seed,
                "subCycles": 1, **{"share" + k: v for k, v in zip(accuracy.ACC_SIZES, shares)}}
    rows = [row("reference", 1, 100, 10, (1, 0, 0)), row("reference", 2, 120, 12, (0.5, 0.5, 0)),
            row("reference_res5", 1, 105, 10, (0, 0, 0)),
            row("cand", 1, 150, 30, (1, 0, 0)), row("cand", 2, 150, 30, (1, 0, 0))]
    s = {r["name"]: r for r in accuracy.accuracy_summary(rows)}
    ref_, cand, res = s["reference"], s["cand"], s["reference_res5"]
    assert ref_["collisions"] == 110 and ref_["collisionsSE"] == pytest.approx(10)
    assert ref_["fraction"] == pytest.approx(0.1) and ref_["fractionSE"] == 0
    assert cand["collisionError"] == pytest.approx(150 / 110 - 1)
    assert cand["collisionErrorSE"] == pytest.approx(10 / 110)
    assert cand["fractionError"] == pytest.approx(0.1)
    # shares: reference (0.75, 0.25, 0) +- (0.25, 0.25, 0)
    assert cand["sizeError"] == pytest.approx(0.25)
    assert cand["sizeErrorSE"] == pytest.approx(0.25)
    # the other resolution against the reference's run of its seed
    assert res["collisionError"] == pytest.approx(0.05)
    assert res["sizeError"] == pytest.approx(0.5)


def test_rerun_of_some_candidates_keeps_the_other_rows(tmp_path):
    """--candidates: the earlier runs' rows come back as they were written
    (numbers as numbers, the resolution's label as written), less the
    rerun candidates'; the rerun's rows go in their candidate's place; an
    unknown name or a missing file is refused by name."""
    names = [c[0] for c in accuracy.accuracy_candidates(False)]
    rows = [{"name": n, "label": n, "model": "m", "seed": 1, "N": 10, "T": 1e-4,
             "resolution": r, "collisions": 3, "fraction": 0.5}
            for n, r in (("reference_res2.5", 2.5), ("reference", 5), (names[0], ""),
                         (names[1], ""), (names[2], 5))]
    core.write_csv(str(tmp_path / "accuracy_runs.csv"), rows, list(rows[0]))
    kept = accuracy.read_runs(str(tmp_path), "accuracy", [names[1]])
    assert [r["name"] for r in kept] == [r["name"] for r in rows]
    assert kept[1]["resolution"] == "5" and kept[0]["resolution"] == "2.5"
    assert kept[1]["collisions"] == 3 and isinstance(kept[1]["collisions"], int)
    assert kept[1]["fraction"] == 0.5
    rerun = accuracy.accuracy_runs(str(tmp_path), None, [], 5, False, None,
                                   only=[names[1]], kept=kept)
    assert [r["name"] for r in rerun] == ["reference_res2.5", "reference", names[0], names[2]]
    with pytest.raises(SystemExit, match="no candidate nosuch"):
        accuracy.read_runs(str(tmp_path), "accuracy", ["nosuch"])
    with pytest.raises(SystemExit, match="has none"):
        accuracy.read_runs(str(tmp_path), "accuracy_channel", [names[1]])
    assert accuracy.read_runs(str(tmp_path), "accuracy", None) == []


def write_profile(path, triggers):
    """A uniform/profiling file as OpenFOAM v1912 writes it, of the triggers
    (description, calls, totalTime [s]), below an application trigger."""
    os.makedirs(os.path.dirname(path))
    blocks = ["    trigger0\n    {\n        id 0;\n        description \"application::main\";\n"
              "        calls 1;\n        totalTime 9;\n        childTime 8;\n"
              "        active true;\n    }\n"]
    for i, (descr, calls, total) in enumerate(triggers, 1):
        blocks.append("    trigger%d\n    {\n        id %d;\n        parentId 0;\n"
                      "        description \"%s\";\n        calls %d;\n        totalTime %r;\n"
                      "        childTime 0;\n        active false;\n    }\n"
                      % (i, i, descr, calls, total))
    with open(path, "w") as fh:
        fh.write("FoamFile\n{\n    object profiling;\n}\n\nprofiling\n{\n"
                 + "\n".join(blocks) + "}\n")


def test_phase_times_from_the_profiles_written(tmp_path):
    """Means per step between the first and the last profile the run wrote
    (the master's, processor0's, in a decomposed run); a phase with two
    parents summed; one profile alone: the mean over all its steps."""
    case = tmp_path / "case"
    root = case / "processor0"
    write_profile(str(root / "0.003" / "uniform" / "profiling"),
                  [("cohesiveHardSphere::gather", 3, 0.9), ("cohesiveHardSphere::events", 3, 0.3)])
    write_profile(str(root / "0.01" / "uniform" / "profiling"),
                  [("cohesiveHardSphere::gather", 10, 1.6), ("cohesiveHardSphere::events", 6, 0.5),
                   ("cohesiveHardSphere::events", 4, 0.2), ("cloud::solve", 10, 5.0)])
    (case / "processor1" / "0.01").mkdir(parents=True)
    phases = core.phase_times(str(case))
    assert set(phases) == set(core.SCALING_PHASES)
    assert phases["gather"] == pytest.approx(100.0)       # 0.7 s over 7 steps
    assert phases["events"] == pytest.approx(400 / 7)
    assert phases["scatter"] == 0 and phases["refer"] == 0
    serial = tmp_path / "serial"
    write_profile(str(serial / "0.01" / "uniform" / "profiling"),
                  [("cohesiveHardSphere::gather", 10, 1.6)])
    (serial / "constant").mkdir()
    assert core.phase_times(str(serial))["gather"] == pytest.approx(160.0)


# ---- the accuracy part in the channel ------------------------------------------

def test_channel_accuracy_case_builds_the_dense_channel(tmp_path):
    case = accuracy.channel_accuracy_case(str(tmp_path / "ref"), "pairHertzDMT", steps=2, seed=3,
                                    nx=1, young=1e10)
    # one cell of H/32 along x at area fraction 0.2: 716 spheres
    assert case["n"] == 716 and case["nx"] == 1
    assert case["areaFraction"] == pytest.approx(accuracy.ACC_CH_PHI, abs=2e-4)
    L, H = 0.003 / 32, 0.003
    assert case["L"] == (pytest.approx(L, rel=1e-12), 1e3)
    # written at t = 0, not injected: apart across the cyclic patch, clear
    # of the walls, in the mesh's mid-plane, at the Poiseuille velocity
    c = readers.read_cloud(case["directory"], "0")
    x, U = c["positions"], c["U"]
    assert len(x) == 716 and np.all(x[:, 2] == 0.5 * L)
    assert np.all((x[:, 1] >= D / 2) & (x[:, 1] <= H - D / 2))
    dx = x[:, None, :2] - x[None, :, :2]
    dx[..., 0] -= L * np.round(dx[..., 0] / L)
    dist = np.sqrt((dx ** 2).sum(-1)) + np.eye(716)
    assert dist.min() > D
    assert np.allclose(U[:, 0], 30 * x[:, 1] / H * (1 - x[:, 1] / H), rtol=1e-12)
    assert np.all(U[:, 1:] == 0)
    other = accuracy.channel_accuracy_case(str(tmp_path / "other"), "pairHertzDMT", steps=2, seed=4,
                                     nx=1)
    assert not np.allclose(readers.read_cloud(other["directory"], "0")["positions"], x)
    props = open(os.path.join(case["directory"], "constant",
                              "kinematicCloudProperties")).read()
    assert re.search(r"injectionModels\s*\{\s*\}", props)
    assert "collisionModel pairCollision;" in props and "pairModel       hertzDMT;" in props
    assert "A                   %r;" % rc.rescaled_hamaker(1e10) in props
    assert "youngsModulus   10000000000.0;" in props and "contactCounter" in props
    hard = accuracy.channel_accuracy_case(str(tmp_path / "hard"), "cohesiveHardSphere", steps=2,
                                    nx=1, coeffs=models.hard_coeffs(cohesion="hertzDMT"))
    params = open(os.path.join(hard["directory"], "system", "caseParameters")).read()
    assert "cohesion            hertzDMT;" in params
    # the channel's coefficients are caseSetup's: only the law can change
    with pytest.raises(ValueError):
        accuracy.channel_accuracy_case(str(tmp_path / "bad"), "cohesiveHardSphere", nx=1,
                                 coeffs=models.hard_coeffs(e=0.5))


def test_channel_clusters_wrap_along_the_channel_only(tmp_path):
    case = accuracy.channel_accuracy_case(str(tmp_path / "ch"), "pairHertzDMT", steps=2, nx=1)
    L, H, z = case["L"][0], 0.003, 0.5 * 0.003 / 32
    x = [[0.3 * D, 0.5 * H], [L - 0.69 * D, 0.5 * H],              # across the cyclic
         [0.5 * L, 0.3 * D], [0.5 * L, H - 0.3 * D]]              # at the two walls
    x = np.column_stack([x, np.full(len(x), z)])
    hdg.write_cloud(case["directory"], x, np.zeros_like(x), D, RHO)
    # the walls' rebound of the centre lets a sphere reach into them; a box
    # wrapped across the walls too would join the last two
    assert sorted(accuracy.clusters(case["directory"], "pairHertzDMT", case["L"])) == [1, 1, 2]


def test_channel_accuracy_runs_count_as_the_models_do(tmp_path):
    # 10 steps of the one-cell channel: the hard sphere's agglomerates by
    # volume are its own counter's; the soft sphere's bound pairs are among
    # its open contacts
    cal = {"alpha": ALPHA, "gamma": GAMMA}
    hard = core.run_case(accuracy.channel_accuracy_case(
        str(tmp_path / "hard"), "cohesiveHardSphere", cal, nx=1, steps=10,
        coeffs=models.hard_coeffs()))
    out = accuracy.accuracy_outcome(hard, "cohesiveHardSphere", hard["L"])
    assert out["collisions"] > 10 and out["steps"] == 10
    assert out["agglomerations"] == core.counts(hard["directory"], "cohesiveHardSphere")[1] > 0
    soft = core.run_case(accuracy.channel_accuracy_case(
        str(tmp_path / "soft"), "pairHertzDMT", cal, nx=1, steps=10, young=1e6))
    out = accuracy.accuracy_outcome(soft, "pairHertzDMT", soft["L"], accuracy.bound_energy("pairHertzDMT", 1e6))
    assert out["collisions"] > 10
    assert 0 <= out["agglomerations"] <= core.counts(soft["directory"], "pairHertzDMT")[1]
