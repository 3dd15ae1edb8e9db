"""The hard-sphere scheduler on its own: one step of stepCollisions (and its
broad phase, sweptBoxGrid) through Test-stepCollisions, on random scenes of
spheres, periodic images and wall faces, against the brute-force reference
of reference_scheduler.py (every pair at every periodic shift and every wall
after every event, no grid; the law of reference_law.py).

Dense and dilute, 2-D and 3-D, sheared, periodic, between walls, agglomerating
within the step, several collisions per sphere: the same events in the same
order (times to 1e-9 of the step), the same counts, and the same final state
of every sphere to 1e-9 (positions to 1e-9 of the mean diameter, modulo the
periodic box; velocities to 1e-9 of the scene's speed; spins to 1e-9 of that
speed over the mean radius; diameters and masses to 1e-9 relative). And the
broad phase: every pair whose straight paths touch within the step is among
the candidates the grid offers at the start. Only behaviour is compared, so
that the tests hold whatever the grid's internals.
"""
import copy
import itertools
import math

import numpy as np
import pytest

from cohesivehs import calculator as cc
from cohesivehs import foamfile, materials

from support import reference_scheduler as ref

APP = "Test-stepCollisions"
D = materials.D    # mean diameter [m]
RHO = materials.RHO


# ---- scenes -------------------------------------------------------------------

def coefficients(**changes):
    coeffs = copy.deepcopy(materials.PAPER_COEFFS)
    coeffs.update(changes)
    return coeffs


def place(rng, n, box, periodic, flat, dmin, dmax):
    """n spheres apart (periodic images included), clear of the faces of the
    box along its walled axes, by random sequential addition; flat: in the
    plane z = 0."""
    x, d = np.empty((0, 3)), np.empty(0)
    box = np.asarray(box, float)
    for _ in range(200 * n):
        if len(d) == n:
            break
        di = rng.uniform(dmin, dmax)
        xi = rng.uniform(0, 1, 3) * box
        if flat:
            xi[2] = 0
        walled = [k for k in range(3 - flat) if not periodic[k]]
        if any(xi[k] < di / 2 or xi[k] > box[k] - di / 2 for k in walled):
            continue
        sep = x - xi
        for k in range(3):
            if periodic[k]:
                sep[:, k] -= box[k] * np.round(sep[:, k] / box[k])
        if np.all(np.linalg.norm(sep, axis=1) >= 0.5 * (d + di) * 1.001):
            x, d = np.vstack([x, xi]), np.append(d, di)
    assert len(d) == n, "too dense to place"
    return x, d


def wall_faces(rng, box, periodic, axis, flat):
    """The two walls across axis, each tiled into faces of random sizes that
    reach one box length beyond the box along the periodic axes."""
    axes = [(axis + 1) % 3, (axis + 2) % 3]
    spans = []
    for k in axes:
        if flat and k == 2:
            spans.append([-box[0], box[0]])
        elif periodic[k]:
            cuts = np.sort(rng.uniform(0, box[k], 2))
            spans.append([-box[k], *cuts, 2 * box[k]])
        else:
            spans.append([0, box[k]])
    walls = []
    for offset, outward in ((0.0, -1), (box[axis], 1)):
        for (lo_u, hi_u), (lo_v, hi_v) in itertools.product(
                zip(spans[0], spans[0][1:]), zip(spans[1], spans[1][1:])):
            walls.append(dict(axis=axis, offset=offset, outward=outward,
                              lo=(lo_u, lo_v), hi=(hi_u, hi_v)))
    return walls


def polygon(wall):
    """A reference wall rectangle as the scheduler's wall face: corners
    anticlockwise about the outward normal."""
    k, u, v = wall["axis"], (wall["axis"] + 1) % 3, (wall["axis"] + 2) % 3
    corners = []
    for cu, cv in ((0, 0), (1, 0), (1, 1), (0, 1)):
        p = np.zeros(3)
        p[k] = wall["offset"]
        p[u] = (wall["lo"], wall["hi"])[cu][0]
        p[v] = (wall["lo"], wall["hi"])[cv][1]
        corners.append(p)
    if wall["outward"] < 0:
        corners.reverse()
    normal = np.zeros(3)
    normal[k] = wall["outward"]
    return dict(centre=np.mean(corners, axis=0), normal=normal, points=corners)


def scene(seed, n, box, periodic, flat=False, walls_across=None, sigma=0.03,
          shear=0.0, drift=0.0, streams=0.0, deltaT=1e-4, coeffs=None, dmin=0.8 * D,
          dmax=1.2 * D):
    """Random spheres with Gaussian velocities (sigma per component) plus a
    shear U_x = shear*(y - box_y/2) + drift, every other sphere's U_x less
    and the rest's more by streams, and random spins."""
    rng = np.random.default_rng(seed)
    x, d = place(rng, n, box, periodic, flat, dmin, dmax)
    U = rng.normal(0, sigma, (n, 3))
    omega = rng.normal(0, sigma / (D / 2), (n, 3))
    if flat:
        U[:, 2] = 0
        omega[:, :2] = 0
    U[:, 0] += shear * (x[:, 1] - box[1] / 2) + drift
    U[:, 0] += streams * np.where(np.arange(n) % 2, 1.0, -1.0)
    keys = zip(rng.integers(0, 4, n), rng.permutation(n))
    spheres = [dict(d=d[i], rho=RHO, x=x[i], U=U[i], omega=omega[i], key=k)
               for i, k in enumerate(keys)]
    walls = [] if walls_across is None \
        else wall_faces(rng, box, periodic, walls_across, flat)
    return dict(coeffs=coeffs or coefficients(), deltaT=deltaT, spheres=spheres,
                box=np.asarray(box, float), periodic=periodic, walls=walls)


def images(sc):
    """The periodic images the cloud would refer: every shift of a sphere
    whose swept box, widened by twice the largest diameter and displacement,
    reaches into the box."""
    dT = sc["deltaT"]
    reach = 2 * (max(s["d"] for s in sc["spheres"])
                 + max(np.linalg.norm(s["U"]) for s in sc["spheres"]) * dT)
    out = []
    for i, s in enumerate(sc["spheres"]):
        lo = np.minimum(s["x"], s["x"] + s["U"] * dT) - s["d"] / 2 - reach
        hi = np.maximum(s["x"], s["x"] + s["U"] * dT) + s["d"] / 2 + reach
        for shift in ref.lattice_shifts(sc["box"], sc["periodic"])[1:]:
            if all(not sc["periodic"][k]
                   or (lo[k] + shift[k] < sc["box"][k] and hi[k] + shift[k] > 0)
                   for k in range(3)):
                out.append(dict(index=str(i), shift=shift))
    return out


# ---- the two sides ---------------------------------------------------------------

def run_app(sc, candidates=False):
    spheres = [dict(d=s["d"], rho=s["rho"], x=s["x"], U=s["U"], omega=s["omega"],
                    key="(%d %d)" % tuple(s["key"])) for s in sc["spheres"]]
    text = "\n".join([
        "deltaT %r;" % sc["deltaT"],
        foamfile.foam_dict({"cohesiveHardSphereCoeffs": sc["coeffs"]}),
        foamfile.foam_list("spheres", spheres),
        foamfile.foam_list("images", sc.get("images") or images(sc)),
        foamfile.foam_list("walls", [w if "points" in w else polygon(w) for w in sc["walls"]]),
    ]) + "\n"
    out = cc.run_text(text, app=APP, options=["-candidates"] if candidates else [])
    return dict(events=[r for r in out if "event" in r],
                spheres=[r for r in out if "sphere" in r],
                candidates=[r for r in out if "candidate" in r],
                counts=[r["counts"] for r in out if "counts" in r][0])


def run_reference(sc):
    return ref.Step(sc["coeffs"], sc["deltaT"], sc["spheres"], sc["box"],
                    sc["periodic"], sc["walls"])


def wrap(dx, sc):
    """A difference of positions modulo the periodic box."""
    dx = np.array(dx, float)
    for k in range(3):
        if sc["periodic"][k]:
            dx[k] -= sc["box"][k] * np.round(dx[k] / sc["box"][k])
    return dx


def plane(sc, wall):
    w = sc["walls"][wall]
    return (w["axis"], w["offset"], w["outward"])


def assert_same_step(sc, app, reference):
    """The same events in the same order, the same counts and final states."""
    dT, speed = sc["deltaT"], max(np.linalg.norm(s["U"]) for s in sc["spheres"])
    got, want = app["events"], reference.events
    for k, (g, w) in enumerate(zip(got, want)):
        where = f"event {k} of {len(want)}: {g} against {w}"
        assert g["event"] == w["event"] and g["outcome"] == w["outcome"], where
        assert g["time"] == pytest.approx(w["time"], abs=1e-9 * dT), where
        if w["event"] == "pair":
            assert {g["a"], g["b"]} == {w["a"], w["b"]}, where
        else:
            # coplanar faces touched at once at their seam: either is right
            assert g["a"] == w["a"] and plane(sc, g["wall"]) == plane(sc, w["wall"]), where
    assert len(got) == len(want)
    assert app["counts"] == dict(reference.counts, capped=0)

    final = reference.final()
    assert len(app["spheres"]) == len(final)
    for g, w in zip(app["spheres"], final):
        where = f"sphere {w['sphere']}: {g} against {w}"
        assert g["alive"] == w["alive"] and g["key"] == w["key"], where
        assert g["d"] == pytest.approx(w["d"], rel=1e-9), where
        assert g["m"] == pytest.approx(w["m"], rel=1e-9), where
        assert np.linalg.norm(wrap(g["x"] - w["x"], sc)) <= 1e-9 * D, where
        assert np.linalg.norm(g["U"] - w["U"]) <= 1e-9 * speed, where
        assert np.linalg.norm(g["omega"] - w["omega"]) <= 1e-9 * speed / (D / 2), where


def scene_features(sc, reference):
    """What a scene exercised: events per sphere, agglomerates that collide
    again in the step, contacts across the periodic boundary, wall contacts."""
    n = len(sc["spheres"])
    per_sphere = np.zeros(len(reference.x), int)
    for ev in reference.events:
        per_sphere[ev["a"]] += 1
        if ev["event"] == "pair":
            per_sphere[ev["b"]] += 1
    pairs = [ev for ev in reference.events if ev["event"] == "pair"]
    return dict(
        most_per_sphere=per_sphere.max(),
        agglomerations=reference.counts["agglomerations"],
        agglomerates_colliding=sum(max(ev["a"], ev.get("b", -1)) >= n for ev in reference.events),
        across_boundary=sum(np.any(ev["shift"] != 0) for ev in pairs),
        walls=reference.counts["wallCollisions"],
        overlapping=reference.counts["overlapping"])


# name: (scene, what it must exercise at least)
SCENES = {
    # 2-D, periodic in x and y, area fraction 0.33, hamakerContact: most
    # collisions agglomerate, agglomerates collide again within the step
    "dense 2-D periodic agglomerating": (
        lambda: scene(1, 150, (20 * D, 20 * D, D), (True, True, False), flat=True,
                      sigma=0.04, deltaT=5e-4),
        dict(most_per_sphere=4, agglomerations=20, agglomerates_colliding=10,
             across_boundary=5)),
    # the channel's shear, U = gamma y from the lower wall, across walls,
    # periodic along it: the mean flow carries the spheres 12 d a step (the
    # grid's frame moves with them)
    "sheared 2-D channel": (
        lambda: scene(2, 250, (60 * D, 20 * D, D), (True, False, False), flat=True,
                      walls_across=1, sigma=0.03, shear=3000.0,
                      drift=3000.0 * 10 * D, deltaT=4e-4),
        dict(most_per_sphere=3, agglomerations=10, agglomerates_colliding=2,
             across_boundary=3, walls=5)),
    # 3-D, dilute (volume fraction 0.05), six diameters a step, walls
    # across y, periodic in x and z; constantImpulse, Eq. 20 alone, the
    # tensor inertia
    "dilute 3-D between walls": (
        lambda: scene(3, 200, (16 * D, 16 * D, 16 * D), (True, False, True),
                      walls_across=1, sigma=0.035, deltaT=1e-3,
                      coeffs=coefficients(cohesion="constantImpulse",
                                          tangentialCriterion="none",
                                          agglomerateInertia="tensor",
                                          constantImpulseCoeffs={"Jnc": 1.5e-14})),
        dict(most_per_sphere=3, agglomerations=10, agglomerates_colliding=2,
             across_boundary=5, walls=20)),
    # 3-D, triply periodic, volume fraction 0.2: sliding captures repeat;
    # drifting 30 d a step across the periodic box
    "dense 3-D periodic": (
        lambda: scene(4, 150, (9 * D, 9 * D, 9 * D), (True, True, True),
                      sigma=0.03, drift=1.0, deltaT=3e-4),
        dict(most_per_sphere=4, agglomerations=10, agglomerates_colliding=5,
             across_boundary=10)),
    # two streams through each other, at 3 and -1 m/s along x (the grid's
    # frame moves at their mean, 1 m/s, and both stream 10 d a step through
    # it), periodic in x and y, elastic: every sphere's box away from where
    # it starts, in the frame, across the periodic boundary
    "counter-streaming 2-D periodic": (
        lambda: scene(6, 40, (40 * D, 12 * D, D), (True, True, False), flat=True,
                      sigma=0.03, drift=1.0, streams=2.0, deltaT=5e-5,
                      coeffs=coefficients(e=1.0, f=0.0, cohesion="none")),
        dict(most_per_sphere=3, across_boundary=5)),
    # elastic and frictionless, no cohesion: the hard-disk gas, about ten
    # collisions per sphere in the step
    "dense 2-D elastic gas": (
        lambda: scene(5, 150, (20 * D, 20 * D, D), (True, True, False), flat=True,
                      sigma=0.05, deltaT=5e-4,
                      coeffs=coefficients(e=1.0, f=0.0, cohesion="none")),
        dict(most_per_sphere=10, across_boundary=20)),
}


@pytest.fixture(scope="module", params=list(SCENES))
def case(request):
    make, needs = SCENES[request.param]
    sc = make()
    return request.param, sc, needs, run_app(sc, candidates=True), run_reference(sc)


def test_same_events_and_final_states_as_brute_force(case):
    name, sc, needs, app, reference = case
    features = scene_features(sc, reference)
    print(name, features)
    for key, least in needs.items():
        assert features[key] >= least, (key, features)
    assert_same_step(sc, app, reference)


def test_candidates_include_every_contact_of_the_start_paths(case):
    """Every pair (at every periodic shift) whose straight start-of-step
    paths touch within the step is offered by the broad phase."""
    name, sc, needs, app, reference = case
    box, per = sc["box"], sc["periodic"]

    def lattice(shift):
        return tuple(int(round(shift[k] / box[k])) if per[k] else 0 for k in range(3))

    offered = set()
    for c in app["candidates"]:
        a, b = c["candidate"]
        s = lattice(c["shift"])
        offered.add((a, b, s) if a < b else (b, a, tuple(-k for k in s)))

    sp = sc["spheres"]
    x = np.array([s["x"] for s in sp])
    U = np.array([s["U"] for s in sp])
    r = np.array([s["d"] for s in sp]) / 2
    shifts = ref.lattice_shifts(box, per)
    touching = set()
    for i in range(len(sp)):
        j = np.arange(i + 1, len(sp))
        d = x[j][:, None, :] + shifts[None, :, :] - x[i]
        w = np.broadcast_to((U[j] - U[i])[:, None, :], d.shape)
        tau = ref.contact_times(d, w, (r[j] + r[i])[:, None])
        for k, s in zip(*np.nonzero(tau <= sc["deltaT"])):
            touching.add((i, int(j[k]), lattice(shifts[s])))
    print(name, f"{len(touching)} pairs touch, {len(offered)} offered")
    assert touching, "a scene without contacts tests nothing"
    assert touching <= offered, sorted(touching - offered)[:10]


def test_hand_computed_chain_with_a_wall():
    """Sphere 0 meets sphere 1 at rest head-on, 1 rebounds off a wall and
    meets 0 again: times and velocities by hand, in both implementations."""
    v, e, r = 0.1, 0.8, D / 2
    t1 = 2 * D / v
    u0, u1 = v * (1 - e) / 2, v * (1 + e) / 2
    t2 = t1 + 2.5 * D / u1
    x0 = 2 * D + u0 * (t2 - t1)
    t3 = t2 + (5.5 * D - x0 - D) / (u0 + u1)
    x0, x1 = x0 + u0 * (t3 - t2), 5.5 * D - u1 * (t3 - t2)
    w0, w1 = u0 - (1 + e) / 2 * (u0 + u1), -u1 + (1 + e) / 2 * (u0 + u1)
    T = t3 + 2 * D / v
    sc = dict(coeffs=coefficients(e=e, cohesion="none"), deltaT=T,
              spheres=[dict(d=D, rho=RHO, x=np.zeros(3), U=np.array([v, 0, 0]),
                            omega=np.zeros(3), key=(0, 0)),
                       dict(d=D, rho=RHO, x=np.array([3 * D, 0, 0]), U=np.zeros(3),
                            omega=np.zeros(3), key=(0, 1))],
              box=np.ones(3), periodic=(False,) * 3,
              walls=[dict(axis=0, offset=6 * D, outward=1, lo=(-1, -1), hi=(1, 1))])
    reference, app = run_reference(sc), run_app(sc)
    for events in (reference.events, app["events"]):
        assert [(ev["event"], {ev["a"], ev.get("b", ev.get("wall"))}) for ev in events] \
            == [("pair", {0, 1}), ("wall", {1, 0}), ("pair", {0, 1})]
        np.testing.assert_allclose([ev["time"] for ev in events], [t1, t2, t3], rtol=1e-12)
    for final in (reference.final(), app["spheres"]):
        np.testing.assert_allclose([s["U"][0] for s in final], [w0, w1], atol=1e-12 * v)
        np.testing.assert_allclose([s["x"][0] for s in final],
                                   [x0 + w0 * (T - t3), x1 + w1 * (T - t3)],
                                   rtol=1e-12)
    assert_same_step(sc, app, reference)


def test_wall_face_widened_by_the_radius():
    """A sphere whose centre meets the wall's plane half a radius beyond the
    face's edge rebounds off it; one a radius and a half beyond passes."""
    v, r = 0.1, D / 2
    T = 5 * D / v
    sc = dict(coeffs=coefficients(cohesion="none"), deltaT=T,
              spheres=[dict(d=D, rho=RHO, x=np.array(x), U=np.array([v, 0, 0]),
                            omega=np.zeros(3), key=(0, k))
                       for k, x in enumerate([(0, 0, 0), (0, -r, 5 * D)])],
              box=np.ones(3), periodic=(False,) * 3,
              walls=[dict(axis=0, offset=3 * D, outward=1, lo=(0.5 * r, -1), hi=(1, 1))])
    reference, app = run_reference(sc), run_app(sc)
    for events, final in ((reference.events, reference.final()),
                          (app["events"], app["spheres"])):
        assert [(ev["event"], ev["a"]) for ev in events] == [("wall", 0)]
        assert events[0]["time"] == pytest.approx((3 * D - r) / v, rel=1e-12)
        np.testing.assert_allclose([s["U"][0] for s in final], [-v, v], rtol=1e-12)
    assert_same_step(sc, app, reference)


def test_stepped_wall_face_behind_its_run_first_face_is_met():
    """Parallel faces are one run of nearly one plane, skipped together by a
    sphere that cannot reach it: the bound is over every face of the run. The
    run's first face is six diameters ahead, out of the sphere's reach in the
    step; a face of the same normal three diameters ahead is on its path."""
    v, r = 0.1, D / 2
    sc = dict(coeffs=coefficients(cohesion="none"), deltaT=4 * D / v,
              spheres=[dict(d=D, rho=RHO, x=np.zeros(3), U=np.array([v, 0, 0]),
                            omega=np.zeros(3), key=(0, 0))],
              box=np.ones(3), periodic=(False,) * 3,
              walls=[dict(axis=0, offset=6 * D, outward=1, lo=(-1, -1), hi=(-0.5, 1)),
                     dict(axis=0, offset=3 * D, outward=1, lo=(-0.1, -1), hi=(0.1, 1))])
    reference, app = run_reference(sc), run_app(sc)
    for events in (reference.events, app["events"]):
        assert [(ev["event"], ev["a"], ev["wall"]) for ev in events] == [("wall", 0, 1)]
        assert events[0]["time"] == pytest.approx((3 * D - r) / v, rel=1e-12)
    assert_same_step(sc, app, reference)


def test_tilted_wall_face_far_along_its_run_is_met():
    """A face whose normal is within the run's tolerance of the first face's
    but tilted (a wall of large curvature), a metre along the wall from it:
    its plane is three diameters ahead where the first's is six, and the
    sphere meets it as the tilted plane has it (no reference: its faces are
    square to the axes)."""
    v, r, a = 0.1, D / 2, 5e-4
    n = np.array([math.cos(a), math.sin(a), 0.0])
    t1, t2 = np.array([-math.sin(a), math.cos(a), 0.0]), np.array([0.0, 0.0, 1.0])
    c = np.array([3 * D, 0.0, 0.0])
    tilted = dict(centre=c, normal=n,
                  points=[c + 0.1 * (su * t1 + sv * t2)
                          for su, sv in ((-1, -1), (1, -1), (1, 1), (-1, 1))])
    sc = dict(coeffs=coefficients(cohesion="none"), deltaT=4 * D / v,
              spheres=[dict(d=D, rho=RHO, x=np.zeros(3), U=np.array([v, 0, 0]),
                            omega=np.zeros(3), key=(0, 0))],
              box=np.ones(3), periodic=(False,) * 3,
              walls=[polygon(dict(axis=0, offset=6 * D, outward=1, lo=(-1, -1),
                                  hi=(-0.9, 1))),
                     tilted])
    events = run_app(sc)["events"]
    assert [(ev["event"], ev["a"], ev["wall"]) for ev in events] == [("wall", 0, 1)]
    assert events[0]["time"] == pytest.approx((3 * D - r / math.cos(a)) / v, rel=1e-9)


def test_agglomerate_met_through_its_second_parent_across_the_boundary():
    """An agglomerate lives in its first parent's frame; a sphere that finds
    the grid item of its second parent, across the periodic boundary, must
    see it shifted by where that parent was met. Sphere p meets q's image
    and they agglomerate near x = L in p's frame; then k, knocked by m
    towards q's old place, meets the agglomerate at x = 0. Only q's item
    reaches k's new path (p and k are given no images: in the cloud they
    would be, and would find it too), so a wrong shift loses the contact."""
    L, v, T = 10 * D, 0.02, 7.5e-5
    e = materials.PAPER_COEFFS["e"]
    t2 = 5.5e-5                        # m meets k, after p and q agglomerate
    w = 0.4 / ((1 + e) / 2)            # k leaves at 0.4 m/s, 0.8 D by the end
    xs = [(L - 0.7 * D, 5 * D), (0.4 * D, 5 * D), (1.6 * D, 5 * D),
          (2.6 * D + w * t2, 5 * D), (5 * D, 9 * D)]
    Us = [v, 0, 0, -w, w - v]         # the last, far away, keeps the mean at rest
    sc = dict(coeffs=coefficients(), deltaT=T,
              spheres=[dict(d=D, rho=RHO, x=np.array([x, y, 0.0]),
                            U=np.array([u, 0.0, 0.0]), omega=np.zeros(3), key=(0, k))
                       for k, ((x, y), u) in enumerate(zip(xs, Us))],
              box=np.array([L, 10 * D, D]), periodic=(True, False, False), walls=[],
              images=[dict(index="1", shift=np.array([L, 0, 0]))])
    reference, app = run_reference(sc), run_app(sc)
    for events in (reference.events, app["events"]):
        assert [(ev["outcome"], {ev["a"], ev["b"]}) for ev in events] == \
            [("agglomerate", {0, 1}), ("bounce", {2, 3}), ("bounce", {2, 5})], events
    assert_same_step(sc, app, reference)


def test_pair_met_through_an_image_in_a_frame_far_from_both_velocities():
    """The grid holds every box in one frame, whatever frame that is. Two
    fast spheres far away set the frame's velocity at 6 m/s; sphere b, at
    rest, is met across the periodic boundary by the image of p (1 m/s)
    after 1e-5 s. In the frame both boxes sweep backwards, b's over 30 d,
    p's image's over 25 d, and overlap; a box of b taken in another frame
    (at rest, only b's start) would miss p's image, and the contact."""
    L, T = 20 * D, 5e-5
    xs = [(1.5 * D, 5 * D), (L - 0.5 * D, 5 * D), (5 * D, 15 * D), (15 * D, 15 * D)]
    Us = [0.0, 1.0, 11.5, 11.5]
    sc = dict(coeffs=coefficients(), deltaT=T,
              spheres=[dict(d=D, rho=RHO, x=np.array([x, y, 0.0]),
                            U=np.array([u, 0.0, 0.0]), omega=np.zeros(3), key=(0, k))
                       for k, ((x, y), u) in enumerate(zip(xs, Us))],
              box=np.array([L, 20 * D, D]), periodic=(True, False, False), walls=[],
              images=[dict(index="1", shift=np.array([-L, 0, 0]))])
    reference, app = run_reference(sc), run_app(sc)
    for events in (reference.events, app["events"]):
        assert [(ev["outcome"], {ev["a"], ev["b"]}) for ev in events] == \
            [("bounce", {0, 1})], events
        assert events[0]["time"] == pytest.approx(D / Us[1], rel=1e-9)   # a gap of 1 d
    assert_same_step(sc, app, reference)


@pytest.mark.parametrize("entry, words", [
    ("spheres ({ d -1e-05; rho 2200; x (0 0 0); U (0 0 0); omega (0 0 0); });",
     ["'d'", "-1e-05", "spheres/0"]),
    ("spheres ({ d 1e-05; m 0; x (0 0 0); U (0 0 0); omega (0 0 0); });",
     ["'m'", "m = 0", "spheres/0"]),
    ("spheres ({ d 1e-05; rho 2200; x (0 0 0); U (0 0 0); omega (0 0 0); });\n"
     "images ({ index 1; shift (1 0 0); });", ["index = 1", "images/0"]),
])
def test_bad_scene_stops_naming_the_entry(entry, words):
    text = "deltaT 1e-4;\n" + foamfile.foam_dict({"cohesiveHardSphereCoeffs": coefficients()}) \
        + "\n" + entry + "\n"
    with pytest.raises(cc.CalculatorError) as info:
        cc.run_text(text, app=APP)
    msg = " ".join(info.value.stderr.split())
    assert "FOAM FATAL IO ERROR" in msg
    for w in words:
        assert w in msg, msg


def test_pair_left_approaching_collides_once():
    """With agglomeration off, a pair that Eq. 20 captures leaves still
    approaching; stepCollisions means to collide it once (no re-collision
    of a pair the law left approaching). Twenty such pairs, far apart, each
    head-on below the critical speed: one event each."""
    rng = np.random.default_rng(6)
    spheres = []
    for k in range(20):
        n = rng.normal(size=3)
        n /= np.linalg.norm(n)
        x1 = np.array([k * 100 * D, 0, 0])
        x2 = x1 + 1.5 * D * n
        v = rng.uniform(0.005, 0.02)
        spheres += [dict(d=D, rho=RHO, x=x1, U=v * n, omega=np.zeros(3), key=(0, 2 * k)),
                    dict(d=D, rho=RHO, x=x2, U=-v * n, omega=np.zeros(3), key=(0, 2 * k + 1))]
    sc = dict(coeffs=coefficients(agglomeration="off"), deltaT=1e-3, spheres=spheres,
              box=np.ones(3), periodic=(False,) * 3, walls=[])
    events = run_app(sc)["events"]
    assert sorted(ev["a"] // 2 for ev in events) == list(range(20))


def test_cap_on_a_spheres_collisions_in_a_step():
    """maxCollisionsPerStep: no sphere collides more often in the step, the
    contacts it then skips are counted, and below the cap nothing changes
    (the dense elastic gas, up to 10 collisions a sphere, capped at 3)."""
    make, _ = SCENES["dense 2-D elastic gas"]
    sc = make()
    free = run_app(sc)
    most = max(np.bincount([i for e in free["events"] for i in (e["a"], e["b"])]))
    assert most > 3 and free["counts"]["capped"] == 0
    same = run_app(dict(sc, coeffs=dict(sc["coeffs"], maxCollisionsPerStep=most)))
    assert same["events"] == free["events"]
    capped = run_app(dict(sc, coeffs=dict(sc["coeffs"], maxCollisionsPerStep=3)))
    per_sphere = np.bincount([i for e in capped["events"] for i in (e["a"], e["b"])])
    assert per_sphere.max() == 3 and capped["counts"]["capped"] > 0


@pytest.mark.parametrize("value, words", [(0, "outside the allowed range [1, 1e+06]"),
                                          (2.5, "is not a whole number")])
def test_bad_cap_is_named(value, words):
    sc = dict(coeffs=coefficients(maxCollisionsPerStep=value), deltaT=1e-4,
              spheres=[dict(d=D, rho=RHO, x=np.zeros(3), U=np.zeros(3), omega=np.zeros(3),
                            key=(0, 0))],
              box=np.ones(3), periodic=(False,) * 3, walls=[])
    with pytest.raises(cc.CalculatorError) as info:
        run_app(sc)
    msg = " ".join(info.value.stderr.split())
    assert "keyword 'maxCollisionsPerStep'" in msg and words in msg, msg
