"""Numba kernels of the quasi-viscous matrix stepped outside YADE (model units), no YADE import:
the pieces :class:`coupling.matrix_band.MatrixStepper` puts together each step.

Rows: one array per quantity over every disc the matrix law acts on; rows ``[0, n_own)`` are the
discs stepped here (the quasi-viscous matrix), rows ``[n_own, n)`` the YADE discs of the
interface (state read from YADE each step, force handed back).

* :func:`build_neighbours`: a full (both-way) neighbour list, CSR (``start``, ``nbr``), of the
  pairs within ``cutoff (r_i + r_j) + skin``; valid while no disc moved more than skin / 2
  since it was built (:func:`leapfrog` and :func:`load_rows` return the largest displacement).
* :func:`pair_forces`: the pair law of :func:`dem_kernels.viscous.pair_force` for every row, in
  parallel, each disc summing its own pairs (no scatter, so no race and a result that does not
  depend on the thread count). Each pair is evaluated from both ends, and the two evaluations
  are exact negatives of each other (:func:`~dem_kernels.viscous.pair_force`): Newton's third
  law holds bit for bit across the interface.
* :func:`box_sphere`: YADE 2023.02a's ``Ig2_Box_Sphere_ScGeom`` contact (sphere centre outside
  the box: the normal from the closest box point, penetration r - distance; inside: the normal
  of the nearest face), with Eigen's quaternion -> matrix; :func:`wall_contacts` adds
  ``Ip2_FrictMat_FrictMat_FrictPhys`` + ``Law2_ScGeom_FrictPhys_CundallStrack`` forces
  (kn = 2 E_w r E_m r / (E_w r + E_m r), frictionless: normal force kn pen n only) to the discs
  and their opposites to the walls, over the candidate (disc, wall) pairs of
  :func:`wall_candidates`.
* :func:`leapfrog`: YADE's NewtonIntegrator for a disc free in x, y: a = F / m, Cundall's
  non-viscous damping a *= 1 - d sign(a (v + dt a / 2)) (``cundallDamp2nd``), v += dt a,
  x += v dt, in YADE's order of operations (the same doubles come out).
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit, prange

from dem_kernels.viscous import pair_force


@njit(inline="always")
def _sign(x):
    return 1.0 if x > 0.0 else (-1.0 if x < 0.0 else 0.0)


# ---------------------------------------------------------------------- neighbour list
@njit(cache=True)
def bin_discs(pos, cs, cell, order, count, fill):
    """Counting sort of the rows of ``pos`` into square cells of side ``cs``. Returns (nx, ny)
    or (-cells needed, 0) if ``count`` (cells + 1) is too small (nothing sorted)."""
    n = pos.shape[0]
    xmin = pos[0, 0]
    xmax = xmin
    ymin = pos[0, 1]
    ymax = ymin
    for i in range(n):
        xmin = min(xmin, pos[i, 0])
        xmax = max(xmax, pos[i, 0])
        ymin = min(ymin, pos[i, 1])
        ymax = max(ymax, pos[i, 1])
    nx = int((xmax - xmin) / cs) + 1
    ny = int((ymax - ymin) / cs) + 1
    if nx * ny + 1 > count.shape[0] or nx * ny > fill.shape[0]:
        return -(nx * ny), 0
    for c in range(nx * ny + 1):
        count[c] = 0
    for i in range(n):
        c = int((pos[i, 0] - xmin) / cs) * ny + int((pos[i, 1] - ymin) / cs)
        cell[i] = c
        count[c + 1] += 1
    for c in range(nx * ny):
        count[c + 1] += count[c]
    for c in range(nx * ny):
        fill[c] = count[c]
    for i in range(n):
        order[fill[cell[i]]] = i
        fill[cell[i]] += 1
    return nx, ny


@njit(inline="always")
def _near(pos, rad, i, j, cutoff, skin):
    dx = pos[i, 0] - pos[j, 0]
    dy = pos[i, 1] - pos[j, 1]
    lim = cutoff * (rad[i] + rad[j]) + skin
    return dx * dx + dy * dy < lim * lim


@njit(cache=True, parallel=True)
def _count_neighbours(pos, rad, cutoff, skin, cell, order, count, nx, ny, nn):
    n = pos.shape[0]
    for i in prange(n):
        ci = cell[i] // ny
        cj = cell[i] % ny
        m = 0
        for a in range(max(ci - 1, 0), min(ci + 2, nx)):
            for b in range(max(cj - 1, 0), min(cj + 2, ny)):
                c = a * ny + b
                for q in range(count[c], count[c + 1]):
                    j = order[q]
                    if j != i and _near(pos, rad, i, j, cutoff, skin):
                        m += 1
        nn[i] = m


@njit(cache=True, parallel=True)
def _fill_neighbours(pos, rad, cutoff, skin, cell, order, count, nx, ny, start, nbr):
    n = pos.shape[0]
    for i in prange(n):
        ci = cell[i] // ny
        cj = cell[i] % ny
        w = start[i]
        for a in range(max(ci - 1, 0), min(ci + 2, nx)):
            for b in range(max(cj - 1, 0), min(cj + 2, ny)):
                c = a * ny + b
                for q in range(count[c], count[c + 1]):
                    j = order[q]
                    if j != i and _near(pos, rad, i, j, cutoff, skin):
                        nbr[w] = j
                        w += 1


@njit(cache=True)
def _prefix(nn, start):
    start[0] = 0
    for i in range(nn.shape[0]):
        start[i + 1] = start[i] + nn[i]
    return start[nn.shape[0]]


class NeighbourList:
    """Work arrays and the CSR list of :func:`build_neighbours` (grown when needed; nothing is
    allocated while the list stays valid)."""

    def __init__(self, n: int, cells: int = 4096, per_disc: int = 12):
        self.cell = np.empty(n, np.int64)
        self.order = np.empty(n, np.int64)
        self.nn = np.empty(n, np.int64)
        self.start = np.zeros(n + 1, np.int64)
        self.nbr = np.empty(per_disc * max(n, 1), np.int64)
        self._cells(cells)
        self.builds = 0

    def _cells(self, c: int) -> None:
        self.count = np.zeros(c + 1, np.int64)
        self.fill = np.empty(c, np.int64)

    def build(self, pos, rad, cutoff: float, skin: float) -> int:
        """Pairs within cutoff (r_i + r_j) + skin of the rows of ``pos``; returns the list length
        (every pair twice)."""
        n = pos.shape[0]
        if n == 0:
            self.start[:] = 0
            return 0
        cs = 2.0 * float(rad.max()) * max(cutoff, 1.0) + skin
        while True:
            nx, ny = bin_discs(pos, cs, self.cell, self.order, self.count, self.fill)
            if nx > 0:
                break
            self._cells(2 * -nx)
        _count_neighbours(pos, rad, cutoff, skin, self.cell, self.order, self.count, nx, ny,
                          self.nn)
        total = _prefix(self.nn, self.start)
        if total > self.nbr.shape[0]:
            self.nbr = np.empty(int(1.5 * total) + 16, np.int64)
        _fill_neighbours(pos, rad, cutoff, skin, self.cell, self.order, self.count, nx, ny,
                         self.start, self.nbr)
        self.builds += 1
        return int(total)


# ---------------------------------------------------------------------- forces
@njit(cache=True, parallel=True)
def pair_forces(pos, vel, rad, double, k, alpha, cutoff, dash_half, start, nbr, out):
    """out[i] = sum over the listed pairs (i, j) of the matrix pair force on i (overwritten)."""
    n = pos.shape[0]
    for i in prange(n):
        fx = 0.0
        fy = 0.0
        for q in range(start[i], start[i + 1]):
            j = nbr[q]
            px, py, hit = pair_force(pos[i, 0] - pos[j, 0], pos[i, 1] - pos[j, 1],
                                     vel[i, 0] - vel[j, 0], vel[i, 1] - vel[j, 1],
                                     rad[i] + rad[j], cutoff, k, alpha,
                                     double[i] and double[j], dash_half)
            if hit:
                fx += px
                fy += py
        out[i, 0] = fx
        out[i, 1] = fy


@njit(inline="always")
def _rotation(qx, qy, qz, qw):
    """Eigen's Quaternion::toRotationMatrix (row-major tuple of 9)."""
    tx = 2.0 * qx
    ty = 2.0 * qy
    tz = 2.0 * qz
    twx = tx * qw
    twy = ty * qw
    twz = tz * qw
    txx = tx * qx
    txy = ty * qx
    txz = tz * qx
    tyy = ty * qy
    tyz = tz * qy
    tzz = tz * qz
    return (1.0 - (tyy + tzz), txy - twz, txz + twy,
            txy + twz, 1.0 - (txx + tzz), tyz - twx,
            txz - twy, tyz + twx, 1.0 - (txx + tyy))


@njit(cache=True)
def box_sphere(wall, ext, sx, sy, sz, r):
    """YADE's Box-Sphere contact geometry. ``wall``: box state (x, y, z, qx, qy, qz, qw);
    ``ext``: half extents (3,); sphere centre (sx, sy, sz), radius r. Returns
    (inside, distance, penetration, nx, ny, nz): ``distance`` from the centre to the box (0 if
    the centre is inside), penetration depth (> 0: the sphere overlaps), n the contact normal
    from the box towards the sphere (the direction of the force on the sphere)."""
    r00, r01, r02, r10, r11, r12, r20, r21, r22 = _rotation(wall[3], wall[4], wall[5], wall[6])
    rx = sx - wall[0]
    ry = sy - wall[1]
    rz = sz - wall[2]
    # local = R^T rel (Eigen's 3-term sums; the z terms are exact zeros for our walls)
    lx = r00 * rx + r10 * ry + r20 * rz
    ly = r01 * rx + r11 * ry + r21 * rz
    lz = r02 * rx + r12 * ry + r22 * rz
    inside = True
    if lx < -ext[0]:
        lx = -ext[0]
        inside = False
    if lx > ext[0]:
        lx = ext[0]
        inside = False
    if ly < -ext[1]:
        ly = -ext[1]
        inside = False
    if ly > ext[1]:
        ly = ext[1]
        inside = False
    if lz < -ext[2]:
        lz = -ext[2]
        inside = False
    if lz > ext[2]:
        lz = ext[2]
        inside = False
    if inside:
        mind = ext[0] - abs(lx)
        idx = 0
        tt = ext[1] - abs(ly)
        if tt < mind:
            mind = tt
            idx = 1
        tt = ext[2] - abs(lz)
        if tt < mind:
            mind = tt
            idx = 2
        lv = lx if idx == 0 else (ly if idx == 1 else lz)
        sgn = 1.0 if lv > 0.0 else -1.0
        # normal = R e_idx sgn, normalized
        if idx == 0:
            nx, ny, nz = r00 * sgn, r10 * sgn, r20 * sgn
        elif idx == 1:
            nx, ny, nz = r01 * sgn, r11 * sgn, r21 * sgn
        else:
            nx, ny, nz = r02 * sgn, r12 * sgn, r22 * sgn
        q = math.sqrt(nx * nx + ny * ny + nz * nz)
        nx /= q
        ny /= q
        nz /= q
        p1x, p1y, p1z = sx + nx * mind, sy + ny * mind, sz + nz * mind
        p2x, p2y, p2z = sx - nx * r, sy - ny * r, sz - nz * r
        dx, dy, dz = p1x - p2x, p1y - p2y, p1z - p2z
        pen = math.sqrt(dx * dx + dy * dy + dz * dz)
        return True, 0.0, pen, dx / pen, dy / pen, dz / pen
    # closest box point (global orientation, box origin) minus the relative position
    cx = (r00 * lx + r01 * ly + r02 * lz) - rx
    cy = (r10 * lx + r11 * ly + r12 * lz) - ry
    cz = (r20 * lx + r21 * ly + r22 * lz) - rz
    dist = math.sqrt(cx * cx + cy * cy + cz * cz)
    if dist == 0.0:
        return False, 0.0, r, 0.0, 0.0, 0.0
    return False, dist, r - dist, -(cx / dist), -(cy / dist), -(cz / dist)


@njit(cache=True)
def wall_candidates(pos, rad, n_own, walls, ext, skin, wc_disc, wc_wall):
    """(disc, wall) pairs of the own rows whose centre lies within r + skin of a wall box (or
    inside it), into wc_disc, wc_wall; returns their number, or -(needed) if the arrays are too
    short."""
    m = 0
    nw = walls.shape[0]
    # each wall's axis-aligned bounding box, grown by the largest reach: a cheap first test
    lo = np.empty((nw, 2))
    hi = np.empty((nw, 2))
    reach = skin
    for i in range(n_own):
        reach = max(reach, rad[i] + skin)
    for w in range(nw):
        r00, r01, r02, r10, r11, r12, _a, _b, _c = _rotation(walls[w, 3], walls[w, 4],
                                                             walls[w, 5], walls[w, 6])
        hx = abs(r00) * ext[w, 0] + abs(r01) * ext[w, 1] + abs(r02) * ext[w, 2]
        hy = abs(r10) * ext[w, 0] + abs(r11) * ext[w, 1] + abs(r12) * ext[w, 2]
        lo[w, 0] = walls[w, 0] - hx - 2.0 * reach
        hi[w, 0] = walls[w, 0] + hx + 2.0 * reach
        lo[w, 1] = walls[w, 1] - hy - 2.0 * reach
        hi[w, 1] = walls[w, 1] + hy + 2.0 * reach
    for i in range(n_own):
        for w in range(nw):
            if (pos[i, 0] < lo[w, 0] or pos[i, 0] > hi[w, 0] or pos[i, 1] < lo[w, 1]
                    or pos[i, 1] > hi[w, 1]):
                continue
            inside, dist, _pen, _nx, _ny, _nz = box_sphere(walls[w], ext[w], pos[i, 0],
                                                           pos[i, 1], 0.0, rad[i])
            if inside or dist < rad[i] + skin:
                if m < wc_disc.shape[0]:
                    wc_disc[m] = i
                    wc_wall[m] = w
                m += 1
    return m if m <= wc_disc.shape[0] else -m


@njit(cache=True)
def wall_contacts(pos, rad, young_disc, walls, ext, wall_young, wc_disc, wc_wall, n_wc, out,
                  wall_force):
    """Frictional-law (frictionless) contact forces of the candidate pairs: kn pen n added to
    out[disc], its opposite to wall_force[wall] (overwritten). Returns the number of contacts."""
    for w in range(wall_force.shape[0]):
        wall_force[w, 0] = 0.0
        wall_force[w, 1] = 0.0
    n_c = 0
    for q in range(n_wc):
        i = wc_disc[q]
        w = wc_wall[q]
        _inside, _dist, pen, nx, ny, _nz = box_sphere(walls[w], ext[w], pos[i, 0], pos[i, 1],
                                                      0.0, rad[i])
        if pen <= 0.0:
            continue
        kna = wall_young[w] * rad[i]
        knb = young_disc * rad[i]
        fn = 2.0 * kna * knb / (kna + knb) * pen
        fx = fn * nx
        fy = fn * ny
        out[i, 0] += fx
        out[i, 1] += fy
        wall_force[w, 0] -= fx
        wall_force[w, 1] -= fy
        n_c += 1
    return n_c


@njit(cache=True)
def wall_stiffness(pos, rad, young_disc, poisson_disc, walls, ext, wall_young, wall_poisson,
                   wc_disc, wc_wall, n_wc, kt):
    """kt[i] += kn + ks of each overlapping candidate (disc, wall) pair: the stiffness YADE's
    critical-step estimate counts for a disc-wall contact (ks = 2 ksa ksb / (ksa + ksb),
    ks_x = kn_x poisson_x, as ``Ip2_FrictMat_FrictMat_FrictPhys``)."""
    for q in range(n_wc):
        i = wc_disc[q]
        w = wc_wall[q]
        _inside, _dist, pen, _nx, _ny, _nz = box_sphere(walls[w], ext[w], pos[i, 0], pos[i, 1],
                                                        0.0, rad[i])
        if pen < 0.0:
            continue
        kna = wall_young[w] * rad[i]
        knb = young_disc * rad[i]
        ksa = kna * wall_poisson[w]
        ksb = knb * poisson_disc
        kt[i] += 2.0 * kna * knb / (kna + knb) + 2.0 * ksa * ksb / (ksa + ksb)


# ---------------------------------------------------------------------- time integration
@njit(cache=True, parallel=True)
def leapfrog(pos, vel, force, mass, n_own, dt, damping, pos_ref, chunk_max):
    """YADE's NewtonIntegrator step of the own rows (x, y free): returns the largest
    displacement of an own row since ``pos_ref`` (the neighbour list's build)."""
    nch = chunk_max.shape[0]
    for c in prange(nch):
        lo = c * n_own // nch
        hi = (c + 1) * n_own // nch
        m2 = 0.0
        for i in range(lo, hi):
            for d in range(2):
                a = force[i, d] / mass[i]
                if damping != 0.0:
                    a *= 1.0 - damping * _sign(a * (vel[i, d] + 0.5 * dt * a))
                vel[i, d] = vel[i, d] + dt * a
                pos[i, d] = pos[i, d] + vel[i, d] * dt
            dx = pos[i, 0] - pos_ref[i, 0]
            dy = pos[i, 1] - pos_ref[i, 1]
            m2 = max(m2, dx * dx + dy * dy)
        chunk_max[c] = m2
    m2 = 0.0
    for c in range(nch):
        m2 = max(m2, chunk_max[c])
    return math.sqrt(m2)


@njit(cache=True)
def load_rows(vals, row0, pos, vel, pos_ref):
    """Rows row0.. of pos, vel from YADE's bulk state rows ``vals`` (M, 13: pos, vel, ...);
    returns their largest displacement since ``pos_ref``."""
    m2 = 0.0
    for k in range(vals.shape[0]):
        r = row0 + k
        pos[r, 0] = vals[k, 0]
        pos[r, 1] = vals[k, 1]
        vel[r, 0] = vals[k, 3]
        vel[r, 1] = vals[k, 4]
        dx = pos[r, 0] - pos_ref[r, 0]
        dy = pos[r, 1] - pos_ref[r, 1]
        m2 = max(m2, dx * dx + dy * dy)
    return math.sqrt(m2)


@njit(cache=True)
def load_walls(vals, walls):
    """Wall box states (x, y, z, qx, qy, qz, qw) from YADE's bulk rows (pos, vel, angVel, ori)."""
    for w in range(vals.shape[0]):
        walls[w, 0] = vals[w, 0]
        walls[w, 1] = vals[w, 1]
        walls[w, 2] = vals[w, 2]
        for c in range(4):
            walls[w, 3 + c] = vals[w, 9 + c]


@njit(cache=True)
def wall_motion(walls, walls_ref, reach):
    """Largest displacement of any point of a wall box within ``reach[w]`` of its centre since
    ``walls_ref``: centre displacement + rotation angle x reach."""
    out = 0.0
    for w in range(walls.shape[0]):
        dx = walls[w, 0] - walls_ref[w, 0]
        dy = walls[w, 1] - walls_ref[w, 1]
        dz = walls[w, 2] - walls_ref[w, 2]
        dot = 0.0
        for c in range(4):
            dot += walls[w, 3 + c] * walls_ref[w, 3 + c]
        ang = 2.0 * math.acos(min(1.0, abs(dot)))
        out = max(out, math.sqrt(dx * dx + dy * dy + dz * dz) + ang * reach[w])
    return out


@njit(cache=True)
def kinetic_energy(vel, mass, n_own):
    """sum 1/2 m v^2 of the own rows (translation only: they carry no spin)."""
    e = 0.0
    for i in range(n_own):
        e += 0.5 * mass[i] * (vel[i, 0] * vel[i, 0] + vel[i, 1] * vel[i, 1])
    return e
