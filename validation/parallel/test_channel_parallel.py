"""The channel tutorial (tutorials/channelAgglomeration), the whole chain
reduced, one-way, serial and with the particles decomposed on two
processors (./Allrun -np 2; from test_channel.py, where the other runs of
the chain are).

Tolerances: positions and velocities decomposed against serial to 1e-9
relative; the counters are integers and compare exactly.
"""
import subprocess

import numpy as np

from cohesivehs import poiseuille as cp
from cohesivehs import readers

# reduced_channel: the module fixture (one run of the reduced chain)
from support.channel import N0, REDUCED, check_books, reduced_channel


def test_the_reduced_channel_runs_and_keeps_its_books(reduced_channel):
    """The tutorial, reduced (REDUCED), and both figures. The developed flow
    is Poiseuille's; the particle run keeps its books (check_books); the
    figures are drawn. The particles decomposed on two processors give the
    same counters and cloud. A further run keeps the flow."""
    dest, proc = reduced_channel
    assert "passed" in proc.stdout and "particles: 275 steps" in proc.stdout
    flow = cp.check_poiseuille(str(dest / "flow"))
    assert abs(flow["centreline_ratio"] / 1.5 - 1) < 0.01 and flow["passed"]

    part = str(dest / "particles")
    c, times = check_books(part, N0, proc)
    assert (dest / "collisions.png").stat().st_size > 10000
    assert (dest / "particles.png").stat().st_size > 10000

    # Decomposed in two slabs (the cyclic ends join them as well): the same
    # counters and, reconstructed, the same cloud
    serial = {name: readers.read_cloud(part, name) for name in times}
    proc = subprocess.run(["./Allrun"] + REDUCED + ["-np", "2"], cwd=dest,
                          capture_output=True, text=True)
    assert proc.returncode == 0, proc.stdout + proc.stderr
    assert "developed before" in proc.stdout
    c2 = readers.read_collisions(part)
    for key in ("time", "collisions", "bounces", "agglomerations", "repeats", "parcels"):
        np.testing.assert_array_equal(c2[key], c[key])
    assert readers.cloud_times(part) == times
    for name in times:
        a, b = serial[name], readers.read_cloud(part, name)
        rows = [np.column_stack([s["d"], s["positions"], s["U"]]) for s in (a, b)]
        rows = [r[np.lexsort(r.T[::-1])] for r in rows]
        np.testing.assert_allclose(rows[1], rows[0], rtol=1e-9, atol=1e-12)

    proc = subprocess.run(["./Allrun"] + REDUCED[:2] + ["-particles", "20", "-endTime",
                          "0.0001"], cwd=dest, capture_output=True, text=True)
    assert proc.returncode == 0 and "developed before" in proc.stdout, proc.stdout
