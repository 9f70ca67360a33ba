"""Snakemake script: Fig 9-1, SPH-DEM vs DEM-only boudinage at matched competency contrast:
the final layer of the ch. 6.4 run at the lowest and the highest contrast (left), each next to
the ch. 7 pure-shear run nearest in log contrast (right; pairs from ch9_claims,
analysis.comparison). Layer discs coloured by bonded block, loose layer discs black."""

import json
import sys
from pathlib import Path

import numpy as np

from analysis.blocks import find_blocks
from workflow.scripts.ch6 import scene_plot
from workflow.scripts.ch7.common import draw_state, plt, snapshot

sm = snakemake  # noqa: F821 - injected by Snakemake
sys.stderr = open(sm.log[0], "w")
info = json.loads(Path(sm.input.pairs).read_text())
metas = {str(Path(m).parent.relative_to(Path(m).parents[2])): m for m in sm.input.metas}
cmap = plt.get_cmap("tab20")


def draw_sph(ax, meta, title):
    snap, fluid = scene_plot.states(meta)[-1]
    spec = scene_plot.spec_of(meta)
    pos, rad, tag = snap["pos"][:, :2], snap["radius"], snap["tag"]
    lab, _ = find_blocks(snap["ids"], pos, rad, tag, snap["bonds"], 1, 0.0, min_size=5)
    col = np.where(tag[:, None] == 1, (0.0, 0.0, 0.0, 1.0), (0.8, 0.8, 0.8, 1.0))
    col[lab >= 0] = cmap(lab[lab >= 0] % 20)
    dx = spec["fluid"]["dx"]
    scene_plot.draw(ax, snap, fluid, dx, rock_colors=col, title=title)
    layer = pos[tag == 1] * 1e3
    pad = 3 * dx * 1e3  # the layer and three fluid rows either side of it
    ax.set_ylim(layer[:, 1].min() - pad, layer[:, 1].max() + pad)
    ax.set_xlabel("mm", fontsize=6)


def sph_title(p):
    spec = scene_plot.spec_of(metas[p["sph_run"]])
    m, ld = spec["material"], spec["loading"]
    return (f"SPH-DEM {p['sph_run']}: {p['sph_parameter']}, bonds k = {m['stiffness']:g} N/m/m"
            f" x eps_b {m['break_strain']:g}, rate {ld['strain_rate']:g}/s\n"
            f"K = {p['sph_contrast']:.3g} ({p['end']} SPH-DEM contrast); {p['sph_structure']}")


def dem_title(p):
    spec = json.loads((Path(metas[p["dem_run"]]).parent / "spec.json").read_text())
    g, ld = spec["geometry"], spec["loading"]
    return (f"DEM-only {p['dem_run']}: {p['dem_parameter']}, dip {g['dip']:g}, "
            f"f = {ld['confining_stress']:g}, rate {ld['strain_rate']:g}\n"
            f"K = {p['dem_contrast']:.3g} (nearest; {p['ratio']:.2g} x the SPH-DEM K); "
            f"{p['dem_structure']}")


pairs = info["pairs"]
fig, axes = plt.subplots(max(1, len(pairs)), 2, figsize=(11, 3.2 * max(1, len(pairs))),
                         squeeze=False)
if not pairs:
    for ax in axes[0]:
        ax.set_axis_off()
    axes[0, 0].set_title("no SPH-DEM or no DEM-only runs at this preset", fontsize=8)
for row, p in zip(axes, pairs, strict=False):
    draw_sph(row[0], metas[p["sph_run"]], sph_title(p))
    meta = metas[p["dem_run"]]
    spec = json.loads((Path(meta).parent / "spec.json").read_text())
    draw_state(row[1], snapshot(meta), spec, title=dem_title(p))
    row[1].title.set_fontsize(7)
fig.suptitle(f"Fig 9-1: SPH-DEM vs DEM-only boudinage at matched competency contrast K "
             f"({sm.config['preset']}; {info['ranges']}; {info['overlap_text']})", fontsize=8)
fig.tight_layout()
fig.savefig(sm.output[0], dpi=130)
