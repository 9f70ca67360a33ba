"""Snakemake script: the bonded material's stability table at its extremes (issue 4 item 7)
-> results/benchmarks/dem_extremes.csv, one row per probe run of scene dem_extremes.

Columns: case, cohesion, wall_stiffness_factor, dt_fraction (run.dt_factor: the fraction of the
critical step predicted from the packing's bonds), dt_over_critical (the runner's check after the
bonding step, against the critical estimate of all of YADE's interactions, wall contacts
included; for a refused run read from its cause), steps, outcome (stable / refused / diverged /
budget / failed), exit_code, reason, n_broken, kinetic_energy_max, wall_s."""

import json
import re
import sys
from pathlib import Path

import pandas as pd

sm = snakemake  # noqa: F821 - injected by Snakemake
sys.stderr = open(sm.log[0], "w")
rows = []
for op, sp in zip(sm.input.outcomes, sm.input.specs, strict=True):
    o, spec = json.loads(Path(op).read_text()), json.loads(Path(sp).read_text())
    m = spec["material"]
    ratio = o["dt"] / o["critical_dt"] if o["dt"] and o["critical_dt"] else float("nan")
    hit = re.search(r"ratio ([\d.]+)", o["cause"])
    if hit:
        ratio = float(hit.group(1))
    reason = o["cause"] or (
        f"reached step {o['steps']}; {o['n_broken']} bonds broken; guards (finite state, in "
        f"domain, speed < {spec['guards']['max_speed']}) held")
    rows.append({"case": spec["variant"], "cohesion": m["cohesion"],
                 "wall_stiffness_factor": m.get("wall_young_factor", 1.0),
                 "dt_fraction": spec["run"]["dt_factor"], "dt_over_critical": ratio,
                 "steps": spec["run"]["steps"], "outcome": o["outcome"],
                 "exit_code": o["exit_code"], "reason": reason, "n_broken": o["n_broken"],
                 "kinetic_energy_max": o["kinetic_energy_max"],
                 "wall_s": round(o["wall_s"], 1) if o["wall_s"] else None})
pd.DataFrame(rows).to_csv(sm.output[0], index=False)
