"""cohesion hertzDMT in the cloud (from test_hertz_dmt.py, where the law is
tested through the calculator): the agglomerating gas keeps its books, the
law is built once and each pair type's Tabor parameter logged once.
"""
import os

from support.hertz_dmt import dmt, pair_types


def test_the_cloud_takes_hertz_dmt(tmp_path):
    """test_cloud.py's agglomerating gas with hertzDMT: the books kept, the
    law built once, each pair type's Tabor parameter logged once."""
    from cohesivehs.cases import gas as hdg
    from support.cloud import D, assert_agglomeration_books, counters
    u = 0.03
    gas = hdg.make_case(str(tmp_path / "gas"), n=400, phi=0.25, u_scale=u, seed=3,
                        coeffs=dmt(), delta_t=0.2 * D / u, end_time=100 * 0.2 * D / u,
                        write_interval=25, omega_scale=1000)
    hdg.run_case(gas["directory"])
    dat = counters(gas["directory"])
    assert dat[-1, 3] > 50 and dat[-1, 2] > 0         # it agglomerates and bounces
    assert_agglomeration_books(gas, dat)
    with open(os.path.join(gas["directory"], "log.icoUncoupledKinematicParcelFoam")) as fh:
        log = fh.read()
    assert log.count("hertzDMT: alpha = ") == 1
    radii = [t[0] for t in pair_types(log)]
    assert len(radii) > 2 and len(set(radii)) == len(radii)
