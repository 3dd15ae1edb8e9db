"""The hertzDMT tests' helpers that tests of several tiers use (from
test_hertz_dmt.py): the 10 um quartz pair, its hertzDMT coefficients and
the pair types the law reports in a log.
"""
import re

from cohesivehs.theory import contact as rc

PAIR = rc.Pair()
NUMBER = r"([-\d.e+]+)"


def dmt(pair=PAIR, **changes):
    c = pair.coeffs("hertzDMT")
    for key, value in changes.items():
        if key in ("A", "E", "nu", "Dc", "attractionTail", "frictionLoad"):
            c["hertzDMTCoeffs"][key] = value
        else:
            c[key] = value
    return c


def pair_types(log):
    """(r*, mu, critical speed or None) of each reported pair type."""
    return [(float(a), float(b), float(c) if c else None) for a, b, c in re.findall(
        r"pair type r\* = %s m: Tabor parameter mu = %s"
        r"(?:, critical normal approach speed %s m/s)?" % (NUMBER, NUMBER, NUMBER), log)]
