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
exactly (the app writes 17 significant digits).
"""
import numpy as np
import pytest

from test_scheduler import SCENES, images, run_app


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
