"""Cell-linked-list neighbour search in numba, O(N), with periodic or bounded directions.

Particles are binned into cells of edge >= kernel support + skin (a counting sort, O(N), serial
because it is memory bound and cheap). Every particle then scans its own and the adjacent cells
(3^d) in parallel and stores Verlet candidates within support + skin. At every force evaluation
a cheap pass keeps the candidates inside the support and caches, per pair, the separation
x_i - x_j (minimum image in periodic directions), W_ij and F_ij = (1/r) dW/dr, so the two or
three physics passes per evaluation do not repeat the distance and kernel work. The cell scan
is redone only when a particle has moved more than half the skin. That update (rebuild test,
cell scan, refresh) is the numba function ``update_rows``, called by ``NeighbourList.update``
and as the first pass of every force evaluation (``stepper.evaluate``).

Layout is "gather": row i holds the neighbours j of i and each pair appears in both rows, so
every physics pass runs in ``prange`` without write conflicts (a half pair list would need
atomic or per-thread scatter). The choice was measured against a direct cell loop without any
list, see ``benchmarks/sph/neighbour_strategy.py`` and the numbers in ``sph_plugin/README.md``.
"""

from __future__ import annotations

import math

import numba as nb
import numpy as np

from . import kernels

#: statuses of ``update_rows``: the rows are current, or a candidate / neighbour row would be
#: longer than its array (nothing usable was written; enlarge and call again)
OK, GROW_CANDIDATES, GROW_NEIGHBOURS = 0, 1, 2
#: indices into the int64 ``counters`` array of a NeighbourList: candidate rebuilds, updates,
#: ordered pairs listed (summed over updates), the row width the last overflow needed, and 1
#: while the candidates must be rebuilt regardless of displacement (new list, enlarged
#: candidate rows, rows added)
N_BUILDS, N_UPDATES, N_PAIRS, LARGEST, STALE = 0, 1, 2, 3, 4
N_COUNTERS = 5


class CellGrid:
    """Geometry of the cell grid over an axis-aligned domain [lo, hi] [m].

    Args:
        lo, hi: domain corners [m], length d each. Bounded directions must contain every
            particle (the guards stop a run when a fluid particle leaves them).
        periodic: per direction, True if the domain is periodic there (period hi - lo).
        support: kernel support radius [m]; cells are at least this large.
    """

    def __init__(self, lo, hi, periodic, support: float):
        self.lo = np.asarray(lo, dtype=np.float64)
        self.hi = np.asarray(hi, dtype=np.float64)
        self.dim = self.lo.size
        self.periodic = np.asarray(periodic, dtype=np.bool_).reshape(self.dim)
        self.box = self.hi - self.lo
        if np.any(self.box <= 0):
            raise ValueError("domain hi must exceed lo in every direction")
        ncell = np.ones(3, dtype=np.int64)
        for d in range(self.dim):
            ncell[d] = max(1, int(math.floor(self.box[d] / support)))
            if self.periodic[d] and ncell[d] < 3:
                # with fewer than 3 cells the +-1 cell offsets would visit a cell twice
                raise ValueError(
                    f"periodic length {self.box[d]:g} m in direction {d} must be >= 3 x the "
                    f"kernel support ({support:g} m)"
                )
        self.ncell = ncell
        self.inv_cell = np.ones(3)
        self.inv_cell[: self.dim] = ncell[: self.dim] / self.box
        self.support = float(support)
        self.periodic_i8 = self.periodic.astype(np.int8)

    @property
    def n_cells(self) -> int:
        return int(self.ncell.prod())


@nb.njit(cache=True, inline="always")
def cell_coords(x, i, lo, inv_cell, ncell, periodic):
    """Integer cell coordinates (k0, k1, k2) of row i of x [m]: wrapped in periodic directions,
    clamped to the grid otherwise (unused directions are 0)."""
    dim = x.shape[1]
    k0 = 0
    k1 = 0
    k2 = 0
    for d in range(dim):
        k = int(math.floor((x[i, d] - lo[d]) * inv_cell[d]))
        if periodic[d]:
            k = k % ncell[d]
        elif k < 0:
            k = 0
        elif k >= ncell[d]:
            k = ncell[d] - 1
        if d == 0:
            k0 = k
        elif d == 1:
            k1 = k
        else:
            k2 = k
    return k0, k1, k2


@nb.njit(cache=True)
def bin_particles(x, lo, inv_cell, ncell, periodic, cell_of, cell_start, order):
    """Counting sort of particles into cells.

    Fills ``cell_of[i]`` (cell of particle i), ``cell_start`` (length n_cells + 1; particles of
    cell c are ``order[cell_start[c]:cell_start[c+1]]``) and ``order``. No allocation.
    """
    n, dim = x.shape
    n_cells = ncell[0] * ncell[1] * ncell[2]
    for c in range(n_cells + 1):
        cell_start[c] = 0
    for i in range(n):
        k0, k1, k2 = cell_coords(x, i, lo, inv_cell, ncell, periodic)
        c = (k2 * ncell[1] + k1) * ncell[0] + k0
        cell_of[i] = c
        cell_start[c + 1] += 1
    for c in range(n_cells):
        cell_start[c + 1] += cell_start[c]
    # scatter: cell_start[c] serves as the cursor of cell c, so no extra array is needed;
    # afterwards cell_start[c] holds the old cell_start[c + 1] and is shifted back.
    for i in range(n):
        c = cell_of[i]
        order[cell_start[c]] = i
        cell_start[c] += 1
    for c in range(n_cells, 0, -1):
        cell_start[c] = cell_start[c - 1]
    cell_start[0] = 0


@nb.njit(parallel=True, cache=True)
def build_candidates(x, cell_of, cell_start, order, ncell, periodic, box, radius, cand, ncand):
    """Verlet candidate rows: every j within ``radius`` [m] (support + skin) of i, in
    ascending j.

    Scans the 3^d cells around the cell of i. In periodic directions the image shift is taken
    from the cell wrap, which avoids a division per candidate. Returns the largest row length;
    rows are truncated if it exceeds ``cand.shape[1]`` (the caller enlarges and repeats).
    """
    n, dim = x.shape
    maxn = cand.shape[1]
    r2max = radius * radius
    for i in nb.prange(n):
        c = cell_of[i]
        k0 = c % ncell[0]
        k1 = (c // ncell[0]) % ncell[1]
        k2 = c // (ncell[0] * ncell[1])
        cnt = 0
        lo1 = -1 if dim >= 2 else 0
        hi1 = 2 if dim >= 2 else 1
        lo2 = -1 if dim >= 3 else 0
        hi2 = 2 if dim >= 3 else 1
        for o2 in range(lo2, hi2):
            c2 = k2 + o2
            s2 = 0.0
            if dim >= 3:
                if c2 < 0 or c2 >= ncell[2]:
                    if not periodic[2]:
                        continue
                    s2 = box[2] if c2 < 0 else -box[2]
                    c2 = c2 % ncell[2]
            for o1 in range(lo1, hi1):
                c1 = k1 + o1
                s1 = 0.0
                if dim >= 2:
                    if c1 < 0 or c1 >= ncell[1]:
                        if not periodic[1]:
                            continue
                        s1 = box[1] if c1 < 0 else -box[1]
                        c1 = c1 % ncell[1]
                for o0 in range(-1, 2):
                    c0 = k0 + o0
                    s0 = 0.0
                    if c0 < 0 or c0 >= ncell[0]:
                        if not periodic[0]:
                            continue
                        s0 = box[0] if c0 < 0 else -box[0]
                        c0 = c0 % ncell[0]
                    cc = (c2 * ncell[1] + c1) * ncell[0] + c0
                    for s in range(cell_start[cc], cell_start[cc + 1]):
                        j = order[s]
                        if j == i:
                            continue
                        d = x[i, 0] - x[j, 0] + s0
                        r2 = d * d
                        if dim >= 2:
                            d = x[i, 1] - x[j, 1] + s1
                            r2 += d * d
                        if dim >= 3:
                            d = x[i, 2] - x[j, 2] + s2
                            r2 += d * d
                        if r2 < r2max:
                            if cnt < maxn:
                                cand[i, cnt] = j
                            cnt += 1
        ncand[i] = cnt
        # rows in ascending j: every later sum over a row then runs in an order that does not
        # depend on when (from which positions) the list was built, so a run rebuilt from a
        # checkpoint adds in the same order as the uninterrupted run (bit-identical resume).
        # Insertion sort in place: rows are short (~30-50) and builds rare.
        m = min(cnt, maxn)
        for a in range(1, m):
            key = cand[i, a]
            b = a - 1
            while b >= 0 and cand[i, b] > key:
                cand[i, b + 1] = cand[i, b]
                b -= 1
            cand[i, b + 1] = key
    largest = 0
    for i in range(n):
        if ncand[i] > largest:
            largest = ncand[i]
    return largest


@nb.njit(parallel=True, cache=True)
def refresh_neighbours(x, cand, ncand, periodic, box, kid, h, sigma_d, nbr, ndx, nw, nf, nn):
    """From the candidates keep the pairs inside the kernel support and cache their data.

    Row i, entry k < nn[i]: ``nbr = j``, ``ndx = x_i - x_j`` [m] (minimum image), ``nw = W_ij``
    [m^-d], ``nf = (1/r) dW/dr`` [m^-(d+2)]. Returns the largest row length.
    """
    n, dim = x.shape
    maxn = nbr.shape[1]
    support = kernels.support_q(kid) * h
    s2 = support * support
    inv_h = 1.0 / h
    wscale = sigma_d / h**dim
    fscale = sigma_d / h ** (dim + 2)
    # positions are wrapped into the box, so |x_i - x_j| < L and one conditional shift gives
    # the minimum image (cheaper than rint)
    hb0 = 0.5 * box[0]
    hb1 = 0.5 * box[1] if dim > 1 else 0.0
    hb2 = 0.5 * box[2] if dim > 2 else 0.0
    for i in nb.prange(n):
        cnt = 0
        for k in range(ncand[i]):
            j = cand[i, k]
            d0 = x[i, 0] - x[j, 0]
            if periodic[0]:
                if d0 > hb0:
                    d0 -= box[0]
                elif d0 < -hb0:
                    d0 += box[0]
            r2 = d0 * d0
            d1 = 0.0
            d2 = 0.0
            if dim > 1:
                d1 = x[i, 1] - x[j, 1]
                if periodic[1]:
                    if d1 > hb1:
                        d1 -= box[1]
                    elif d1 < -hb1:
                        d1 += box[1]
                r2 += d1 * d1
            if dim > 2:
                d2 = x[i, 2] - x[j, 2]
                if periodic[2]:
                    if d2 > hb2:
                        d2 -= box[2]
                    elif d2 < -hb2:
                        d2 += box[2]
                r2 += d2 * d2
            if r2 >= s2:
                continue
            if cnt < maxn:
                nbr[i, cnt] = j
                ndx[i, cnt, 0] = d0
                if dim > 1:
                    ndx[i, cnt, 1] = d1
                if dim > 2:
                    ndx[i, cnt, 2] = d2
                wq, fq = kernels.shape_and_derivative_over_q(kid, dim, math.sqrt(r2) * inv_h)
                nw[i, cnt] = wscale * wq
                nf[i, cnt] = fscale * fq
            cnt += 1
        nn[i] = cnt
    largest = 0
    for i in range(n):
        if nn[i] > largest:
            largest = nn[i]
    return largest


@nb.njit(cache=True)
def max_displacement(x, x_ref, periodic, box) -> float:
    """Largest distance [m] a particle moved since ``x_ref`` (minimum image). Serial: O(N) and
    memory bound; a parallel max would need a scratch array."""
    n, dim = x.shape
    worst = 0.0
    for i in range(n):
        r2 = 0.0
        for d in range(dim):
            dd = x[i, d] - x_ref[i, d]
            if periodic[d]:
                dd -= box[d] * np.rint(dd / box[d])
            r2 += dd * dd
        if r2 > worst:
            worst = r2
    return math.sqrt(worst)


@nb.njit(cache=True)
def count_pairs(nn) -> int:
    """Number of ordered neighbour pairs (i, j) in the list (each unordered pair counts twice)."""
    s = 0
    for i in range(nn.shape[0]):
        s += nn[i]
    return s


@nb.njit(cache=True)
def update_rows(x, lo, inv_cell, ncell, periodic, box, kid, h, sigma_d, radius, skin, cell_of,
                cell_start, order, cand, ncand, x_ref, nbr, ndx, nw, nf, nn, counters):
    """Make the neighbour rows current for positions x [m]: the neighbour update of every force
    evaluation.

    The Verlet candidates within ``radius`` [m] (support + skin) are rebuilt from the cells when
    ``counters[STALE]`` is set, when ``skin`` [m] is 0, or when a particle has moved more than
    skin/2 since the last build (then no pair can have entered the support unseen); otherwise the
    stored candidates are reused. Then the kernel-support rows are refreshed from the
    candidates. Returns OK, or GROW_CANDIDATES / GROW_NEIGHBOURS with the needed width in
    ``counters[LARGEST]`` when a row does not fit (the caller enlarges that array and calls
    again; the result is the same as if it had fitted). No allocation.
    """
    counters[N_UPDATES] += 1
    rebuild = counters[STALE] != 0 or skin <= 0.0
    if not rebuild:
        rebuild = 2.0 * max_displacement(x, x_ref, periodic, box) > skin
    if rebuild:
        bin_particles(x, lo, inv_cell, ncell, periodic, cell_of, cell_start, order)
        largest = build_candidates(x, cell_of, cell_start, order, ncell, periodic, box, radius,
                                   cand, ncand)
        if largest > cand.shape[1]:
            counters[LARGEST] = largest
            counters[STALE] = 1
            return GROW_CANDIDATES
        n, dim = x.shape
        for i in range(n):
            for d in range(dim):
                x_ref[i, d] = x[i, d]
        counters[STALE] = 0
        counters[N_BUILDS] += 1
    largest = refresh_neighbours(x, cand, ncand, periodic, box, kid, h, sigma_d, nbr, ndx, nw,
                                 nf, nn)
    if largest > nbr.shape[1]:
        counters[LARGEST] = largest
        return GROW_NEIGHBOURS
    counters[N_PAIRS] += count_pairs(nn[: x.shape[0]])
    return OK


class NeighbourList:
    """Preallocated cell list, Verlet candidate list and kernel-support neighbour list.

    ``update(x)`` rebuilds the candidates (cell scan, radius = support + skin) only when some
    particle has moved more than skin/2 since the last build, and otherwise just refreshes the
    neighbour rows from the candidates; the result is identical to a full rebuild. Arrays are
    allocated once and enlarged only when a row outgrows them (not in a steady run). The solver
    and the coupling bridge hand these arrays to ``update_rows`` inside their numba force
    evaluation (``stepper.evaluate``) and call ``grow`` when it asks for wider rows.

    Args:
        grid: CellGrid whose cells are at least support + skin wide.
        n: number of particles (rows); kernel, h [m]: the kernel and smoothing length.
        skin: Verlet skin [m]; 0 rebuilds the candidates at every update.
    """

    def __init__(self, grid: CellGrid, n: int, kernel: str | int, h: float, skin: float = 0.0):
        self.grid = grid
        self.kid = kernels.kernel_id(kernel)
        self.h = float(h)
        self.support = kernels.support_radius(self.kid, h)
        self.skin = float(skin)
        if grid.support < self.support + self.skin - 1e-12 * self.support:
            raise ValueError("cell size must be >= kernel support + skin")
        self.sigma_d = kernels.sigma(self.kid, grid.dim)
        self.n = n
        dim = grid.dim
        self.cell_of = np.zeros(n, dtype=np.int64)
        self.cell_start = np.zeros(grid.n_cells + 1, dtype=np.int64)
        self.order = np.zeros(n, dtype=np.int64)
        self.ncand = np.zeros(n, dtype=np.int64)
        self.nn = np.zeros(n, dtype=np.int64)
        self.x_ref = np.zeros((n, dim))
        self.cand = np.zeros((n, 8), dtype=np.int32)
        self._allocate(8)
        #: builds, updates, pairs, largest row, stale flag (indices N_BUILDS ... STALE)
        self.counters = np.zeros(N_COUNTERS, dtype=np.int64)
        self.counters[STALE] = 1

    def _allocate(self, width: int):
        n, dim = self.n, self.grid.dim
        self.nbr = np.zeros((n, width), dtype=np.int32)
        self.ndx = np.zeros((n, width, dim))
        self.nw = np.zeros((n, width))
        self.nf = np.zeros((n, width))

    @property
    def width(self) -> int:
        return self.nbr.shape[1]

    @property
    def builds(self) -> int:
        """Number of candidate (cell-scan) rebuilds so far."""
        return int(self.counters[N_BUILDS])

    @property
    def updates(self) -> int:
        """Number of updates so far (an update repeated after enlarging the rows counts twice)."""
        return int(self.counters[N_UPDATES])

    def invalidate(self) -> None:
        """Rebuild the candidates at the next update (rows were added or their particles
        replaced, so the displacement test against ``x_ref`` does not apply)."""
        self.counters[STALE] = 1

    def grow(self, status: int) -> None:
        """Enlarge the rows ``update_rows`` reported too short (status GROW_CANDIDATES or
        GROW_NEIGHBOURS) to 1.25 x the needed width + 4, headroom so that compression does not
        force another reallocation soon. The caller re-packs any bundle holding the arrays."""
        width = int(self.counters[LARGEST] * 1.25) + 4
        if status == GROW_CANDIDATES:
            self.cand = np.zeros((self.n, width), dtype=np.int32)
        elif status == GROW_NEIGHBOURS:
            self._allocate(width)
        else:
            raise ValueError(f"not a grow status: {status}")

    def update(self, x: np.ndarray) -> None:
        """Make the neighbour rows current for positions x [m], shape (N, d)."""
        g = self.grid
        while True:
            status = update_rows(x, g.lo, g.inv_cell, g.ncell, g.periodic_i8, g.box, self.kid,
                                 self.h, self.sigma_d, self.support + self.skin, self.skin,
                                 self.cell_of, self.cell_start, self.order, self.cand,
                                 self.ncand, self.x_ref, self.nbr, self.ndx, self.nw, self.nf,
                                 self.nn, self.counters)
            if status == OK:
                return
            self.grow(status)

    def n_pairs(self) -> int:
        """Ordered neighbour pairs currently stored (each unordered pair counts twice)."""
        return int(count_pairs(self.nn))

    def nbytes(self) -> int:
        """Memory held by the list and cell arrays [bytes]."""
        arrays = (self.cell_of, self.cell_start, self.order, self.ncand, self.nn, self.x_ref,
                  self.cand, self.nbr, self.ndx, self.nw, self.nf, self.counters)
        return sum(a.nbytes for a in arrays)


def grid_and_list(domain, kid: int, h: float, skin_fraction: float, capacity: int):
    """Cell grid and Verlet list for kernel ``kid`` of smoothing length ``h`` [m] on ``domain``.

    The skin is ``skin_fraction`` x the kernel support, reduced along periodic directions so that
    the grid keeps >= 3 cells of support + skin there. Returns (support, skin, grid, nlist)."""
    support = kernels.support_radius(kid, h)
    skin = skin_fraction * support
    for d in range(domain.dim):
        if domain.periodic[d]:
            skin = min(skin, max((domain.hi[d] - domain.lo[d]) / 3.0 - support, 0.0))
    grid = CellGrid(domain.lo, domain.hi, domain.periodic, support + skin)
    return support, skin, grid, NeighbourList(grid, capacity, kid, h, skin=skin)
