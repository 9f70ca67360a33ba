"""analysis.hydrofrac on synthetic break events with known answers (no YADE)."""

from __future__ import annotations

import numpy as np
import pandas as pd
import pytest

from analysis import hydrofrac as hf

TIP0, NOTCH_X, HALF, LINK = 0.0425, 0.025, 0.002, 1.5e-3


def events(rows) -> pd.DataFrame:
    return pd.DataFrame(rows, columns=["step", "x", "y"]).assign(
        id1=0, id2=1, nx=1.0, ny=0.0, mode="tensile")


def straight_crack(n=40, dy=1e-3, steps_per_break=100, x=NOTCH_X, start=1000):
    """Breaks straight down from the notch bottom, one every ``steps_per_break`` steps."""
    return events([(start + k * steps_per_break, x, TIP0 - k * dy) for k in range(n)])


def test_straight_crack_tip_follows_the_breaks():
    ev = straight_crack()
    cr = hf.crack_events(ev, NOTCH_X, HALF, TIP0, LINK)
    assert len(cr) == 40 and (cr["joined"] == cr["step"]).all()
    tips = hf.tip_series(cr, TIP0, dt=1e-5, steps=np.arange(0, 6001, 1000))
    # tip after step s: the break at step 1000 + 100 k is at TIP0 - k mm
    expect = [TIP0] + [TIP0 - min((s - 1000) // 100, 39) * 1e-3 for s in range(1000, 6001, 1000)]
    assert tips["tip_y"].to_numpy() == pytest.approx(expect, abs=1e-12)
    assert tips["depth"].iloc[-1] == pytest.approx(0.039)
    assert tips["time"].iloc[2] == pytest.approx(2000 * 1e-5)
    # the tip reaches 4 mm above the bottom (y = 0) at the break 39 - 1 = 38.5 -> k = 39
    assert hf.arrival_time(tips, 0.0, 0.004) == pytest.approx(5000 * 1e-5)
    assert np.isnan(hf.arrival_time(tips, 0.0, 0.001))


def test_breaks_not_connected_to_the_notch_are_not_the_crack():
    ev = pd.concat([straight_crack(n=10),
                    events([(500, 0.002, 0.002), (600, 0.003, 0.002)])])  # a corner break
    cr = hf.crack_events(ev, NOTCH_X, HALF, TIP0, LINK)
    assert len(cr) == 10 and cr["y"].min() == pytest.approx(TIP0 - 9e-3)


def test_a_cluster_joins_the_crack_when_a_break_links_it():
    # an isolated cluster deep below breaks early (step 200, 300); the crack reaches it at 2000
    deep = events([(200, NOTCH_X, TIP0 - 0.010), (300, NOTCH_X, TIP0 - 0.011)])
    crack = events([(1000 + 100 * k, NOTCH_X, TIP0 - k * 1e-3) for k in range(9)]
                   + [(2000, NOTCH_X, TIP0 - 0.0092)])
    cr = hf.crack_events(pd.concat([deep, crack]), NOTCH_X, HALF, TIP0, LINK)
    j = dict(zip(cr["y"].round(6), cr["joined"], strict=True))
    assert j[round(TIP0 - 0.011, 6)] == 2000 and j[round(TIP0 - 0.010, 6)] == 2000
    tips = hf.tip_series(cr, TIP0, 1.0, steps=[1500, 1999, 2000])
    assert tips["tip_y"].tolist() == pytest.approx([TIP0 - 5e-3, TIP0 - 8e-3, TIP0 - 0.011])


def test_path_bins_follow_an_inclined_crack():
    ev = events([(k, NOTCH_X + 0.5 * k * 1e-4, TIP0 - k * 1e-4) for k in range(100)])
    cr = hf.crack_events(ev, NOTCH_X, HALF, TIP0, LINK)
    path = hf.crack_path(cr, TIP0, bin_size=2e-3)
    assert len(path) == 5
    # x = notch_x + (tip0 - y) / 2 on the line: the bin means lie on it
    assert path["x"].to_numpy() == pytest.approx(NOTCH_X + 0.5 * (TIP0 - path["y"]), abs=1e-5)


def test_shape_from_fluid_inside_the_crack():
    # fluid filling a 3 mm wide, 20 mm long slot below the notch on a 1 mm lattice (+ notch)
    xs = NOTCH_X + np.array([-1e-3, 0.0, 1e-3])
    ys = TIP0 - (np.arange(20) + 0.5) * 1e-3
    inside = np.array([(x, y) for x in xs for y in ys])
    notch = np.array([(x, TIP0 + 1e-3) for x in xs])
    s = hf.crack_shape(TIP0 - 0.020, TIP0, np.vstack([inside, notch]), 0.5e-3, 1e-6, 2e-3)
    assert s["length"] == pytest.approx(0.020)
    assert s["opening"] == pytest.approx(3e-3)  # 2 mm between centres + one diameter
    assert s["opening_area"] == pytest.approx(60e-6 / 0.020)
    assert s["aspect_ratio"] == pytest.approx(0.020 / 3e-3)
    assert s["n_fluid"] == 60
    assert np.isnan(hf.crack_shape(TIP0, TIP0, notch, 0.5e-3, 1e-6, 2e-3)["aspect_ratio"])


def test_stages_count_pauses_in_the_advance():
    # advance 4 frames, pause 3, advance 2, one quiet frame, advance 2 (merged: pause < 2)
    inc = [1, 1, 1, 1, 0, 0, 0, 1, 1, 0, 1, 1]
    depth = np.concatenate([[0.0], np.cumsum(np.array(inc) * 1e-3)])
    st = hf.propagation_stages(depth, min_advance=1e-4, min_pause=2)
    assert st["n_stages"] == 2 and st["pauses"] == [3]
    assert st["stage_frames"] == [(1, 4), (8, 12)]
    assert hf.propagation_stages(depth, 1e-4, min_pause=1)["n_stages"] == 3
    assert hf.propagation_stages(np.zeros(5), 1e-4)["n_stages"] == 0
