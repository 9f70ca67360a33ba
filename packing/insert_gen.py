"""Geometric 2D disc packing by tangent insertion, in numba (no YADE, no per-disc Python).

The method of ESyS gengeo's ``InsertGenerator2D`` (re-implemented from its description, not its
code): discs with radii in [r_min, r_max] are placed in the rectangle [0, W] x [0, H] so that
each new disc touches three existing objects (discs or the box sides) and overlaps none.

1. *Seeding*: random sequential addition of discs of uniform random radius until
   ``seed_fraction`` of the area is covered or ``seed_fails`` consecutive tries fail.
2. *Filling*: repeatedly draw a random point P; take the four objects nearest to P (surface
   distance; discs from a cell grid, plus the four box sides); for every triple of them that holds
   at least one disc solve the Apollonius problem (circle externally tangent to three circles, or
   to circles and lines), and keep the solutions with r in [r_min, r_max] that overlap nothing.
   If the gap is too large for r_max (only solutions with r > r_max), a disc of random radius is
   placed tangent to the two nearest objects instead. The largest valid candidate is inserted.
3. Stop after ``max_fails`` consecutive failed points.

Deterministic for a seed (numba's own generator, seeded inside the compiled function).
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

TOL = 1e-9  # relative overlap tolerance of a fit (times r_min)


@njit(cache=True)
def _cell_of(x, y, cs, nx, ny):
    i = int(x / cs)
    j = int(y / cs)
    i = min(max(i, 0), nx - 1)
    j = min(max(j, 0), ny - 1)
    return i, j


@njit(cache=True)
def _fits(cx, cy, r, px, py, pr, head, nxt, cs, nx, ny, W, H, tol):
    if cx - r < -tol or cx + r > W + tol or cy - r < -tol or cy + r > H + tol:
        return False
    i0, j0 = _cell_of(cx, cy, cs, nx, ny)
    for di in range(-1, 2):
        i = i0 + di
        if i < 0 or i >= nx:
            continue
        for dj in range(-1, 2):
            j = j0 + dj
            if j < 0 or j >= ny:
                continue
            k = head[i * ny + j]
            while k >= 0:
                dx = cx - px[k]
                dy = cy - py[k]
                s = r + pr[k] - tol
                if dx * dx + dy * dy < s * s:
                    return False
                k = nxt[k]
    return True


@njit(cache=True)
def _insert(n, cx, cy, r, px, py, pr, head, nxt, cs, nx, ny):
    px[n] = cx
    py[n] = cy
    pr[n] = r
    i, j = _cell_of(cx, cy, cs, nx, ny)
    c = i * ny + j
    nxt[n] = head[c]
    head[c] = n
    return n + 1


@njit(cache=True)
def _apollonius(obj, a, b, c, out):
    """Circles tangent to objects a, b, c (rows of obj: kind, x|nx, y|ny, r|d; kind 0 = disc
    centre (x, y) radius r, kind 1 = line n.c - r = d, n the inward unit normal).
    Writes up to 2 solutions (x, y, r) into out; returns their number."""
    # reference circle: the first disc among a, b, c
    ids = (a, b, c)
    ref = -1
    for t in ids:
        if obj[t, 0] == 0.0:
            ref = t
            break
    if ref < 0:
        return 0
    x1, y1, r1 = obj[ref, 1], obj[ref, 2], obj[ref, 3]
    A = np.empty((2, 2))
    bb = np.empty(2)
    e = np.empty(2)
    m = 0
    for t in ids:
        if t == ref:
            continue
        if obj[t, 0] == 0.0:
            xk, yk, rk = obj[t, 1], obj[t, 2], obj[t, 3]
            A[m, 0] = 2.0 * (xk - x1)
            A[m, 1] = 2.0 * (yk - y1)
            bb[m] = 2.0 * (rk - r1)
            e[m] = (xk * xk + yk * yk - x1 * x1 - y1 * y1) - (rk * rk - r1 * r1)
        else:
            A[m, 0] = obj[t, 1]
            A[m, 1] = obj[t, 2]
            bb[m] = -1.0
            e[m] = obj[t, 3]
        m += 1
    det = A[0, 0] * A[1, 1] - A[0, 1] * A[1, 0]
    scale = abs(A[0, 0]) + abs(A[0, 1]) + abs(A[1, 0]) + abs(A[1, 1])
    if abs(det) < 1e-12 * scale * scale + 1e-300:
        return 0
    # c = p + q r with A p = e, A q = -b
    px = (A[1, 1] * e[0] - A[0, 1] * e[1]) / det
    py = (-A[1, 0] * e[0] + A[0, 0] * e[1]) / det
    qx = -(A[1, 1] * bb[0] - A[0, 1] * bb[1]) / det
    qy = -(-A[1, 0] * bb[0] + A[0, 0] * bb[1]) / det
    ux = px - x1
    uy = py - y1
    qa = qx * qx + qy * qy - 1.0
    qb = 2.0 * (ux * qx + uy * qy - r1)
    qc = ux * ux + uy * uy - r1 * r1
    k = 0
    if abs(qa) < 1e-14:
        if abs(qb) > 1e-300:
            rr = -qc / qb
            if rr > 0:
                out[0, 0] = px + qx * rr
                out[0, 1] = py + qy * rr
                out[0, 2] = rr
                k = 1
        return k
    disc = qb * qb - 4.0 * qa * qc
    if disc < 0:
        return 0
    sq = math.sqrt(disc)
    for sgn in (-1.0, 1.0):
        rr = (-qb + sgn * sq) / (2.0 * qa)
        if rr > 0:
            out[k, 0] = px + qx * rr
            out[k, 1] = py + qy * rr
            out[k, 2] = rr
            k += 1
    return k


@njit(cache=True)
def _tangent2(obj, a, b, r, P, out):
    """Disc of given radius r tangent to objects a and b (disc-disc or disc-line); up to 2."""
    if obj[a, 0] != 0.0:
        a, b = b, a
    if obj[a, 0] != 0.0:
        return 0
    xa, ya, ra = obj[a, 1], obj[a, 2], obj[a, 3] + r
    if obj[b, 0] == 0.0:
        xb, yb, rb = obj[b, 1], obj[b, 2], obj[b, 3] + r
        dx, dy = xb - xa, yb - ya
        d = math.sqrt(dx * dx + dy * dy)
        if d <= 0 or d > ra + rb or d < abs(ra - rb):
            return 0
        al = (ra * ra - rb * rb + d * d) / (2 * d)
        h2 = ra * ra - al * al
        h = math.sqrt(max(h2, 0.0))
        mx, my = xa + al * dx / d, ya + al * dy / d
        out[0, 0], out[0, 1] = mx - h * dy / d, my + h * dx / d
        out[1, 0], out[1, 1] = mx + h * dy / d, my - h * dx / d
        out[0, 2] = out[1, 2] = r
        return 2
    # line n.c = d + r
    nx, ny, dd = obj[b, 1], obj[b, 2], obj[b, 3] + r
    s = nx * xa + ny * ya - dd  # signed distance of disc centre from the shifted line
    if abs(s) > ra:
        return 0
    fx, fy = xa - s * nx, ya - s * ny  # foot point
    t = math.sqrt(ra * ra - s * s)
    out[0, 0], out[0, 1] = fx - t * ny, fy + t * nx
    out[1, 0], out[1, 1] = fx + t * ny, fy - t * nx
    out[0, 2] = out[1, 2] = r
    return 2


@njit(cache=True)
def _generate(W, H, rmin, rmax, seed, seed_fraction, seed_fails, max_fails, nmax):
    np.random.seed(seed)
    cs = 2.0 * rmax
    nx = max(1, int(W / cs))
    ny = max(1, int(H / cs))
    cs = max(W / nx, H / ny)
    head = -np.ones(nx * ny, dtype=np.int64)
    nxt = -np.ones(nmax, dtype=np.int64)
    px = np.empty(nmax)
    py = np.empty(nmax)
    pr = np.empty(nmax)
    tol = TOL * rmin
    n = 0
    area = 0.0
    fails = 0
    # 1. seeding
    while area < seed_fraction * W * H and fails < seed_fails and n < nmax:
        r = rmin + (rmax - rmin) * np.random.random()
        cx = r + (W - 2 * r) * np.random.random()
        cy = r + (H - 2 * r) * np.random.random()
        if _fits(cx, cy, r, px, py, pr, head, nxt, cs, nx, ny, W, H, tol):
            n = _insert(n, cx, cy, r, px, py, pr, head, nxt, cs, nx, ny)
            area += math.pi * r * r
            fails = 0
        else:
            fails += 1
    # 2. filling
    obj = np.empty((8, 4))
    sd = np.empty(8)
    sols = np.empty((2, 3))
    best = np.empty(3)
    P = np.empty(2)
    fails = 0
    trials = 0
    while fails < max_fails and n < nmax:
        trials += 1
        P[0] = W * np.random.random()
        P[1] = H * np.random.random()
        # four nearest discs by surface distance (search 2 rings of cells)
        m = 0
        i0, j0 = _cell_of(P[0], P[1], cs, nx, ny)
        for di in range(-2, 3):
            i = i0 + di
            if i < 0 or i >= nx:
                continue
            for dj in range(-2, 3):
                j = j0 + dj
                if j < 0 or j >= ny:
                    continue
                k = head[i * ny + j]
                while k >= 0:
                    dx = P[0] - px[k]
                    dy = P[1] - py[k]
                    s = math.sqrt(dx * dx + dy * dy) - pr[k]
                    # insertion sort into the 4 nearest
                    if m < 4 or s < sd[m - 1]:
                        q = m if m < 4 else 3
                        while q > 0 and sd[q - 1] > s:
                            if q < 4:
                                sd[q] = sd[q - 1]
                                obj[q, :] = obj[q - 1, :]
                            q -= 1
                        sd[q] = s
                        obj[q, 0] = 0.0
                        obj[q, 1] = px[k]
                        obj[q, 2] = py[k]
                        obj[q, 3] = pr[k]
                        if m < 4:
                            m += 1
                    k = nxt[k]
                # end cell
        if m == 0:
            fails += 1
            continue
        # the box sides, as lines n.c - r = d (inward normals), if near
        nd = m
        for side in range(4):
            if side == 0:
                s, a0, a1, dd = P[0], 1.0, 0.0, 0.0
            elif side == 1:
                s, a0, a1, dd = W - P[0], -1.0, 0.0, -W
            elif side == 2:
                s, a0, a1, dd = P[1], 0.0, 1.0, 0.0
            else:
                s, a0, a1, dd = H - P[1], 0.0, -1.0, -H
            if s < 2.0 * rmax and nd < 8:
                obj[nd, 0] = 1.0
                obj[nd, 1] = a0
                obj[nd, 2] = a1
                obj[nd, 3] = dd
                sd[nd] = s
                nd += 1
        # order all objects by surface distance (<= 8: insertion sort)
        for a in range(1, nd):
            q = a
            while q > 0 and sd[q - 1] > sd[q]:
                t = sd[q]
                sd[q] = sd[q - 1]
                sd[q - 1] = t
                for c in range(4):
                    t = obj[q, c]
                    obj[q, c] = obj[q - 1, c]
                    obj[q - 1, c] = t
                q -= 1
        no = min(nd, 4)
        best[2] = -1.0
        too_big = False
        for a in range(no):
            for b in range(a + 1, no):
                for c in range(b + 1, no):
                    ns = _apollonius(obj, a, b, c, sols)
                    for k in range(ns):
                        r = sols[k, 2]
                        if r > rmax:
                            too_big = True
                            continue
                        if r < rmin or r <= best[2]:
                            continue
                        if _fits(sols[k, 0], sols[k, 1], r, px, py, pr, head, nxt, cs, nx, ny,
                                 W, H, tol):
                            best[0], best[1], best[2] = sols[k, 0], sols[k, 1], r
        if best[2] < 0 and (too_big or no < 3) and no >= 2:
            r = rmin + (rmax - rmin) * np.random.random()
            ns = _tangent2(obj, 0, 1, r, P, sols)
            dbest = 1e300
            for k in range(ns):
                if _fits(sols[k, 0], sols[k, 1], r, px, py, pr, head, nxt, cs, nx, ny, W, H, tol):
                    d2 = (sols[k, 0] - P[0]) ** 2 + (sols[k, 1] - P[1]) ** 2
                    if d2 < dbest:
                        dbest = d2
                        best[0], best[1], best[2] = sols[k, 0], sols[k, 1], r
        if best[2] > 0:
            n = _insert(n, best[0], best[1], best[2], px, py, pr, head, nxt, cs, nx, ny)
            fails = 0
        else:
            fails += 1
    return px[:n].copy(), py[:n].copy(), pr[:n].copy(), trials


def insert_packing(width: float, height: float, r_min: float, r_max: float, seed: int,
                   seed_fraction: float = 0.05, seed_fails: int = 1000,
                   max_fails: int | None = None) -> tuple[np.ndarray, np.ndarray, int]:
    """Zero-overlap tangent-insertion packing of [0, width] x [0, height].

    Returns pos (N, 2), radius (N,), number of random points tried. ``max_fails`` (consecutive
    failed points before stopping) defaults to 2 x the expected number of discs, at least 2000.
    """
    if not (0 < r_min <= r_max):
        raise ValueError(f"packing radii: need 0 < r_min <= r_max, got {r_min}, {r_max}")
    if min(width, height) < 2 * r_max:
        raise ValueError(f"box {width} x {height} smaller than a disc of radius {r_max}")
    n_est = width * height / (math.pi * r_min * r_min)
    nmax = int(n_est) + 16
    if max_fails is None:
        max_fails = max(2000, int(0.1 * width * height / (r_min * r_max)))
    x, y, r, trials = _generate(float(width), float(height), float(r_min), float(r_max),
                                int(seed), float(seed_fraction), int(seed_fails), int(max_fails),
                                nmax)
    return np.column_stack([x, y]), r, int(trials)
