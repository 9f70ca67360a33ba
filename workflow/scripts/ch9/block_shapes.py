"""Snakemake script: the shape class of every boudin block in a run's final snapshot."""

import json
import sys
from pathlib import Path

import numpy as np

from analysis.block_shape import SHAPE_COLUMNS, block_shapes
from analysis.blocks import find_blocks
from analysis.boudinage import LAYER_TAG
from analysis.run_io import load_snapshot, snapshot_paths

sm = snakemake  # noqa: F821 - injected by Snakemake
sys.stderr = open(sm.log[0], "w")
run = Path(sm.input.meta).parent
spec = json.loads((run / "spec.json").read_text())
last = load_snapshot(snapshot_paths(run)[-1])
pos = np.asarray(last["pos"])[:, :2]
# block membership does not depend on the layer angle (only their numbering does)
lab, _ = find_blocks(last["ids"], pos, last["radius"], last["tag"], last["bonds"], LAYER_TAG)
t = block_shapes(pos, last["radius"], lab)
t.insert(0, "run", f"{spec['scene']}/{spec['variant']}")
t.insert(1, "n_blocks_run", int(lab.max() + 1) if lab.size else 0)
t[["run", "n_blocks_run", *SHAPE_COLUMNS]].to_csv(sm.output[0], index=False)
