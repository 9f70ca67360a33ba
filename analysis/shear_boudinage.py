"""Chapter-8 per-run analyses: the chapter-7 block, fracture, rotation and structure analyses and
the strain analysis (``analysis.strain``) composed on one sheared run (pure functions of the
run's arrays and tables, model units, degrees, clockwise rotation positive).

Bulk deformation from the walls (time series ``left_pos, right_pos, bottom_pos, top_pos,
top_shear_pos, bottom_shear_pos``; :func:`bulk_deformation`): shear strain
``gamma = (D - D0) / H0`` with D the top-minus-bottom x offset of the shear walls (the thesis's
2 shift / height), extension ``(W - W0) / W0`` of the side-wall gap, and the deformation gradient
``F = [[W / W0, gamma], [0, H / H0]]`` (homogeneous sub-simple shear; simple shear:
``[[1, gamma], [0, 1]]``).

Strain analysis (thesis 8.2.2, :func:`strain_series`), per snapshot:

- ``lambda_m`` (eq 8-5): quadratic elongation of the model along the layer: ``|F u|^2`` for the
  initial layer direction u (the model's length measured along the layer; in simple shear the
  side-wall gap does not change, so the model's horizontal length cannot be the thesis's l_m);
- ``lambda_b`` (eq 8-4): ``((sum l_i + s) / l_b)^2`` with the blocks of the snapshot
  (:func:`analysis.blocks.find_blocks`, layer tag 1, >= ``min_size`` discs) measured along the
  layer's current bulk direction ``F u``, s the total positive separation
  (:func:`analysis.strain.total_separation`) and l_b the layer's initial extent along u (radii
  included);
- ``delta = (lambda_m - lambda_b) / lambda_b`` (eq 8-6).

Run summary (:func:`run_summary`): final blocks (lengths, separations, necks), the final blocks'
rigid rotation since the first snapshot (``analysis.rotation``), sign consistency, structure
type (``analysis.structure``), fracture traces and their angle to the layer
(``analysis.fractures``), first fracture (shear strain and extension at the
``first_fracture_bonds``-th broken bond), bonds left, folding (:func:`centre_line_deviation`)
and the strain-analysis values at the end and at the peak of delta.
"""

from __future__ import annotations

import numpy as np
import pandas as pd

from analysis.blocks import find_blocks, neck_thickness, separations, thickness_profile
from analysis.fractures import broken_count_at, fracture_traces, layer_events, mean_angle
from analysis.geometry import extent_along, unit
from analysis.rotation import final_block_rotations
from analysis.strain import departure_factor, lambda_layer, total_separation
from analysis.structure import classify_structure

LAYER_TAG = 1
STRAIN_COLUMNS = ["step", "gamma", "extension", "lambda_m", "lambda_b", "delta", "n_blocks",
                  "total_separation", "layer_angle_now_deg"]


def bulk_deformation(ts: pd.DataFrame) -> pd.DataFrame:
    """``step, time, gamma, extension, F_xx, F_xy, F_yy`` per record (module doc)."""
    w = (ts["right_pos"] - ts["left_pos"]).to_numpy(dtype=float)
    h = (ts["top_pos"] - ts["bottom_pos"]).to_numpy(dtype=float)
    if {"top_shear_pos", "bottom_shear_pos"} <= set(ts.columns):
        d = (ts["top_shear_pos"] - ts["bottom_shear_pos"]).to_numpy(dtype=float)
    else:
        d = np.zeros(len(ts))
    gamma = (d - d[0]) / h[0]
    return pd.DataFrame({"step": ts["step"].to_numpy(), "time": ts["time"].to_numpy(),
                         "gamma": gamma, "extension": (w - w[0]) / w[0], "F_xx": w / w[0],
                         "F_xy": gamma, "F_yy": h / h[0]})


def at_steps(bulk: pd.DataFrame, steps) -> pd.DataFrame:
    """Rows of ``bulk`` at the given steps (nearest record)."""
    s = bulk["step"].to_numpy()
    k = np.clip(np.searchsorted(s, np.asarray(steps)), 0, len(s) - 1)
    k0 = np.clip(k - 1, 0, len(s) - 1)
    k = np.where(np.abs(s[k0] - np.asarray(steps)) < np.abs(s[k] - np.asarray(steps)), k0, k)
    return bulk.iloc[k].reset_index(drop=True)


def model_stretch(F_xx, F_xy, F_yy, angle_deg: float):
    """``(lambda_m, current direction in deg)`` of the material line of direction
    ``angle_deg`` under ``F = [[F_xx, F_xy], [0, F_yy]]``."""
    u = unit(angle_deg)
    fx = np.asarray(F_xx, float) * u[0] + np.asarray(F_xy, float) * u[1]
    fy = np.asarray(F_yy, float) * u[1]
    return fx * fx + fy * fy, np.degrees(np.arctan2(fy, fx))


def initial_layer_length(snapshot: dict, layer_angle_deg: float) -> float:
    """Extent of the layer discs along the layer direction, radii included."""
    lay = np.asarray(snapshot["tag"]) == LAYER_TAG
    lo, hi = extent_along(np.asarray(snapshot["pos"])[lay], layer_angle_deg,
                          np.asarray(snapshot["radius"])[lay])
    return hi - lo


def snapshot_blocks(snap: dict, angle_deg: float, min_size: int = 5):
    """``(labels, blocks)`` of a snapshot along the direction ``angle_deg``."""
    return find_blocks(snap["ids"], np.asarray(snap["pos"])[:, :2], snap["radius"], snap["tag"],
                       snap["bonds"], LAYER_TAG, layer_angle_deg=angle_deg, min_size=min_size)


def strain_series(snapshots, bulk: pd.DataFrame, layer_angle_deg: float,
                  min_size: int = 5) -> pd.DataFrame:
    """Strain analysis per snapshot (module doc), columns :data:`STRAIN_COLUMNS`. The first
    snapshot (before the bonding step: no bonds) defines l_b; snapshots without blocks have
    NaN lambda_b."""
    lb0 = initial_layer_length(snapshots[0], layer_angle_deg)
    b = at_steps(bulk, [s["step"] for s in snapshots])
    lam_m, now = model_stretch(b["F_xx"], b["F_xy"], b["F_yy"], layer_angle_deg)
    rows = []
    for k, sn in enumerate(snapshots):
        _, blocks = snapshot_blocks(sn, float(now[k]), min_size)
        if len(blocks):
            gaps = separations(blocks)
            lam_b = lambda_layer(blocks["length"], gaps, lb0)
            sep = total_separation(gaps)
        else:
            lam_b, sep = float("nan"), float("nan")
        rows.append({"step": int(sn["step"]), "gamma": float(b["gamma"].iloc[k]),
                     "extension": float(b["extension"].iloc[k]), "lambda_m": float(lam_m[k]),
                     "lambda_b": lam_b, "delta": float(departure_factor(lam_m[k], lam_b)),
                     "n_blocks": int(len(blocks)), "total_separation": sep,
                     "layer_angle_now_deg": float(now[k])})
    return pd.DataFrame(rows, columns=STRAIN_COLUMNS)


def centre_line_deviation(pos, radius, angle_deg: float, thickness: float,
                          margin: float = 0.0) -> float:
    """How far the layer's centre line departs from a straight line (folding), in layer
    thicknesses: the layer discs binned along ``angle_deg`` in bins one ``thickness`` long
    (``margin`` skipped at each end), the mean cross-layer coordinate per bin, and the largest
    distance of those means from their least-squares line divided by ``thickness``. A straight
    layer gives ~0 (its discs' scatter averages out), a fold of amplitude A about A / t."""
    p = np.asarray(pos, float)[:, :2]
    s_, n_ = p @ unit(angle_deg), p @ unit(angle_deg + 90.0)
    lo, hi = s_.min() + margin, s_.max() - margin
    edges = np.arange(lo, hi + 1e-12, thickness)
    k = np.digitize(s_, edges) - 1
    c, m = [], []
    for b in range(len(edges) - 1):
        sel = k == b
        if sel.sum() >= 3:
            c.append(0.5 * (edges[b] + edges[b + 1]))
            m.append(float(n_[sel].mean()))
    if len(c) < 3:
        return float("nan")
    c, m = np.asarray(c), np.asarray(m)
    fit = np.polyval(np.polyfit(c, m, 1), c)
    return float(np.abs(m - fit).max() / thickness)


def rises_then_falls(x, y, min_rise: float = 0.0) -> dict:
    """Whether ``y(x)`` rises to an interior maximum and falls after it: ``peak_x``,
    ``rise = y_peak - y_first``, ``fall = y_peak - y_last`` and ``shape`` ('rise-fall' when both
    exceed ``min_rise``, else 'rising', 'falling' or 'flat'). NaNs dropped."""
    x = np.asarray(x, float)
    y = np.asarray(y, float)
    ok = np.isfinite(x) & np.isfinite(y)
    x, y = x[ok], y[ok]
    if len(y) < 3:
        return {"peak_x": float("nan"), "rise": float("nan"), "fall": float("nan"),
                "shape": "flat"}
    order = np.argsort(x, kind="stable")
    x, y = x[order], y[order]
    k = int(np.argmax(y))
    rise, fall = float(y[k] - y[0]), float(y[k] - y[-1])
    shape = ("rise-fall" if rise > min_rise and fall > min_rise else
             "rising" if rise > min_rise else "falling" if fall > min_rise else "flat")
    return {"peak_x": float(x[k]), "rise": rise, "fall": fall, "shape": shape}


def run_summary(spec: dict, ts: pd.DataFrame, events: pd.DataFrame, snapshots: list,
                layer_angle_deg: float, min_size: int = 5, rot_tol: float = 0.5,
                first_fracture_bonds: int = 5):
    """``(summary, blocks, rotation, strain)`` of one layer run (see module doc)."""
    g = spec["geometry"]
    last = snapshots[-1]
    rad = np.asarray(last["radius"])
    pos = np.asarray(last["pos"])[:, :2]
    layer = np.asarray(last["tag"]) == LAYER_TAG
    bulk = bulk_deformation(ts)
    strain = strain_series(snapshots, bulk, layer_angle_deg, min_size)
    now = float(strain["layer_angle_now_deg"].iloc[-1])
    lab, blocks = snapshot_blocks(last, now, min_size)
    necks = (neck_thickness(blocks, pos, rad, layer, layer_angle_deg=now)
             if len(blocks) > 1 else np.array([]))
    ids = np.asarray(last["ids"])
    sets = [ids[lab == k] for k in range(len(blocks))]
    rot, r_final, sizes, cons = final_block_rotations(snapshots, sets, layer_angle_deg, rot_tol)
    ev = layer_events(events, last["ids"], last["tag"], LAYER_TAG)
    if len(ev):
        _, traces = fracture_traces(ev, float(rad[layer].mean()), layer_angle_deg=now,
                                    sigma1_angle_deg=90.0)
    else:
        traces = pd.DataFrame(columns=["n_events", "angle_to_layer_deg",
                                       "angle_to_layer_normals_deg"])
    thick0 = float(g.get("thickness", np.nan))
    st, th = thickness_profile(pos[layer], rad[layer], now, spacing=0.5,
                               margin=2.0 * float(rad.max()))
    struct = classify_structure(
        len(blocks), thick0, necks,
        traces["angle_to_layer_deg"].to_numpy(float) if len(traces) else (),
        traces["n_events"].to_numpy(float) if len(traces) else None,
        r_final if len(r_final) else None, sizes if len(sizes) else None,
        min_thickness=float(th.min()) if len(th) else None)
    fold = centre_line_deviation(pos[layer], rad[layer], now, thick0,
                                 margin=2.0 * thick0) if np.isfinite(thick0) else np.nan
    n_broken = broken_count_at(ts["step"], ev["step"]) if len(ev) else np.zeros(len(ts))
    hit = np.flatnonzero(n_broken >= first_fracture_bonds)
    ff_gamma = float(bulk["gamma"].iloc[hit[0]]) if len(hit) else float("nan")
    ff_ext = float(bulk["extension"].iloc[hit[0]]) if len(hit) else float("nan")
    n0 = int((ts["n_bonds"] + ts["n_broken"]).max())
    lengths = blocks["length"].to_numpy(float) if len(blocks) else np.array([])
    gaps = separations(blocks) if len(blocks) > 1 else np.array([])
    dl = strain["delta"].to_numpy(float)
    peak = rises_then_falls(strain["lambda_m"], strain["delta"])
    m, ld = spec["material"], spec["loading"]
    summary = {
        "scene": spec["scene"], "variant": spec["variant"], "preset": spec["preset"],
        "seed": spec["seed"], "cohesion": m["cohesion"], "dip": g.get("dip", np.nan),
        "dip_direction": g.get("dip_direction", "left"), "thickness": thick0,
        "mode": ld.get("mode", "simple"), "layer_angle_deg": layer_angle_deg,
        "shear_velocity": ld.get("shear_velocity", np.nan),
        "shear_rate_applied": ld.get("applied", {}).get("shear_rate", np.nan),
        "strain_rate_applied": ld.get("applied", {}).get("strain_rate", np.nan),
        "final_gamma": float(bulk["gamma"].iloc[-1]),
        "final_extension": float(bulk["extension"].iloc[-1]),
        "n_bonds0": n0, "n_broken": int(len(ev)),
        "broken_fraction": float(len(ev) / n0) if n0 else np.nan,
        "n_traces": int(len(traces)),
        "mean_angle_to_layer_normals": mean_angle(traces, "angle_to_layer_normals_deg"),
        "n_blocks": int(len(blocks)),
        "block_length_mean": float(lengths.mean()) if len(lengths) else np.nan,
        "block_length_std": float(lengths.std(ddof=1)) if len(lengths) > 1 else np.nan,
        "block_length_max": float(lengths.max()) if len(lengths) else np.nan,
        "total_separation": total_separation(gaps),
        "structure": struct["type"], "structure_rule": struct.get("rule"),
        "necked_fraction": struct.get("necked_fraction"),
        "min_thickness_ratio": struct.get("min_thickness_ratio"),
        "centre_line_deviation": fold,
        "first_fracture_gamma": ff_gamma, "first_fracture_extension": ff_ext,
        "rotation_sign_fraction": float(cons["fraction"]),
        "rotation_mean_sign": float(cons["mean_sign"]),
        "rotation_n_blocks": int(cons["n"]),
        "mean_rotation": (float(np.average(r_final, weights=sizes)) if len(r_final) else np.nan),
        "mean_abs_rotation": (float(np.average(np.abs(r_final), weights=sizes))
                              if len(r_final) else np.nan),
        "rotation_std_blocks": float(np.std(r_final, ddof=1)) if len(r_final) > 1 else np.nan,
        "lambda_m_final": float(strain["lambda_m"].iloc[-1]),
        "lambda_b_final": float(strain["lambda_b"].iloc[-1]),
        "delta_final": float(dl[-1]),
        "delta_max": float(np.nanmax(dl)) if np.isfinite(dl).any() else np.nan,
        "delta_shape": peak["shape"], "delta_peak_lambda_m": peak["peak_x"],
        "delta_rise": peak["rise"], "delta_fall": peak["fall"],
        "lambda_b_below_m_fraction": (float(np.mean(strain["lambda_b"] < strain["lambda_m"]))
                                      if np.isfinite(strain["lambda_b"]).any() else np.nan),
    }
    return summary, blocks, rot, strain
