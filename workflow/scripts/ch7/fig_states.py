"""Snakemake script: chapter-7 structure figures (Figs 7-5 .. 7-8, 7-10, 7-18, 7-22): final
states of several runs side by side (``params.mode = final``) or the evolution of one run
(``evolution``: snapshots at 1/4, 1/2, 3/4 and the end)."""

import sys
import textwrap

from workflow.scripts.ch7.common import caption, draw_state, plt, snapshot, spec_of

sm = snakemake  # noqa: F821 - injected by Snakemake
sys.stderr = open(sm.log[0], "w")
metas = list(sm.input.metas)
if sm.params.mode == "evolution":
    panels = [(metas[0], w) for w in (0.25, 0.5, 0.75, 1.0)]
else:
    panels = [(p, 1.0) for p in metas]
fig, axes = plt.subplots(len(panels), 1, figsize=(7, 1.9 * len(panels) + 0.6), squeeze=False)
for ax, (p, w) in zip(axes[:, 0], panels, strict=True):
    spec = spec_of(p)
    snap = snapshot(p, w)
    m, ld = spec["material"], spec["loading"]
    label = (f"{spec['variant']}: c = {m['cohesion']:g}, f = {ld['confining_stress']:g}, "
             f"dip {spec['geometry']['dip']:g}, ends {spec['geometry']['ends']}, step "
             f"{snap['step']}")
    draw_state(ax, snap, spec, label)
dips = {spec_of(p)["geometry"]["dip"] for p in metas}
fig.suptitle(f"{sm.params.title}\n"
             + textwrap.fill(caption(spec_of(metas[0]), dip_per_panel=len(dips) > 1), 110),
             fontsize=8)
fig.tight_layout()
fig.savefig(sm.output[0], dpi=150)
