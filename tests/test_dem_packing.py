"""Packing generator: quality numbers, determinism, speed of a 20k packing, lattice."""

from __future__ import annotations

import numpy as np
from scipy.spatial import cKDTree

from packing.generate import generate, triangular_lattice


def _min_gap(pos, rad):
    pairs = cKDTree(pos).query_pairs(2 * rad.max(), output_type="ndarray")
    d = np.linalg.norm(pos[pairs[:, 0]] - pos[pairs[:, 1]], axis=1)
    return np.min((d - rad[pairs[:, 0]] - rad[pairs[:, 1]]) / np.minimum(rad[pairs[:, 0]],
                                                                          rad[pairs[:, 1]]))


def test_quality_and_bounds():
    w, h = 40.0, 30.0
    p = generate(w, h, 0.2, 1.0, seed=5, log=lambda *_: None)
    pos, rad, q = p["pos"], p["radius"], p["quality"]
    assert pos.shape == (len(rad), 2)
    assert rad.min() >= 0.2 - 1e-12 and rad.max() <= 1.0 + 1e-12
    assert np.all(pos - rad[:, None] >= -1e-9) and np.all(pos[:, 0] + rad <= w + 1e-9)
    assert np.all(pos[:, 1] + rad <= h + 1e-9)
    assert _min_gap(pos, rad) > -1e-8  # no overlap above 1e-8 of the smaller radius
    assert q["max_overlap_rel"] < 1e-8
    assert q["solid_fraction"] > 0.84  # measured 0.885
    assert q["mean_coordination"] > 4.0  # measured ~5.05 (touching at 1e-6 r_mean)


def test_deterministic_for_a_seed_and_seed_matters():
    a = generate(20.0, 20.0, 0.2, 1.0, seed=3, log=lambda *_: None)
    b = generate(20.0, 20.0, 0.2, 1.0, seed=3, log=lambda *_: None)
    c = generate(20.0, 20.0, 0.2, 1.0, seed=4, log=lambda *_: None)
    assert np.array_equal(a["pos"], b["pos"]) and np.array_equal(a["radius"], b["radius"])
    assert len(c["radius"]) != len(a["radius"]) or not np.array_equal(a["pos"], c["pos"])


def test_20k_packing_quality():
    # the 20k-in-2-minutes target is a benchmark number (quality file `wall_s`: ~0.9 s measured),
    # not a timed test; here the large packing's geometry is checked
    p = generate(190.0, 120.0, 0.2, 1.0, seed=1, log=lambda *_: None)
    q = p["quality"]
    assert len(p["radius"]) > 20000
    assert q["max_overlap_rel"] < 1e-8 and q["solid_fraction"] > 0.84
    assert q["wall_s"] > 0


def test_triangular_lattice_spacing():
    pts = triangular_lattice(10.0, 8.0, 0.5)
    d, _ = cKDTree(pts).query(pts, k=7)
    assert np.allclose(d[:, 1], 0.5)
    inner = (pts[:, 0] > 1) & (pts[:, 0] < 9) & (pts[:, 1] > 1) & (pts[:, 1] < 7)
    assert np.allclose(d[inner, 1:7], 0.5)
