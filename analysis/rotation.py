"""Block rotation through time (pure functions of snapshot arrays, model units, degrees).

Sign convention (thesis plots, Figs 7-20 .. 7-22, 8-16): **positive rotation = clockwise**.
Internally angles are anticlockwise from +x (``analysis.geometry``); a clockwise rotation
lowers that angle, so ``rotation = -(angle_now - angle_ref)`` folded into (-90, 90] for axes.

- A block's **orientation** is the principal (long) axis of its particle centres, weighted by
  disc area (PCA). It is an axis (mod 180), so rotations from it are in (-90, 90]; it is only
  meaningful for elongated blocks (aspect well above 1: compare the two eigenvalues, or use
  ``method="rigid"`` of :func:`fixed_set_rotation_series`, the least-squares rigid rotation of
  the same particles, which has no such limit).
- **Rotation relative to the initial dip**: clockwise angle from the initial layer direction
  ``layer_angle_deg`` (anticlockwise from +x; a layer dipping 10 degrees down to the right has
  -10) to the block's axis.
- **Identity**: a block at snapshot t continues the block at t-1 with which it shares most
  particle ids; when a block splits, the child with the largest overlap keeps the track and the
  others start new tracks (their ``parent`` is recorded).
"""

from __future__ import annotations

import numpy as np
import pandas as pd

from analysis.blocks import find_blocks
from analysis.geometry import axial_diff, principal_axis


def clockwise_rotation(angle_deg, reference_deg):
    """Clockwise rotation (degrees, (-90, 90]) of an axis from a reference axis."""
    return axial_diff(reference_deg, angle_deg)


def block_orientation(pos: np.ndarray, radius: np.ndarray | None = None) -> float:
    """Area-weighted principal-axis angle of a block (degrees in [0, 180), anticlockwise)."""
    w = None if radius is None else np.asarray(radius, dtype=float) ** 2
    return principal_axis(np.asarray(pos)[:, :2], w)[0]


def rigid_rotation_cw(pos0: np.ndarray, pos1: np.ndarray, weights=None) -> float:
    """Least-squares rigid rotation (2D Kabsch) taking matched points ``pos0`` to ``pos1``,
    degrees in (-180, 180], clockwise positive."""
    a = np.asarray(pos0, dtype=float)[:, :2]
    b = np.asarray(pos1, dtype=float)[:, :2]
    w = np.ones(len(a)) if weights is None else np.asarray(weights, dtype=float)
    a = a - np.average(a, axis=0, weights=w)
    b = b - np.average(b, axis=0, weights=w)
    cross = np.sum(w * (a[:, 0] * b[:, 1] - a[:, 1] * b[:, 0]))
    dot = np.sum(w * (a[:, 0] * b[:, 0] + a[:, 1] * b[:, 1]))
    return float(-np.degrees(np.arctan2(cross, dot)))


def match_blocks(prev: list[np.ndarray], cur: list[np.ndarray]) -> tuple[np.ndarray, np.ndarray]:
    """For each current block (array of body ids), the index of the previous block sharing most
    ids (-1: none shared) and that overlap count."""
    allids = [np.asarray(i, dtype=np.int64) for i in (*prev, *cur)]
    top = max((int(a.max()) for a in allids if a.size), default=-1) + 1
    owner = np.full(top, -1)
    for k, ids in enumerate(prev):
        owner[np.asarray(ids, dtype=np.int64)] = k
    best = np.full(len(cur), -1)
    over = np.zeros(len(cur), dtype=int)
    for k, ids in enumerate(cur):
        hits = owner[np.asarray(ids, dtype=np.int64)]
        hits = hits[hits >= 0]
        if hits.size:
            cnt = np.bincount(hits)
            best[k], over[k] = int(np.argmax(cnt)), int(cnt.max())
    return best, over


def track_blocks(block_sets: list[list[np.ndarray]]) -> tuple[list[np.ndarray], dict[int, int]]:
    """Persistent track ids for the blocks of successive snapshots.

    ``block_sets[t][k]`` = body ids of block k at snapshot t. Returns ``tracks`` (``tracks[t][k]``
    = track id of that block) and ``parent`` (track id -> the track it split from, -1 for
    tracks present from the start or appearing without overlap)."""
    tracks: list[np.ndarray] = []
    parent: dict[int, int] = {}
    nxt = 0
    for t, cur in enumerate(block_sets):
        tr = np.full(len(cur), -1)
        if t == 0 or not tracks:
            best, over = np.full(len(cur), -1), np.zeros(len(cur), int)
        else:
            best, over = match_blocks(block_sets[t - 1], cur)
        for j in np.unique(best[best >= 0]):
            kids = np.flatnonzero(best == j)
            keep = kids[np.argmax(over[kids])]
            tr[keep] = tracks[t - 1][j]
            for k in kids:
                if k != keep:
                    tr[k] = nxt
                    parent[nxt] = int(tracks[t - 1][j])
                    nxt += 1
        for k in np.flatnonzero(tr < 0):
            tr[k] = nxt
            parent[nxt] = -1
            nxt += 1
        tracks.append(tr)
    return tracks, parent


def rotation_series(
    snapshots,
    layer_tag,
    layer_angle_deg: float,
    min_size: int = 5,
    reference: str = "dip",
) -> pd.DataFrame:
    """Per-block rotation vs time from snapshot dicts (keys ``step, ids, pos, radius, tag,
    bonds``), blocks recomputed at each snapshot and tracked by id overlap.

    Columns ``step, track, parent, n, cx, cy, angle_deg, rotation_deg``; ``rotation_deg`` is
    clockwise positive from the initial dip (``reference="dip"``) or from the track's first
    orientation (``reference="first"``)."""
    sets, rows = [], []
    for sn in snapshots:
        lab, tab = find_blocks(
            sn["ids"], sn["pos"], sn["radius"], sn["tag"], sn["bonds"], layer_tag,
            layer_angle_deg, min_size,
        )
        ids = np.asarray(sn["ids"])
        sets.append([ids[lab == k] for k in range(len(tab))])
        rows.append(tab)
    tracks, parent = track_blocks(sets)
    out = []
    first: dict[int, float] = {}
    for sn, tab, tr in zip(snapshots, rows, tracks, strict=True):
        for k, r in tab.iterrows():
            t = int(tr[k])
            first.setdefault(t, float(r["angle_deg"]))
            ref = layer_angle_deg if reference == "dip" else first[t]
            out.append(
                {
                    "step": int(sn["step"]), "track": t, "parent": parent[t], "n": int(r["n"]),
                    "cx": r["cx"], "cy": r["cy"], "angle_deg": r["angle_deg"],
                    "rotation_deg": clockwise_rotation(r["angle_deg"], ref),
                }
            )
    cols = ["step", "track", "parent", "n", "cx", "cy", "angle_deg", "rotation_deg"]
    return pd.DataFrame(out, columns=cols)


def fixed_set_rotation_series(
    snapshots, id_sets: list[np.ndarray], layer_angle_deg: float, method: str = "pca"
) -> pd.DataFrame:
    """Rotation vs time of fixed particle sets (e.g. the final blocks, followed back to the
    intact layer). ``method="pca"``: clockwise angle of the set's principal axis from the
    initial dip; ``"rigid"``: least-squares rigid rotation since the first snapshot (clockwise
    positive, no mod-180 ambiguity). Columns ``step, block, n, rotation_deg``."""
    first: dict[int, tuple[np.ndarray, np.ndarray]] = {}  # block -> (ids, positions)
    out = []
    for sn in snapshots:
        ids = np.asarray(sn["ids"])
        order = np.argsort(ids)
        for b, s in enumerate(id_sets):
            s = np.asarray(s)
            k = np.clip(np.searchsorted(ids[order], s), 0, len(ids) - 1)
            ok = ids[order][k] == s
            rows = order[k[ok]]
            p = np.asarray(sn["pos"])[rows, :2]
            if method == "pca":
                ang = block_orientation(p, np.asarray(sn["radius"])[rows])
                r = clockwise_rotation(ang, layer_angle_deg)
            elif method == "rigid":
                first.setdefault(b, (s[ok], p))
                ids0, p0 = first[b]
                _, i0, i1 = np.intersect1d(ids0, s[ok], return_indices=True)
                r = rigid_rotation_cw(p0[i0], p[i1]) if len(i0) >= 2 else float("nan")
            else:
                raise ValueError(f"unknown method {method!r}")
            out.append({"step": int(sn["step"]), "block": b, "n": int(ok.sum()),
                        "rotation_deg": float(r)})
    return pd.DataFrame(out, columns=["step", "block", "n", "rotation_deg"])


def sign_consistency(rotations, sizes=None, tol: float = 0.0) -> dict:
    """How consistently blocks rotate the same way.

    ``fraction``: share (weighted by ``sizes``, e.g. particle counts; unweighted if None) of the
    blocks with ``|rotation| > tol`` that rotate with the majority sign, in [0.5, 1];
    ``mean_sign``: weighted mean of sign(rotation) over those blocks, in [-1, 1] (+1 all
    clockwise, -1 all anticlockwise); ``majority_sign`` +1 / -1 (0 on a tie or no block);
    ``n``: blocks counted."""
    r = np.asarray(rotations, dtype=float)
    w = np.ones(len(r)) if sizes is None else np.asarray(sizes, dtype=float)
    m = np.isfinite(r) & (np.abs(r) > tol)
    r, w = r[m], w[m]
    if len(r) == 0 or w.sum() == 0:
        return {"fraction": float("nan"), "mean_sign": float("nan"), "majority_sign": 0, "n": 0}
    pos, neg = w[r > 0].sum(), w[r < 0].sum()
    return {
        "fraction": float(max(pos, neg) / w.sum()),
        "mean_sign": float((pos - neg) / w.sum()),
        "majority_sign": int(np.sign(pos - neg)),
        "n": int(len(r)),
    }


def final_block_rotations(snapshots: list, sets: list, layer_angle_deg: float,
                          tol: float = 0.0) -> tuple[pd.DataFrame, np.ndarray, np.ndarray, dict]:
    """The rigid rotation series of fixed particle sets (e.g. the final blocks, followed back
    through every snapshot, :func:`fixed_set_rotation_series`) and, at its last step, each
    set's rotation (deg, clockwise positive), its size (particles) and their
    :func:`sign_consistency` (``tol``). Empty series and NaN consistency without sets."""
    rot = (fixed_set_rotation_series(snapshots, sets, layer_angle_deg, method="rigid") if sets
           else pd.DataFrame(columns=["step", "block", "n", "rotation_deg"]))
    final = rot[rot["step"] == rot["step"].max()] if len(rot) else rot
    r_final = final["rotation_deg"].to_numpy(float) if len(rot) else np.array([])
    sizes = final["n"].to_numpy(float) if len(rot) else np.array([])
    return rot, r_final, sizes, sign_consistency(r_final, sizes, tol=tol)


def end_block_excess(rotation_deg, sizes) -> float:
    """Fig 7-22 boundary effect: mean |rotation| of the first and last block along the layer
    minus the size-weighted mean |rotation| of the inner blocks (degrees; inputs ordered along
    the layer). NaN with fewer than 3 blocks."""
    r = np.abs(np.asarray(rotation_deg, dtype=float))
    n = np.asarray(sizes, dtype=float)
    if len(r) < 3:
        return float("nan")
    return float(0.5 * (r[0] + r[-1]) - np.average(r[1:-1], weights=n[1:-1]))
