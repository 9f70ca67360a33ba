"""Snakemake script: Figs 7-20 / 7-21, rotation of the final blocks vs model extension
(clockwise positive, thesis convention) for the dips of one cohesion, first seed."""

import sys

import pandas as pd

from workflow.scripts.ch7.common import caption, plt, spec_of

sm = snakemake  # noqa: F821 - injected by Snakemake
sys.stderr = open(sm.log[0], "w")
fig, axes = plt.subplots(1, len(sm.input.rotation), figsize=(4 * len(sm.input.rotation), 3.4),
                         squeeze=False)
for ax, rp, mp in zip(axes[0], sm.input.rotation, sm.input.metas, strict=True):
    spec = spec_of(mp)
    rot = pd.read_csv(rp)
    ts = pd.read_csv(str(mp).replace("meta.json", "timeseries.csv"))
    w = ts["right_pos"] - ts["left_pos"]
    ext = pd.Series(((w - w.iloc[0]) / w.iloc[0]).to_numpy(), index=ts["step"].to_numpy())
    for _b, g in rot.groupby("block"):
        x = ext.reindex(g["step"].to_numpy(), method="nearest").to_numpy()
        ax.plot(x, g["rotation_deg"], lw=0.8 + 1.5 * (g["n"].iloc[0] / rot["n"].max()))
    ax.axhline(0, color="k", lw=0.5)
    ax.set_xlabel("model extension")
    ax.set_ylabel("block rotation [deg] (clockwise +)")
    ax.set_title(f"{spec['variant']}: dip {spec['geometry']['dip']:g}, "
                 f"c = {spec['material']['cohesion']:g}", fontsize=8)
fig.suptitle(f"{sm.params.title}\n{caption(spec_of(sm.input.metas[0]))}", fontsize=8)
fig.tight_layout()
fig.savefig(sm.output[0], dpi=150)
