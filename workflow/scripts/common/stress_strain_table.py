"""Snakemake script: one run's time series -> stress-strain table + one-row summary."""

import json

import pandas as pd

from analysis.stress_strain import modulus_and_peak, stress_strain

sm = snakemake  # noqa: F821 - injected by Snakemake
spec = json.loads(open(sm.input.spec).read())
ss = stress_strain(pd.read_csv(sm.input.ts), spec["packing"]["width"])
ss.to_csv(sm.output.table, index=False)
summary = {"scene": spec["scene"], "variant": spec["variant"], "preset": spec["preset"],
           "cohesion": spec["material"]["cohesion"], **modulus_and_peak(ss)}
pd.DataFrame([summary]).to_csv(sm.output.summary, index=False)
