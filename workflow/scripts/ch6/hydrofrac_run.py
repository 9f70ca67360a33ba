"""Snakemake script: the crack of one ch. 6.5 hydrofracturing run (analysis.hydrofrac.
run_summary): summary.json (tip, speed, arrival, stages, crack shape at the Fig 6-17 step)
and tips.csv (tip depth at every record step, Fig 6-15)."""

import json
import sys
from pathlib import Path

import numpy as np

from analysis import hydrofrac as hf
from analysis.run_io import fluid_snapshot_paths, load_events, load_fluid, load_timeseries

sm = snakemake  # noqa: F821 - injected by Snakemake
sys.stderr = open(sm.log[0], "w")
run = Path(sm.input.meta).parent
spec = json.loads(Path(sm.input.spec).read_text())
meta = json.loads(Path(sm.input.meta).read_text())
g = meta["sph_plan"]["geometry"]
pump, pk = spec["pump"], spec["packing"]
# the Fig 6-17 state: the fluid snapshot nearest to pump.aspect_fraction of the run
fluid = fluid_snapshot_paths(run)
target = pump["aspect_fraction"] * meta["steps"]
steps_f = np.array([int(p.stem.split("_")[1]) for p in fluid])
shape_snap = load_fluid(fluid[int(np.argmin(np.abs(steps_f - target)))])
summary, tips = hf.run_summary(load_events(run), g, pk["r_min"], pk["r_max"], meta["dt"],
                               load_timeseries(run)["step"], pump["frame_steps"],
                               shape_snap["x"], shape_snap["step"])
summary.update({
    "scene": sm.wildcards.scene, "variant": sm.wildcards.variant, "preset": spec["preset"],
    "seed": spec["seed"], "viscosity": spec["fluid"]["viscosity"],
    "n_particles": meta["n_particles"], "particles_sph": meta["particles_sph"],
    "steps": meta["steps"], "dt": meta["dt"], "wall_s": meta["wall_s"],
    # run.keep_stopped: a run a guard stopped is a result, its claims cannot pass
    "status": meta["status"], "stop_cause": meta.get("stop_cause") or "",
    "threads": meta["threads"], "tip0": g["tip0"], "height": g["height"],
    "notch_width": g["notch_width"], "piston_speed": pump["piston_speed"],
})
tips.to_csv(sm.output.tips, index=False)
Path(sm.output.summary).write_text(json.dumps(summary, indent=1, default=float))
