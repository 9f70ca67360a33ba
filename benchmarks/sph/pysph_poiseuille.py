"""Run PySPH's own Poiseuille example (pysph.examples.poiseuille, TVF scheme, quintic kernel)
at several resolutions and print one JSON line per run: wall time, steps, particles, error.

Runs inside the PySPH venv (see bench_sph.smk). The example is in scaled units (L = 1, nu = 0.01,
rho = 1, F = 1e-5): the same Reynolds number 0.0125 as Morris et al. (1997); scaled time 100
equals 1 s of the SI case. The resolution is set through the example's module-level ``dx``.
Usage: python pysph_poiseuille.py --n 20 30 --tf 100 --threads 1 --out-dir DIR
"""

from __future__ import annotations

import argparse
import json
import math
import os
import time

import numpy as np


def series(y, t, width, nu, force, n_terms=200):
    """Start-up Poiseuille velocity (Morris et al. 1997, eq. 23), walls at 0 and width."""
    u = force / (2.0 * nu) * y * (width - y)
    for k in range(n_terms):
        m = 2 * k + 1
        u -= (4.0 * force * width**2 / (nu * math.pi**3 * m**3) * np.sin(m * math.pi * y / width)
              * math.exp(-(m**2) * math.pi**2 * nu * t / width**2))
    return u


def ordered_pairs(x, y, lx, support):
    """Ordered neighbour pairs within the kernel support, periodic in x (brute force in chunks;
    the PySPH venv has no scipy)."""
    count = 0
    for a in range(0, x.size, 256):
        dx = x[a:a + 256, None] - x[None, :]
        dx -= lx * np.rint(dx / lx)
        dy = y[a:a + 256, None] - y[None, :]
        r2 = dx * dx + dy * dy
        count += int(np.count_nonzero(r2 < support * support)) - min(256, x.size - a)
    return count


def run_one(n, tf, threads, out_dir):
    import pysph.examples.poiseuille as ex

    # the example takes its resolution from module globals
    ex.dx = 1.0 / n
    ex.ghost_extent = 5 * ex.dx
    ex.h0 = ex.hdx * ex.dx
    app = ex.PoiseuilleFlow(fname=f"poiseuille_n{n}_t{threads}")
    argv = ["--tf", str(tf), "--disable-output", "-d", os.path.join(out_dir, f"n{n}_t{threads}"),
            "--openmp" if threads > 1 else "--no-openmp", "-q"]
    app.setup(argv)
    t0 = time.perf_counter()
    app.solver.solve(show_progress=False)
    wall = time.perf_counter() - t0
    fluid, channel = app.particles[0], app.particles[1]
    # arrays also hold periodic ghost copies after the run: use the real particles only
    nf, nc = fluid.num_real_particles, channel.num_real_particles
    t_end = app.solver.t
    yf, uf = fluid.y[:nf], fluid.u[:nf]
    u_ref = series(yf, t_end, app.Ly, app.nu, app.fx)
    err = float(np.sqrt(np.sum((uf - u_ref) ** 2) / np.sum(u_ref**2)))
    steps = int(app.solver.count)
    n_part = nf + nc
    x = np.concatenate([fluid.x[:nf], channel.x[:nc]])
    y = np.concatenate([fluid.y[:nf], channel.y[:nc]])
    pairs = ordered_pairs(x, y, app.Lx, 3.0 * ex.h0)  # quintic support 3h
    return dict(code="pysph", kernel="quintic", dt_factor=1.0, resolution=n, particles=n_part,
                threads=threads, steps=steps, t_end_si=t_end / 100.0, l2_error=err,
                wall_s=wall, us_per_particle_step=wall / (steps * n_part) * 1e6,
                pairs_per_s=pairs * steps / wall, evaluations_per_step=1,
                scheme="TVF (Adami 2013), PEC integrator", dt=float(app.solver.dt))


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--n", type=int, nargs="+", default=[20, 30, 40])
    ap.add_argument("--tf", type=float, default=100.0, help="scaled end time (100 = 1 s SI)")
    ap.add_argument("--threads", type=int, default=1)
    ap.add_argument("--out-dir", default="pysph_out")
    args = ap.parse_args()
    for n in args.n:
        print(json.dumps(run_one(n, args.tf, args.threads, args.out_dir)), flush=True)


if __name__ == "__main__":
    main()
