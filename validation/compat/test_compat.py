"""OpenFOAM's colliding-cloud tutorials with collisionModel cohesiveHardSphere
(doc/compatibility.md): the hopper (hopperInitialState, hopperEmptying),
mixerVesselAMI2D and DPMFoam's Goldschmidt from Debian's openfoam-examples,
each with the tutorial's own coefficients as the hard sphere's
(cohesivehs.cases.compat), run for a bounded number of steps, serially and
decomposed, each run bounded in wall time (a hang fails as a timeout).

Each run keeps exact books (the model stops itself when its own fail; here
the parcel count the tracking reports at every step is the model's
collisions.dat count), and its scene report's verdict is recorded and
checked: the packed hopper needs a soft sphere from its first step (and
onInvalidScene stop stops it there); the mixer's moving mesh is refused at
once. Each tutorial also runs on its own decomposition (the hopper's
(4 1 1), Goldschmidt's (1 6 1)), and Goldschmidt's walls top and bottom,
which its inflow crosses (zeroGradient there), are walls at rest.
"""
import re
import time

import numpy as np
import pytest

from cohesivehs import readers
from cohesivehs.cases import compat

HOPPER_STEPS = 100      # from the lattice: about 0.05 s a step serially
GOLD_STEPS = 200        # Goldschmidt: of its 250 000 (5 s at 2e-5 s)
TIMEOUT = 240           # s, each run: a hang fails


def prepared(tmp_path_factory, name, steps, **kw):
    return compat.prepare(name, str(tmp_path_factory.mktemp(name) / name), steps, **kw)


def assert_exact_books(case):
    """The tracking's parcels at every step are the model's, every step ran."""
    b = compat.books(case)
    assert len(b["counted"]) == case["steps"]
    assert b["tracked"] == b["counted"], (b["tracked"][:5], b["counted"][:5])
    assert b["agglomerations"] == 0      # agglomeration off
    return b


@pytest.fixture(scope="module")
def hopper(tmp_path_factory):
    case = prepared(tmp_path_factory, "hopperInitialState", HOPPER_STEPS)
    compat.run(case, timeout=TIMEOUT)
    return case


@pytest.fixture(scope="module")
def hopper_decomposed(tmp_path_factory):
    case = prepared(tmp_path_factory, "hopperInitialState", HOPPER_STEPS)
    compat.run(case, ranks=4, n=(2, 2, 1), timeout=TIMEOUT)
    return case


def test_the_tutorials_coefficients_become_the_hard_spheres(hopper):
    """alpha 0.12 of the spring-slider-dashpot is e = 0.8446 (Tsuji's law
    integrated, to 1e-5); mu is f, frontAndBack's own mu an override; each
    parcel is one particle already (nothing changed)."""
    c = hopper["coeffs"]
    assert c["e"] == pytest.approx(0.84465, abs=1e-4) and c["f"] == 0.52
    assert c["walls"]["e"] == c["e"] and c["walls"]["f"] == 0.43
    assert c["walls"]["patches"] == {"frontAndBack": {"f": 0.1}}
    assert hopper["changes"] == []


@pytest.mark.parametrize("which", ["serial", "decomposed"])
def test_hopper_keeps_exact_books(hopper, hopper_decomposed, which):
    case = hopper if which == "serial" else hopper_decomposed
    b = assert_exact_books(case)
    assert b["counted"] == [3300] * HOPPER_STEPS and b["collisions"] > 0


def test_hopper_needs_a_soft_sphere_from_its_first_step(hopper, hopper_decomposed):
    """The tutorial's lattice of touching spheres is packed from the start:
    both verdicts hold at step 1, serially and decomposed, and the log says so."""
    for case in (hopper, hopper_decomposed):
        v = compat.verdict(case)
        assert v["contactVerdictStep"] == 1 and v["collapseStep"] == 1
        assert v["contactOverFreeTime"] > 0.1 and v["cappedContacts"] > 0
        assert v["recommends"].startswith("soft sphere")
        assert "From step 1 of this run" in compat.log_text(case)


def test_hopper_stops_at_its_verdict_with_on_invalid_scene_stop(tmp_path):
    case = compat.prepare("hopperInitialState", str(tmp_path / "hopper"), HOPPER_STEPS,
                          on_invalid_scene="stop")
    with pytest.raises(RuntimeError):
        compat.run(case, timeout=TIMEOUT)
    log = " ".join(compat.log_text(case).split())
    assert re.search(r"FOAM FATAL ERROR.*At step 1 of this run .*The scene needs a soft "
                     r"sphere \(collisionModel pairCollision\)", log), log[-2000:]
    _, measured = readers.read_scene(case["directory"])
    assert measured["steps"] == 1 and measured["contactVerdictStep"] == 1


def test_hopper_on_the_tutorials_decomposition(tmp_path):
    """The tutorial's own decomposeParDict, (4 1 1) slabs: its 3300 parcels
    at every step, books exact, the verdict as serially."""
    steps = 10
    case = compat.prepare("hopperInitialState", str(tmp_path / "hopper"), steps)
    compat.run(case, ranks=4, timeout=TIMEOUT)
    b = assert_exact_books(case)
    assert b["counted"] == [3300] * steps
    v = compat.verdict(case)
    assert v["contactVerdictStep"] == 1 and v["recommends"].startswith("soft sphere")


@pytest.mark.parametrize("ranks", [1, 4])
def test_hopper_empties_with_exact_books(tmp_path, hopper, ranks):
    """hopperEmptying from the hopper's state (mapFields, as its Allrun):
    the outlet open, books exact, the same verdict."""
    case = compat.prepare("hopperEmptying", str(tmp_path / "emptying"), HOPPER_STEPS,
                          packed=hopper["directory"])
    compat.run(case, ranks=ranks, n=(2, 2, 1), timeout=TIMEOUT)
    assert_exact_books(case)
    v = compat.verdict(case)
    assert v["contactVerdictStep"] == 1 and v["recommends"].startswith("soft sphere")


def test_mixer_moving_mesh_is_refused_at_once(tmp_path):
    """mixerVesselAMI2D (a rotating AMI mesh) stops at its first step with
    the model's FatalError, well within the bound (it once hung)."""
    case = compat.prepare("mixerVesselAMI2D", str(tmp_path / "mixer"), 20)
    started = time.time()
    with pytest.raises(RuntimeError, match="exit 1"):
        compat.run(case, timeout=TIMEOUT)
    assert time.time() - started < TIMEOUT / 4
    log = " ".join(compat.log_text(case).split())
    assert re.search(r"FOAM FATAL ERROR.*The mesh region0 " + compat.MOVING_MESH, log)
    assert log.count("Time = ") == 1


@pytest.mark.parametrize("ranks, n", [(1, None), (2, (1, 2, 1)), (6, None)])
def test_goldschmidt_first_steps(tmp_path, ranks, n):
    """The fluidised column, DPMFoam, serially, on 2 ranks and on its own
    (1 6 1): books exact at every step, its loose bed a hard-sphere scene
    (no verdict for a soft sphere) in its first steps; its walls top and
    bottom, which the inflow crosses, at rest."""
    case = compat.prepare("Goldschmidt", str(tmp_path / "column"), GOLD_STEPS)
    assert case["coeffs"]["e"] == pytest.approx(0.97229, abs=1e-4)
    compat.run(case, ranks=ranks, n=n, timeout=TIMEOUT)
    b = assert_exact_books(case)
    assert b["counted"] == [24750] * GOLD_STEPS
    v = compat.verdict(case)
    assert v["contactVerdictStep"] == -1 and v["collapseStep"] == -1


def test_decomposed_hopper_against_serial(hopper, hopper_decomposed):
    """The same parcels, step by step; the collisions not the serial run's
    (7 to 9% more at every step): the lattice's touching spheres approach
    at 1e-15 m/s, round-off, which the processors' tracking changes, so the
    counts of this scene are not comparable to the event (unlike the
    doc/parallel.md scenes)."""
    s = readers.read_collisions(hopper["directory"])
    p = readers.read_collisions(hopper_decomposed["directory"])
    np.testing.assert_array_equal(p["parcels"], s["parcels"])
    np.testing.assert_allclose(p["collisions"], s["collisions"], rtol=0.25)
