"""Helpers of the ch. 6.3 benchmark/extremes scripts: derive a spec, run it through the runner
in its own directory, summarise the outcome (pure Python + subprocess)."""

from __future__ import annotations

import copy
import json
import subprocess
from pathlib import Path

import pandas as pd

from analysis.pure_shear import run_summary
from scenes.ch6_3 import sph_pure_shear_plan
from workflow.specs import deep_merge

ROOT = Path(__file__).resolve().parents[3]


def derive(spec: dict, overrides: dict, name: str) -> dict:
    s = deep_merge(copy.deepcopy(spec), overrides)
    if "density" in overrides.get("fluid", {}):
        s["fluid"].pop("reynolds", None)
    s["variant"] = name
    s["run"]["steps"] = steps = sph_pure_shear_plan(s)["steps"]
    # at least ~100 records, so that a short run (large dt) still has a steady-rate fit
    s["run"]["record_every"] = max(1, min(int(s["run"]["record_every"]), steps // 100))
    return s


def run(py: str, spec: dict, out: Path) -> dict:
    """Run one spec; returns outcome, exit code, reason, plan and (if completed) summary."""
    out.mkdir(parents=True, exist_ok=True)
    (out / "spec.json").write_text(json.dumps(spec, indent=1))
    plan = sph_pure_shear_plan(spec)
    r = subprocess.run([py, "-m", "scenes.run_scene", "--spec",
                        str(out / "spec.json"), "--out", str(out)], capture_output=True,
                       text=True)
    (out / "run.log").write_text(r.stdout + r.stderr)
    res = {"exit_code": r.returncode, "steps_planned": plan["steps"], "dt": plan["dt"],
           "dt_criterion": plan["dt_criterion"], "density": plan["rho"],
           "reynolds": plan["reynolds"], "c0": plan["c0"]}
    if r.returncode == 0:
        meta = json.loads((out / "meta.json").read_text())
        try:
            s = run_summary(pd.read_csv(out / "timeseries.csv"), plan["dx"])
        except ValueError as exc:  # too few records to fit a rate
            res.update({"outcome": "completed", "reason": f"no rate fit: {exc}",
                        "wall_s": json.loads((out / "meta.json").read_text())["wall_s"]})
            return res
        mu = spec["fluid"]["viscosity"]
        v = spec["loading"]["differential_stress"] / (2.0 * s["rate"])
        res.update({"outcome": "completed", "reason": "", "wall_s": meta["wall_s"],
                    "viscosity_run": v, "ratio": v / mu, "rate_r2": s["rate_r2"],
                    "eps_vol_final": s["eps_vol_final"], "meta": meta})
    else:
        failed = out / "FAILED.json"
        cause = json.loads(failed.read_text())["cause"] if failed.exists() else r.stderr[-300:]
        res.update({"outcome": {2: "refused", 3: "diverged", 4: "budget"}.get(r.returncode,
                                                                               "error"),
                    "reason": cause})
    return res
