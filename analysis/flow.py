"""Flow kinematics of a sheared model (thesis ch. 8.2.1, 8.4.2; pure functions, model units).

Velocity gradient ``L_ij = d v_i / d x_j`` (2D, x = shear direction, y = its normal):

- from the particles: the least-squares uniform gradient of the particle velocities over a region
  (:func:`analysis.strain.velocity_gradient`, the one implementation), normally the model's
  interior away from the walls (:func:`interior_mask`): the "mean velocity gradient over the
  interior";
- from the boundaries (:func:`boundary_gradient`): the rates the walls impose, from the time
  series: ``L_xx = dW/dt / W`` (side walls), ``L_yy = dH/dt / H`` (top/bottom walls),
  ``L_xy = d(x_top - x_bottom)/dt / H`` (shear walls), ``L_yx = 0``.

Quantities of a gradient (:func:`flow_quantities`):

- vorticity ``w = dv_y/dx - dv_x/dy`` (z-component of curl v; anticlockwise positive, so
  dextral simple shear ``v_x = g y`` has ``w = -g``);
- kinematic vorticity number ``Wk = |w| / sqrt(2 (e_1^2 + e_2^2 + e_3^2))`` (eq 8-2,
  :func:`analysis.strain.kinematic_vorticity`);
- flow apophyses: the eigenvectors of L (real when Wk <= 1), as axes in [0, 180) from +x, and
  the acute angle between them, whose cosine is Wk (eq 8-3; 90 deg pure shear, 0 simple shear).

:func:`wk_readings`: the thesis gives a sub-simple shear by a "strain rate" and a "shear strain
rate" without defining them; the Wk of each reading of the two numbers (which is the
pure-shear stretching rate e of ``L = [[e, g], [0, -e]]``, which is the shear rate g), so that
none is chosen silently.
"""

from __future__ import annotations

import numpy as np
import pandas as pd

from analysis.strain import kinematic_vorticity, velocity_gradient


def interior_mask(pos, box, margin_x: float, margin_y: float) -> np.ndarray:
    """Particles farther than ``margin_x`` from the side walls and ``margin_y`` from the
    top/bottom walls of ``box`` = (x0, x1, y0, y1)."""
    p = np.asarray(pos, dtype=float)[:, :2]
    x0, x1, y0, y1 = box
    return ((p[:, 0] > x0 + margin_x) & (p[:, 0] < x1 - margin_x)
            & (p[:, 1] > y0 + margin_y) & (p[:, 1] < y1 - margin_y))


def vorticity(L) -> float:
    """``dv_y/dx - dv_x/dy`` of a 2x2 gradient (anticlockwise positive)."""
    L = np.asarray(L, dtype=float)
    return float(L[1, 0] - L[0, 1])


def apophyses(L) -> tuple[float, float, float]:
    """``(axis_1_deg, axis_2_deg, angle_deg)``: the two flow apophyses (eigenvectors of the
    2x2 gradient L, axes in [0, 180) anticlockwise from +x; the one of the larger eigenvalue
    first) and the acute angle between them. NaN when the eigenvalues are complex
    (Wk > 1, no apophyses) or L has no stretching."""
    L = np.asarray(L, dtype=float)[:2, :2]
    vals, vecs = np.linalg.eig(L)
    if np.iscomplexobj(vals) and np.abs(vals.imag).max() > 1e-12 * max(np.abs(L).max(), 1e-300):
        return float("nan"), float("nan"), float("nan")
    vals, vecs = vals.real, vecs.real
    order = np.argsort(-vals)
    a = [float(np.mod(np.degrees(np.arctan2(vecs[1, k], vecs[0, k])), 180.0)) for k in order]
    c = abs(float(vecs[:, 0] @ vecs[:, 1])) / float(np.prod(np.linalg.norm(vecs, axis=0)))
    return a[0], a[1], float(np.degrees(np.arccos(np.clip(c, 0.0, 1.0))))


def flow_quantities(L) -> dict:
    """``L_xx, L_xy, L_yx, L_yy, vorticity, wk, apophysis_1_deg, apophysis_2_deg,
    apophyses_angle_deg, wk_from_apophyses`` (cos of the angle) of a 2x2 gradient."""
    L = np.asarray(L, dtype=float)[:2, :2]
    a1, a2, ang = apophyses(L)
    return {"L_xx": float(L[0, 0]), "L_xy": float(L[0, 1]), "L_yx": float(L[1, 0]),
            "L_yy": float(L[1, 1]), "vorticity": vorticity(L), "wk": kinematic_vorticity(L),
            "apophysis_1_deg": a1, "apophysis_2_deg": a2, "apophyses_angle_deg": ang,
            "wk_from_apophyses": float(np.cos(np.radians(ang)))}


def particle_gradient(pos, vel, mask=None) -> np.ndarray:
    """Mean velocity gradient of the particles in ``mask`` (all if None): least-squares fit."""
    p = np.asarray(pos, dtype=float)[:, :2]
    v = np.asarray(vel, dtype=float)[:, :2]
    m = np.ones(len(p), bool) if mask is None else np.asarray(mask, bool)
    return velocity_gradient(p[m], v[m])


def boundary_gradient(ts: pd.DataFrame) -> pd.DataFrame:
    """Per record (central differences of the wall positions over time): ``step, time,
    L_xx, L_xy, L_yy`` the walls impose (columns ``left_pos, right_pos, bottom_pos, top_pos``
    and, for shear, ``top_shear_pos, bottom_shear_pos``; a missing pair gives 0)."""
    t = ts["time"].to_numpy(dtype=float)
    w = (ts["right_pos"] - ts["left_pos"]).to_numpy(dtype=float)
    h = (ts["top_pos"] - ts["bottom_pos"]).to_numpy(dtype=float)
    if {"top_shear_pos", "bottom_shear_pos"} <= set(ts.columns):
        s = (ts["top_shear_pos"] - ts["bottom_shear_pos"]).to_numpy(dtype=float)
    else:
        s = np.zeros(len(ts))
    out = pd.DataFrame({"step": ts["step"].to_numpy(), "time": t})
    if len(ts) < 2:
        out["L_xx"] = out["L_xy"] = out["L_yy"] = np.nan
        return out
    out["L_xx"] = np.gradient(w, t) / w
    out["L_xy"] = np.gradient(s, t) / h
    out["L_yy"] = np.gradient(h, t) / h
    return out


def wk_of_rates(e: float, g: float) -> float:
    """Wk of ``L = [[e, g], [0, -e]]`` (isochoric pure shear e plus simple shear g):
    ``|g| / sqrt(4 e^2 + g^2)``."""
    return kinematic_vorticity([[e, g], [0.0, -e]])


def wk_readings(strain_rate: float, shear_rate: float) -> pd.DataFrame:
    """Wk and apophyses angle under each reading of a stated ("strain rate", "shear strain
    rate") pair: which number is the pure-shear part, and whether the strain rate is the
    principal stretching rate e (= e_xx) or the difference e_xx - e_yy = 2 e. Columns
    ``reading, e, g, wk, apophyses_angle_deg``."""
    cases = [
        ("strain rate = e_xx, shear rate = g", strain_rate, shear_rate),
        ("strain rate = e_xx - e_yy, shear rate = g", 0.5 * strain_rate, shear_rate),
        ("swapped: shear rate = e_xx, strain rate = g", shear_rate, strain_rate),
        ("swapped: shear rate = e_xx - e_yy, strain rate = g", 0.5 * shear_rate, strain_rate),
    ]
    rows = []
    for name, e, g in cases:
        wk = wk_of_rates(e, g)
        rows.append({"reading": name, "e": e, "g": g, "wk": wk,
                     "apophyses_angle_deg": float(np.degrees(np.arccos(wk)))})
    return pd.DataFrame(rows)
