"""Snakemake script: pure-shear runs of the quasi-viscous matrix -> per-run table, calibration
rows (macroscopic viscosity per seed, mean +/- std over seeds; the preset's own, largest, sample
width), the resolution x seed table (every width) and a figure."""

import json
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import pandas as pd  # noqa: E402

from analysis.viscous import calibration_rows, resolution_rows, run_summary  # noqa: E402

sm = snakemake  # noqa: F821 - injected by Snakemake
sys.stderr = open(sm.log[0], "w")
runs = []
for sp, me, ts in zip(sm.input.specs, sm.input.metas, sm.input.series, strict=True):
    spec = json.loads(open(sp).read())
    meta = json.loads(open(me).read())
    runs.append(run_summary(spec, meta, pd.read_csv(ts)))
runs = pd.DataFrame(runs)
runs.to_csv(sm.output.runs, index=False)
resolution_rows(runs).to_csv(sm.output.resolution, index=False)
# materials.csv and the figure: the preset's own (largest) size, all its seeds
runs = runs[runs["width"] == runs["width"].max()]
rows, fits = calibration_rows(runs)
rows.to_csv(sm.output.rows, index=False)

fig, ax = plt.subplots(figsize=(5.5, 4))
for (scene, seed), g in runs.groupby(["scene", "seed"]):
    f = fits[(scene, seed)]
    eb = ax.errorbar(g["strain_rate"], g["sigma_diff"], yerr=g["sigma_diff_sem"], fmt="o",
                     ms=4, label=f"{scene} seed {seed}: slope {f['slope']:.2f}")
    xs = pd.Series([0.0, g["strain_rate"].max() * 1.1])
    ax.plot(xs, f["slope"] * xs + f["intercept"], lw=0.8, color=eb.lines[0].get_color())
ax.set_xlabel("strain rate  d ln W / dt  (1 / model time)")
ax.set_ylabel("differential stress  (model units)")
ax.set_xlim(left=0)
ax.set_title(f"quasi-viscous matrix, pure shear ({runs['preset'].iloc[0]} preset)", fontsize=9)
ax.legend(fontsize=6)
fig.tight_layout()
fig.savefig(sm.output.figure, dpi=150)
