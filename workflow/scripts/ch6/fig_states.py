"""Snakemake script: states of ch. 6.4 / 6.5 runs drawn to scale (discs, fluid green, SPH
borders grey). ``params.family``: ``boudinage`` (layer discs coloured by their horizontal
displacement since the start, Fig 6-10) or ``hydrofrac`` (discs that lost a bond red);
``params.mode``: ``setup`` (the first state of one run: 6-09, 6-12), ``evolution`` (4 states
of one run: 6-10, 6-13) or ``series`` (one state per run, by viscosity: 6-11 the final
state = the comparison strain, 6-14 the state nearest to pump.aspect_fraction of the run)."""

import sys
from pathlib import Path

import numpy as np
import pandas as pd

from analysis.sph_boudinage import displacement_x
from workflow.scripts.ch6.scene_plot import (
    ROCK,
    at_fraction,
    draw,
    nearest_step,
    plt,
    spec_of,
    states,
)

sm = snakemake  # noqa: F821 - injected by Snakemake
sys.stderr = open(sm.log[0], "w")
family, mode = sm.params.family, sm.params.mode
metas = list(sm.input.metas)
specs = [spec_of(m) for m in metas]
order = np.argsort([s["fluid"]["viscosity"] for s in specs], kind="stable")
metas, specs = [metas[i] for i in order], [specs[i] for i in order]
cmap = plt.get_cmap("coolwarm")
# broken bonds (events.csv) of each run, by run directory
events = {str(Path(p).parent): pd.read_csv(p) for p in sm.input.events}


def colours(snap, first, scale):
    if family == "boudinage":
        return cmap(0.5 + 0.5 * displacement_x(snap, first) / scale)
    broken = events[snap["run"]]
    gone = set(broken.loc[broken["step"] <= snap["step"], ["id1", "id2"]].to_numpy().ravel())
    lost = np.isin(snap["ids"], list(gone))
    col = np.tile(ROCK, (len(lost), 1))
    col[lost] = (0.85, 0.2, 0.15, 1.0)
    return col


panels = []  # (spec, snap, fluid, first, title)
if mode in ("setup", "evolution"):
    pairs = states(metas[0])
    fr = [0.0] if mode == "setup" else [0.0, 1 / 3, 2 / 3, 1.0]
    for w in fr:
        s, f = at_fraction(pairs, w)
        panels.append((specs[0], s, f, pairs[0][0], f"step {s['step']}, t = {f['time']:.3g} s"))
else:
    for m, sp in zip(metas, specs, strict=True):
        pairs = states(m)
        if family == "hydrofrac":
            s, f = nearest_step(pairs, sp["pump"]["aspect_fraction"] * pairs[-1][0]["step"])
        else:
            s, f = pairs[-1]
        panels.append((sp, s, f, pairs[0][0],
                       f"mu = {sp['fluid']['viscosity']:g} Pa s (seed {sp['seed']}), "
                       f"step {s['step']}"))
# one displacement scale for the whole figure: the largest |u_x| shown
scale = max(float(np.abs(displacement_x(p[1], p[3])).max()) for p in panels) or 1.0
wide = family == "boudinage"
n = len(panels)
ncol = 1 if wide else min(n, 4)
nrow = int(np.ceil(n / ncol))
fig, axes = plt.subplots(nrow, ncol, figsize=(7.0 if wide else 2.2 * ncol + 0.6,
                                              1.6 * nrow + 0.8 if wide else 3.0 * nrow + 0.6),
                         squeeze=False, layout="constrained")
for ax, (sp, s, f, first, title) in zip(axes.flat, panels, strict=False):
    draw(ax, s, f, sp["fluid"]["dx"], colours(s, first, scale), title)
for ax in list(axes.flat)[n:]:
    ax.set_visible(False)
if family == "boudinage":
    sm_ = plt.cm.ScalarMappable(cmap=cmap, norm=plt.Normalize(-scale * 1e3, scale * 1e3))
    fig.colorbar(sm_, ax=axes, shrink=0.6, location="bottom",
                 label="horizontal displacement of the layer [mm]")
sp = specs[0]
fig.suptitle(f"{sm.params.title}\n{sp['preset']}: axes in mm", fontsize=8)
fig.savefig(sm.output[0], dpi=150)
