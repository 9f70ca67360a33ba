"""analysis.run_io: loaders of the run directory contract, end to end into the analyses."""

import numpy as np
import pandas as pd

from analysis.blocks import find_blocks
from analysis.fractures import fracture_traces
from analysis.run_io import load_events, load_snapshots, load_timeseries
from tests.test_analysis_blocks import LAYER, layer_chain


def test_loaders_and_pipeline(tmp_path):
    run = tmp_path / "run"
    (run / "snapshots").mkdir(parents=True)
    (run / "work").mkdir()
    for step, cuts in ((2000, (100, 101)), (100, (10, 20))):  # written out of order
        ids, pos, rad, tag, bonds = layer_chain(cuts=cuts)
        np.savez(run / "snapshots" / f"snap_{step}.npz", ids=ids, pos=pos, radius=rad,
                 vel=np.zeros_like(pos), angvel=np.zeros_like(pos),
                 ori=np.zeros((len(ids), 4)), tag=tag, bonds=bonds)
    ev = pd.DataFrame({"step": [10] * 5, "id1": range(5), "id2": range(5, 10),
                       "x": [9.5] * 5, "y": np.arange(5.0) * 0.5, "nx": 1.0, "ny": 0.0,
                       "mode": ["tensile"] * 5})
    ev.to_csv(run / "work" / "events.csv", index=False)  # unfinished run: work/ only
    pd.DataFrame({"step": [0], "time": [0.0]}).to_csv(run / "timeseries.csv", index=False)
    snaps = load_snapshots(run)
    assert [s["step"] for s in snaps] == [100, 2000]
    s = snaps[0]
    _, tab = find_blocks(s["ids"], s["pos"], s["radius"], s["tag"], s["bonds"], LAYER)
    assert len(tab) == 3
    _, tr = fracture_traces(load_events(run), 0.5)
    assert len(tr) == 1 and abs(tr["angle_to_layer_deg"].iloc[0] - 90.0) < 1e-9
    assert len(load_timeseries(run)) == 1
