"""Snakemake script: the boudins of one ch. 6.4 three-layer run at its final state (the
comparison state eps_yy = loading.final_strain; analysis.sph_boudinage.boudin_summary):
summary.json (blocks, gaps, fluid in the gaps, necks, structure type, the walls' strains) and
blocks.csv."""

import json
import sys
from pathlib import Path

from analysis.run_io import (
    fluid_snapshot_paths,
    load_fluid,
    load_snapshot,
    load_timeseries,
    snapshot_paths,
)
from analysis.sph_boudinage import boudin_summary, wall_strains

sm = snakemake  # noqa: F821 - injected by Snakemake
sys.stderr = open(sm.log[0], "w")
run = Path(sm.input.meta).parent
spec = json.loads(Path(sm.input.spec).read_text())
meta = json.loads(Path(sm.input.meta).read_text())
snap = load_snapshot(snapshot_paths(run)[-1])
fluid = load_fluid(fluid_snapshot_paths(run)[-1])
if fluid["step"] != snap["step"]:
    raise ValueError(f"{run}: last DEM snapshot at step {snap['step']}, fluid at "
                     f"{fluid['step']}")
summary, blocks = boudin_summary(snap, fluid["x"], spec["packing"]["height"],
                                 0.5 * spec["fluid"]["dx"])
eps = wall_strains(load_timeseries(run)).iloc[-1]
summary.update({
    "scene": sm.wildcards.scene, "variant": sm.wildcards.variant, "preset": spec["preset"],
    "seed": spec["seed"], "viscosity": spec["fluid"]["viscosity"], "state_step": snap["step"],
    "eps_xx": float(eps["eps_xx"]), "eps_yy": float(eps["eps_yy"]),
    "eps_yy_planned": spec["loading"]["final_strain"],
    "layer_thickness": spec["packing"]["height"], "layer_width": spec["packing"]["width"],
    "n_particles": meta["n_particles"], "particles_sph": meta["particles_sph"],
    "steps": meta["steps"], "dt": meta["dt"], "wall_s": meta["wall_s"],
    # run.keep_stopped: a run a guard stopped is a result, its claims cannot pass
    "status": meta["status"], "stop_cause": meta.get("stop_cause") or "",
    "threads": meta["threads"],
})
blocks.to_csv(sm.output.blocks, index=False)
Path(sm.output.summary).write_text(json.dumps(summary, indent=1, default=float))
