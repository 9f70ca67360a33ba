"""Neighbour strategy: stored (Verlet) neighbour rows vs a direct cell loop, measured.

The solver needs two pair passes per force evaluation (boundary fields / strain rate, then the
momentum + continuity pass). Options compared on a periodic 2D fluid box (quintic, h = dx):

* ``verlet_list``: candidates within support + skin rebuilt only after moving skin/2 (cost
  amortised, reported separately), then per evaluation a refresh pass caching x_ij, W, F and
  the physics passes reading the cached rows (what ``sph_plugin`` does: the physics passes
  timed are the solver's own, ``stepper.sph_passes``, with its EOS pass);
* ``list_no_skin``: the same rows rebuilt from the cells at every evaluation;
* ``direct_cells``: no list, every physics pass scans the 3^d cells and evaluates the kernel
  itself (implemented here, for this comparison only, for the pressure + Morris + continuity
  pass). ``passes`` = 1 or 2 such scans per evaluation.

Output CSV columns: strategy, n_particles, passes, eval_s, us_per_particle, relative_to_best.
"""

from __future__ import annotations

import argparse
import csv
import json
import math
import sys
import time
from pathlib import Path

import numba as nb
import numpy as np

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT))

from sph_plugin import (  # noqa: E402
    Domain,
    Solver,
    SPHConfig,
    TimestepControl,
    kernels,  # noqa: E402
)
from sph_plugin import neighbours as nbs  # noqa: E402
from sph_plugin import stepper as sp  # noqa: E402
from sph_plugin.boundaries import fluid_block  # noqa: E402


@nb.njit(parallel=True, cache=True)
def direct_cell_rates(x, v, rho, p, m, mu, cell_of, cell_start, order, ncell, box, h, sigma_d,
                      acc, drho):
    """Pressure + Morris viscosity + continuity for a 2D fully periodic box, scanning cells."""
    n = x.shape[0]
    support = 3.0 * h
    s2 = support * support
    eta2 = 0.01 * h * h
    fscale = sigma_d / h**4
    inv_h = 1.0 / h
    for i in nb.prange(n):
        c = cell_of[i]
        k0 = c % ncell[0]
        k1 = c // ncell[0]
        a0 = 0.0
        a1 = 0.0
        dr = 0.0
        pri = p[i] / (rho[i] * rho[i])
        for o1 in range(-1, 2):
            c1 = k1 + o1
            s1 = 0.0
            if c1 < 0:
                s1 = box[1]
            elif c1 >= ncell[1]:
                s1 = -box[1]
            c1 = c1 % ncell[1]
            for o0 in range(-1, 2):
                c0 = k0 + o0
                s0 = 0.0
                if c0 < 0:
                    s0 = box[0]
                elif c0 >= ncell[0]:
                    s0 = -box[0]
                c0 = c0 % ncell[0]
                cc = c1 * ncell[0] + c0
                for s in range(cell_start[cc], cell_start[cc + 1]):
                    j = order[s]
                    if j == i:
                        continue
                    d0 = x[i, 0] - x[j, 0] + s0
                    d1 = x[i, 1] - x[j, 1] + s1
                    r2 = d0 * d0 + d1 * d1
                    if r2 >= s2:
                        continue
                    f = fscale * kernels.shape_derivative_over_q(0, 2, math.sqrt(r2) * inv_h)
                    u0 = v[i, 0] - v[j, 0]
                    u1 = v[i, 1] - v[j, 1]
                    dr += m[j] * (u0 * d0 + u1 * d1) * f
                    g = -m[j] * (pri + p[j] / (rho[j] * rho[j])) * f
                    vis = m[j] * (mu[i] + mu[j]) * r2 * f / (rho[i] * rho[j] * (r2 + eta2))
                    a0 += g * d0 + vis * u0
                    a1 += g * d1 + vis * u1
        acc[i, 0] = a0
        acc[i, 1] = a1
        drho[i] = dr


def make_box(side):
    dx = 1.0 / side
    st = fluid_block((0.0, 0.0), (1.0, 1.0), dx, 1000.0, mu=1.0)
    rng = np.random.default_rng(0)
    st.x += rng.uniform(-0.05, 0.05, st.x.shape) * dx
    st.v[:] = rng.normal(scale=0.01, size=st.v.shape)
    dom = Domain(lo=(0.0, 0.0), hi=(1.0, 1.0), periodic=(True, True))
    return Solver(st, SPHConfig(domain=dom, h=dx, c0=1.0, rho0=1000.0,
                                timestep=TimestepControl(dt_max=1e-3 * dx)))


def best_of(fn, reps=7):
    fn()
    best = math.inf
    for _ in range(reps):
        t0 = time.perf_counter()
        fn()
        best = min(best, time.perf_counter() - t0)
    return best


def measure(side):
    s = make_box(side)
    s.evaluate()
    a, p = s.arrays, s.params
    n = s.state.n

    def physics():  # the solver's passes on the current rows (no neighbour update)
        sp.sph_passes(a, p)

    def refresh():
        nbs.refresh_neighbours(a.x, a.cand, a.ncand, a.periodic, a.box, p.kid, p.h, p.sigma_d,
                               a.nbr, a.ndx, a.nw, a.nf, a.nn)

    def bin_():
        nbs.bin_particles(a.x, a.grid_lo, a.inv_cell, a.ncell, a.periodic, a.cell_of,
                          a.cell_start, a.order)

    def candidates(radius):
        nbs.build_candidates(a.x, a.cell_of, a.cell_start, a.order, a.ncell, a.periodic, a.box,
                             radius, a.cand, a.ncand)

    t_phys = best_of(physics)
    t_refresh = best_of(refresh)
    t_rebuild = best_of(lambda: (bin_(), candidates(p.support + p.skin)))
    t_no_skin = best_of(lambda: (bin_(), candidates(p.support), refresh(), physics()))
    candidates(p.support + p.skin)  # restore the skin candidates
    acc = np.zeros_like(a.acc)
    drho = np.zeros_like(a.drho)

    def direct():
        direct_cell_rates(a.x, a.v, a.rho, a.p, a.m, a.mu, a.cell_of, a.cell_start, a.order,
                          a.ncell, a.box, p.h, p.sigma_d, acc, drho)

    bin_()
    direct()
    assert np.allclose(acc, a.acc, rtol=1e-9, atol=1e-9 * np.abs(a.acc).max())
    t_direct = best_of(lambda: (bin_(), direct()))
    t_direct2 = best_of(lambda: (bin_(), direct(), direct()))
    # a rebuild is needed about every skin / (2 v dt) steps; in the channel benchmarks it is
    # rare, so the amortised share is small: report it separately
    rows = [
        dict(strategy="verlet_list", n_particles=n, passes=2, eval_s=t_refresh + t_phys,
             note=f"+ rebuild {t_rebuild:.3g} s when a particle moved skin/2"),
        dict(strategy="list_no_skin", n_particles=n, passes=2, eval_s=t_no_skin, note=""),
        dict(strategy="direct_cells", n_particles=n, passes=1, eval_s=t_direct,
             note="one cell scan (momentum pass only)"),
        dict(strategy="direct_cells", n_particles=n, passes=2, eval_s=t_direct2,
             note="two cell scans, as the solver needs"),
    ]
    best = min(r["eval_s"] for r in rows if r["passes"] == 2)
    for r in rows:
        r["us_per_particle"] = r["eval_s"] / n * 1e6
        r["relative_to_best"] = r["eval_s"] / best
    return rows


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--sides", type=int, nargs="+", default=[64, 256])
    ap.add_argument("--threads", type=int, default=1)
    ap.add_argument("--out", default=str(ROOT / "results/benchmarks/sph_neighbour_strategy.csv"))
    args = ap.parse_args()
    nb.set_num_threads(args.threads)
    rows = []
    for side in args.sides:
        for r in measure(side):
            rows.append(r)
            print(json.dumps(r), flush=True)
    out = Path(args.out)
    out.parent.mkdir(parents=True, exist_ok=True)
    cols = ["strategy", "n_particles", "passes", "eval_s", "us_per_particle",
            "relative_to_best", "note"]
    with out.open("w", newline="") as fh:
        w = csv.DictWriter(fh, fieldnames=cols)
        w.writeheader()
        w.writerows(rows)


if __name__ == "__main__":
    main()
