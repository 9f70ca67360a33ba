"""analysis.shear_boudinage on synthetic runs with known answers: the bulk deformation from
wall positions, lambda_m of the material line along the layer, lambda_b from blocks and gaps,
the departure factor, folding of the centre line, rise-then-fall of delta."""

import numpy as np
import pandas as pd
import pytest

from analysis.shear_boudinage import (
    bulk_deformation,
    centre_line_deviation,
    model_stretch,
    rises_then_falls,
    strain_series,
)
from tests.test_analysis_blocks import layer_chain


def shear_ts(gammas, h=20.0, w=30.0, ext=None):
    g = np.asarray(gammas, float)
    e = np.zeros(len(g)) if ext is None else np.asarray(ext, float)
    return pd.DataFrame({"step": np.arange(len(g)) * 100, "time": np.arange(len(g)) * 1.0,
                         "left_pos": -0.5 * w * e, "right_pos": w + 0.5 * w * e,
                         "bottom_pos": np.zeros(len(g)), "top_pos": np.full(len(g), h),
                         "top_shear_pos": 15.0 + 0.5 * g * h,
                         "bottom_shear_pos": 15.0 - 0.5 * g * h})


def test_bulk_deformation_and_model_stretch():
    b = bulk_deformation(shear_ts([0.0, 0.5, 1.0], ext=[0.0, 0.1, 0.2]))
    assert b["gamma"].tolist() == pytest.approx([0.0, 0.5, 1.0])
    assert b["extension"].tolist() == pytest.approx([0.0, 0.1, 0.2])
    assert b["F_xx"].tolist() == pytest.approx([1.0, 1.1, 1.2])
    # a line at theta in simple shear gamma: |F u|^2 = 1 + 2 g sin cos + g^2 sin^2
    th = np.radians(10.0)
    lam, now = model_stretch(1.0, 1.24, 1.0, 10.0)
    assert lam == pytest.approx(1 + 2 * 1.24 * np.sin(th) * np.cos(th) + (1.24 * np.sin(th)) ** 2)
    turned = np.arctan(np.sin(th) / (np.cos(th) + 1.24 * np.sin(th)))
    assert now == pytest.approx(np.degrees(turned))
    # shear in the dip direction shortens the line first
    assert model_stretch(1.0, 0.5, 1.0, -10.0)[0] < 1.0
    # horizontal line: no stretch in simple shear
    assert model_stretch(1.0, 2.0, 1.0, 0.0)[0] == pytest.approx(1.0)


def snap(step, cuts, shifts):
    ids, pos, rad, tag, bonds = layer_chain(cuts=cuts, shifts=shifts)
    return {"step": step, "ids": ids, "pos": pos, "radius": rad, "tag": tag, "bonds": bonds}


def test_strain_series_of_separating_blocks():
    """A horizontal layer 30 long (radii included) cut into 3 blocks of 10 that separate by 2
    and 3: lambda_b = (35 / 30)^2; the model stretches horizontally by 1.2 (lambda_m 1.44)."""
    s0 = snap(0, (100,), (0.0, 0.0))  # no cut
    s0["bonds"] = np.zeros((0, 2), int)  # the first snapshot is before the bonding step
    s1 = snap(100, (10, 20), (0.0, 2.0, 5.0))
    ts = shear_ts([0.0, 0.0], ext=[0.0, 0.2])
    st = strain_series([s0, s1], bulk_deformation(ts), 0.0)
    assert np.isnan(st["lambda_b"].iloc[0]) and st["n_blocks"].iloc[0] == 0
    r = st.iloc[1]
    assert r["n_blocks"] == 3
    assert r["total_separation"] == pytest.approx(5.0)
    assert r["lambda_b"] == pytest.approx((35 / 30) ** 2)
    assert r["lambda_m"] == pytest.approx(1.44)
    assert r["delta"] == pytest.approx((1.44 - (35 / 30) ** 2) / (35 / 30) ** 2)


def test_centre_line_deviation_straight_and_folded():
    x = np.repeat(np.arange(0.0, 60.0, 0.5), 5)
    y = np.tile(np.linspace(-2, 2, 5), len(x) // 5)
    pos = np.column_stack([x, y])
    assert centre_line_deviation(pos, np.full(len(x), 0.25), 0.0, 4.0) < 1e-9
    folded = pos.copy()
    folded[:, 1] += 3.0 * np.sin(2 * np.pi * x / 30.0)  # amplitude 3 = 0.75 thickness
    dev = centre_line_deviation(folded, np.full(len(x), 0.25), 0.0, 4.0)
    assert 0.5 < dev < 0.85
    # along a tilted layer: the same answer in its own frame
    a = np.radians(15.0)
    rot = folded @ np.array([[np.cos(a), np.sin(a)], [-np.sin(a), np.cos(a)]])
    assert centre_line_deviation(rot, np.full(len(x), 0.25), 15.0, 4.0) == pytest.approx(
        dev, rel=0.1)


def test_rises_then_falls():
    x = np.linspace(1.0, 1.5, 11)
    assert rises_then_falls(x, -(x - 1.2) ** 2)["shape"] == "rise-fall"
    r = rises_then_falls(x, -(x - 1.2) ** 2)
    assert r["peak_x"] == pytest.approx(1.2)
    assert rises_then_falls(x, x)["shape"] == "rising"
    assert rises_then_falls(x, -x)["shape"] == "falling"
    assert rises_then_falls(x[:2], x[:2])["shape"] == "flat"
