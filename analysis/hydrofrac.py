"""Hydraulic-fracture crack from bond-break events (thesis 6.5, Figs 6-15 .. 6-17; SI units).

Pure functions of a run's ``events.csv`` (one row per broken bond: ``step, x, y`` = bond
midpoint [m], README "Run directory contract") and of the fluid positions of a snapshot.
Geometry: the notch is a slot at the top of the block around ``x = notch_x``; its bottom,
``y = tip0`` [m], is the initial crack tip; the crack runs down towards the block bottom
``y = bottom``.

- **Crack events** (:func:`crack_events`): the breaks connected to the notch. Single linkage of
  the break midpoints within ``link`` [m] (default in the scenes: 2.5 mean disc radii, the
  spacing of neighbouring bonds, as :mod:`analysis.fractures`); a break belongs to the crack when
  its cluster, grown in time order, contains a *seed* break within ``link`` of the notch (its
  bottom or walls, the box ``|x - notch_x| <= notch_half + link``, ``y >= tip0 - link``). A
  cluster is attached to the crack from the step of the break that joins it, so a crack grows
  only through connected breaks: isolated breaks elsewhere (at a wall, under the loading
  plates) are not the crack.
- **Tip** (:func:`tip_series`): the lowest crack-break midpoint so far (the crack propagates
  downward; initial tip ``tip0``): a non-increasing function of time. ``depth`` = tip0 - tip.
- **Arrival** (:func:`arrival_time`): the first time the tip is within ``tol`` of the bottom.
- **Path** (:func:`crack_path`): mean position of the crack breaks in depth bins, top to
  bottom.
- **Length, opening, aspect ratio** (:func:`crack_shape`): length = tip0 - tip (from the broken
  bonds: the crack's extent below the notch); opening = the fluid's horizontal extent inside
  the crack (fluid below ``tip0``, per depth bin ``bin`` [m]: max x - min x + one fluid
  diameter ``2 r_s``, mean over bins holding fluid); also area / length with the fluid area
  N V_p (V_p = the fluid particle's area); aspect ratio = length / opening.
- **Propagation stages** (:func:`propagation_stages`): the tip series sampled on frames (the
  thesis's every 1000 steps); a frame *advances* when the tip moved down by more than
  ``min_advance`` [m] since the previous frame; stages = the runs of advancing frames, two runs
  separated by fewer than ``min_pause`` still frames counting as one (a pause is a real stop,
  not one quiet frame).
"""

from __future__ import annotations

import numpy as np
import pandas as pd
from scipy.sparse import coo_matrix
from scipy.sparse.csgraph import connected_components
from scipy.spatial import cKDTree

TIP_COLUMNS = ["step", "time", "tip_y", "depth", "n_crack"]


def _seed_mask(x, y, notch_x: float, notch_half: float, tip0: float, link: float):
    return (np.abs(x - notch_x) <= notch_half + link) & (y >= tip0 - link)


def crack_events(events: pd.DataFrame, notch_x: float, notch_half: float, tip0: float,
                 link: float) -> pd.DataFrame:
    """The breaks of the crack that starts at the notch (see module doc), with a column
    ``joined`` = the step from which each one belongs to the crack (>= its own step), sorted
    by ``joined`` then ``step``."""
    cols = list(events.columns) + ["joined"]
    if not len(events):
        return pd.DataFrame(columns=cols)
    ev = events.sort_values("step", kind="stable").reset_index(drop=True)
    p = ev[["x", "y"]].to_numpy(float)
    step = ev["step"].to_numpy(np.int64)
    seed = _seed_mask(p[:, 0], p[:, 1], notch_x, notch_half, tip0, link)
    pairs = cKDTree(p).query_pairs(link, output_type="ndarray")
    n = len(ev)
    # the crack at step s = the components of the graph of breaks up to s that hold a seed:
    # a break joins at the first step at which a path of breaks (each no later than that step)
    # links it to a seed. Sweeping the steps in order with union-find on the pairs whose later
    # break has happened gives that step for every break.
    parent = np.arange(n)
    has_seed = seed.copy()
    joined = np.full(n, -1, dtype=np.int64)

    def find(a):
        while parent[a] != a:
            parent[a] = parent[parent[a]]
            a = parent[a]
        return a

    pair_step = np.maximum(step[pairs[:, 0]], step[pairs[:, 1]]) if len(pairs) else np.zeros(0)
    order = np.argsort(pair_step, kind="stable")
    members: dict[int, list[int]] = {i: [i] for i in range(n)}
    for i in np.flatnonzero(seed):
        joined[i] = step[i]
    k = 0
    for s in np.unique(step):
        # pairs active at this step
        while k < len(order) and pair_step[order[k]] <= s:
            a, b = pairs[order[k]]
            ra, rb = find(a), find(b)
            if ra != rb:
                if len(members[ra]) < len(members[rb]):
                    ra, rb = rb, ra
                parent[rb] = ra
                seeded = has_seed[ra] or has_seed[rb]
                if seeded and not (has_seed[ra] and has_seed[rb]):
                    newly = members[rb] if has_seed[ra] else members[ra]
                    for m in newly:
                        if joined[m] < 0:
                            joined[m] = s
                members[ra] += members.pop(rb)
                has_seed[ra] = seeded
            k += 1
    keep = joined >= 0
    out = ev[keep].copy()
    out["joined"] = np.maximum(joined[keep], step[keep])
    return out.sort_values(["joined", "step"], kind="stable").reset_index(drop=True)


def tip_series(crack: pd.DataFrame, tip0: float, dt: float, steps=None) -> pd.DataFrame:
    """Tip position after each step of ``steps`` (default: every step at which a break joined
    the crack): columns :data:`TIP_COLUMNS` (``time`` = step x dt [s]; ``depth`` = tip0 - tip
    [m]; ``n_crack`` = breaks of the crack so far)."""
    if steps is None:
        steps = np.unique(crack["joined"].to_numpy(np.int64)) if len(crack) else np.zeros(0,
                                                                                        int)
    steps = np.asarray(steps, dtype=np.int64)
    if len(crack):
        j = crack["joined"].to_numpy(np.int64)
        order = np.argsort(j, kind="stable")
        j = j[order]
        ymin = np.minimum.accumulate(crack["y"].to_numpy(float)[order])
        k = np.searchsorted(j, steps, side="right")
        tip = np.where(k > 0, np.minimum(tip0, ymin[np.maximum(k - 1, 0)]), tip0)
    else:
        k = np.zeros(len(steps), dtype=np.int64)
        tip = np.full(len(steps), float(tip0))
    return pd.DataFrame({"step": steps, "time": steps * float(dt), "tip_y": tip,
                         "depth": float(tip0) - tip, "n_crack": k}, columns=TIP_COLUMNS)


def arrival_time(tips: pd.DataFrame, bottom: float, tol: float) -> float:
    """First ``time`` [s] at which ``tip_y <= bottom + tol``; NaN if the tip never gets there."""
    hit = np.flatnonzero(tips["tip_y"].to_numpy(float) <= bottom + tol)
    return float(tips["time"].iloc[hit[0]]) if len(hit) else float("nan")


def crack_path(crack: pd.DataFrame, tip0: float, bin_size: float) -> pd.DataFrame:
    """``y, x, n``: mean position [m] of the crack breaks in depth bins of ``bin_size`` [m]
    below ``tip0``, top to bottom; empty bins are left out."""
    if not len(crack):
        return pd.DataFrame(columns=["y", "x", "n"])
    y = crack["y"].to_numpy(float)
    x = crack["x"].to_numpy(float)
    b = np.floor((tip0 - y) / bin_size).astype(int)
    rows = []
    for k in np.unique(b):
        m = b == k
        rows.append({"y": float(y[m].mean()), "x": float(x[m].mean()),
                     "n": int(m.sum())})
    return pd.DataFrame(rows).sort_values("y", ascending=False).reset_index(drop=True)


def crack_shape(tip_y: float, tip0: float, fluid_xy: np.ndarray, fluid_radius: float,
                particle_area: float, bin_size: float) -> dict:
    """Length [m] (tip0 - tip_y), opening [m] (mean per-bin fluid width, see module doc),
    ``opening_area`` [m] (fluid area below tip0 / length), ``n_fluid`` (fluid particles below
    tip0), ``aspect_ratio`` = length / opening (NaN without length or fluid)."""
    length = max(float(tip0) - float(tip_y), 0.0)
    f = np.asarray(fluid_xy, float).reshape(-1, 2)
    inside = f[f[:, 1] < tip0]
    widths = []
    if len(inside):
        b = np.floor((tip0 - inside[:, 1]) / bin_size).astype(int)
        for k in np.unique(b):
            xs = inside[b == k, 0]
            widths.append(xs.max() - xs.min() + 2.0 * fluid_radius)
    opening = float(np.mean(widths)) if widths else float("nan")
    area = len(inside) * float(particle_area)
    ok = length > 0 and np.isfinite(opening) and opening > 0
    return {"length": length, "opening": opening,
            "opening_area": area / length if length > 0 else float("nan"),
            "n_fluid": int(len(inside)), "aspect_ratio": length / opening if ok
            else float("nan")}


def propagation_stages(depth, min_advance: float, min_pause: int = 2) -> dict:
    """Stages of the tip's advance on a frame series of ``depth`` [m] (see module doc):
    ``n_stages``, ``stage_frames`` (first/last advancing frame of each stage), ``pauses``
    (still frames between stages)."""
    d = np.asarray(depth, float)
    if len(d) < 2:
        return {"n_stages": 0, "stage_frames": [], "pauses": []}
    moving = np.diff(d) > min_advance  # frame k+1 advanced since frame k
    runs = []
    k = 0
    while k < len(moving):
        if moving[k]:
            e = k
            while e + 1 < len(moving) and moving[e + 1]:
                e += 1
            runs.append([k + 1, e + 1])
            k = e + 1
        else:
            k += 1
    merged, pauses = [], []
    for r in runs:
        if merged and r[0] - merged[-1][1] - 1 < min_pause:
            merged[-1][1] = r[1]
        else:
            if merged:
                pauses.append(r[0] - merged[-1][1] - 1)
            merged.append(list(r))
    return {"n_stages": len(merged), "stage_frames": [tuple(m) for m in merged],
            "pauses": pauses}


def link_components(xy: np.ndarray, link: float) -> np.ndarray:
    """Component label of each point under single linkage within ``link`` [m] (helper for
    figures: the crack's branches)."""
    p = np.asarray(xy, float).reshape(-1, 2)
    if not len(p):
        return np.zeros(0, dtype=int)
    pairs = cKDTree(p).query_pairs(link, output_type="ndarray")
    g = coo_matrix((np.ones(len(pairs)), (pairs[:, 0], pairs[:, 1])), shape=(len(p), len(p)))
    return connected_components(g, directed=False)[1]


def tip_speed(tips: pd.DataFrame) -> float:
    """Mean propagation speed [m/s] of a tip series: the final depth over the time from the
    first break of the crack (the first row with ``n_crack`` > 0) to the first time the tip
    was at its final depth (a crack that stopped is not slowed by its pause after stopping);
    NaN without a crack or depth."""
    if not len(tips) or not (tips["n_crack"] > 0).any():
        return float("nan")
    d = tips["depth"].to_numpy(float)
    t = tips["time"].to_numpy(float)
    t0 = t[np.flatnonzero(tips["n_crack"].to_numpy() > 0)[0]]
    t1 = t[np.flatnonzero(d >= d[-1])[0]]
    return float(d[-1] / (t1 - t0)) if d[-1] > 0 and t1 > t0 else float("nan")


def run_summary(events: pd.DataFrame, geometry: dict, r_min: float, r_max: float, dt: float,
                steps, frame_steps: int, fluid_xy: np.ndarray,
                fluid_step: int) -> tuple[dict, pd.DataFrame]:
    """``(summary, tips)`` of one hydrofracturing run (Figs 6-15 .. 6-17).

    ``geometry``: the scene's (``xc, notch_width, tip0, dx``; block bottom y = 0, the
    packing's); discs of radii ``r_min .. r_max`` [m]; ``steps``: the record steps of the run
    (the tip series is evaluated on them); ``fluid_xy`` [m]: the fluid particles at step
    ``fluid_step`` (the crack shape of Fig 6-17). Choices (docs/results/ch6_5.md): crack link
    2.5 mean radii (neighbouring bond midpoints), arrival within 2 r_max of the bottom (the
    bottom row of bonds), a frame every ``frame_steps`` advances when the tip moved by more
    than one mean radius, two advances separated by fewer than 2 still frames are one stage,
    crack opening in bins of one fluid spacing."""
    r_mean = 0.5 * (float(r_min) + float(r_max))
    g = geometry
    tip0, dx = float(g["tip0"]), float(g["dx"])
    crack = crack_events(events, float(g["xc"]), 0.5 * float(g["notch_width"]), tip0,
                         2.5 * r_mean)
    steps = np.asarray(steps, dtype=np.int64)
    tips = tip_series(crack, tip0, dt, steps=steps)
    last = int(steps.max()) if len(steps) else 0
    frames = tip_series(crack, tip0, dt, steps=np.arange(0, last + 1, int(frame_steps)))
    stages = propagation_stages(frames["depth"], r_mean, 2)
    at = tip_series(crack, tip0, dt, steps=[int(fluid_step)])
    shape = crack_shape(float(at["tip_y"].iloc[0]), tip0, fluid_xy, 0.5 * dx, dx * dx, dx)
    summary = {
        "n_events": int(len(events)), "n_crack": int(len(crack)),
        "first_crack_time": (float(crack["joined"].min() * dt) if len(crack)
                             else float("nan")),
        "tip_y_final": float(tips["tip_y"].iloc[-1]) if len(tips) else tip0,
        "depth_final": float(tips["depth"].iloc[-1]) if len(tips) else 0.0,
        "depth_max": tip0, "tip_speed": tip_speed(tips),
        "arrival_time": arrival_time(tips, 0.0, 2.0 * float(r_max)),
        "n_stages": int(stages["n_stages"]), "n_frames": int(len(frames)),
        "shape_step": int(fluid_step), "shape_time": float(fluid_step * dt),
        **{f"crack_{k}": v for k, v in shape.items()},
    }
    return summary, tips
