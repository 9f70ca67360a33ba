"""Stress-strain reduction of a wall-driven compression run (pure functions, model units).

2D: stress = wall force per unit out-of-plane length / sample width (force / length^... in model
units; discs have unit thickness). Strain = engineering strain of the wall gap, compression
positive: eps = (h0 - h) / h0 with h = top_pos - bottom_pos.
"""

from __future__ import annotations

import numpy as np
import pandas as pd


def stress_strain(
    ts: pd.DataFrame, width: float, top: str = "top", bottom: str = "bottom"
) -> pd.DataFrame:
    """Table ``step, time, strain, stress, n_broken`` from a run's time series.

    The stress is the mean of the two walls' reactions (they differ by inertia only): the top
    wall is pushed up (+y) by the sample, the bottom wall down.
    """
    gap = ts[f"{top}_pos"] - ts[f"{bottom}_pos"]
    h0 = float(gap.iloc[0])
    f = 0.5 * (ts[f"{top}_force"] - ts[f"{bottom}_force"])
    return pd.DataFrame(
        {
            "step": ts["step"],
            "time": ts["time"],
            "strain": (h0 - gap) / h0,
            "stress": f / width,
            "n_broken": ts["n_broken"],
        }
    )


def modulus_and_peak(ss: pd.DataFrame, fit_fraction: float = 0.3) -> dict:
    """Young's modulus from a least-squares line through the origin-side part of the curve
    (stress below ``fit_fraction`` of the peak, before the peak) and the peak stress/strain."""
    i_peak = int(np.argmax(ss["stress"].to_numpy()))
    peak = float(ss["stress"].iloc[i_peak])
    pre = ss.iloc[: i_peak + 1]
    sel = pre[(pre["stress"] > 0.05 * peak) & (pre["stress"] < fit_fraction * peak)]
    if len(sel) < 3:
        sel = pre[pre["stress"] > 0]
    if len(sel) >= 2:
        slope, icpt = np.polyfit(sel["strain"], sel["stress"], 1)
    else:
        slope = float("nan")
    return {
        "young_modulus": float(slope),
        "peak_stress": peak,
        "peak_strain": float(ss["strain"].iloc[i_peak]),
        "n_broken_final": int(ss["n_broken"].iloc[-1]),
    }
