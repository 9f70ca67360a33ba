"""Judging a thesis claim against runs with seed scatter (pure functions).

A comparative claim ("A < B", "grows with X") passes only where each difference it relies on
exceeds ``k`` (default 2) combined standard errors of the seeds' scatter; otherwise it is *not
resolved* (pass False, said so in the measured text). Standard error of a group mean: sample
standard deviation (ddof 1) / sqrt(n); a single run has no scatter estimate, so a comparison
that needs one is not resolved.
"""

from __future__ import annotations

import numpy as np


def finite(values) -> np.ndarray:
    v = np.asarray(values, float)
    return v[np.isfinite(v)]


def mean_sd(values) -> str:
    """``"mean +/- sd (n=N)"`` of the finite values (``"nan"`` when there are none)."""
    x = finite(values)
    if not len(x):
        return "nan"
    return f"{x.mean():.3g} +/- {x.std(ddof=1) if len(x) > 1 else 0:.2g} (n={len(x)})"


def mean_se(values) -> tuple[float, float]:
    """Mean and standard error of the finite values (NaN, NaN when none; SE NaN for one)."""
    x = finite(values)
    if not len(x):
        return float("nan"), float("nan")
    se = float(x.std(ddof=1) / np.sqrt(len(x))) if len(x) > 1 else float("nan")
    return float(x.mean()), se


def resolved_step(a, b, k: float = 2.0, never_as_inf: bool = False) -> tuple[float, bool]:
    """``(mean(b) - mean(a), resolved)``: resolved when |difference| > k combined standard
    errors. With ``never_as_inf`` a group whose every value is NaN ("never happened", e.g. a
    layer that never fractured) counts as +infinity: above any finite group (resolved), and not
    resolved against another such group."""
    ma, sa = mean_se(a)
    mb, sb = mean_se(b)
    if never_as_inf:
        ia, ib = not len(finite(a)) and len(a) > 0, not len(finite(b)) and len(b) > 0
        if ia or ib:
            if ia and ib:
                return float("nan"), False
            return (float("-inf") if ia else float("inf")), True
    d = mb - ma
    se = float(np.hypot(sa, sb))
    return float(d), bool(np.isfinite(d) and np.isfinite(se) and abs(d) > k * se)


def resolved_trend(groups, increasing: bool = True, k: float = 2.0,
                   never_as_inf: bool = False) -> tuple[bool, str]:
    """Whether the ordered groups (a list of value arrays, e.g. seeds per cohesion) step
    strictly in one direction, every consecutive step resolved (> k SE). Groups with no finite
    value are skipped unless ``never_as_inf`` (see :func:`resolved_step`). Returns
    ``(passes, note)``; the note names each unresolved or reversed step."""
    gs = [np.asarray(g, float) for g in groups]
    if not never_as_inf:
        gs = [g for g in gs if len(finite(g))]
    if len(gs) < 2:
        return False, "fewer than two groups with values"
    notes, ok = [], True
    for i in range(len(gs) - 1):
        d, res = resolved_step(gs[i], gs[i + 1], k, never_as_inf)
        good = (d > 0) if increasing else (d < 0)
        if not (good and res):
            ok = False
            notes.append(f"step {i + 1}->{i + 2}: {d:+.3g} "
                         + ("not resolved" if good or not res else "reversed"))
    return ok, "; ".join(notes) if notes else f"every step resolved (> {k:g} SE)"


def resolved_sign(values, negative: bool = True, k: float = 2.0) -> tuple[bool, str]:
    """Whether the mean is below (``negative``) or above zero by more than k standard errors."""
    m, se = mean_se(values)
    res = bool(np.isfinite(m) and np.isfinite(se) and abs(m) > k * se)
    good = (m < 0) if negative else (m > 0)
    return bool(res and good), ("resolved" if res else f"not resolved (|mean| <= {k:g} SE)")
