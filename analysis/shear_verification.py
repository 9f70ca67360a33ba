"""Chapter-8 verification analyses of one run (thesis 8.4; pure functions, model units,
degrees): passive markers and the flow field of the homogeneous matrix, and the rigid block's
rotation, composed from ``analysis.markers``, ``analysis.flow``, ``analysis.rotation`` and the
wall kinematics of ``analysis.shear_boudinage.bulk_deformation``.

- :func:`marker_series`: per snapshot, the vertical and horizontal marker lines of the first
  snapshot in the interior (farther than ``margin`` x the height from either side wall, the
  thesis's "away from the side walls"; the bonded boundary rows excluded): the vertical
  markers' tilt ``atan(shear)`` (the change of each marker's slope since the first snapshot,
  ``analysis.markers``) against ``atan(gamma)`` of the walls (mean, spread, largest error),
  the internal shear strain (mean ``shear``), the horizontal markers' largest |angle| and
  rms straightness;
- :func:`flow_series`: per snapshot, the mean velocity gradient of the interior particles
  (``analysis.flow``) with its vorticity, Wk and apophyses, next to the gradient the walls
  impose at that record;
- :func:`linear_fit`: slope, intercept, R^2 and the largest residual of a series after the
  ramp ("strain linear in time");
- :func:`block_rotation`: the rigid rotation of the block (tag 1) vs the walls' gamma.
"""

from __future__ import annotations

import numpy as np
import pandas as pd

from analysis.flow import boundary_gradient, flow_quantities, interior_mask, particle_gradient
from analysis.markers import marker_angles, marker_sets
from analysis.rotation import fixed_set_rotation_series
from analysis.shear_boudinage import at_steps

ROW_TAG = 8


def _interior_region(box, margin: float, rmax: float):
    x0, x1, y0, y1 = box
    h = y1 - y0
    return (x0 + margin * h, x1 - margin * h, y0 + 2 * rmax, y1 - 2 * rmax)


def marker_series(snapshots, bulk: pd.DataFrame, box, spacing: float, margin: float = 0.5,
                  ) -> tuple[pd.DataFrame, pd.DataFrame]:
    """``(per_snapshot, last_markers)``: per snapshot ``step, gamma, expected_deg,
    vertical_mean_deg, vertical_std_deg, vertical_max_err_deg, vertical_n, horizontal_max_abs_deg,
    horizontal_rms_max, horizontal_rms0_max``; and the per-marker table of the last snapshot
    (both directions). ``box`` = the model's (x0, x1, y0, y1) at the start."""
    s0 = snapshots[0]
    p0 = np.asarray(s0["pos"])[:, :2]
    r = np.asarray(s0["radius"])
    keep = np.asarray(s0["tag"]) != ROW_TAG
    region = _interior_region(box, margin, float(r.max()))
    idx = np.flatnonzero(keep)
    vs = [(x, idx[k]) for x, k in marker_sets(p0[idx], r[idx], spacing, "vertical",
                                              box[0], region)]
    hs = [(y, idx[k]) for y, k in marker_sets(p0[idx], r[idx], spacing, "horizontal",
                                              box[2] + 0.5 * spacing, region)]
    b = at_steps(bulk, [s["step"] for s in snapshots])
    rows, last = [], None
    for k, sn in enumerate(snapshots):
        p = np.asarray(sn["pos"])[:, :2]
        va = marker_angles(p0, p, vs, "vertical")
        ha = marker_angles(p0, p, hs, "horizontal")
        g = float(b["gamma"].iloc[k])
        exp = float(np.degrees(np.arctan(g)))
        tilt = np.degrees(np.arctan(va["shear"].to_numpy(float)))
        rows.append({"step": int(sn["step"]), "time": float(sn.get("time", np.nan)),
                     "gamma": g, "expected_deg": exp,
                     "vertical_mean_deg": float(tilt.mean()),
                     "vertical_std_deg": float(tilt.std(ddof=1)) if len(tilt) > 1 else np.nan,
                     "vertical_max_err_deg": float(np.abs(tilt - exp).max()),
                     "vertical_raw_mean_deg": float(va["angle_deg"].mean()),
                     "vertical_n": int(len(va)),
                     "internal_gamma": float(va["shear"].mean()),
                     "horizontal_max_abs_deg": float(ha["angle_deg"].abs().max()),
                     "horizontal_rms_max": float(ha["rms"].max()),
                     "horizontal_rms0_max": float(ha["rms0"].max())})
        last = pd.concat([va, ha], ignore_index=True)
    return pd.DataFrame(rows), last


def flow_series(snapshots, ts: pd.DataFrame, box, margin: float = 0.5) -> pd.DataFrame:
    """Per snapshot (from the second): the interior particles' mean velocity gradient and its
    flow quantities (prefix ``p_``), and the walls' gradient at that record (prefix ``w_``)."""
    bg = boundary_gradient(ts)
    rows = []
    for sn in snapshots[1:]:
        p = np.asarray(sn["pos"])[:, :2]
        r = np.asarray(sn["radius"])
        x0, x1, y0, y1 = box
        h = y1 - y0
        m = interior_mask(p, box, margin * h, 2 * float(r.max()))
        m &= np.asarray(sn["tag"]) != ROW_TAG
        if m.sum() < 10:
            continue
        q = flow_quantities(particle_gradient(p, sn["vel"], m))
        w = at_steps(bg, [sn["step"]]).iloc[0]
        wq = flow_quantities([[w["L_xx"], w["L_xy"]], [0.0, w["L_yy"]]])
        rows.append({"step": int(sn["step"]), "n": int(m.sum()),
                     **{f"p_{k}": v for k, v in q.items()},
                     **{f"w_{k}": v for k, v in wq.items()}})
    return pd.DataFrame(rows)


def linear_fit(t, y, t_from: float = -np.inf) -> dict:
    """Least-squares line of y(t) for t >= t_from: ``slope, intercept, r2, max_residual``."""
    t = np.asarray(t, float)
    y = np.asarray(y, float)
    m = (t >= t_from) & np.isfinite(t) & np.isfinite(y)
    t, y = t[m], y[m]
    if len(t) < 3:
        return {"slope": np.nan, "intercept": np.nan, "r2": np.nan, "max_residual": np.nan}
    a, b = np.polyfit(t, y, 1)
    res = y - (a * t + b)
    ss = float(np.sum((y - y.mean()) ** 2))
    return {"slope": float(a), "intercept": float(b),
            "r2": float(1.0 - np.sum(res**2) / ss) if ss > 0 else np.nan,
            "max_residual": float(np.abs(res).max())}


def block_rotation(snapshots, bulk: pd.DataFrame) -> pd.DataFrame:
    """``step, gamma, rotation_deg`` of the block (tag 1 discs; rigid least-squares rotation
    since the first snapshot, clockwise positive)."""
    s0 = snapshots[0]
    ids = np.asarray(s0["ids"])[np.asarray(s0["tag"]) == 1]
    rot = fixed_set_rotation_series(snapshots, [ids], 0.0, method="rigid")
    b = at_steps(bulk, rot["step"].to_numpy())
    return pd.DataFrame({"step": rot["step"].to_numpy(), "gamma": b["gamma"].to_numpy(),
                         "rotation_deg": rot["rotation_deg"].to_numpy()})
