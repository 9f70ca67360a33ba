"""Snakemake script: chapter 6.4/6.5 tables from the per-run summaries: results/tables/
ch6_runs.csv (one row per run), ch6_cost.csv (runs, particles, steps, wall time, core-hours,
microseconds per particle-step per scene) and the claims table results/claims/ch6.csv
(analysis.ch6_claims). A claim that fails stays failed with its measured value."""

import json
import sys
from pathlib import Path

import pandas as pd

from analysis.ch6_claims import claims_table

sm = snakemake  # noqa: F821 - injected by Snakemake
sys.stderr = open(sm.log[0], "w")
runs = pd.DataFrame([json.loads(Path(p).read_text()) for p in sm.input.summaries])
runs.to_csv(sm.output.runs, index=False)

cost = []
for scene, g in runs.groupby("scene"):
    core_s = float((g["wall_s"] * g["threads"]).sum())
    particles = g["n_particles"] + g["particles_sph"]
    cost.append({"scene": scene, "preset": g["preset"].iloc[0], "runs": len(g),
                 "discs_mean": float(g["n_particles"].mean()),
                 "fluid_particles_mean": float(g["particles_sph"].mean()),
                 "steps_mean": float(g["steps"].mean()),
                 "wall_s_total": float(g["wall_s"].sum()), "core_hours": core_s / 3600.0,
                 "us_per_particle_step": 1e6 * core_s / float((particles * g["steps"]).sum())})
pd.DataFrame(cost).to_csv(sm.output.cost, index=False)

by_scene = {s: runs[runs["scene"] == s] for s in ("ch6_boudinage", "ch6_hydrofrac")}
claims_table(by_scene["ch6_boudinage"], by_scene["ch6_hydrofrac"]).to_csv(sm.output.claims,
                                                                          index=False)
