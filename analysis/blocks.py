"""Boudin blocks: connected components of the still-bonded layer (pure functions, model units).

Input: one snapshot's arrays (README "Run directory contract"): ``ids`` (body ids), ``pos``
(N, 2 or 3), ``radius``, ``tag`` (material/region tag per particle) and ``bonds`` (active bonded
pairs as body ids, shape (M, 2)).

- A **block** is a connected component of the graph whose nodes are the layer particles
  (``tag == layer_tag``) and whose edges are the active bonds between two layer particles, with
  at least ``min_size`` particles. Layer particles in smaller components (loose grains, neck
  debris) get label -1.
- The **layer axis** is the direction ``layer_angle_deg`` (degrees anticlockwise from +x; the
  initial layer direction); ``s`` is the coordinate along it, ``n`` across it.
- Block **length** = extent of its discs on the layer axis, radii included
  (``max(s + r) - min(s - r)``). Blocks are numbered 0, 1, ... in order of their centroid's ``s``.
- **Separation** between neighbouring blocks k, k+1 = ``s_min[k+1] - s_max[k]`` (negative when
  their projections overlap, e.g. domino blocks sliding past each other).
- **Neck thickness** of a gap: the layer's thickness (extent across the layer, radii included,
  of *all* layer-tagged particles, bonded or not, whose projected interval covers a station)
  minimised over stations inside the gap; 0 as soon as one station is covered by no layer
  particle (a clean gap), NaN when the gap is not positive.
"""

from __future__ import annotations

import numpy as np
import pandas as pd
from scipy.sparse import coo_matrix
from scipy.sparse.csgraph import connected_components

from analysis.geometry import extent_along, principal_axis, unit

BLOCK_COLUMNS = ["block", "n", "cx", "cy", "s_min", "s_max", "length", "thickness", "angle_deg"]


def index_of(ids: np.ndarray, body_ids: np.ndarray) -> np.ndarray:
    """Row index in ``ids`` of each body id (-1 when absent)."""
    ids = np.asarray(ids)
    b = np.asarray(body_ids)
    if len(ids) == 0:
        return np.full(b.shape, -1)
    order = np.argsort(ids, kind="stable")
    sid = ids[order]
    k = np.clip(np.searchsorted(sid, b), 0, len(sid) - 1)
    return np.where(sid[k] == b, order[k], -1)


def block_labels(
    ids: np.ndarray, tag: np.ndarray, bonds: np.ndarray, layer_tag, min_size: int = 5
) -> np.ndarray:
    """Component label per particle row (-1: not layer, or in a component < ``min_size``).

    Labels are arbitrary here (0..k-1 by decreasing size); :func:`find_blocks` renumbers them
    along the layer."""
    n = len(ids)
    layer = np.asarray(tag) == layer_tag
    b = np.asarray(bonds, dtype=np.int64).reshape(-1, 2)
    ij = index_of(ids, b.ravel()).reshape(-1, 2)
    ok = (ij >= 0).all(axis=1)
    ij = ij[ok]
    ij = ij[layer[ij[:, 0]] & layer[ij[:, 1]]]
    g = coo_matrix((np.ones(len(ij)), (ij[:, 0], ij[:, 1])), shape=(n, n))
    _, comp = connected_components(g, directed=False)
    lab = np.full(n, -1)
    comp_l = comp[layer]
    uniq, counts = np.unique(comp_l, return_counts=True)
    keep = uniq[counts >= min_size]
    keep = keep[np.argsort(-counts[counts >= min_size], kind="stable")]
    remap = {c: k for k, c in enumerate(keep)}
    li = np.flatnonzero(layer)
    lab[li] = [remap.get(c, -1) for c in comp_l]
    return lab


def find_blocks(
    ids: np.ndarray,
    pos: np.ndarray,
    radius: np.ndarray,
    tag: np.ndarray,
    bonds: np.ndarray,
    layer_tag,
    layer_angle_deg: float = 0.0,
    min_size: int = 5,
) -> tuple[np.ndarray, pd.DataFrame]:
    """``(labels, table)``: per-particle block label (-1 none), blocks numbered along the layer,
    and one row per block (columns :data:`BLOCK_COLUMNS`): particle count, centroid (area
    weighted), extent on the layer axis with radii (``s_min, s_max, length``), extent across it
    (``thickness``), principal-axis angle (area-weighted PCA of the centres, [0, 180))."""
    lab = block_labels(ids, tag, bonds, layer_tag, min_size)
    p = np.asarray(pos, dtype=float)[:, :2]
    r = np.asarray(radius, dtype=float)
    u, nrm = unit(layer_angle_deg), unit(layer_angle_deg + 90.0)
    s, t = p @ u, p @ nrm
    rows = []
    for k in range(lab.max() + 1 if lab.size else 0):
        m = lab == k
        w = r[m] ** 2
        ang, _, _ = principal_axis(p[m], w)
        rows.append(
            {
                "label": k,
                "n": int(m.sum()),
                "cx": float(np.average(p[m, 0], weights=w)),
                "cy": float(np.average(p[m, 1], weights=w)),
                "s_c": float(np.average(s[m], weights=w)),
                "s_min": float((s[m] - r[m]).min()),
                "s_max": float((s[m] + r[m]).max()),
                "thickness": float((t[m] + r[m]).max() - (t[m] - r[m]).min()),
                "angle_deg": ang,
            }
        )
    df = pd.DataFrame(rows)
    if len(df) == 0:
        return lab, pd.DataFrame(columns=BLOCK_COLUMNS)
    df = df.sort_values("s_c", kind="stable").reset_index(drop=True)
    new = np.full(len(df), -1)
    new[df["label"].to_numpy()] = np.arange(len(df))
    lab = np.where(lab >= 0, new[np.maximum(lab, 0)], -1)
    df["block"] = np.arange(len(df))
    df["length"] = df["s_max"] - df["s_min"]
    return lab, df[BLOCK_COLUMNS]


def separations(blocks: pd.DataFrame) -> np.ndarray:
    """Signed gap along the layer between neighbouring blocks (length ``len(blocks) - 1``)."""
    if len(blocks) < 2:
        return np.zeros(0)
    return blocks["s_min"].to_numpy()[1:] - blocks["s_max"].to_numpy()[:-1]


def thickness_at(
    stations: np.ndarray, pos: np.ndarray, radius: np.ndarray, layer_angle_deg: float = 0.0
) -> np.ndarray:
    """Layer thickness at stations ``s`` along the layer axis: extent across the layer (radii
    included) of the discs whose projected interval ``[s_i - r_i, s_i + r_i]`` covers the station;
    0 where none does. Pass the layer particles only."""
    p = np.asarray(pos, dtype=float)[:, :2]
    r = np.asarray(radius, dtype=float)
    s, t = p @ unit(layer_angle_deg), p @ unit(layer_angle_deg + 90.0)
    out = np.zeros(len(stations))
    for k, s0 in enumerate(np.asarray(stations, dtype=float)):
        m = np.abs(s - s0) <= r
        if m.any():
            out[k] = (t[m] + r[m]).max() - (t[m] - r[m]).min()
    return out


def neck_thickness(
    blocks: pd.DataFrame,
    pos: np.ndarray,
    radius: np.ndarray,
    layer_mask: np.ndarray,
    layer_angle_deg: float = 0.0,
    spacing: float | None = None,
) -> np.ndarray:
    """Minimum layer thickness inside each gap between neighbouring blocks (see module doc);
    ``spacing`` between stations defaults to a quarter of the smallest layer radius."""
    gaps = separations(blocks)
    out = np.full(len(gaps), np.nan)
    lp = np.asarray(pos)[layer_mask]
    lr = np.asarray(radius)[layer_mask]
    if spacing is None:
        spacing = 0.25 * float(lr.min()) if len(lr) else 1.0
    smax = blocks["s_max"].to_numpy()
    s = np.asarray(lp, dtype=float)[:, :2] @ unit(layer_angle_deg)
    for k, g in enumerate(gaps):
        if g <= 0:
            continue
        near = (s + lr > smax[k]) & (s - lr < smax[k] + g)
        nst = max(int(np.ceil(g / spacing)), 1)
        st = smax[k] + (np.arange(nst) + 0.5) * (g / nst)
        out[k] = thickness_at(st, lp[near], lr[near], layer_angle_deg).min()
    return out


def thickness_profile(
    pos: np.ndarray,
    radius: np.ndarray,
    layer_angle_deg: float = 0.0,
    spacing: float = 1.0,
    margin: float = 0.0,
) -> tuple[np.ndarray, np.ndarray]:
    """``(stations, thickness)`` along the layer (pass the layer particles), stations every
    ``spacing`` from ``margin`` inside each end of the layer's extent (to skip the ends). Its
    minimum over the stations is the ``min_thickness`` of ``analysis.structure``."""
    lo, hi = extent_along(pos, layer_angle_deg, radius)
    st = np.arange(lo + margin, hi - margin + 1e-12, spacing)
    return st, thickness_at(st, pos, radius, layer_angle_deg)


def first_fracture_strain(strain, counts, threshold: float = 1.0) -> float:
    """Strain of the first record at which ``counts`` (block count, or ``n_broken``) has risen by
    at least ``threshold`` above its first value (the fracture happened between the previous
    record and this one: the resolution is the record interval). NaN if it never does."""
    e = np.asarray(strain, dtype=float)
    c = np.asarray(counts, dtype=float)
    hit = np.flatnonzero(c - c[0] >= threshold) if len(c) else np.zeros(0, int)
    return float(e[hit[0]]) if len(hit) else float("nan")


def block_count_series(snapshots, layer_tag, min_size: int = 5) -> pd.DataFrame:
    """``step, n_blocks`` for a sequence of snapshot dicts (keys ``step, ids, tag, bonds``)."""
    rows = []
    for sn in snapshots:
        lab = block_labels(sn["ids"], sn["tag"], sn["bonds"], layer_tag, min_size)
        rows.append({"step": int(sn["step"]), "n_blocks": int(lab.max() + 1) if lab.size else 0})
    return pd.DataFrame(rows, columns=["step", "n_blocks"])
