"""The injection step: a cloud injected with a velocity collides as the same
cloud written at t = 0, whatever the time step.

OpenFOAM v1912 moves a parcel injected with a velocity over the rest of its
injection step when it injects it, and the cloud's motion moves it over the
whole step again; cohesiveHardSphere moves such a parcel back by the second
move before it gathers the step's paths (CohesiveHardSphere's
undoInjectionMove). The scene is the issue's: 1000 of the channel's
spheres at area fraction 0.2, Maxwellian at 5 cm/s, `cohesion none`
(e 0.9, f 0.15), injected at t = 0 by kinematicLookupTableInjection from a
table of the written gas's positions and velocities (all in the first
step, over its first thousandth: parcelsToInject is the table's size times
the step times parcelsPerSecond, in every step that starts within the
duration), counted over 0.2 ms at 0.25 to 16 times a step of 3.125 us
(256 to 4 steps).

Tolerances. In a force-free gas the paths are straight between collisions
and the hard sphere collides every contact of a step in time order, so the
written gas gives the same count at every step. The injected gas starts
where the written one does to within its parcels' injection times (a
thousandth of a step, 1e-8 m for the fastest at 16 times), so it must give
the written gas's count within 0.5% at every step (pairs of contacts that
close in time can swap), and the counts of the four steps must agree
within 3 sqrt(n) of their mean n (the statistical spread of one initial
gas). The first step's collisions must be within 3 sqrt(k) of the k
collisions of a step at the run's mean rate (Poisson). Measured: 559
collisions at every step, written or injected, 6, 11, 33 and 138 of them
in the first step. Without the fix: 562, 566, 604 and 709 injected, of
which 7, 20, 62 and 284 in the first step (twice the written gas's).
"""
import os
import re
import shutil

import numpy as np
import pytest

from cohesivehs import foamfile, materials, readers
from cohesivehs.cases import gas as hdg

N = 1000
STEP = 3.125e-6
END = 0.2e-3
FACTORS = (0.25, 1, 4, 16)


def gas(directory, delta_t, injected):
    """The gas, written at t = 0 or injected then; cohesion none."""
    coeffs = dict(materials.PAPER_COEFFS, cohesion="none")
    g = hdg.make_case(str(directory), n=N, phi=0.2, u_scale=0.05, seed=3,
                      delta_t=delta_t, end_time=END, write_interval=10 ** 6,
                      coeffs=coeffs, overwrite=True)
    if injected:
        shutil.rmtree(os.path.join(g["directory"], "0", "lagrangian"))
        shutil.rmtree(os.path.join(g["directory"], "0", "uniform"))
        with open(os.path.join(g["directory"], "constant", "injectionTable"), "w") as fh:
            fh.write(foamfile.header("GlobalIOList<kinematicParcelInjectionData>", "constant",
                                     "injectionTable") + "\n")
            fh.write("%d\n(\n" % N)
            for x, u in zip(g["positions"], g["U"]):
                fh.write("%s %s %r %r %r\n" % (foamfile.vector(x), foamfile.vector(u),
                                                 g["diameter"], g["density"], 1e-3))
            fh.write(")\n" + foamfile.FOOTER)
        props = os.path.join(g["directory"], "constant", "kinematicCloudProperties")
        with open(props) as fh:
            text = fh.read()
        text, count = re.subn(r"(?m)^(\s*)injectionModels\s*\{\s*\}", r"""\1injectionModels
\1{
\1    table
\1    {
\1        type            kinematicLookupTableInjection;
\1        inputFile       "injectionTable";
\1        SOI             0;
\1        duration        %r;
\1        parcelsPerSecond %r;
\1        randomise       false;
\1        massTotal       0;
\1        parcelBasisType fixed;
\1        nParticle       1;
\1    }
\1}""" % (1e-3 * delta_t, (1 + 1e-6) / delta_t), text)
        assert count == 1
        with open(props, "w") as fh:
            fh.write(text)
    hdg.run_case(g["directory"])
    return readers.read_collisions(g["directory"])


@pytest.fixture(scope="module")
def runs(tmp_path_factory):
    top = tmp_path_factory.mktemp("injectionStep")
    out = {}
    for f in FACTORS:
        for injected in (False, True):
            out[f, injected] = gas(top / ("%s_%g" % ("injected" if injected else "written", f)),
                                   f * STEP, injected)
    return out


def test_every_parcel_injected(runs):
    for f in FACTORS:
        c = runs[f, True]
        assert int(c["parcels"][0]) == N, f


def test_injected_counts_as_written(runs):
    for f in FACTORS:
        written = runs[f, False]["collisions"][-1]
        injected = runs[f, True]["collisions"][-1]
        assert abs(injected - written) <= 0.005 * written, (f, injected, written)


def test_counts_independent_of_step(runs):
    counts = np.array([runs[f, True]["collisions"][-1] for f in FACTORS], float)
    mean = counts.mean()
    assert np.all(np.abs(counts - mean) <= 3 * np.sqrt(mean)), counts


def test_first_step_not_special(runs):
    for f in FACTORS:
        c = runs[f, True]
        k = c["collisions"][-1] * (f * STEP) / END
        first = c["collisions"][0]
        assert first <= k + 3 * np.sqrt(max(k, 1.0)), (f, first, k)
