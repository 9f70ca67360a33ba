"""Chapter-8 strain analysis (thesis eqs 8-2 .. 8-6; pure functions, model units).

- Quadratic elongation of the boudinaged layer (8-4): ``lambda_b = (l_b' / l_b)^2`` with
  ``l_b' = sum_i l_i + s``: the block lengths along the layer plus the total separation between
  neighbouring blocks (by default only positive gaps count, see :func:`total_separation`), and
  ``l_b`` the initial layer length.
- Quadratic elongation of the model (8-5): ``lambda_m = (l_m' / l_m)^2`` (current and initial
  model length along the extension direction, e.g. the side-wall gap).
- Departure factor (8-6, Mandal et al. 2007): ``delta = (lambda_m - lambda_b) / lambda_b``;
  0 when the layer stretched as much as the model, > 0 when the layer lags behind.
- Kinematic vorticity number (8-2): ``Wk = w / sqrt(2 (e_1^2 + e_2^2 + e_3^2))`` with
  ``w = |curl v|`` and ``e_i`` the principal strain rates (eigenvalues of the symmetric part of
  the velocity gradient ``L_ij = d v_i / d x_j``). Wk = 0 for pure shear, 1 for simple shear.
  For ``L = [[e, g], [0, -e]]`` (pure shear rate e plus simple shear rate g, v_x = e x + g y)
  ``Wk = g / sqrt(4 e^2 + g^2)``, so Wk = 0.5 needs ``g / e = 2 / sqrt(3)`` (flow apophyses at
  60 degrees, ``Wk = cos 60``; eq 8-3).
"""

from __future__ import annotations

import numpy as np
import pandas as pd


def total_separation(gaps, clip: bool = True) -> float:
    """Sum of the gaps between neighbouring blocks; ``clip`` drops negative gaps (blocks whose
    projections overlap have no gap between them)."""
    g = np.asarray(gaps, dtype=float)
    return float(np.clip(g, 0.0, None).sum() if clip else g.sum())


def lambda_layer(block_lengths, gaps, initial_length: float, clip: bool = True) -> float:
    """``lambda_b = ((sum l_i + s) / l_b)^2`` (eq 8-4)."""
    lb = float(np.sum(block_lengths)) + total_separation(gaps, clip)
    return (lb / initial_length) ** 2


def lambda_model(length: float, initial_length: float) -> float:
    """``lambda_m = (l_m' / l_m)^2`` (eq 8-5)."""
    return (length / initial_length) ** 2


def departure_factor(lambda_m, lambda_b):
    """``delta = (lambda_m - lambda_b) / lambda_b`` (eq 8-6)."""
    return (np.asarray(lambda_m, dtype=float) - lambda_b) / lambda_b


def wall_extension(ts: pd.DataFrame, low: str = "left", high: str = "right") -> np.ndarray:
    """Engineering extension ``(w - w0) / w0`` of the gap between two walls' inner faces."""
    w = (ts[f"{high}_pos"] - ts[f"{low}_pos"]).to_numpy(dtype=float)
    return (w - w[0]) / w[0]


def kinematic_vorticity(L) -> float:
    """Kinematic vorticity number of a 2x2 or 3x3 velocity gradient ``L_ij = dv_i/dx_j``
    (eq 8-2); NaN for a rigid rotation or no flow (no stretching)."""
    L = np.asarray(L, dtype=float)
    if L.shape == (2, 2):
        L3 = np.zeros((3, 3))
        L3[:2, :2] = L
        L = L3
    W = 0.5 * (L - L.T)
    w = 2.0 * np.sqrt(W[0, 1] ** 2 + W[0, 2] ** 2 + W[1, 2] ** 2)  # |curl v|
    e = np.linalg.eigvalsh(0.5 * (L + L.T))
    den = np.sqrt(2.0 * np.sum(e**2))
    return float(w / den) if den > 0 else float("nan")


def velocity_gradient(pos: np.ndarray, vel: np.ndarray, weights=None) -> np.ndarray:
    """Least-squares uniform 2D velocity gradient: fit ``v = v0 + L x`` to particle centres and
    velocities (use a region away from the walls). Returns L (2, 2), ``L_ij = dv_i/dx_j``."""
    x = np.asarray(pos, dtype=float)[:, :2]
    v = np.asarray(vel, dtype=float)[:, :2]
    A = np.column_stack([np.ones(len(x)), x])
    if weights is not None:
        sw = np.sqrt(np.asarray(weights, dtype=float))[:, None]
        A, v = A * sw, v * sw
    coef, *_ = np.linalg.lstsq(A, v, rcond=None)
    return coef[1:].T
