"""Snakemake script: chapter-7 analysis tables of one run (fracture traces, blocks, rotation
series, summary with the structure type), via analysis.boudinage.run_summary."""

import json
import sys
from pathlib import Path

from analysis.boudinage import run_summary
from analysis.run_io import load_events, load_snapshots, load_timeseries

sm = snakemake  # noqa: F821 - injected by Snakemake
sys.stderr = open(sm.log[0], "w")
run = Path(sm.input.meta).parent
spec = json.loads((run / "spec.json").read_text())
meta = json.loads(Path(sm.input.meta).read_text())
summary, traces, blocks, rot = run_summary(spec, load_timeseries(run), load_events(run),
                                           load_snapshots(run))
summary.update({"n_particles": meta["n_particles"], "steps": meta["steps"], "dt": meta["dt"],
                "wall_s": meta["wall_s"], "particle_steps_per_s": meta["particle_steps_per_s"],
                "threads": meta["threads"]})
traces.to_csv(sm.output.traces, index=False)
blocks.to_csv(sm.output.blocks, index=False)
rot.to_csv(sm.output.rotation, index=False)
Path(sm.output.summary).write_text(json.dumps(summary, indent=1, default=float))
