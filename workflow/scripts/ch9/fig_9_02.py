"""Snakemake script: Fig 9-2, pure vs simple shear: the final state of a pure-shear (ch. 7) and a
simple-shear (ch. 8) run at the cohesion giving pinch-and-swell in each (the lowest cohesion of
the series where none does; the title says which), seed 1."""

import json
import sys
from pathlib import Path

from workflow.scripts.ch7.common import draw_state as draw_pure
from workflow.scripts.ch7.common import plt, snapshot
from workflow.scripts.ch8.common import draw_state as draw_simple

sm = snakemake  # noqa: F821 - injected by Snakemake
sys.stderr = open(sm.log[0], "w")
choice = json.loads(Path(sm.input.choice).read_text())
metas = {str(Path(m).parent.relative_to(Path(m).parents[2])): m for m in sm.input.metas}
fig, axes = plt.subplots(2, 1, figsize=(9, 6.5))
for ax, key, draw, label in ((axes[0], "pure", draw_pure, "pure shear (ch. 7)"),
                             (axes[1], "simple", draw_simple, "simple shear (ch. 8)")):
    c = choice[key]
    if c is None:
        ax.set_axis_off()
        ax.set_title(f"{label}: no runs at this preset", fontsize=8)
        continue
    meta = metas[f"{c['scene']}/{c['variant']}"]
    spec = json.loads((Path(meta).parent / "spec.json").read_text())
    note = ("pinch-and-swell" if c["pinch_and_swell"]
            else "no pinch-and-swell at any cohesion: lowest cohesion shown")
    draw(ax, snapshot(meta), spec,
         title=f"{label}: {c['scene']}/{c['variant']}, c = {c['cohesion']:g} ({note}); "
               f"structure {c['structure']}")
fig.suptitle(f"Fig 9-2: pure vs simple shear ({sm.config['preset']})", fontsize=9)
fig.tight_layout()
fig.savefig(sm.output[0], dpi=130)
