"""Writing and editing OpenFOAM dictionary text: the FoamFile banner, values
and (nested) dictionaries in OpenFOAM syntax, the two number formats, and
the editor of a file's ``key value;`` entries.

    from cohesivehs import foamfile
    text = foamfile.header("dictionary", "system", "caseParameters") + body + foamfile.FOOTER
"""
import re

import numpy as np

_BANNER = r"""/*--------------------------------*- C++ -*----------------------------------*\
| =========                 |                                                 |
| \\      /  F ield         | OpenFOAM: The Open Source CFD Toolbox           |
|  \\    /   O peration     | Version:  v1912                                 |
|   \\  /    A nd           | Website:  www.openfoam.com                      |
|    \\/     M anipulation  |                                                 |
\*---------------------------------------------------------------------------*/
FoamFile
{
    version     2.0;
    format      ascii;
    class       %s;
    location    "%s";
    object      %s;
}
// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //
"""
FOOTER = "\n// ************************************************************************* //\n"


def header(cls, location, name):
    """The FoamFile banner of a file of class ``cls`` called ``name`` in
    ``location`` (relative to the case), ending with its rule line."""
    return _BANNER % (cls, location, name)


def exact(x):
    """A float in full (round-trip) precision."""
    return repr(float(x))


def vector(v):
    """A 3-vector "(x y z)" in full precision."""
    return "(%s %s %s)" % tuple(exact(x) for x in v)


def number(x):
    """A number as OpenFOAM reads it, to 12 significant digits (7e+10, 0.01)."""
    if isinstance(x, (int, np.integer)):
        return str(int(x))
    s = format(float(x), ".12g")
    if "e" not in s and abs(x) >= 1e5:
        mantissa, exponent = format(float(x), ".11e").split("e")
        s = mantissa.rstrip("0").rstrip(".") + "e" + exponent
    return s


def foam_value(v):
    """One value in OpenFOAM dictionary syntax."""
    if isinstance(v, str):
        return v
    if isinstance(v, (list, tuple, np.ndarray)):
        return "(" + " ".join(foam_value(x) for x in v) + ")"
    return exact(v)


def foam_dict(d, indent=""):
    """The entries of a (nested) mapping in OpenFOAM dictionary syntax."""
    lines = []
    for key, value in d.items():
        if isinstance(value, dict):
            lines.append(f"{indent}{key}\n{indent}{{")
            lines.append(foam_dict(value, indent + "    "))
            lines.append(f"{indent}}}")
        else:
            lines.append(f"{indent}{key} {foam_value(value)};")
    return "\n".join(lines)


def foam_list(name, entries):
    """A list of dictionaries called name, in OpenFOAM dictionary syntax."""
    body = [name, "("]
    for entry in entries:
        body += ["    {", foam_dict(entry, "        "), "    }"]
    body.append(");")
    return "\n".join(body)


def replace_one(pattern, repl, text, what):
    """re.sub of ``pattern`` in ``text`` that must match exactly once
    (RuntimeError naming ``what`` otherwise)."""
    text, count = re.subn(pattern, repl, text)
    if count != 1:
        raise RuntimeError("expected one %s, found %d" % (what, count))
    return text


def replace_entries(text, values, indented=False, where="text"):
    """``text`` with its ``key value;`` entries set to ``values`` (a mapping
    of strings), each of which must occur exactly once (RuntimeError
    otherwise, naming ``where``): the top-level lines, or with ``indented``
    lines at any indentation."""
    for key, value in values.items():
        text, count = re.subn(
            r"(?m)^(%s%s\s+)[^;\n]*;" % (r"\s*" if indented else "", re.escape(key)),
            lambda m: m.group(1) + value + ";",
            text,
        )
        if count != 1:
            raise RuntimeError("%s: expected one '%s' entry, found %d" % (where, key, count))
    return text


def set_entries(path, values, indented=False):
    """Rewrite the ``key value;`` entries of a dictionary file (replace_entries)."""
    with open(path) as fh:
        text = fh.read()
    text = replace_entries(text, values, indented, path)
    with open(path, "w") as fh:
        fh.write(text)
