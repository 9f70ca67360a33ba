"""Snakemake script: issue 6 item 5, what the quick preset loses. For each ch7_fidelity case
(the thesis's pinch-and-swell c = 0.1 / f = 0.015 and torn c = 0.15 / f = 0.01, and
c = 0.01 / f = 0.01, torn at quick), the quick run (CH7_FIDELITY, workflow/rules/ch7.smk) next to
same case loaded 4x slower (ch7_fidelity), with the claim metrics of both and the thesis's
expected structure type."""

import json
import sys
from pathlib import Path

import pandas as pd

sm = snakemake  # noqa: F821 - injected by Snakemake
sys.stderr = open(sm.log[0], "w")
EXPECTED = {"c0.1_f0.015": "pinch-and-swell", "c0.1_f0.01": "drawn", "c0.15_f0.01": "torn",
            "c0.01_f0.01": "(no thesis type; torn at quick)"}
METRICS = ["structure", "n_blocks", "n_broken", "first_fracture_strain", "block_length_mean",
           "block_length_max", "min_thickness_ratio", "mean_angle_to_layer",
           "mean_angle_to_layer_crossing", "mean_angle_to_layer_normals", "n_traces_crossing",
           "frac_tensile",
           "rotation_sign_fraction", "rotation_mean_sign", "s1_tail", "n_particles", "steps",
           "wall_s"]
rows = []
for kind, paths, spec_paths in (("quick", sm.input.quick, sm.input.quick_specs),
                                ("4x slower loading", sm.input.fine, sm.input.fine_specs)):
    for p, sp in zip(paths, spec_paths, strict=True):
        s = json.loads(Path(p).read_text())
        spec = json.loads(Path(sp).read_text())
        case = f"c{s['cohesion']:g}_f{s['confining']:g}"
        rows.append({"case": case, "run": kind, "scene": s["scene"], "variant": s["variant"],
                     "strain_rate": spec["loading"]["strain_rate"],
                     "density": spec["material"]["density"],
                     "expected_structure": EXPECTED.get(case, ""),
                     **{k: s.get(k) for k in METRICS}})
pd.DataFrame(rows).sort_values(["case", "strain_rate"], ascending=[True, False]).to_csv(
    sm.output[0], index=False)
