"""Snakemake script: Fig 6-7, differential stress vs steady strain rate, a line per viscosity."""

import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pandas as pd  # noqa: E402

sm = snakemake  # noqa: F821 - injected by Snakemake
sys.stderr = open(sm.log[0], "w")
runs = pd.read_csv(sm.input.runs)
tab = pd.read_csv(sm.input.table).set_index("viscosity_applied")
fig, ax = plt.subplots(figsize=(5.5, 4))
for mu, g in runs.groupby("viscosity_applied"):
    pts = ax.plot(g["rate"], g["sigma_diff"], "o", label=None)[0]
    r = np.linspace(0.0, g["rate"].max() * 1.05, 20)
    t = tab.loc[mu]
    if np.isfinite(t["viscosity_measured"]):
        ax.plot(r, t["intercept_pa"] + 2.0 * t["viscosity_measured"] * r, "-",
                color=pts.get_color(),
                label=rf"$\mu$={mu:g}: fit {t['viscosity_measured']:.0f} Pa s, "
                      rf"$R^2$={t['r2']:.3f}")
ax.set_xlabel(r"steady strain rate $d(\varepsilon_{xx}-\varepsilon_{yy})/dt$ [1/s]")
ax.set_ylabel(r"$\sigma_{diff}$ [Pa]")
ax.legend(fontsize=7)
fig.tight_layout()
fig.savefig(sm.output[0], dpi=150)
