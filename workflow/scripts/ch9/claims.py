"""Snakemake script: chapter 9's claims (results/claims/ch9.csv): the boudin block shapes over
chapters 7 and 8, the boudin structures that occur, the cohesion of pinch-and-swell in pure
vs simple shear, and SPH-DEM (ch. 6.4) vs DEM-only (ch. 7) boudinage at their competency
contrasts (block rectangularity; pinch-and-swell at low, torn at high contrast per model);
the pooled shape table (ch. 6.4 blocks included, chapter ch6), the runs' contrast table and
the runs fig_9_01 and fig_9_02 show."""

import json
import sys

import numpy as np
import pandas as pd

from analysis.block_shape import MIN_DISCS
from analysis.claims import mean_se
from analysis.comparison import (
    contrast_ends,
    contrast_overlap,
    dem_contrast,
    most_common,
    nearest_in_contrast,
    pinch_and_swell_cohesion,
    rectangularity_comparison,
    shape_shares,
    sph_dem_contrast,
)

sm = snakemake  # noqa: F821 - injected by Snakemake
sys.stderr = open(sm.log[0], "w")
shapes = pd.concat([pd.read_csv(p) for p in sm.input.shapes], ignore_index=True)
shapes["chapter"] = shapes["run"].str.slice(0, 3)
sph_shapes = pd.concat([pd.read_csv(p) for p in sm.input.sph_shapes]
                       or [pd.DataFrame(columns=shapes.columns)], ignore_index=True)
sph_shapes["chapter"] = "ch6"
pd.concat([shapes, sph_shapes], ignore_index=True).to_csv(sm.output.shapes, index=False)
ch7 = pd.read_csv(sm.input.ch7_runs)
ch8 = pd.read_csv(sm.input.ch8_runs)
pure = ch7[ch7["scene"].isin(sm.params.pure_scenes) & ch7["variant"].isin(sm.params.pure)]
simple = ch8[(ch8["scene"] == "ch8_layer") & ch8["variant"].isin(sm.params.simple)]
rows = []


def claim(cid, ref, statement, metric, measured, expected, ok):
    rows.append({"claim_id": cid, "thesis_ref": ref, "statement": statement, "metric": metric,
                 "measured": measured, "expected": expected, "pass": bool(ok)})


# block shapes: blocky most common, lensoidal next, in each chapter and pooled
for label, part in (("pure and simple shear", shapes), ("pure shear (ch. 7)",
                    shapes[shapes["chapter"] == "ch7"]),
                    ("simple/sub-simple shear (ch. 8)", shapes[shapes["chapter"] == "ch8"])):
    sh = shape_shares(part)
    mc = most_common(sh, "blocky")
    counts = part["shape"].value_counts().to_dict()
    tag = {"pure and simple shear": "all", "pure shear (ch. 7)": "ch7"}.get(label, "ch8")
    claim(f"C9-shape-blocky-{tag}", "9.2, Figs 9-6..9-8",
          f"blocky is the most common boudin block shape ({label})",
          f"mean per-run share of blocks (>= {MIN_DISCS} discs, runs with >= 2 such blocks) "
          "per shape class (analysis.block_shape), blocky vs the next class, > 2 SE over runs",
          f"blocky {mc['mean']:.2f} vs {mc['next']} {mc['next_mean']:.2f} over {mc['n_runs']} "
          f"runs; blocks {counts}", "blocky leads, resolved",
          mc["leads"] and mc["resolved"])
    if tag == "all":
        # lensoidal the second: ahead of irregular by > 2 SE of the per-run difference
        d, se = mean_se(sh["lensoidal"] - sh["irregular"]) if len(sh) else (np.nan, np.nan)
        lens_mean = float(sh["lensoidal"].mean()) if len(sh) else np.nan
        irr_mean = float(sh["irregular"].mean()) if len(sh) else np.nan
        claim("C9-shape-lensoidal", "9.2, Figs 9-9, 9-10",
              "lensoidal is the other relatively common shape (after blocky)",
              "mean per-run share of lensoidal vs irregular blocks (as above), > 2 SE",
              f"lensoidal {lens_mean:.2f}, irregular {irr_mean:.2f} over {len(sh)} runs",
              "lensoidal > irregular, resolved", bool(np.isfinite(se) and d > 2 * se))

# boudin structures (analysis.structure) that occur in chapters 7 and 8
seen = pd.concat([ch7["structure"], ch8.loc[ch8["kind"] == "layer", "structure"]])
counts = seen.value_counts().to_dict()
want = ["drawn", "torn", "domino"]
claim("C9-structures-occur", "9.2", "drawn, torn and domino boudins appear in the simulations",
      "structure types over all ch. 7 and ch. 8 layer runs (analysis.structure)",
      str(counts), "each of " + ", ".join(want) + " in >= 1 run",
      all(counts.get(w, 0) > 0 for w in want))
claim("C9-no-gash-shearband", "9.2", "gash and shearband boudins do not occur",
      "not testable here: analysis.structure has no gash or shearband class, so a run cannot "
      "show one", "not tested", "none", False)

# pinch-and-swell needs a lower cohesion in simple shear than in pure shear
c_pure, d_pure = pinch_and_swell_cohesion(pure)
c_simple, d_simple = pinch_and_swell_cohesion(simple)
claim("C9-pinch-cohesion", "9.3, Fig 9-2",
      "simple shear needs a lower cohesion (~0.003) than pure shear (~0.01) for pinch-and-swell",
      "highest cohesion at which most runs are pinch-and-swell: pure shear = ch. 7 runs at "
      "confining 0.01, ductile matrix (ch7_cohesion, ch7_structure, ch7_rotation); simple "
      "shear = ch8_layer (every dip); nominal (thesis) cohesions",
      f"pure {c_pure:g} ({d_pure}); simple {c_simple:g} ({d_simple})",
      "simple < pure (thesis 0.003 vs 0.01)",
      np.isfinite(c_pure) and np.isfinite(c_simple) and c_simple < c_pure)

# ---- SPH-DEM (ch. 6.4) vs DEM-only (ch. 7 pure shear) at their competency contrasts ----
mats = pd.read_csv(sm.input.materials)
ch6 = pd.read_csv(sm.input.ch6_runs)
ch6["run"] = ch6["scene"] + "/" + ch6["variant"]
ch7["run"] = ch7["scene"] + "/" + ch7["variant"]
sph = ch6[ch6["run"].isin(list(sm.params.sph))].copy()
sph["model"], sph["parameter"] = "SPH-DEM", sph["viscosity"].map(lambda m: f"mu = {m:g} Pa s")
sph["contrast"] = [sph_dem_contrast(**sm.params.sph[r]) for r in sph["run"]]
dem = ch7[ch7["run"].isin(list(sm.params.dem))].copy()
dem["model"], dem["parameter"] = "DEM-only", dem["cohesion"].map(lambda c: f"c = {c:g}")
dem["contrast"] = [dem_contrast(mats, **sm.params.dem[r]) for r in dem["run"]]
rect = pd.concat([sph_shapes, shapes]).groupby("run")["rectangularity"].agg(["mean", "size"])
cols = ["model", "run", "parameter", "seed", "contrast", "structure"]
table = pd.concat([sph[cols], dem[cols]], ignore_index=True)
table["shape_blocks"] = table["run"].map(rect["size"]).fillna(0).astype(int)
table["rectangularity_mean"] = table["run"].map(rect["mean"])
table.to_csv(sm.output.contrast, index=False)

ov = contrast_overlap(sph["contrast"], dem["contrast"]) if len(sph) and len(dem) else None
rng = (f"SPH-DEM K {sph['contrast'].min():.3g}..{sph['contrast'].max():.3g}, DEM-only "
       f"{dem['contrast'].min():.3g}..{dem['contrast'].max():.3g}" if len(sph) and len(dem)
       else "a model without runs")
ov_text = (f"overlap {ov[0]:.3g}..{ov[1]:.3g}" if ov else "no overlap: the nearest pairs are "
           "matched as far as the two models allow")
rc = rectangularity_comparison(sph_shapes, shapes[shapes["run"].isin(dem["run"])])
claim("C9-sph-dem-irregular", "9.1, Fig 9-1",
      "SPH-DEM boudin blocks are more deformed and irregular than DEM-only blocks, which are "
      "rectangular",
      f"per-run mean rectangularity (analysis.block_shape: mean / 90th-percentile thickness, "
      f"blocks >= {MIN_DISCS} discs) of the ch. 6.4 runs vs the ch. 7 pure-shear runs "
      "(confining 0.01, ductile matrix), difference > 2 SE of the run-to-run scatter",
      f"{rc['status']}: SPH-DEM {rc['sph_mean']:.3f} +/- {rc['sph_se']:.2g} SE "
      f"({rc['sph_runs']} runs, {rc['sph_blocks']} blocks, non-blocky share "
      f"{rc['sph_non_blocky']:.2f}); DEM-only {rc['dem_mean']:.3f} +/- {rc['dem_se']:.2g} SE "
      f"({rc['dem_runs']} runs, {rc['dem_blocks']} blocks, non-blocky "
      f"{rc['dem_non_blocky']:.2f}); difference {rc['diff']:+.3g}",
      "SPH-DEM lower, resolved (> 2 SE)", rc["pass"])
for label, part in (("SPH-DEM (ch. 6.4, matrix viscosity series)", sph),
                    ("DEM-only (ch. 7, layer cohesion series)", dem)):
    ce = contrast_ends(part) if len(part) else {"status": "not resolved", "pass": False,
                                                "detail": "no runs", "note": ""}
    tag = "sph" if label.startswith("SPH") else "dem"
    claim(f"C9-contrast-structure-{tag}", "9.1, 9.3",
          f"{label}: lower competency contrast gives pinch-and-swell, higher torn boudins",
          "majority structure (analysis.structure; ch. 6.4: sph_boudinage, 'fragmented' when "
          "< 80 % of the layer is in blocks) at the lowest and highest contrast K = layer "
          "tensile strength / (pure-shear viscosity x strain rate) "
          "(analysis.comparison.competency_contrast) run at least twice",
          f"{ce['status']}: {ce['note']} ({ce['detail']}; {rng}, {ov_text})",
          "pinch-and-swell at the lowest K, torn at the highest", ce["pass"])

pd.DataFrame(rows).to_csv(sm.output.claims, index=False)


# the pairs of Fig 9-1: the SPH-DEM run (seed 1 where there is one) at the lowest and the
# highest contrast, each with the DEM-only run nearest in log K (seed 1 preferred)
def first_seed(g):
    return g.sort_values(["seed", "run"]).iloc[0]


pairs = []
if len(sph) and len(dem):
    for end, k in (("lowest", sph["contrast"].min()), ("highest", sph["contrast"].max())):
        s_row = first_seed(sph[np.isclose(sph["contrast"], k)])
        d_k = dem.loc[nearest_in_contrast(k, dem["contrast"]), "contrast"]
        d_row = first_seed(dem[np.isclose(dem["contrast"], d_k)])
        pairs.append({"end": end,
                      **{f"sph_{c}": s_row[c] for c in ("run", "parameter", "contrast",
                                                         "structure")},
                      **{f"dem_{c}": d_row[c] for c in ("run", "parameter", "contrast",
                                                         "structure")},
                      "ratio": float(d_row["contrast"] / s_row["contrast"])})
with open(sm.output.pairs, "w") as f:
    json.dump({"pairs": pairs, "ranges": rng, "overlap": list(ov) if ov else None,
               "overlap_text": ov_text}, f, indent=1, default=float)


# the runs of Fig 9-2: seed 1 at the pinch-and-swell cohesion of each (the lowest cohesion
# where there is none), the first such variant
def pick(runs, c):
    cc = c if np.isfinite(c) else runs["cohesion"].min()
    g = runs[(runs["cohesion"] == cc)].sort_values("variant")
    g1 = g[g["seed"] == 1] if (g["seed"] == 1).any() else g
    r = g1.iloc[0]
    return {"scene": r["scene"], "variant": r["variant"], "cohesion": float(cc),
            "structure": r["structure"], "pinch_and_swell": bool(np.isfinite(c))}


choice = {"pure": pick(pure, c_pure) if len(pure) else None,
          "simple": pick(simple, c_simple) if len(simple) else None}
with open(sm.output.choice, "w") as f:
    json.dump(choice, f, indent=1)
