# SPDX-License-Identifier: GPL-3.0-or-later
"""One step of the scheduler does not depend on the order of its spheres.

A decomposed run gathers the same spheres in another order than serial (by
processor), and a run after a restart or a re-decomposition in yet another.
Given the same spheres with the same keys (origProc, origId), in any order,
the step must do the same events in the same order with the same outcomes
to the last bit: a pair is solved and collided from its smaller key's side,
and events at one time go by key (src/core/scheduler/stepPaths).

Through Test-stepCollisions on test_scheduler.py's scenes (periodic,
sheared, walled, agglomerating, elastic), each run once as given and under
three random permutations of its spheres (their images follow them).
Events are compared by their spheres' keys, final states by key, all
exactly (the app writes 17 significant digits). A split numbers wall faces
otherwise too: two faces touched at one instant go in the order of a key
of their centres, not of their index (a corner, its faces listed either
way).
"""
import numpy as np
import pytest

from test_scheduler import D, RHO, SCENES, coefficients, images, run_app


def permuted(sc, order):
    out = dict(sc, spheres=[sc["spheres"][i] for i in order])
    out["images"] = images(out)
    return out


def by_keys(app):
    """The events as (kind, time, keys or key and wall, outcome), the
    live spheres' final states by key: what no order of the input changes."""
    key = {s["sphere"]: tuple(s["key"]) for s in app["spheres"]}
    events = []
    for e in app["events"]:
        if e["event"] == "pair":
            who = tuple(sorted((key[e["a"]], key[e["b"]])))
        else:
            who = (key[e["a"]], e["wall"])
        events.append((e["event"], e["time"], who, e["outcome"]))
    final = {tuple(s["key"]): (s["d"], s["m"], tuple(s["x"]), tuple(s["U"]),
                               tuple(s["omega"]))
             for s in app["spheres"] if s["alive"]}
    return events, final, app["counts"]


@pytest.mark.parametrize("name", list(SCENES))
def test_any_order_of_the_spheres_gives_the_same_step_to_the_bit(name):
    sc = SCENES[name][0]()
    want_events, want_final, want_counts = by_keys(run_app(dict(sc, images=images(sc))))
    assert len(want_events) > 10
    rng = np.random.default_rng(11)
    for _ in range(3):
        order = rng.permutation(len(sc["spheres"]))
        events, final, counts = by_keys(run_app(permuted(sc, order)))
        assert counts == want_counts
        for k, (got, want) in enumerate(zip(events, want_events)):
            assert got == want, "event %d of %d" % (k, len(want_events))
        assert len(events) == len(want_events)
        assert final == want_final


def corner(order):
    """A sphere moving diagonally into the corner of two wall faces, x = 0
    and y = 0, which it touches at one instant (its gaps and approach
    speeds to both are the same bits); the faces listed in order."""
    r, L, v = D / 2, 20 * D, 0.05
    faces = {
        "x": dict(centre=np.array([0.0, L / 2, 0.0]), normal=np.array([-1.0, 0, 0]),
                  points=[np.array(p) for p in ((0, 0, -L), (0, 0, L), (0, L, L), (0, L, -L))]),
        "y": dict(centre=np.array([L / 2, 0.0, 0.0]), normal=np.array([0, -1.0, 0]),
                  points=[np.array(p) for p in ((0, 0, -L), (L, 0, -L), (L, 0, L), (0, 0, L))]),
    }
    x = 3 * r
    sphere = dict(d=D, rho=RHO, x=np.array([x, x, 0.0]), U=np.array([-v, -v, 0.0]),
                  omega=np.zeros(3), key=(0, 0))
    return dict(coeffs=coefficients(), deltaT=4 * r / v, spheres=[sphere], images=[],
                walls=[faces[k] for k in order], box=np.full(3, L),
                periodic=(False,) * 3)


def test_faces_touched_at_one_instant_go_in_the_order_of_their_centres():
    """The faces of a split are numbered otherwise: the corner's two faces
    listed either way give the same events, face for face (by its normal),
    and the same end."""
    runs = {}
    for order in ("xy", "yx"):
        sc = corner(order)
        app = run_app(sc)
        normals = [tuple(sc["walls"][e["wall"]]["normal"]) for e in app["events"]]
        assert len(normals) == 2 and app["events"][0]["time"] == app["events"][1]["time"]
        runs[order] = (normals, app["spheres"][0]["U"].tolist())
    assert runs["xy"] == runs["yx"]
