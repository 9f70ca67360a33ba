"""analysis.rotation: rigid blocks rotated by known angles; tracking through a split."""

import numpy as np
import pytest

from analysis.rotation import (
    clockwise_rotation,
    fixed_set_rotation_series,
    rigid_rotation_cw,
    rotation_series,
    sign_consistency,
    track_blocks,
)

LAYER = 1


def rot(p, deg_cw, about):
    """Rotate points clockwise by ``deg_cw`` about ``about``."""
    a = -np.radians(deg_cw)
    R = np.array([[np.cos(a), -np.sin(a)], [np.sin(a), np.cos(a)]])
    return (p - about) @ R.T + about


def grid_block(n=20, rows=3, x0=0.0):
    x, y = np.meshgrid(np.arange(n, dtype=float) + x0, np.arange(rows, dtype=float))
    return np.column_stack([x.ravel(), y.ravel()])


def bonds_within(ids, p, groups):
    out = []
    for g in groups:
        for a in g:
            for b in g:
                if a < b and np.hypot(*(p[a] - p[b])) < 1.01:
                    out.append((ids[a], ids[b]))
    return np.array(out)


def snap(step, p, ids, bonds):
    n = len(p)
    return {"step": step, "ids": ids, "pos": np.column_stack([p, np.zeros(n)]),
            "radius": np.full(n, 0.5), "tag": np.full(n, LAYER), "bonds": bonds}


def test_sign_convention():
    assert clockwise_rotation(-5.0, 0.0) == pytest.approx(5.0)  # angle decreased: clockwise
    assert clockwise_rotation(5.0, 0.0) == pytest.approx(-5.0)
    assert clockwise_rotation(178.0, 3.0) == pytest.approx(5.0)  # across the 0/180 fold


@pytest.mark.parametrize("angle", [7.0, -12.0, 30.0])
def test_rigid_block_rotated_clockwise_gives_plus_angle(angle):
    dip = -10.0  # layer dipping 10 degrees down to the right
    p0 = rot(grid_block(), -dip, np.zeros(2))  # rotate the horizontal grid to the dip
    c = p0.mean(axis=0)
    p1 = rot(p0, angle, c)
    ids = np.arange(len(p0)) + 50
    b = bonds_within(ids, p0, [range(len(p0))])
    ser = rotation_series([snap(0, p0, ids, b), snap(1, p1, ids, b)], LAYER, dip)
    assert ser["rotation_deg"].to_numpy() == pytest.approx([0.0, angle], abs=1e-9)
    assert ser["track"].tolist() == [0, 0]
    assert rigid_rotation_cw(p0, p1) == pytest.approx(angle, abs=1e-9)
    for method in ("pca", "rigid"):
        fs = fixed_set_rotation_series(
            [snap(0, p0, ids, b), snap(1, p1, ids, b)], [ids], dip, method=method
        )
        assert fs["rotation_deg"].to_numpy() == pytest.approx([0.0, angle], abs=1e-9)


def test_rigid_rotation_beyond_90_degrees():
    p0 = grid_block()
    assert rigid_rotation_cw(p0, rot(p0, 135.0, np.zeros(2))) == pytest.approx(135.0)


def test_track_blocks_through_a_split():
    a, b, c = np.arange(0, 20), np.arange(20, 30), np.arange(30, 60)
    sets = [
        [np.concatenate([a, b]), c],
        [c, a, b],  # the first block split; order of blocks changed
        [b, c[:25], a],  # c lost 5 particles
    ]
    tracks, parent = track_blocks(sets)
    assert tracks[0].tolist() == [0, 1]
    assert tracks[1].tolist() == [1, 0, 2]
    assert tracks[2].tolist() == [2, 1, 0]
    assert parent == {0: -1, 1: -1, 2: 0}


def test_rotation_series_after_a_split_rotates_each_block():
    left, right = grid_block(10), grid_block(10, x0=12.0)
    p0 = np.vstack([grid_block(10), grid_block(10, x0=10.0)])  # intact: 20 x 3
    nl = len(left)
    ids = np.arange(len(p0)) + 1
    b0 = bonds_within(ids, p0, [range(len(p0))])
    p1 = np.vstack([rot(left, 5.0, left.mean(0)), rot(right, -3.0, right.mean(0))])
    b1 = bonds_within(ids, p1, [range(nl), range(nl, len(p0))])
    ser = rotation_series([snap(0, p0, ids, b0), snap(10, p1, ids, b1)], LAYER, 0.0)
    last = ser[ser["step"] == 10].sort_values("cx")
    assert last["rotation_deg"].to_numpy() == pytest.approx([5.0, -3.0], abs=1e-9)
    assert sorted(last["track"].tolist()) == [0, 1]
    assert last["parent"].tolist().count(0) == 1


def test_sign_consistency():
    r = sign_consistency([5.0, 3.0, -2.0])
    assert r["fraction"] == pytest.approx(2 / 3) and r["majority_sign"] == 1
    assert r["mean_sign"] == pytest.approx(1 / 3)
    w = sign_consistency([5.0, 3.0, -2.0], sizes=[10, 10, 30])
    assert w["fraction"] == pytest.approx(0.6) and w["majority_sign"] == -1
    assert w["mean_sign"] == pytest.approx(-0.2)
    t = sign_consistency([5.0, 0.1, -0.2], tol=0.5)
    assert t["n"] == 1 and t["fraction"] == 1.0
    assert np.isnan(sign_consistency([])["fraction"])


def test_match_blocks_overlap_counts():
    from analysis.rotation import match_blocks

    best, over = match_blocks([np.array([1, 2, 3]), np.array([7, 8])],
                              [np.array([8, 9]), np.array([2, 3, 7]), np.array([40])])
    assert best.tolist() == [1, 0, -1] and over.tolist() == [1, 2, 0]


def test_end_block_excess():
    from analysis.rotation import end_block_excess

    # ends turn 6 and -4 deg (|.| mean 5), inner blocks 1 (n = 30) and -3 (n = 10): mean 1.5
    assert end_block_excess([6.0, 1.0, -3.0, -4.0], [5, 30, 10, 5]) == pytest.approx(3.5)
    assert np.isnan(end_block_excess([1.0, 2.0], [3, 3]))
