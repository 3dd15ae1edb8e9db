"""Check a developed plane-channel flow against Poiseuille's profile.

Reads U (an ASCII volVectorField; ``--field``, e.g. DPMFoam's U.air) of an
OpenFOAM case at one time, averages
its x-component over x (rows of cells at the same height), and compares it
with the analytic laminar profile

    u(y) = 6 U_mean (y/H) (1 - y/H)

at the cell centres, y measured from the bottom wall, H the channel height
(both from the mesh). Prints

- the centreline ratio u_c/U_mean (1.5 for Poiseuille), u_c from a parabola
  fitted through the four cell rows nearest the centre (exact for a
  parabolic profile; the largest cell value, which sits half a cell off the
  centre, is printed too);
- the largest deviation of the profile from the analytic one, relative to
  the analytic centreline velocity 1.5 U_mean, and the largest local one
  (relative to the analytic value at that cell, largest next to the walls);
- the flow-rate check: the bulk velocity (1/H) sum u dy of the rows
  against U_mean;
- when the case has an earlier time with U (other than 0), the largest
  change of the profile since then, as a sign of how developed it is.

The command exits non-zero with a message when the centreline ratio is more than 1%
from 1.5 (``--tolerance``). U_mean comes from ``Ubar`` of the
meanVelocityForce in system/fvOptions (a ``$name`` there is looked up in
the files it ``#include``s), or from ``--Umean``.

Cell centres are read from <time>/C when present (``postProcess -func
writeCellCentres``); otherwise they, and the cells' heights, are computed
from constant/polyMesh (points, faces, owner, neighbour; ASCII), exact for
the box cells of blockMesh.

scripts/checkPoiseuille.py is its command. From Python:

    from cohesivehs import poiseuille
    r = poiseuille.check_poiseuille("tutorials/channelAgglomeration/flow")
    r["centreline_ratio"], r["max_deviation"], r["bulk_ratio"], r["passed"]
"""

import os
import re

import numpy as np

from . import readers


class PoiseuilleError(RuntimeError):
    """A case, time or file this script cannot read."""


def _text(path):
    """The body of ``path`` (or of ``path.gz``) after its FoamFile header,
    comments removed."""
    try:
        return readers.split_header(path)[1]
    except readers.FoamFileError as err:
        raise PoiseuilleError(str(err))


def _numbers(text, path):
    try:
        return np.array(text.replace("(", " ").replace(")", " ").split(), dtype=float)
    except ValueError:
        raise PoiseuilleError("%s: not a list of numbers" % path)


def _list_body(s, path):
    """(count, text inside the outer parentheses) of 'N ( ... )' at the start of s."""
    m = re.match(r"\s*(\d+)\s*\(", s)
    if not m:
        raise PoiseuilleError("%s: expected a list 'N ( ... )'" % path)
    depth, i = 1, m.end()
    while depth and i < len(s):
        c = s[i]
        depth += (c == "(") - (c == ")")
        i += 1
    if depth:
        raise PoiseuilleError("%s: unterminated list" % path)
    return int(m.group(1)), s[m.end():i - 1]


def read_vol_vector(path):
    """The internalField of an ASCII volVectorField file as an (n, 3) array.

    A ``uniform`` internalField gives a single row (shape (1, 3)).
    """
    text = _text(path)
    m = re.search(r"\binternalField\s+(uniform|nonuniform)\s*", text)
    if not m:
        raise PoiseuilleError("%s has no internalField" % path)
    rest = text[m.end():]
    if m.group(1) == "uniform":
        ref = re.match(r"\$(\w+)", rest)
        if ref:
            case = os.path.dirname(os.path.dirname(os.path.abspath(path)))
            rest = _resolve(case, path, ref.group(1)) or ""
        v = re.match(r"\(([^)]*)\)", rest)
        if not v:
            raise PoiseuilleError("%s: cannot read the uniform value" % path)
        return _numbers(v.group(1), path).reshape(1, 3)
    rest = re.sub(r"^List<vector>\s*", "", rest)
    count, body = _list_body(rest, path)
    values = _numbers(body, path)
    if values.size != 3 * count:
        raise PoiseuilleError("%s: %d numbers for %d vectors" % (path, values.size, count))
    return values.reshape(count, 3)


def _label_list(path):
    count, body = _list_body(_text(path), path)
    values = np.array(body.split(), dtype=np.int64)
    if values.size != count:
        raise PoiseuilleError("%s: %d labels, header says %d" % (path, values.size, count))
    return values


def cell_geometry(case):
    """Cell centres (n, 3) and the cells' extents ymin, ymax, xmin, xmax.

    From constant/polyMesh: each cell's centre is the mean of the centres of
    its faces (exact for boxes), its extent that of its faces' points.
    Also returns the y-range of all points (the walls of a channel).
    """
    mesh = os.path.join(case, "constant", "polyMesh")
    if not os.path.isdir(mesh):
        raise PoiseuilleError("%s has no constant/polyMesh (run blockMesh)" % case)
    count, body = _list_body(_text(os.path.join(mesh, "points")), mesh + "/points")
    points = _numbers(body, mesh + "/points").reshape(count, 3)
    count, body = _list_body(_text(os.path.join(mesh, "faces")), mesh + "/faces")
    faces = [np.array(f.split(), dtype=np.int64)
             for f in re.findall(r"\d+\s*\(([^)]*)\)", body)]
    if len(faces) != count:
        raise PoiseuilleError("%s/faces: %d faces read, header says %d" % (mesh, len(faces), count))
    owner = _label_list(os.path.join(mesh, "owner"))
    neighbour = _label_list(os.path.join(mesh, "neighbour"))
    ncells = int(owner.max()) + 1
    fc = np.array([points[f].mean(axis=0) for f in faces])
    fmin = np.array([points[f].min(axis=0) for f in faces])
    fmax = np.array([points[f].max(axis=0) for f in faces])
    cells = np.concatenate([owner, neighbour])
    fidx = np.concatenate([np.arange(len(owner)), np.arange(len(neighbour))])
    nface = np.bincount(cells, minlength=ncells)
    centres = np.zeros((ncells, 3))
    for k in range(3):
        centres[:, k] = np.bincount(cells, weights=fc[fidx, k], minlength=ncells) / nface
    lo = np.full((ncells, 3), np.inf)
    hi = np.full((ncells, 3), -np.inf)
    np.minimum.at(lo, cells, fmin[fidx])
    np.maximum.at(hi, cells, fmax[fidx])
    return {
        "centres": centres,
        "lo": lo,
        "hi": hi,
        "ywall": (points[:, 1].min(), points[:, 1].max()),
    }


def _resolve(case, path, name, seen=()):
    """The raw value of top-level entry ``name`` in ``path`` or its #includes."""
    case = os.path.abspath(case)
    text = _text(path)
    for inc in re.findall(r'#include(?:Etc)?\s+"([^"]+)"', text):
        inc = (inc.replace("<system>", os.path.join(case, "system"))
                  .replace("<constant>", os.path.join(case, "constant"))
                  .replace("<case>", case)
                  .replace("$FOAM_CASE", case))
        if not os.path.isabs(inc):
            inc = os.path.join(os.path.dirname(path), inc)
        if inc in seen:
            continue
        try:
            value = _resolve(case, inc, name, seen + (inc,))
        except PoiseuilleError:
            value = None
        if value is not None:
            return value
    m = re.search(r"(?:^|[;{}\s])%s\s+([^;]+);" % re.escape(name), text)
    return m.group(1).strip() if m else None


def read_ubar(case):
    """U_mean: the x-component of Ubar of system/fvOptions (or constant/fvOptions)."""
    for sub in ("system", "constant"):
        path = os.path.join(case, sub, "fvOptions")
        if os.path.isfile(path):
            break
    else:
        raise PoiseuilleError("%s has no system/fvOptions: give --Umean" % case)
    value = _resolve(case, path, "Ubar")
    if value is not None and value.startswith("$"):
        value = _resolve(case, path, value[1:])
    if value is None:
        raise PoiseuilleError("no Ubar found in %s: give --Umean" % path)
    try:
        return float(_numbers(value, path)[0])
    except (IndexError, PoiseuilleError):
        raise PoiseuilleError("%s: cannot read Ubar '%s': give --Umean" % (path, value))


def time_dirs(case, field="U"):
    """Names of the time directories of ``case`` holding ``field``, sorted by time."""
    if not os.path.isdir(case):
        raise PoiseuilleError("no such case directory: %s" % case)
    out = []
    for name in os.listdir(case):
        try:
            t = float(name)
        except ValueError:
            continue
        if any(os.path.isfile(os.path.join(case, name, field + e)) for e in ("", ".gz")):
            out.append((t, name))
    return [n for t, n in sorted(out)]


def _pick_time(case, time, field):
    names = time_dirs(case, field)
    if not names:
        raise PoiseuilleError("%s has no time directory with %s (run the flow first)"
                              % (case, field))
    if time is None:
        return names[-1]
    for n in names:
        if abs(float(n) - float(time)) <= 1e-9 * max(1.0, abs(float(time))):
            return n
    raise PoiseuilleError("%s has no time %s with %s (times: %s)"
                          % (case, time, field, " ".join(names)))


def _profile(case, name, geom, field):
    """x-averaged rows (y, u, dy) of ``field`` at time ``name``."""
    U = read_vol_vector(os.path.join(case, name, field))
    ncells = len(geom["centres"])
    if len(U) == 1:
        U = np.tile(U, (ncells, 1))
    if len(U) != ncells:
        raise PoiseuilleError("%s/%s/%s has %d values for %d cells"
                              % (case, name, field, len(U), ncells))
    cpath = os.path.join(case, name, "C")
    centres = geom["centres"]
    if os.path.isfile(cpath) or os.path.isfile(cpath + ".gz"):
        centres = read_vol_vector(cpath)
        if len(centres) != ncells:
            raise PoiseuilleError("%s has %d centres for %d cells" % (cpath, len(centres), ncells))
    y0, y1 = geom["ywall"]
    H = y1 - y0
    key = np.round((centres[:, 1] - y0) / H * 1e8).astype(np.int64)
    rows, inverse = np.unique(key, return_inverse=True)
    dx = geom["hi"][:, 0] - geom["lo"][:, 0]
    w = np.bincount(inverse, weights=dx)
    u = np.bincount(inverse, weights=U[:, 0] * dx) / w
    y = np.bincount(inverse, weights=centres[:, 1] * dx) / w - y0
    dy = np.bincount(inverse, weights=(geom["hi"][:, 1] - geom["lo"][:, 1]) * dx) / w
    return y, u, dy, H


def check_poiseuille(case, time=None, Umean=None, tolerance=0.01, field="U"):
    """Compare ``field`` of ``case`` at ``time`` (default: the latest) with Poiseuille.

    Returns a dict: ``time`` (name), ``H``, ``Umean``, ``y`` (row heights
    from the bottom wall), ``u`` (x-averaged Ux of the rows), ``u_analytic``,
    ``centreline_ratio`` (u_c/U_mean, parabola through the 4 central rows),
    ``max_cell_ratio`` (largest row value/U_mean), ``max_deviation``
    (max |u - u_a| / (1.5 U_mean)), ``max_local_deviation`` (max |u - u_a|/u_a),
    ``bulk`` ((1/H) sum u dy), ``bulk_ratio`` (bulk/U_mean), ``previous``
    and ``change`` (an earlier time with U, other than 0, and the largest
    change of the profile since, relative to 1.5 U_mean; None without one),
    ``tolerance`` and ``passed`` (|centreline_ratio/1.5 - 1| <= tolerance).
    """
    name = _pick_time(case, time, field)
    if Umean is None:
        Umean = read_ubar(case)
    Umean = float(Umean)
    if not Umean > 0:
        raise PoiseuilleError("U_mean must be positive, got %g" % Umean)
    geom = cell_geometry(case)
    y, u, dy, H = _profile(case, name, geom, field)
    if len(y) < 4:
        raise PoiseuilleError("only %d rows of cells across the channel" % len(y))
    eta = y / H
    ua = 6.0 * Umean * eta * (1.0 - eta)
    central = np.argsort(np.abs(eta - 0.5))[:4]
    c = np.polyfit(eta[central] - 0.5, u[central], 2)
    uc = np.polyval(c, 0.0)
    ratio = uc / Umean
    bulk = float(np.sum(u * dy) / H)
    previous, change = None, None
    earlier = [n for n in time_dirs(case, field) if 0 < float(n) < float(name)]
    if earlier:
        previous = earlier[-1]
        yp, up, _, _ = _profile(case, previous, geom, field)
        if len(up) == len(u):
            change = float(np.max(np.abs(u - up)) / (1.5 * Umean))
    return {
        "case": case,
        "time": name,
        "H": H,
        "Umean": Umean,
        "y": y,
        "u": u,
        "u_analytic": ua,
        "centreline_ratio": float(ratio),
        "max_cell_ratio": float(u.max() / Umean),
        "max_deviation": float(np.max(np.abs(u - ua)) / (1.5 * Umean)),
        "max_local_deviation": float(np.max(np.abs(u - ua) / ua)),
        "bulk": bulk,
        "bulk_ratio": bulk / Umean,
        "previous": previous,
        "change": change,
        "tolerance": tolerance,
        "passed": bool(abs(ratio / 1.5 - 1.0) <= tolerance),
    }


def report(r):
    """The lines printed for a check_poiseuille result."""
    lines = [
        "Poiseuille check of %s at t = %s (H = %g m, U_mean = %g m/s, %d rows)"
        % (r["case"], r["time"], r["H"], r["Umean"], len(r["y"])),
        "  centreline   u_c/U_mean = %.6f (analytic 1.5, off by %+.3f%%; largest cell %.6f)"
        % (r["centreline_ratio"], 100 * (r["centreline_ratio"] / 1.5 - 1), r["max_cell_ratio"]),
        "  profile      max |u - u_a|/(1.5 U_mean) = %.3e, max local |u - u_a|/u_a = %.3e"
        % (r["max_deviation"], r["max_local_deviation"]),
        "  flow rate    (1/H) sum u dy = %.9g m/s, /U_mean = %.9f"
        % (r["bulk"], r["bulk_ratio"]),
    ]
    if r["change"] is not None:
        lines.append("  developed    max change since t = %s: %.3e of 1.5 U_mean"
                     % (r["previous"], r["change"]))
    return lines
