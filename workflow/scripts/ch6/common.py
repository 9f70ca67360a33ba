"""Helper of the ch. 6.3 benchmark/extremes scripts: the outcome of one probe run (rule probe)
with its plan and, if it completed, its measured viscosity (pure Python)."""

from __future__ import annotations

import json
from pathlib import Path

import pandas as pd

from analysis.pure_shear import run_summary
from scenes.ch6_3 import sph_pure_shear_plan


def summarise(outcome_path, series_path, spec_path) -> tuple[dict, dict]:
    """(spec, result): outcome, exit code, reason, plan and (if completed) the measured
    viscosity of one probe run."""
    spec = json.loads(Path(spec_path).read_text())
    o = json.loads(Path(outcome_path).read_text())
    plan = sph_pure_shear_plan(spec)
    res = {"exit_code": o["exit_code"], "steps_planned": plan["steps"], "dt": plan["dt"],
           "dt_criterion": plan["dt_criterion"], "density": plan["rho"],
           "reynolds": plan["reynolds"], "c0": plan["c0"]}
    if o["exit_code"] != 0:
        res.update({"outcome": {2: "refused", 3: "diverged", 4: "budget"}.get(o["exit_code"],
                                                                              "error"),
                    "reason": o["cause"]})
        return spec, res
    meta = o["meta"]
    try:
        s = run_summary(pd.read_csv(series_path), plan["dx"])
    except ValueError as exc:  # too few records to fit a rate
        res.update({"outcome": "completed", "reason": f"no rate fit: {exc}",
                    "wall_s": meta["wall_s"]})
        return spec, res
    v = spec["loading"]["differential_stress"] / (2.0 * s["rate"])
    res.update({"outcome": "completed", "reason": "", "wall_s": meta["wall_s"],
                "viscosity_run": v, "ratio": v / spec["fluid"]["viscosity"],
                "rate_r2": s["rate_r2"], "eps_vol_final": s["eps_vol_final"], "meta": meta})
    return spec, res
