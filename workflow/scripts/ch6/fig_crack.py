"""Snakemake script: the hydrofracturing crack against the fluid viscosity, from the per-run
tables of workflow/scripts/ch6/hydrofrac_run.py. ``params.mode``: ``tip`` (Fig 6-15: tip depth
below the notch bottom against time, one line per run, colour = viscosity), ``arrival``
(Fig 6-16: time the tip reaches the model bottom against viscosity; runs whose crack never
arrived drawn as open triangles at the run's end time) or ``aspect`` (Fig 6-17: crack length
/ opening at the Fig 6-17 step against viscosity, with length and opening)."""

import json
import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pandas as pd  # noqa: E402

sm = snakemake  # noqa: F821 - injected by Snakemake
sys.stderr = open(sm.log[0], "w")
runs = pd.DataFrame([json.loads(Path(p).read_text()) for p in sm.input.summaries])
runs = runs.sort_values(["viscosity", "seed"], kind="stable").reset_index(drop=True)
mode = sm.params.mode
preset = runs["preset"].iloc[0]
norm = matplotlib.colors.LogNorm(runs["viscosity"].min(), max(runs["viscosity"].max(),
                                                               runs["viscosity"].min() * 10))
cmap = plt.get_cmap("viridis")
fig, ax = plt.subplots(figsize=(5.0, 3.6))
if mode == "tip":
    tips = {Path(p).parent.name: pd.read_csv(p) for p in sm.input.tips}
    for _, r in runs.iterrows():
        t = tips[r["variant"]]
        ax.plot(t["time"], 1e3 * t["depth"], color=cmap(norm(r["viscosity"])), lw=1,
                ls="-" if r["seed"] == 1 else ":")
    ax.axhline(1e3 * runs["tip0"].iloc[0], color="k", lw=0.5)
    ax.set(xlabel="time [s]", ylabel="tip depth below the notch bottom [mm]")
    fig.colorbar(plt.cm.ScalarMappable(norm=norm, cmap=cmap), ax=ax, label="mu [Pa s]")
    ax.text(0.02, 0.95, "line: model bottom; dotted: seeds 2, 3", transform=ax.transAxes,
            fontsize=6, va="top")
elif mode == "arrival":
    got = runs[np.isfinite(runs["arrival_time"])]
    never = runs[~np.isfinite(runs["arrival_time"])]
    ax.plot(got["viscosity"], got["arrival_time"], "o", color="C0", label="arrived")
    ax.plot(never["viscosity"], never["steps"] * never["dt"], "^", mfc="none", color="C3",
            label="not arrived by the run's end")
    ax.set(xscale="log", xlabel="viscosity [Pa s]", ylabel="time to the model bottom [s]")
    ax.legend(fontsize=7)
else:
    ax.plot(runs["viscosity"], runs["crack_aspect_ratio"], "o", color="C0",
            label="aspect ratio")
    ax.set(xscale="log", xlabel="viscosity [Pa s]", ylabel="crack length / opening")
    ax2 = ax.twinx()
    ax2.plot(runs["viscosity"], 1e3 * runs["crack_length"], "s", mfc="none", color="C1",
             label="length [mm]")
    ax2.plot(runs["viscosity"], 1e3 * runs["crack_opening"], "d", mfc="none", color="C2",
             label="opening [mm]")
    ax2.set_ylabel("[mm]")
    h1, l1 = ax.get_legend_handles_labels()
    h2, l2 = ax2.get_legend_handles_labels()
    ax.legend(h1 + h2, l1 + l2, fontsize=7)
    ax.text(0.02, 0.02, f"at step {int(runs['shape_step'].iloc[0])} "
            f"(t = {runs['shape_time'].iloc[0]:.3g} s)", transform=ax.transAxes, fontsize=6)
ax.set_title(f"{sm.params.title}\n{preset}: {len(runs)} runs, seeds "
             f"{' '.join(map(str, sorted(runs['seed'].unique())))}", fontsize=8)
fig.tight_layout()
fig.savefig(sm.output[0], dpi=150)
