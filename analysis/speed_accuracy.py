"""The speed-accuracy trade of a scene family: each fidelity level's error beside its cost, and the
cheapest level that stays within the family's tolerance.

A *level* is one way of running the same question at another cost (a resolution, a loading
rate, a preset's size). Its error is measured against an exact reference where the family has
one (an analytical solution, the applied viscosity) and otherwise against the family's finest
level (self-convergence: that level's own error is then unknown, not zero, and it is never
recommended on this evidence alone). Costs are core-seconds (wall seconds x threads of the run).
"""

from __future__ import annotations

import math

import pandas as pd

COLUMNS = ["family", "study", "level", "n_particles", "steps", "core_s", "metric", "value",
           "reference", "reference_kind", "rel_error", "se_rel", "tolerance", "within"]
SUMMARY_COLUMNS = ["family", "study", "recommended", "recommended_core_s", "max_rel_error",
                   "tolerance", "finest", "finest_core_s", "cost_ratio", "advice"]
EXACT = "exact"
FINEST = "finest level"


def _work(lv) -> tuple:
    """What makes a level finer: particle-steps (particles where steps are not given), then
    cost; measured wall time alone is not (a loaded machine reorders it)."""
    return (lv["n_particles"] * max(int(lv["steps"]), 1), lv["core_s"])


def level_rows(family: str, study: str, levels: list[dict], metrics: dict[str, float],
               references: dict[str, float] | None = None,
               errors: tuple[str, ...] = ()) -> pd.DataFrame:
    """Rows of :data:`COLUMNS` for one study. ``levels``: dicts with ``level``,
    ``n_particles``, ``steps``, ``core_s``, a value per metric name and optionally its standard
    error (``<metric>_se``, seed scatter); ``metrics``: metric name -> relative tolerance;
    ``references``: metric -> exact value; ``errors``: metrics whose value already is the
    relative error against an exact solution. Other metrics are judged against the finest
    level (most particle-steps), which is then marked ``reference``. ``se_rel``: the standard
    error of the difference relative to the reference, where both levels give one (an error
    below ~2 se_rel is not resolved from seed scatter)."""
    if not levels:
        raise ValueError(f"{family}/{study}: no levels")
    references = references or {}
    finest = max(levels, key=_work)
    rows = []
    for lv in levels:
        for metric, tol in metrics.items():
            exact = metric in references or metric in errors
            value = float(lv[metric])
            if metric in errors:
                ref, err = 0.0, abs(value)
            else:
                ref = float(references[metric]) if exact else float(finest[metric])
                err = (float("nan") if (not exact and lv is finest) or not math.isfinite(value)
                       or ref == 0 else abs(value - ref) / abs(ref))
            is_ref = (not exact) and lv is finest
            ses = [lv.get(f"{metric}_se"), None if exact else finest.get(f"{metric}_se")]
            se_rel = (math.hypot(*(x or 0.0 for x in ses)) / abs(ref)
                      if ses[0] is not None and (exact or ses[1] is not None) and ref
                      and not is_ref else float("nan"))
            rows.append({"family": family, "study": study, "level": lv["level"],
                         "n_particles": lv["n_particles"], "steps": lv["steps"],
                         "core_s": float(lv["core_s"]), "metric": metric, "value": value,
                         "reference": ref, "reference_kind": "reference" if is_ref else
                         (EXACT if exact else FINEST), "rel_error": err, "se_rel": se_rel,
                         "tolerance": tol,
                         "within": bool(err <= tol) if math.isfinite(err) else None})
    return pd.DataFrame(rows, columns=COLUMNS)


def recommend(rows: pd.DataFrame) -> pd.DataFrame:
    """Per (family, study): the cheapest level whose every metric is within tolerance (levels
    that are themselves the reference are not judged), its cost beside the finest level's, and a
    one-line advice."""
    out = []
    for (family, study), g in rows.groupby(["family", "study"], sort=False):
        per = (g.groupby("level", sort=False)
               .agg(core_s=("core_s", "first"), n_particles=("n_particles", "first"),
                    steps=("steps", "first"),
                    judged=("within", lambda w: w.notna().all()),
                    ok=("within", lambda w: bool(w.notna().all() and w.astype(bool).all())),
                    max_err=("rel_error", "max"), tol=("tolerance", "max"))
               .sort_values("core_s"))
        finest = max(per.index, key=lambda lv: _work(per.loc[lv]))
        passing = per[per["ok"]]
        if len(passing):
            best = passing.index[0]
            cost = float(per.loc[best, "core_s"])
            ratio = float(per.loc[finest, "core_s"]) / cost if cost > 0 else float("nan")
            advice = (f"{best} is within tolerance at {cost:.3g} core-s "
                      f"(max error {per.loc[best, 'max_err']:.2%}); "
                      + ("it is the finest level measured" if best == finest else
                         f"{finest} costs {ratio:.3g}x more"))
            out.append({"family": family, "study": study, "recommended": best,
                        "recommended_core_s": cost, "max_rel_error": per.loc[best, "max_err"],
                        "tolerance": per.loc[best, "tol"], "finest": finest,
                        "finest_core_s": float(per.loc[finest, "core_s"]), "cost_ratio": ratio,
                        "advice": advice})
        else:
            judged = per[per["judged"]]
            worst = (f"best judged level {judged['max_err'].idxmin()} at "
                     f"{judged['max_err'].min():.2%}" if len(judged) else "no level judged")
            out.append({"family": family, "study": study, "recommended": "",
                        "recommended_core_s": float("nan"),
                        "max_rel_error": judged["max_err"].min() if len(judged) else float("nan"),
                        "tolerance": per["tol"].max(), "finest": finest,
                        "finest_core_s": float(per.loc[finest, "core_s"]),
                        "cost_ratio": float("nan"),
                        "advice": f"no level within tolerance ({worst}): use {finest} or finer"})
    return pd.DataFrame(out, columns=SUMMARY_COLUMNS)
