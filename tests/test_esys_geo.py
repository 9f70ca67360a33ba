"""benchmarks/esys/geo.py: our packing -> ESyS LSMGeometry file with our bond pairs, and back
(no ESyS needed: the file ESyS itself read back is checked by benchmarks/esys/vs_ours.py)."""

import numpy as np
import pytest

from benchmarks.esys import geo
from yade_scripts.bonds import bond_pairs


def _packing(n=60, seed=3):
    rng = np.random.default_rng(seed)
    rad = rng.uniform(0.2, 1.0, n)
    pos = rng.uniform(0.0, 10.0, (n, 2))
    return pos, rad


def test_geo_round_trip(tmp_path):
    pos, rad = _packing()
    pairs = geo.bond_pairs(pos, rad, 1.05)
    tags = geo.row_tags(pos, 10.0, 1.0)
    p = tmp_path / "s.geo"
    geo.write_geo(p, pos, rad, pairs, tags=tags, bond_tag=0, box=(0.0, 0.0, 10.0, 10.0))
    g = geo.read_geo(p)
    assert len(g["radius"]) == len(rad)
    np.testing.assert_array_equal(g["pos"], pos)  # repr: exact round trip
    np.testing.assert_array_equal(g["radius"], rad)
    np.testing.assert_array_equal(g["id"], np.arange(len(rad)))
    np.testing.assert_array_equal(g["tag"], tags)
    np.testing.assert_array_equal(g["bonds"], pairs)
    assert (g["bond_tag"] == 0).all()
    assert g["box"] == (0.0, 0.0, 10.0, 10.0)
    text = p.read_text().splitlines()
    assert text[:7] == ["LSMGeometry 1.2", "BoundingBox 0.0 0.0 0.0 10.0 10.0 0.0",
                        "PeriodicBoundaries 0 0 0", "Dimension 2D", "BeginParticles",
                        "Simple", str(len(rad))]


def test_pairs_are_ours_and_canonical():
    pos, rad = _packing(200, 5)
    p = geo.bond_pairs(pos, rad, 1.05)
    ours = {tuple(sorted(map(int, q))) for q in bond_pairs(pos, rad, 1.05)}
    assert {tuple(q) for q in p.tolist()} == ours and len(p) == len(ours) > 0
    assert (p[:, 0] < p[:, 1]).all()
    assert (np.diff(p[:, 0] * len(rad) + p[:, 1]) > 0).all()
    d = np.linalg.norm(pos[p[:, 0]] - pos[p[:, 1]], axis=1)
    assert (d < 1.05 * (rad[p[:, 0]] + rad[p[:, 1]])).all()
    # every pair within the reach is listed (brute force)
    i, j = np.triu_indices(len(rad), 1)
    dd = np.linalg.norm(pos[i] - pos[j], axis=1)
    assert int((dd < 1.05 * (rad[i] + rad[j])).sum()) == len(p)


def test_row_tags():
    pos = np.array([[1.0, 0.5], [1.0, 5.0], [1.0, 9.5], [1.0, 1.0]])
    np.testing.assert_array_equal(geo.row_tags(pos, 10.0, 1.0), [1, 0, 2, 0])


def test_read_rejects_truncated(tmp_path):
    pos, rad = _packing(5)
    p = tmp_path / "t.geo"
    geo.write_geo(p, pos, rad, np.array([[0, 1]]))
    lines = p.read_text().splitlines()
    p.write_text("\n".join(lines[:8] + lines[9:]))  # one particle line dropped
    with pytest.raises(ValueError):
        geo.read_geo(p)
