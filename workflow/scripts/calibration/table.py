"""Snakemake script: concatenate the calibration parts into results/calibration/materials.csv."""

import pandas as pd

sm = snakemake  # noqa: F821 - injected by Snakemake
pd.concat([pd.read_csv(p) for p in sm.input.parts]).to_csv(sm.output[0], index=False)
open(sm.log[0], "w").write(f"{len(sm.input.parts)} parts\n")
