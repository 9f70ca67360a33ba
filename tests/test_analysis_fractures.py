"""analysis.fractures on synthetic break events with known traces."""

import numpy as np
import pandas as pd
import pytest

from analysis.fractures import classify_mode, cluster_events, fracture_traces, mean_angle


def line_events(x0, y0, angle_deg, n, spacing, step=100, tensile_every=1, jitter=0.0, rng=None):
    a = np.radians(angle_deg)
    t = np.arange(n) * spacing
    x = x0 + t * np.cos(a)
    y = y0 + t * np.sin(a)
    if jitter:
        x = x + rng.normal(0, jitter, n)
        y = y + rng.normal(0, jitter, n)
    mode = ["tensile" if k % tensile_every == 0 else "shear" for k in range(n)]
    return pd.DataFrame(
        {"step": step, "id1": np.arange(n), "id2": np.arange(n) + 1000, "x": x, "y": y,
         "nx": 1.0, "ny": 0.0, "mode": mode}
    )


@pytest.fixture
def two_lines():
    rng = np.random.default_rng(0)
    a = line_events(0.0, 0.0, 80.0, 30, 0.5, jitter=0.05, rng=rng)  # all tensile
    b = line_events(50.0, 0.0, 30.0, 40, 0.5, tensile_every=2, jitter=0.05, rng=rng)  # 50 %
    lone = pd.DataFrame({"step": [5], "id1": [1], "id2": [2], "x": [100.0], "y": [100.0],
                         "nx": [0.0], "ny": [1.0], "mode": ["shear"]})
    return pd.concat([a, b, lone], ignore_index=True)


def test_two_lines_give_two_traces_with_their_angles(two_lines):
    labels, tab = fracture_traces(two_lines, mean_radius=0.5, layer_angle_deg=0.0)
    assert len(np.unique(labels)) == 3  # two lines + the lone event
    assert len(tab) == 2  # the lone event is below min_events
    tab = tab.sort_values("n_events").reset_index(drop=True)
    a, b = tab.iloc[0], tab.iloc[1]  # 30 and 40 events
    assert a["n_events"] == 30 and b["n_events"] == 40
    assert a["orientation_deg"] == pytest.approx(80.0, abs=1.0)
    assert b["orientation_deg"] == pytest.approx(30.0, abs=1.0)
    assert a["angle_to_layer_deg"] == pytest.approx(80.0, abs=1.0)
    assert a["angle_to_sigma1_deg"] == pytest.approx(10.0, abs=1.0)
    assert b["angle_to_sigma1_deg"] == pytest.approx(60.0, abs=1.0)
    assert a["length"] == pytest.approx(29 * 0.5, abs=0.3)
    assert b["length"] == pytest.approx(39 * 0.5, abs=0.3)
    assert a["mode"] == "tensile" and b["mode"] == "hybrid"
    assert b["frac_tensile"] == pytest.approx(0.5)
    # event-weighted mean angle to the layer
    assert mean_angle(tab) == pytest.approx((30 * 80 + 40 * 30) / 70, abs=1.0)


def test_angles_relative_to_a_dipping_layer_and_wrap():
    ev = line_events(0.0, 0.0, 80.0, 20, 0.5)
    _, tab = fracture_traces(ev, 0.5, layer_angle_deg=-10.0)
    assert tab["angle_to_layer_deg"].iloc[0] == pytest.approx(90.0, abs=1e-6)
    ev = line_events(0.0, 0.0, 175.0, 20, 0.5)
    _, tab = fracture_traces(ev, 0.5, layer_angle_deg=5.0, sigma1_angle_deg=90.0)
    assert tab["orientation_deg"].iloc[0] == pytest.approx(175.0, abs=1e-6)
    assert tab["angle_to_layer_deg"].iloc[0] == pytest.approx(10.0, abs=1e-6)
    assert tab["angle_to_layer_signed_deg"].iloc[0] == pytest.approx(-10.0, abs=1e-6)
    assert tab["angle_to_sigma1_deg"].iloc[0] == pytest.approx(85.0, abs=1e-6)
    # a trace normal to a horizontal layer crosses it over its whole length
    ev = line_events(0.0, 0.0, 90.0, 11, 0.5)
    _, tab = fracture_traces(ev, 0.5)
    assert tab["extent_across_layer"].iloc[0] == pytest.approx(5.0)


def test_link_distance_and_step_window():
    a = line_events(0.0, 0.0, 0.0, 10, 1.0, step=100)
    b = line_events(10.0, 0.0, 0.0, 10, 1.0, step=900)  # continues the line, later
    ev = pd.concat([a, b], ignore_index=True)
    assert len(np.unique(cluster_events(ev, 1.25))) == 1
    assert len(np.unique(cluster_events(ev, 0.9))) == 20  # below the spacing: all apart
    lab = cluster_events(ev, 1.25, step_window=500)
    assert len(np.unique(lab)) == 2
    assert (lab[:10] == lab[0]).all() and (lab[10:] == lab[10]).all()


def test_mode_thresholds_and_empty():
    assert classify_mode(1.0) == "tensile" and classify_mode(0.75) == "tensile"
    assert classify_mode(0.0) == "shear" and classify_mode(0.25) == "shear"
    assert classify_mode(0.5) == "hybrid"
    empty = line_events(0, 0, 0, 0, 1.0)
    labels, tab = fracture_traces(empty, 0.5)
    assert len(labels) == 0 and len(tab) == 0
    assert np.isnan(mean_angle(tab))


def test_crossing_traces_drop_the_layer_edge_artefact():
    """A thin layer (thickness 2, direction -10 deg) with one crack through it (normal to the
    layer, 5 breaks across) and a row of breaks along its lower edge (12 breaks, 0.5 apart):
    the unfiltered event-weighted mean angle is pulled towards the layer; keeping traces that
    span >= half the thickness leaves the crack, at 90 deg to the layer."""
    from analysis.fractures import crossing_traces

    lay = -10.0
    u = np.array([np.cos(np.radians(lay)), np.sin(np.radians(lay))])
    n = np.array([-u[1], u[0]])
    across = pd.DataFrame({"step": 1, "id1": range(5), "id2": range(100, 105),
                           "x": 10 * u[0] + np.linspace(-0.9, 0.9, 5) * n[0],
                           "y": 10 * u[1] + np.linspace(-0.9, 0.9, 5) * n[1],
                           "nx": 1.0, "ny": 0.0, "mode": "tensile"})
    s = np.arange(12) * 0.5
    edge = pd.DataFrame({"step": 2, "id1": range(5, 17), "id2": range(105, 117),
                         "x": -20 * u[0] + s * u[0] - 1.0 * n[0],
                         "y": -20 * u[1] + s * u[1] - 1.0 * n[1],
                         "nx": 0.0, "ny": 1.0, "mode": "shear"})
    _, tab = fracture_traces(pd.concat([across, edge], ignore_index=True), mean_radius=0.4,
                             layer_angle_deg=lay)
    assert len(tab) == 2
    assert mean_angle(tab) == pytest.approx((5 * 90.0 + 12 * 0.0) / 17, abs=1.0)
    cross = crossing_traces(tab, thickness=2.0)
    assert len(cross) == 1 and int(cross["n_events"].iloc[0]) == 5
    assert mean_angle(cross) == pytest.approx(90.0, abs=1e-6)
    assert cross["extent_across_layer"].iloc[0] == pytest.approx(1.8)
    assert len(crossing_traces(tab, thickness=4.0)) == 0  # 1.8 < 0.5 x 4


def test_layer_events_and_broken_count():
    from analysis.fractures import broken_count_at, layer_events

    ev = pd.DataFrame({"step": [10, 20, 30, 40], "id1": [1, 1, 3, 2], "id2": [2, 3, 4, 5],
                       "x": 0.0, "y": 0.0, "nx": 1.0, "ny": 0.0, "mode": "tensile"})
    ids, tags = [1, 2, 3, 4, 5], [1, 1, 2, 2, 1]  # 3, 4 elastic matrix
    lay = layer_events(ev, ids, tags, 1)
    assert lay["step"].tolist() == [10, 40]  # (1,2) and (2,5); (1,3), (3,4) involve matrix
    assert broken_count_at([0, 10, 35, 40, 100], lay["step"]).tolist() == [0, 1, 1, 2, 2]


def test_axial_mean_wraps_and_measures_coherence():
    from analysis.geometry import axial_mean

    m, r = axial_mean([170.0, 10.0])
    assert min(m, 180 - m) == pytest.approx(0.0, abs=1e-9)  # not 90: axes wrap at 180
    assert r == pytest.approx(np.cos(np.radians(20.0)))
    m, r = axial_mean([0.0, 90.0])
    assert r == pytest.approx(0.0, abs=1e-12)


def test_crack_orientation_from_bond_normals_ignores_the_midpoint_spread():
    """Breaks whose midpoints spread along a -10 deg layer (PCA: 0 deg to the layer) but whose
    bond normals lie along the layer +/- 20 deg (the bonds were pulled apart along the layer):
    the crack they open runs across the layer (direction 80 deg): 90 deg to the layer, 10 deg
    to a vertical sigma_1; the coherence is the mean cosine of the doubled deviations."""
    lay = -10.0
    u = np.array([np.cos(np.radians(lay)), np.sin(np.radians(lay))])
    s = np.arange(12) * 0.4
    dev = np.tile([-20.0, 20.0], 6)
    nrm = np.radians(lay + dev)
    ev = pd.DataFrame({"step": 1, "id1": range(12), "id2": range(100, 112),
                       "x": s * u[0], "y": s * u[1], "nx": np.cos(nrm), "ny": np.sin(nrm),
                       "mode": "tensile"})
    _, tab = fracture_traces(ev, mean_radius=0.4, layer_angle_deg=lay, sigma1_angle_deg=90.0)
    assert len(tab) == 1
    t = tab.iloc[0]
    assert t["angle_to_layer_deg"] == pytest.approx(0.0, abs=1e-6)  # PCA follows the spread
    assert t["angle_to_layer_normals_deg"] == pytest.approx(90.0, abs=1e-6)
    assert t["angle_to_sigma1_normals_deg"] == pytest.approx(10.0, abs=1e-6)
    assert t["normal_coherence"] == pytest.approx(np.cos(np.radians(40.0)))
