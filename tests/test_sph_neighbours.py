"""Cell-list neighbour search against brute force, periodic images, Verlet-skin reuse."""

import numpy as np
import pytest

from sph_plugin import kernels
from sph_plugin.neighbours import CellGrid, NeighbourList


def _brute(x, lo, hi, periodic, support):
    box = np.asarray(hi) - np.asarray(lo)
    d = x[:, None, :] - x[None, :, :]
    for k, per in enumerate(periodic):
        if per:
            d[..., k] -= box[k] * np.rint(d[..., k] / box[k])
    r = np.sqrt((d**2).sum(-1))
    np.fill_diagonal(r, np.inf)
    return {(i, j) for i, j in zip(*np.nonzero(r < support), strict=True)}, d


def _listed(nl):
    return {(i, int(nl.nbr[i, k])) for i in range(nl.n) for k in range(nl.nn[i])}


@pytest.mark.parametrize("periodic", [(True, True), (True, False), (False, False)])
@pytest.mark.parametrize("kernel", ["quintic", "wendland_c2"])
def test_neighbour_list_equals_brute_force(periodic, kernel):
    rng = np.random.default_rng(3)
    lo, hi, h = (0.0, 0.0), (1.0, 0.8), 0.04
    x = rng.uniform(lo, hi, size=(600, 2))
    support = kernels.support_radius(kernel, h)
    skin = 0.2 * support
    grid = CellGrid(lo, hi, periodic, support + skin)
    nl = NeighbourList(grid, len(x), kernel, h, skin=skin)
    nl.update(x)
    pairs, d = _brute(x, lo, hi, periodic, support)
    assert _listed(nl) == pairs
    # cached separation and kernel values
    for i in range(0, 600, 37):
        for k in range(nl.nn[i]):
            j = nl.nbr[i, k]
            assert np.allclose(nl.ndx[i, k], d[i, j], atol=1e-15)
            r = np.linalg.norm(d[i, j])
            assert nl.nw[i, k] == pytest.approx(float(kernels.w(kernel, r, h)), rel=1e-12)
            assert np.allclose(nl.nf[i, k] * nl.ndx[i, k],
                               kernels.grad_w(kernel, d[i, j][None], h)[0], rtol=1e-10,
                               atol=1e-6)


def test_verlet_skin_reuse_gives_the_same_list_as_rebuild():
    rng = np.random.default_rng(4)
    lo, hi, h = (0.0, 0.0), (1.0, 1.0), 0.03
    x = rng.uniform(lo, hi, size=(800, 2))
    support = kernels.support_radius("quintic", h)
    skin = 0.3 * support
    grid = CellGrid(lo, hi, (True, True), support + skin)
    nl = NeighbourList(grid, len(x), "quintic", h, skin=skin)
    nl.update(x)
    for _ in range(5):
        x = x + rng.normal(scale=0.03 * skin, size=x.shape)
        x %= 1.0
        nl.update(x)
        pairs, _ = _brute(x, lo, hi, (True, True), support)
        assert _listed(nl) == pairs
    assert nl.builds < nl.updates  # the skin was actually reused


def test_periodic_box_too_short_is_rejected():
    with pytest.raises(ValueError, match="periodic length"):
        CellGrid((0.0, 0.0), (0.2, 1.0), (True, False), 0.1)
