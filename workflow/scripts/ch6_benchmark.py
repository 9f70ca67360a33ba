"""Snakemake script: coupling speed/accuracy benchmark -> results/benchmarks/coupling.csv.

Rows: measured-viscosity error (one run, sigma_diff / (2 d(eps_xx - eps_yy)/dt) vs applied)
against resolution (fluid particles across) and wall time; coupling interval k = 1 (same dt
on both sides: no multi-rate scheme); the cost split per coupled step (YADE step, state
exchange, SPH, force hand-back, band refresh) and, at the quick resolution, the bare YADE step
and bare SPH step for the same particle counts (yade_scripts/bench_coupling.py); one case at
a second density scaling (block Reynolds number 4x larger)."""

import json
import math
import subprocess
import sys
from pathlib import Path

import pandas as pd

from workflow.scripts.ch6_common import ROOT, derive, run

sm = snakemake  # noqa: F821 - injected by Snakemake
sys.stderr = open(sm.log[0], "w")
base = json.loads(Path(sm.input.spec).read_text())
work = Path(sm.params.work)
cases = [(f"res{n}", {"block": {"nx": n, "ny": int(round(n * 2.0 / math.sqrt(3.0)))}})
         for n in sm.params.resolutions]
re0 = base["fluid"]["reynolds"]
cases.append((f"scaling_re{4 * re0:g}", {"fluid": {"reynolds": 4 * re0}}))
rows = []
for name, ov in cases:
    spec = derive(base, ov, name)
    r = run(sm.params.py, spec, work / name)
    row = {"case": name, "resolution": spec["block"]["nx"], "coupling_interval": 1,
           "reynolds": r["reynolds"], "dt": r["dt"], "dt_criterion": r["dt_criterion"],
           "steps": r["steps_planned"], "outcome": r["outcome"]}
    if r["outcome"] == "completed":
        meta = r["meta"]
        c = meta["cost_ms"]
        total = sum(c.values())
        row.update({"particles_sph": meta["particles_sph"], "particles_dem": meta["particles_dem"],
                    "coupled_bodies": meta["coupled_bodies"],
                    "viscosity_measured": r["viscosity_run"],
                    "viscosity_error": abs(r["ratio"] - 1.0), "wall_s": meta["wall_s"],
                    "yade_ms": c["yade"], "exchange_ms": c["exchange"], "sph_ms": c["sph"],
                    "handback_ms": c["handback"], "band_ms": c["band"], "coupled_ms": total,
                    "exchange_handback_fraction": (c["exchange"] + c["handback"]) / total})
        if spec["block"]["nx"] == sm.params.quick_nx and name.startswith("res"):
            b = subprocess.run([sm.params.py, str(ROOT / "yade_scripts/bench_coupling.py"),
                                str(work / name / "spec.json"), "1000"], capture_output=True,
                               text=True)
            line = [s for s in b.stdout.splitlines() if s.startswith("RESULT ")]
            if line:
                bare = json.loads(line[-1][7:])
                row.update({"yade_bare_ms": bare["yade_bare_ms"],
                            "sph_bare_ms": bare["sph_bare_ms"],
                            "coupled_over_bare": total / (bare["yade_bare_ms"]
                                                          + bare["sph_bare_ms"])})
    else:
        row["reason"] = r["reason"]
    rows.append(row)
df = pd.DataFrame(rows)
df["target_exchange_handback_le_25pct"] = df.get("exchange_handback_fraction", pd.Series(
    dtype=float)) <= 0.25
if "coupled_over_bare" in df:
    df["target_coupled_le_1.25_bare"] = df["coupled_over_bare"] <= 1.25
df.to_csv(sm.output[0], index=False)
