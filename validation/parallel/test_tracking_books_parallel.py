"""The tracking's books (cloud/test_tracking_books.py) decomposed in two
slabs across x (2 1 1): particle 1 crosses from processor 0 to 1 before
it escapes or is removed."""
import re

import pytest

from cohesivehs import readers
from cohesivehs.cases import gas as hdg

from support.scenes import log_of
from support.walls import books_case, collector, outlet, restore0


def run_decomposed(case):
    restore0(case)
    hdg.run_case(case, ranks=2, n=(2, 1, 1))


def test_cloud_tracking_books_decomposed(tmp_path):
    """Through the outlet on processor 1, particle 2 injected on it: the
    books hold; removed by the collector there: the run stops naming
    particle 1 on processor 1, where it was when the last step ended."""
    case = books_case(tmp_path, "outlet")
    outlet(case)
    run_decomposed(case)
    assert len(readers.read_cloud(case, "0.004")["positions"]) == 1

    case = books_case(tmp_path, "removed")
    collector(case)
    with pytest.raises(RuntimeError):
        run_decomposed(case)
    # The whole log: the ranks' error output need not come last in it
    log = " ".join(log_of(case).split())
    assert re.search(r"1 parcels now \(expected 2\)\. Particles \(origProc origId\) missing, "
                     r"with the processor that held them: \(0 0\) on 1 ", log), log[-3000:]
