"""cloudFunction agglomerateSizes: the size distribution of the
agglomerates at every write, on the agglomerating gas of support.cloud
(400 disks of 10 um, the paper's law, 100 steps, a write every 25). Checked
against the written cloud's diameters (each parcel (d/d0)^3 primaries),
the primaries' books (all 400 in flight, periodic, no deposits) and the
counters (every agglomeration takes one parcel: the parcels of N
primaries hold N - 1 of them), exactly; serially and on 2 ranks.
"""
import os
import re

import numpy as np
import pytest

from cohesivehs import readers
from cohesivehs.cases import gas as hdg

from support.cloud import D, agglomerating_gas, counters


def with_sizes(gas, entry="primaryDiameter %r;" % D):
    props = os.path.join(gas["directory"], "constant", "kinematicCloudProperties")
    with open(props) as fh:
        text = fh.read()
    new = ("cloudFunctions\n{\n    agglomerates\n    {\n        type            "
           "agglomerateSizes;\n        %s\n    }\n}" % entry)
    text, n = re.subn(r"(?m)^cloudFunctions\s*\{\s*\}", new, text)
    assert n == 1
    with open(props, "w") as fh:
        fh.write(text)
    return gas


def read_sizes(directory, time):
    path = os.path.join(directory, "postProcessing", "kinematicCloud", "agglomerates", time,
                        "sizes.dat")
    return np.loadtxt(path, comments="#", ndmin=2)


def assert_sizes(gas):
    directory = gas["directory"]
    dat = counters(directory)
    shares = np.loadtxt(os.path.join(directory, "postProcessing", "kinematicCloud",
                                     "agglomerates", "0", "shares.dat"), comments="#", ndmin=2)
    times = [t for t in readers.cloud_times(directory) if readers.time_value(t) > 0]
    assert len(times) == 4 and len(shares) == 4
    for row, name in zip(shares, times):
        t = readers.time_value(name)
        assert row[0] == pytest.approx(t, rel=1e-9)
        n = np.rint((readers.read_cloud(directory, name)["d"] / D) ** 3).astype(int)
        sizes, parcels = np.unique(n, return_counts=True)
        table = read_sizes(directory, name)
        np.testing.assert_array_equal(table[:, 0], sizes)
        np.testing.assert_array_equal(table[:, 1], parcels)
        np.testing.assert_array_equal(table[:, 2], sizes * parcels)
        np.testing.assert_allclose(table[:, 3], sizes * parcels / gas["n"], rtol=1e-12)
        # The books: every primary in flight, one parcel less an agglomeration
        agglomerations = dat[np.argmin(np.abs(dat[:, 0] - t)), 3]
        assert (sizes * parcels).sum() == gas["n"]
        assert ((sizes - 1) * parcels).sum() == agglomerations
        share = [(sizes * parcels)[sizes == k].sum() / gas["n"] for k in (1, 2, 3)]
        expected = [len(n), (n > 1).sum(), gas["n"]] + share + [1 - sum(share)]
        np.testing.assert_allclose(row[1:], expected, rtol=1e-12, atol=1e-15)
    assert n.max() >= 3


@pytest.mark.parametrize("ranks", [1, 2])
def test_cloud_agglomerate_sizes_are_the_clouds(tmp_path, ranks):
    gas = with_sizes(agglomerating_gas(tmp_path / "gas"))
    hdg.run_case(gas["directory"], ranks=ranks)
    assert_sizes(gas)
    log = open(os.path.join(gas["directory"], "log.icoUncoupledKinematicParcelFoam")).read()
    assert re.search(r"agglomerates: \d+ of \d+ parcels; shares of the 400 primaries in sizes "
                     r"1, 2, 3, 4\+: ", log)


@pytest.mark.parametrize("entry, words", [
    ("primaryDiameter %r;" % (0.9 * D), r"parcel \(\d+ \d+\) at \(.*\) of diameter 1(\.0+\d*)?e-05 "
     r"m holds 1\.37\d* primary volumes of primaryDiameter 9(\.0+\d*)?e-06 m, not a whole number"),
    ("", r"primaryDiameter"),
    ("primaryDiameter 0;", r"primaryDiameter"),
    ("primaryDiameter 1e-5; bins 4;", r"bins")])
def test_cloud_agglomerate_sizes_bad_entries_are_named(tmp_path, entry, words):
    gas = with_sizes(agglomerating_gas(tmp_path / "gas", end_steps=25), entry)
    with pytest.raises(RuntimeError) as err:
        hdg.run_case(gas["directory"])
    assert re.search(words, " ".join(str(err.value).split())), str(err.value)[-2000:]
