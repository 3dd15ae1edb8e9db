"""Readers of an OpenFOAM v1912 case's output, numpy only: the Lagrangian
(cloud) fields, the cloud in a window (Fig. 6), and the counters the
cloud functions write to postProcessing (restarts joined).

OpenFOAM v1912 writes a cloud's geometry as barycentric ``coordinates``
("(a b c d) celli tetFacei tetPti", relative to a tetrahedron of the mesh),
which cannot be turned into Cartesian positions without the mesh's tet
decomposition. With the InfoSwitch ``writeLagrangianPositions 1`` (on by
default in Debian's etc/controlDict, and set explicitly in this project's
cases) it also writes the pre-v1706 ``positions`` file, "(x y z) celli" in
global Cartesian coordinates: that is what this module reads.

Only ASCII files are read (``writeFormat ascii;``), plain or gzipped
(``writeCompression on;``); a decomposed case must be reconstructed first.

    from cohesivehs import readers
    for t in readers.cloud_times("tutorials/twoParticleCollision/classic"):
        c = readers.read_cloud("tutorials/twoParticleCollision/classic", t)
        print(t, c["n"], c["positions"], c["U"], c["origId"])

- read_cloud, cloud_times, read_foam_list, read_positions, angular_velocity:
  the cloud's fields at a time;
- snapshot: the particles in a window of the x-y plane, primaries and
  agglomerates told apart (plotParticles.py draws it);
- read_collisions: cohesiveHardSphere's counters,
  postProcessing/<cloud>/cohesiveHardSphere/<startTime>/collisions.dat
  (columns Time, collisions, bounces, agglomerations, repeats,
  wallCollisions, parcels; a '#' header names them), over restarts;
- read_contacts: the contactCounter's counts (pairCollision's contacts);
- read_agglomerate_shares: agglomerateSizes' shares of the primaries by
  cluster size at every write;
- read_scene: the scene report's blocks scene and measured.
"""

import gzip
import math
import os
import re

import numpy as np

# The fields read_cloud reads: file name -> (key in the result, components,
# dtype). origProc is written as "origProcId".
FIELDS = {
    "U": ("U", 3, float),
    "d": ("d", 1, float),
    "rho": ("rho", 1, float),
    "nParticle": ("nParticle", 1, float),
    "origId": ("origId", 1, int),
    "origProcId": ("origProc", 1, int),
    "angularMomentum": ("angularMomentum", 3, float),
    "typeId": ("typeId", 1, int),
}

_COMMENTS = re.compile(r"//[^\n]*|/\*.*?\*/", re.S)
_HEADER = re.compile(r"\bFoamFile\s*\{(.*?)\}", re.S)
_ENTRY = re.compile(r"(\w+)\s+([^;]*);")


class FoamFileError(ValueError):
    """A file that is missing, binary, or not an OpenFOAM list this module reads."""


def _open_text(path):
    """Return the text of ``path``, or of ``path.gz`` when only that exists."""
    if os.path.isfile(path):
        with open(path, "rb") as fh:
            raw = fh.read()
    elif os.path.isfile(path + ".gz"):
        with gzip.open(path + ".gz", "rb") as fh:
            raw = fh.read()
    else:
        raise FoamFileError("no such file: %s" % path)
    try:
        return raw.decode("ascii")
    except UnicodeDecodeError:
        raise FoamFileError(
            "%s is not ASCII (binary format?): set writeFormat ascii in "
            "system/controlDict" % path
        )


def split_header(path):
    """Return (FoamFile header as a dict of strings, body text) of ``path``.

    Comments are removed first; a file without a FoamFile block has an empty
    header. A binary-format header raises FoamFileError.
    """
    text = _COMMENTS.sub(" ", _open_text(path))
    header = {}
    m = _HEADER.search(text)
    if m:
        for key, value in _ENTRY.findall(m.group(1)):
            header[key] = value.strip().strip('"')
        text = text[m.end():]
    if header.get("format", "ascii") != "ascii":
        raise FoamFileError(
            "%s is in %s format: only ascii is read (writeFormat ascii in "
            "system/controlDict)" % (path, header.get("format"))
        )
    return header, text


def _parse_list(body, width, path):
    """Parse an OpenFOAM list body into an (n, width) float array.

    Accepts "N(...)", "N{value}" (uniform list), "(...)" without a count and
    "0()"; each item is ``width`` numbers, themselves optionally parenthesised
    ("(x y z)", "(x y z) celli"). Raises FoamFileError on anything else.
    """
    s = body.strip()
    m = re.match(r"(\d+)\s*", s)
    count = None
    if m:
        count = int(m.group(1))
        s = s[m.end():]
    if s.startswith("{"):
        if count is None:
            raise FoamFileError("%s: uniform list '{...}' without a count" % path)
        end = s.find("}")
        if end < 0:
            raise FoamFileError("%s: unterminated uniform list" % path)
        item = _numbers(s[1:end], path)
        if item.size != width:
            raise FoamFileError(
                "%s: uniform value has %d numbers, expected %d"
                % (path, item.size, width)
            )
        return np.tile(item, (count, 1))
    if not s.startswith("("):
        raise FoamFileError("%s: expected '(' or '{' to open the list" % path)
    end = s.rfind(")")
    if end < 0:
        raise FoamFileError("%s: unterminated list" % path)
    values = _numbers(s[1:end], path)
    if values.size % width:
        raise FoamFileError(
            "%s: %d numbers do not make items of %d" % (path, values.size, width)
        )
    values = values.reshape(-1, width)
    if count is not None and len(values) != count:
        raise FoamFileError(
            "%s: header count %d but %d items" % (path, count, len(values))
        )
    return values


def _numbers(text, path):
    """All numbers of ``text`` (parentheses ignored) as a float array."""
    words = text.replace("(", " ").replace(")", " ").split()
    try:
        return np.array(words, dtype=float)
    except ValueError:
        raise FoamFileError("%s: not a list of numbers" % path)


def read_foam_list(path, width=None):
    """Read an ASCII OpenFOAM field list file (IOField) into a numpy array.

    ``width`` is the number of components per item; by default it comes from
    the header's class (labelField, scalarField: 1; vectorField: 3;
    symmTensorField: 6; tensorField: 9). Returns shape (n,) for width 1,
    (n, width) otherwise; labelField gives int64. Handles the FoamFile
    header, comments, "N(...)", uniform "N{v}" and empty "0()".
    """
    header, body = split_header(path)
    cls = header.get("class", "")
    widths = {
        "labelField": 1,
        "scalarField": 1,
        "vectorField": 3,
        "sphericalTensorField": 1,
        "symmTensorField": 6,
        "tensorField": 9,
    }
    if width is None:
        if cls not in widths:
            raise FoamFileError(
                "%s: class '%s' is not a plain field: give width" % (path, cls)
            )
        width = widths[cls]
    values = _parse_list(body, width, path)
    if cls == "labelField":
        values = np.rint(values).astype(np.int64)
    return values[:, 0] if width == 1 else values


def read_positions(path):
    """Read a cloud ``positions`` file ("(x y z) celli" per parcel).

    Returns (positions, cells): a float (n, 3) array of global Cartesian
    positions and an int64 (n,) array of cell labels (-1 where a hand-written
    initial file leaves the cell for OpenFOAM to find).
    """
    header, body = split_header(path)
    values = _parse_list(body, 4, path)
    return values[:, :3].copy(), np.rint(values[:, 3]).astype(np.int64)


def time_value(name):
    """The time of a time directory name as a float (ValueError if not a time)."""
    value = float(name)
    if not math.isfinite(value):
        raise ValueError("not a time: %r" % name)
    return value


def _is_time(name):
    """True when ``name`` reads as a finite number (a time directory)."""
    try:
        time_value(name)
    except ValueError:
        return False
    return True


def cloud_times(case, cloud="kinematicCloud"):
    """Time directory names of ``case`` holding data of ``cloud``, sorted by time.

    A time counts when <time>/lagrangian/<cloud>/ has a ``positions`` or a
    ``coordinates`` file (plain or .gz). Times at which the cloud was empty
    (OpenFOAM then writes no cloud files) are not listed. Returns [] for a
    case without cloud output; raises FoamFileError if ``case`` is not a
    directory.
    """
    if not os.path.isdir(case):
        raise FoamFileError("no such case directory: %s" % case)
    names = []
    for name in os.listdir(case):
        if not _is_time(name):
            continue
        d = os.path.join(case, name, "lagrangian", cloud)
        if any(
            os.path.isfile(os.path.join(d, f + ext))
            for f in ("positions", "coordinates")
            for ext in ("", ".gz")
        ):
            names.append(name)
    return sorted(names, key=time_value)


def _empty(cloud, time):
    """The result of read_cloud for a time without parcels."""
    out = {
        "time": time_value(time),
        "timeName": time,
        "cloud": cloud,
        "n": 0,
        "positions": np.zeros((0, 3)),
        "cell": np.zeros(0, dtype=np.int64),
    }
    for key, width, dtype in FIELDS.values():
        if key == "typeId":
            continue
        shape = (0, width) if width > 1 else (0,)
        out[key] = np.zeros(shape, dtype=np.int64 if dtype is int else float)
    return out


def read_cloud(case, time, cloud="kinematicCloud"):
    """Read the parcels of ``cloud`` at ``time`` of ``case`` in global coordinates.

    ``time`` is a time directory name (str) or a number matched against the
    case's time names. Returns a dict:

    - ``time`` (float), ``timeName``, ``cloud``, ``n`` (number of parcels);
    - ``positions``: (n, 3) global Cartesian positions [m], from the
      ``positions`` file; ``cell``: (n,) cell labels;
    - ``U`` (n, 3) [m/s], ``d`` (n,) [m], ``rho`` (n,) [kg/m3], ``nParticle``
      (n,), ``origId`` (n,), ``origProc`` (n,) (file origProcId),
      ``angularMomentum`` (n, 3) [kg m2/s] (CollidingParcel), and ``typeId``
      (n,) when the file exists. A field file that is absent is left out,
      except that a time with no cloud folder, or with zero parcels, gives
      n = 0 and empty arrays of the right shapes.

    Parcels are in file order; identify them by (origProc, origId). Raises
    FoamFileError when the cloud has only barycentric ``coordinates`` (set
    the InfoSwitch writeLagrangianPositions 1 in system/controlDict), for a
    binary file, or for a field whose length differs from the positions'.
    """
    if not isinstance(time, str):
        wanted = float(time)
        names = [n for n in os.listdir(case) if _is_time(n)] if os.path.isdir(case) else []
        match = [n for n in names if abs(time_value(n) - wanted) <= 1e-12 * max(1.0, abs(wanted))]
        if not match:
            raise FoamFileError("%s has no time directory %r" % (case, time))
        time = match[0]
    if not os.path.isdir(os.path.join(case, time)):
        raise FoamFileError("%s has no time directory %r" % (case, time))
    cdir = os.path.join(case, time, "lagrangian", cloud)
    ppath = os.path.join(cdir, "positions")
    if not (os.path.isfile(ppath) or os.path.isfile(ppath + ".gz")):
        cpath = os.path.join(cdir, "coordinates")
        if os.path.isfile(cpath) or os.path.isfile(cpath + ".gz"):
            raise FoamFileError(
                "%s has barycentric 'coordinates' but no 'positions': add\n"
                "    InfoSwitches { writeLagrangianPositions 1; }\n"
                "to system/controlDict and rerun" % cdir
            )
        return _empty(cloud, time)
    positions, cells = read_positions(ppath)
    out = _empty(cloud, time)
    if len(positions) == 0:
        return out
    out.update(n=len(positions), positions=positions, cell=cells)
    for fname, (key, width, dtype) in FIELDS.items():
        fpath = os.path.join(cdir, fname)
        if not (os.path.isfile(fpath) or os.path.isfile(fpath + ".gz")):
            out.pop(key, None)
            continue
        values = read_foam_list(fpath, width)
        if dtype is int:
            values = np.rint(values).astype(np.int64)
        if len(values) != len(positions):
            raise FoamFileError(
                "%s has %d values for %d parcels" % (fpath, len(values), len(positions))
            )
        out[key] = values
    return out


def angular_velocity(c):
    """Spin omega [rad/s], (n, 3), of the parcels of a read_cloud result.

    omega = angularMomentum / I with the solid sphere's I = m d^2 / 10,
    m = rho pi d^3 / 6 (angularMomentum is per particle in OpenFOAM's
    CollidingParcel).
    """
    d = c["d"]
    m = c["rho"] * math.pi * d ** 3 / 6.0
    inertia = 0.1 * m * d ** 2
    return c["angularMomentum"] / inertia[:, None]


# ---- a window of the cloud (Fig. 6) --------------------------------------

DEFAULT_SIZE = (2e-3, 1e-3)


class ParticlesError(RuntimeError):
    """A case or time without Lagrangian data, or a bad window."""


def mesh_bounds(case):
    """(lo, hi) of constant/polyMesh/points, and whether the boundary has cyclics.

    Returns None for the bounds when the mesh cannot be read.
    """
    mesh = os.path.join(case, "constant", "polyMesh")
    bounds = None
    try:
        pts = read_foam_list(os.path.join(mesh, "points"), 3)
        bounds = (pts.min(axis=0), pts.max(axis=0))
    except (FoamFileError, OSError, ValueError):
        pass
    cyclic = False
    path = os.path.join(mesh, "boundary")
    if os.path.isfile(path):
        with open(path) as fh:
            cyclic = re.search(r"\btype\s+cyclic\s*;", fh.read()) is not None
    return bounds, cyclic


def snapshot(case, time=None, centre=None, size=DEFAULT_SIZE, cloud="kinematicCloud",
             d_primary=None, period=None):
    """The particles of ``case`` at ``time`` inside a window.

    ``time``: a time name or number (default: the latest with cloud data).
    ``centre`` (x, y) [m]: default the middle of the mesh. ``size`` (w, h) [m].
    ``d_primary``: default the smallest d of the cloud at that time.
    ``period``: the cyclic length along x for periodic images (default: the
    mesh's x-length when its boundary has cyclic patches, else none).
    Returns a dict: ``time`` (name), ``centre``, ``size``, ``bounds`` (mesh
    lo, hi or None), ``d_primary``, ``n_total``, ``n_agglomerates_total``
    (parcels with d > d_primary in the whole cloud), and for the particles
    in the window (circles touching it, images included): ``x`` (k, 2),
    ``d`` (k,), ``n`` (k,) primaries per particle, ``primary`` (k,) bool.
    Raises ParticlesError for a case or time without cloud data.
    """
    if not os.path.isdir(case):
        raise ParticlesError("no such case directory: %s" % case)
    try:
        times = cloud_times(case, cloud)
    except FoamFileError as err:
        raise ParticlesError(str(err))
    if not times:
        raise ParticlesError("%s has no Lagrangian data of cloud '%s' at any time "
                             "(<time>/lagrangian/%s/positions): run the case first"
                             % (case, cloud, cloud))
    if time is None:
        name = times[-1]
    else:
        try:
            time = float(time)
        except ValueError:
            raise ParticlesError("not a time: %r" % time)
        match = [t for t in times
                 if abs(time_value(t) - float(time)) <= 1e-9 * max(1.0, abs(float(time)))]
        if not match:
            raise ParticlesError("%s has no cloud data at t = %s; times with data: %s"
                                 % (case, time, " ".join(times)))
        name = match[0]
    try:
        c = read_cloud(case, name, cloud)
    except FoamFileError as err:
        raise ParticlesError(str(err))
    if c["n"] == 0 or "d" not in c:
        raise ParticlesError("%s: the cloud has no particles (or no 'd' file) at t = %s"
                             % (case, name))
    bounds, cyclic = mesh_bounds(case)
    if centre is None:
        if bounds is not None:
            centre = 0.5 * (bounds[0][:2] + bounds[1][:2])
        else:
            centre = 0.5 * (c["positions"][:, :2].min(axis=0) + c["positions"][:, :2].max(axis=0))
    centre = np.asarray(centre, dtype=float)
    size = np.asarray(size, dtype=float)
    if size.shape != (2,) or not np.all(size > 0):
        raise ParticlesError("the window size must be two positive lengths, got %s" % size)
    if period is None and cyclic and bounds is not None:
        period = float(bounds[1][0] - bounds[0][0])
    d = c["d"]
    dp = float(d.min()) if d_primary is None else float(d_primary)
    if not dp > 0:
        raise ParticlesError("the primary diameter must be positive, got %g" % dp)
    x = c["positions"][:, :2]
    shifts = [0.0] if not period else [-period, 0.0, period]
    xs, ds = [], []
    lo, hi = centre - size / 2, centre + size / 2
    for s in shifts:
        xi = x + np.array([s, 0.0])
        r = d / 2
        inside = np.all((xi + r[:, None] >= lo) & (xi - r[:, None] <= hi), axis=1)
        xs.append(xi[inside])
        ds.append(d[inside])
    xw = np.concatenate(xs) if xs else np.zeros((0, 2))
    dw = np.concatenate(ds) if ds else np.zeros(0)
    n = np.maximum(1, np.rint((dw / dp) ** 3)).astype(int)
    primary = dw <= dp * (1 + 1e-6)
    n[primary] = 1
    return {
        "case": case, "time": name, "centre": centre, "size": size, "bounds": bounds,
        "period": period, "d_primary": dp, "n_total": int(c["n"]),
        "n_agglomerates_total": int(np.sum(d > dp * (1 + 1e-6))),
        "x": xw, "d": dw, "n": n, "primary": primary,
    }


# ---- postProcessing -------------------------------------------------------

COLUMNS = ("Time", "collisions", "bounces", "agglomerations", "repeats",
           "wallCollisions", "parcels")
# agglomerateSizes' shares.dat
SHARES_COLUMNS = ("Time", "parcels", "agglomerates", "primaries", "share1", "share2",
                  "share3", "share4plus")


class CollisionsError(RuntimeError):
    """A case without counters, or counters that cannot be read."""


def _read_one(path, required=COLUMNS):
    """The columns of one collisions.dat (or of a file of the same layout
    with the columns ``required``) as a dict of arrays (possibly empty)."""
    names = None
    rows = []
    with open(path) as fh:
        for line in fh:
            s = line.strip()
            if not s:
                continue
            if s.startswith("#"):
                words = s.lstrip("#").split()
                if words and words[0] == "Time":
                    names = words
                continue
            try:
                rows.append([float(w) for w in s.split()])
            except ValueError:
                raise CollisionsError("%s: cannot read the line %r" % (path, s))
    names = names or list(required)
    missing = [c for c in required if c not in names]
    if missing:
        raise CollisionsError("%s: no column(s) %s in the header" % (path, ", ".join(missing)))
    if rows and any(len(r) != len(names) for r in rows):
        raise CollisionsError("%s: rows of %d values for %d columns"
                              % (path, len(rows[0]), len(names)))
    data = np.array(rows, dtype=float).reshape(-1, len(names))
    return {c: data[:, k] for k, c in enumerate(names)}


def output_folders(case, cloud, filename, writer="cohesiveHardSphere"):
    """(base, [(start time, name), ...]): the output folder
    postProcessing/<cloud>/<writer> of ``case`` (the model's by default)
    and its start-time folders that hold ``filename``, in time order (a
    restart writes one per start time)."""
    base = os.path.join(case, "postProcessing", cloud, writer)
    folders = []
    if os.path.isdir(base):
        for name in os.listdir(base):
            try:
                t = float(name)
            except ValueError:
                continue
            if os.path.isfile(os.path.join(base, name, filename)):
                folders.append((t, name))
    return base, sorted(folders)


def read_collisions(case, cloud="kinematicCloud"):
    """The counters of ``case`` in time order, over all start-time folders.

    Returns a dict of float arrays keyed by the column names (``Time``,
    ``collisions``, ``bounces``, ``agglomerations``, ``repeats``,
    ``wallCollisions``, ``parcels``, and any further columns that every
    folder's header names: ``wallCaptures``, ``<patch>Depositions``,
    ``<patch>DepositedMass``, ``<patch>WallCollisions``), plus ``time``
    (= ``Time``) and ``fraction`` (agglomerations/collisions, NaN where
    there are none yet) and ``folders`` (the start-time folders read).
    Raises CollisionsError when the case has no collisions.dat.
    """
    if not os.path.isdir(case):
        raise CollisionsError("no such case directory: %s" % case)
    base, folders = output_folders(case, cloud, "collisions.dat")
    if not folders:
        raise CollisionsError(
            "%s has no postProcessing/%s/cohesiveHardSphere/<startTime>/collisions.dat: "
            "run the case first (with collisionModel cohesiveHardSphere)" % (case, cloud))
    parts = []
    for t, name in folders:
        part = _read_one(os.path.join(base, name, "collisions.dat"))
        # A restart at t replaces whatever the earlier folders hold after t.
        parts = [{c: p[c][p["Time"] <= t] for c in p} for p in parts]
        parts.append(part)
    # Columns beyond COLUMNS (wallCaptures, <patch>Depositions, ...) when
    # every folder has them
    names = [c for c in parts[-1] if all(c in p for p in parts)]
    out = {c: np.concatenate([p[c] for p in parts]) for c in names}
    if len(out["Time"]) == 0:
        raise CollisionsError("%s: the collisions.dat files hold no rows yet" % base)
    out["time"] = out["Time"]
    with np.errstate(invalid="ignore", divide="ignore"):
        out["fraction"] = np.where(out["collisions"] > 0,
                                   out["agglomerations"] / np.maximum(out["collisions"], 1),
                                   np.nan)
    out["folders"] = [name for t, name in folders]
    return out


def read_agglomerate_shares(case, cloud="kinematicCloud"):
    """agglomerateSizes' shares.dat of ``case`` in time order over all
    start-time folders (a restart replaces what the earlier folders hold
    after it): a dict of float arrays keyed by its columns (``Time``,
    ``parcels``, ``agglomerates``, ``primaries``, ``share1``, ``share2``,
    ``share3``, ``share4plus``); None when the case has none."""
    base, folders = output_folders(case, cloud, "shares.dat", "agglomerates")
    if not folders:
        return None
    parts = []
    for t, name in folders:
        part = _read_one(os.path.join(base, name, "shares.dat"), SHARES_COLUMNS)
        parts = [{c: p[c][p["Time"] <= t] for c in p} for p in parts]
        parts.append(part)
    return {c: np.concatenate([p[c] for p in parts]) for c in parts[-1]}


class SceneError(RuntimeError):
    """A case without a scene report, or one that cannot be read."""


def read_scene(case, cloud="kinematicCloud"):
    """The scene report of the run of ``case`` that started last,
    postProcessing/<cloud>/cohesiveHardSphere/<startTime>/scene: its blocks
    (scene, measured) as two dicts, numbers as floats, words as strings."""
    base, folders = output_folders(case, cloud, "scene")
    if not folders:
        raise SceneError("%s has no %s/<startTime>/scene" % (case, base))
    with open(os.path.join(base, folders[-1][1], "scene")) as fh:
        text = _COMMENTS.sub("", fh.read())
    blocks = []
    for name in ("scene", "measured"):
        m = re.search(r"\b%s\s*\{([^{}]*)\}" % name, text)
        if m is None:
            raise SceneError("%s: no block %s" % (base, name))
        blocks.append({k: (float(v) if re.fullmatch(r"[-+0-9.eE]+", v) else v)
                       for k, v in re.findall(r"(\w+)\s+([^;\s]+);", m.group(1))})
    return blocks[0], blocks[1]


class DepositionError(RuntimeError):
    """A case without deposits.dat, or one that cannot be read."""


def read_deposits(case, cloud="kinematicCloud"):
    """The deposits of ``case`` in the order they were fixed, over all start folders.

    Returns a dict: ``time`` (n,), ``patch`` (n,) patch names, ``x`` (n, 3)
    centres [m], ``d`` (n,) diameters [m], and ``folders`` (the start-time
    folders read). Raises DepositionError when the case has no deposits.dat.
    """
    if not os.path.isdir(case):
        raise DepositionError("no such case directory: %s" % case)
    base, folders = output_folders(case, cloud, "deposits.dat")
    if not folders:
        raise DepositionError(
            "%s has no postProcessing/%s/cohesiveHardSphere/<startTime>/deposits.dat: "
            "run the case first with walls { deposition on; } in cohesiveHardSphereCoeffs"
            % (case, cloud))
    rows = []
    for start, name in folders:
        # A restart at start replaces whatever the earlier folders hold after it
        rows = [r for r in rows if r[0] <= start]
        path = os.path.join(base, name, "deposits.dat")
        with open(path) as fh:
            for line in fh:
                words = line.split()
                if not words or words[0].startswith("#"):
                    continue
                if len(words) != 6:
                    raise DepositionError("%s: cannot read the line %r" % (path, line.strip()))
                try:
                    values = [float(w) for w in words[:1] + words[2:]]
                except ValueError:
                    raise DepositionError("%s: cannot read the line %r" % (path, line.strip()))
                rows.append((values[0], words[1], values[1:4], values[4]))
    return {
        "time": np.array([r[0] for r in rows], dtype=float),
        "patch": np.array([r[1] for r in rows], dtype=object),
        "x": np.array([r[2] for r in rows], dtype=float).reshape(-1, 3),
        "d": np.array([r[3] for r in rows], dtype=float),
        "folders": [name for start, name in folders],
    }


_TRIGGER = re.compile(r'description\s+"cohesiveHardSphere::(\w+)";\s*calls\s+(\d+);'
                      r'\s*totalTime\s+(\S+);')


def read_profile(path):
    """{phase: (calls, seconds)} of the cohesiveHardSphere::<phase> triggers
    in one file of OpenFOAM's profiling (<time>/uniform/profiling), summed
    where a phase has several parents."""
    sums = {}
    with open(path) as fh:
        for ph, calls, total in _TRIGGER.findall(fh.read()):
            c, t = sums.get(ph, (0, 0.0))
            sums[ph] = (c + int(calls), t + float(total))
    return sums


def read_contacts(case, cloud="kinematicCloud"):
    """contactCounter's counts, a dict of arrays (Time, onsets, ends, open)."""
    base = os.path.join(case, "postProcessing", cloud, "contactCounter")
    folders = sorted(os.listdir(base), key=float)
    data = np.atleast_2d(np.loadtxt(os.path.join(base, folders[-1], "contacts.dat")))
    return dict(zip(("Time", "onsets", "ends", "open"), data.T))
