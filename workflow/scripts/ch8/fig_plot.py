"""Snakemake script: chapter-8 line plots (Figs 8-17, 8-18, 8-24 .. 8-26): ``params.y`` vs
``params.x`` from the per-run summaries (one point per run, mean +/- std per x and cohesion),
the per-run strain series (one line per run) or the time series (bonds)."""

import json
import sys
import textwrap
from pathlib import Path

import pandas as pd

from workflow.scripts.ch8.common import caption, plt, spec_of

sm = snakemake  # noqa: F821 - injected by Snakemake
sys.stderr = open(sm.log[0], "w")
x, y, src = sm.params.x, sm.params.y, sm.params.source
fig, ax = plt.subplots(figsize=(6, 4))
if src == "summary.json":
    d = pd.DataFrame([json.loads(Path(p).read_text()) for p in sm.input.summaries])
    for c, g in d.groupby("cohesion"):
        s = g.groupby(x)[y].agg(["mean", "std", "count"]).reset_index()
        ax.errorbar(s[x], s["mean"], yerr=s["std"].fillna(0), fmt="o-", capsize=3,
                    label=f"c = {c:g} (n = {int(s['count'].max())})")
else:
    for p, tp in zip(sm.input.metas, sm.input.tables, strict=True):
        spec = spec_of(p)
        d = (pd.read_csv(Path(p).parent / "timeseries.csv") if src == "timeseries"
             else pd.read_csv(tp))
        lab = (f"{spec['variant']}" if src == "timeseries" else
               f"dip {spec['geometry']['dip']:g}, c {spec['material']['cohesion']:g}")
        if src == "timeseries":
            lab = f"v = {spec['loading']['shear_velocity']:g}"
        ax.plot(d[x], d[y], "-", lw=1, label=lab)
    if y == "lambda_b":
        lim = [1.0, ax.get_xlim()[1]]
        ax.plot(lim, lim, color="0.6", lw=1, label="lambda_b = lambda_m")
ax.set_xlabel(x)
ax.set_ylabel(y)
ax.legend(fontsize=6)
fig.suptitle(f"{sm.params.title}\n" + textwrap.fill(caption(spec_of(sm.input.metas[0])), 100),
             fontsize=8)
fig.tight_layout()
fig.savefig(sm.output[0], dpi=150)
