"""Long runs: 10^5 steps of small gases. The books hold at every step (the
model stops the run at the first that breaks them) and at the end; an
elastic gas keeps its kinetic energy to round-off; the solver's memory does
not grow once the run is under way."""
import numpy as np

from support.soak import (STEPS, assert_books, elastic_gas, kinetic_energy, run_sampled,
                          walled_gas)


def test_elastic_gas_keeps_its_energy_and_memory_over_1e5_steps(tmp_path):
    gas = elastic_gas(tmp_path / "elastic")
    samples = run_sampled(gas)
    E0 = kinetic_energy(gas, "0")
    E1 = kinetic_energy(gas, STEPS * gas["deltaT"])
    # Hundreds of thousands of elastic collisions, each exact but for
    # round-off (1e-16 a collision, as a random walk)
    assert abs(E1 - E0) <= 1e-11 * E0, (E0, E1, E1 / E0 - 1)
    # Resident memory after the first thousand steps (the first 5% of the
    # run, set-up included) against the rest of it up to the last 5% (the
    # final write's buffers and the teardown, once), every particle in
    # flight and colliding throughout: no growth beyond the allocator's
    # rounding (1 MB)
    t = np.array([s[0] for s in samples])
    rss = np.array([s[1] for s in samples])
    assert len(t) > 50, "too few memory samples"
    early = rss[(t > 0.03 * t[-1]) & (t <= 0.05 * t[-1])].max()
    run = (t > 0.05 * t[-1]) & (t < 0.95 * t[-1])
    late = rss[run].max()
    grown = t[run][rss[run] > early + 1.0]
    assert late <= early + 1.0, (early, late, "first above at %.3g of the run's %.3g s"
                                 % (grown[0] / t[-1], t[-1]))


def test_walled_agglomerating_gas_keeps_its_books_over_1e5_steps(tmp_path):
    gas = walled_gas(tmp_path / "walled")
    run_sampled(gas)
    c = assert_books(gas)
    assert c["bounces"][-1] > 0 and c["agglomerations"][-1] > 0
    assert sum(c[k][-1] for k in c if k.endswith("Depositions")) > 0
