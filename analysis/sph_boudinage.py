"""Boudins of the three-layer SPH-DEM scene (thesis 6.4, Figs 6-10, 6-11; SI units).

Pure functions of one DEM snapshot (``ids, pos, radius, tag, bonds``: README "Run directory
contract"; layer discs tag 1) and the fluid positions of the same step. Built on the
chapter-7 block analysis (:mod:`analysis.blocks`, :mod:`analysis.structure`), with the layer
horizontal (angle 0):

- **blocks** (boudins): connected components of the still-bonded layer, at least
  ``min_size`` discs (:func:`analysis.blocks.find_blocks`); **lengths** along x, radii
  included;
- **gaps** between neighbouring blocks (:func:`analysis.blocks.separations`) and **necks**:
  the thinnest layer thickness inside each gap (:func:`analysis.blocks.neck_thickness`; 0 =
  a clean gap). A gap is *necked* when its neck is at least ``neck_ratio`` x the initial
  layer thickness (as :func:`analysis.structure.classify_structure`);
- **open gaps** are wider than one fluid particle (2 r_s); a gap holds fluid when a fluid
  particle lies in it: x between the two blocks and y within the layer's band there (the
  union of the two blocks' extents across the layer, their centroids +- half thickness):
  "the matrix flows into the cracks";
- **structure type**: :func:`analysis.structure.classify_structure` (intact,
  pinch-and-swell, drawn, torn, domino) from the block count, the necks and the thinnest
  station of the layer (:func:`analysis.blocks.thickness_profile`), except a layer whose
  blocks hold fewer than ``min_in_blocks`` of its discs: ``fragmented`` (the rest are loose
  discs and fragments below ``min_size``; a layer three or four discs thick torn into such
  pieces would otherwise read as one thinned block, i.e. pinch-and-swell).
"""

from __future__ import annotations

import numpy as np
import pandas as pd

from analysis.blocks import find_blocks, neck_thickness, separations, thickness_profile
from analysis.structure import classify_structure

LAYER_TAG = 1
FRAGMENTED = "fragmented"


def fluid_in_gaps(blocks: pd.DataFrame, fluid_xy: np.ndarray, min_gap: float) -> np.ndarray:
    """Fluid particles inside each gap between neighbouring blocks (-1 for gaps narrower
    than ``min_gap`` [m]: closed)."""
    gaps = separations(blocks)
    out = np.full(len(gaps), -1, dtype=int)
    f = np.asarray(fluid_xy, float).reshape(-1, 2)
    for k, g in enumerate(gaps):
        if g < min_gap:
            continue
        a, b = blocks.iloc[k], blocks.iloc[k + 1]
        lo = min(a["cy"] - 0.5 * a["thickness"], b["cy"] - 0.5 * b["thickness"])
        hi = max(a["cy"] + 0.5 * a["thickness"], b["cy"] + 0.5 * b["thickness"])
        inside = ((f[:, 0] > a["s_max"]) & (f[:, 0] < b["s_min"]) & (f[:, 1] > lo)
                  & (f[:, 1] < hi))
        out[k] = int(inside.sum())
    return out


def boudin_summary(snap: dict, fluid_xy: np.ndarray, layer_thickness: float,
                   fluid_radius: float, min_size: int = 5, neck_ratio: float = 0.1,
                   min_in_blocks: float = 0.8) -> tuple[dict, pd.DataFrame]:
    """``(summary, blocks)`` of one state (see module doc). ``layer_thickness`` [m]: the
    initial one; ``fluid_radius`` [m]: the fluid particles' contact radius (dx/2)."""
    pos = np.asarray(snap["pos"], float)[:, :2]
    rad = np.asarray(snap["radius"], float)
    tag = np.asarray(snap["tag"])
    layer = tag == LAYER_TAG
    labels, blocks = find_blocks(snap["ids"], pos, rad, tag, snap["bonds"], LAYER_TAG, 0.0,
                                 min_size)
    in_blocks = float((np.asarray(labels)[layer] >= 0).mean()) if layer.any() else 0.0
    n = len(blocks)
    necks = neck_thickness(blocks, pos, rad, layer, 0.0) if n > 1 else np.zeros(0)
    gaps = separations(blocks)
    filled = fluid_in_gaps(blocks, fluid_xy, 2.0 * fluid_radius) if n > 1 else np.zeros(0,
                                                                                      int)
    st, th = thickness_profile(pos[layer], rad[layer], 0.0, spacing=0.5 * float(rad.min()),
                               margin=2.0 * float(rad.max()))
    struct = classify_structure(n, layer_thickness, necks,
                                min_thickness=float(th.min()) if len(th) else None,
                                neck_ratio=neck_ratio)
    lengths = blocks["length"].to_numpy(float) if n else np.zeros(0)
    is_open = filled >= 0
    necked = np.nan_to_num(necks, nan=0.0) >= neck_ratio * layer_thickness
    summary = {
        "n_blocks": int(n),
        "block_length_mean": float(lengths.mean()) if n else float("nan"),
        "block_length_min": float(lengths.min()) if n else float("nan"),
        "block_length_max": float(lengths.max()) if n else float("nan"),
        "n_gaps": int(len(gaps)),
        "n_gaps_open": int(is_open.sum()),
        "n_gaps_with_fluid": int((filled > 0).sum()),
        "fluid_in_gaps": int(filled[is_open].sum()) if is_open.any() else 0,
        "filled_fraction": (float((filled[is_open] > 0).mean()) if is_open.any()
                            else float("nan")),
        "n_necks": int(necked.sum()),
        "necked_fraction": float(necked.mean()) if len(necks) else float("nan"),
        "structure": struct["type"] if in_blocks >= min_in_blocks else FRAGMENTED,
        "structure_rule": struct.get("rule"),
        "in_blocks_fraction": in_blocks,
        "min_thickness_ratio": struct["min_thickness_ratio"],
        "layer_length": float((pos[layer, 0] + rad[layer]).max()
                              - (pos[layer, 0] - rad[layer]).min()) if layer.any()
        else float("nan"),
    }
    return summary, blocks


def wall_strains(series: pd.DataFrame) -> pd.DataFrame:
    """``step, time, eps_xx, eps_yy`` (engineering: eps_xx = W/W0 - 1, eps_yy = 1 - H/H0)
    from the walls' inner faces of a run's time series (``left/right/bottom/top_pos``)."""
    w = series["right_pos"] - series["left_pos"]
    h = series["top_pos"] - series["bottom_pos"]
    return pd.DataFrame({"step": series["step"], "time": series["time"],
                         "eps_xx": w / w.iloc[0] - 1.0, "eps_yy": 1.0 - h / h.iloc[0]})


def displacement_x(snap: dict, first: dict) -> np.ndarray:
    """Horizontal displacement [m] of each disc of ``snap`` since ``first`` (matched by id;
    Fig 6-10's colouring)."""
    x0 = dict(zip(np.asarray(first["ids"]).tolist(), np.asarray(first["pos"])[:, 0],
                  strict=True))
    return np.array([p - x0[i] for i, p in zip(np.asarray(snap["ids"]).tolist(),
                                               np.asarray(snap["pos"])[:, 0], strict=True)])
