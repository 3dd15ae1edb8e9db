"""A brute-force, event-driven reference of one step of the hard-sphere
scheduler (src/core/scheduler/stepCollisions), written from its stated rules rather
than from its code, so that the two check each other:

- each sphere moves in a straight line from its start-of-step position;
  after every event the changed spheres' next contacts are solved against
  every other live sphere at every periodic shift, and against every wall:
  no broad phase, so nothing can be missed;
- the earliest event is collided next (ties by time, then the sphere whose
  contacts were being solved, then its partner, a wall first);
- a pair collides by reference_law (the paper's closed forms); an
  agglomerate replaces both parents, in the first parent's frame, and keeps
  the smaller key;
- a pair found overlapping and approaching collides at once; a pair the law
  has just left approaching is not collided again at that instant;
- a sphere touches a wall face when its surface reaches the face's plane at
  a point within the face widened by the radius, and rebounds smoothly
  (restitution 1, spin kept).

The scene is periodic along the given axes: every pair is tested at every
shift by -1, 0 or +1 box lengths along them (an image farther away cannot
be reached within a step in the scenes tested). Walls are axis-aligned
rectangles: {"axis": k, "offset": c, "outward": +1 | -1, "lo": (l1, l2),
"hi": (h1, h2)}, the bounds along the other two axes in cyclic order
(k + 1, k + 2).
"""
import heapq
import itertools
import math

import numpy as np

from . import reference_law


def contact_times(d, w, sigma):
    """Earliest tau >= 0 at which |d + w tau| = sigma while approaching, for
    rows of separations d and relative velocities w: 0 when overlapping and
    approaching, inf when never."""
    b = np.einsum("...k,...k", d, w)
    c = np.einsum("...k,...k", d, d) - sigma**2
    disc = b * b - np.einsum("...k,...k", w, w) * c
    tau = np.full(b.shape, np.inf)
    approaching = b < 0
    tau[approaching & (c <= 0)] = 0
    ok = approaching & (c > 0) & (disc >= 0)
    # the smaller root, in the form that does not cancel
    tau[ok] = c[ok] / (-b[ok] + np.sqrt(disc[ok]))
    return tau


def lattice_shifts(box, periodic):
    """Every shift by -1, 0 or +1 box lengths along the periodic axes, zero
    first."""
    ranges = [(0, -1, 1) if p else (0,) for p in periodic]
    return np.array([np.multiply(k, box) for k in itertools.product(*ranges)],
                    float)


class Step:
    """One step of length deltaT of the spheres (dicts d, rho, x, U, omega,
    key), in a box of lengths box, periodic along the axes flagged in
    periodic, with the law's coefficients (reference_law's mapping)."""

    def __init__(self, coeffs, deltaT, spheres, box=(1, 1, 1),
                 periodic=(False, False, False), walls=()):
        self.coeffs, self.deltaT, self.walls = coeffs, deltaT, list(walls)
        self.shifts = lattice_shifts(box, periodic)
        self.x = [np.array(s["x"], float) for s in spheres]
        self.U = [np.array(s["U"], float) for s in spheres]
        self.omega = [np.array(s["omega"], float) for s in spheres]
        self.d = [float(s["d"]) for s in spheres]
        self.m = [reference_law.Sphere(s["d"], s["rho"], s["x"], s["U"],
                                       s["omega"]).m for s in spheres]
        self.key = [tuple(s["key"]) for s in spheres]
        n = len(spheres)
        self.t_last = [0.0] * n
        self.version = [0] * n
        self.alive = [True] * n
        self.last_partner = [-1] * n
        self.last_time = [-1.0] * n
        self.events = []
        self.counts = dict(collisions=0, bounces=0, agglomerations=0, repeats=0,
                           wallCollisions=0, overlapping=0)
        self.queue = []
        for i in range(n):
            self.queue_contacts(i, 0.0, partners=range(i + 1, n))
        self.run()

    def position(self, i, t):
        return self.x[i] + self.U[i] * (t - self.t_last[i])

    def queue_contacts(self, i, t, partners=None):
        """Push sphere i's next contacts from time t: with every live sphere
        (or the given ones) at every shift, and with every wall."""
        js = [j for j in (range(len(self.x)) if partners is None else partners)
              if j != i and self.alive[j]]
        if js:
            xj = np.array([self.position(j, t) for j in js])
            d = xj[:, None, :] + self.shifts[None, :, :] - self.position(i, t)
            w = np.array([self.U[j] for j in js])[:, None, :] - self.U[i]
            sigma = (np.array([self.d[j] for j in js]) + self.d[i])[:, None] / 2
            tau = contact_times(d, np.broadcast_to(w, d.shape), sigma)
            for k, s in zip(*np.nonzero(t + tau <= self.deltaT)):
                j = js[k]
                if tau[k, s] == 0 and self.last_time[i] == t \
                        and self.last_partner[i] == j:
                    continue
                heapq.heappush(self.queue, (t + tau[k, s], i, j, -1, s,
                                            self.version[i], self.version[j]))
        x, U, r = self.position(i, t), self.U[i], self.d[i] / 2
        for wi, wall in enumerate(self.walls):
            k, sign = wall["axis"], wall["outward"]
            un = sign * U[k]
            if not un > 0:
                continue
            gap = -(sign * (x[k] - wall["offset"]) + r)
            tau = 0.0 if gap <= 0 else gap / un
            if t + tau > self.deltaT:
                continue
            touch = x + U * tau
            inside = all(wall["lo"][q] - r <= touch[(k + 1 + q) % 3] <= wall["hi"][q] + r
                         for q in range(2))
            if inside:
                heapq.heappush(self.queue, (t + tau, i, -1, wi, 0,
                                            self.version[i], -1))

    def run(self):
        while self.queue:
            t, a, b, wall, s, va, vb = heapq.heappop(self.queue)
            if not self.alive[a] or self.version[a] != va:
                continue
            if b >= 0 and (not self.alive[b] or self.version[b] != vb):
                continue
            if b < 0:
                self.collide_wall(t, a, wall)
            else:
                self.collide_pair(t, a, b, s)

    def collide_wall(self, t, a, wall):
        n = np.zeros(3)
        n[self.walls[wall]["axis"]] = self.walls[wall]["outward"]
        self.x[a] = self.position(a, t)
        self.U[a] = self.U[a] - 2 * (self.U[a] @ n) * n
        self.t_last[a] = t
        self.version[a] += 1
        self.counts["wallCollisions"] += 1
        self.events.append(dict(event="wall", time=t, a=a, wall=wall,
                                outcome="bounce"))
        self.queue_contacts(a, t)

    def rho(self, i):
        return self.m[i] / (math.pi * self.d[i] ** 3 / 6)

    def collide_pair(self, t, a, b, s):
        shift = self.shifts[s]
        x1, x2 = self.position(a, t), self.position(b, t) + shift
        if np.linalg.norm(x2 - x1) < (1 - 1e-9) * (self.d[a] + self.d[b]) / 2:
            self.counts["overlapping"] += 1
        out = reference_law.collide(self.coeffs, dict(
            d1=self.d[a], d2=self.d[b], rho1=self.rho(a), rho2=self.rho(b),
            x1=x1, x2=x2, U1=self.U[a], U2=self.U[b],
            omega1=self.omega[a], omega2=self.omega[b]))
        self.counts["collisions"] += 1
        self.counts["repeats"] += out["repeats"]
        event = dict(event="pair", time=t, a=a, b=b, outcome=out["outcome"],
                     shift=shift)
        self.events.append(event)
        if out["outcome"] == "agglomerate":
            self.counts["agglomerations"] += 1
            k = len(self.x)
            event["agglomerate"] = k
            self.x.append(out["x"])
            self.U.append(out["U"])
            self.omega.append(out["omega"])
            self.d.append(out["d"])
            self.m.append(out["m"])
            self.key.append(min(self.key[a], self.key[b]))
            self.t_last.append(t)
            self.version.append(0)
            self.alive.append(True)
            self.last_partner.append(-1)
            self.last_time.append(-1.0)
            self.alive[a] = self.alive[b] = False
            self.queue_contacts(k, t)
            return
        self.counts["bounces"] += 1
        for i, x, U, omega, other in ((a, x1, out["U1"], out["omega1"], b),
                                      (b, x2 - shift, out["U2"], out["omega2"], a)):
            self.x[i], self.U[i], self.omega[i] = x, U, omega
            self.t_last[i] = self.last_time[i] = t
            self.version[i] += 1
            self.last_partner[i] = other
        self.queue_contacts(a, t)
        self.queue_contacts(b, t)

    def final(self):
        """Every sphere at the end of the step, given ones first, then the
        agglomerates in the order they formed."""
        return [dict(sphere=i, alive=self.alive[i], key=list(self.key[i]),
                     d=self.d[i], m=self.m[i], x=self.position(i, self.deltaT),
                     U=self.U[i], omega=self.omega[i])
                for i in range(len(self.x))]
