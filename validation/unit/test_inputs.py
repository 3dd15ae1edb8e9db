"""Every bad input stops the calculator with a FatalIOError that names the
keyword, the value and the allowed range; nothing is clamped."""
import copy
import os
import subprocess

import numpy as np
import pytest

from cohesivehs import calculator as cc
from cohesivehs import materials

GOOD_PAIR = cc.pair_at_contact(10e-6, 10e-6, (1, 0, 0), (0.1, 0, 0), (0, 0, 0))


def error_of(coeffs=None, pairs=None):
    with pytest.raises(cc.CalculatorError) as info:
        cc.run(coeffs or materials.PAPER_COEFFS, pairs or [GOOD_PAIR])
    assert info.value.returncode == 1
    assert "FOAM FATAL" in info.value.stderr
    return " ".join(info.value.stderr.split())


def changed(path, value):
    c = copy.deepcopy(materials.PAPER_COEFFS)
    d = c
    for key in path[:-1]:
        d = d[key]
    if value is None:
        del d[path[-1]]
    else:
        d[path[-1]] = value
    return c


H = "hamakerContactCoeffs"
BAD_SCALARS = [
    (("e",), 1.5, "[0, 1]"),
    (("e",), -0.1, "[0, 1]"),
    (("f",), -0.01, "[0, inf)"),
    ((H, "A"), -1e-19, "0 or [1e-25, 1e-16]"),
    ((H, "E"), 0.0, "[1000, 1e+13]"),
    ((H, "E"), -7e10, "[1000, 1e+13]"),
    ((H, "nu"), 0.5, "(-1, 0.5)"),
    ((H, "nu"), -1.0, "(-1, 0.5)"),
    ((H, "Dc"), 0.0, "[1e-11, 1e-08]"),
    ((H, "Ct"), -1.43, "[0.01, 100]"),
    (("constantImpulseCoeffs", "Jnc"), -1e-14, "[0, 1]"),
    (("hertzDMTCoeffs", "A"), -1e-19, "0 or [1e-25, 1e-16]"),
    (("hertzDMTCoeffs", "E"), 0.0, "[1000, 1e+13]"),
    (("hertzDMTCoeffs", "E"), -7e10, "[1000, 1e+13]"),
    (("hertzDMTCoeffs", "nu"), 0.5, "(-1, 0.5)"),
    (("hertzDMTCoeffs", "nu"), -1.0, "(-1, 0.5)"),
    (("hertzDMTCoeffs", "Dc"), 0.0, "[1e-11, 1e-08]"),
    (("hertzDMTCoeffs", "Dc"), -2e-10, "[1e-11, 1e-08]"),
    # beyond the magnitudes of any material: a slip of units
    ((H, "A"), 1e-30, "0 or [1e-25, 1e-16]"),
    ((H, "A"), 1e-10, "0 or [1e-25, 1e-16]"),
    ((H, "E"), 7e19, "[1000, 1e+13]"),
    ((H, "E"), 70.0, "[1000, 1e+13]"),
    (("hertzDMTCoeffs", "Dc"), 2e-7, "[1e-11, 1e-08]"),
    ((H, "Ct"), 143.0, "[0.01, 100]"),
    (("constantImpulseCoeffs", "Jnc"), 1.5, "[0, 1]"),
]

# The law of each coefficients sub-dictionary
LAW = {"constantImpulseCoeffs": "constantImpulse", "hertzDMTCoeffs": "hertzDMT"}


@pytest.mark.parametrize("path,value,allowed", BAD_SCALARS,
                         ids=[f"{p[-1]}={v}" for p, v, _ in BAD_SCALARS])
def test_bad_scalar_names_keyword_value_and_range(path, value, allowed):
    c = changed(path, value)
    c["cohesion"] = LAW.get(path[0], c["cohesion"])
    msg = error_of(c)
    key = path[-1]
    assert f"keyword '{key}'" in msg
    assert f"{key} = {value:g}" in msg
    assert f"allowed range {allowed}" in msg


BAD_WORDS = [
    ("tangentialCriterion", "Eq21", "(paper none)"),
    ("agglomerateInertia", "matrix", "(paper tensor)"),
    ("agglomeration", "maybe", "on/off"),
    ("cohesion", "liquidBridge", "constantImpulse hamakerContact hertzDMT hertzJKR none"),
]


@pytest.mark.parametrize("key,word,allowed", BAD_WORDS, ids=[k for k, _, _ in BAD_WORDS])
def test_unknown_word_names_keyword_value_and_choices(key, word, allowed):
    msg = error_of(changed((key,), word))
    assert f"keyword '{key}'" in msg
    assert f"{key} = {word}" in msg
    assert allowed in msg.replace("3(", "(").replace("2(", "(")


@pytest.mark.parametrize("key", ["e", "f", "tangentialCriterion", "agglomerateInertia",
                                 "agglomeration", "cohesion"])
def test_required_keywords_have_no_default(key):
    msg = error_of(changed((key,), None))
    assert f"'{key}'" in msg and "not found" in msg


@pytest.mark.parametrize("law", [H, "hertzDMTCoeffs"])
@pytest.mark.parametrize("key", ["A", "E", "nu"])
def test_required_law_coefficients_have_no_default(law, key):
    c = changed((law, key), None)
    c["cohesion"] = LAW.get(law, c["cohesion"])
    msg = error_of(c)
    assert f"'{key}'" in msg and "not found" in msg


@pytest.mark.parametrize("law", [H, "constantImpulseCoeffs", "hertzDMTCoeffs"])
def test_missing_law_coefficients_dictionary(law):
    c = changed((law,), None)
    c["cohesion"] = LAW.get(law, c["cohesion"])
    assert law in error_of(c)


def test_hertz_dmt_needs_some_restitution():
    """No finite damping restitutes nothing: e = 0 is outside (0, 1]."""
    c = changed(("e",), 0.0)
    c["cohesion"] = "hertzDMT"
    msg = error_of(c)
    assert "keyword 'e'" in msg and "e = 0" in msg and "allowed range (0, 1]" in msg
    c["e"] = 1e-3
    (r,) = cc.run(c, [GOOD_PAIR])
    assert r["outcome"] == "agglomerate"


def test_unused_law_needs_no_coefficients():
    c = changed((H,), None)
    c["cohesion"] = "none"
    (r,) = cc.run(c, [GOOD_PAIR])
    assert r["Jnc"] == 0


def test_pair_not_at_contact():
    p = dict(GOOD_PAIR, x2=GOOD_PAIR["x2"] * (1 + 2e-6))
    msg = error_of(pairs=[GOOD_PAIR, p])
    assert "pairs[1]" in msg and "not in contact" in msg and "1e-6" in msg
    # Within the tolerance it is accepted
    cc.run(materials.PAPER_COEFFS, [dict(GOOD_PAIR, x2=GOOD_PAIR["x2"] * (1 + 5e-7))])


def test_pair_not_approaching():
    p = dict(GOOD_PAIR, U1=np.array([-0.1, 0, 0]))
    msg = error_of(pairs=[p])
    assert "pairs[0]" in msg and "not approaching" in msg
    msg = error_of(pairs=[dict(GOOD_PAIR, U1=np.array([0.0, 0.3, 0]))])
    assert "not approaching" in msg


@pytest.mark.parametrize("key", ["d1", "d2", "rho1", "rho2"])
def test_pair_sizes_and_densities_positive(key):
    p = dict(GOOD_PAIR)
    p[key] = -1.0 if key.startswith("rho") else 0.0
    msg = error_of(pairs=[p])
    assert f"keyword '{key}'" in msg and "pairs/0" in msg
    assert "outside the allowed range (0, inf)" in msg


def test_pair_missing_entry():
    p = dict(GOOD_PAIR)
    del p["omega2"]
    msg = error_of(pairs=[p])
    assert "'omega2'" in msg and "pairs/0" in msg


def test_missing_file_and_help():
    exe = cc.executable()
    proc = subprocess.run([exe, "/nonexistent/pairs.dict"], capture_output=True, text=True)
    assert proc.returncode != 0 and "Cannot read" in proc.stderr
    proc = subprocess.run([exe, "-help"], capture_output=True, text=True)
    assert proc.returncode == 0
    for word in ("dictFile", "cohesiveHardSphereCoeffs", "pairs", "outcome", "repeats"):
        assert word in proc.stdout


def test_output_is_one_json_line_per_pair_with_17_digits():
    pairs = [GOOD_PAIR, cc.pair_at_contact(10e-6, 10e-6, (1, 0, 0), (0.01, 0, 0), (0, 0, 0))]
    text = cc.dictionary_text(materials.PAPER_COEFFS, pairs)
    import tempfile
    with tempfile.TemporaryDirectory() as tmp:
        path = os.path.join(tmp, "p.dict")
        open(path, "w").write(text)
        lines = subprocess.run([cc.executable(), path], capture_output=True, text=True,
                               check=True).stdout.splitlines()
    # The law's log (its selection) on lines of their own, not JSON
    out = [line for line in lines if line.startswith("{")]
    assert all(line.startswith("Selecting ") for line in lines if line not in out)
    assert len(out) == 2
    assert '"outcome": "bounce"' in out[0] and '"U1": [' in out[0]
    assert '"outcome": "agglomerate"' in out[1] and '"omega": [' in out[1]
    # Every number as C's %.17g prints it: 17 significant digits, enough to
    # round-trip a double (trailing zeros dropped)
    import re
    numbers = re.findall(r"-?\d[\d.e+-]*", out[0] + out[1])
    assert len(numbers) > 20
    for token in numbers:
        assert token == "%.17g" % float(token)
