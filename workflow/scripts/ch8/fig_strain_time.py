"""Snakemake script: Figs 8-6 / 8-9: the walls' shear strain (and extension) and the interior
markers' shear strain vs time, with the straight line fitted after the ramp."""

import sys
import textwrap

import numpy as np
import pandas as pd

from analysis.shear_boudinage import bulk_deformation
from workflow.scripts.ch8.common import caption, plt, run_dir, spec_of

sm = snakemake  # noqa: F821 - injected by Snakemake
sys.stderr = open(sm.log[0], "w")
metas = list(sm.input.metas)
fig, axes = plt.subplots(1, len(metas), figsize=(4.5 * len(metas), 3.4), squeeze=False)
for ax, p, mk in zip(axes[0], metas, sm.input.markers, strict=True):
    spec = spec_of(p)
    b = bulk_deformation(pd.read_csv(run_dir(p) / "timeseries.csv"))
    m = pd.read_csv(mk)
    ax.plot(b["time"], b["gamma"], "k-", lw=1, label="shear strain (walls)")
    ax.plot(m["time"], m["internal_gamma"], "ro", ms=3, label="shear strain (markers)")
    if b["extension"].abs().max() > 0:
        ax.plot(b["time"], b["extension"], "b-", lw=1, label="extension (side walls)")
    after = m[m["time"] > m["time"].max() * 0.1]
    if len(after) > 2:
        a, c = np.polyfit(after["time"], after["internal_gamma"], 1)
        ax.plot(m["time"], a * m["time"] + c, "r--", lw=0.8, label=f"fit {a:.3g}/time")
    ax.set_xlabel("model time")
    ax.set_ylabel("strain")
    ax.set_title(spec["variant"], fontsize=8)
    ax.legend(fontsize=6)
fig.suptitle(f"{sm.params.title}\n" + textwrap.fill(caption(spec_of(metas[0])), 110),
             fontsize=8)
fig.tight_layout()
fig.savefig(sm.output[0], dpi=150)
