"""Snakemake script: Fig 7-16, orientation of the fracture traces to the layer in the ductile
matrix (histogram over every chapter-7 run, event-weighted) and the traces of one run."""

import sys

import numpy as np
import pandas as pd
from ch7_common import caption, draw_state, plt, snapshot, spec_of

sm = snakemake  # noqa: F821 - injected by Snakemake
sys.stderr = open(sm.log[0], "w")
tr = pd.concat([pd.read_csv(p) for p in sm.input.traces if len(pd.read_csv(p))] or
               [pd.DataFrame(columns=["angle_to_layer_deg", "n_events"])])
fig, (a1, a2) = plt.subplots(1, 2, figsize=(10, 3.4), gridspec_kw={"width_ratios": [1, 2]})
if len(tr):
    a1.hist(tr["angle_to_layer_deg"].astype(float), bins=np.arange(0, 91, 7.5),
            weights=tr["n_events"].astype(float))
    mean = np.average(tr["angle_to_layer_deg"].astype(float), weights=tr["n_events"])
    a1.axvline(mean, color="r", label=f"mean {mean:.1f}")
    a1.legend(fontsize=7)
a1.set_xlabel("angle trace - layer [deg] (90 = normal)")
a1.set_ylabel("broken bonds")
a1.set_title(f"{len(tr)} traces, {len(sm.input.traces)} runs", fontsize=8)
ex = sm.input.example
spec = spec_of(ex)
draw_state(a2, snapshot(ex, 1.0), spec, f"{spec['scene']}/{spec['variant']}")
ev = pd.read_csv(str(ex).replace("meta.json", "events.csv"))
if len(ev):
    a2.plot(ev["x"], ev["y"], "r.", ms=1.5)
fig.suptitle(f"{sm.params.title}\n{caption(spec)}", fontsize=8)
fig.tight_layout()
fig.savefig(sm.output[0], dpi=150)
