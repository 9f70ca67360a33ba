"""Mohr diagrams from wall forces (pure functions, model units, 2D, compression positive).

Stresses: the time series records ``<wall>_force``, the normal component (along the wall's
axis) of the force the particles exert on the wall. A compressed sample pushes the right and
top walls towards +x/+y and the left and bottom walls towards -x/-y, so with compression
positive::

    sigma_xx = 0.5 (F_right - F_left) / height
    sigma_yy = 0.5 (F_top - F_bottom) / width

(the mean of the two opposite walls, which differ by inertia only; discs have unit out-of-plane
thickness; ``width``/``height`` are the current inner-face gaps). Wall forces carry no shear, so
the walls' axes are principal: sigma_1 = max, sigma_3 = min.

Envelope (Mohr-Coulomb with a tensile cut-off), parameters from the calibration table
(``results/calibration/materials.csv``) at the call site, never hard-coded here::

    tau = c + sigma tan(phi)    for sigma >= -T;   the vertical line sigma = -T (tension)

Failure of a circle (centre C, radius R): it touches the shear line when
``R >= R_s = c cos(phi) + C sin(phi)`` (distance of (C, 0) to the line) and the cut-off when
``R >= R_t = C + T``. Growing R at fixed C (or lowering sigma_3 at fixed sigma_1) the smaller of
the two is reached first: the predicted mode is ``tensile`` if ``R_t < R_s`` (low mean stress),
else ``shear``. When ``R_s <= R_t`` the tangent point lies on the valid part of the line
(sigma >= -T), so the test is exact for this envelope.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pandas as pd


@dataclass(frozen=True)
class MohrCoulomb:
    """``cohesion`` c, friction angle ``phi_deg`` (degrees), tensile strength ``tensile`` T >= 0
    (the cut-off is at sigma = -T), all in model stress units except phi."""

    cohesion: float
    phi_deg: float
    tensile: float

    def tau(self, sigma):
        """Envelope shear stress at normal stress sigma (NaN beyond the cut-off)."""
        s = np.asarray(sigma, dtype=float)
        t = self.cohesion + s * np.tan(np.radians(self.phi_deg))
        return np.where(s >= -self.tensile, t, np.nan)


def wall_stresses(f_left, f_right, f_bottom, f_top, width, height):
    """``(sigma_xx, sigma_yy)`` from wall normal forces (module doc), compression positive."""
    sxx = 0.5 * (np.asarray(f_right, float) - np.asarray(f_left, float)) / np.asarray(height)
    syy = 0.5 * (np.asarray(f_top, float) - np.asarray(f_bottom, float)) / np.asarray(width)
    return sxx, syy


def principal_stresses(sxx, syy, sxy=0.0):
    """``(sigma_1, sigma_3, theta1_deg)``: principal stresses (sigma_1 >= sigma_3, compression
    positive) and the direction of sigma_1, degrees anticlockwise from +x in (-90, 90]."""
    sxx, syy, sxy = (np.asarray(v, dtype=float) for v in (sxx, syy, sxy))
    c = 0.5 * (sxx + syy)
    r = np.hypot(0.5 * (sxx - syy), sxy)
    th = 0.5 * np.degrees(np.arctan2(2.0 * sxy, sxx - syy))
    th = np.where(th <= -90.0, th + 180.0, th)
    return c + r, c - r, th


def mohr_circle(s1, s3):
    """``(centre, radius)`` of the Mohr circle of sigma_1, sigma_3."""
    return 0.5 * (np.asarray(s1) + s3), 0.5 * (np.asarray(s1) - s3)


def circle_points(centre: float, radius: float, n: int = 181):
    """``(sigma, tau)`` of the upper half circle, for plotting."""
    a = np.linspace(0.0, np.pi, n)
    return centre + radius * np.cos(a), radius * np.sin(a)


def critical_radii(centre, env: MohrCoulomb):
    """``(R_shear, R_tensile)``: radii at which a circle of this centre touches the shear line
    and the tensile cut-off."""
    phi = np.radians(env.phi_deg)
    return env.cohesion * np.cos(phi) + np.asarray(centre) * np.sin(phi), np.asarray(centre) + (
        env.tensile
    )


def failure_check(centre: float, radius: float, env: MohrCoulomb) -> dict:
    """Does the circle touch/cross the envelope, and which failure does the envelope predict?

    Returns ``fails`` (R >= min(R_s, R_t)), ``mode`` (``tensile`` if R_t < R_s else ``shear``:
    the part of the envelope a growing circle meets first, reported even when it does not fail
    yet), ``shear_margin = R_s - R`` and ``tensile_margin = R_t - R`` (negative: crossing)."""
    rs, rt = (float(v) for v in critical_radii(centre, env))
    return {
        "fails": bool(radius >= min(rs, rt)),
        "mode": "tensile" if rt < rs else "shear",
        "shear_margin": rs - float(radius),
        "tensile_margin": rt - float(radius),
    }


def sigma3_at_failure(s1, env: MohrCoulomb):
    """``(sigma_3, mode)``: the sigma_3 at which a circle with this sigma_1 first touches the
    envelope when sigma_3 is lowered from sigma_1 (the thesis's Fig 7-11 construction: sigma_1
    measured, sigma_3 from the envelope). Shear: ``s3 = (s1 (1 - sin phi) - 2 c cos phi) /
    (1 + sin phi)``; tensile: ``s3 = -T``; the larger one is reached first."""
    phi = np.radians(env.phi_deg)
    s3_shear = (s1 * (1 - np.sin(phi)) - 2 * env.cohesion * np.cos(phi)) / (1 + np.sin(phi))
    s3_t = -env.tensile
    return (float(s3_shear), "shear") if s3_shear >= s3_t else (float(s3_t), "tensile")


def stresses_from_timeseries(
    ts: pd.DataFrame, left="left", right="right", bottom="bottom", top="top"
) -> pd.DataFrame:
    """Thin wrapper over a run's time series: ``step, time, width, height, sxx, syy, s1, s3,
    centre, radius`` (width/height from the walls' inner faces)."""
    width = ts[f"{right}_pos"] - ts[f"{left}_pos"]
    height = ts[f"{top}_pos"] - ts[f"{bottom}_pos"]
    sxx, syy = wall_stresses(
        ts[f"{left}_force"], ts[f"{right}_force"], ts[f"{bottom}_force"], ts[f"{top}_force"],
        width, height,
    )
    s1, s3, _ = principal_stresses(sxx, syy)
    c, r = mohr_circle(s1, s3)
    return pd.DataFrame(
        {"step": ts["step"], "time": ts["time"], "width": width, "height": height,
         "sxx": sxx, "syy": syy, "s1": s1, "s3": s3, "centre": c, "radius": r}
    )


def envelope_from_row(
    row, cohesion="cohesion", phi_deg="phi_deg", tensile="tensile"
) -> MohrCoulomb:
    """Envelope from one row of the calibration table (column names as arguments)."""
    return MohrCoulomb(float(row[cohesion]), float(row[phi_deg]), float(row[tensile]))
