"""Passive marker lines (thesis ch. 8.4, Figs 8-7, 8-10): the discs crossed by straight lines in
the initial state, followed to a later state (pure functions, model units, degrees).

- A **marker line** is the set of discs whose centre lies within its own radius of the line
  ``x = x_k`` (vertical) or ``y = y_k`` (horizontal) in the first state, ``x_k = origin + k
  spacing`` (:func:`marker_sets`), optionally only the discs inside a region (e.g. away from the
  side walls).
- Its **angle** in a later state is the least-squares line through the same discs' centres:
  for a vertical marker ``x = a + b y`` and the tilt from vertical ``alpha = atan(b)``, positive
  when the top has moved to the right (clockwise, the sense of dextral shear: simple shear
  gives ``tan(alpha) = gamma``, thesis eq 8-7); for a horizontal marker ``y = a + b x`` and the
  angle ``atan(b)`` from horizontal, anticlockwise positive.
- ``shear`` = ``tan(angle) - tan(angle0)``: the change of the marker's slope since the first
  state (its discs scatter about the line by up to a radius, so a marker starts with a small
  slope of its own, ``angle0``): for a vertical marker under simple shear gamma it is exactly
  gamma (x' = x + gamma y adds gamma to the slope dx/dy), the internal shear strain.
- **Straightness**: the rms distance of the discs from that fitted line (``rms``), and the
  largest one (``max_dev``); an initially straight marker has rms ~ its discs' spread about the
  line at the start (about half a mean radius), which is reported as ``rms0``.
"""

from __future__ import annotations

import numpy as np
import pandas as pd

MARKER_COLUMNS = ["marker", "direction", "position", "n", "angle0_deg", "angle_deg", "tan_angle",
                  "shear", "rms", "rms0", "max_dev"]


def marker_sets(pos, radius, spacing: float, direction: str = "vertical", origin: float = 0.0,
                region=None, min_discs: int = 3) -> list[tuple[float, np.ndarray]]:
    """``[(line position, row indices), ...]`` of the discs crossed by each marker line in the
    state ``pos`` (first snapshot); ``region`` = (x0, x1, y0, y1) keeps the discs inside it and
    the lines that cross it; lines with fewer than ``min_discs`` discs are dropped."""
    if direction not in ("vertical", "horizontal"):
        raise ValueError(f"direction must be vertical or horizontal, got {direction!r}")
    p = np.asarray(pos, dtype=float)[:, :2]
    r = np.asarray(radius, dtype=float)
    c = p[:, 0] if direction == "vertical" else p[:, 1]
    inside = np.ones(len(p), bool)
    if region is not None:
        x0, x1, y0, y1 = region
        inside = (p[:, 0] >= x0) & (p[:, 0] <= x1) & (p[:, 1] >= y0) & (p[:, 1] <= y1)
    lo, hi = c[inside].min(), c[inside].max()
    k0, k1 = int(np.ceil((lo - origin) / spacing)), int(np.floor((hi - origin) / spacing))
    out = []
    for k in range(k0, k1 + 1):
        x = origin + k * spacing
        rows = np.flatnonzero(inside & (np.abs(c - x) <= r))
        if len(rows) >= min_discs:
            out.append((float(x), rows))
    return out


def line_angle(points, direction: str = "vertical") -> tuple[float, float, float]:
    """``(angle_deg, rms, max_dev)`` of the least-squares line through ``points`` (see module
    doc for the angle convention); distances are perpendicular to the fitted line."""
    p = np.asarray(points, dtype=float)[:, :2]
    u, v = (p[:, 1], p[:, 0]) if direction == "vertical" else (p[:, 0], p[:, 1])
    b, a = np.polyfit(u, v, 1)
    d = (v - (a + b * u)) / np.sqrt(1.0 + b * b)
    return float(np.degrees(np.arctan(b))), float(np.sqrt(np.mean(d * d))), float(np.abs(d).max())


def marker_angles(pos0, pos, sets, direction: str = "vertical") -> pd.DataFrame:
    """One row per marker of ``sets`` (:func:`marker_sets` on ``pos0``): its angle, tangent and
    straightness in the state ``pos`` (rows matched to ``pos0``'s), columns
    :data:`MARKER_COLUMNS`."""
    p0 = np.asarray(pos0, dtype=float)[:, :2]
    p1 = np.asarray(pos, dtype=float)[:, :2]
    rows = []
    for k, (x, idx) in enumerate(sets):
        ang0, rms0, _ = line_angle(p0[idx], direction)
        ang, rms, dev = line_angle(p1[idx], direction)
        tan = float(np.tan(np.radians(ang)))
        rows.append({"marker": k, "direction": direction, "position": x, "n": len(idx),
                     "angle0_deg": ang0, "angle_deg": ang, "tan_angle": tan,
                     "shear": tan - float(np.tan(np.radians(ang0))), "rms": rms, "rms0": rms0,
                     "max_dev": dev})
    return pd.DataFrame(rows, columns=MARKER_COLUMNS)


def expected_tilt_deg(gamma) -> np.ndarray:
    """Tilt of an initially vertical material line under simple shear gamma: atan(gamma)."""
    return np.degrees(np.arctan(np.asarray(gamma, dtype=float)))
