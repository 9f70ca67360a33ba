"""Region tagging of packings by geometry (no YADE)."""

from __future__ import annotations

import numpy as np
import pytest

from packing.generate import generate
from packing.regions import (
    TAGS,
    boundary_rows,
    layer_stack,
    marker_lines,
    notch_and_column,
    oblique_layer,
    rectangle_block,
)


@pytest.fixture(scope="module")
def pk():
    return generate(80.0, 40.0, 0.2, 1.0, seed=11, log=lambda *_: None)


def _area(mask, rad):
    return np.pi * np.sum(rad[mask] ** 2)


def test_oblique_layer_shapes(pk):
    pos, rad = pk["pos"], pk["radius"]
    phi = pk["quality"]["solid_fraction"]
    c, dip, t, L = (40.0, 20.0), 20.0, 4.0, 40.0
    open_ = oblique_layer(pos, c, dip, t, ends="open")
    sq = oblique_layer(pos, c, dip, t, L, "square_welded")
    rd = oblique_layer(pos, c, dip, t, L, "round_welded")
    assert rd.sum() < sq.sum() < open_.sum()
    assert np.all(sq[rd]) and np.all(open_[sq])  # nested
    # areas of the shapes times the solid fraction, within 12 %
    assert _area(sq, rad) == pytest.approx(phi * t * L, rel=0.12)
    assert _area(rd, rad) == pytest.approx(phi * (t * (L - t) + np.pi * t * t / 4), rel=0.12)
    # layer centres lie within t/2 of the dipping line
    a = np.radians(dip)
    v = -(pos[sq, 0] - c[0]) * np.sin(a) + (pos[sq, 1] - c[1]) * np.cos(a)
    assert np.abs(v).max() <= t / 2
    with pytest.raises(ValueError):
        oblique_layer(pos, c, dip, t, L, "wavy")


def test_block_stack_notch_rows_markers(pk):
    pos, rad = pk["pos"], pk["radius"]
    phi = pk["quality"]["solid_fraction"]
    blk = rectangle_block(pos, (40, 20), 20.0, 2.0)
    assert _area(blk, rad) == pytest.approx(phi * 20 * 10, rel=0.12)
    tags = layer_stack(pos, (0, 10, 30, 40))
    assert set(np.unique(tags)) == {TAGS["bottom"], TAGS["middle"], TAGS["top"]}
    nc = notch_and_column(pos, 30.0, 40.0, 4.0, 6.0, 4.0, 10.0)
    assert not (nc["notch"] & nc["block"]).any() and not (nc["column"] & nc["block"]).any()
    assert nc["notch"].sum() > 0 and nc["column"].sum() > 0
    left = boundary_rows(pos, rad, (0, 80, 0, 40), "left", depth=0.01)
    assert left.sum() >= 40 / 2.0 / 2 and np.all(pos[left, 0] - rad[left] <= 0.01)
    mk = marker_lines(pos, rad, 10.0, "vertical")
    d = np.abs((pos[mk, 0] + 5.0) % 10.0 - 5.0)
    assert np.all(d <= rad[mk]) and mk.sum() > 0
