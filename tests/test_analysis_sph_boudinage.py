"""analysis.sph_boudinage on synthetic layers with known boudins, gaps, necks and fluid."""

from __future__ import annotations

import numpy as np
import pytest

from analysis.sph_boudinage import boudin_summary, fluid_in_gaps

R = 0.5e-3  # disc radius [m]
STEP = 1.9 * R  # lattice spacing: neighbours overlap a little (as bonded discs do), so that
# every station along the layer is covered by a disc (touching discs leave float-exact gaps)


def layer(blocks, rows=3, neck=None):
    """Discs on a square lattice (spacing STEP) of ``rows`` rows; ``blocks`` = list of
    (x_start, n_columns); bonds between lattice neighbours of one block. ``neck``: a single
    row of unbonded-to-blocks discs (x_start, n_columns) bonded among themselves."""
    pos, tag, bonds = [], [], []
    for x0, ncol in blocks + ([neck] if neck else []):
        nr = 1 if neck and (x0, ncol) == neck else rows
        base = len(pos)
        for i in range(ncol):
            for j in range(nr):
                pos.append((x0 + R + i * STEP, R + j * STEP))
                tag.append(1)
        for i in range(ncol):
            for j in range(nr):
                k = base + i * nr + j
                if i + 1 < ncol:
                    bonds.append((k, k + nr))
                if j + 1 < nr:
                    bonds.append((k, k + 1))
    n = len(pos)
    return {"ids": np.arange(n), "pos": np.array(pos), "radius": np.full(n, R),
            "tag": np.array(tag), "bonds": np.array(bonds).reshape(-1, 2)}


def test_three_boudins_with_fluid_in_one_gap():
    # blocks of 10, 6 and 8 columns (length 2R + (n-1) STEP), gaps of 3 mm and 1.5 mm
    lengths = [2 * R + (n - 1) * STEP for n in (10, 6, 8)]
    x1 = lengths[0] + 0.003
    x2 = x1 + lengths[1] + 0.0015
    snap = layer([(0.0, 10), (x1, 6), (x2, 8)])
    fluid = np.array([[lengths[0] + 1e-3, 1.5e-3], [lengths[0] + 2e-3, 2.5e-3],  # gap 1
                      [x2 - 0.7e-3, 5e-3]])  # above gap 2 (outside the layer band)
    s, blocks = boudin_summary(snap, fluid, layer_thickness=2 * R + 2 * STEP,
                               fluid_radius=0.5e-3)
    assert s["n_blocks"] == 3
    assert blocks["length"].to_numpy() == pytest.approx(lengths)
    assert s["block_length_mean"] == pytest.approx(np.mean(lengths))
    assert s["n_gaps"] == 2 and s["n_gaps_open"] == 2
    assert s["n_gaps_with_fluid"] == 1 and s["fluid_in_gaps"] == 2
    assert s["filled_fraction"] == pytest.approx(0.5)
    assert s["n_necks"] == 0 and s["structure"] == "torn"


def test_gap_narrower_than_a_fluid_particle_counts_as_closed():
    # gap 0.5 mm < one fluid diameter (1 mm)
    snap = layer([(0.0, 5), (2 * R + 4 * STEP + 0.5e-3, 5)])
    _, blocks = boudin_summary(snap, np.zeros((0, 2)), 3e-3, 0.5e-3)
    assert fluid_in_gaps(blocks, np.zeros((0, 2)), 1e-3).tolist() == [-1]


def test_blocks_linked_by_a_neck_are_drawn():
    # two blocks 4 mm apart with a one-disc row (not bonded to them) in the gap: a neck of
    # one disc diameter, about 1/3 of the layer thickness
    end = 2 * R + 7 * STEP
    snap = layer([(0.0, 8), (end + 0.004, 8)], neck=(end - 0.5 * R, 5))
    s, _ = boudin_summary(snap, np.zeros((0, 2)), 2 * R + 2 * STEP, 0.5e-3, min_size=6)
    assert s["n_blocks"] == 2
    assert s["n_necks"] == 1 and s["necked_fraction"] == 1.0
    assert s["structure"] == "drawn"


def test_intact_layer_is_one_block():
    s, _ = boudin_summary(layer([(0.0, 20)]), np.zeros((0, 2)), 2 * R + 2 * STEP, 0.5e-3)
    assert s["n_blocks"] == 1 and s["structure"] == "intact" and s["n_gaps"] == 0
    assert s["min_thickness_ratio"] == pytest.approx(1.0)
    assert s["layer_length"] == pytest.approx(2 * R + 19 * STEP)


def test_layer_torn_into_fragments_is_fragmented_not_pinch_and_swell():
    # one block of 8 columns (24 discs) and 10 pairs of discs (20 discs, below min_size)
    frags = [(0.006 + 0.003 * k, 1) for k in range(10)]
    snap = layer([(0.0, 8)] + frags, rows=2)
    s, _ = boudin_summary(snap, np.zeros((0, 2)), 2 * R + STEP, 0.5e-3)
    assert s["n_blocks"] == 1
    assert s["in_blocks_fraction"] == pytest.approx(16 / 36)
    assert s["structure"] == "fragmented"
    # the same block alone: one block holding the whole layer is not fragmented
    alone, _ = boudin_summary(layer([(0.0, 8)], rows=2), np.zeros((0, 2)), 2 * R + STEP,
                              0.5e-3)
    assert alone["in_blocks_fraction"] == 1.0 and alone["structure"] != "fragmented"
