"""Snakemake script: Fig 6-6, strain eps_xx - eps_yy vs time at one viscosity."""

import json
import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import pandas as pd  # noqa: E402

from analysis.pure_shear import wall_strains  # noqa: E402

sm = snakemake  # noqa: F821 - injected by Snakemake
sys.stderr = open(sm.log[0], "w")
fig, ax = plt.subplots(figsize=(5.5, 4))
for ts_path, spec_path in zip(sm.input.series, sm.input.specs, strict=True):
    spec = json.loads(Path(spec_path).read_text())
    if spec["fluid"]["viscosity"] != sm.params.viscosity:
        continue
    s = wall_strains(pd.read_csv(ts_path), spec["block"]["width"] / spec["block"]["nx"])
    ax.plot(s["time"], s["eps"], label=f"{spec['loading']['differential_stress']:g} Pa")
ax.set_xlabel("time [s] (density-scaled)")
ax.set_ylabel(r"strain $\varepsilon_{xx}-\varepsilon_{yy}$")
ax.set_title(rf"pure shear, $\mu$ = {sm.params.viscosity:g} Pa s")
ax.legend(title=r"$\sigma_{diff}$")
fig.tight_layout()
fig.savefig(sm.output[0], dpi=150)
