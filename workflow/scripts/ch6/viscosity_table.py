"""Snakemake script: ch. 6.3 pure-shear runs -> per-run table and the viscosity table."""

import json
import sys
from pathlib import Path

import pandas as pd

from analysis.pure_shear import run_row, viscosity_table

sm = snakemake  # noqa: F821 - injected by Snakemake
sys.stderr = open(sm.log[0], "w")
runs = pd.DataFrame([run_row(json.loads(Path(me).read_text()), pd.read_csv(ts))
                     for me, ts in zip(sm.input.metas, sm.input.series, strict=True)])
runs.to_csv(sm.output.runs, index=False)
viscosity_table(runs).to_csv(sm.output.table, index=False)
