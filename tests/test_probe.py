"""The runner's probe mode (rule probe, stability scenes): a failure is an outcome, recorded
with its cause, and the job succeeds; the extremes scenes resolve to the benchmark's cases."""

from __future__ import annotations

import json
import subprocess

import pytest
from conftest import PY, run_env, small_spec

from workflow import specs

pytestmark = pytest.mark.yade


def probe(spec, packing, out):
    out.mkdir(parents=True, exist_ok=True)
    (out / "spec.json").write_text(json.dumps(spec))
    return subprocess.run([PY, "-m", "scenes.run_scene", "--probe", "--spec",
                           str(out / "spec.json"), "--packing", str(packing), "--out", str(out)],
                          env=run_env(), capture_output=True, text=True, timeout=600)


def test_probe_records_a_refusal_and_succeeds(small_packing, tmp_path):
    spec = small_spec(steps=200)
    spec["run"]["dt_factor"] = 3.0  # above the critical step: the runner refuses it
    r = probe(spec, small_packing, tmp_path / "refused")
    assert r.returncode == 0, r.stdout[-2000:] + r.stderr[-2000:]
    o = json.loads((tmp_path / "refused/outcome.json").read_text())
    assert o["exit_code"] == 2 and o["outcome"] == "refused"
    assert "exceeds the critical step estimate" in o["cause"]
    assert (tmp_path / "refused/outcome_timeseries.csv").exists()


def test_probe_of_a_stable_run_keeps_its_series(small_packing, tmp_path):
    spec = small_spec(steps=300, record_every=50)
    r = probe(spec, small_packing, tmp_path / "stable")
    assert r.returncode == 0, r.stdout[-2000:]
    o = json.loads((tmp_path / "stable/outcome.json").read_text())
    assert o["outcome"] == "stable" and o["steps"] == 300 and o["dt"] < o["critical_dt"]
    rows = (tmp_path / "stable/outcome_timeseries.csv").read_text().splitlines()
    assert len(rows) == 1 + 300 // 50 + 1  # header, step 0 and every 50 steps


def test_extreme_cases_are_the_configured_grid():
    cfg = specs.load_config()
    names = specs.preset_variants(cfg, "dem_extremes", "quick")
    assert len(names) == 15 and "dt_1.2_above_critical" in names
    above = specs.resolve(cfg, "dem_extremes", "dt_1.2_above_critical", "quick")
    assert above["run"]["dt_factor"] == 1.2 and above["packing"]["width"] == 10.0
    # the fixed-density extremes take the density of the reference case, not a number
    from scenes.ch6_3 import sph_pure_shear_plan

    ref = sph_pure_shear_plan(specs.resolve(cfg, "ch6_pure_shear", "mu1000_s100", "quick"))
    fixed = specs.resolve(cfg, "ch6_extremes", "mu50_s100_fixed_density", "quick")
    assert sph_pure_shear_plan(fixed)["rho"] == ref["rho"]
