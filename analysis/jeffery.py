"""Rotation of a rigid elongated inclusion in simple shear (Jeffery 1922; Willis 1977; Arbaret
et al. 2001; thesis eqs 8-8 .. 8-11) and its comparison with measured block rotations (pure
functions, degrees, clockwise positive = the sense dextral shear turns a block).

Axial ratio ``R = length / width`` (>= 1); ``phi`` the clockwise angle of the long axis below the
shear direction. Rate per unit shear strain:
``dphi / dgamma = (R^2 sin^2 phi + cos^2 phi) / (R^2 + 1)`` (slowest parallel to the shear);
its solution from ``phi0``: ``tan phi = tan(psi0 + gamma R / (R^2 + 1)) / R`` with
``tan psi0 = R tan phi0`` (eq 8-9 with ``sqrt(1 - K^2) = 2 R / (R^2 + 1)``,
``K = (R^2 - 1) / (R^2 + 1)``, eq 8-10), continued through +-90 deg (the orbit is periodic).
From phi0 = 0 (the thesis's set-up, eq 8-11 as we read it):
``phi = arctan(tan(gamma R / (R^2 + 1)) / R)``. A square (R = 1) turns at half the shear rate.
"""

from __future__ import annotations

import numpy as np
import pandas as pd

JEFFERY_COLUMNS = ["aspect_ratio", "gamma", "measured_deg", "jeffery_deg", "rel_error"]


def shape_factor(R) -> np.ndarray:
    """Willis's K = (R^2 - 1) / (R^2 + 1) (eq 8-10)."""
    R = np.asarray(R, dtype=float)
    return (R * R - 1.0) / (R * R + 1.0)


def jeffery_rate(phi_deg, R) -> np.ndarray:
    """dphi/dgamma (radians per unit shear strain) at orientation phi (deg, clockwise below
    the shear)."""
    p = np.radians(np.asarray(phi_deg, dtype=float))
    R = np.asarray(R, dtype=float)
    return (R * R * np.sin(p) ** 2 + np.cos(p) ** 2) / (R * R + 1.0)


def jeffery_angle_deg(gamma, R, phi0_deg: float = 0.0) -> np.ndarray:
    """Orientation (deg, clockwise) after shear strain ``gamma`` from ``phi0_deg``; continuous
    in gamma (no jump at 90 deg)."""
    g = np.asarray(gamma, dtype=float)
    R = np.asarray(R, dtype=float)
    p0 = np.radians(phi0_deg)
    psi0 = np.arctan2(R * np.sin(p0), np.cos(p0))
    psi = psi0 + g * R / (R * R + 1.0)
    return np.degrees(np.arctan2(np.sin(psi), R * np.cos(psi)))


def rotation_at(gamma, rotation_deg, gamma_target: float) -> float:
    """Measured rotation linearly interpolated at ``gamma_target`` (NaN outside the range)."""
    g = np.asarray(gamma, dtype=float)
    r = np.asarray(rotation_deg, dtype=float)
    ok = np.isfinite(g) & np.isfinite(r)
    g, r = g[ok], r[ok]
    if len(g) < 2 or not (g.min() <= gamma_target <= g.max()):
        return float("nan")
    order = np.argsort(g)
    return float(np.interp(gamma_target, g[order], r[order]))


def compare(aspect_ratio: float, gamma, rotation_deg, gammas=(0.1, 0.2, 0.3, 0.4, 0.5, 0.6,
                                                                 0.7)) -> pd.DataFrame:
    """Rows ``aspect_ratio, gamma, measured_deg, jeffery_deg, rel_error`` at the given shear
    strains (those inside the measured range): ``rel_error = (measured - jeffery) / jeffery``."""
    rows = []
    for gt in gammas:
        m = rotation_at(gamma, rotation_deg, gt)
        if not np.isfinite(m):
            continue
        j = float(jeffery_angle_deg(gt, aspect_ratio))
        rows.append({"aspect_ratio": float(aspect_ratio), "gamma": float(gt), "measured_deg": m,
                     "jeffery_deg": j, "rel_error": (m - j) / j if j != 0 else float("nan")})
    return pd.DataFrame(rows, columns=JEFFERY_COLUMNS)
