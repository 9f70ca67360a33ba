"""Snakemake script: chapter-8 structure figures: final states of several runs (``mode =
final``) or the evolution of one run (``evolution``: snapshots at 1/4, 1/2, 3/4, the end)."""

import sys
import textwrap

from workflow.scripts.ch8.common import caption, draw_state, plt, snapshot, spec_of

sm = snakemake  # noqa: F821 - injected by Snakemake
sys.stderr = open(sm.log[0], "w")
metas = list(sm.input.metas)
panels = ([(metas[0], w) for w in (0.25, 0.5, 0.75, 1.0)] if sm.params.mode == "evolution"
          else [(p, 1.0) for p in metas])
fig, axes = plt.subplots(len(panels), 1, figsize=(7, 1.9 * len(panels) + 0.6), squeeze=False)
for ax, (p, w) in zip(axes[:, 0], panels, strict=True):
    spec = spec_of(p)
    snap = snapshot(p, w)
    g = spec["geometry"]
    label = (f"{spec['scene']}/{spec['variant']}: c = {spec['material']['cohesion']:g}"
             + (f", dip {g['dip']:g} {g.get('dip_direction', 'left')}" if "dip" in g else "")
             + f", step {snap['step']}")
    draw_state(ax, snap, spec, label)
fig.suptitle(f"{sm.params.title}\n" + textwrap.fill(caption(spec_of(metas[0])), 110),
             fontsize=8)
fig.tight_layout()
fig.savefig(sm.output[0], dpi=150)
