"""benchmarks/esys/esys_run.py on synthetic ESyS outputs: bond saves -> break events and bond
counts, snapshots in our run-directory format, broken-bond counts compared along strain."""

import json

import numpy as np
import pandas as pd
import pytest

from analysis.run_io import load_events, load_snapshots, load_timeseries
from benchmarks.esys import esys_run


def dump_line(i, j, p1, p2):
    mid = 0.5 * (np.asarray(p1) + np.asarray(p2))
    return f"{i} {j} {p1[0]} {p1[1]} 0 {p2[0]} {p2[1]} 0 {mid[0]} {mid[1]} 0 1\n"


@pytest.fixture()
def esys_dir(tmp_path):
    """Discs 0..3 of radius 0.5; bonds 0-1, 1-2, 2-3 at save 0 (step 0); 1-2 gone at save 1
    (its discs 1.2 apart at save 0: tensile), 2-3 gone at save 2 (0.9 apart: shear)."""
    d = tmp_path / "esys"
    d.mkdir()
    p = {0: (0.0, 0.0), 1: (1.0, 0.0), 2: (2.2, 0.0), 3: (2.2, 0.9)}
    saves = [[(0, 1), (2, 1), (2, 3)], [(0, 1), (2, 3)], [(1, 0)]]  # ESyS may list id1 > id2
    for k, bonds in enumerate(saves):
        (d / f"bonds.dat.{k}.dat").write_text("".join(dump_line(i, j, p[i], p[j])
                                                      for i, j in bonds))
    for step in (0, 200):
        parts = [[i, x, y, 0.5, int(i >= 2), 0.785] for i, (x, y) in p.items()][::-1]
        (d / f"snap_{step}.json").write_text(json.dumps({"step": step, "particles": parts}))
    pd.DataFrame({"step": [0, 50, 100, 150, 200], "time": [0.0, 2, 4, 6, 8],
                  "left_pos": 0.0, "left_force": 0.0, "right_pos": [10, 10.1, 10.2, 10.3, 10.4],
                  "right_force": 0.0, "bottom_pos": 0.0, "bottom_force": 0.0, "top_pos": 5.0,
                  "top_force": 0.0}).to_csv(d / "timeseries.csv", index=False)
    return d


def test_bond_dump_sorts_ids_and_reads_positions(esys_dir):
    b = esys_run.read_bond_dump(esys_dir / "bonds.dat.0.dat")
    assert b[:, :2].tolist() == [[0, 1], [1, 2], [2, 3]]
    assert b[1, 2:].tolist() == [1.0, 0.0, 2.2, 0.0]  # positions swapped with the ids


def test_break_events_step_position_normal_mode(esys_dir):
    ev = esys_run.break_events(esys_run.bond_dumps(esys_dir), 100, np.full(4, 0.5))
    assert ev[["step", "id1", "id2", "mode"]].values.tolist() == [
        [100, 1, 2, "tensile"], [200, 2, 3, "shear"]]
    assert ev.loc[0, ["x", "y", "nx", "ny"]].tolist() == pytest.approx([1.6, 0.0, 1.0, 0.0])
    assert ev.loc[1, ["x", "y", "nx", "ny"]].tolist() == pytest.approx([2.2, 0.45, 0.0, 1.0])


def test_to_run_dir_is_a_run_directory(esys_dir, tmp_path):
    run = tmp_path / "run"
    info = esys_run.to_run_dir(esys_dir, run, every=100)
    assert info == {"n_snapshots": 2, "n_saves": 3, "n_events": 2, "n_bonds0": 3}
    ts = load_timeseries(run)
    # records between saves carry the count of the last save at or before them
    assert ts["n_bonds"].tolist() == [3, 3, 2, 2, 1]
    assert ts["n_broken"].tolist() == [0, 0, 1, 1, 2]
    assert len(load_events(run)) == 2
    snaps = load_snapshots(run)
    assert [s["step"] for s in snaps] == [0, 200]
    assert snaps[0]["ids"].tolist() == [0, 1, 2, 3]  # sorted by id
    assert snaps[0]["tag"].tolist() == [0, 0, 1, 1]
    assert snaps[0]["bonds"].tolist() == [[0, 1], [1, 2], [2, 3]]
    assert snaps[1]["bonds"].tolist() == [[0, 1]]
    assert snaps[1]["pos"].shape == (4, 3)


def test_counts_at_strains_is_the_last_record_at_or_below():
    e = [0.0, 0.01, 0.02, 0.03]
    c = [0, 2, 5, 9]
    got = esys_run.counts_at_strains(e, c, [-0.001, 0.0, 0.015, 0.02, 0.05])
    assert np.isnan(got[0])
    assert got[1:].tolist() == [0, 2, 5, 9]


def test_broken_vs_strain_grid_and_tolerance():
    e = np.linspace(0.0, 0.055, 56)  # records every 0.1 % of strain
    b = np.floor(1000 * np.clip(e - 0.012, 0, None))  # reference: breaks from 1.2 %
    a = 1.15 * b
    a[e >= 0.04] = 1.3 * b[e >= 0.04]  # 30 % off from 4 %
    c = esys_run.broken_vs_strain(e, a, e, b, first_fracture=0.013)
    assert c["strain"].tolist() == pytest.approx([0.02, 0.03, 0.04, 0.05])
    assert c["pass"].tolist() == [True, True, False, False]
    assert c["rel_dev"].iloc[0] == pytest.approx(0.15, abs=1e-9)
    # the grid ends at the shorter run's final strain; no fracture -> no rows
    assert esys_run.broken_vs_strain(e[:35], a[:35], e, b, 0.013)["strain"].max() == (
        pytest.approx(0.03))
    assert esys_run.broken_vs_strain(e, a, e, b, float("nan")).empty
    # zero reference: equal counts pass, others fail
    z = esys_run.broken_vs_strain(e, np.zeros_like(e), e, np.zeros_like(e), 0.0)
    assert z["pass"].all() and z["strain"].iloc[0] == pytest.approx(0.01)


def test_pooled_broken_vs_strain_sums_paired_runs():
    e = np.linspace(0.0, 0.03, 31)
    one = (e, np.floor(100 * e))  # 1, 2, 3 at 1, 2, 3 %
    two = (e[:21], 2 * np.floor(100 * e[:21]))  # shorter run: the grid stops at 2 %
    c = esys_run.pooled_broken_vs_strain([one, two], [one, one], first_fracture=0.005)
    assert c["strain"].tolist() == pytest.approx([0.01, 0.02])
    assert c["a"].tolist() == [3, 6] and c["b"].tolist() == [2, 4]
    assert c["rel_dev"].tolist() == pytest.approx([0.5, 0.5]) and not c["pass"].any()
