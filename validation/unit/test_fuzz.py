"""Seeded fuzz of the calculator cohesiveCollide and of the dictionary
(issue 28, part 5).

Random coefficient dictionaries (every keyword of cohesiveHardSphereCoeffs,
of each cohesion law's Coeffs, of walls and its patch overrides, and the
particles' constantProperties) and random particle states: radius ratios
1e-3 to 1e3, speeds 1e-9 to 1e3 m/s, head-on, oblique, near-grazing (1e-12
to 1e-3 rad off the tangent plane) and exactly grazing contacts, spins whose
surface speed is 10 to 1e6 times the translational speed; wall hits likewise.
Each case must give EITHER a clear error (exit status 1, a FatalIOError or
FatalError that names the keyword or the input at fault; no signal, no
sigFpe, no stack trace) OR a finite result that keeps what the law keeps:

- linear momentum (pairs) to TOL_MOMENTUM of the largest |m U| before and
  after (an agglomerate's M U against the pair's m1 U1 + m2 U2);
- kinetic energy (translation and rotation, I = (2/5) m r^2) never rises by
  more than TOL_ENERGY of it; an agglomerate's rotation counts with the
  law's own inertia (cohesiveHardSphereLaw.C, agglomerate(): Eq. 26's
  scalar across the tie-line for `paper`, the dumbbell tensor for
  `tensor`). The documented exception is the paper's law as printed: a
  cohesive impulse above m* (1 + e) n.G leaves the pair approaching faster
  than it came (law.md, "Slow approaches rebound fast"), which a bounce
  keeps with `agglomeration off`, and with hamakerContact after a sliding
  pair's repeats (at a wall too). There only the normal relative motion may
  gain: the energy of the rest (the centre of mass, the tangential relative
  motion, the spins) never rises;
- angular momentum about the contact point (bounces; smooth walls) to
  TOL_ANGULAR of its terms; an agglomerate's spin times the law's inertia is
  the pair's angular momentum about the centre of mass (Eqs. 23, 27). That
  a rigid dumbbell of Eq. 26's scalar inertia would carry it is not asserted
  (along the tie-line it does not, by design);
- never a NaN, a crash or a hang (each call has a timeout, CALL_TIMEOUT).

Round-off is measured against the terms it comes from. Where the law's own
exchanges were far larger than what it prints (an agglomerate formed after
repeats; a particle that a wall holds, whose exchange left it approaching by
up to Jn,c/m) the scale includes the impulses exchanged, |Jna| + |Jnc| +
|Jt|.

Pairs and hits are batched, many to a call; an entry that stops a call (a
bad pair or hit, placed last; an exactly grazing pair that the calculator
refuses as not approaching) is checked, and the call run on from the next
entry. A bad dictionary needs a call of its own (about 0.1 s, the
calculator's start), so there are fewer of those; the calls run on two
cores. On failure each case is named by the calculator input that
reproduces it (a wall hit with the hits before it in its call: the rough
walls' tilts are one stream); on success nothing is printed.

The defects the fuzz found and that are mended have tests of their own at
the end of the module, with their smallest reproducing inputs: a dictionary
where a scalar or word belongs, walls, constantProperties, patches or a
patch override that are not dictionaries, a rough wall's capture with
deposition off (which gave the particle energy), the calculator's unknown
entries. Those left are kept out of the draws and are expected failures
(xfail, strict) with their reproducers: a number beyond the double range
(sigFpe in OpenFOAM's parser); the round-off of the repeats in an
agglomerate (scaled as above); and the paper's documented energy gain. The
valid draws span the whole ranges the readers accept, their ends included
(E and youngsModulus 1e3 to 1e13 Pa, A 0 or 1e-25 to 1e-16 J, Dc 1e-11 to
1e-8 m, Ct 0.01 to 100, Jnc 0 to 1 N s); the coefficients of extreme
magnitude that overflowed the laws before those ranges are named errors.
"""
import concurrent.futures
import copy
import json
import math
import os
import re
import subprocess
import tempfile

import numpy as np
import pytest

from cohesivehs import calculator as cc

SEED = 2028_5

# The readers' closed ranges (lower, included, upper, included): doc/dictionary.md
A = (1e-25, True, 1e-16, True)       # or 0
E = (1e3, True, 1e13, True)          # and the particles' youngsModulus
DC = (1e-11, True, 1e-8, True)
CT = (1e-2, True, 1e2, True)
JNC = (0.0, True, 1.0, True)

# Tolerances (relative, see the module's docstring)
TOL_MOMENTUM = 1e-12
TOL_ENERGY = 1e-12
TOL_ANGULAR = 1e-12
TOL_GEOMETRY = 1e-12        # the agglomerate's diameter and centre
TOL_SEPARATION = 1e-12      # a bounce leaves the pair (the wall) not approaching

CALL_TIMEOUT = 60.0         # [s] per calculator call; a call takes ~0.1 s
WORKERS = 2

# How many of each kind (a few thousand cases in all)
N_PAIR_DICTS = 40           # valid dictionaries with pairs ...
PAIRS_PER_DICT = 75         # ... of these many pairs each
N_WALL_DICTS = 30           # valid dictionaries with walls ...
HITS_PER_DICT = 40          # ... of these many wall hits each
BAD_ENTRIES_PER_DICT = 1    # bad pair entries / wall hits among them
N_BAD_DICTS = 200           # dictionaries with one bad coefficient: a call each

LAWS = ("none", "hamakerContact", "hertzDMT", "hertzJKR", "constantImpulse")
# The laws whose e must be positive (no finite damping gives e = 0), and
# those with E and nu
TABULATED = ("hertzDMT", "hertzJKR")
ELASTIC = ("hamakerContact",) + TABULATED
LAW_KEYS = {
    "hamakerContact": ("A", "E", "nu", "Dc", "Ct"),
    "hertzDMT": ("A", "E", "nu", "Dc"),
    "hertzJKR": ("A", "E", "nu", "Dc"),
    "constantImpulse": ("Jnc",),
}
SWITCHES = ("on", "off", "yes", "no", "true", "false")
ON = ("on", "yes", "true")
PATCHES = ("lowerWall", "upperWall")

CRASH_MARKS = ("sigFpe", "sigSegv", "Segmentation", "printStack", "stack trace",
               "Floating point exception", "FOAM aborting", "terminate called", "Aborted")

# Kinds of contact and their shares of the draws: exactly grazing ones that
# the calculator refuses (n.G0 = 0 to round-off) cost a call each
KINDS = ("oblique", "head-on", "near-grazing", "grazing", "spin")
KIND_SHARES = (0.34, 0.15, 0.2, 0.01, 0.3)


# ----------------------------------------------------------------- drawing

def lu(rng, lo, hi):
    """Log-uniform in [lo, hi]."""
    return float(10 ** rng.uniform(math.log10(lo), math.log10(hi)))


def pick(rng, seq):
    return seq[int(rng.integers(len(seq)))]


def draw_restitution(rng, positive):
    u = rng.random()
    if u < 0.15:
        return 1.0
    if u < 0.3:
        return lu(rng, 1e-9, 1e-3) if positive else 0.0
    if u < 0.4:
        return lu(rng, 1e-6, 0.1)
    return float(rng.uniform(0.01, 1))


def draw_friction(rng):
    u = rng.random()
    if u < 0.2:
        return 0.0
    if u < 0.8:
        return float(rng.uniform(0, 1))
    return lu(rng, 1e-6, 1e3)


def draw_poisson(rng):
    u = rng.random()
    if u < 0.1:
        return -1 + 1e-9
    if u < 0.2:
        return 0.5 - 1e-9
    return float(rng.uniform(-0.99, 0.49))


def within(rng, bounds):
    """Log-uniform within a closed range, its ends a fifth of the draws."""
    lo, _, hi, _ = bounds
    u = rng.random()
    return lo if u < 0.1 else hi if u < 0.2 else lu(rng, lo, hi)


def draw_law_coeffs(rng, law):
    """A valid <law>Coeffs (None for none), across the whole range that the
    readers accept."""
    if law == "none":
        return None
    if law == "constantImpulse":
        return {"Jnc": 0.0 if rng.random() < 0.1 else within(rng, (1e-22,) + JNC[1:])}
    c = {"A": 0.0 if rng.random() < 0.1 else within(rng, A),
         "E": within(rng, E), "nu": draw_poisson(rng)}
    if rng.random() < 0.5:
        c["Dc"] = within(rng, DC)
    if law == "hamakerContact" and rng.random() < 0.5:
        c["Ct"] = within(rng, CT)
    if law in TABULATED and rng.random() < 0.5:
        c["attractionTail"] = pick(rng, SWITCHES)
    return c


def add_law(rng, d, law):
    """cohesion and its Coeffs into d, with others' Coeffs standing by."""
    d["cohesion"] = law
    if law != "none":
        d[law + "Coeffs"] = draw_law_coeffs(rng, law)
    for other in LAW_KEYS:
        if other != law and rng.random() < 0.25:
            d[other + "Coeffs"] = draw_law_coeffs(rng, other)


def draw_wall_override(rng, walls):
    """A patch override: some of the walls' keywords, valid."""
    over = {}
    if rng.random() < 0.5:
        law = pick(rng, LAWS)
        over["cohesion"] = law
        if law != "none":
            over[law + "Coeffs"] = draw_law_coeffs(rng, law)
    law = over.get("cohesion", walls["cohesion"])
    if rng.random() < 0.5:
        over["e"] = draw_restitution(rng, law in TABULATED)
    elif law in TABULATED and walls["e"] == 0:
        over["e"] = 0.5
    if rng.random() < 0.4:
        over["f"] = draw_friction(rng)
    if rng.random() < 0.3:
        over["deposition"] = pick(rng, SWITCHES)
    if rng.random() < 0.3:
        over["roughness"] = float(rng.uniform(0, 20)) if "seed" in walls else 0.0
    return over


def draw_walls(rng):
    law = pick(rng, LAWS)
    w = {"e": draw_restitution(rng, law in TABULATED), "f": draw_friction(rng)}
    add_law(rng, w, law)
    w["deposition"] = pick(rng, SWITCHES)
    u = rng.random()
    w["roughness"] = 0.0 if u < 0.5 else (90.0 if u < 0.55 else float(rng.uniform(0, 30)))
    if w["roughness"] > 0 or rng.random() < 0.2:
        w["seed"] = str(int(rng.integers(-2**31, 2**31)))     # a label
    if rng.random() < 0.4:
        w["patches"] = {name: draw_wall_override(rng, w)
                        for name in PATCHES[:int(rng.integers(1, 3))]}
    return w


def draw_coeffs(rng, walls=False):
    law = pick(rng, LAWS)
    c = {"e": draw_restitution(rng, law in TABULATED), "f": draw_friction(rng),
         "tangentialCriterion": pick(rng, ("paper", "none")),
         "agglomerateInertia": pick(rng, ("paper", "tensor")),
         "agglomeration": pick(rng, SWITCHES)}
    add_law(rng, c, law)
    if rng.random() < 0.1:
        c["writePrecision"] = str(int(rng.integers(3, 18)))
    if walls:
        c["walls"] = draw_walls(rng)
    return c


def draw_material(rng, coeffs):
    """The particles' constantProperties: the pair law's E and nu if it has
    them (the wall law requires the same), else any."""
    law = coeffs[coeffs["cohesion"] + "Coeffs"] if coeffs["cohesion"] in ELASTIC else {}
    return {"youngsModulus": law.get("E", within(rng, E)),
            "poissonsRatio": law.get("nu", draw_poisson(rng))}


def unit(rng):
    v = rng.normal(size=3)
    return v / np.linalg.norm(v)


def axis(rng):
    n = np.zeros(3)
    n[int(rng.integers(3))] = pick(rng, (-1.0, 1.0))
    return n


def perpendicular(rng, n):
    t = np.cross(n, unit(rng))
    t = t / np.linalg.norm(t)
    if np.count_nonzero(n) == 1:
        t[np.nonzero(n)[0][0]] = 0.0        # exactly perpendicular to an axis
        t = t / np.linalg.norm(t)
    return t


def draw_direction(rng, kind):
    """(normal, unit relative velocity) for a kind of contact."""
    n = axis(rng) if kind == "grazing" and rng.random() < 0.5 else unit(rng)
    t = perpendicular(rng, n)
    if kind == "head-on":
        return n, n.copy()
    if kind == "near-grazing":
        delta = lu(rng, 1e-12, 1e-3)        # angle from the tangent plane [rad]
        return n, math.sin(delta) * n + math.cos(delta) * t
    if kind == "grazing":
        return n, t
    theta = math.acos(rng.uniform(0.02, 1))
    return n, math.cos(theta) * n + math.sin(theta) * t


def draw_spin(rng, kind, r, speed):
    if kind == "spin" or rng.random() < 0.15:
        return unit(rng) * speed * lu(rng, 10, 1e6) / r     # surface speed >> speed
    if rng.random() < 0.5:
        return np.zeros(3)
    return unit(rng) * speed * lu(rng, 1e-3, 1) / r


def draw_pair(rng, kind):
    mean = lu(rng, 1e-6, 1e-3)
    ratio = lu(rng, 1e-3, 1e3)                   # r1/r2
    d1, d2 = mean * math.sqrt(ratio), mean / math.sqrt(ratio)
    n, g = draw_direction(rng, kind)
    speed = lu(rng, 1e-9, 1e3)
    U2 = unit(rng) * lu(rng, 1e-9, 1e3) if rng.random() < 0.7 else np.zeros(3)
    U1 = U2 + speed * g
    return cc.pair_at_contact(
        d1, d2, n, U1, U2,
        omega1=draw_spin(rng, kind, d1 / 2, speed), omega2=draw_spin(rng, kind, d2 / 2, speed),
        rho1=lu(rng, 100, 2e4), rho2=lu(rng, 100, 2e4),
        x1=unit(rng) * (d1 + d2) * rng.random())


def draw_hit(rng, kind, walls):
    d = lu(rng, 3e-8, 3e-2)
    n, g = draw_direction(rng, kind)
    speed = lu(rng, 1e-9, 1e3)
    patch = None
    if "patches" in walls and rng.random() < 0.6:
        patch = pick(rng, PATCHES + ("noSuchPatch",))
    return cc.wall_hit(d, n, speed * g, draw_spin(rng, kind, d / 2, speed),
                       rho=lu(rng, 100, 2e4), patch=patch)


# Bad entries of a pair or wall hit: (entry, (the key the error must name
# or None, fragments it must hold))

def bad_pair(rng, p):
    p = copy.deepcopy(p)
    what = pick(rng, ("size", "missing", "type", "contact", "receding"))
    if what == "size":
        key = pick(rng, ("d1", "d2", "rho1", "rho2"))
        p[key] = pick(rng, (0.0, -p[key]))
        return p, (key, ["outside the allowed range", "pairs/"])
    if what == "missing":
        key = pick(rng, tuple(p))
        del p[key]
        return p, (key, ["not found", "pairs/"])
    if what == "type":
        key = pick(rng, tuple(p))
        p[key] = pick(rng, ("abc", "(1 2)", "(1 2 3 4)", "1 2") if key[0] in "xUo"
                      else ("abc", "(1 2 3)", "1 2", ""))
        return p, (key, [])
    if what == "contact":
        p["x2"] = p["x1"] + (p["x2"] - p["x1"]) * (1 + pick(rng, (2e-6, -2e-6, 1e-3, 1.0)))
        return p, (None, ["pairs[", "not in contact"])
    p["U1"], p["U2"] = p["U2"], p["U1"]
    return p, (None, ["pairs[", "not approaching"])


def bad_hit(rng, h):
    h = copy.deepcopy(h)
    what = pick(rng, ("size", "missing", "type", "normal", "receding"))
    if what == "size":
        key = pick(rng, ("d", "rho"))
        h[key] = pick(rng, (0.0, -h[key]))
        return h, (key, ["outside the allowed range", "wallHits/"])
    if what == "missing":
        key = pick(rng, ("d", "rho", "U", "omega", "n"))
        del h[key]
        return h, (key, ["not found", "wallHits/"])
    if what == "type":
        key = pick(rng, tuple(h))
        h[key] = pick(rng, ("(1 2)", "(a b)") if key == "patch" else
                      ("abc", "(1 2)", "1 2") if key in ("U", "omega", "n") else ("abc", "(1 2 3)"))
        return h, (key, [])
    if what == "normal":
        h["n"] = np.zeros(3)
        return h, (None, ["wallHits[", "must not be zero"])
    h["n"] = -h["n"]
    return h, (None, ["wallHits[", "does not approach"])


# ------------------------------------------------------------ the calculator

def input_text(coeffs, material, pairs=(), wallHits=()):
    return cc.dictionary_text(coeffs, pairs, wallHits, material)


def call(text):
    """(returncode or None on a timeout, stdout, stderr) of one calculator run
    on a dictionary file's text; FOAM_SIGFPE on, as in the cloud's solvers."""
    with tempfile.TemporaryDirectory() as tmp:
        env = dict(os.environ, FOAM_SIGFPE="true", PWD=tmp)
        path = os.path.join(tmp, "input.dict")
        with open(path, "w") as fh:
            fh.write(text)
        try:
            proc = subprocess.run([cc.executable(), path], cwd=tmp, env=env,
                                  capture_output=True, text=True, timeout=CALL_TIMEOUT)
        except subprocess.TimeoutExpired as exc:
            out = exc.stdout or ""
            return None, out if isinstance(out, str) else out.decode(), "timed out"
    return proc.returncode, proc.stdout, proc.stderr


_NONFINITE = re.compile(r"(?<![\w\"])(-?)(nan|inf)(?![\w\"])", re.IGNORECASE)


def results_of(stdout):
    """The JSON lines, nan and inf read as such (json knows neither as %g
    prints them); a line that does not parse is kept as {'unparsed': line}."""
    out = []
    for line in stdout.splitlines():
        if not line.startswith("{"):
            continue
        fixed = _NONFINITE.sub(lambda m: m.group(1) + ("NaN" if m.group(2).lower() == "nan"
                                                       else "Infinity"), line)
        try:
            r = json.loads(fixed)
        except ValueError:
            r = {"unparsed": line}
        for key in ("U1", "U2", "omega1", "omega2", "x", "U", "omega", "nWall"):
            if key in r:
                r[key] = np.array(r[key], float)
        out.append(r)
    return out


def error_problem(rc, stderr):
    """What is wrong with a stop that should be a clear error (None: nothing)."""
    if rc is None:
        return "hang: no end within %g s" % CALL_TIMEOUT
    if rc < 0:
        return "killed by signal %d" % -rc
    if rc != 1:
        return "exit status %d, not 1" % rc
    if "FOAM FATAL" not in stderr:
        return "exit 1 without a FatalError/FatalIOError"
    marks = [m for m in CRASH_MARKS if m in stderr]
    if marks:
        return "a crash, not a clear error (%s)" % ", ".join(marks)
    return None


def flat(text):
    return " ".join(text.split())


def names(msg, key):
    """Whether an error message names the keyword or entry key."""
    k = re.escape(key)
    return re.search(r"'%s'|\.%s (at|from) line|(^|[ (\"/])%s = |sub-dictionary %s |"
                     r"a %s dictionary" % (k, k, k, k, k), msg) is not None


def run_batch(coeffs, material, entries, field):
    """Run entries (pairs or wall hits) in as few calls as the errors allow:
    a list, per entry, of ('result', r, start) or ('error', rc, stderr,
    start), start the first entry of its call (the rough walls' tilts are
    one stream over a call's hits)."""
    outcomes = [None] * len(entries)
    start = 0
    while start < len(entries):
        rest = entries[start:]
        text = input_text(coeffs, material, **{field: rest})
        rc, out, err = call(text)
        results = results_of(out)
        for i, r in enumerate(results[:len(rest)]):
            outcomes[start + i] = ("result", r, start)
        k = start + len(results)
        if rc == 0 and len(results) == len(rest):
            break
        if rc == 0:
            err = "exit 0 with %d results for %d entries" % (len(results), len(rest))
            rc = 0
        if k >= len(entries):
            outcomes[-1] = ("error", rc, err, start)
            break
        outcomes[k] = ("error", rc, err, start)
        start = k + 1
    return outcomes


def parallel(fn, items):
    with concurrent.futures.ThreadPoolExecutor(WORKERS) as pool:
        return list(pool.map(fn, items))


# ------------------------------------------------------------------ checks

def mass(d, rho):
    return rho * math.pi * (d * d * d) / 6


def norm(v):
    return float(np.linalg.norm(v))


def finite(r):
    for key, value in r.items():
        if isinstance(value, np.ndarray) and not np.all(np.isfinite(value)):
            return False
        if isinstance(value, float) and not math.isfinite(value):
            return False
    return True


def law_energy_gain_possible(law, agglomeration_on, repeats):
    """The paper's law as printed: Jn,c > m* (1 + e) n.G leaves the pair
    approaching faster than it came; a bounce keeps that with agglomeration
    off, and with hamakerContact (whose Jn,c grows as n.G falls) after a
    sliding pair's repeats. hertzDMT's and hertzJKR's Jn,c is at most m* (1 + e) n.G0,
    and constantImpulse's repeats always end captured."""
    if law == "hamakerContact":
        return not agglomeration_on or repeats > 0
    return law == "constantImpulse" and not agglomeration_on


def check_pair(coeffs, p, r, stats):
    """Problems of one pair's result (an empty list: none)."""
    if "unparsed" in r:
        return ["output line does not parse: %s" % r["unparsed"]]
    if not finite(r):
        return ["a result that is not finite: %s" % r]
    bad = []
    on = coeffs["agglomeration"] in ON
    if r["outcome"] not in ("bounce", "agglomerate") or r["regime"] not in ("slide", "stick"):
        bad.append("outcome %s, regime %s" % (r["outcome"], r["regime"]))
    if not (r["Jna"] <= 0 <= r["Jnc"] and r["Jt"] <= 0 <= r["tc"]):
        bad.append("impulse signs: Jna %g Jnc %g Jt %g tc %g"
                   % (r["Jna"], r["Jnc"], r["Jt"], r["tc"]))
    if not 0 <= r["repeats"] <= 100 or (not on and r["repeats"]):
        bad.append("repeats %s" % r["repeats"])

    m1, m2 = mass(p["d1"], p["rho1"]), mass(p["d2"], p["rho2"])
    r1, r2 = p["d1"] / 2, p["d2"] / 2
    I1, I2 = 0.4 * m1 * r1 * r1, 0.4 * m2 * r2 * r2
    n = (p["x2"] - p["x1"]) / norm(p["x2"] - p["x1"])
    U1, U2, w1, w2 = p["U1"], p["U2"], p["omega1"], p["omega2"]
    M, mEff = m1 + m2, m1 * m2 / (m1 + m2)
    P0 = m1 * U1 + m2 * U2
    E0 = 0.5 * (m1 * U1 @ U1 + m2 * U2 @ U2 + I1 * w1 @ w1 + I2 * w2 @ w2)
    nG0 = n @ (U1 - U2)

    def rest(Ua, Ub, wa, wb):
        """The kinetic energy besides the normal relative motion's: of the
        centre of mass, the tangential relative motion and the spins."""
        Ucm = (m1 * Ua + m2 * Ub) / M
        Gt = (Ua - Ub) - (n @ (Ua - Ub)) * n
        return 0.5 * (M * Ucm @ Ucm + mEff * Gt @ Gt + I1 * wa @ wa + I2 * wb @ wb)

    if r["outcome"] == "agglomerate":
        if not on:
            bad.append("an agglomerate with agglomeration off")
        U, w = r["U"], r["omega"]
        P1 = M * U
        scale = max(norm(m1 * U1), norm(m2 * U2), norm(P1))
        Escale, Lextra = E0, 0.0
        if r["repeats"] > 0:
            # The law forms the agglomerate from the state after the repeats,
            # whose internal impulses (Jn,c up to 1e12 times m* n.G0 here)
            # leave their round-off in it: the scale of those impulses
            # (test_fuzz_agglomerate_after_repeats_keeps_their_round_off)
            J = abs(r["Jna"]) + abs(r["Jnc"]) + abs(r["Jt"])
            scale = max(scale, J)
            vmax = max(norm(U1), norm(U2), norm(U), (r1 + r2) * norm(w),
                       r1 * norm(w1), r2 * norm(w2))
            Escale = E0 + vmax * J
            Lextra = (r1 + r2) * J
            stats["agglomerate after repeats"] += 1
            if norm(P1 - P0) > TOL_MOMENTUM * max(norm(m1 * U1), norm(m2 * U2), norm(P1)):
                stats["agglomerate after repeats, momentum beyond the strict 1e-12"] += 1
        if norm(P1 - P0) > TOL_MOMENTUM * scale:
            bad.append("momentum: M U - (m1 U1 + m2 U2) = %s, %.3g of %.3g"
                       % (P1 - P0, norm(P1 - P0) / scale, scale))
        if abs(r["d"] ** 3 - (p["d1"] ** 3 + p["d2"] ** 3)) > TOL_GEOMETRY * r["d"] ** 3:
            bad.append("volume: d^3 = %r, d1^3 + d2^3 = %r"
                       % (r["d"] ** 3, p["d1"] ** 3 + p["d2"] ** 3))
        xc = (m1 * p["x1"] + m2 * p["x2"]) / M
        if norm(r["x"] - xc) > TOL_GEOMETRY * (r1 + r2 + norm(xc)):
            bad.append("centre %s, centre of mass %s" % (r["x"], xc))
        # Eq. 26 (paper) or the dumbbell tensor (tensor): the law's inertia
        Iacross = I1 + I2 + mEff * (r1 + r2) ** 2
        Iw = Iacross * w
        if coeffs["agglomerateInertia"] == "tensor":
            Iw = Iw + (I1 + I2 - Iacross) * (n @ w) * n
        E1 = 0.5 * (M * U @ U + w @ Iw)
        if E1 > E0 + TOL_ENERGY * Escale:
            bad.append("kinetic energy gained: %.17g -> %.17g (%.3g)" % (E0, E1, E1 / E0 - 1))
        # Eq. 23 with Eq. 27: the law's inertia times the spin is the pair's
        # angular momentum about the centre of mass
        L0 = (np.cross(p["x1"] - xc, m1 * U1) + I1 * w1
              + np.cross(p["x2"] - xc, m2 * U2) + I2 * w2)
        Lscale = ((r1 + r2) * max(norm(m1 * U1), norm(m2 * U2)) + I1 * norm(w1) + I2 * norm(w2)
                  + Lextra)
        if norm(Iw - L0) > TOL_ANGULAR * Lscale:
            bad.append("I_law omega - L_com = %s, %.3g of %.3g" % (Iw - L0, norm(Iw - L0) / Lscale,
                                                                   Lscale))
        stats["agglomerate"] += 1
        return bad

    V1, V2, v1, v2 = r["U1"], r["U2"], r["omega1"], r["omega2"]
    P1 = m1 * V1 + m2 * V2
    scale = max(norm(m1 * U1), norm(m2 * U2), norm(m1 * V1), norm(m2 * V2))
    if norm(P1 - P0) > TOL_MOMENTUM * scale:
        bad.append("momentum: change %s, %.3g of %.3g" % (P1 - P0, norm(P1 - P0) / scale, scale))

    E1 = 0.5 * (m1 * V1 @ V1 + m2 * V2 @ V2 + I1 * v1 @ v1 + I2 * v2 @ v2)
    nG1 = n @ (V1 - V2)
    # The energy besides the normal relative motion's never rises (to the
    # round-off of the larger energy: after a documented gain E1 >> E0)
    rest0, rest1 = rest(U1, U2, w1, w2), rest(V1, V2, v1, v2)
    if rest1 > rest0 + TOL_ENERGY * max(E0, E1):
        bad.append("energy besides the normal relative motion gained: %.17g -> %.17g (%.3g of E0)"
                   % (rest0, rest1, (rest1 - rest0) / E0))
    if E1 > E0 * (1 + TOL_ENERGY):
        if law_energy_gain_possible(coeffs["cohesion"], on, r["repeats"]):
            stats["documented energy gain"] += 1
            if not on and not r["Jnc"] > mEff * (1 + coeffs["e"]) * nG0 * (1 - 1e-12):
                bad.append("energy gained with Jnc %r <= m* (1 + e) n.G0 = %r"
                           % (r["Jnc"], mEff * (1 + coeffs["e"]) * nG0))
        else:
            bad.append("kinetic energy gained: %.17g -> %.17g (%.3g)" % (E0, E1, E1 / E0 - 1))

    # Angular momentum about the contact point (x1 + r1 n = x2 - r2 n)
    def Lc(Ua, Ub, wa, wb):
        return I1 * wa + I2 * wb + np.cross(-r1 * n, m1 * Ua) + np.cross(r2 * n, m2 * Ub)

    L0, L1 = Lc(U1, U2, w1, w2), Lc(V1, V2, v1, v2)
    Lscale = ((r1 + r2) * scale + max(I1 * norm(w1), I2 * norm(w2), I1 * norm(v1), I2 * norm(v2)))
    if norm(L1 - L0) > TOL_ANGULAR * Lscale:
        bad.append("angular momentum about the contact point: change %s, %.3g of %.3g"
                   % (L1 - L0, norm(L1 - L0) / Lscale, Lscale))

    # A bounce separates (with agglomeration off a captured pair may not)
    if on:
        vscale = max(norm(U1), norm(U2), norm(V1), norm(V2))
        if nG1 > TOL_SEPARATION * vscale:
            bad.append("a bounce still approaching: n.G = %.3g m/s" % nG1)
    stats["bounce"] += 1
    return bad


def merged(base, over):
    out = copy.deepcopy(base)
    for key, value in over.items():
        if isinstance(value, dict) and isinstance(out.get(key), dict):
            out[key] = merged(out[key], value)
        else:
            out[key] = copy.deepcopy(value)
    return out


def wall_coeffs_for(walls, patch):
    """The walls' coefficients a hit of that patch gets (coeffsFor)."""
    w = {k: v for k, v in walls.items() if k != "patches"}
    over = walls.get("patches", {}).get(patch)
    return merged(w, over) if isinstance(over, dict) else w


def check_hit(coeffs, h, r, stats):
    """Problems of one wall hit's result (an empty list: none)."""
    if "unparsed" in r:
        return ["output line does not parse: %s" % r["unparsed"]]
    if not finite(r):
        return ["a result that is not finite: %s" % r]
    bad = []
    w = wall_coeffs_for(coeffs["walls"], h.get("patch"))
    if r["outcome"] not in ("bounce", "captured") or r["regime"] not in ("slide", "stick"):
        bad.append("outcome %s, regime %s" % (r["outcome"], r["regime"]))
    if not (r["Jna"] <= 0 <= r["Jnc"] and r["Jt"] <= 0 <= r["tc"] and r["repeats"] >= 0):
        bad.append("impulse signs or repeats: %s" % r)
    m, rad = mass(h["d"], h["rho"]), h["d"] / 2
    I = 0.4 * m * rad * rad
    n = h["n"] / norm(h["n"])
    U, w0, V, w1 = h["U"], h["omega"], r["U"], r["omega"]
    E0 = 0.5 * (m * U @ U + I * w0 @ w0)
    E1 = 0.5 * (m * V @ V + I * w1 @ w1)
    smooth = float(w["roughness"]) == 0
    captured = r["outcome"] == "captured"
    deposit = captured and w["deposition"] in ON
    # A captured particle that the wall holds (deposition off) has lost the
    # approach that its exchange left, which may have been far faster than
    # it came: the round-off of that exchange, J/m, is in what is left
    J = abs(r["Jna"]) + abs(r["Jnc"]) + abs(r["Jt"])
    vscale = max(norm(U), norm(V), J / m)
    Etol = TOL_ENERGY * (max(E0, E1) + max(norm(U), norm(V), rad * norm(w1)) * J)
    if not deposit and n @ V > TOL_SEPARATION * vscale:
        bad.append("leaves approaching the wall: n.U = %.3g m/s" % (n @ V))
    if smooth and not deposit:
        if n @ r["nWall"] < 1 - 1e-15:
            bad.append("nWall %s of a smooth wall of normal %s" % (r["nWall"], n))

        def rest(Ua, wa):
            Ut = Ua - (n @ Ua) * n
            return 0.5 * (m * Ut @ Ut + I * wa @ wa)

        rest0, rest1 = rest(U, w0), rest(V, w1)
        if rest1 > rest0 + Etol:
            bad.append("energy besides the normal motion gained: %.17g -> %.17g (%.3g of E0)"
                       % (rest0, rest1, (rest1 - rest0) / E0))
    if smooth:
        # Angular momentum about the contact point x + r n (a deposit: the
        # exchange's state, before it is fixed)
        L0 = I * w0 + np.cross(-rad * n, m * U)
        L1 = I * w1 + np.cross(-rad * n, m * V)
        Lscale = rad * m * vscale + I * max(norm(w0), norm(w1))
        if norm(L1 - L0) > TOL_ANGULAR * Lscale:
            bad.append("angular momentum about the contact point: change %s, %.3g of %.3g"
                       % (L1 - L0, norm(L1 - L0) / Lscale, Lscale))
    if not deposit and E1 > E0 + Etol:
        if w["cohesion"] == "hamakerContact" and r["repeats"] > 0 and not captured:
            stats["documented energy gain"] += 1
        else:
            bad.append("kinetic energy gained: %.17g -> %.17g (%.3g)" % (E0, E1, E1 / E0 - 1))
    stats["deposit" if deposit else r["outcome"]] += 1
    return bad


# -------------------------------------------------------- bad dictionaries

# Keyword specs, each ending in whether it is required: ("scalar", lo, lo
# included, hi, hi included, required), ("word", choices, required),
# ("switch", required), ("label", required), ("dict", required)
INF = math.inf


def scalar(lo, lo_in, hi=INF, hi_in=False, required=True, zero=False):
    """A scalar keyword's range; zero: 0 is allowed beside it."""
    return ("scalar", lo, lo_in, hi, hi_in, zero, required)


A_RANGE = scalar(*A, zero=True)
E_RANGE = scalar(*E)
DC_RANGE = scalar(*DC, required=False)
LAW_SPECS = {
    "hamakerContact": {"A": A_RANGE, "E": E_RANGE, "nu": scalar(-1, False, 0.5),
                       "Dc": DC_RANGE, "Ct": scalar(*CT, required=False)},
    "hertzDMT": {"A": A_RANGE, "E": E_RANGE, "nu": scalar(-1, False, 0.5), "Dc": DC_RANGE,
                 "attractionTail": ("switch", False)},
    "hertzJKR": {"A": A_RANGE, "E": E_RANGE, "nu": scalar(-1, False, 0.5), "Dc": DC_RANGE,
                 "attractionTail": ("switch", False)},
    "constantImpulse": {"Jnc": scalar(*JNC)},
}
TYPOS = ("ee", "F", "Ctt", "roughnes", "tangentialcriterion", "cohesionModel", "agglomerate",
         "nu1", "Jn", "seeds", "deposit", "Hamaker", "youngsModulus", "walls2", "DC")


def sites(doc, hit_patch):
    """Every keyword that the calculator reads for this document, with its
    spec: [(path, spec)]; and the dictionaries whose keys are checked."""
    C = ("cohesiveHardSphereCoeffs",)
    c = doc[C[0]]
    out = [(C + ("e",), scalar(0, c["cohesion"] not in TABULATED, 1, True)),
           (C + ("f",), scalar(0, True)),
           (C + ("tangentialCriterion",), ("word", ("paper", "none"), True)),
           (C + ("agglomerateInertia",), ("word", ("paper", "tensor"), True)),
           (C + ("agglomeration",), ("switch", True)),
           (C + ("cohesion",), ("word", LAWS, True))]
    checked = [C]

    def law_sites(where, law, required=True):
        if law == "none":
            return
        out.append((where + (law + "Coeffs",), ("dict", required)))
        checked.append(where + (law + "Coeffs",))
        for key, spec in LAW_SPECS[law].items():
            out.append((where + (law + "Coeffs", key), spec[:-1] + (spec[-1] and required,)))

    law_sites(C, c["cohesion"])
    if "walls" in c:
        W = C + ("walls",)
        walls = c["walls"]
        out.append((W, ("dict", True)))
        checked.append(W)
        eff = wall_coeffs_for(walls, hit_patch)
        # every hit but the first takes walls' own coefficients
        spec = {"e": scalar(0, walls["cohesion"] not in TABULATED, 1, True), "f": scalar(0, True),
                "cohesion": ("word", LAWS, True), "deposition": ("switch", True),
                "roughness": scalar(0, True, 90, True)}
        for k in spec:
            out.append((W + (k,), spec[k]))
        law_sites(W, walls["cohesion"])
        over = walls.get("patches", {}).get(hit_patch) if hit_patch else None
        rough = float(walls["roughness"]) > 0 or float(eff["roughness"]) > 0
        if "seed" in walls or rough:
            out.append((W + ("seed",), ("label", rough)))
        for name in walls.get("patches", {}):
            checked.append(W + ("patches", name))
        if over is not None:
            # an override's keywords may be left out: walls' own stand in
            P = W + ("patches", hit_patch)
            ospec = dict(spec, e=scalar(0, eff["cohesion"] not in TABULATED, 1, True, False),
                         f=scalar(0, True, required=False),
                         cohesion=("word", LAWS, False), deposition=("switch", False),
                         roughness=scalar(0, True, 90, True, False))
            for k in over:
                if k in ospec:
                    out.append((P + (k,), ospec[k]))
            if "cohesion" in over:
                law_sites(P, over["cohesion"], required=False)
        out.append((("constantProperties",), ("dict", True)))
        if eff["cohesion"] in ELASTIC:
            out.append((("constantProperties", "youngsModulus"), E_RANGE))
            out.append((("constantProperties", "poissonsRatio"), scalar(-1, False, 0.5)))
    return out, checked


def outside(rng, spec):
    """A value outside a scalar spec's range (never below 1e-250 in
    magnitude: OpenFOAM reads those as 0)."""
    _, lo, lo_in, hi, hi_in, zero, _ = spec
    choices = []
    for b, inc, sign in ((lo, lo_in, -1), (hi, hi_in, 1)):
        if b == INF:
            continue
        step = abs(b) if b != 0 else 1.0
        choices += [b + sign * step * lu(rng, 1e-12, 1e-3), b + sign * step * lu(rng, 1, 1e30)]
        if b > 0 and sign < 0:
            choices.append(b * lu(rng, 1e-30, 1e-3))    # between 0 and the range
        if not inc:
            choices.append(float(b))
    if zero:
        choices = [c for c in choices if c != 0]
    return pick(rng, choices)


def at(doc, path):
    d = doc
    for key in path:
        d = d[key]
    return d


# The keywords the bad dictionaries take in turn (where the document has them)
KEYWORDS = ("e", "f", "tangentialCriterion", "agglomerateInertia", "agglomeration", "cohesion",
            "hamakerContactCoeffs", "hertzDMTCoeffs", "constantImpulseCoeffs", "A", "E", "nu",
            "Dc", "Ct", "Jnc", "walls", "deposition", "roughness", "seed", "constantProperties",
            "youngsModulus", "poissonsRatio", "attractionTail")


def pick_site(rng, candidates, prefer):
    """A site of the preferred keyword if there is one, else of any keyword,
    each as likely as another (e and f are in walls too)."""
    keys = sorted({p[-1] for p, _ in candidates})
    key = prefer if prefer in keys else pick(rng, keys)
    return pick(rng, [(p, s) for p, s in candidates if p[-1] == key])


def mutate(rng, doc, hit_patch, prefer=None):
    """One bad change to a valid document: (doc, key it must name, what)."""
    doc = copy.deepcopy(doc)
    out, checked = sites(doc, hit_patch)
    specs = [spec for path, spec in out if path[-1] == prefer]
    if prefer is None:
        what = "unknown"
    elif not specs:
        what = pick(rng, ("range", "range", "type", "type", "missing", "mismatch"))
    else:
        # a change that the preferred keyword can take, so that each is met
        what = pick(rng, ("range", "range", "type") if specs[0][0] == "scalar" else ("type",))
        if specs[0][-1] is True and rng.random() < 0.25:
            what = "missing"
        if prefer in ("youngsModulus", "poissonsRatio") and rng.random() < 0.25:
            what = "mismatch"
    if prefer in ("walls", "constantProperties"):
        what = "missing"
    elif prefer == "seed":
        what = "type"
    if what == "mismatch" and "constantProperties" in doc \
            and doc["cohesiveHardSphereCoeffs"]["cohesion"] in ELASTIC:
        key = pick(rng, ("youngsModulus", "poissonsRatio"))
        doc["constantProperties"][key] *= 1 + pick(rng, (1e-6, -1e-6, 0.5))
        if key == "poissonsRatio" and not -1 < doc["constantProperties"][key] < 0.5:
            doc["constantProperties"][key] = 0.0 if doc["cohesiveHardSphereCoeffs"][
                doc["cohesiveHardSphereCoeffs"]["cohesion"] + "Coeffs"]["nu"] != 0 else 0.1
        return doc, key, "mismatch"
    if what == "mismatch":
        what = "range"
    if what == "unknown":
        where = at(doc, pick(rng, checked))
        key = pick(rng, TYPOS + ("".join(pick(rng, "abcdefghijklmnopqrstuvwxyz")
                                         for _ in range(int(rng.integers(3, 9)))),))
        allowed = set(where) | {"e", "f", "cohesion", "deposition", "roughness", "patches", "seed",
                                "tangentialCriterion", "agglomerateInertia", "agglomeration",
                                "walls", "writePrecision", "writeToFile", "useUserTime",
                                "A", "E", "nu", "Dc", "Ct", "Jnc"} | {l + "Coeffs" for l in LAWS}
        if key in allowed:
            key = key + "Typo"
        where[key] = 1.0
        return doc, key, "unknown"
    if what == "range":
        scalars = [(p, s) for p, s in out if s[0] == "scalar"]
        path, spec = pick_site(rng, scalars, prefer)
        at(doc, path[:-1])[path[-1]] = outside(rng, spec)
        return doc, path[-1], "range"
    if what == "missing":
        required = [(p, s) for p, s in out if s[-1] is True]
        path, spec = pick_site(rng, required, prefer)
        parent = at(doc, path[:-1])
        if path[-1] not in parent:
            return mutate(rng, doc, hit_patch, prefer)
        del parent[path[-1]]
        return doc, path[-1], "missing"
    # a value of the wrong type (not a dictionary where a primitive belongs:
    # that aborts, test_fuzz_dictionary_for_a_primitive_aborts)
    path, spec = pick_site(rng, out, prefer)
    kind = spec[0]
    if kind == "scalar":
        value = pick(rng, ("abc", "nan", "inf", "(1 2 3)", "1 2", "", "on"))
    elif kind == "word":
        value = pick(rng, ("1", "(paper)", "Paper", "hamaker", "0.5", "Tensor", ""))
    elif kind == "switch":
        value = pick(rng, ("1", "2", "maybe", "onn", "(on)", "0.5", ""))
    elif kind == "label":
        value = pick(rng, ("1.5", "abc", "2147483648", "(1 2)", "1e3"))
    else:
        if path[-1] in ("walls", "constantProperties"):
            # a defect, kept apart: test_fuzz_walls_that_is_not_a_dictionary_aborts
            return mutate(rng, doc, hit_patch, prefer)
        value = pick(rng, ("3", "abc", "(1 2 3)"))
    at(doc, path[:-1])[path[-1]] = value
    return doc, path[-1], "type"


# ---------------------------------------------------------------- the plan

def last_the_stops(entries):
    """The entries that may stop a run (exactly grazing ones, bad ones) at
    the end of the batch, so that fewer runs go on after a stop."""
    order = {"grazing": 1, "bad pair": 2, "bad hit": 2}
    return sorted(entries, key=lambda e: order.get(e[0], 0))


def plan():
    """Every call of the fuzz, drawn from SEED."""
    rng = np.random.default_rng(SEED)
    pair_calls, wall_calls, bad_calls = [], [], []
    for _ in range(N_PAIR_DICTS):
        coeffs = draw_coeffs(rng)
        entries = []
        for _ in range(PAIRS_PER_DICT):
            kind = KINDS[rng.choice(len(KINDS), p=KIND_SHARES)]
            entries.append((kind, draw_pair(rng, kind), None))
        for _ in range(BAD_ENTRIES_PER_DICT):
            entry, expect = bad_pair(rng, entries[int(rng.integers(len(entries)))][1])
            entries.append(("bad pair", entry, expect))
        pair_calls.append((coeffs, None, last_the_stops(entries)))
    for _ in range(N_WALL_DICTS):
        coeffs = draw_coeffs(rng, walls=True)
        material = draw_material(rng, coeffs)
        entries = []
        for _ in range(HITS_PER_DICT):
            kind = KINDS[rng.choice(len(KINDS), p=KIND_SHARES)]
            entries.append((kind, draw_hit(rng, kind, coeffs["walls"]), None))
        for _ in range(BAD_ENTRIES_PER_DICT):
            entry, expect = bad_hit(rng, entries[int(rng.integers(len(entries)))][1])
            entries.append(("bad hit", entry, expect))
        wall_calls.append((coeffs, material, last_the_stops(entries)))
    for i in range(N_BAD_DICTS):
        walls = i % 2 == 1
        coeffs = draw_coeffs(rng, walls=walls)
        doc = {"cohesiveHardSphereCoeffs": coeffs}
        hits = []
        patch = None
        if walls:
            doc["constantProperties"] = draw_material(rng, coeffs)
            if "patches" in coeffs["walls"] and rng.random() < 0.5:
                patch = pick(rng, tuple(coeffs["walls"]["patches"]))
            hits = [draw_hit(rng, "oblique", {}) for _ in range(2)]
            if patch:
                hits[0]["patch"] = patch
        pairs = [draw_pair(rng, "oblique") for _ in range(2)]
        prefer = KEYWORDS[i // 2 % len(KEYWORDS)] if i % 8 != 7 else None
        bad, key, what = mutate(rng, doc, patch, prefer)
        bad_calls.append((bad, key, what, pairs, hits))
    return pair_calls, wall_calls, bad_calls


def case_text(coeffs, material, field, entries, i, start):
    """The input that reproduces entry i: alone, or for wall hits with those
    before it in its call (their rough walls' tilts are one stream)."""
    return input_text(coeffs, material,
                      **{field: entries[start if field == "wallHits" else i:i + 1]})


def report(failures, total):
    """The failures' message: each with the calculator input that
    reproduces it (the first few in full)."""
    lines = ["%d of %d cases failed; the first:" % (len(failures), total)]
    for what, text in failures[:5]:
        lines += ["", "--- " + what, text]
    return "\n".join(lines)


def grazing(entry):
    """Whether an entry's normal approach speed is zero to round-off
    (n.G0 <= 1e-14 |G0|): the calculator may then refuse it as not
    approaching, or collide it."""
    if "d1" in entry:
        n = entry["x2"] - entry["x1"]
        G = entry["U1"] - entry["U2"]
    else:
        n, G = entry["n"], entry["U"]
    return n @ G / norm(n) <= 1e-14 * norm(G)


def run_entry_calls(calls, field, check):
    stats = {"bounce": 0, "agglomerate": 0, "captured": 0, "deposit": 0, "refused": 0,
             "documented energy gain": 0, "agglomerate after repeats": 0,
             "agglomerate after repeats, momentum beyond the strict 1e-12": 0}
    kinds = {}
    failures = []
    outcomes = parallel(lambda c: run_batch(c[0], c[1], [e for _, e, _ in c[2]], field), calls)
    for (coeffs, material, entries), outs in zip(calls, outcomes):
        plain = [e for _, e, _ in entries]
        for i, ((kind, entry, expect), out) in enumerate(zip(entries, outs)):
            kinds[kind] = kinds.get(kind, 0) + 1
            where = "%s %s" % (field, kind)

            def fail(problem):
                start = out[-1] if out else i
                failures.append(("%s: %s (the last entry of this input)" % (where, problem),
                                 case_text(coeffs, material, field, plain, i, start)))

            if out is None:
                fail("no outcome")
                continue
            if out[0] == "error":
                _, rc, err, _ = out
                problem = error_problem(rc, err)
                msg = flat(err)
                if problem is None:
                    if expect is not None:
                        key, fragments = expect
                        if not (all(f in msg for f in fragments) and (key is None
                                                                      or names(msg, key))):
                            problem = "error does not name %s: %s" % (expect, msg[:400])
                    elif grazing(entry) and ("not approaching" in msg
                                             or "does not approach" in msg):
                        stats["refused"] += 1
                    else:
                        problem = "a valid entry refused: %s" % msg[:400]
                if problem:
                    fail(problem)
                continue
            r = out[1]
            if expect is not None:
                fail("a bad entry accepted (%s): %s" % (expect, r))
                continue
            bad = check(coeffs, entry, r, stats)
            if bad:
                fail("; ".join(bad))
    return failures, stats, kinds


# ------------------------------------------------------------------- tests

@pytest.fixture(scope="module")
def the_plan():
    return plan()


def test_fuzz_pairs(the_plan):
    """Valid dictionaries, random pairs (and one bad pair entry in each)."""
    calls = the_plan[0]
    failures, stats, kinds = run_entry_calls(calls, "pairs", check_pair)
    total = sum(kinds.values())
    assert not failures, report(failures, total)
    assert total == N_PAIR_DICTS * (PAIRS_PER_DICT + BAD_ENTRIES_PER_DICT)
    # the draws reach both outcomes
    assert stats["bounce"] > 100 and stats["agglomerate"] > 100, stats


def test_fuzz_wall_hits(the_plan):
    """Valid dictionaries with walls, random hits (and one bad hit in each)."""
    calls = the_plan[1]
    failures, stats, kinds = run_entry_calls(calls, "wallHits", check_hit)
    total = sum(kinds.values())
    assert not failures, report(failures, total)
    assert total == N_WALL_DICTS * (HITS_PER_DICT + BAD_ENTRIES_PER_DICT)
    assert stats["bounce"] > 100 and stats["captured"] + stats["deposit"] > 50, stats


def test_fuzz_bad_dictionaries(the_plan):
    """One bad coefficient in a valid dictionary: a clear error that names it."""
    calls = the_plan[2]

    def one(c):
        doc, key, what, pairs, hits = c
        return call(input_text(doc["cohesiveHardSphereCoeffs"], doc.get("constantProperties"),
                               pairs, hits))

    # every keyword is among them (where the document has it, in turn)
    assert set(KEYWORDS) <= {key for _, key, _, _, _ in calls}
    assert {w for _, _, w, _, _ in calls} == {"range", "type", "unknown", "missing", "mismatch"}
    failures = []
    for (doc, key, what, pairs, hits), (rc, out, err) in zip(calls, parallel(one, calls)):
        text = input_text(doc["cohesiveHardSphereCoeffs"], doc.get("constantProperties"),
                          pairs, hits)
        if rc == 0:
            failures.append(("%s of '%s' accepted" % (what, key), text))
            continue
        problem = error_problem(rc, err)
        msg = flat(err)
        if problem is None and not names(msg, key):
            problem = "the error does not name '%s': %s" % (key, msg[:400])
        if problem:
            failures.append(("%s of '%s': %s" % (what, key, problem), text))
    assert not failures, report(failures, len(calls))


# ------------------------------------------- the defects found, as xfails
#
# Each is the smallest reproducing input the fuzz led to, kept out of its
# random draws so that the fuzz stays green and the defect in view.

PAPER_PAIR = cc.pair_at_contact(10e-6, 10e-6, (1, 0, 0), (0.1, 0, 0), (0, 0, 0))
PAPER = {"e": 0.9, "f": 0.15, "tangentialCriterion": "paper", "agglomerateInertia": "paper",
         "agglomeration": "on", "cohesion": "hamakerContact",
         "hamakerContactCoeffs": {"A": 1e-19, "E": 7e10, "nu": 0.16}}
QUARTZ = {"youngsModulus": 7e10, "poissonsRatio": 0.16}
STEEL_WALLS = {"e": 0.9, "f": 0.15, "cohesion": "hamakerContact",
               "hamakerContactCoeffs": {"A": 1e-19, "E": 2e11, "nu": 0.3},
               "deposition": "off", "roughness": 0.0}
DOWN_HIT = cc.wall_hit(10e-6, (0, -1, 0), (0, -0.1, 0))


def clear_error_or_finite(text, key=None):
    """The fuzz's requirement on one input: a clear error (naming key, if
    given) or finite results."""
    rc, out, err = call(text)
    if rc == 0:
        results = results_of(out)
        assert results and all("unparsed" not in r and finite(r) for r in results), out
        return "result"
    problem = error_problem(rc, err)
    assert problem is None, "%s:\n%s" % (problem, err)
    if key:
        assert names(flat(err), key), err
    return "error"


def with_(base, **changes):
    d = copy.deepcopy(base)
    d.update(changes)
    return d


@pytest.mark.parametrize("where", ["e", "cohesion", "hamakerContactCoeffs.A"])
def test_fuzz_dictionary_for_a_primitive_is_named(where):
    """A dictionary where a scalar or word belongs: a FatalIOError naming
    the keyword (OpenFOAM's reader alone aborts with a stack trace)."""
    c = copy.deepcopy(PAPER)
    if "." in where:
        law, key = where.split(".")
        c[law][key] = {}
    else:
        key = where
        c[key] = {}
    assert clear_error_or_finite(input_text(c, None, [PAPER_PAIR]), key) == "error"


@pytest.mark.parametrize("what", ["walls", "constantProperties", "patches", "lowerWall"])
def test_fuzz_walls_that_is_not_a_dictionary_is_named(what):
    """walls, constantProperties, patches or a patch override that is not a
    dictionary: a FatalIOError naming it."""
    walls = copy.deepcopy(STEEL_WALLS)
    material = QUARTZ
    hit = dict(DOWN_HIT, patch="lowerWall")
    if what == "walls":
        walls = "none"
    elif what == "constantProperties":
        material = "7e10"
    elif what == "patches":
        walls["patches"] = "lowerWall"
    else:
        walls["patches"] = {"lowerWall": "0.5"}
    text = input_text(with_(PAPER, walls=walls), material, [], [hit])
    assert clear_error_or_finite(text, what) == "error"


@pytest.mark.parametrize("law,key,value,allowed", [
    ("hamakerContact", "E", 1e155, "[1000, 1e+13]"),
    ("hamakerContact", "Ct", 1e300, "[0.01, 100]"),
    ("hertzDMT", "A", 1e-167, "0 or [1e-25, 1e-16]"),
    ("hertzDMT", "Dc", 2e-54, "[1e-11, 1e-08]"),
    ("hertzJKR", "E", 1e-300, "[1000, 1e+13]")])
def test_fuzz_extreme_coefficients_are_named(law, key, value, allowed):
    """Coefficients of extreme magnitude, beyond which the laws' arithmetic
    leaves the double range (hamakerContact's sqr(E*) above E = 2.7e154 Pa;
    hertzDMT's speed unit below A = 1e-167 J or Dc = 2e-54 m, for two 10 um
    spheres at 0.1 m/s): a FatalIOError naming the keyword and its range
    (they ended in sigFpe before the readers had finite ranges)."""
    c = with_(PAPER, cohesion=law)
    c[law + "Coeffs"] = {"A": 1e-19, "E": 7e10, "nu": 0.16, key: value}
    rc, _, err = call(input_text(c, None, [PAPER_PAIR]))
    assert error_problem(rc, err) is None, err
    assert names(flat(err), key) and "outside the allowed range " + allowed in flat(err), err


@pytest.mark.xfail(strict=True, reason=(
    "OpenFOAM v1912: a number beyond the double range (1e400) in a dictionary "
    "ends in sigFpe in its parser (Foam::readDouble, FOAM_SIGFPE on, as in the "
    "cloud's solvers) before the project's readers see it"))
def test_fuzz_number_beyond_the_double_range_ends_in_sigfpe():
    clear_error_or_finite(input_text(with_(PAPER, f="1e400"), None, [PAPER_PAIR]), "f")


def kinetic(m, d, U, omega):
    return 0.5 * m * U @ U + 0.5 * 0.4 * m * (d / 2) ** 2 * omega @ omega


def test_fuzz_rough_wall_capture_gains_no_energy():
    """A rough wall that captures a particle with deposition off: the
    approach its capturing exchange left to the virtual wall goes with the
    real wall's (10 um quartz, steel, 5 degrees, 1 mm/s: it gained 75 times
    its kinetic energy before)."""
    walls = with_(STEEL_WALLS, roughness=5.0, seed="1")
    hit = cc.wall_hit(10e-6, (0, -1, 0), (0, -1e-3, 0))
    (r,) = results_of(call(input_text(with_(PAPER, walls=walls), QUARTZ, [], [hit]))[1])
    m = mass(10e-6, 2200.0)
    assert r["outcome"] == "captured"
    assert kinetic(m, 10e-6, r["U"], r["omega"]) <= kinetic(m, 10e-6, hit["U"], hit["omega"])


@pytest.mark.xfail(strict=True, reason=(
    "defect: the agglomerate of a pair that repeated is formed from the state "
    "after the repeats, whose internal impulses (here Jn,c/m* = 0.17 m/s on a "
    "pair that slides at 1e-7 m/s) leave their round-off in its momentum and "
    "spin: M U differs from the pair's m1 U1 + m2 U2 by 8e-11 of it after one "
    "repeat (cohesiveHardSphereLaw::collide; law.md: 'the agglomerate is the "
    "same as without them')"))
def test_fuzz_agglomerate_after_repeats_keeps_their_round_off():
    c = with_(PAPER, e=0.5, f=1e-7, cohesion="constantImpulse",
              constantImpulseCoeffs={"Jnc": 1e-13})
    c.pop("hamakerContactCoeffs")
    n = np.array([1.0, 2.0, 3.0]) / math.sqrt(14)
    t = np.cross(n, (1.0, 0, 0))
    t /= norm(t)
    p = cc.pair_at_contact(10e-6, 10e-6, n, 1e-9 * n + 1e-7 * t, (0, 0, 0))
    (r,) = results_of(call(input_text(c, None, [p]))[1])
    m = mass(10e-6, 2200.0)
    assert r["outcome"] == "agglomerate" and r["repeats"] == 1
    P0 = m * p["U1"] + m * p["U2"]
    assert norm(2 * m * r["U"] - P0) <= TOL_MOMENTUM * norm(P0)


@pytest.mark.parametrize("what", ["list", "pair key"])
def test_fuzz_calculator_names_unknown_entries(what):
    """A misspelt list name ('pair' for 'pairs') or an unknown key of a pair
    or wall hit ('Omega1') stops the calculator with an error naming it."""
    if what == "list":
        text = input_text(PAPER, None, [PAPER_PAIR]).replace("\npairs\n", "\npair\n")
    else:
        text = input_text(PAPER, None, [dict(PAPER_PAIR, Omega1=np.ones(3))])
    assert clear_error_or_finite(text) == "error"


@pytest.mark.xfail(strict=True, reason=(
    "the paper's law as printed, kept by design (law.md, 'Slow approaches "
    "rebound fast'): a cohesive impulse above m* (1 + e) n.G0 leaves the pair "
    "approaching faster than it came; with agglomeration off (here) after one "
    "exchange, with hamakerContact also after a sliding pair's repeats"))
def test_fuzz_documented_energy_gain_is_the_papers_law():
    p = cc.pair_at_contact(10e-6, 10e-6, (1, 0, 0), (1e-3, 0, 0), (0, 0, 0))
    (r,) = results_of(call(input_text(with_(PAPER, agglomeration="off"), None, [p]))[1])
    m = mass(10e-6, 2200.0)
    E0 = kinetic(m, 10e-6, p["U1"], p["omega1"])
    E1 = (kinetic(m, 10e-6, r["U1"], r["omega1"]) + kinetic(m, 10e-6, r["U2"], r["omega2"]))
    assert E1 <= E0 * (1 + TOL_ENERGY)
