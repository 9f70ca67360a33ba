"""Snakemake script: chapter 9's claims (results/claims/ch9.csv): the boudin block shapes over
chapters 7 and 8, the boudin structures that occur, and the cohesion of pinch-and-swell in pure
vs simple shear; the pooled shape table and the runs fig_9_02 shows."""

import json
import sys

import numpy as np
import pandas as pd

from analysis.block_shape import MIN_DISCS
from analysis.claims import mean_se
from analysis.comparison import most_common, pinch_and_swell_cohesion, shape_shares

sm = snakemake  # noqa: F821 - injected by Snakemake
sys.stderr = open(sm.log[0], "w")
shapes = pd.concat([pd.read_csv(p) for p in sm.input.shapes], ignore_index=True)
shapes["chapter"] = shapes["run"].str.slice(0, 3)
shapes.to_csv(sm.output.shapes, index=False)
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

pd.DataFrame(rows).to_csv(sm.output.claims, index=False)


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
