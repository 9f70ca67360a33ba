"""Snakemake script: the speed-accuracy trade of every scene family with measured fidelity
levels -> results/tables/speed_accuracy.csv (every level x metric), the per-study
recommendation table and fig_speed_accuracy.png (error vs core-seconds per family).

Families and their evidence (each a table the workflow already makes, or one extra run):
- SPH verification: our Poiseuille channel at several resolutions (benchmarks.sph
  poiseuille_bench, ours only), relative L2 error of u(y) against the series solution;
- DEM materials: the calibration's resolution study (sample widths x 3 seeds), each macroscopic
  property against the widest sample's;
- coupled 6.3: the coupling benchmark's resolution and coupling-interval cases, the relative
  error of the measured viscosity against the applied one;
- chapter 7: the quick run of c = 0.01 (ch7_rotation) against the same case loaded 4x slower
  (ch7_fidelity): the structure and block/fracture numbers, one seed each;
- chapter 8: the simple-shear verification of the matrix (ch8_verify_simple) at its preset's
  speed-up and loaded 2x / 4x slower (ch8_fidelity_simple), against the exact answer: the
  vertical markers' mean angle against atan(gamma), and the interior's shear rate (from the
  markers) against the walls' applied rate.
"""

import json
import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import pandas as pd  # noqa: E402

from analysis.speed_accuracy import level_rows, recommend  # noqa: E402

sm = snakemake  # noqa: F821 - injected by Snakemake
sys.stderr = open(sm.log[0], "w")
TOL = sm.params.tolerance
parts = []

# SPH verification: one study per viscosity form of ours (the benchmark's "code" column)
sph = pd.read_csv(sm.input.sph)
sph = sph[sph["code"].astype(str).str.startswith("sph_plugin") & sph["l2_error"].notna()]
for code, g in sph.groupby("code", sort=False):
    levels = [{"level": f"n_across {int(r.resolution)}", "n_particles": int(r.particles),
               "steps": int(r.steps), "core_s": float(r.wall_s) * int(r.threads),
               "l2_error": float(r.l2_error)} for r in g.itertuples()]
    parts.append(level_rows("sph_verification", f"poiseuille {code}", levels,
                            {"l2_error": TOL["sph_verification"]}, errors=("l2_error",)))

# DEM materials: one study per material, widths as levels (seed-pooled means and their SE)
for path in sm.input.materials:
    res = pd.read_csv(path)
    if "seed" in res.columns:  # the viscous table also lists each seed: keep the pooled rows
        res = res[res["seed"].astype(str) == "all"]
    for material, g in res.groupby("material", sort=False):
        if g["width"].nunique() < 2:
            continue
        levels = []
        for width, w in g.groupby("width", sort=True):
            cost = (w["wall_s_runs_total"].iloc[0] if "wall_s_runs_total" in w
                    else w["wall_s_per_run_mean"].iloc[0] * w["n_runs"].max())
            lv = {"level": f"width {width:g}", "n_particles": int(w["n_particles"].mean()),
                  "steps": 0, "core_s": float(cost)}
            for r in w.itertuples():
                lv[r.property] = float(r.value)
                lv[f"{r.property}_se"] = float(r.std) / max(float(r.n_seeds), 1.0) ** 0.5
            levels.append(lv)
        props = [p for p in TOL["dem_materials"] if all(p in lv for lv in levels)]
        parts.append(level_rows("dem_materials", material, levels,
                                {p: TOL["dem_materials"][p] for p in props}))

# coupled 6.3: the benchmark's completed cases as three studies (each varies one thing): the
# resolution at k = 1 and the base Reynolds number, the coupling interval k and the density
# scaling (block Reynolds number) at the resolution the k cases use
cpl = pd.read_csv(sm.input.coupling)
cpl = cpl[cpl["outcome"] == "completed"]
re0 = cpl["reynolds"].mode().iloc[0]
n_k = int(cpl.loc[cpl["coupling_interval"] > 1, "resolution"].iloc[0]) \
    if (cpl["coupling_interval"] > 1).any() else int(cpl["resolution"].median())
studies = {
    "resolution (k 1)": (cpl["coupling_interval"] == 1) & (cpl["reynolds"] == re0),
    f"coupling interval k (n {n_k})": (cpl["resolution"] == n_k) & (cpl["reynolds"] == re0),
    f"density scaling, Reynolds number (n {n_k}, k 1)": (cpl["resolution"] == n_k)
    & (cpl["coupling_interval"] == 1),
}
for study, sel in studies.items():
    g = cpl[sel]
    if len(g) < 2:
        continue
    levels = [{"level": f"{r.case} (n {int(r.resolution)}, k {int(r.coupling_interval)}, "
                        f"Re {r.reynolds:g})",
               "n_particles": int(r.particles_sph + r.particles_dem),
               "steps": int(r.steps), "core_s": float(r.wall_s),
               "viscosity_error": float(r.viscosity_error)} for r in g.itertuples()]
    parts.append(level_rows("coupled_6_3", study, levels,
                            {"viscosity_error": TOL["coupled_6_3"]},
                            errors=("viscosity_error",)))

# chapter 7: quick vs 4x slower loading, same size and seed
levels = []
for label, path in ((f"{sm.config['preset']} loading", sm.input.ch7_quick),
                    ("4x slower loading", sm.input.ch7_fine)):
    s = json.loads(Path(path).read_text())
    levels.append({"level": label, "n_particles": int(s["n_particles"]), "steps": int(s["steps"]),
                   "core_s": float(s["wall_s"]) * int(s.get("threads", 1)),
                   "structure": s["structure"], **{m: float(s[m]) for m in TOL["ch7"]
                                                   if m != "structure_same"}})
fine_structure = max(levels, key=lambda lv: lv["core_s"])["structure"]
for lv in levels:
    lv["structure_same"] = 1.0 if lv["structure"] == fine_structure else 0.0
parts.append(level_rows("ch7", "c = 0.01, f = 0.01, dip 10 (one seed)", levels, TOL["ch7"],
                        references={"structure_same": 1.0}))

# chapter 8: the simple-shear verification at its speed-up and slower (exact references)
levels = []
for path in sm.input.ch8:
    s = json.loads(Path(path).read_text())
    levels.append({
        "level": f"{s['scene']}/{s['variant']} ({s['steps']} steps)",
        "n_particles": int(s["n_particles"]), "steps": int(s["steps"]),
        "core_s": float(s["wall_s"]) * int(s.get("threads", 1)),
        "marker_angle_error": abs(s["vertical_mean_deg"] - s["expected_deg"]) / s["expected_deg"],
        "interior_rate_error": abs(s["marker_gamma_rate"] / s["wall_gamma_rate"] - 1.0)})
parts.append(level_rows("ch8", "simple shear of the matrix: loading speed-up", levels, TOL["ch8"],
                        errors=tuple(TOL["ch8"])))

table = pd.concat(parts, ignore_index=True)
table.to_csv(sm.output.table, index=False)
summary = recommend(table)
summary.to_csv(sm.output.summary, index=False)
print(summary.to_string(), file=sys.stderr)

# one panel per family: the worst metric's error of each level vs its cost, per study
fams = list(dict.fromkeys(table["family"]))
fig, axes = plt.subplots(1, len(fams), figsize=(4.2 * len(fams), 3.6), squeeze=False)
for ax, fam in zip(axes[0], fams, strict=True):
    t = table[table["family"] == fam]
    for study, g in t.groupby("study", sort=False):
        # the reference level of a self-convergence study has no error of its own
        refs = set(g.loc[g["reference_kind"] == "reference", "level"])
        worst = (g[~g["level"].isin(refs)].groupby("level", sort=False)
                 .agg(core_s=("core_s", "first"), err=("rel_error", "max"))
                 .dropna().sort_values("core_s"))
        if len(worst):
            ax.plot(worst["core_s"], worst["err"].clip(lower=1e-4), "o-", label=study[:48])
            for lvl, r in worst.iterrows():
                ax.annotate(str(lvl).split(" (")[0], (r["core_s"], max(r["err"], 1e-4)),
                            fontsize=6, xytext=(3, 3), textcoords="offset points")
    ax.axhline(t["tolerance"].max(), color="grey", ls="--", lw=0.8, label="tolerance (max)")
    ax.set(xscale="log", yscale="log", xlabel="cost [core-s]", ylabel="worst relative error",
           title=fam)
    ax.legend(fontsize=6)
fig.suptitle(f"speed vs accuracy per family (preset {sm.config['preset']}; self-convergence "
             "levels are judged against the finest level, most particle-steps)", fontsize=8)
fig.tight_layout()
fig.savefig(sm.output.figure, dpi=120)
