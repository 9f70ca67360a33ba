"""Stability table of the bonded material at its extremes (issue 4, item 7).

Usage: python benchmarks/dem/extremes.py --out CSV [--workdir DIR] [--steps N]

Each case is the smoke-size biaxial calibration scene (``bonded_calibration_biaxial``, variant
``s0.01``, preset ``smoke``: 10 x 20, radii 0.2-1) with overrides, run by the one runner
(``scenes/run_scene.py``, a subprocess per case) for the same model time (``--steps`` at
dt fraction 0.5, proportionally more steps at smaller fractions), loaded at strain rate 1e-3 so
that bonds break within the run. Outcome: ``stable`` (the target step was reached, no guard
fired), ``refused`` (the runner refused the scene before running it, exit 2) or ``failed``
(a guard fired or another error, exit 1/3/4); ``reason`` is the runner's own message.
Columns: case, cohesion, wall_stiffness_factor, dt_fraction (requested: run.dt_factor, the
fraction of the critical step predicted from the packing's bonds), dt_over_critical (the
runner's check after the bonding step, against the critical estimate of all of YADE's
interactions, wall contacts included), steps, outcome, exit_code, reason, n_broken,
kinetic_energy_max, wall_s.
"""

from __future__ import annotations

import argparse
import copy
import csv
import json
import os
import re
import subprocess
import sys
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT))

# case, cohesion, wall_young_factor, dt_fraction
CASES = [
    ("base", 0.01, 1.0, 0.5),
    ("cohesion_1e-4", 1e-4, 1.0, 0.5),
    ("cohesion_1e-3", 1e-3, 1.0, 0.5),
    ("cohesion_0.1", 0.1, 1.0, 0.5),
    ("cohesion_1", 1.0, 1.0, 0.5),
    ("stiff_walls_100", 0.01, 100.0, 0.5),
    ("stiff_walls_1e4", 0.01, 1e4, 0.5),
    ("dt_0.1", 0.01, 1.0, 0.1),
    ("dt_0.3", 0.01, 1.0, 0.3),
    ("dt_0.7", 0.01, 1.0, 0.7),
    ("dt_0.9", 0.01, 1.0, 0.9),
    ("dt_1.2_above_critical", 0.01, 1.0, 1.2),
    ("cohesion_1e-4_dt_0.9", 1e-4, 1.0, 0.9),
    ("cohesion_1_dt_0.9", 1.0, 1.0, 0.9),
    ("cohesion_1_stiff_walls_1e4_dt_0.9", 1.0, 1e4, 0.9),
]
OUTCOME = {0: "stable", 2: "refused"}


def main(argv=None) -> int:
    ap = argparse.ArgumentParser()
    ap.add_argument("--out", type=Path, required=True)
    ap.add_argument("--workdir", type=Path, default=ROOT / "results/benchmarks/dem_extremes_work")
    ap.add_argument("--steps", type=int, default=12000, help="steps at dt fraction 0.5")
    a = ap.parse_args(argv)

    from packing.generate import generate
    from workflow import specs

    cfg = specs.load_config()
    base = specs.resolve(cfg, "bonded_calibration_biaxial", "s0.01", "smoke")
    p = base["packing"]
    a.workdir.mkdir(parents=True, exist_ok=True)
    pk_path = a.workdir / "packing.npz"
    pk = generate(p["width"], p["height"], p["r_min"], p["r_max"], int(base.get("seed", 1)),
                  log=lambda *_: None)
    np.savez(pk_path, **{k: v for k, v in pk.items()
                         if isinstance(v, np.ndarray) and v.dtype != object})
    rows = []
    for name, coh, wf, frac in CASES:
        spec = copy.deepcopy(base)
        scale = 0.5 / frac
        steps = int(round(a.steps * scale))
        spec["material"].update({"cohesion": coh, "wall_young_factor": wf})
        spec["loading"].update({"strain_rate": 1e-3, "t0": int(500 * scale),
                                "t1": int(1000 * scale)})
        spec["run"].update({"dt_factor": frac, "steps": steps, "record_every": 100,
                            "events_every": 100, "progress_seconds": 60})
        out = a.workdir / name
        if out.exists():
            for f in out.rglob("*"):
                if f.is_file():
                    f.unlink()
        out.mkdir(parents=True, exist_ok=True)
        (out / "spec.json").write_text(json.dumps(spec, indent=1))
        t = time.time()
        proc = subprocess.run([sys.executable, str(ROOT / "scenes/run_scene.py"),
                               "--spec", str(out / "spec.json"), "--packing", str(pk_path),
                               "--out", str(out)], capture_output=True, text=True,
                              env={**os.environ, "OMP_NUM_THREADS": "1"})
        wall = time.time() - t
        log = proc.stdout + proc.stderr
        (out / "run.log").write_text(log)
        m = re.search(r"\[run\] dt = \S+, critical estimate \S+ \(([\d.]+) of it\)", log)
        ratio = float(m.group(1)) if m else float("nan")
        reason, n_broken, vmax = "", "", ""
        if (out / "FAILED.json").exists():
            reason = json.loads((out / "FAILED.json").read_text())["cause"]
            m2 = re.search(r"ratio ([\d.]+)", reason)
            if m2 and not m:
                ratio = float(m2.group(1))
        elif proc.returncode == 0:
            import pandas as pd

            ts = pd.read_csv(out / "timeseries.csv")
            n_broken = int(ts["n_broken"].iloc[-1])
            vmax = float(ts["kinetic_energy"].max())
            reason = (f"reached step {steps}; {n_broken} bonds broken; guards "
                      f"(finite state, in domain, speed < {spec['guards']['max_speed']}) held")
        else:
            reason = log.strip().splitlines()[-1] if log.strip() else f"exit {proc.returncode}"
        rows.append({"case": name, "cohesion": coh, "wall_stiffness_factor": wf,
                     "dt_fraction": frac, "dt_over_critical": ratio, "steps": steps,
                     "outcome": OUTCOME.get(proc.returncode, "failed"),
                     "exit_code": proc.returncode, "reason": reason, "n_broken": n_broken,
                     "kinetic_energy_max": vmax, "wall_s": round(wall, 1)})
        print(rows[-1], flush=True)
    a.out.parent.mkdir(parents=True, exist_ok=True)
    with open(a.out, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0]))
        w.writeheader()
        w.writerows(rows)
    return 0


if __name__ == "__main__":
    sys.exit(main())
