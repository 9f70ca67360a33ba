"""Snakemake script: ch. 6.3 pure-shear runs -> per-run table and the viscosity table."""

import json
import sys
from pathlib import Path

import pandas as pd

from analysis.pure_shear import run_summary, viscosity_table

sm = snakemake  # noqa: F821 - injected by Snakemake
sys.stderr = open(sm.log[0], "w")
rows = []
for me, ts in zip(sm.input.metas, sm.input.series, strict=True):
    meta = json.loads(Path(me).read_text())
    spec = meta["spec"]
    depth = spec["block"]["width"] / spec["block"]["nx"]
    s = run_summary(pd.read_csv(ts), depth)
    rows.append({"variant": spec["variant"], "viscosity_applied": spec["fluid"]["viscosity"],
                 "sigma_diff": spec["loading"]["differential_stress"],
                 "mean_stress_initial": spec["loading"]["mean_stress"], **s,
                 "viscosity_run": spec["loading"]["differential_stress"] / (2.0 * s["rate"]),
                 "coupling_interval": int(spec["fluid"].get("coupling_interval", 1)),
                 "dt": meta["dt"], "steps": meta["steps"], "wall_s": meta["wall_s"],
                 "density": meta["sph_plan"]["rho"], "c0": meta["sph_plan"]["c0"],
                 "reynolds": meta["sph_plan"]["reynolds"],
                 "dt_criterion": meta["sph_plan"]["dt_criterion"],
                 "viscosity_model": spec["fluid"]["viscosity_model"]})
runs = pd.DataFrame(rows)
runs.to_csv(sm.output.runs, index=False)
viscosity_table(runs).to_csv(sm.output.table, index=False)
