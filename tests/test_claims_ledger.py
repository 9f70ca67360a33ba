"""The claims ledger (workflow/claims_ledger.py): columns, pass parsing, seeds, the summary the
end of a run prints, and that a run without a ledger prints none and still succeeds."""

from __future__ import annotations

import os

import pandas as pd
import pytest
from conftest import snakemake

from workflow import claims_ledger as cl


def table(passes):
    return pd.DataFrame({"claim_id": [f"C{i}" for i in range(len(passes))],
                         "thesis_ref": "7.3", "statement": "s", "metric": "m",
                         "measured": "1", "expected": "2", "pass": passes})


def test_build_adds_chapter_preset_seeds_in_the_ledger_columns():
    t7 = table([True, False, "True"])
    t8 = table(["false", "1"]).assign(seeds=["1 2", "3"])  # a table with its own seeds
    led = cl.build({"ch7": t7, "ch8": t8}, "quick", {"ch7": "1 2 3", "ch8": "9"})
    assert list(led.columns) == cl.LEDGER_COLUMNS
    assert list(led["chapter"]) == ["ch7"] * 3 + ["ch8"] * 2
    assert list(led["pass"]) == [True, False, True, False, True]
    assert list(led["seeds"]) == ["1 2 3"] * 3 + ["1 2", "3"]
    assert set(led["preset"]) == {"quick"}


def test_build_refuses_a_table_without_the_claim_columns():
    with pytest.raises(ValueError, match="ch9.*pass"):
        cl.build({"ch9": table([True]).drop(columns="pass")}, "smoke", {})


def test_chapter_seeds_reads_the_chapters_scenes_only():
    runs = {("ch7_a", "x.s1"): {"seed": 1}, ("ch7_a", "x.s3"): {"seed": 3},
            ("ch7_probe", "p"): {"seed": 5}, ("ch8_a", "y"): {"seed": 2},
            ("ch70_b", "z"): {"seed": 4}}
    assert cl.chapter_seeds(runs, "ch7", probes=["ch7_probe"]) == "1 3"
    assert cl.chapter_seeds(runs, "ch6") == ""


def test_summary_text_counts_pass_per_chapter_and_flags_a_stale_ledger(tmp_path):
    assert cl.summary_text(tmp_path) is None  # no ledger: nothing printed
    led = cl.build({"ch7": table([True, False, True]), "ch8": table([False])}, "smoke", {})
    path = tmp_path / cl.LEDGER
    path.parent.mkdir(parents=True)
    led.to_csv(path, index=False)
    text = cl.summary_text(tmp_path, chapter_tables={"ch7": "results/claims/ch7.csv"})
    lines = text.splitlines()
    assert lines[1].split() == ["ch7", "2", "/", "3", "(preset", "smoke)"]
    assert lines[2].split()[:4] == ["ch8", "0", "/", "1"]
    assert lines[3].split() == ["all", "2", "/", "4"]
    assert "older than" not in text
    newer = tmp_path / "results/claims/ch7.csv"
    newer.write_text("x")
    os.utime(newer, (path.stat().st_mtime + 10,) * 2)
    assert "older than results/claims/ch7.csv" in cl.summary_text(
        tmp_path, chapter_tables={"ch7": "results/claims/ch7.csv"})


def test_a_run_without_the_ledger_succeeds_and_prints_no_summary(tmp_path):
    # one cheap target (a spec) in a fresh directory: onsuccess finds no ledger
    r = snakemake("--cores", "1", "--config", "preset=smoke", "--directory", str(tmp_path),
                  "results/runs/smoke/bonded_compression/c0.01/spec.json", timeout=300)
    assert r.returncode == 0, r.stderr[-3000:]
    assert (tmp_path / "results/runs/smoke/bonded_compression/c0.01/spec.json").exists()
    assert "claims ledger" not in r.stdout + r.stderr
