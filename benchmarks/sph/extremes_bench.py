"""Stability at the extremes: viscosity 1e-3 .. 1e4 Pa s x c0 = 5 .. 50 x flow speed.

Fixed resolution: a Poiseuille channel of width L = 0.1 m with 20 particles across (quintic,
h = dx), periodic in x, body force F = 8 nu U / L^2 so the steady centre-line speed is U. Each
case is asked to run until the fluid has travelled two channel widths, t_end = 2 L / U. The
solver plans the run (controller dt from CFL with c0 + U, viscous diffusion and body force) and
either refuses it up front when the estimated number of steps exceeds the step budget
(``outcome = refused``, with the estimate and the limiting criterion), or runs it with the
guards on: ``stable`` (reached t_end), or ``failed`` with the guard that fired.

Columns: viscosity [Pa s], nu [m^2/s], flow_speed [m/s], c0_factor, c0 [m/s], reynolds,
t_end [s], dt [s], limiting_criterion, est_steps, steps, outcome, reason, l2_error (against the
start-up series at the time reached), max_density_dev, wall_s.
"""

from __future__ import annotations

import argparse
import csv
import json
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT))

COLUMNS = ["viscosity", "nu", "flow_speed", "c0_factor", "c0", "reynolds", "t_end", "dt",
           "limiting_criterion", "est_steps", "steps", "outcome", "reason", "l2_error",
           "max_density_dev", "wall_s"]


def run_case(mu, c0_factor, flow_speed, n_across, width, max_steps):
    import numpy as np

    from sph_plugin import SPHGuardError, SPHRefusedError
    from sph_plugin.cases import PoiseuilleCase
    from sph_plugin.state import FLUID

    rho0 = 1000.0
    nu = mu / rho0
    force = 8.0 * nu * flow_speed / width**2
    case = PoiseuilleCase(n_across=n_across, width=width, nu=nu, rho0=rho0, force=force,
                          c0_factor=c0_factor)
    solver = case.make_solver()
    t_end = 2.0 * width / flow_speed
    plan = solver.plan(t_end, flow_speed=flow_speed)
    row = dict(viscosity=mu, nu=nu, flow_speed=flow_speed, c0_factor=c0_factor,
               c0=c0_factor * flow_speed, reynolds=flow_speed * width / nu, t_end=t_end,
               dt=plan.dt, limiting_criterion=plan.criterion, est_steps=plan.n_steps, steps=0,
               l2_error="", max_density_dev="", wall_s=0.0)
    t0 = time.perf_counter()
    try:
        solver.run(t_end, max_steps=max_steps, flow_speed=flow_speed)
        row.update(outcome="stable", reason=f"reached t_end with dt = "
                   f"{solver.controller_dt:.3g} s ({solver.last_criterion} limit)")
    except SPHRefusedError as exc:
        row.update(outcome="refused", reason=exc.reason)
    except SPHGuardError as exc:
        row.update(outcome="failed", reason=f"guard {exc.cause} at step {exc.step}, particle "
                   f"{exc.particle_id}, value {exc.value:.4g}")
    row["wall_s"] = time.perf_counter() - t0
    row["steps"] = solver.step_count
    if solver.step_count:
        row["dt"] = solver.controller_dt
        row["limiting_criterion"] = solver.last_criterion
        f = solver.state.kind == FLUID
        row["max_density_dev"] = float(np.abs(solver.state.rho[f] / rho0 - 1).max())
        if solver.time > 0:
            row["l2_error"] = case.error(solver)
    return row


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--viscosities", type=float, nargs="+",
                    default=[1e-3, 1e-1, 1e1, 1e3, 1e4])
    ap.add_argument("--c0-factors", type=float, nargs="+", default=[5, 10, 20, 50])
    ap.add_argument("--flow-speeds", type=float, nargs="+", default=[1e-3, 1e-1])
    ap.add_argument("--n-across", type=int, default=20)
    ap.add_argument("--width", type=float, default=0.1)
    ap.add_argument("--max-steps", type=int, default=20_000)
    ap.add_argument("--out", default=str(ROOT / "results/benchmarks/sph_extremes.csv"))
    args = ap.parse_args()
    import numba

    numba.set_num_threads(1)  # a 20-across channel is too small to gain from threads
    out = Path(args.out)
    out.parent.mkdir(parents=True, exist_ok=True)
    rows = []
    for u in args.flow_speeds:
        for mu in args.viscosities:
            for cf in args.c0_factors:
                row = run_case(mu, cf, u, args.n_across, args.width, args.max_steps)
                rows.append(row)
                print(json.dumps(row), flush=True)
    with out.open("w", newline="") as fh:
        w = csv.DictWriter(fh, fieldnames=COLUMNS)
        w.writeheader()
        w.writerows(rows)


if __name__ == "__main__":
    main()
