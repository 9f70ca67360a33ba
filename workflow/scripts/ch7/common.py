"""Shared plotting helpers of the chapter-7 figure scripts (thin: no analysis here)."""

import json
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402,F401 - re-exported for the figure scripts
import numpy as np  # noqa: E402
from matplotlib.collections import EllipseCollection  # noqa: E402

from analysis.blocks import find_blocks  # noqa: E402
from analysis.run_io import load_snapshot, snapshot_paths  # noqa: E402


def run_dir(path) -> Path:
    return Path(path).parent


def spec_of(path) -> dict:
    return json.loads((run_dir(path) / "spec.json").read_text())


def snapshot(path, which: float = 1.0) -> dict:
    """Snapshot at fraction ``which`` (0 first .. 1 last) of the run's snapshots."""
    ps = snapshot_paths(run_dir(path))
    return load_snapshot(ps[int(round(which * (len(ps) - 1)))])


def draw_state(ax, snap, spec, title=None):
    """Discs: quasi-viscous matrix grey, elastic matrix light blue, layer coloured by block
    (loose layer discs black)."""
    pos, rad, tag = snap["pos"][:, :2], snap["radius"], snap["tag"]
    lab, _ = find_blocks(snap["ids"], pos, rad, tag, snap["bonds"], 1,
                         layer_angle_deg=-spec["geometry"]["dip"], min_size=5)
    cmap = plt.get_cmap("tab20")
    col = np.where(tag[:, None] == 1, (0.0, 0.0, 0.0, 1.0), (0.82, 0.82, 0.82, 1.0))
    col[tag == 2] = (0.65, 0.8, 0.95, 1.0)  # elastic (bonded) matrix
    col[lab >= 0] = cmap(lab[lab >= 0] % 20)
    ec = EllipseCollection(2 * rad, 2 * rad, 0, units="xy", offsets=pos,
                           offset_transform=ax.transData, facecolors=col, linewidths=0)
    ax.add_collection(ec)
    ax.set_xlim(pos[:, 0].min() - 1, pos[:, 0].max() + 1)
    ax.set_ylim(pos[:, 1].min() - 1, pos[:, 1].max() + 1)
    ax.set_aspect("equal")
    ax.set_xticks([])
    ax.set_yticks([])
    if title:
        ax.set_title(title, fontsize=8)
    return int(lab.max() + 1)


def caption(spec, dip_per_panel: bool = False) -> str:
    """The run parameters a figure's caption states (the dip left to the panels' titles when
    they differ)."""
    m, ld, g = spec["material"], spec["loading"], spec["geometry"]
    dip = "dip per panel" if dip_per_panel else f"dip {g['dip']:g}"
    return (f"{spec['preset']}: {spec['packing']['width']:g} x {spec['packing']['height']:g}, "
            f"{m.get('matrix', 'ductile')} matrix"
            + (f" (c_m {m['matrix_cohesion']:g})" if "matrix_cohesion" in m else "")
            + f", layer {g['thickness']:g} thick, {dip}, ends {g['ends']}, "
            f"density {m['density']:g} (mass scaling), rate {ld['strain_rate']:g}, "
            f"final extension {ld['final_strain']:g}")
