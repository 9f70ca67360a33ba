"""analysis.structure: each rule of the heuristic, its thresholds, and synthetic layers."""

import numpy as np
import pytest

from analysis.blocks import find_blocks, neck_thickness
from analysis.structure import STRUCTURE_TYPES, classify_structure
from tests.test_analysis_blocks import LAYER, layer_chain

T = 3.0  # initial layer thickness


def test_one_block_pinch_and_swell_or_intact():
    assert classify_structure(1, T)["type"] == "pinch-and-swell"
    assert classify_structure(1, T, min_thickness=1.5)["type"] == "pinch-and-swell"
    assert classify_structure(1, T, min_thickness=2.9)["type"] == "intact"
    assert not classify_structure(1, T)["disaggregated"]


def test_no_bonded_block_is_an_unbonded_band_judged_by_its_thinning():
    thinned = classify_structure(0, T, min_thickness=1.4)
    assert thinned["type"] == "pinch-and-swell" and thinned["disaggregated"]
    assert thinned["rule"].startswith("0:")
    assert classify_structure(0, T, min_thickness=2.8)["type"] == "intact"


def test_drawn_vs_torn_by_neck_thickness():
    assert classify_structure(3, T, [1.0, 0.5], [88.0, 85.0])["type"] == "drawn"
    assert classify_structure(3, T, [0.0, 0.0], [88.0, 85.0])["type"] == "torn"
    # threshold: neck_ratio 0.1 of the thickness
    assert classify_structure(2, T, [0.31], [90.0])["type"] == "drawn"
    assert classify_structure(2, T, [0.29], [90.0])["type"] == "torn"
    # half the gaps necked -> drawn; overlapping blocks (NaN) count as clean
    assert classify_structure(3, T, [1.0, 0.0], [90.0])["type"] == "drawn"
    assert classify_structure(4, T, [1.0, np.nan, 0.0], [90.0])["type"] == "torn"


def test_domino_needs_oblique_fractures_and_rotation():
    r = classify_structure(3, T, [0.0, 0.0], [40.0, 45.0], rotations_deg=[8.0, 6.0, 7.0])
    assert r["type"] == "domino" and r["mean_fracture_angle"] == pytest.approx(42.5)
    # oblique but not rotated -> decided by the gaps
    r = classify_structure(3, T, [0.0, 0.0], [40.0, 45.0], rotations_deg=[1.0, -0.5, 0.5])
    assert r["type"] == "torn"
    # rotated but fractures normal to the layer -> not domino
    r = classify_structure(3, T, [1.0, 1.0], [85.0, 89.0], rotations_deg=[8.0, 6.0, 7.0])
    assert r["type"] == "drawn"
    # no rotation data: the angle alone decides; threshold 60 degrees, weighted mean
    assert classify_structure(2, T, [0.0], [59.0])["type"] == "domino"
    assert classify_structure(2, T, [0.0], [61.0])["type"] == "torn"
    assert classify_structure(2, T, [0.0], [30.0, 85.0], fracture_weights=[1, 3])["type"] == "torn"


def test_synthetic_layers_torn_and_drawn():
    for neck, expected in ((False, "torn"), (True, "drawn")):
        ids, pos, rad, tag, bonds = layer_chain(shifts=(0.0, 2.0, 5.0), neck=neck)
        _, tab = find_blocks(ids, pos, rad, tag, bonds, LAYER)
        necks = neck_thickness(tab, pos, rad, tag == LAYER)
        # neck=True bridges one of the two gaps: half the gaps necked -> drawn
        r = classify_structure(len(tab), 3.0, necks, [90.0, 90.0])
        assert r["type"] == expected and r["type"] in STRUCTURE_TYPES
