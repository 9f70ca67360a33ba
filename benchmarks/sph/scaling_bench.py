"""Time and memory scaling with N, pair-force throughput per core, 1 vs 2 threads.

A periodic 2D box of fluid on a perturbed lattice (quintic, h = dx, Morris viscosity,
continuity density, random velocities) at three sizes. Each size runs in its own subprocess
so its peak resident memory can be measured (``ru_maxrss`` minus the same process's footprint
after imports and compilation). Measured per size:

* ``pair_loop_s`` - one call of the momentum/continuity pair pass (``equations.rates``) and its
  throughput ``pairs_per_s`` (ordered pairs i != j within the support), with 1 and 2 threads;
* ``step_s`` - one full predictor-corrector step (two force evaluations, neighbour refresh,
  guards), and ``us_per_particle_step``;
* ``rss_mb`` - peak resident memory added by the solver, and ``solver_mb`` its own arrays.

Growth exponents (least-squares slope of log value vs log N over the three sizes) are written to
``<out stem>_summary.json`` and printed.
"""

from __future__ import annotations

import argparse
import csv
import json
import os
import subprocess
import sys
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[2]

CHILD = r"""
import json, resource, sys, time
import numpy as np
sys.path.insert(0, sys.argv[3])
import numba
from sph_plugin import Domain, SPHConfig, Solver, TimestepControl
from sph_plugin import equations as eq
from sph_plugin.boundaries import fluid_block

side, threads = int(sys.argv[1]), [int(t) for t in sys.argv[2].split(",")]

def box(side):
    dx = 1.0 / side
    st = fluid_block((0.0, 0.0), (1.0, 1.0), dx, 1000.0, mu=1.0)
    rng = np.random.default_rng(0)
    st.x += rng.uniform(-0.05, 0.05, st.x.shape) * dx
    st.v[:] = rng.normal(scale=0.01, size=st.v.shape)
    dom = Domain(lo=(0.0, 0.0), hi=(1.0, 1.0), periodic=(True, True))
    cfg = SPHConfig(domain=dom, h=dx, c0=1.0, rho0=1000.0,
                    timestep=TimestepControl(dt_max=1e-3 * dx))
    return Solver(st, cfg)

warm = box(16)
warm.run(3e-3 / 16 * 3)  # compile everything outside the measurement
base_kb = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss
solver = box(side)
solver.step()
peak_kb = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss
a, p = solver.arrays, solver.params
pairs = int(a.nn.sum())

def rates():
    eq.rates(a.kind, a.v, a.vvisc, a.rho, a.p, a.c, a.m, a.mu, a.tau, a.nbr, a.ndx, a.nf, a.nw,
             a.nn, p.visc_id, p.av_alpha, p.av_beta, p.h, p.xsph_eps, p.lj_d, p.lj_r0, a.body,
             True, False, p.shift_d, p.w_dx, p.w0, a.acc, a.drho, a.xdot)

def best_of(fn, reps):
    fn()
    best = float("inf")
    for _ in range(reps):
        t0 = time.perf_counter(); fn(); best = min(best, time.perf_counter() - t0)
    return best

out = []
for th in threads:
    numba.set_num_threads(th)
    reps = max(3, int(2e6 / max(pairs, 1)))
    loop = best_of(rates, reps)
    step = best_of(solver.step, max(3, reps // 4))
    out.append(dict(n_particles=solver.state.n, threads=th, pairs=pairs, pair_loop_s=loop,
                    pairs_per_s=pairs / loop, pairs_per_s_per_thread=pairs / loop / th,
                    step_s=step, us_per_particle_step=step / solver.state.n * 1e6,
                    rss_mb=(peak_kb - base_kb) / 1024, solver_mb=solver.nbytes() / 2**20,
                    neighbour_width=int(a.nbr.shape[1])))
print(json.dumps(out))
"""

COLUMNS = ["n_particles", "threads", "pairs", "pair_loop_s", "pairs_per_s",
           "pairs_per_s_per_thread", "speedup_vs_1_thread", "step_s", "us_per_particle_step",
           "rss_mb", "solver_mb", "neighbour_width", "omp_wait_policy"]


def slope(xs, ys):
    return float(np.polyfit(np.log(xs), np.log(ys), 1)[0])


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--sides", type=int, nargs="+", default=[128, 256, 512])
    ap.add_argument("--threads", default="1,2")
    ap.add_argument("--out", default=str(ROOT / "results/benchmarks/sph_scaling.csv"))
    args = ap.parse_args()
    out = Path(args.out)
    out.parent.mkdir(parents=True, exist_ok=True)
    env = dict(os.environ)
    env.setdefault("NUMBA_CACHE_DIR", str(ROOT / ".numba_cache"))
    rows = []
    for side in args.sides:
        r = subprocess.run([sys.executable, "-c", CHILD, str(side), args.threads, str(ROOT)],
                           capture_output=True, text=True, env=env, check=True)
        res = json.loads(r.stdout.strip().splitlines()[-1])
        one = next(x for x in res if x["threads"] == 1)
        for x in res:
            x["speedup_vs_1_thread"] = one["pair_loop_s"] / x["pair_loop_s"]
            x["omp_wait_policy"] = os.environ.get("OMP_WAIT_POLICY", "PASSIVE (sph_plugin)")
            rows.append(x)
            print(json.dumps(x), flush=True)
    with out.open("w", newline="") as fh:
        w = csv.DictWriter(fh, fieldnames=COLUMNS)
        w.writeheader()
        w.writerows(rows)
    one = [r for r in rows if r["threads"] == 1]
    n = [r["n_particles"] for r in one]
    summary = {
        "time_exponent_step": slope(n, [r["step_s"] for r in one]),
        "time_exponent_pair_loop": slope(n, [r["pair_loop_s"] for r in one]),
        "memory_exponent_rss": slope(n, [max(r["rss_mb"], 1e-3) for r in one]),
        "memory_exponent_solver_arrays": slope(n, [r["solver_mb"] for r in one]),
        "pairs_per_s_per_core_1_thread": [r["pairs_per_s"] for r in one],
        "speedup_2_threads_pair_loop": [r["speedup_vs_1_thread"] for r in rows
                                        if r["threads"] == 2],
        "target_pairs_per_s_per_core": 3e7,
        "target_speedup_2_threads": 1.6,
    }
    summary_path = out.with_name(out.stem + "_summary.json")
    summary_path.write_text(json.dumps(summary, indent=2) + "\n")
    print(json.dumps(summary, indent=2))


if __name__ == "__main__":
    main()
