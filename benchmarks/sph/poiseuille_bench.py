"""Poiseuille benchmark: accuracy and cost of sph_plugin next to PySPH, same case, same run.

Case: Morris et al. (1997), L = 1e-3 m, nu = 1e-6 m^2/s, F = 1e-4 m/s^2, c0 = 10 u_max, run to
t_end = 1 s (steady state); error = relative L2 of u(y) against the series solution at t_end
(and at the start-up time 0.1125 s for our runs). Sweeps resolution x kernel x dt safety factor
x numba threads for ours; PySPH's example (pysph.examples.poiseuille, scaled units, TVF scheme,
quintic kernel) at the same resolutions with 1 and 2 OpenMP threads, run through its own venv.

Columns: code, scheme, kernel, h_over_dx, dt_factor, resolution, particles, threads, steps,
t_end_s, l2_error, l2_error_startup, wall_s, us_per_particle_step, pairs_per_s,
evaluations_per_step, note. "pairs" are ordered neighbour pairs (i != j within the kernel
support, all particle rows) times force evaluations (ours: 2 per step, midpoint scheme; PySPH's
PEC integrator: 1 per step).
"""

from __future__ import annotations

import argparse
import csv
import json
import math
import os
import subprocess
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT))

COLUMNS = [
    "code", "scheme", "kernel", "h_over_dx", "dt_factor", "resolution", "particles", "threads",
    "steps", "t_end_s", "l2_error", "l2_error_startup", "wall_s", "us_per_particle_step",
    "pairs_per_s", "evaluations_per_step", "note",
]
H_OVER_DX = {"quintic": 1.0, "cubic": 1.5, "wendland_c2": 1.5}  # all: support = 3 dx
T_STARTUP = 0.1125


def run_ours(n, kernel, dt_factor, threads, t_end, viscosity="morris"):
    import numba

    from sph_plugin.cases import PoiseuilleCase
    from sph_plugin.timestep import TimestepControl

    numba.set_num_threads(threads)
    case = PoiseuilleCase(
        n_across=n, kernel=kernel, h_factor=H_OVER_DX[kernel], viscosity=viscosity,
        length_cells=max(int(math.ceil(0.4 * n)), 10),  # PySPH's Lx = 0.4 L where possible
        timestep=TimestepControl(factor=dt_factor),
    )
    solver = case.make_solver()
    solver.step()  # compile / size the neighbour rows outside the timing
    solver = case.make_solver()
    t0 = time.perf_counter()
    solver.run(T_STARTUP)
    err_startup = case.error(solver)
    solver.run(t_end)
    wall = time.perf_counter() - t0
    steps, n_part = solver.step_count, solver.state.n
    return dict(
        code="sph_plugin" if viscosity == "morris" else "sph_plugin(strain_rate)",
        scheme=f"WCSPH continuity, {viscosity} viscosity, Adami walls, midpoint",
        kernel=kernel, h_over_dx=H_OVER_DX[kernel], dt_factor=dt_factor, resolution=n,
        particles=n_part, threads=threads, steps=steps, t_end_s=solver.time,
        l2_error=case.error(solver), l2_error_startup=err_startup, wall_s=wall,
        us_per_particle_step=wall / (steps * n_part) * 1e6,
        pairs_per_s=solver.pair_evaluations / wall, evaluations_per_step=2, note="",
    )


def ensure_pysph(python: str) -> str | None:
    """None if PySPH imports in that interpreter, else the reason."""
    if not Path(python).exists():
        return f"PySPH venv interpreter {python} missing"
    r = subprocess.run([python, "-c", "import pysph.examples.poiseuille"], capture_output=True,
                       text=True)
    return None if r.returncode == 0 else "PySPH import failed: " + r.stderr.strip()[-300:]


def run_pysph(python, resolutions, threads, t_end, work_dir):
    script = Path(__file__).with_name("pysph_poiseuille.py")
    env = dict(os.environ, OMP_NUM_THREADS=str(threads))
    cmd = [python, str(script), "--n", *map(str, resolutions), "--tf", str(100.0 * t_end),
           "--threads", str(threads), "--out-dir", str(work_dir)]
    r = subprocess.run(cmd, capture_output=True, text=True, env=env, cwd=work_dir)
    rows = []
    for line in r.stdout.splitlines():
        if line.startswith("{"):
            d = json.loads(line)
            d["t_end_s"] = d.pop("t_end_si")
            d["l2_error_startup"] = float("nan")
            d["h_over_dx"] = 1.0
            d["note"] = f"scaled units; fixed dt = {d.pop('dt'):.4g} (scaled)"
            rows.append(d)
    if r.returncode != 0:
        rows.append(dict(code="pysph", threads=threads, note="failed: " + r.stderr[-300:]))
    return rows


def plot(rows, png):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(11, 4.2))
    groups = {}
    for r in rows:
        if not isinstance(r.get("l2_error"), float):
            continue
        key = (r["code"], r["kernel"], r["dt_factor"], r["threads"])
        groups.setdefault(key, []).append(r)
    for (code, kernel, dtf, th), rs in sorted(groups.items()):
        rs = sorted(rs, key=lambda r: r["resolution"])
        res = [r["resolution"] for r in rs]
        style = "s--" if code == "pysph" else "o-"
        label = f"{code} {kernel} dt x{dtf} {th}t"
        if th == 1:
            ax1.plot(res, [100 * r["l2_error"] for r in rs], style, label=label)
        ax2.plot(res, [r["us_per_particle_step"] for r in rs], style, label=label)
    ax1.axhline(1.0, color="k", lw=0.8, ls=":")
    ax1.set_xlabel("particles across the channel")
    ax1.set_ylabel("relative L2 error at t = 1 s [%]")
    ax1.set_yscale("log")
    ax1.set_title("Poiseuille (Morris 1997): accuracy")
    ax2.set_xlabel("particles across the channel")
    ax2.set_ylabel("wall time per particle-step [us]")
    ax2.set_yscale("log")
    ax2.set_title("cost")
    ax2.legend(fontsize=6, ncol=2)
    fig.tight_layout()
    fig.savefig(png, dpi=130)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--resolutions", type=int, nargs="+", default=[20, 30, 40, 60])
    ap.add_argument("--kernels", nargs="+", default=["quintic", "cubic", "wendland_c2"])
    ap.add_argument("--dt-factors", type=float, nargs="+", default=[1.0, 0.5])
    ap.add_argument("--threads", type=int, nargs="+", default=[1, 2])
    ap.add_argument("--t-end", type=float, default=1.0)
    ap.add_argument("--pysph-python", default=str(ROOT / ".venv-pysph/bin/python"))
    ap.add_argument("--out", default=str(ROOT / "results/benchmarks/sph_poiseuille.csv"))
    ap.add_argument("--png", default=None)
    ap.add_argument("--no-pysph", action="store_true",
                    help="ours only (the speed-accuracy levels): no PySPH rows")
    args = ap.parse_args()
    out = Path(args.out)
    out.parent.mkdir(parents=True, exist_ok=True)
    png = Path(args.png) if args.png else out.with_suffix(".png")
    rows = []

    def emit(row):
        rows.append(row)
        print(json.dumps(row), flush=True)

    reason = None if args.no_pysph else ensure_pysph(args.pysph_python)
    work = out.parent / "pysph_work"
    work.mkdir(exist_ok=True)
    for n in args.resolutions:
        for kernel in args.kernels:
            for dtf in args.dt_factors:
                # 2 threads for the thesis kernel only: the channel is small (<= 2000 particles)
                for th in args.threads if kernel == "quintic" else [1]:
                    emit(run_ours(n, kernel, dtf, th, args.t_end))
        emit(run_ours(n, "quintic", 1.0, 1, args.t_end, viscosity="strain_rate"))
    for th in [] if args.no_pysph else args.threads:
        if reason is None:
            for r in run_pysph(args.pysph_python, args.resolutions, th, args.t_end, work):
                emit(r)
        else:
            emit(dict(code="pysph", threads=th, note=f"not run: {reason}"))
    with out.open("w", newline="") as fh:
        w = csv.DictWriter(fh, fieldnames=COLUMNS, extrasaction="ignore")
        w.writeheader()
        for r in rows:
            w.writerow({k: r.get(k, "") for k in COLUMNS})
    plot(rows, png)


if __name__ == "__main__":
    main()
