"""Snakemake script: stability at the extremes -> results/benchmarks/coupling_extremes.csv.

Viscosities 10x below (50 Pa s) and above (30000 Pa s) the thesis range and the largest
differential stress (300 Pa at the lowest viscosity, the fastest flow), each (a) with the
workflow's density scaling (block Reynolds number fixed), (b) at the thesis density
1000 kg/m^3 (no scaling), (c) at the fixed scaled density of the mu = 1000 Pa s,
sigma_diff = 100 Pa case. A run either completes (its measured viscosity is reported) or is
refused up front by the family (exit code 2: reason and the estimated number of steps) or
stopped by a guard (exit 3). The runs use the preset's coupling interval (quick: k = 4)."""

import json
import sys
from pathlib import Path

import pandas as pd

from scenes.ch6_3 import sph_pure_shear_plan
from workflow.scripts.ch6.common import derive, run

sm = snakemake  # noqa: F821 - injected by Snakemake
sys.stderr = open(sm.log[0], "w")
base = json.loads(Path(sm.input.spec).read_text())
work = Path(sm.params.work)
rho_ref = sph_pure_shear_plan(base)["rho"]
points = [("mu50_s100", 50.0, 100.0), ("mu30000_s100", 30000.0, 100.0),
          ("mu500_s300", 500.0, 300.0)]
scalings = [("reynolds", {}), ("thesis_density", {"fluid": {"density": 1000.0}}),
            ("fixed_density", {"fluid": {"density": rho_ref}})]
rows = []
for pname, mu, sd in points:
    for sname, ov in scalings:
        name = f"{pname}_{sname}"
        o = {"fluid": {"viscosity": mu, **ov.get("fluid", {})},
             "loading": {"differential_stress": sd, "final_strain": 0.05}}
        spec = derive(base, o, name)
        r = run(sm.params.py, spec, work / name)
        rows.append({"case": name, "viscosity": mu, "sigma_diff": sd, "scaling": sname,
                     "coupling_interval": int(spec["fluid"].get("coupling_interval", 1)),
                     **{k: v for k, v in r.items() if k != "meta"}})
pd.DataFrame(rows).to_csv(sm.output[0], index=False)
