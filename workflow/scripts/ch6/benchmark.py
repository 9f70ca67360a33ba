"""Snakemake script: coupling speed/accuracy benchmark -> results/benchmarks/coupling.csv.

Rows: one probe run each of scene ch6_coupling_bench (config/ch6.yaml), mu = 1000 Pa s,
sigma_diff = 100 Pa:

* ``res{n}``: measured-viscosity error (sigma_diff / (2 d(eps_xx - eps_yy)/dt) vs applied)
  against resolution (fluid particles across) and wall time, coupling interval k = 1;
* ``res{quick}_k{k}``: the same at the quick resolution with the multi-rate scheme, k fluid
  sub-steps per YADE step (``fluid.coupling_interval``); ``viscosity_shift_vs_k1`` is the
  change of the measured viscosity against k = 1 (the error k costs);
* ``scaling_re{..}``: a second density scaling (block Reynolds number 4x larger).

``yade_ms, exchange_ms, sph_ms, handback_ms, band_ms`` are the run's own mean cost per
coupling interval (k fluid steps); ``per_fluid_step_ms`` = their sum / k. At the quick
resolution, for every k, ``benchmarks/coupling/cost.py`` times the coupled step, the bare
SPH step and the bare YADE step of the same particles interleaved in one process (``bench_*``
columns, 100 finely interleaved rounds; the cost targets are evaluated on these: the fraction
on the coupled step's own split, the 1.25 x ratio on process CPU time against the coupled
path's own SPH work, because the run's timers and a separate bare benchmark see different load
on the shared machine)."""

import json
import subprocess
import sys
from pathlib import Path

import pandas as pd

from workflow.scripts.ch6.common import summarise

sm = snakemake  # noqa: F821 - injected by Snakemake
sys.stderr = open(sm.log[0], "w")
quick = sm.params.quick_nx


def bench(spec_path: Path, k: int) -> dict:
    b = subprocess.run([sm.params.py, "-m", "benchmarks.coupling.cost",
                        str(spec_path), str(sm.params.bench_steps), str(sm.params.bench_rounds),
                        str(k)], capture_output=True, text=True)
    line = [s for s in b.stdout.splitlines() if s.startswith("RESULT ")]
    if not line:
        print(f"coupling benchmark failed for {spec_path} k={k}:\n{b.stderr[-3000:]}",
              file=sys.stderr)
        return {}
    r = json.loads(line[-1][7:])
    s = r["split_ms"]
    return {"bench_coupled_ms": r["coupled_ms"], "bench_per_fluid_step_ms": r["coupled_ms"] / k,
            "bench_yade_ms": s["yade"], "bench_exchange_ms": s["exchange"],
            "bench_sph_ms": s["sph"], "bench_handback_ms": s["handback"],
            "bench_band_ms": s["band"], "sph_bare_ms": r["sph_bare_ms"],
            "yade_bare_ms": r["yade_bare_ms"], "coupled_over_bare": r["coupled_over_bare"],
            "coupled_over_bare_cpu": r["coupled_over_bare_cpu"],
            "bench_coupled_cpu_ms": r["cpu_ms"]["coupled"], "sph_bare_cpu_ms": r["cpu_ms"]["sph"],
            "yade_bare_cpu_ms": r["cpu_ms"]["yade"],
            "sph_bare_solver_ms": r["sph_bare_solver_ms"],
            "sph_bare_solver_cpu_ms": r["cpu_ms"]["sph_solver"],
            "coupled_over_bare_solver_cpu": r["coupled_over_bare_solver_cpu"],
            "bench_exchange_handback_fraction": r["exchange_handback_fraction"],
            "sph_coupled_over_bare": r["sph_coupled_over_bare"],
            "neighbour_builds_coupled": r["neighbour_builds"]["coupled"],
            "neighbour_builds_bare": r["neighbour_builds"]["bare"],
            "bench_fluid_steps": r["neighbour_builds"]["fluid_steps"]}


rows = []
for op, tp, sp in zip(sm.input.outcomes, sm.input.series, sm.input.specs, strict=True):
    spec, r = summarise(op, tp, sp)
    name = spec["variant"]
    k = int(spec["fluid"].get("coupling_interval", 1))
    row = {"case": name, "resolution": spec["block"]["nx"], "coupling_interval": k,
           "reynolds": r["reynolds"], "dt": r["dt"], "dt_criterion": r["dt_criterion"],
           "steps": r["steps_planned"], "fluid_steps": r["steps_planned"] * k,
           "outcome": r["outcome"]}
    if r["outcome"] == "completed" and "meta" in r:
        meta = r["meta"]
        c = meta["cost_ms"]
        total = sum(c.values())
        row.update({"particles_sph": meta["particles_sph"], "particles_dem": meta["particles_dem"],
                    "coupled_bodies": meta["coupled_bodies"],
                    "viscosity_measured": r["viscosity_run"],
                    "viscosity_error": abs(r["ratio"] - 1.0), "wall_s": meta["wall_s"],
                    "yade_ms": c["yade"], "exchange_ms": c["exchange"], "sph_ms": c["sph"],
                    "handback_ms": c["handback"], "band_ms": c["band"], "coupled_ms": total,
                    "per_fluid_step_ms": total / k,
                    "exchange_handback_fraction": (c["exchange"] + c["handback"]) / total})
    else:
        row["reason"] = r["reason"]
    if spec["block"]["nx"] == quick and name.startswith("res") and r["outcome"] == "completed":
        row.update(bench(Path(sp), k))
    rows.append(row)
df = pd.DataFrame(rows)
k1 = df[(df["case"] == f"res{quick}")]
if len(k1) and "viscosity_measured" in df:
    v1 = float(k1["viscosity_measured"].iloc[0])
    df["viscosity_shift_vs_k1"] = df["viscosity_measured"] / v1 - 1.0
    df.loc[~df["case"].str.startswith(f"res{quick}"), "viscosity_shift_vs_k1"] = float("nan")
# targets where measured (empty otherwise): the fraction from the interleaved benchmark where it
# ran, else from the run's own timers; the ratio on process CPU time against the coupled path's
# own SPH work (wall-clock ratio in coupled_over_bare, against the stand-alone Solver call in
# coupled_over_bare_solver_cpu)
frac = df.get("bench_exchange_handback_fraction", pd.Series(float("nan"), index=df.index))
frac = frac.fillna(df.get("exchange_handback_fraction", pd.Series(float("nan"), index=df.index)))
df["target_exchange_handback_le_25pct"] = (frac <= 0.25).where(frac.notna())
if "coupled_over_bare_cpu" in df:
    r = df["coupled_over_bare_cpu"]
    df["target_coupled_le_1.25_bare"] = (r <= 1.25).where(r.notna())
df.to_csv(sm.output[0], index=False)
