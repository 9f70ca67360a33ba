"""Snakemake script: Figs 8-7 / 8-10: passive marker lines (vertical and horizontal, discs on
the lines of the first snapshot in red) in the first and last snapshot."""

import sys
import textwrap

import numpy as np
from matplotlib.collections import EllipseCollection

from analysis.markers import marker_sets
from workflow.scripts.ch8.common import caption, plt, snapshot, spec_of

sm = snakemake  # noqa: F821 - injected by Snakemake
sys.stderr = open(sm.log[0], "w")
metas = list(sm.input.metas)
fig, axes = plt.subplots(len(metas), 2, figsize=(10, 2.2 * len(metas) + 0.6), squeeze=False)
for row, p in zip(axes, metas, strict=True):
    spec = spec_of(p)
    s0, s1 = snapshot(p, 0.0), snapshot(p, 1.0)
    h = spec["packing"]["height"]
    for ax, direction in zip(row, ("horizontal", "vertical"), strict=True):
        sets = marker_sets(s0["pos"], s0["radius"], h / 5.0, direction,
                           h / 10.0 if direction == "horizontal" else 0.0)
        on = np.zeros(len(s0["radius"]), bool)
        for _, idx in sets:
            on[idx] = True
        col = np.where(on[:, None], (0.85, 0.1, 0.1, 1.0), (0.85, 0.85, 0.85, 1.0))
        pos = s1["pos"][:, :2]
        ax.add_collection(EllipseCollection(2 * s1["radius"], 2 * s1["radius"], 0, units="xy",
                                            offsets=pos, offset_transform=ax.transData,
                                            facecolors=col, linewidths=0))
        ax.set_xlim(pos[:, 0].min() - 1, pos[:, 0].max() + 1)
        ax.set_ylim(pos[:, 1].min() - 1, pos[:, 1].max() + 1)
        ax.set_aspect("equal")
        ax.set_xticks([])
        ax.set_yticks([])
        ax.set_title(f"{spec['variant']}: {direction} markers, step {s1['step']}", fontsize=8)
fig.suptitle(f"{sm.params.title}\n" + textwrap.fill(caption(spec_of(metas[0])), 110),
             fontsize=8)
fig.tight_layout()
fig.savefig(sm.output[0], dpi=150)
