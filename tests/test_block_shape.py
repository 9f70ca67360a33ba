"""Boudin block shapes (analysis.block_shape) on synthetic blocks of discs with known outlines."""

from __future__ import annotations

import math

import numpy as np
import pandas as pd
import pytest

from analysis.block_shape import LENS_TAPER as LENS
from analysis.block_shape import block_shapes, classify, shape_numbers


def discs_in(inside, half_l: float, half_t: float, angle_deg: float = 20.0, seed: int = 1):
    """Discs (r 0.4-0.5) on a hexagonal lattice of spacing 1 filling the outline ``inside(s, t)``
    (block frame), rotated by ``angle_deg``."""
    rng = np.random.default_rng(seed)
    pts = [(i + 0.5 * (j % 2), j * math.sqrt(3) / 2)
           for j in range(-int(half_t * 2) - 2, int(half_t * 2) + 3)
           for i in range(-int(half_l) - 2, int(half_l) + 3)]
    p = np.array([q for q in pts if inside(*q)])
    a = math.radians(angle_deg)
    rot = np.array([[math.cos(a), -math.sin(a)], [math.sin(a), math.cos(a)]])
    return p @ rot.T + (5.0, -3.0), rng.uniform(0.4, 0.5, len(p))


def rectangle(L, T):
    return lambda s, t: abs(s) <= L / 2 - 0.5 and abs(t) <= T / 2 - 0.5


def ellipse(L, T):
    return lambda s, t: (s / (L / 2 - 0.5)) ** 2 + (t / (T / 2 - 0.5)) ** 2 <= 1.0


def lens(L, T):
    # two circular arcs meeting in points at s = +-L/2
    a, b = L / 2 - 0.5, T / 2 - 0.5
    rad = (a * a + b * b) / (2 * b)
    return lambda s, t: abs(t) <= math.sqrt(max(rad * rad - s * s, 0.0)) - (rad - b)


def test_a_rectangle_is_blocky_with_its_length_and_thickness():
    pos, r = discs_in(rectangle(30, 8), 15, 4)
    sn = shape_numbers(pos, r)
    # outline = rectangle of the outermost disc edges: 30 x 8 within a disc radius or so
    assert sn["length"] == pytest.approx(30.0, abs=1.0)
    assert sn["thickness"] == pytest.approx(8.0 - 0.1, abs=1.0)
    assert sn["rectangularity"] > 0.85 and sn["taper"] > 0.8
    assert classify(sn["rectangularity"], sn["taper"]) == "blocky"


def test_an_ellipse_fills_pi_over_4_and_is_lensoidal():
    pos, r = discs_in(ellipse(30, 10), 15, 5)
    sn = shape_numbers(pos, r)
    assert sn["rectangularity"] == pytest.approx(math.pi / 4, abs=0.06)
    assert sn["taper"] < 0.5
    assert classify(sn["rectangularity"], sn["taper"]) == "lensoidal"


def test_a_pointed_lens_is_lensoidal_and_less_rectangular_than_an_ellipse():
    pos, r = discs_in(lens(30, 10), 15, 5)
    sn = shape_numbers(pos, r)
    assert sn["rectangularity"] < math.pi / 4 - 0.05 and sn["taper"] < 0.35
    assert classify(sn["rectangularity"], sn["taper"]) == "lensoidal"


def test_an_l_shape_is_neither():
    # a rectangle with one end half as thick: square ends (no taper) but a bite out of it
    pos, r = discs_in(lambda s, t: rectangle(30, 10)(s, t) and (s < 0 or t < 0.5), 15, 5)
    sn = shape_numbers(pos, r)
    assert 0.6 < sn["rectangularity"] < 0.8 and sn["taper"] >= 0.55
    assert classify(sn["rectangularity"], sn["taper"]) == "irregular"


def test_block_shapes_one_row_per_block_small_ones_skipped():
    p1, r1 = discs_in(rectangle(20, 6), 10, 3, angle_deg=0.0)
    p2, r2 = discs_in(ellipse(24, 8), 12, 4, angle_deg=0.0)
    p2 = p2 + (40.0, 0.0)
    p3 = np.array([[80.0, 0.0], [81.0, 0.0]])  # a 2-disc fragment
    pos = np.vstack([p1, p2, p3])
    r = np.concatenate([r1, r2, [0.5, 0.5]])
    lab = np.concatenate([np.zeros(len(p1), int), np.ones(len(p2), int), [2, 2]])
    t = block_shapes(pos, r, lab)
    assert list(t["block"]) == [0, 1] and list(t["shape"]) == ["blocky", "lensoidal"]
    assert t["n"].tolist() == [len(p1), len(p2)]


def test_shape_shares_and_most_common_resolved_from_run_scatter():
    from analysis.comparison import most_common, shape_shares

    # three runs: 3 of 4, 2 of 3 and 4 of 5 blocks blocky; a one-block run is no boudinage
    shapes = pd.DataFrame({
        "run": ["a"] * 4 + ["b"] * 3 + ["c"] * 5 + ["d"],
        "shape": ["blocky"] * 3 + ["lensoidal"] + ["blocky", "blocky", "irregular"]
        + ["blocky"] * 4 + ["lensoidal"] + ["lensoidal"]})
    sh = shape_shares(shapes)
    assert list(sh["run"]) == ["a", "b", "c"]
    assert sh["blocky"].tolist() == pytest.approx([0.75, 2 / 3, 0.8])
    mc = most_common(sh, "blocky")
    d = np.array([0.75 - 0.25, 2 / 3 - 0.0, 0.8 - 0.2])  # vs lensoidal, the next on average
    assert mc["next"] == "lensoidal" and mc["leads"]
    assert mc["resolved"] == bool(d.mean() > 2 * d.std(ddof=1) / np.sqrt(3))
    assert not most_common(sh, "lensoidal")["leads"]


def test_pinch_and_swell_cohesion_is_the_highest_majority():
    from analysis.comparison import pinch_and_swell_cohesion

    runs = pd.DataFrame({"cohesion": [0.002] * 3 + [0.005] * 3 + [0.01] * 3,
                         "structure": ["pinch-and-swell"] * 3
                         + ["pinch-and-swell", "pinch-and-swell", "drawn"]
                         + ["pinch-and-swell", "torn", "torn"]})
    c, detail = pinch_and_swell_cohesion(runs)
    assert c == 0.005 and "c=0.01: torn x2, pinch-and-swell x1" in detail
    assert np.isnan(pinch_and_swell_cohesion(runs[runs["cohesion"] == 0.01])[0])


def test_a_parallelogram_is_blocky_along_its_faces():
    # end faces at 60 deg to the long axis (a domino block of an oblique layer)
    cot = 1.0 / math.tan(math.radians(60.0))
    pos, r = discs_in(lambda s, t: abs(s - t * cot) <= 14.5 and abs(t) <= 4.5, 18, 5)
    sn = shape_numbers(pos, r)
    assert sn["face_angle_deg"] == pytest.approx(60.0, abs=10.0)
    assert classify(sn["rectangularity"], sn["taper"]) == "blocky"
    # an ellipse stays lensoidal whatever the direction of the stations
    pe, re = discs_in(ellipse(30, 10), 15, 5)
    assert shape_numbers(pe, re)["taper"] < LENS
