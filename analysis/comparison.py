"""Chapter 9's comparisons across chapters (pure functions on the per-run tables).

- :func:`shape_shares`: per run, the share of its boudin blocks in each shape class
  (``analysis.block_shape``); runs without two blocks or more have no boudins and are left out;
- :func:`most_common`: whether one class is the most common over the runs, resolved from the
  run-to-run scatter (mean share difference to the next class > 2 standard errors);
- :func:`pinch_and_swell_cohesion`: the highest cohesion whose runs are pinch-and-swell by
  majority (the thesis: ~0.01 in pure shear, ~0.003 in simple shear).
"""

from __future__ import annotations

import numpy as np
import pandas as pd

from analysis.claims import mean_se

SHAPES = ("blocky", "lensoidal", "irregular")
PINCH = "pinch-and-swell"


def shape_shares(shapes: pd.DataFrame, min_blocks: int = 2) -> pd.DataFrame:
    """One row per run (``run`` column of ``shapes``, one row per block with ``shape``) with at
    least ``min_blocks`` classified blocks: ``run, n_blocks`` and the share of each class."""
    rows = []
    for run, g in shapes.groupby("run", sort=False):
        if len(g) < min_blocks:
            continue
        counts = g["shape"].value_counts()
        rows.append({"run": run, "n_blocks": len(g),
                     **{s: float(counts.get(s, 0)) / len(g) for s in SHAPES}})
    return pd.DataFrame(rows, columns=["run", "n_blocks", *SHAPES])


def most_common(shares: pd.DataFrame, shape: str, k: float = 2.0) -> dict:
    """``shape``'s mean share over the runs, the next class's, and whether ``shape`` leads by
    more than ``k`` standard errors of the per-run difference (``resolved``) or at all."""
    if len(shares) == 0:
        return {"mean": np.nan, "next": "", "next_mean": np.nan, "leads": False,
                "resolved": False, "n_runs": 0}
    means = {s: float(shares[s].mean()) for s in SHAPES}
    other = max((s for s in SHAPES if s != shape), key=lambda s: means[s])
    d, se = mean_se(shares[shape] - shares[other])
    return {"mean": means[shape], "next": other, "next_mean": means[other],
            "leads": bool(d > 0), "resolved": bool(d > k * se) if np.isfinite(se) else False,
            "n_runs": int(len(shares))}


def pinch_and_swell_cohesion(runs: pd.DataFrame) -> tuple[float, str]:
    """``(cohesion, detail)``: the highest ``cohesion`` at which most runs' ``structure`` is
    pinch-and-swell (NaN if none), and per cohesion the structures seen."""
    detail, best = [], np.nan
    for c, g in runs.groupby("cohesion", sort=True):
        counts = g["structure"].value_counts()
        detail.append(f"c={c:g}: " + ", ".join(f"{s} x{n}" for s, n in counts.items()))
        if counts.get(PINCH, 0) * 2 > len(g):
            best = float(c)
    return best, "; ".join(detail)
