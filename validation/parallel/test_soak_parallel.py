"""The walled, agglomerating, depositing gas of validation/cloud/test_soak.py
over 10^5 steps on 2 ranks: the books hold at every step (the model stops
the run at the first that breaks them) and at the end."""
from cohesivehs.cases import gas as hdg

from support.soak import assert_books, walled_gas


def test_walled_agglomerating_gas_keeps_its_books_over_1e5_steps_on_2_ranks(tmp_path):
    gas = walled_gas(tmp_path / "walled")
    hdg.run_case(gas["directory"], timeout=1200, ranks=2)
    c = assert_books(gas)
    assert c["bounces"][-1] > 0 and c["agglomerations"][-1] > 0
    assert sum(c[k][-1] for k in c if k.endswith("Depositions")) > 0
