"""Snakemake script: Figs 7-16 / 7-17, orientation of the fracture traces (``params.column``:
angle to the layer or to sigma_1; histogram over the given runs, event-weighted: PCA of all
traces, PCA of the traces crossing >= half the layer thickness, crack from the bond normals)
and the broken bonds of one run."""

import json
import sys
from pathlib import Path

import numpy as np
import pandas as pd

from analysis.fractures import crossing_traces
from workflow.scripts.ch7.common import caption, draw_state, plt, snapshot, spec_of

sm = snakemake  # noqa: F821 - injected by Snakemake
sys.stderr = open(sm.log[0], "w")
col = sm.params.column
alls, cross = [], []
for p, sp in zip(sm.input.traces, sm.input.summaries, strict=True):
    t = pd.read_csv(p)
    if len(t):
        thick = json.loads(Path(sp).read_text())["thickness"]
        alls.append(t)
        cross.append(crossing_traces(t, thick))
fig, (a1, a2) = plt.subplots(1, 2, figsize=(10, 3.4), gridspec_kw={"width_ratios": [1, 2]})
ncol = col.replace("_deg", "_normals_deg")  # crack from the bond normals (claims' metric)
for tabs, c, label, style in ((alls, col, "PCA, all traces", "step"),
                              (cross, col, "PCA, crossing >= 1/2 thickness", "step"),
                              (alls, ncol, "bond normals, all traces", "stepfilled")):
    tr = pd.concat(tabs) if tabs else pd.DataFrame(columns=[c, "n_events"])
    if len(tr):
        w = tr["n_events"].astype(float)
        mean = np.average(tr[c].astype(float), weights=w)
        a1.hist(tr[c].astype(float), bins=np.arange(0, 91, 7.5), weights=w, histtype=style,
                alpha=0.5, label=f"{label}: {len(tr)}, mean {mean:.1f}")
a1.legend(fontsize=6)
a1.set_xlabel(sm.params.xlabel, fontsize=8)
a1.set_ylabel("broken bonds")
a1.set_title(f"{len(sm.input.traces)} runs", fontsize=8)
ex = sm.input.example
spec = spec_of(ex)
draw_state(a2, snapshot(ex, 1.0), spec, f"{spec['scene']}/{spec['variant']}")
ev = pd.read_csv(str(ex).replace("meta.json", "events.csv"))
if len(ev):
    a2.plot(ev["x"], ev["y"], "r.", ms=1.5)
fig.suptitle(f"{sm.params.title}\n{caption(spec)}", fontsize=8)
fig.tight_layout()
fig.savefig(sm.output[0], dpi=150)
