"""Snakemake script: chapter-7 tables from the per-run summaries: results/tables/ch7_runs.csv,
table_7_4.csv (block length vs cohesion and dip), ch7_cost.csv (runs, particles, steps,
core-hours; paper extrapolated at the measured cost per particle-step) and the claims table
results/claims/ch7.csv. A claim that fails stays failed with its measured value."""

import json
import sys
from pathlib import Path

import numpy as np
import pandas as pd

from analysis.claims import mean_sd, resolved_sign, resolved_step, resolved_trend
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
ms = mean_sd


def trend(groupby, increasing=True, never_as_inf=False):
    """(pass, note) of a comparative claim over groups (ascending key), every step > 2 SE."""
    return resolved_trend([g.to_numpy(float) for _, g in groupby], increasing,
                          never_as_inf=never_as_inf)


claims = []


def claim(cid, ref, statement, metric, measured, expected, ok):
    claims.append({"claim_id": cid, "thesis_ref": ref, "statement": statement, "metric": metric,
                   "measured": measured, "expected": expected, "pass": bool(ok)})


def unbonded(r) -> str:
    """Note of the runs whose layer kept no bonded block (analysis.structure rule 0)."""
    n = int(r["disaggregated"].astype(bool).sum()) if "disaggregated" in r else 0
    return f" (no bonded block left in {n} of {len(r)}: unbonded band)" if n else ""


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
                                                              types.items())
              + unbonded(r), t, types.index[0] == t)
if len(co):
    g = co.groupby("cohesion")
    bl = trend(g["block_length_mean"])
    claim("C7-block-length-cohesion", "7.3.2, Fig 7-18, Table 7-4",
          "block length increases with the layer cohesion",
          "mean block length per cohesion (mean +/- std over 3 seeds)",
          "; ".join(f"c={c:g}: {ms(x)}" for c, x in g["block_length_mean"])
          + f" ({bl[1]}; no blocks: skipped)",
          "increasing with cohesion (every step > 2 SE)", bl[0])
    ff = g["first_fracture_strain"]
    fft = trend(ff, never_as_inf=True)
    claim("C7-first-fracture-cohesion", "7.3.2, Fig 7-19 (elastic matrix; here ductile)",
          "the first fracture needs more strain at higher cohesion",
          "model extension at the 5th broken bond (nan: never) per cohesion, 3 seeds",
          "; ".join(f"c={c:g}: {ms(x)}" for c, x in ff) + f" ({fft[1]})",
          "increasing with cohesion (every step > 2 SE)", fft[0])
ro = runs[(runs["scene"] == "ch7_rotation") & np.isclose(runs["cohesion"], 0.01)]
if len(ro):
    g = ro.groupby("dip")
    rt = trend(g["rotation_sign_fraction"])
    claim("C7-rotation-consistency-dip", "7.3.3, Figs 7-20, 7-21",
          "the higher the dip, the more consistently the blocks rotate the same way",
          "size-weighted fraction of blocks rotating with the majority sign, c = 0.01, 3 seeds",
          "; ".join(f"dip {d:g}: {ms(x)}" for d, x in g["rotation_sign_fraction"])
          + f" ({rt[1]})", "increasing with dip (every step > 2 SE)", rt[0])
    top = ro[ro["dip"] == ro["dip"].max()]
    sg = resolved_sign(top["rotation_mean_sign"], negative=True)
    claim("C7-rotation-against-dip", "7.3.3, 7.5 (5)",
          "blocks rotate against the dip direction (anticlockwise = negative)",
          f"size-weighted mean sign of the final rotation at dip {ro['dip'].max():g}",
          ms(top["rotation_mean_sign"]) + f" ({sg[1]})", "< 0 (> 2 SE)", sg[0])
    gm = ro.groupby("dip")["block_length_max"]
    lt = trend(gm)
    claim("C7-longest-block-dip", "7.3.2, Table 7-4",
          "the longest block is longer for a higher dip",
          "longest block per run, c = 0.01, 3 seeds",
          "; ".join(f"dip {d:g}: {ms(x)}" for d, x in gm) + f" ({lt[1]})",
          "increasing with dip (every step > 2 SE)", lt[0])

def near(values, target, tol):
    v = np.asarray(values, float)
    v = v[np.isfinite(v)]
    return len(v) > 0 and abs(float(v.mean()) - target) <= tol


duct = runs[runs["matrix"] == "ductile"]
fr = duct[duct["n_traces"] > 0]
claim("C7-fracture-normal-ductile", "7.3.2, Fig 7-16",
      "in a ductile matrix the fractures are normal to the layer (old metric: all traces)",
      "event-weighted mean acute angle trace-layer per run, all traces (PCA of short traces "
      "follows the layer edge: kept for comparison), mean +/- std over ductile runs",
      ms(fr["mean_angle_to_layer"]), "90 +/- 15", near(fr["mean_angle_to_layer"], 90.0, 15.0))
fc = duct[duct["n_traces_crossing"] > 0]
claim("C7-fracture-normal-ductile-crossing", "7.3.2, Fig 7-16",
      "in a ductile matrix the fractures are normal to the layer",
      "event-weighted mean acute angle trace-layer per run over traces crossing >= 1/2 the "
      "layer thickness (analysis.fractures.crossing_traces), mean +/- std over ductile runs",
      ms(fc["mean_angle_to_layer_crossing"]), "90 +/- 15",
      near(fc["mean_angle_to_layer_crossing"], 90.0, 15.0))
fn = duct[duct["n_traces"] > 0]
claim("C7-fracture-normal-ductile-normals", "7.3.2, Fig 7-16",
      "in a ductile matrix the fractures are normal to the layer",
      "event-weighted mean acute angle crack-layer per run, crack = perpendicular to the axial "
      "mean of its broken bonds' normals (analysis.fractures item 5), mean +/- std over "
      "ductile runs", ms(fn["mean_angle_to_layer_normals"]), "90 +/- 15",
      near(fn["mean_angle_to_layer_normals"], 90.0, 15.0))
el = runs[runs["scene"] == "ch7_elastic"]
mx = runs[runs["scene"] == "ch7_matrix"]
if len(el):
    dip = float(el["dip"].iloc[0])
    claim("C7-fracture-sigma1-elastic", "7.3.2, Fig 7-17, 7.5 (3)",
          f"in an elastic matrix (equal E) the fractures are parallel to sigma_1 (dip {dip:g})",
          "event-weighted mean acute angle crack-sigma_1 (vertical) per run, crack from the "
          "bond normals, ch7_elastic runs (both cohesions, 3 seeds)",
          ms(el["mean_angle_to_sigma1_normals"]), "0 +/- 15",
          near(el["mean_angle_to_sigma1_normals"], 0.0, 15.0))
    claim("C7-fracture-sigma1-elastic-crossing", "7.3.2, Fig 7-17",
          "in an elastic matrix the fractures are parallel to sigma_1 (crossing-trace PCA)",
          "event-weighted mean acute angle trace-sigma_1 per run, crossing traces",
          ms(el["mean_angle_to_sigma1_crossing"]), "0 +/- 15",
          near(el["mean_angle_to_sigma1_crossing"], 0.0, 15.0))
    claim("C7-fracture-sigma1-elastic-alltraces", "7.3.2, Fig 7-17",
          "in an elastic matrix the fractures are parallel to sigma_1 (old metric: all traces)",
          "event-weighted mean acute angle trace-sigma_1 per run, all traces",
          ms(el["mean_angle_to_sigma1"]), "0 +/- 15", near(el["mean_angle_to_sigma1"], 0.0, 15.0))
if len(el) and len(mx):
    a_el, a_mx = el["mean_angle_to_sigma1_normals"], mx["mean_angle_to_sigma1_normals"]
    mc = resolved_step(a_el, a_mx)
    claim("C7-fracture-matrix-contrast", "7.3.2, Figs 7-16, 7-17, 7.4",
          "the matrix sets the fracture orientation: closer to sigma_1 in the elastic matrix "
          "than in the ductile one (same geometry, dip 30)",
          "mean acute angle crack (bond normals)-sigma_1: elastic vs ductile (ch7_matrix)",
          f"elastic {ms(a_el)}; ductile {ms(a_mx)}; ductile - elastic {mc[0]:+.3g}"
          + ("" if mc[1] else " (not resolved)"), "elastic < ductile (> 2 SE)",
          bool(mc[1] and mc[0] > 0))
    claim("C7-fracture-normal-ductile-d30", "7.3.2, Fig 7-16",
          "in a ductile matrix the fractures are normal to the layer, at dip 30 too",
          "mean acute angle crack (bond normals)-layer, ch7_matrix (ductile, dip 30, 3 seeds)",
          ms(mx["mean_angle_to_layer_normals"]), "90 +/- 15",
          near(mx["mean_angle_to_layer_normals"], 90.0, 15.0))
if len(el):
    g = el.groupby("cohesion")["first_fracture_strain"]
    et = trend(g, never_as_inf=True)
    claim("C7-first-fracture-elastic", "7.3.2, Fig 7-19",
          "elastic matrix: the first fracture needs more strain at higher cohesion",
          "model extension at the 5th broken layer-layer bond (nan: never), 3 seeds",
          "; ".join(f"c={c:g}: {ms(x)}" for c, x in g) + f" ({et[1]})",
          "increasing with cohesion (every step > 2 SE)", et[0])
    want = {0.05: 0.031, 0.15: 0.077}
    got = g.mean()
    ok = all(c in got.index and np.isfinite(got[c]) and 0.5 <= got[c] / w <= 2.0
             for c, w in want.items())
    claim("C7-first-fracture-elastic-values", "7.3.2, Fig 7-19",
          "elastic matrix: first fracture at 3.1 % strain (c = 0.05) and 7.7 % (c = 0.15)",
          "mean first-fracture extension per cohesion, 3 seeds",
          "; ".join(f"c={c:g}: {got.get(c, np.nan):.3g}" for c in want),
          "0.031, 0.077 (within a factor 2)", ok)
cf = runs[runs["scene"] == "ch7_confining"]
if len(cf):
    expect = {0.01: "torn", 0.03: "domino", 0.06: "domino"}
    for f, t in expect.items():
        r = cf[np.isclose(cf["confining"], f)]
        if len(r):
            types = r["structure"].value_counts()
            claim(f"C7-confining-type-f{f:g}", "7.3.1, Figs 7-12, 7-13",
                  f"confining force {f:g} gives {t} boudins (text: low f torn from tensile "
                  "fractures, f = 0.03 domino from hybrid ones, high f slipped asymmetric "
                  "blocks from shear fractures; the classifier's closest type: domino)",
                  "majority structure type over 3 seeds (c = 0.01, layer 6 of 24 at quick)",
                  ", ".join(f"{k} x{n}" for k, n in types.items()) + unbonded(r), t,
                  types.index[0] == t)
    g = cf.groupby("confining")["frac_tensile"]
    cm = trend(g, increasing=False)
    claim("C7-confining-mode", "7.3.1, Figs 7-12, 7-13",
          "the higher the confining force, the less tensile the fractures (tensile, hybrid, "
          "shear)", "event-weighted tensile fraction of the layer's trace breaks, 3 seeds",
          "; ".join(f"f={f:g}: {ms(x)}" for f, x in g) + f" ({cm[1]})",
          "decreasing with f (every step > 2 SE)", cm[0])
lg = runs[runs["scene"] == "ch7_large"]
if len(lg):
    types = lg["structure"].value_counts()
    claim("C7-large-not-separated", "7.3.1, Fig 7-9",
          "1500 x 430, dip 10, c = 0.075, f = 0.03: asymmetric boudins from shear fractures "
          "that do not separate", "structure types and blocks over 3 seeds (quick: 80 x 24)",
          ", ".join(f"{k} x{n}" for k, n in types.items())
          + f"; blocks {ms(lg['n_blocks'])}", ">= 2 blocks, not torn",
          float(lg["n_blocks"].median()) >= 2 and types.index[0] != "torn")
en = runs[runs["scene"] == "ch7_ends"]
if len(en):
    g = en.groupby("ends")["end_rotation_excess"]
    es = resolved_step(en[en["ends"] == "square_welded"]["end_rotation_excess"],
                       en[en["ends"] == "open"]["end_rotation_excess"])
    claim("C7-ends-square", "7.3.4, Fig 7-22",
          "open ends disturb the end blocks; square welded ends remove the boundary effect",
          "end-block excess rotation: mean |rotation| of the two end blocks minus that of the "
          "inner blocks (deg), c = 0.01, dip 10",
          "; ".join(f"{e}: {ms(x)}" for e, x in g) + f"; open - square_welded {es[0]:+.3g}"
          + ("" if es[1] else " (not resolved)"), "square_welded < open (> 2 SE)",
          bool(es[1] and es[0] > 0))
pd.DataFrame(claims, columns=["claim_id", "thesis_ref", "statement", "metric", "measured",
                              "expected", "pass"]).to_csv(sm.output.claims, index=False)
