"""Resume a run that stopped part way (killed, out of time, a node lost):
find its last complete write, set aside what came after it, and continue
from there. scripts/resume.sh is the front end (doc/resume.md).

    scripts/resume.sh CASE                      # serial or decomposed, as it ran
    scripts/resume.sh -check CASE               # say what it would do, change nothing
    scripts/resume.sh -serial CASE              # a reconstructed run, continued serially
    scripts/resume.sh -decompose CASE           # a reconstructed run, decomposed anew
    scripts/resume.sh -reconstruct CASE         # decomposed, then reconstructPar -newTimes

A write is complete when every file a complete write of the case holds is
there and parses (check_write): the flow fields (those of the earliest
complete write, and of the case's first time that any write has), the
files under uniform/ (uniform/time, the clouds' cloudProperties and
<cloud>OutputProperties with the counters, the function objects' state),
and for each cloud under lagrangian/<cloud>/ the fields of the earliest
complete write of that cloud, every one with as many entries as the
positions. The set is taken from the case itself (reference_sets): the
earliest write whose file set no other write's strictly contains, since a
torn write holds a subset of a complete one's files. Where the model
counts (postProcessing/<cloud>/cohesiveHardSphere/<start>/collisions.dat)
the write's parcels must be the parcels the model counted at that time,
summed over the processors (which also tells a processor whose cloud is
empty from one whose cloud was not written), and every processor's output
properties must hold the counters of that row.

pairCollision's collision records (collisionRecords*), which OpenFOAM's
CollidingParcel reads on restart whatever the collision model and which
reconstructPar leaves out unless named with -lagrangianFields, are not
required: where they are missing they are written, empty, one entry per
parcel (write_collision_records), which is what cohesiveHardSphere's
parcels hold.

Nothing is deleted: time directories after the write resumed from become
<time>.incomplete-<n>, output folders of postProcessing that the
continuation supersedes <name>.superseded-<n>, and so do the processor
directories a new decomposition replaces (processor<k>.superseded-<n>,
which OpenFOAM does not take for processor directories); the log is
log.<solver>.resume-<n>, and log.resume records each resume.
"""

import argparse
import gzip
import math
import os
import re
import signal
import subprocess
import sys
import zlib

import numpy as np

from . import foamfile, readers

# pairCollision's records as CollidingParcel<ParcelType>::writeFields writes
# them (CollidingParcelIO.C), in ASCII one list per parcel: the labels'
# lists labelFieldField, pairData and wallData (vectors) vectorFieldField,
# as a decomposed run writes them under processor*/<time>/lagrangian/<cloud>/
RECORDS = (
    ("collisionRecordsPairAccessed", "labelFieldField"),
    ("collisionRecordsPairOrigProcOfOther", "labelFieldField"),
    ("collisionRecordsPairOrigIdOfOther", "labelFieldField"),
    ("collisionRecordsPairData", "vectorFieldField"),
    ("collisionRecordsWallAccessed", "labelFieldField"),
    ("collisionRecordsWallPRel", "vectorFieldField"),
    ("collisionRecordsWallData", "vectorFieldField"),
)
RECORD_NAMES = frozenset(name for name, _ in RECORDS)

# What OpenFOAM's parcels read on a restart, whatever a write holds: the
# floor of the fields a cloud's write must have (particle, KinematicParcel
# and, for a colliding cloud, CollidingParcel's readFields), besides
# coordinates or positions, as its cloudProperties' geometry says
PARTICLE_FIELDS = frozenset(("origProcId", "origId"))
KINEMATIC_FIELDS = frozenset(("active", "typeId", "nParticle", "d", "dTarget", "U", "rho", "age",
                              "tTurb", "UTurb"))
COLLIDING_FIELDS = frozenset(("f", "angularMomentum", "torque"))

# The model's counters in collisions.dat and in the output properties
COUNTERS = ("collisions", "bounces", "agglomerations", "repeats", "wallCollisions",
            "wallCaptures")

_PROCESSOR = re.compile(r"processor(\d+)$")
_SERIAL = re.compile(r"\.(?:incomplete|superseded|resume)-(\d+)$")
_DIVIDER = re.compile(rb"//\s*(?:\*\s*)+//\s*$")
_ENTRY = re.compile(rb"(\w+)\s+([^;{}]*);")

# Sizes of a binary list's items, by class (WM_LABEL_SIZE 32, double)
_BINARY = {"labelField": 4, "scalarField": 8, "vectorField": 24, "symmTensorField": 48,
           "tensorField": 72}
_TOKENS = ("labelField", "scalarField", "sphericalTensorField")


class ResumeError(RuntimeError):
    """A case that cannot be resumed as asked (the message says why)."""


# ------------------------------------------------------------ a file

def _data(path):
    """The bytes of ``path`` (or of ``path``.gz, decompressed); a truncated
    gzip stream raises ValueError."""
    if os.path.isfile(path):
        with open(path, "rb") as fh:
            return fh.read()
    try:
        with gzip.open(path + ".gz", "rb") as fh:
            return fh.read()
    except (EOFError, OSError, zlib.error) as err:
        raise ValueError("truncated or damaged gzip (%s)" % err)


def _header(data):
    """(header entries as a dict of str, the offset after the header) of a
    file's bytes; ValueError when there is no complete FoamFile block."""
    m = re.search(rb"\bFoamFile\s*\{([^{}]*)\}", data)
    if m is None:
        raise ValueError("no FoamFile header")
    head = {k.decode(): v.strip().strip(b'"').decode(errors="replace")
            for k, v in _ENTRY.findall(m.group(1))}
    return head, m.end()


def _brackets(body):
    """Opening and closing brackets of ``body`` ('(' and '{', ')' and '}')
    and the depth after each character, as numpy arrays."""
    arr = np.frombuffer(body, dtype=np.uint8)
    opens = (arr == 40) | (arr == 123)
    closes = (arr == 41) | (arr == 125)
    depth = np.cumsum(opens.astype(np.int64) - closes.astype(np.int64))
    return arr, opens, closes, depth


def _balanced(body):
    arr, opens, closes, depth = _brackets(body)
    if len(depth) and (depth.min() < 0 or depth[-1] != 0):
        raise ValueError("unbalanced brackets")


def _list_items(body, start, grouped):
    """(declared count, items found, offset after the list) of the list
    "N(...)" or "N{...}" at ``start`` of ``body``. With ``grouped`` the
    items are the groups "(...)" or "{...}" directly in the list (a
    vector, a cloud's position, a list of a list of lists), otherwise
    its words (labels, scalars)."""
    m = re.compile(rb"\s*(\d+)\s*([({])").match(body, start)
    if m is None:
        raise ValueError("no list 'N(...)'")
    n = int(m.group(1))
    s = m.end() - 1
    if m.group(2) == b"{":
        end = body.find(b"}", s)
        if end < 0:
            raise ValueError("unterminated uniform list")
        return n, n, end + 1
    arr, opens, closes, depth = _brackets(body[s:])
    back = np.flatnonzero(depth == 0)
    if not len(back):
        raise ValueError("the list of %d is not closed (cut short)" % n)
    e = int(back[0])
    inner = slice(1, e)
    if grouped:
        found = int(np.count_nonzero(opens[inner] & (depth[inner] == 2)))
    else:
        if opens[inner].any():
            raise ValueError("brackets in a list of words")
        word = ~np.isin(arr[inner], np.frombuffer(b" \t\r\n", np.uint8))
        found = int(np.count_nonzero(word[1:] & ~word[:-1])) + int(bool(len(word) and word[0]))
    return n, found, s + e + 1


def check_file(path):
    """Whether the OpenFOAM file ``path`` (or ``path``.gz) is whole: its
    FoamFile header, its closing divider line (every file OpenFOAM writes
    ends with it, so a file cut short by a kill lacks it), and for ASCII
    its brackets balanced and its lists (a cloud's field, a field's
    nonuniform internalField) of as many entries as they declare. Returns
    (problem or None, the header, the entries of a cloud's list or None)."""
    try:
        data = _data(path)
        head, offset = _header(data)
        tail = data.rstrip()
        cut = tail.rfind(b"\n")
        if not _DIVIDER.match(tail[cut + 1:]):
            raise ValueError("no closing divider line (cut short)")
        body = data[offset:cut + 1]
        cls = head.get("class", "")
        if head.get("format", "ascii") == "binary":
            size = _BINARY.get(cls)
            count = None
            if size is not None or "Field" in cls or cls.startswith("Cloud<"):
                m = re.compile(rb"\s*(?://[^\n]*\s*)*(\d+)\s*\(").match(body)
                if m is None:
                    raise ValueError("no binary list 'N(...)'")
                count = int(m.group(1))
                if size is not None and body[m.end() + count * size:m.end() + count * size + 1] \
                        != b")":
                    raise ValueError("binary list of %d is not %d bytes" % (count, count * size))
            return None, head, count
        body = re.sub(rb"//[^\n]*", b" ", body)
        if cls.startswith("Cloud<") or cls.endswith("FieldField") or cls in _BINARY \
                or cls == "sphericalTensorField":
            n, found, end = _list_items(body, 0, cls not in _TOKENS)
            if found != n:
                raise ValueError("%d entries for a list of %d" % (found, n))
            if body[end:].strip():
                raise ValueError("text after the list")
            return None, head, n
        _balanced(body)
        if re.match(r"(vol|surface|point)\w*Field$", cls):
            for key in (b"dimensions", b"internalField", b"boundaryField"):
                if not re.search(rb"\b" + key + rb"\b", body):
                    raise ValueError("no %s" % key.decode())
            m = re.search(rb"\binternalField\s+nonuniform\s+List<(\w+)>", body)
            if m:
                kind = m.group(1).decode()
                n, found, _ = _list_items(body, m.end(), kind not in ("scalar", "label"))
                if found != n:
                    raise ValueError("internalField: %d entries for a list of %d" % (found, n))
        return None, head, None
    except ValueError as err:
        return str(err), {}, None
    except OSError as err:
        return "cannot read (%s)" % err, {}, None


def dictionary_entries(path):
    """The ``key value;`` entries (str) of a small dictionary file, the
    sub-dictionaries flattened (the last of a repeated key wins)."""
    text = re.sub(rb"//[^\n]*|/\*.*?\*/", b" ", _data(path), flags=re.S)
    _, offset = _header(text)
    return {k.decode(): v.strip().decode() for k, v in _ENTRY.findall(text[offset:])}


def model_counters(path):
    """The cohesiveHardSphere counters of an output properties file
    (uniform/lagrangian/<cloud>/<cloud>OutputProperties), or None."""
    text = re.sub(r"//[^\n]*", " ", _data(path).decode(errors="replace"))
    m = re.search(r"\bcohesiveHardSphere\s*\{", text)
    if m is None:
        return None
    depth, i = 1, m.end()
    while depth and i < len(text):
        depth += {"{": 1, "}": -1}.get(text[i], 0)
        i += 1
    body = text[m.end():i - 1]
    while "{" in body:                                  # its own entries only
        body = re.sub(r"\w+\s*\{[^{}]*\}", " ", body)
    found = dict(re.findall(r"(\w+)\s+(-?\d+)\s*;", body))
    return {k: int(found[k]) for k in COUNTERS if k in found}


# ------------------------------------------------------- time directories

def is_time(name):
    """A time directory's name (a finite number: set-aside names are not)."""
    try:
        return math.isfinite(float(name))
    except ValueError:
        return False


def times(root):
    """The time directory names of ``root`` (a case or processor folder),
    in time order."""
    if not os.path.isdir(root):
        return []
    names = [n for n in os.listdir(root) if is_time(n) and os.path.isdir(os.path.join(root, n))]
    return sorted(names, key=float)


def processors(case):
    """The processor directories of a decomposed case, in rank order."""
    found = []
    for name in os.listdir(case):
        m = _PROCESSOR.match(name)
        if m and os.path.isdir(os.path.join(case, name)):
            found.append((int(m.group(1)), os.path.join(case, name)))
    found.sort()
    if found and [k for k, _ in found] != list(range(len(found))):
        raise ResumeError("%s: processor directories %s are not 0..%d"
                          % (case, [k for k, _ in found], len(found) - 1))
    return [p for _, p in found]


def file_set(directory):
    """The files of a time directory, relative, '.gz' dropped, without
    pairCollision's collision records."""
    out = set()
    for top, dirs, files in os.walk(directory):
        rel = os.path.relpath(top, directory)
        for f in files:
            if f.endswith(".gz"):
                f = f[:-3]
            if f in RECORD_NAMES and rel.startswith("lagrangian" + os.sep):
                continue
            out.add(f if rel == "." else os.path.join(rel, f).replace(os.sep, "/"))
    return out


def split_set(files):
    """(the files outside lagrangian/, {cloud: its fields}) of a file_set."""
    other, clouds = set(), {}
    for f in files:
        parts = f.split("/")
        if parts[0] == "lagrangian" and len(parts) == 3:
            clouds.setdefault(parts[1], set()).add(parts[2])
        elif parts[0] != "lagrangian":
            other.add(f)
    return other, clouds


def _maximal(sets):
    """The first of ``sets`` (in order) that no other strictly contains, or None."""
    for s in sets:
        if not any(s < t for t in sets):
            return s
    return None


class Reference:
    """What a complete write of the case holds: ``other[root]`` the files
    outside lagrangian/ (flow fields, uniform/) of each root, ``clouds``
    {cloud: fields} and ``colliding`` {cloud: whether its parcels are
    CollidingParcels, which read the collision records}, from
    reference_sets."""

    def __init__(self, other, clouds, colliding):
        self.other = other
        self.clouds = clouds
        self.colliding = colliding


def reference_sets(roots):
    """The Reference of the roots of a case (the case, or its processor
    directories).

    Outside lagrangian/, for each root: the files of the earliest write
    after its first time that no later write's files strictly contain
    (a torn write holds a subset of a whole one's), and the flow fields
    of its first time that some write has (all of them when there is one
    write only, which may itself be torn: a field no write of two or more
    has is one the solver does not write).

    For each cloud: the fields of its earliest write (on any root) that no
    other write's fields of that cloud strictly contain, with the floor of
    what OpenFOAM's parcels read (PARTICLE_FIELDS, KINEMATIC_FIELDS and,
    where any write or the first time shows CollidingParcel's fields or
    its collision records, COLLIDING_FIELDS), for a case of one write."""
    other = {}
    cloud_sets = {}
    colliding = {}
    for root in roots:
        names = times(root)
        writes = [(name, split_set(file_set(os.path.join(root, name)))) for name in names[1:]]
        ref = _maximal([o for _, (o, _) in writes]) or set()
        if names:
            first_dir = os.path.join(root, names[0])
            first = {f[:-3] if f.endswith(".gz") else f for f in os.listdir(first_dir)
                     if os.path.isfile(os.path.join(first_dir, f))}
            ref = ref | {f for f in first
                         if len(writes) < 2 or any(f in o for _, (o, _) in writes)}
            first_clouds = os.path.join(first_dir, "lagrangian")
            for cloud in os.listdir(first_clouds) if os.path.isdir(first_clouds) else []:
                found = set(os.listdir(os.path.join(first_clouds, cloud)))
                if found & (COLLIDING_FIELDS | RECORD_NAMES):
                    colliding[cloud] = True
        other[root] = ref
        for name, (_, clouds) in writes:
            for cloud, fields in clouds.items():
                cloud_sets.setdefault(cloud, []).append((float(name), fields))
                if fields & COLLIDING_FIELDS:
                    colliding[cloud] = True
            for cloud in os.listdir(os.path.join(root, name, "lagrangian")) \
                    if os.path.isdir(os.path.join(root, name, "lagrangian")) else []:
                if set(os.listdir(os.path.join(root, name, "lagrangian", cloud))) & RECORD_NAMES:
                    colliding[cloud] = True
    clouds = {}
    for cloud, found in cloud_sets.items():
        found.sort(key=lambda item: item[0])
        clouds[cloud] = _maximal([fields for _, fields in found]) | PARTICLE_FIELDS \
            | KINEMATIC_FIELDS | (COLLIDING_FIELDS if colliding.get(cloud) else set())
    return Reference(other, clouds, {cloud: bool(colliding.get(cloud)) for cloud in clouds})


# ----------------------------------------------------------- counters

def counters_row(case, cloud, name):
    """The row of collisions.dat at time ``name`` as a dict (Time,
    collisions, ..., parcels), from the start folder of the latest start
    before it (a run from s writes the rows after s, and supersedes an
    earlier folder's rows after s);
    None when the cloud has no counters (not cohesiveHardSphere) and
    False when they have no row at that time. A last line cut short is
    ignored."""
    base, folders = readers.output_folders(case, cloud, "collisions.dat")
    if not folders:
        return None
    t = float(name)
    tol = 1e-9 * max(abs(t), 1e-30)
    before = [(start, folder) for start, folder in folders if start < t - tol]
    if not before:
        return False
    folder = os.path.join(base, before[-1][1])
    files = [f for f in os.listdir(folder) if re.fullmatch(r"collisions(_.*)?\.dat", f)]
    path = max((os.path.join(folder, f) for f in files), key=os.path.getmtime)
    names = None
    with open(path) as fh:
        for line in fh:
            words = line.split()
            if not words:
                continue
            if words[0].startswith("#"):
                words = line.lstrip("# \t").split()
                if words and words[0] == "Time":
                    names = words
                continue
            if names is None or len(words) != len(names):
                continue
            try:
                row = [float(w) for w in words]
            except ValueError:
                continue
            if words[0] == name or abs(row[0] - t) <= tol:
                return dict(zip(names, row))
    return False


# ------------------------------------------------------------ a write

class Check:
    """What check_write found in one time directory of one root: problems
    (empty: complete), the parcels of each cloud (None: no folder), the
    clouds whose collision records are missing, the output properties'
    counters of each cloud."""

    def __init__(self, root, name):
        self.root = root
        self.name = name
        self.problems = []
        self.parcels = {}
        self.records_missing = []
        self.counters = {}

    @property
    def directory(self):
        return os.path.join(self.root, self.name)


def check_write(root, name, ref):
    """Check the time directory ``name`` of ``root`` against the Reference
    ``ref``: every file of ref.other[root] present and whole (check_file),
    uniform/time's value the directory's time, each cloud of ref.clouds
    either absent (no parcels there, which check_time tells from the
    counters) or with all its fields, whole and of one length; collision
    records present whole or missing (to be written)."""
    c = Check(root, name)
    d = c.directory
    for f in sorted(ref.other.get(root, ())):
        path = os.path.join(d, f)
        if not (os.path.isfile(path) or os.path.isfile(path + ".gz")):
            c.problems.append("%s missing" % f)
            continue
        problem, _, _ = check_file(path)
        if problem:
            c.problems.append("%s: %s" % (f, problem))
    timefile = os.path.join(d, "uniform", "time")
    if "uniform/time" in ref.other.get(root, ()) and not c.problems:
        try:
            value = float(dictionary_entries(timefile)["value"])
            if abs(value - float(name)) > 1e-6 * max(abs(value), 1e-30) + 1e-300:
                c.problems.append("uniform/time: value %r, not %s" % (value, name))
        except (KeyError, ValueError, OSError) as err:
            c.problems.append("uniform/time: %s" % err)
    for cloud, fields in sorted(ref.clouds.items()):
        cdir = os.path.join(d, "lagrangian", cloud)
        props = os.path.join(d, "uniform", "lagrangian", cloud, cloud + "OutputProperties")
        if os.path.isfile(props) or os.path.isfile(props + ".gz"):
            try:
                found = model_counters(props)
                if found is not None:
                    c.counters[cloud] = found
            except (ValueError, OSError):
                pass                                    # check_file reports it
        if not os.path.isdir(cdir):
            c.parcels[cloud] = None
            continue
        lengths = {}
        geometry = "positions"
        cprops = os.path.join(d, "uniform", "lagrangian", cloud, "cloudProperties")
        try:
            geometry = dictionary_entries(cprops).get("geometry", "positions")
        except (ValueError, OSError):
            pass                                        # a problem of its own
        if geometry not in ("positions", "coordinates"):
            geometry = "positions"
        fields = set(fields) | {geometry}
        for f in sorted(fields):
            path = os.path.join(cdir, f)
            if not (os.path.isfile(path) or os.path.isfile(path + ".gz")):
                c.problems.append("lagrangian/%s/%s missing" % (cloud, f))
                continue
            problem, head, n = check_file(path)
            if problem:
                c.problems.append("lagrangian/%s/%s: %s" % (cloud, f, problem))
            elif n is not None:
                lengths[f] = n
        records = 0
        for f in sorted(RECORD_NAMES):
            path = os.path.join(cdir, f)
            if not (os.path.isfile(path) or os.path.isfile(path + ".gz")):
                continue
            records += 1
            problem, _, n = check_file(path)
            if problem:
                c.problems.append("lagrangian/%s/%s: %s" % (cloud, f, problem))
            elif n is not None:
                lengths[f] = n
        if records < len(RECORD_NAMES) and ref.colliding.get(cloud):
            c.records_missing.append(cloud)
        if len(set(lengths.values())) > 1:
            c.problems.append("lagrangian/%s: fields of different lengths %s"
                              % (cloud, ", ".join("%s %d" % kv for kv in sorted(lengths.items()))))
        c.parcels[cloud] = max(lengths.values()) if lengths else None
    return c


def check_time(case, roots, name, ref):
    """Check the time ``name`` on every root (check_write) and across them:
    where the model counts, the parcels summed over the roots are those
    collisions.dat counted at that time and every root's output
    properties hold its counters; without counters, a cloud must have
    parcels on some root. Returns (the list of problems, the Checks)."""
    checks = []
    problems = []
    for root in roots:
        if not os.path.isdir(os.path.join(root, name)):
            problems.append("%s: no %s" % (os.path.relpath(root, case), name))
            continue
        c = check_write(root, name, ref)
        checks.append(c)
        where = os.path.relpath(c.directory, case)
        problems += ["%s/%s" % (where, p) for p in c.problems]
    if problems:
        return problems, checks
    for cloud in sorted(ref.clouds):
        row = counters_row(case, cloud, name)
        total = sum(c.parcels.get(cloud) or 0 for c in checks)
        if row is None:
            if all(c.parcels.get(cloud) is None for c in checks):
                problems.append("lagrangian/%s missing (and no counters to say the cloud "
                                "is empty)" % cloud)
            continue
        if row is False:
            problems.append("%s: collisions.dat has no row at %s" % (cloud, name))
            continue
        if "parcels" in row and int(row["parcels"]) != total:
            problems.append("%s: %d parcels written, %d counted at %s (collisions.dat)"
                            % (cloud, total, int(row["parcels"]), name))
        for c in checks:
            got = c.counters.get(cloud)
            if got is None:
                continue
            want = {k: int(row[k]) for k in got if k in row}
            if {k: got[k] for k in want} != want:
                problems.append("%s: output properties' counters %s, collisions.dat's %s"
                                % (os.path.relpath(c.directory, case), got, want))
    return problems, checks


class Survey:
    """The last complete write of a case's roots: ``name`` (the time),
    ``checks`` (its Checks, none for a first time taken as it is),
    ``later`` [(time, problems)] the times after it, ``first`` whether it
    is the roots' first time (the run starts over)."""

    def __init__(self, roots, name, checks, later, first):
        self.roots = roots
        self.name = name
        self.checks = checks
        self.later = later
        self.first = first


def survey(case, roots):
    """The last time complete on every root (check_time) and the times
    after it with their problems; the roots' first time (the run's start)
    is taken as it is when no later one is complete."""
    ref = reference_sets(roots)
    names = sorted(set().union(*[times(r) for r in roots]), key=float) if roots else []
    common = [n for n in names if all(os.path.isdir(os.path.join(r, n)) for r in roots)]
    if not common:
        raise ResumeError("%s: no time directory common to %s" % (
            case, ", ".join(os.path.relpath(r, case) for r in roots)))
    first = common[0]
    later = []
    for name in reversed(names):
        if float(name) <= float(first):
            break
        problems, checks = check_time(case, roots, name, ref)
        if not problems:
            return Survey(roots, name, checks, later[::-1], False)
        later.append((name, problems))
    return Survey(roots, first, [check_write(r, first, ref) for r in roots], later[::-1], True)


# ----------------------------------------------------------- fixes

def write_collision_records(cloud_dir, n, location):
    """pairCollision's collision records for ``n`` parcels, each empty, in
    ``cloud_dir`` (the files CollidingParcel reads on a restart, in the
    format it writes them; ``location`` "<time>/lagrangian/<cloud>").
    Each file is written to a temporary name and renamed."""
    body = "\n\n%d\n(\n%s)\n\n" % (n, "0()\n" * n)
    written = []
    for name, cls in RECORDS:
        path = os.path.join(cloud_dir, name)
        if os.path.isfile(path) or os.path.isfile(path + ".gz"):
            continue
        tmp = path + ".resume-tmp"
        with open(tmp, "w") as fh:
            fh.write(foamfile.header(cls, location, name) + body + foamfile.FOOTER)
        os.replace(tmp, path)
        written.append(name)
    return written


def _cloud_ids(cloud_dir):
    """(origProc, origId) of the parcels of a cloud folder."""
    ids = readers.read_foam_list(os.path.join(cloud_dir, "origId"), 1)
    procs = readers.read_foam_list(os.path.join(cloud_dir, "origProcId"), 1)
    return np.rint(procs).astype(np.int64), np.rint(ids).astype(np.int64)


def raise_particle_counts(time_dir, cloud, ranks):
    """Make the next origId of processors 0..ranks-1 in the cloud's
    cloudProperties beyond every origId of a parcel of that origProc (a
    run on another decomposition keeps the counts of its own processors
    only, so a processor of an earlier, larger one may count again from
    0 and give a new parcel an id a parcel has); a count is only raised.
    Returns {processor: (old, new)} of the counts changed."""
    path = os.path.join(time_dir, "uniform", "lagrangian", cloud, "cloudProperties")
    cdir = os.path.join(time_dir, "lagrangian", cloud)
    if not os.path.isfile(path) or not os.path.isfile(os.path.join(cdir, "origId")):
        return {}
    with open(path) as fh:
        text = fh.read()
    counts = {int(k): int(v) for k, v in
              re.findall(r"\bprocessor(\d+)\s*\{\s*particleCount\s+(\d+)\s*;\s*\}", text)}
    procs, ids = _cloud_ids(cdir)
    changed = {}
    for p in range(ranks):
        mine = ids[procs == p]
        need = int(mine.max()) + 1 if len(mine) else 0
        if need > counts.get(p, 0):
            changed[p] = (counts.get(p, 0), need)
            counts[p] = need
    if changed:
        geometry = re.search(r"\bgeometry\s+(\w+)\s*;", text)
        body = "\ngeometry        %s;\n" % (geometry.group(1) if geometry else "coordinates")
        for p in sorted(counts):
            body += "\nprocessor%d\n{\n    particleCount   %d;\n}\n" % (p, counts[p])
        location = "%s/uniform/lagrangian/%s" % (os.path.basename(time_dir), cloud)
        tmp = path + ".resume-tmp"
        with open(tmp, "w") as fh:
            fh.write(foamfile.header("dictionary", location, "cloudProperties") + body
                     + foamfile.FOOTER)
        os.replace(tmp, path)
    return changed


def coordinates_geometry(time_dir):
    """decomposePar writes a cloud's barycentric coordinates but copies the
    cloudProperties that may say 'geometry positions': say coordinates
    where the cloud has them."""
    base = os.path.join(time_dir, "lagrangian")
    fixed = []
    for cloud in (os.listdir(base) if os.path.isdir(base) else []):
        if not os.path.isfile(os.path.join(base, cloud, "coordinates")):
            continue
        path = os.path.join(time_dir, "uniform", "lagrangian", cloud, "cloudProperties")
        if os.path.isfile(path):
            with open(path) as fh:
                text = fh.read()
            new = re.sub(r"(?m)^(\s*geometry\s+)positions\s*;", r"\1coordinates;", text)
            if new != text:
                with open(path, "w") as fh:
                    fh.write(new)
                fixed.append(cloud)
    return fixed


# --------------------------------------------------------- the case

def expanded_control(case):
    """The top-level entries of the case's system/controlDict, expanded
    (foamDictionary -expand: #include and $variables)."""
    proc = subprocess.run(["foamDictionary", "-case", case, "-expand",
                           os.path.join("system", "controlDict")],
                          cwd=case, capture_output=True, text=True)
    if proc.returncode != 0:
        raise ResumeError("foamDictionary cannot read %s/system/controlDict:\n%s"
                          % (case, proc.stdout[-2000:] + proc.stderr[-2000:]))
    text = re.sub(r"//[^\n]*|/\*.*?\*/", " ", proc.stdout, flags=re.S)
    m = re.search(r"\bFoamFile\s*\{[^{}]*\}", text)
    text = text[m.end():] if m else text
    while "{" in text:                                  # top-level entries only
        text = re.sub(r"\w+\s*\{[^{}]*\}", " ", text)
    return {k: v.strip() for k, v in re.findall(r"(\w+)\s+([^;]*);", text)}


def _subdomains(case, dict_path):
    path = dict_path or os.path.join(case, "system", "decomposeParDict")
    if not os.path.isabs(path) and not os.path.isfile(path):
        path = os.path.join(case, path)
    if not os.path.isfile(path):
        raise ResumeError("no decomposeParDict %s" % path)
    try:
        return int(dictionary_entries(path)["numberOfSubdomains"]), path
    except (KeyError, ValueError) as err:
        raise ResumeError("%s: no numberOfSubdomains (%s)" % (path, err))


def _next_number(case, roots):
    """1 + the highest n of a log.*.resume-<n>, <time>.incomplete-<n>,
    or <folder>.superseded-<n> in the case."""
    numbers = [0]
    for where in [case] + roots:
        for name in os.listdir(where):
            m = _SERIAL.search(name)
            if m:
                numbers.append(int(m.group(1)))
    post = os.path.join(case, "postProcessing")
    for top, dirs, files in os.walk(post):
        for name in dirs + files:
            m = _SERIAL.search(name)
            if m:
                numbers.append(int(m.group(1)))
    return max(numbers) + 1


def _previous_starts(case):
    """The times earlier resumes of the case started from (log.resume)."""
    path = os.path.join(case, "log.resume")
    if not os.path.isfile(path):
        return []
    with open(path) as fh:
        return re.findall(r"^resume-\d+: from (\S+)", fh.read(), re.M)


def superseded_outputs(case, name, starts):
    """The folders of postProcessing named by a time that the continuation
    from ``name`` supersedes: those of later times, and those of ``name``
    itself where a run started at it (``starts``: the case's first time
    and earlier resumes' starts), which a new run at ``name`` would make
    anew (OpenFOAM would write <file>_<time>.dat beside the old file)."""
    t = float(name)
    tol = 1e-12 * max(abs(t), 1.0)
    started = any(abs(float(s) - t) <= tol for s in starts)
    found = []
    for top, dirs, files in os.walk(os.path.join(case, "postProcessing")):
        keep = []
        for d in dirs:
            if is_time(d):
                v = float(d)
                if v > t + tol or (started and abs(v - t) <= tol):
                    found.append(os.path.join(top, d))
                continue
            keep.append(d)
        dirs[:] = keep
    return found


def _rename(path, number, tag):
    new = "%s.%s-%d" % (path, tag, number)
    os.rename(path, new)
    return new


class Plan:
    """What resume() does (plan): ``case``, ``mode`` (serial, parallel,
    decompose), ``processors``, ``ranks``, ``survey`` (the Survey of the
    roots it continues from), ``solver``, ``end_time``, ``done`` (the run
    reached endTime), ``number`` (n of this resume), ``decompose_dict``."""


def plan(case, mode=None, decompose_dict=None):
    """The Plan for ``case``: ``mode`` None (decomposed when the processor
    directories hold a complete write at least as late as the case's own,
    serial otherwise), "serial", "parallel" or "decompose"."""
    case = os.path.abspath(case)
    if not os.path.isfile(os.path.join(case, "system", "controlDict")):
        raise ResumeError("%s is not a case (no system/controlDict)" % case)
    procs = processors(case)
    if not procs and not os.path.isdir(os.path.join(case, "constant", "polyMesh")):
        raise ResumeError("%s has no mesh: it has not run, so there is nothing to resume" % case)
    par = survey(case, procs) if procs else None
    top = survey(case, [case]) if times(case) or par is None else None
    if mode is None:
        mode = "parallel" if par is not None and (top is None or
                                                  float(par.name) >= float(top.name)) \
            else "serial"
    if mode == "parallel" and par is None:
        raise ResumeError("%s has no processor directories to continue on" % case)
    if mode in ("serial", "decompose") and top is None:
        raise ResumeError("%s has no time directory of its own: reconstructPar first" % case)
    if mode in ("serial", "decompose") and par is not None and not par.first \
            and float(par.name) > float(top.name):
        raise ResumeError(
            "%s: the processor directories hold a complete write at %s, later than the "
            "case's own (%s): reconstructPar -time %s first, or resume decomposed"
            % (case, par.name, top.name, par.name))
    if mode == "parallel" and top is not None and not top.first \
            and float(top.name) > float(par.name):
        raise ResumeError(
            "%s: the case holds a complete (reconstructed) write at %s, later than the "
            "processor directories' (%s): resume it -serial or -decompose"
            % (case, top.name, par.name))
    p = Plan()
    p.case, p.mode, p.processors = case, mode, procs
    p.survey = par if mode == "parallel" else top
    p.other = top if mode == "parallel" else par
    p.decompose_dict = decompose_dict
    p.ranks = len(procs) if mode == "parallel" else 1
    if mode == "decompose":
        p.ranks, p.decompose_dict = _subdomains(case, decompose_dict)
    control = expanded_control(case)
    p.solver = control.get("application")
    if not p.solver:
        raise ResumeError("%s/system/controlDict names no application" % case)
    try:
        p.end_time = float(control.get("endTime"))
    except (TypeError, ValueError):
        p.end_time = None
    p.number = _next_number(case, procs)
    p.starts = _previous_starts(case) + [times(r)[0] for r in [case] + procs[:1] if times(r)]
    p.done = p.end_time is not None and \
        float(p.survey.name) >= p.end_time - 1e-9 * max(abs(p.end_time), 1e-30)
    return p


def describe(p):
    """The Plan in words, one line a fact."""
    lines = ["resume: %s, %s" % (p.case, {
        "serial": "serial", "parallel": "decomposed in %d" % p.ranks,
        "decompose": "decomposed anew in %d (%s)" % (p.ranks, p.decompose_dict)}[p.mode])]
    s = p.survey
    lines.append("  last complete write: %s%s" % (
        s.name, " (the run's start: no later write is complete)" if s.first else ""))
    for name, problems in s.later:
        shown = problems[:6] + (["... %d more" % (len(problems) - 6)] if len(problems) > 6 else [])
        lines.append("  incomplete: %s: %s" % (name, "; ".join(shown)))
    for c in s.checks:
        for cloud in c.records_missing:
            lines.append("  collision records missing: %s/lagrangian/%s (%s parcels)"
                         % (os.path.relpath(c.directory, p.case), cloud, c.parcels.get(cloud)))
    if p.done:
        lines.append("  the run is complete (endTime %g)" % p.end_time)
    return lines


def set_mpirun(ranks):
    """mpirun for ``ranks`` processes ($MPIRUN, default mpirun), with
    --oversubscribe when there are more ranks than cores."""
    command = os.environ.get("MPIRUN", "mpirun").split()
    if ranks > (os.cpu_count() or 1) and "--oversubscribe" not in command:
        command.append("--oversubscribe")
    return command + ["-np", str(ranks)]


def _run(command, case, log, out=sys.stdout):
    print("  running: %s > %s" % (" ".join(command), os.path.relpath(log, case)), file=out)
    out.flush()
    with open(log, "w") as fh:
        proc = subprocess.Popen(command, cwd=case, stdout=fh, stderr=subprocess.STDOUT)
        try:
            code = proc.wait()
        except BaseException:
            proc.terminate()
            proc.wait()
            raise
    if code != 0:
        with open(log) as fh:
            tail = "".join(fh.readlines()[-25:])
        raise ResumeError("%s failed (exit %d): see %s\n%s" % (command[0] if command[0] !=
                          "mpirun" else " ".join(command), code, log, tail))


def _set_start_from(case):
    """Set startFrom latestTime in system/controlDict (the file's own entry,
    or one appended, which wins over an #include'd one); returns the
    original text, to put back."""
    path = os.path.join(case, "system", "controlDict")
    with open(path) as fh:
        text = fh.read()
    new, count = re.subn(r"(?m)^(startFrom\s+)[^;\n]*;", r"\1latestTime;", text)
    if count == 0:
        new = text.rstrip("\n") + "\n\nstartFrom       latestTime;   // scripts/resume.sh\n"
    with open(path, "w") as fh:
        fh.write(new)
    return text


def resume(case, mode=None, decompose_dict=None, reconstruct=False, check=False,
           out=sys.stdout):
    """Resume ``case`` (module docstring): survey it, set aside what comes
    after its last complete write, write the missing collision records,
    and continue with the controlDict's application from there (serial,
    decomposed on its processors, or decomposed anew); with ``check`` only
    say what it would do. Returns the Plan."""
    p = plan(case, mode, decompose_dict)
    for line in describe(p):
        print(line, file=out)
    if check:
        return p
    case, n, s = p.case, p.number, p.survey
    record = ["resume-%d: from %s (%s%s)" % (n, s.name, p.mode,
                                              "" if p.ranks == 1 else " %d" % p.ranks)]

    # Set aside what the continuation supersedes: the later times of every
    # root (and the case's own in a decomposed continuation: reconstructPar
    # -newTimes would otherwise keep them), and postProcessing's output
    # folders after the start (and at it, where a run started there)
    roots = [case] + (p.processors if p.mode == "parallel" else [])
    for root in roots:
        for name in times(root):
            if float(name) > float(s.name):
                new = _rename(os.path.join(root, name), n, "incomplete")
                record.append("  set aside %s" % os.path.relpath(new, case))
    for folder in superseded_outputs(case, s.name, p.starts):
        new = _rename(folder, n, "superseded")
        record.append("  set aside %s" % os.path.relpath(new, case))

    # The collision records of a reconstructed (or torn) write
    for c in s.checks:
        for cloud in c.records_missing:
            count = c.parcels.get(cloud)
            if not count:
                continue
            written = write_collision_records(
                os.path.join(c.directory, "lagrangian", cloud), count,
                "%s/lagrangian/%s" % (c.name, cloud))
            if written:
                record.append("  wrote %d empty collision records of %d parcels in %s"
                              % (len(written), count,
                                 os.path.relpath(os.path.join(c.directory, "lagrangian", cloud),
                                                 case)))
    if p.mode in ("serial", "decompose"):
        for cloud in sorted(reference_sets([case]).clouds):
            changed = raise_particle_counts(os.path.join(case, s.name), cloud, p.ranks)
            for proc, (old, new) in sorted(changed.items()):
                record.append("  %s: processor%d's particleCount %d -> %d (beyond its parcels' "
                              "origIds)" % (cloud, proc, old, new))

    for line in record[1:]:
        print(line, file=out)
    log_record(case, record + ([] if not p.done else ["  complete: nothing to run"]))
    if p.done:
        if reconstruct and p.mode != "serial":
            _run(["reconstructPar", "-case", case, "-newTimes"], case,
                 os.path.join(case, "log.reconstructPar.resume-%d" % n), out)
        return p

    if p.mode == "decompose":
        # In place, not into a folder: decomposePar links a processor's
        # uniform/ of its first time to the case's (../../0/uniform)
        moved = [os.path.basename(_rename(proc, n, "superseded")) for proc in p.processors]
        if moved:
            line = "  set aside the processor directories: %s" % " ".join(moved)
            log_record(case, [line])
            print(line, file=out)
        command = ["decomposePar", "-case", case, "-time", s.name]
        if decompose_dict:
            command += ["-decomposeParDict", p.decompose_dict]
        _run(command, case, os.path.join(case, "log.decomposePar.resume-%d" % n), out)
        for proc in processors(case):
            coordinates_geometry(os.path.join(proc, s.name))
        if len(processors(case)) != p.ranks:
            raise ResumeError("decomposePar made %d processor directories, not %d"
                              % (len(processors(case)), p.ranks))

    command = [p.solver, "-case", case]
    if p.mode != "serial":
        command = set_mpirun(p.ranks) + command + ["-parallel"]
        if p.mode == "decompose" and decompose_dict:
            command += ["-decomposeParDict", p.decompose_dict]
    original = _set_start_from(case)

    def stop(signum, frame):
        raise SystemExit(128 + signum)

    try:                                                # SIGTERM: put controlDict back
        previous = signal.signal(signal.SIGTERM, stop)
    except ValueError:                                  # not the main thread
        previous = None
    try:
        _run(command, case, os.path.join(case, "log.%s.resume-%d" % (p.solver, n)), out)
    finally:
        with open(os.path.join(case, "system", "controlDict"), "w") as fh:
            fh.write(original)
        if previous is not None:
            signal.signal(signal.SIGTERM, previous)
    log_record(case, ["  continued to %s" % (times(processors(case)[0] if p.mode != "serial"
                                                   else case) or ["?"])[-1]])
    if reconstruct and p.mode != "serial":
        _run(["reconstructPar", "-case", case, "-newTimes"], case,
             os.path.join(case, "log.reconstructPar.resume-%d" % n), out)
    return p


def log_record(case, lines):
    with open(os.path.join(case, "log.resume"), "a") as fh:
        fh.write("\n".join(lines) + "\n")


USAGE = """\
scripts/resume.sh [-check] [-serial | -parallel | -decompose [-decomposeParDict FILE]]
                  [-reconstruct] CASE

Continue the run of CASE from its last complete write: the later, incomplete
time directories are renamed <time>.incomplete-<n> (never deleted), the
collision records a reconstructed write lacks are written, and the case's
application (system/controlDict) runs from there (startFrom latestTime,
put back afterwards), its output in log.<application>.resume-<n>.

  -check        say what it would do, change nothing
  -serial       continue the case's own (reconstructed) write serially, even
                with processor directories
  -parallel     continue on the processor directories (the default when they
                hold the latest complete write)
  -decompose    decompose the case's own (reconstructed) last complete write
                anew (system/decomposeParDict, or -decomposeParDict FILE) and
                continue on it; the old processor directories become
                processor<k>.superseded-<n>
  -reconstruct  after a decomposed continuation, reconstructPar -newTimes
"""


def main(argv=None):
    parser = argparse.ArgumentParser(prog="resume.sh", usage=USAGE, add_help=False)
    parser.add_argument("case", nargs="?")
    parser.add_argument("-check", action="store_true")
    parser.add_argument("-serial", action="store_true")
    parser.add_argument("-parallel", action="store_true")
    parser.add_argument("-decompose", action="store_true")
    parser.add_argument("-decomposeParDict")
    parser.add_argument("-reconstruct", action="store_true")
    parser.add_argument("-h", "-help", "--help", action="store_true", dest="help")
    args = parser.parse_args(argv)
    if args.help:
        print(USAGE)
        return 0
    if not args.case:
        parser.error("give the case")
    modes = [m for m in ("serial", "parallel", "decompose") if getattr(args, m)]
    if len(modes) > 1:
        parser.error("-serial, -parallel and -decompose exclude each other")
    if args.decomposeParDict and not args.decompose:
        parser.error("-decomposeParDict goes with -decompose")
    try:
        resume(args.case, modes[0] if modes else None, args.decomposeParDict,
               args.reconstruct, args.check)
    except ResumeError as err:
        print("resume.sh: %s" % err, file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
