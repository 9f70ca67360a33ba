"""Snakemake script: stability at the extremes -> results/benchmarks/coupling_extremes.csv, one
row per probe run of scene ch6_extremes (config/ch6.yaml: viscosities 10x outside the thesis
range and the largest differential stress, each with the workflow's density scaling, the thesis
density and the fixed scaled density of the mu = 1000 Pa s, sigma_diff = 100 Pa case). A run
either completes (its measured viscosity is reported) or is refused up front by the family
(exit 2: reason and the estimated number of steps) or stopped by a guard (exit 3)."""

import sys

import pandas as pd

from workflow.scripts.ch6.common import summarise

sm = snakemake  # noqa: F821 - injected by Snakemake
sys.stderr = open(sm.log[0], "w")
rows = []
for op, tp, sp in zip(sm.input.outcomes, sm.input.series, sm.input.specs, strict=True):
    spec, r = summarise(op, tp, sp)
    f = spec["fluid"]
    scaling = ("thesis_density" if f.get("density") == 1000.0 else
               "fixed_density" if "reynolds_reference" in f else "reynolds")
    rows.append({"case": spec["variant"], "viscosity": f["viscosity"],
                 "sigma_diff": spec["loading"]["differential_stress"], "scaling": scaling,
                 "coupling_interval": int(f.get("coupling_interval", 1)),
                 **{k: v for k, v in r.items() if k != "meta"}})
pd.DataFrame(rows).to_csv(sm.output[0], index=False)
