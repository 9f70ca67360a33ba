"""Snakemake script: chapter-7 tables from the per-run summaries: results/tables/ch7_runs.csv,
table_7_4.csv (block length vs cohesion and dip), ch7_cost.csv (runs, particles, steps,
core-hours; paper extrapolated at the measured cost per particle-step) and the claims table
results/claims/ch7.csv. A claim that fails stays failed with its measured value."""

import json
import sys
from pathlib import Path

import numpy as np
import pandas as pd

from analysis.boudinage import monotone_increasing
from workflow import specs

sm = snakemake  # noqa: F821 - injected by Snakemake
sys.stderr = open(sm.log[0], "w")
runs = pd.DataFrame([json.loads(Path(p).read_text()) for p in sm.input.summaries])
runs.to_csv(sm.output.runs, index=False)

# ---- Table 7-4: block length vs cohesion and dip (all blocks of all seeds) ----
rows = []
for p in sm.input.blocks:
    b = pd.read_csv(p)
    spec = json.loads((Path(p).parent / "summary.json").read_text())
    for L in b["length"] if len(b) else []:
        rows.append({"scene": spec["scene"], "cohesion": spec["cohesion"], "dip": spec["dip"],
                     "seed": spec["seed"], "length": L})
bl = pd.DataFrame(rows, columns=["scene", "cohesion", "dip", "seed", "length"])
t74 = (bl.groupby(["scene", "cohesion", "dip"])["length"]
       .agg(n_blocks="count", mean="mean", std="std", min="min", max="max").reset_index())
t74 = t74.merge(runs.groupby(["scene", "cohesion", "dip"]).size().rename("n_runs").reset_index())
t74.to_csv(sm.output.table_7_4, index=False)

# ---- cost ----
cfg = sm.config
cost = []
for scene, g in runs.groupby("scene"):
    core_s = float((g["wall_s"] * g["threads"]).sum())
    us = 1e6 * float((g["wall_s"] * g["threads"]).sum()
                     / (g["n_particles"] * g["steps"]).sum())
    dens = float(g["n_particles"].mean())
    paper = [specs.resolve(cfg, scene, v, "paper") for v in g["variant"]]
    q = specs.resolve(cfg, scene, g["variant"].iloc[0], g["preset"].iloc[0])
    per_area = dens / (q["packing"]["width"] * q["packing"]["height"])
    n_paper = [per_area * s["packing"]["width"] * s["packing"]["height"] for s in paper]
    ps_paper = sum(n * s["run"]["steps"] for n, s in zip(n_paper, paper, strict=True))
    cost.append({
        "scene": scene, "preset": g["preset"].iloc[0], "runs": len(g),
        "particles_mean": float(g["n_particles"].mean()), "steps_mean": float(g["steps"].mean()),
        "wall_s_total": float(g["wall_s"].sum()), "core_hours": core_s / 3600.0,
        "us_per_particle_step": us,
        "paper_particles_mean": float(np.mean(n_paper)),
        "paper_steps_mean": float(np.mean([s["run"]["steps"] for s in paper])),
        "paper_core_hours_est": ps_paper * us * 1e-6 / 3600.0,
        "paper_core_hours_per_run_est": ps_paper * us * 1e-6 / 3600.0 / len(g),
        "thesis_core_hours_per_run": "32-192 (4-24 h x 8 cores)",
    })
cost = pd.DataFrame(cost)
tot = {"scene": "all", "preset": cost["preset"].iloc[0], "runs": int(cost["runs"].sum()),
       "particles_mean": float(runs["n_particles"].mean()),
       "steps_mean": float(runs["steps"].mean()), "wall_s_total": float(runs["wall_s"].sum()),
       "core_hours": float(cost["core_hours"].sum()),
       "us_per_particle_step": float(np.average(cost["us_per_particle_step"],
                                                weights=cost["runs"])),
       "paper_particles_mean": np.nan, "paper_steps_mean": np.nan,
       "paper_core_hours_est": float(cost["paper_core_hours_est"].sum()),
       "paper_core_hours_per_run_est": float(cost["paper_core_hours_est"].sum()
                                             / cost["runs"].sum()),
       "thesis_core_hours_per_run": "32-192 (4-24 h x 8 cores)"}
pd.concat([cost, pd.DataFrame([tot])]).to_csv(sm.output.cost, index=False)


# ---- claims ----
def ms(x):
    x = np.asarray(x, float)
    x = x[np.isfinite(x)]
    if not len(x):
        return "nan"
    return f"{x.mean():.3g} +/- {x.std(ddof=1) if len(x) > 1 else 0:.2g} (n={len(x)})"


claims = []


def claim(cid, ref, statement, metric, measured, expected, ok):
    claims.append({"claim_id": cid, "thesis_ref": ref, "statement": statement, "metric": metric,
                   "measured": measured, "expected": expected, "pass": bool(ok)})


st = runs[runs["scene"] == "ch7_structure"]
expect = {"c0.1_f0.015": "pinch-and-swell", "c0.1_f0.01": "drawn", "c0.15_f0.01": "torn"}
for v, t in expect.items():
    r = st[st["variant"] == v]
    if len(r):
        r = r.iloc[0]
        claim(f"C7-structure-{v}", "7.3.1, Figs 7-5..7-8",
              f"c = {r['cohesion']:g}, f = {r['confining']:g} gives {t} boudins",
              "structure type (analysis.structure; 1 seed)",
              f"{r['structure']} ({r['n_blocks']} blocks, necked {r['necked_fraction']})",
              t, r["structure"] == t)
co = runs[runs["scene"] == "ch7_cohesion"]
expect = {0.002: "pinch-and-swell", 0.005: "drawn", 0.075: "domino", 0.1: "torn"}
for c, t in expect.items():
    r = co[np.isclose(co["cohesion"], c)]
    if len(r):
        types = r["structure"].value_counts()
        claim(f"C7-cohesion-type-c{c:g}", "7.3.1, Fig 7-10",
              f"cohesion {c:g} (layer 80 wide in the thesis) gives {t}",
              "majority structure type over seeds", ", ".join(f"{k} x{n}" for k, n in
                                                              types.items()),
              t, types.index[0] == t)
if len(co):
    g = co.groupby("cohesion")
    means = g["block_length_mean"].mean()
    claim("C7-block-length-cohesion", "7.3.2, Fig 7-18, Table 7-4",
          "block length increases with the layer cohesion",
          "mean block length per cohesion (mean +/- std over 3 seeds)",
          "; ".join(f"c={c:g}: {ms(x)}" for c, x in g["block_length_mean"]),
          "increasing with cohesion", monotone_increasing(means.to_numpy()))
    ff = g["first_fracture_strain"]
    claim("C7-first-fracture-cohesion", "7.3.2, Fig 7-19 (elastic matrix; here ductile)",
          "the first fracture needs more strain at higher cohesion",
          "model extension at the 5th broken bond (nan: never) per cohesion, 3 seeds",
          "; ".join(f"c={c:g}: {ms(x)}" for c, x in ff),
          "increasing with cohesion", monotone_increasing(ff.mean().to_numpy()))
ro = runs[(runs["scene"] == "ch7_rotation") & np.isclose(runs["cohesion"], 0.01)]
if len(ro):
    g = ro.groupby("dip")
    claim("C7-rotation-consistency-dip", "7.3.3, Figs 7-20, 7-21",
          "the higher the dip, the more consistently the blocks rotate the same way",
          "size-weighted fraction of blocks rotating with the majority sign, c = 0.01, 3 seeds",
          "; ".join(f"dip {d:g}: {ms(x)}" for d, x in g["rotation_sign_fraction"]),
          "increasing with dip", monotone_increasing(g["rotation_sign_fraction"].mean()))
    top = ro[ro["dip"] == ro["dip"].max()]
    claim("C7-rotation-against-dip", "7.3.3, 7.5 (5)",
          "blocks rotate against the dip direction (anticlockwise = negative)",
          f"size-weighted mean sign of the final rotation at dip {ro['dip'].max():g}",
          ms(top["rotation_mean_sign"]), "< 0", float(top["rotation_mean_sign"].mean()) < 0)
    gm = ro.groupby("dip")["block_length_max"]
    claim("C7-longest-block-dip", "7.3.2, Table 7-4",
          "the longest block is longer for a higher dip",
          "longest block per run, c = 0.01, 3 seeds",
          "; ".join(f"dip {d:g}: {ms(x)}" for d, x in gm),
          "increasing with dip", monotone_increasing(gm.mean().to_numpy()))
fr = runs[runs["n_traces"] > 0]
claim("C7-fracture-normal-ductile", "7.3.2, Fig 7-16",
      "in a ductile matrix the fractures are normal to the layer",
      "event-weighted mean acute angle trace-layer per run, mean +/- std over runs",
      ms(fr["mean_angle_to_layer"]), "90 +/- 15",
      len(fr) > 0 and abs(float(fr["mean_angle_to_layer"].mean()) - 90.0) <= 15.0)
pd.DataFrame(claims, columns=["claim_id", "thesis_ref", "statement", "metric", "measured",
                              "expected", "pass"]).to_csv(sm.output.claims, index=False)
