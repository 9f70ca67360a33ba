"""Snakemake script: chapter-8 tables from the per-run summaries: results/tables/ch8_runs.csv,
jeffery_8.csv (block rotation vs Jeffery per aspect ratio and shear strain),
verification_8.csv (the verification numbers), table_8_3.csv (strain-rate series),
ch8_cost.csv (runs, particles, steps, core-hours; paper extrapolated at the measured cost per
particle-step) and the claims results/claims/ch8.csv. A claim that fails stays failed with its
measured value; a comparison whose difference is within 2 standard errors of the seed scatter
is 'not resolved' (pass False)."""

import json
import sys
from pathlib import Path

import numpy as np
import pandas as pd

from analysis.claims import mean_sd, resolved_sign, resolved_step
from workflow import specs

sm = snakemake  # noqa: F821 - injected by Snakemake
sys.stderr = open(sm.log[0], "w")
summ = [json.loads(Path(p).read_text()) for p in sm.input.summaries]
readings = {(s["scene"], s["variant"]): s.pop("wk_readings", []) for s in summ}
runs = pd.DataFrame(summ)
runs.to_csv(sm.output.runs, index=False)
preset = runs["preset"].iloc[0]


def tab(scene, name="detail.csv"):
    out = []
    for p in sm.input.details if name == "detail.csv" else sm.input.series:
        parts = Path(p).parts
        if parts[-3] == scene and Path(p).name == name:
            d = pd.read_csv(p) if Path(p).stat().st_size else pd.DataFrame()
            d["variant"] = parts[-2]
            out.append(d)
    return pd.concat(out, ignore_index=True) if out else pd.DataFrame()


# ---- jeffery_8.csv ----
jt = tab("ch8_jeffery")
cols = ["aspect_ratio", "gamma", "measured_deg", "jeffery_deg", "rel_error"]
jt = jt[cols].sort_values(["aspect_ratio", "gamma"]) if len(jt) else pd.DataFrame(columns=cols)
jt.to_csv(sm.output.jeffery, index=False)

# ---- verification_8.csv ----
ver = []


def vrow(test, run, metric, measured, reference, ok, note=""):
    # ok None / NaN: no target (reported only)
    ok = None if ok is None or (isinstance(ok, float) and np.isnan(ok)) else bool(ok)
    ver.append({"test": test, "run": run, "metric": metric, "measured": measured,
                "reference": reference, "pass": ok, "note": note})


for _, r in runs[runs["scene"] == "ch8_verify_simple"].iterrows():
    run = f"{r['scene']}/{r['variant']}"
    vrow("a: simple shear", run, "final wall shear strain gamma", r["final_gamma"],
         "applied", True)
    vrow("a: simple shear", run, "mean tilt of the interior vertical markers [deg]",
         r["vertical_mean_deg"], f"atan(gamma) = {r['expected_deg']:.2f} +/- 2",
         abs(r["vertical_mean_deg"] - r["expected_deg"]) <= 2.0)
    vrow("a: simple shear", run, "largest |tilt - atan(gamma)| over the markers [deg]",
         r["vertical_max_err_deg"], "<= 2", r["vertical_max_err_deg"] <= 2.0,
         f"{r['vertical_n']} markers, margin 0.5 H from the side walls")
    vrow("a: simple shear", run, "internal shear strain (mean marker slope change)",
         r["internal_gamma"], f"{r['final_gamma']:.3f} (walls)",
         abs(r["internal_gamma"] - r["final_gamma"]) <= 0.05 * r["final_gamma"])
    vrow("a: simple shear", run, "largest |angle| of the horizontal markers [deg]",
         r["horizontal_max_abs_deg"], "<= 2", r["horizontal_max_abs_deg"] <= 2.0)
    vrow("a: simple shear", run, "rms distance of horizontal marker discs from their line",
         r["horizontal_rms_max"], f"initial {r['horizontal_rms0_max']:.3f} (x 1.5 at most)",
         r["horizontal_rms_max"] <= 1.5 * r["horizontal_rms0_max"])
    vrow("a: simple shear", run, "R^2 of the internal shear strain vs time after the ramp",
         r["marker_gamma_r2"], ">= 0.99", r["marker_gamma_r2"] >= 0.99,
         f"slope {r['marker_gamma_rate']:.3g} vs applied {r['shear_rate_applied']:.3g} per time")
    vrow("a: simple shear", run, "internal shear rate / applied (after the ramp)",
         r["marker_gamma_rate"] / r["shear_rate_applied"], "1 +/- 0.05",
         abs(r["marker_gamma_rate"] / r["shear_rate_applied"] - 1) <= 0.05)
for _, r in runs[runs["scene"].isin(["ch8_verify_subsimple",
                                     "ch8_verify_subsimple_pl"])].iterrows():
    run = f"{r['scene']}/{r['variant']}"
    vrow("b: sub-simple", run, "Wk of the interior particles' mean velocity gradient",
         r["p_wk_tail"], "thesis 0.5 +/- 0.05", abs(r["p_wk_tail"] - 0.5) <= 0.05,
         f"mean over the second half of the snapshots ({r['n_flow_snapshots']}), std "
         f"{r['p_wk_tail_std']:.3g}")
    vrow("b: sub-simple", run, "angle between the flow apophyses (particles) [deg]",
         r["p_apophyses_angle_deg_tail"], "thesis 60 +/- 5",
         abs(r["p_apophyses_angle_deg_tail"] - 60) <= 5)
    vrow("b: sub-simple", run, "Wk the walls impose (L = [[dW/W, dD/H], [0, dH/H]])",
         r["w_wk_tail"], f"particles {r['p_wk_tail']:.3f} +/- 0.05",
         abs(r["w_wk_tail"] - r["p_wk_tail"]) <= 0.05)
    for rd in readings.get((r["scene"], r["variant"]), []):
        vrow("b: sub-simple", run, f"Wk of the applied rates, reading: {rd['reading']}",
             rd["wk"], "thesis 0.5", abs(rd["wk"] - 0.5) <= 0.05,
             f"e = {rd['e']:.3g}, g = {rd['g']:.3g} per time; apophyses "
             f"{rd['apophyses_angle_deg']:.1f} deg")
for _, r in jt[jt["gamma"] == 0.5].iterrows() if len(jt) else []:
    R = r["aspect_ratio"]
    vrow("c: Jeffery", f"ch8_jeffery/R{R:g}", f"rotation at gamma 0.5, R = {R:g} [deg]",
         r["measured_deg"], f"Jeffery {r['jeffery_deg']:.3f} (+/- 10 % for R <= 5)",
         abs(r["rel_error"]) <= 0.1 if R <= 5 else None,
         f"rel. error {r['rel_error']:+.3f}")
pd.DataFrame(ver).to_csv(sm.output.verification, index=False)

# ---- table 8-3: strain-rate series (dip 15, c = 0.005; v = 0.01 from ch8_layer) ----
THESIS_DT = 0.04
rate = runs[(runs["scene"] == "ch8_rate")
            | ((runs["scene"] == "ch8_layer") & np.isclose(runs["dip"], 15.0)
               & np.isclose(runs["cohesion"], 0.005))].copy()
if len(rate):
    rate["v"] = rate["shear_velocity"]
    rows = []
    for v, g in rate.groupby("v"):
        sp = specs.resolve(sm.config, g["scene"].iloc[0], g["variant"].iloc[0], preset)
        href = sp["loading"].get("reference_height", sp["packing"]["height"])
        rows.append({"shear_velocity": v, "runs": len(g),
                     "thesis_shear_rate_per_step": 2 * v / href * THESIS_DT,
                     "thesis_final_shear_strain": 2 * v / href * 18000.0,
                     "applied_shear_rate_per_time": float(g["shear_rate_applied"].mean()),
                     "final_shear_strain": float(g["final_gamma"].mean()),
                     "n_blocks_mean": float(g["n_blocks"].mean()),
                     "broken_fraction_mean": float(g["broken_fraction"].mean()),
                     "broken_fraction_std": float(g["broken_fraction"].std(ddof=1))
                     if len(g) > 1 else np.nan,
                     "structures": ", ".join(f"{k} x{n}" for k, n in
                                             g["structure"].value_counts().items())})
    pd.DataFrame(rows).to_csv(sm.output.table_8_3, index=False)
else:
    pd.DataFrame(columns=["shear_velocity"]).to_csv(sm.output.table_8_3, index=False)

# ---- cost ----
cost = []
for scene, g in runs.groupby("scene"):
    core_s = float((g["wall_s"] * g["threads"]).sum())
    us = 1e6 * core_s / float((g["n_particles"] * g["steps"]).sum())
    q = specs.resolve(sm.config, scene, g["variant"].iloc[0], preset)
    per_area = float(g["n_particles"].mean()) / (q["packing"]["width"] * q["packing"]["height"])
    paper = [specs.resolve(sm.config, scene, v, "paper") for v in g["variant"]
             if v in specs.scene_variants(sm.config, scene, "paper")]
    n_paper = [per_area * s["packing"]["width"] * s["packing"]["height"] for s in paper]
    ps = sum(n * s["run"]["steps"] for n, s in zip(n_paper, paper, strict=True))
    cost.append({"scene": scene, "preset": preset, "runs": len(g),
                 "particles_mean": float(g["n_particles"].mean()),
                 "steps_mean": float(g["steps"].mean()),
                 "wall_s_total": float(g["wall_s"].sum()), "core_hours": core_s / 3600.0,
                 "us_per_particle_step": us,
                 "paper_particles_mean": float(np.mean(n_paper)) if n_paper else np.nan,
                 "paper_steps_mean": float(np.mean([s["run"]["steps"] for s in paper]))
                 if paper else np.nan,
                 "paper_core_hours_est": ps * us * 1e-6 / 3600.0,
                 "thesis_cost": "33 runs of 150k-254k particles, 450 000 steps (ESyS, 8 cores)"})
cost = pd.DataFrame(cost)
tot = {"scene": "all", "preset": preset, "runs": int(cost["runs"].sum()),
       "particles_mean": float(runs["n_particles"].mean()),
       "steps_mean": float(runs["steps"].mean()), "wall_s_total": float(runs["wall_s"].sum()),
       "core_hours": float(cost["core_hours"].sum()),
       "us_per_particle_step": float(np.average(cost["us_per_particle_step"],
                                                weights=cost["runs"])),
       "paper_core_hours_est": float(cost["paper_core_hours_est"].sum()),
       "thesis_cost": cost["thesis_cost"].iloc[0]}
pd.concat([cost, pd.DataFrame([tot])]).to_csv(sm.output.cost, index=False)


# ---- claims ----
ms = mean_sd


def compared(a, b):
    """``(difference of means b - a, resolved)``: resolved beyond 2 combined standard errors of
    the seed scatter (analysis.claims.resolved_step; never with one run on a side)."""
    return resolved_step(a, b)


def unresolved(res) -> str:
    return "" if res else " (not resolved)"


claims = []
NOTE = (f" [{preset}: layer 4 thick (~4 discs), 60 wide, loading 20x faster with the layer "
        "scaled (docs/results/ch8.md)]" if preset == "quick" else f" [{preset}]")


def claim(cid, ref, statement, metric, measured, expected, ok):
    claims.append({"claim_id": cid, "thesis_ref": ref, "statement": statement,
                   "metric": metric + (NOTE if not cid.startswith("C8-verify") else ""),
                   "measured": measured, "expected": expected, "pass": bool(ok)})


def types(g):
    vc = g["structure"].value_counts()
    return vc, ", ".join(f"{k} x{n}" for k, n in vc.items())


vt = pd.DataFrame(ver)
for test, cid, ref in (("a: simple shear", "C8-verify-simple", "8.4.1, Figs 8-6 .. 8-8"),
                       ("b: sub-simple", "C8-verify-subsimple", "8.4.2, Figs 8-9 .. 8-11"),
                       ("c: Jeffery", "C8-verify-jeffery", "8.4.3, Figs 8-12 .. 8-14")):
    sub = vt[vt["test"] == test] if len(vt) else vt
    for k, (_, r) in enumerate(sub.iterrows()):
        if test == "b: sub-simple" and r["metric"].startswith("Wk of the applied"):
            continue  # readings of the stated rates: in verification_8.csv, not claims
        if r["pass"] is None or pd.isna(r["pass"]):
            continue
        claim(f"{cid}-{k + 1}", ref, f"{test}: {r['metric']} ({r['run']})", r["metric"],
              f"{r['measured']:.4g} {r['note']}".strip(), r["reference"], r["pass"])
if len(jt):
    at = jt[jt["gamma"] == 0.5].sort_values("aspect_ratio")
    dec = bool(np.all(np.diff(at["measured_deg"].to_numpy()) < 0)) if len(at) > 1 else False
    claim("C8-verify-jeffery-longer-less", "8.4.3, Fig 8-12",
          "the longer the block, the less it rotates", "rotation at gamma 0.5 vs aspect ratio",
          "; ".join(f"R={r:g}: {m:.3g}" for r, m in zip(at["aspect_ratio"], at["measured_deg"],
                                                        strict=True)),
          "decreasing with R", dec)

lay = runs[runs["scene"] == "ch8_layer"]
l5 = lay[np.isclose(lay["cohesion"], 0.005)]
if len(l5):
    g = l5.groupby("dip")
    lo, hi = l5[l5["dip"] == l5["dip"].min()], l5[l5["dip"] == l5["dip"].max()]
    d, res = compared(lo["rotation_sign_fraction"], hi["rotation_sign_fraction"])
    claim("C8-rotation-consistency-dip", "8.5.1, Fig 8-16",
          "lower dip: blocks rotate both ways; higher dip: consistently one way",
          "size-weighted fraction of blocks rotating with the majority sign, c = 0.005, 3 seeds",
          "; ".join(f"dip {k:g}: {ms(x)}" for k, x in g["rotation_sign_fraction"])
          + f"; highest - lowest dip {d:+.3g}" + unresolved(res),
          "higher at the highest dip (> 2 SE)", res and d > 0)
    sg = resolved_sign(hi["rotation_mean_sign"], negative=False)
    claim("C8-rotation-against-dip", "8.5.1, Fig 8-16 (7.3.4)",
          "at higher dip the blocks rotate against the dip direction (clockwise here: the "
          "layer dips to the left)", f"size-weighted mean sign at dip {hi['dip'].max():g}",
          ms(hi["rotation_mean_sign"]) + f" ({sg[1]})", "> 0 (> 2 SE)", sg[0])
    d, res = compared(lo["total_separation"], hi["total_separation"])
    claim("C8-separation-dip", "8.5.1, Fig 8-17", "total separation grows with the dip",
          "total positive gap between neighbouring final blocks, c = 0.005, 3 seeds",
          "; ".join(f"dip {k:g}: {ms(x)}" for k, x in g["total_separation"])
          + f"; highest - lowest dip {d:+.3g}" + unresolved(res),
          "larger at the highest dip (> 2 SE)", res and d > 0)
    d, res = compared(lo["block_length_mean"], hi["block_length_mean"])
    claim("C8-block-length-dip", "8.5.1, Fig 8-18", "block length does not depend on the dip",
          "mean final block length, c = 0.005, 3 seeds",
          "; ".join(f"dip {k:g}: {ms(x)}" for k, x in g["block_length_mean"])
          + f"; highest - lowest dip {d:+.3g}",
          "no difference beyond 2 SE between the lowest and highest dip (>= 2 seeds, 2 dips)",
          np.isfinite(d) and not res and l5["dip"].nunique() > 1 and len(lo) > 1
          and len(hi) > 1)
    lb = l5.groupby("dip").apply(lambda x: float(np.nanmean(x["lambda_b_final"]
                                                            < x["lambda_m_final"])))
    low = lb[lb.index < 15]
    claim("C8-lambda-b-below-m", "8.5.2, Fig 8-25",
          "lambda_b below lambda_m (model strain higher than the boudins') except at dip 15",
          "fraction of runs with final lambda_b < lambda_m, per dip, c = 0.005, 3 seeds",
          "; ".join(f"dip {k:g}: {v:.2f}" for k, v in lb.items()),
          "> 0.5 at dips < 15, < 0.5 at dip 15",
          bool(len(low) and 15.0 in lb.index and (low > 0.5).all() and lb[15.0] < 0.5))
    shapes = l5["delta_shape"].value_counts()
    claim("C8-delta-rise-fall", "8.5.2, Fig 8-26",
          "the departure factor vs lambda_m rises, then falls (fracturing, then separation "
          "and rotation)", "shape of delta(lambda_m) per run (analysis.shear_boudinage."
          "rises_then_falls), c = 0.005, all dips and seeds",
          ", ".join(f"{k} x{n}" for k, n in shapes.items()), "rise-fall in most runs",
          shapes.get("rise-fall", 0) > 0.5 * len(l5))
d15 = lay[np.isclose(lay["dip"], 15.0)]
if len(d15):
    lo, hi = d15[np.isclose(d15["cohesion"], 0.003)], d15[np.isclose(d15["cohesion"], 0.01)]
    d, res = compared(lo["total_separation"], hi["total_separation"])
    claim("C8-separation-cohesion", "8.5.1, Fig 8-17", "separation grows with the cohesion",
          "total separation, dip 15, c = 0.003 vs 0.01, 3 seeds",
          f"c=0.003: {ms(lo['total_separation'])}; c=0.01: {ms(hi['total_separation'])}; "
          f"diff {d:+.3g}" + unresolved(res), "larger at c = 0.01 (> 2 SE)",
          res and d > 0)
    d, res = compared(lo["block_length_mean"], hi["block_length_mean"])
    claim("C8-block-length-cohesion", "8.5.1, Fig 8-18", "block length grows with the cohesion",
          "mean final block length, dip 15, c = 0.003 vs 0.01, 3 seeds",
          f"c=0.003: {ms(lo['block_length_mean'])}; c=0.01: {ms(hi['block_length_mean'])}; "
          f"diff {d:+.3g}" + unresolved(res), "longer at c = 0.01 (> 2 SE)",
          res and d > 0)
    for c, t in ((0.003, "pinch-and-swell"), (0.005, "drawn"), (0.01, "torn")):
        r = d15[np.isclose(d15["cohesion"], c)]
        if len(r):
            vc, txt = types(r)
            claim(f"C8-cohesion-type-d15-c{c:g}", "8.5.1, Fig 8-19",
                  f"dip 15, c = {c:g} gives {t}", "majority structure type over 3 seeds "
                  "(analysis.structure)", txt, t, vc.index[0] == t)
rt = runs[(runs["scene"] == "ch8_rate") | ((runs["scene"] == "ch8_layer")
                                           & np.isclose(runs["dip"], 15.0)
                                           & np.isclose(runs["cohesion"], 0.005))]
if len(rt):
    g = rt.groupby("shear_velocity")
    slow, fast = rt[rt["shear_velocity"] <= 0.01], rt[rt["shear_velocity"] >= 0.02]
    d, res = compared(slow["broken_fraction"], fast["broken_fraction"])
    claim("C8-rate-diffuse", "8.5.1, Figs 8-21, 8-24, Table 8-3",
          "above a shear strain rate of ~4.7e-6 per step bonds break diffusely (more bonds lost)",
          "fraction of the layer's bonds broken at the end, v <= 0.01 vs v >= 0.02, 3 seeds",
          "; ".join(f"v={k:g}: {ms(x)}" for k, x in g["broken_fraction"])
          + f"; diff {d:+.3g}" + unresolved(res),
          "larger at v >= 0.02 (> 2 SE)", res and d > 0)
    boud = {v: float((x["n_blocks"] >= 2).mean()) for v, x in g}
    claim("C8-rate-boudins-slow", "8.5.1, Fig 8-20",
          "boudins (separated blocks) only below ~4.7e-6 per step (v < 0.02); the layer flows "
          "(pinch-and-swell) above", "share of runs with >= 2 blocks per wall velocity; "
          "structure types", "; ".join(f"v={k:g}: {b:.2f} ({types(g.get_group(k))[1]})"
                                       for k, b in boud.items()),
          "> 0.5 at v <= 0.01, < 0.5 at v >= 0.03",
          any(v <= 0.01 for v in boud) and any(v >= 0.03 for v in boud)
          and all(b > 0.5 for v, b in boud.items() if v <= 0.01)
          and all(b < 0.5 for v, b in boud.items() if v >= 0.03))
ind = runs[runs["scene"] == "ch8_indip"]
if len(ind):
    for c, t, test in ((0.001, "folds (no boudins)", "fold"),
                       (0.005, "stays competent (no boudins, no fold)", "competent")):
        r = ind[np.isclose(ind["cohesion"], c)]
        if not len(r):
            continue
        fold = r["centre_line_deviation"]
        ok = ((r["n_blocks"] <= 1).mean() > 0.5 and (fold.mean() >= 0.5 if test == "fold"
                                                    else fold.mean() < 0.5))
        claim(f"C8-indip-c{c:g}", "8.5.3, Figs 8-27 .. 8-29",
              f"shear in the dip direction: c = {c:g} {t}",
              "blocks and the centre line's largest departure from straight (layer "
              "thicknesses; >= 0.5 = folded), 3 seeds",
              f"blocks {ms(r['n_blocks'])}; fold {ms(fold)}; broken {ms(r['broken_fraction'])}; "
              f"rotation {ms(r['mean_rotation'])} deg",
              "<= 1 block; fold >= 0.5" if test == "fold" else "<= 1 block; fold < 0.5", ok)
sub = runs[runs["scene"] == "ch8_subsimple"]
if len(sub):
    left = sub[sub["dip_direction"] == "left"]
    for c, t in ((0.002, "pinch-and-swell"), (0.005, "drawn"), (0.01, "torn")):
        r = left[np.isclose(left["cohesion"], c)]
        if len(r):
            vc, txt = types(r)
            claim(f"C8-subsimple-type-c{c:g}", "8.5.4, Fig 8-30",
                  f"sub-simple shear against the dip, c = {c:g} gives {t}",
                  "majority structure type over 3 seeds", txt, t, vc.index[0] == t)
    right = sub[sub["dip_direction"] == "right"]
    for c, nb, t in ((0.01, 2, "one fracture at most"), (0.02, 1, "no failure")):
        r = right[np.isclose(right["cohesion"], c)]
        if len(r):
            claim(f"C8-subsimple-indip-c{c:g}", "8.5.4, Fig 8-31",
                  f"sub-simple shear in the dip direction, c = {c:g}: {t}",
                  "number of final blocks (1 seed)", ms(r["n_blocks"]), f"<= {nb}",
                  float(r["n_blocks"].max()) <= nb)
    claim("C8-subsimple-clockwise", "8.5.4, Figs 8-30, 8-31",
          "most blocks rotate clockwise in sub-simple shear",
          "size-weighted mean sign of the final rotation (+1 all clockwise), runs with blocks",
          ms(sub["rotation_mean_sign"]), "> 0", float(np.nanmean(sub["rotation_mean_sign"])) > 0)
st = {s: runs[runs["scene"] == s] for s in ("ch8_pure_stage", "ch8_one_stage",
                                             "ch8_two_stage", "ch8_simple_stage")}
if len(st["ch8_simple_stage"]) and len(st["ch8_pure_stage"]) and len(st["ch8_one_stage"]):
    fs = st["ch8_simple_stage"]["first_fracture_gamma"]
    fp = st["ch8_pure_stage"]["first_fracture_extension"]
    fo = st["ch8_one_stage"]["first_fracture_extension"]
    claim("C8-first-fracture-stages", "8.5.5, Fig 8-34",
          "simple shear needs > 35 % shear strain for the first fracture; pure and sub-simple "
          "shear < 10 % (normal strain)", "strain at the 5th broken bond (nan: never), 3 seeds",
          f"simple gamma {ms(fs)}; pure extension {ms(fp)}; sub-simple extension {ms(fo)}",
          "simple > 0.35; pure, sub-simple < 0.10",
          float(np.nan_to_num(fs, nan=np.inf).mean()) > 0.35 and float(np.nanmean(fp)) < 0.1
          and float(np.nanmean(fo)) < 0.1)
if len(st["ch8_one_stage"]) and len(st["ch8_two_stage"]):
    a, b = st["ch8_two_stage"]["mean_abs_rotation"], st["ch8_one_stage"]["mean_abs_rotation"]
    d, res = compared(a, b)
    claim("C8-rotation-one-vs-two-stage", "8.5.5, Fig 8-35",
          "mean block rotation: one stage (sub-simple) 4.9 +/- 1.0 deg, two stages (pure then "
          "simple) 1.0 +/- 0.7 deg", "size-weighted mean |rotation| of the final blocks per run "
          "(two-stage: during stage 2), 3 seeds; final states (the thesis: at normal strain "
          "30 % / shear 40 %)", f"one stage {ms(b)}; two stages {ms(a)}; diff {d:+.3g}"
          + unresolved(res), "one stage > two stages (> 2 SE)", res and d > 0)
pd.DataFrame(claims, columns=["claim_id", "thesis_ref", "statement", "metric", "measured",
                              "expected", "pass"]).to_csv(sm.output.claims, index=False)
