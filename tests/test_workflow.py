"""End-to-end: the smoke workflow, lint, ruff, and the SLURM profile's dry run."""

from __future__ import annotations

import shutil
import subprocess

import pandas as pd
import pytest
from conftest import PY, ROOT, run_env, snakemake

from workflow import claims_ledger

pytestmark = pytest.mark.slow


def test_smoke_workflow_produces_the_figure(smoke_run):
    tmp_path, r = smoke_run
    assert r.returncode == 0, r.stderr[-3000:]
    fig = tmp_path / "results/figures/fig_calib_compression.png"
    assert fig.exists() and fig.stat().st_size > 10_000
    summ = pd.read_csv(tmp_path / "results/tables/bonded_compression/c0.01_summary.csv")
    assert summ["peak_stress"].iloc[0] > 0 and summ["young_modulus"].iloc[0] > 0
    for v in ("c0.01", "c0.02"):
        assert (tmp_path / f"results/runs/smoke/bonded_compression/{v}/meta.json").exists()
    # the claims ledger: every chapter's claims, summarised at the end of the run (onsuccess)
    ledger = pd.read_csv(tmp_path / claims_ledger.LEDGER)
    assert list(ledger.columns) == claims_ledger.LEDGER_COLUMNS
    assert set(ledger["chapter"]) == set(claims_ledger.CHAPTER_CLAIMS)
    assert set(ledger["preset"]) == {"smoke"}
    assert f"claims ledger {claims_ledger.LEDGER} (pass / total per chapter):" in (
        r.stdout + r.stderr)
    # a second invocation finds everything up to date: nothing recomputed
    r2 = snakemake("--cores", "2", "--config", "preset=smoke", "--directory", str(tmp_path))
    assert r2.returncode == 0 and "Nothing to be done" in (r2.stdout + r2.stderr)
    # another preset plans its own runs beside these (results/runs/quick/...), never over them
    fig = "results/figures/fig_calib_compression.png"
    r3 = snakemake("-n", "--config", "preset=quick", "--directory", str(tmp_path), fig)
    out3 = r3.stdout + r3.stderr
    assert r3.returncode == 0 and "results/runs/quick/bonded_compression/c0.01/meta.json" in out3
    assert "results/runs/smoke/" not in out3
    # the same checkout at another path finds everything up to date too: no tracked param or
    # shell command holds the checkout's absolute path
    moved = tmp_path.parent / f"{tmp_path.name}_checkout"
    shutil.copytree(ROOT, moved, ignore=shutil.ignore_patterns(
        ".venv", ".git", "results", ".snakemake", ".numba_cache", "__pycache__", ".*_cache"))
    r4 = subprocess.run([PY, "-m", "snakemake", "-s", str(moved / "Snakefile"), "--cores", "2",
                         "--config", "preset=smoke", "--directory", str(tmp_path)],
                        capture_output=True, text=True, timeout=900, env=run_env())
    assert r4.returncode == 0 and "Nothing to be done" in (r4.stdout + r4.stderr), \
        (r4.stdout + r4.stderr)[-3000:]


def test_per_figure_target_builds_only_what_it_needs(tmp_path):
    r = snakemake("-n", "--config", "preset=smoke", "--directory", str(tmp_path),
                  "results/figures/fig_calib_compression.png")
    assert r.returncode == 0, r.stderr[-2000:]
    out = r.stdout + r.stderr
    assert "figure_stress_strain" in out and "simulate" in out


def test_snakemake_lint_has_only_accepted_findings():
    r = snakemake("--lint", cwd=ROOT, timeout=120)
    findings = [ln.strip() for ln in (r.stdout + r.stderr).splitlines()
                if ln.strip().startswith("* ")]
    # dependencies come from apt + the pinned venv, not conda/containers: that advice is accepted
    other = [f for f in findings if "conda environment or container" not in f]
    assert other == [], other


def test_ruff_clean():
    r = subprocess.run([str(ROOT / ".venv/bin/ruff"), "check", str(ROOT)], capture_output=True,
                       text=True, timeout=120)
    assert r.returncode == 0, r.stdout[-3000:]


def test_slurm_profile_resolves_default_workflow(tmp_path):
    r = snakemake("-n", "--profile", str(ROOT / "profiles/slurm"), "--directory", str(tmp_path))
    assert r.returncode == 0, r.stderr[-3000:]
    out = r.stdout + r.stderr
    assert "simulate" in out and "figure_stress_strain" in out and "all" in out


def test_ch8_chain_plans_the_two_stage_dependency(tmp_path):
    """`ch8` at smoke (in `all`; docs/results/ch8.md): the DAG holds every chapter table and
    the second stage's run continues the first stage's (its simulate job is a dependency)."""
    r = snakemake("-n", "-p", "--cores", "1", "--config", "preset=smoke", "--directory",
                  str(tmp_path), "ch8")
    out = r.stdout + r.stderr
    assert r.returncode == 0, out[-3000:]
    for t in ("results/claims/ch8.csv", "results/tables/jeffery_8.csv",
              "results/tables/ch8_cost.csv", "results/figures/fig_8_06.png"):
        assert t in out
    assert "rule ch8_simulate_continued" in out
    assert ("--state results/runs/smoke/ch8_pure_stage/s1/snapshots/final_state.yade.gz"
            in out)
    assert "results/runs/smoke/ch8_pure_stage/s1/meta.json" in out
