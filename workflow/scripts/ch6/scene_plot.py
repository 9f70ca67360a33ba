"""Drawing one state of a ch. 6.4/6.5 run (thin: no analysis here): discs to scale, fluid
particles as discs of radius dx/2, the SPH borders grey."""

import json
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402,F401 - re-exported for the figure scripts
import numpy as np  # noqa: E402
from matplotlib.collections import EllipseCollection  # noqa: E402

from analysis.run_io import fluid_snapshot_paths, load_fluid, load_snapshot, snapshot_paths  # noqa: E402

FLUID = (0.55, 0.78, 0.35, 0.9)  # green: the colour maps of the discs are red-blue
BORDER = (0.55, 0.55, 0.55, 1.0)
ROCK = (0.8, 0.75, 0.68, 1.0)


def run_dir(meta_path) -> Path:
    return Path(meta_path).parent


def spec_of(meta_path) -> dict:
    return json.loads((run_dir(meta_path) / "spec.json").read_text())


def states(meta_path) -> list[tuple[dict, dict]]:
    """(DEM snapshot, fluid snapshot with its borders) pairs of a run, by step; each DEM
    snapshot knows its run directory (``run``)."""
    d = run_dir(meta_path)
    fl = {load_fluid(p, None)["step"]: p for p in fluid_snapshot_paths(d)}
    out = []
    for p in snapshot_paths(d):
        s = load_snapshot(p)
        s["run"] = str(d)
        if s["step"] in fl:
            out.append((s, load_fluid(fl[s["step"]], None)))
    return out


def at_fraction(pairs, which: float):
    return pairs[int(round(which * (len(pairs) - 1)))]


def nearest_step(pairs, step: float):
    return min(pairs, key=lambda sf: abs(sf[0]["step"] - step))


def discs(ax, xy, r, colors):
    r = np.broadcast_to(np.asarray(r, float), (len(xy),))
    ax.add_collection(EllipseCollection(2 * r, 2 * r, 0, units="xy", offsets=xy,
                                        offset_transform=ax.transData, facecolors=colors,
                                        linewidths=0))


def draw(ax, snap, fluid, dx, rock_colors=None, title=None, mm=True):
    """One state; ``rock_colors``: per-disc colours (default one rock colour). Axes in mm."""
    k = 1e3 if mm else 1.0
    pos, rad = snap["pos"][:, :2] * k, snap["radius"] * k
    discs(ax, pos, rad, ROCK if rock_colors is None else rock_colors)
    f = fluid["kind"] == 0
    discs(ax, fluid["x"][f] * k, 0.5 * dx * k, FLUID)
    if (~f).any():
        discs(ax, fluid["x"][~f] * k, 0.5 * dx * k, BORDER)
    allxy = np.vstack([pos, fluid["x"] * k])
    pad = dx * k
    ax.set_xlim(allxy[:, 0].min() - pad, allxy[:, 0].max() + pad)
    ax.set_ylim(allxy[:, 1].min() - pad, allxy[:, 1].max() + pad)
    ax.set_aspect("equal")
    ax.tick_params(labelsize=6)
    if title:
        ax.set_title(title, fontsize=7)
