"""Small 2D geometry helpers shared by the analyses (model units, angles in degrees).

Angle convention used throughout ``analysis/``: a *direction* is measured anticlockwise from
+x (the extension direction of the thesis's models) in degrees. An *axis* (a line without
sense: a fracture trace, a block's long axis, a layer) is an angle modulo 180; it is returned
in [0, 180) by :func:`axial_angle` and differences of axes in (-90, 90] by :func:`axial_diff`.
Rotations reported by ``analysis.rotation`` are clockwise positive (thesis plots).
"""

from __future__ import annotations

import numpy as np


def unit(angle_deg: float) -> np.ndarray:
    """Unit vector of a direction (degrees anticlockwise from +x)."""
    a = np.radians(angle_deg)
    return np.array([np.cos(a), np.sin(a)])


def axial_angle(angle_deg):
    """An axis angle folded into [0, 180)."""
    return np.mod(angle_deg, 180.0)


def axial_diff(a_deg, b_deg):
    """Signed difference ``a - b`` of two axes, in (-90, 90] (anticlockwise positive)."""
    d = np.mod(np.asarray(a_deg, dtype=float) - b_deg, 180.0)
    d = np.where(d > 90.0, d - 180.0, d)
    return d if np.ndim(d) else float(d)


def acute_angle(a_deg, b_deg):
    """Unsigned angle between two axes, in [0, 90]."""
    return np.abs(axial_diff(a_deg, b_deg))


def principal_axis(points: np.ndarray, weights: np.ndarray | None = None):
    """Principal (long) axis of a 2D point set by PCA of its (weighted) covariance.

    Returns ``(angle_deg, eig_major, eig_minor)``: the major axis angle in [0, 180) and the two
    eigenvalues of the covariance (variance along / across the axis, length^2). Fewer than two
    points give NaN.
    """
    p = np.asarray(points, dtype=float)[:, :2]
    if len(p) < 2:
        return float("nan"), float("nan"), float("nan")
    w = np.ones(len(p)) if weights is None else np.asarray(weights, dtype=float)
    c = np.average(p, axis=0, weights=w)
    d = p - c
    cov = (d * w[:, None]).T @ d / w.sum()
    vals, vecs = np.linalg.eigh(cov)
    v = vecs[:, 1]
    return float(axial_angle(np.degrees(np.arctan2(v[1], v[0])))), float(vals[1]), float(vals[0])


def extent_along(points: np.ndarray, direction_deg: float, radius=None) -> tuple[float, float]:
    """(min, max) of the projections of points on a direction; with ``radius`` the discs'
    edges (projection -/+ radius) are used."""
    s = np.asarray(points, dtype=float)[:, :2] @ unit(direction_deg)
    r = 0.0 if radius is None else np.asarray(radius, dtype=float)
    return float(np.min(s - r)), float(np.max(s + r))


def axial_mean(angles_deg, weights=None) -> tuple[float, float]:
    """Mean of axes (angles modulo 180) by doubling: ``(mean_deg in [0, 180), R)`` with R in
    [0, 1] the mean resultant length of the doubled angles (1: all parallel, 0: no preferred
    axis). NaN for no angles."""
    a = np.radians(2.0 * np.asarray(angles_deg, dtype=float))
    if a.size == 0:
        return float("nan"), float("nan")
    w = np.ones(a.size) if weights is None else np.asarray(weights, dtype=float)
    c, s = np.average(np.cos(a), weights=w), np.average(np.sin(a), weights=w)
    return float(axial_angle(0.5 * np.degrees(np.arctan2(s, c)))), float(np.hypot(c, s))
