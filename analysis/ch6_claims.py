"""The claims of thesis 6.4 (boudinage) and 6.5 (hydraulic fracturing) judged on the runs'
summaries (pure: tables in, claims table out; columns of ``results/claims/ch7.csv``).

Inputs: one row per run, ``viscosity`` and ``seed`` plus the per-run summaries of
``workflow/scripts/ch6/boudinage_run.py`` (``n_blocks``, ``block_length_mean``,
``n_gaps_open``, ``n_gaps_with_fluid``, ``necked_fraction``, ``structure``) and
``hydrofrac_run.py`` (``tip_speed``, ``arrival_time``, ``crack_length``, ``crack_opening``,
``crack_aspect_ratio``, ``n_stages``). Comparative claims follow :mod:`analysis.claims`: a
trend passes only where every step between consecutive viscosities exceeds 2 standard errors
of the seeds' scatter, so viscosities run with one seed cannot resolve it (the one-seed runs
are listed in the measured text, not judged). A claim about single runs uses every seed.
"""

from __future__ import annotations

import pandas as pd

from analysis.claims import mean_sd, resolved_step, resolved_trend

PINCH_AND_SWELL = "pinch-and-swell"
# the claims tables' columns (workflow.claims_ledger.CLAIM_COLUMNS, checked by the tests;
# analysis/ does not import the workflow)
CLAIM_COLUMNS = ["claim_id", "thesis_ref", "statement", "metric", "measured", "expected", "pass"]


def _row(cid, ref, statement, metric, measured, expected, ok) -> dict:
    return dict(zip(CLAIM_COLUMNS, (cid, ref, statement, metric, measured, expected, bool(ok)),
                    strict=True))


def _per_mu(runs: pd.DataFrame, col: str) -> str:
    return "; ".join(f"mu={mu:g}: {mean_sd(g[col])}" for mu, g in runs.groupby("viscosity"))


def seeded(runs: pd.DataFrame) -> pd.DataFrame:
    """The runs of the viscosities that have more than one seed (the ones with a scatter)."""
    n = runs.groupby("viscosity")["seed"].transform("nunique")
    return runs[n > 1]


def trend_claim(runs, col, cid, ref, statement, metric, increasing, never_as_inf=False):
    """A claim that ``col`` grows (``increasing``) or falls with the viscosity, judged on the
    viscosities with seed scatter (see module doc)."""
    s = seeded(runs)
    groups = [g[col].to_numpy(float) for _, g in s.groupby("viscosity")]
    if len(groups) >= 2:
        ok, note = resolved_trend(groups, increasing, never_as_inf=never_as_inf)
    else:
        ok, note = False, ("not resolved: fewer than two viscosities with more than one "
                           "seed")
    word = "increasing" if increasing else "decreasing"
    return _row(cid, ref, statement, metric, f"{_per_mu(runs, col)} ({note})",
                f"{word} with viscosity (every step > 2 SE, viscosities with >= 2 seeds)", ok)


def ends_claim(runs, col, cid, ref, statement, metric, increasing, never_as_inf=False):
    """A claim comparing the lowest and the highest seeded viscosity."""
    s = seeded(runs)
    mus = sorted(s["viscosity"].unique())
    if len(mus) >= 2:
        lo, hi = s[s["viscosity"] == mus[0]][col], s[s["viscosity"] == mus[-1]][col]
        d, res = resolved_step(lo.to_numpy(float), hi.to_numpy(float),
                               never_as_inf=never_as_inf)
        good = (d > 0) if increasing else (d < 0)
        ok = res and good
        note = (f"mu={mus[-1]:g} - mu={mus[0]:g}: {d:+.3g}, "
                + ("resolved" if res else "not resolved (<= 2 SE)"))
    else:
        ok, note = False, "not resolved: fewer than two viscosities with more than one seed"
    word = "higher" if increasing else "lower"
    return _row(cid, ref, statement, metric, f"{_per_mu(runs, col)} ({note})",
                f"{word} at the highest than at the lowest viscosity (> 2 SE)", ok)


def boudinage_claims(runs: pd.DataFrame) -> list[dict]:
    """Thesis 6.4 claims (see module doc)."""
    if not len(runs):
        return []
    out = []
    opened = runs[runs["n_gaps_open"] > 0]
    frac = (opened["n_gaps_with_fluid"] / opened["n_gaps_open"]).to_numpy(float)
    out.append(_row(
        "C6.4-cracks-filled", "6.4, Figs 6-10, 6-11",
        "cracks open in the layer and the fluid flows into them",
        "runs with open gaps (wider than a fluid particle) between boudins; fraction of "
        "their open gaps holding fluid, mean over those runs (all viscosities and seeds)",
        f"{len(opened)} of {len(runs)} runs with open gaps; filled fraction {mean_sd(frac)}",
        "open gaps in every run, filled fraction >= 0.5",
        len(opened) == len(runs) and len(frac) and float(frac.mean()) >= 0.5))
    out.append(trend_claim(runs, "n_blocks", "C6.4-blocks-viscosity", "6.4, Fig 6-11",
                           "the number of blocks increases with the matrix viscosity",
                           "boudins (bonded blocks >= 5 discs) at the comparison state",
                           increasing=True))
    out.append(trend_claim(runs, "block_length_mean", "C6.4-length-viscosity",
                           "6.4, Fig 6-11",
                           "with higher viscosity the boudins become shorter",
                           "mean boudin length [m] at the comparison state",
                           increasing=False))
    out.append(ends_claim(runs, "necked_fraction", "C6.4-necks-viscosity", "6.4, Fig 6-11",
                          "with higher viscosity the boudins are connected by necks",
                          "fraction of the gaps between boudins bridged by a neck >= 0.1 "
                          "of the layer thickness (NaN: one block, skipped)",
                          increasing=True))
    top = runs[runs["viscosity"] == runs["viscosity"].max()]
    types = top["structure"].value_counts()
    out.append(_row(
        "C6.4-pinch-swell-highest", "6.4, Fig 6-11",
        f"at the highest viscosity (mu = {top['viscosity'].iloc[0]:g} Pa s) pinch-and-swell",
        "majority structure type over seeds (analysis.structure)",
        ", ".join(f"{k} x{n}" for k, n in types.items()), PINCH_AND_SWELL,
        types.index[0] == PINCH_AND_SWELL))
    return out


def hydrofrac_claims(runs: pd.DataFrame) -> list[dict]:
    """Thesis 6.5 claims (see module doc)."""
    if not len(runs):
        return []
    return [
        trend_claim(runs, "tip_speed", "C6.5-speed-viscosity", "6.5, Fig 6-15",
                    "the lower the viscosity, the faster the crack propagates",
                    "mean tip speed [m/s]: final depth / time from the first crack break to "
                    "reaching it", increasing=False),
        trend_claim(runs, "arrival_time", "C6.5-arrival-viscosity", "6.5, Fig 6-16",
                    "the lower the viscosity, the earlier the crack reaches the model bottom",
                    "time [s] the tip comes within 2 r_max of the bottom (NaN: never; "
                    "counted as later than any arrival)", increasing=True,
                    never_as_inf=True),
        trend_claim(runs, "crack_length", "C6.5-length-viscosity", "6.5, Fig 6-17",
                    "the lower the viscosity, the longer the crack",
                    "crack length [m] from the broken bonds at the Fig 6-17 step",
                    increasing=False),
        trend_claim(runs, "crack_opening", "C6.5-opening-viscosity", "6.5, Fig 6-17",
                    "the lower the viscosity, the wider the crack",
                    "crack opening [m] from the fluid in the crack at the Fig 6-17 step "
                    f"(aspect ratio length / opening: {_per_mu(runs, 'crack_aspect_ratio')})",
                    increasing=False),
        ends_claim(runs, "n_stages", "C6.5-stages-viscosity", "6.5, Fig 6-15",
                   "a more viscous fluid fractures the rock in more stages",
                   "propagation stages of the tip on frames every pump.frame_steps steps",
                   increasing=True),
    ]


def stopped_note(runs: pd.DataFrame) -> str:
    """'' if every run reached its end, else which runs a guard stopped and why (a run kept
    with ``run.keep_stopped``: its records end at the stop)."""
    if "status" not in runs or not (runs["status"] == "stopped").any():
        return ""
    st = runs[runs["status"] == "stopped"]
    causes = "; ".join(f"mu={r.viscosity:g} s{r.seed}: {r.stop_cause}"
                       for r in st.itertuples())
    return f"not reproduced: {len(st)} of {len(runs)} runs stopped before their end ({causes})"


def with_stops(rows: list[dict], runs: pd.DataFrame) -> list[dict]:
    """A claim fed by runs that stopped early cannot pass: their series end at the stop."""
    note = stopped_note(runs)
    if not note:
        return rows
    return [{**r, "measured": f"{note}; {r['measured']}", "pass": False} for r in rows]


def claims_table(boudinage: pd.DataFrame, hydrofrac: pd.DataFrame) -> pd.DataFrame:
    rows = (with_stops(boudinage_claims(boudinage), boudinage)
            + with_stops(hydrofrac_claims(hydrofrac), hydrofrac))
    return pd.DataFrame(rows, columns=CLAIM_COLUMNS)

