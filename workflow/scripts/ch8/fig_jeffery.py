"""Snakemake script: Fig 8-13 (block rotation vs time per aspect ratio) and Fig 8-14 (rotation
vs shear strain with Jeffery's solution, analysis.jeffery)."""

import sys
import textwrap

import numpy as np
import pandas as pd

from analysis.jeffery import jeffery_angle_deg
from workflow.scripts.ch8.common import caption, plt, spec_of

sm = snakemake  # noqa: F821 - injected by Snakemake
sys.stderr = open(sm.log[0], "w")
fig, ax = plt.subplots(figsize=(6, 4))
for p, rp in zip(sm.input.metas, sm.input.rotation, strict=True):
    spec = spec_of(p)
    R = spec["geometry"]["aspect_ratio"]
    rot = pd.read_csv(rp)
    if sm.params.mode == "time":
        ts = pd.read_csv(str(p).replace("meta.json", "timeseries.csv"))
        t = np.interp(rot["step"], ts["step"], ts["time"])
        ax.plot(t, rot["rotation_deg"], "-o", ms=2, label=f"R = {R:g}")
        ax.set_xlabel("model time")
    else:
        line, = ax.plot(rot["gamma"], rot["rotation_deg"], "o", ms=3, label=f"R = {R:g}")
        g = np.linspace(0, rot["gamma"].max(), 50)
        ax.plot(g, jeffery_angle_deg(g, R), "-", color=line.get_color(), lw=0.8)
        ax.set_xlabel("shear strain gamma")
ax.set_ylabel("block rotation [deg] (clockwise +)")
ax.legend(fontsize=7)
fig.suptitle(f"{sm.params.title}\n" + textwrap.fill(
    caption(spec_of(sm.input.metas[0])) + "; lines: Jeffery (1922) from phi0 = 0", 100),
    fontsize=8)
fig.tight_layout()
fig.savefig(sm.output[0], dpi=150)
