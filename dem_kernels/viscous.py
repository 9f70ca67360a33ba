"""Pair forces of the quasi-viscous matrix (Abe & Urai 2012; ESyS ``NRotElastic`` +
``LinearDashpot``), in numba, without YADE (unit-tested on its own).

For every pair (i, j) of matrix discs with centre distance d < cutoff (r_i + r_j):
- elastic, repulsive only: F_i = k / (r_i + r_j) * (r_i + r_j - d) * n_ji while d < r_i + r_j
  (ESyS NRotElastic in 2D with scaling on, ../shared/docs/esys-to-yade.md);
- dashpot on the full relative velocity of the centres, no torque:
  F_i = -alpha * dash_len * (v_i - v_j) / d with dash_len = r_i + r_j (ESyS LinearDashpot as read
  from its source; the thesis text writes (r_i + r_j)/2: pass ``dash_half=True`` for that);
- every pair's force times ``pair_factor[i] * pair_factor[j]`` style doubling: pairs whose both
  ``double[i]`` and ``double[j]`` are true get twice the elastic and dashpot force (the ESyS tag
  masks of the thesis scripts; off by default).
Forces on i and j are equal and opposite (momentum is conserved to round-off).
"""

from __future__ import annotations

import numpy as np
from numba import njit


@njit(inline="always")
def pair_force(dx, dy, dvx, dvy, s, cutoff, k, alpha, doubled, dash_half):
    """Force on disc i of the pair (i, j) (model units): ``dx, dy`` = pos_i - pos_j,
    ``dvx, dvy`` = vel_i - vel_j, ``s`` = r_i + r_j; ``doubled``: both discs flagged. Returns
    (fx, fy, hit); hit False (and no force) beyond ``cutoff x s`` or at zero distance. Swapping
    i and j negates every input difference, so the result is exactly -(fx, fy): Newton's third
    law holds bit for bit whichever disc of a pair computes it."""
    d2 = dx * dx + dy * dy
    lim = cutoff * s
    if d2 >= lim * lim or d2 == 0.0:
        return 0.0, 0.0, False
    d = np.sqrt(d2)
    f = 2.0 if doubled else 1.0
    fx = 0.0
    fy = 0.0
    if d < s:
        fe = f * k / s * (s - d)  # repulsive: along +n on i (n = (pi - pj)/d)
        fx += fe * dx / d
        fy += fe * dy / d
    c_d = f * alpha * (0.5 * s if dash_half else s) / d
    fx -= c_d * dvx
    fy -= c_d * dvy
    return fx, fy, True


@njit(cache=True)
def _matrix_forces(pos, vel, rad, k, alpha, cutoff, double, dash_half, out, cell, order, count,
                   fill):
    """The kernel with caller-owned work arrays: cell, order (M,) int64; count (C + 1,), fill
    (C,) int64 for up to C cells. Returns the number of interacting pairs, or -(cells needed)
    if count is too small (nothing computed)."""
    m = pos.shape[0]
    for i in range(m):
        out[i, 0] = 0.0
        out[i, 1] = 0.0
    if m == 0:
        return 0
    rmax = 0.0
    xmin = pos[0, 0]
    ymin = pos[0, 1]
    xmax = xmin
    ymax = ymin
    for i in range(m):
        rmax = max(rmax, rad[i])
        xmin = min(xmin, pos[i, 0])
        xmax = max(xmax, pos[i, 0])
        ymin = min(ymin, pos[i, 1])
        ymax = max(ymax, pos[i, 1])
    cs = 2.0 * rmax * max(cutoff, 1.0)
    nx = int((xmax - xmin) / cs) + 1
    ny = int((ymax - ymin) / cs) + 1
    if nx * ny + 1 > count.shape[0]:
        return -(nx * ny)
    # counting sort into cells
    for c in range(nx * ny + 1):
        count[c] = 0
    for i in range(m):
        ci = int((pos[i, 0] - xmin) / cs)
        cj = int((pos[i, 1] - ymin) / cs)
        c = ci * ny + cj
        cell[i] = c
        count[c + 1] += 1
    for c in range(nx * ny):
        count[c + 1] += count[c]
    for c in range(nx * ny):
        fill[c] = count[c]
    for i in range(m):
        order[fill[cell[i]]] = i
        fill[cell[i]] += 1
    npairs = 0
    for i in range(m):
        ci = cell[i] // ny
        cj = cell[i] % ny
        for di in range(-1, 2):
            a = ci + di
            if a < 0 or a >= nx:
                continue
            for dj in range(-1, 2):
                b = cj + dj
                if b < 0 or b >= ny:
                    continue
                c = a * ny + b
                for q in range(count[c], count[c + 1]):
                    j = order[q]
                    if j <= i:
                        continue
                    fx, fy, hit = pair_force(
                        pos[i, 0] - pos[j, 0], pos[i, 1] - pos[j, 1], vel[i, 0] - vel[j, 0],
                        vel[i, 1] - vel[j, 1], rad[i] + rad[j], cutoff, k, alpha,
                        double[i] and double[j], dash_half)
                    if not hit:
                        continue
                    out[i, 0] += fx
                    out[i, 1] += fy
                    out[j, 0] -= fx
                    out[j, 1] -= fy
                    npairs += 1
    return npairs


class MatrixForces:
    """:func:`matrix_forces` with work arrays kept between calls (no allocation per step; the
    cell arrays grow when the matrix spreads over more cells)."""

    def __init__(self, m: int, cells: int = 1024):
        self.cell = np.empty(m, dtype=np.int64)
        self.order = np.empty(m, dtype=np.int64)
        self._cells(cells)

    def _cells(self, c: int) -> None:
        self.count = np.zeros(c + 1, dtype=np.int64)
        self.fill = np.empty(c, dtype=np.int64)

    def __call__(self, pos, vel, rad, k, alpha, cutoff, double, dash_half, out) -> int:
        n = _matrix_forces(pos, vel, rad, k, alpha, cutoff, double, dash_half, out, self.cell,
                           self.order, self.count, self.fill)
        if n < 0:
            self._cells(2 * -n)
            n = _matrix_forces(pos, vel, rad, k, alpha, cutoff, double, dash_half, out,
                               self.cell, self.order, self.count, self.fill)
        return n


def matrix_forces(pos, vel, rad, k, alpha, cutoff, double, dash_half, out) -> int:
    """pos, vel (M, 2); rad (M,); double (M,) bool; out (M, 2) is overwritten.
    Returns the number of interacting pairs. (Allocates its work arrays: per-step callers hold
    a :class:`MatrixForces`.)"""
    return MatrixForces(len(rad), 16)(pos, vel, rad, k, alpha, cutoff, double, dash_half, out)


def critical_dt(pos, rad, mass, k, alpha, cutoff, double=None) -> float:
    """Critical step estimate of the pair law on discs at ``pos`` (model time): per disc
    sqrt(m / sum k/(r1+r2)) and the dashpot limit m / sum alpha (r1+r2)/d over its pairs within
    1.05 x cutoff (r1+r2) (conservative: a margin for pairs that come closer), the minimum over
    discs (doubled pairs count twice). inf without pairs."""
    from scipy.spatial import cKDTree

    pos = np.asarray(pos, float)
    rad = np.asarray(rad, float)
    n = len(rad)
    double = np.zeros(n, bool) if double is None else np.asarray(double, bool)
    reach = 1.05 * cutoff * 2.0 * rad.max()
    pairs = cKDTree(pos).query_pairs(reach, output_type="ndarray")
    if len(pairs) == 0:
        return float("inf")
    s = rad[pairs[:, 0]] + rad[pairs[:, 1]]
    d = np.linalg.norm(pos[pairs[:, 0]] - pos[pairs[:, 1]], axis=1)
    near = d < 1.05 * cutoff * s
    pairs, s, d = pairs[near], s[near], d[near]
    f = np.where(double[pairs[:, 0]] & double[pairs[:, 1]], 2.0, 1.0)
    ks = np.zeros(n)
    c = np.zeros(n)
    for col in (0, 1):
        np.add.at(ks, pairs[:, col], f * k / s)
        np.add.at(c, pairs[:, col], f * alpha * s / np.maximum(d, 1e-12))
    ok = ks > 0
    if not ok.any():
        return float("inf")
    mass = np.asarray(mass, float)
    return min(float(np.min(np.sqrt(mass[ok] / ks[ok]))), float(np.min(mass[ok] / c[ok])))


def matrix_forces_reference(pos, vel, rad, k, alpha, cutoff, double=None, dash_half=False):
    """Plain numpy O(M^2) version of :func:`matrix_forces` (for tests)."""
    m = len(rad)
    double = np.zeros(m, bool) if double is None else double
    out = np.zeros((m, 2))
    for i in range(m):
        for j in range(i + 1, m):
            dvec = pos[i] - pos[j]
            d = np.linalg.norm(dvec)
            s = rad[i] + rad[j]
            if d >= cutoff * s:
                continue
            f = 2.0 if (double[i] and double[j]) else 1.0
            F = np.zeros(2)
            if d < s:
                F += f * k / s * (s - d) * dvec / d
            F -= f * alpha * (0.5 * s if dash_half else s) / d * (vel[i] - vel[j])
            out[i] += F
            out[j] -= F
    return out
