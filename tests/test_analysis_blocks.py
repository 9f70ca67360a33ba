"""analysis.blocks on synthetic bonded chains cut at known places."""

import numpy as np
import pytest

from analysis.blocks import (
    block_count_series,
    block_labels,
    find_blocks,
    first_fracture_strain,
    index_of,
    neck_thickness,
    separations,
    thickness_at,
)

LAYER, MATRIX = 1, 0


def layer_chain(cuts=(10, 20), shifts=(0.0, 2.0, 5.0), n=30, rows=3, neck=False):
    """A layer ``rows`` discs thick (radius 0.5, spacing 1) of ``n`` columns, bonded to its
    neighbours except across the columns ``cuts``; segment k shifted by ``shifts[k]`` along x.
    A matrix row below is bonded to the layer (must not join blocks). ``neck``: three loose
    layer discs bridging the second gap. Body ids are shuffled (not row order)."""
    seg = np.searchsorted(np.asarray(cuts), np.arange(n), side="right")
    xs, ys, tags, cols = [], [], [], []
    for r in range(rows):
        for c in range(n):
            xs.append(c + shifts[seg[c]])
            ys.append(float(r))
            tags.append(LAYER)
            cols.append(c)
    for c in range(n):  # matrix row at y = -1
        xs.append(c + shifts[seg[c]])
        ys.append(-1.0)
        tags.append(MATRIX)
        cols.append(c)
    if neck:
        for x in (22.0, 23.0, 24.0):
            xs.append(x)
            ys.append(1.0)
            tags.append(LAYER)
            cols.append(-1)
    m = len(xs)
    pos = np.column_stack([xs, ys, np.zeros(m)])
    ids = np.random.default_rng(1).permutation(m) + 100
    bonds = []
    for i in range(m):
        for j in range(i + 1, m):
            if cols[i] < 0 or cols[j] < 0:
                continue
            d = np.hypot(*(pos[i, :2] - pos[j, :2]))
            same_seg = seg[cols[i]] == seg[cols[j]]
            if d < 1.01 and same_seg:
                bonds.append((ids[i], ids[j]))
    return ids, pos, np.full(m, 0.5), np.array(tags), np.array(bonds)


def test_index_of():
    ids = np.array([7, 3, 9])
    assert index_of(ids, np.array([3, 9, 7, 4])).tolist() == [1, 2, 0, -1]


def test_blocks_of_known_lengths_and_separations():
    ids, pos, rad, tag, bonds = layer_chain()
    lab, tab = find_blocks(ids, pos, rad, tag, bonds, LAYER, 0.0, min_size=5)
    assert len(tab) == 3
    assert tab["n"].tolist() == [30, 30, 30]
    assert tab["length"].to_numpy() == pytest.approx([10.0, 10.0, 10.0])
    assert separations(tab) == pytest.approx([2.0, 3.0])
    assert tab["cx"].to_numpy() == pytest.approx([4.5, 16.5, 29.5])
    assert tab["thickness"].to_numpy() == pytest.approx([3.0, 3.0, 3.0])
    assert tab["angle_deg"].to_numpy() == pytest.approx([0.0, 0.0, 0.0], abs=1e-9)
    assert (lab[tag == MATRIX] == -1).all()
    assert sorted(np.unique(lab[tag == LAYER]).tolist()) == [0, 1, 2]


def test_blocks_along_a_dipping_layer():
    ids, pos, rad, tag, bonds = layer_chain()
    a = np.radians(-20.0)
    R = np.array([[np.cos(a), -np.sin(a)], [np.sin(a), np.cos(a)]])
    p = pos.copy()
    p[:, :2] = pos[:, :2] @ R.T
    _, tab = find_blocks(ids, p, rad, tag, bonds, LAYER, -20.0)
    assert tab["length"].to_numpy() == pytest.approx([10.0, 10.0, 10.0])
    assert separations(tab) == pytest.approx([2.0, 3.0])
    assert tab["angle_deg"].to_numpy() == pytest.approx([160.0] * 3)


def test_min_size_drops_small_pieces():
    ids, pos, rad, tag, bonds = layer_chain(cuts=(10, 12), shifts=(0.0, 1.0, 2.0))
    lab = block_labels(ids, tag, bonds, LAYER, min_size=7)  # middle piece: 2 x 3 = 6 discs
    assert lab.max() + 1 == 2
    lab = block_labels(ids, tag, bonds, LAYER, min_size=6)
    assert lab.max() + 1 == 3


def test_neck_thickness_clean_and_necked_gaps():
    ids, pos, rad, tag, bonds = layer_chain(neck=True)
    lab, tab = find_blocks(ids, pos, rad, tag, bonds, LAYER)
    assert len(tab) == 3  # the loose neck discs are no block
    necks = neck_thickness(tab, pos, rad, tag == LAYER)
    assert necks == pytest.approx([0.0, 1.0])
    assert thickness_at(np.array([4.0, 22.0, 50.0]), pos[tag == LAYER], rad[tag == LAYER]) == (
        pytest.approx([3.0, 1.0, 0.0])
    )


def test_first_fracture_strain_and_count_series():
    strain = np.linspace(0.0, 0.1, 11)
    counts = [1, 1, 1, 1, 2, 2, 3, 3, 3, 3, 3]
    assert first_fracture_strain(strain, counts) == pytest.approx(0.04)
    assert first_fracture_strain(strain, counts, threshold=2) == pytest.approx(0.06)
    assert np.isnan(first_fracture_strain(strain, [1] * 11))
    n_broken = [0, 0, 3, 10, 40, 50, 60, 60, 60, 60, 60]
    assert first_fracture_strain(strain, n_broken, threshold=5) == pytest.approx(0.03)
    snaps = []
    for step, cuts in ((0, (100, 101)), (10, (10, 101)), (20, (10, 20))):
        ids, pos, rad, tag, bonds = layer_chain(cuts=cuts)
        snaps.append({"step": step, "ids": ids, "tag": tag, "bonds": bonds})
    ser = block_count_series(snaps, LAYER)
    assert ser["n_blocks"].tolist() == [1, 2, 3]


def test_thickness_profile_of_a_pinched_layer():
    from analysis.blocks import thickness_profile

    ids, pos, rad, tag, bonds = layer_chain(cuts=(100, 101), shifts=(0.0, 0.0, 0.0))
    keep = ~((tag == LAYER) & (np.abs(pos[:, 0] - 15.0) < 0.1) & (pos[:, 1] > 0.5))
    m = keep & (tag == LAYER)  # column x = 15 keeps only its lowest disc
    st, th = thickness_profile(pos[m], rad[m], 0.0, spacing=0.5, margin=1.0)
    assert st[0] == pytest.approx(0.5) and st[-1] == pytest.approx(28.5)
    assert th.min() == pytest.approx(1.0) and th.max() == pytest.approx(3.0)
    assert st[np.argmin(th)] == pytest.approx(15.0)
