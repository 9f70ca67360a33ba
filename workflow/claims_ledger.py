"""The claims ledger: every chapter's claims table in one, ``results/claims/all.csv``.

``CHAPTER_CLAIMS`` is the one place the chapters' claims tables are listed: a chapter whose rules
write ``results/claims/<chapter>.csv`` is one line here. The ledger has the chapter tables'
columns (``claim_id, thesis_ref, statement, metric, measured, expected, pass``) plus
``chapter, preset, seeds``. ``seeds`` is the table's own ``seeds`` column where it has one (per
claim), else the seeds of the preset's runs of the chapter's scenes (scenes named
``<chapter>_*``, stability probes excluded), space-separated.
"""

from __future__ import annotations

import os
from pathlib import Path

import pandas as pd

# chapter -> its claims table (written by that chapter's rules); adding a chapter is one line
CHAPTER_CLAIMS = {
    "ch6": "results/claims/ch6.csv",
    "ch7": "results/claims/ch7.csv",
    "ch8": "results/claims/ch8.csv",
    "ch9": "results/claims/ch9.csv",
}
LEDGER = "results/claims/all.csv"
CLAIM_COLUMNS = ["claim_id", "thesis_ref", "statement", "metric", "measured", "expected", "pass"]
LEDGER_COLUMNS = ["chapter", *CLAIM_COLUMNS, "preset", "seeds"]


def chapter_seeds(runs: dict, chapter: str, probes=()) -> str:
    """Space-separated sorted seeds of the runs ``(scene, variant) -> spec`` of the chapter's
    scenes (``<chapter>_*``), probes excluded; '' if there are none."""
    seeds = {int(spec["seed"]) for (scene, _), spec in runs.items()
             if scene.startswith(f"{chapter}_") and scene not in set(probes)
             and spec.get("seed") is not None}
    return " ".join(str(s) for s in sorted(seeds))


def passed(column: pd.Series) -> pd.Series:
    """A claims table's ``pass`` column as booleans (True/true/1 pass; anything else fails)."""
    return column.astype(str).str.strip().str.lower().isin(("true", "1", "1.0"))


def build(tables: dict[str, pd.DataFrame], preset: str, seeds: dict[str, str]) -> pd.DataFrame:
    """The ledger from chapter -> claims table (in the order given)."""
    parts = []
    for chapter, t in tables.items():
        missing = [c for c in CLAIM_COLUMNS if c not in t.columns]
        if missing:
            raise ValueError(f"claims table of {chapter} lacks columns {missing}")
        part = t.copy()
        part["pass"] = passed(part["pass"])
        part["chapter"] = chapter
        part["preset"] = preset
        if "seeds" not in part.columns:
            part["seeds"] = seeds.get(chapter, "")
        parts.append(part[LEDGER_COLUMNS])
    if not parts:
        return pd.DataFrame(columns=LEDGER_COLUMNS)
    return pd.concat(parts, ignore_index=True)


def summary(ledger: pd.DataFrame) -> pd.DataFrame:
    """Per chapter (ledger order): preset, passed, total."""
    led = ledger.assign(passed=passed(ledger["pass"]))
    g = led.groupby("chapter", sort=False)
    return pd.DataFrame({"preset": g["preset"].first(), "passed": g["passed"].sum().astype(int),
                         "total": g.size()}).reset_index()


def summary_text(root: str | os.PathLike = ".", ledger: str = LEDGER,
                 chapter_tables: dict | None = None) -> str | None:
    """The lines printed at the end of a successful `snakemake` run: pass / total per chapter;
    None when there is no ledger (e.g. the run built one figure). Says so when a chapter's
    table is newer than the ledger (a run that did not remake it)."""
    root = Path(root)
    path = root / ledger
    if not path.exists():
        return None
    try:
        s = summary(pd.read_csv(path))
    except (pd.errors.ParserError, pd.errors.EmptyDataError, KeyError) as e:
        return f"claims ledger {ledger}: unreadable ({e})"
    lines = [f"claims ledger {ledger} (pass / total per chapter):"]
    for r in s.itertuples():
        lines.append(f"  {r.chapter:<6} {r.passed:>3} / {r.total:<3} (preset {r.preset})")
    lines.append(f"  {'all':<6} {int(s['passed'].sum()):>3} / {int(s['total'].sum())}")
    tables = CHAPTER_CLAIMS if chapter_tables is None else chapter_tables
    newer = [t for t in tables.values()
             if (root / t).exists() and (root / t).stat().st_mtime > path.stat().st_mtime]
    if newer:
        lines.append(f"  (older than {', '.join(newer)}: `snakemake {ledger}` remakes it)")
    return "\n".join(lines)
