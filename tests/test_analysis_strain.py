"""analysis.strain: Wk of pure / simple / sub-simple shear; stretches and departure factor."""

import numpy as np
import pandas as pd
import pytest

from analysis.blocks import find_blocks, separations
from analysis.strain import (
    departure_factor,
    kinematic_vorticity,
    lambda_layer,
    lambda_model,
    total_separation,
    velocity_gradient,
    wall_extension,
)
from tests.test_analysis_blocks import LAYER, layer_chain


def test_wk_end_members():
    assert kinematic_vorticity([[1.0, 0.0], [0.0, -1.0]]) == pytest.approx(0.0)
    assert kinematic_vorticity([[0.0, 2.0], [0.0, 0.0]]) == pytest.approx(1.0)
    assert kinematic_vorticity(np.diag([1.0, -0.5, -0.5])) == pytest.approx(0.0)
    assert np.isnan(kinematic_vorticity([[0.0, 1.0], [-1.0, 0.0]]))  # rigid rotation


def test_wk_half_for_subsimple_shear_and_apophyses_at_60():
    e = 1.6e-6
    g = 2.0 / np.sqrt(3.0) * e
    L = np.array([[e, g], [0.0, -e]])
    assert kinematic_vorticity(L) == pytest.approx(0.5)
    vals, vecs = np.linalg.eig(L)  # flow apophyses = eigenvectors of L
    cosang = abs(vecs[:, 0] @ vecs[:, 1]) / np.prod(np.linalg.norm(vecs, axis=0))
    assert np.degrees(np.arccos(cosang)) == pytest.approx(60.0)
    # general formula g / sqrt(4 e^2 + g^2)
    assert kinematic_vorticity([[2.0, 5.0], [0.0, -2.0]]) == pytest.approx(5 / np.sqrt(41))


def test_velocity_gradient_fit():
    rng = np.random.default_rng(3)
    x = rng.uniform(-10, 10, (200, 2))
    L = np.array([[1e-3, 2e-3], [0.0, -1e-3]])
    v = x @ L.T + np.array([0.5, -0.2])
    assert velocity_gradient(x, v) == pytest.approx(L, abs=1e-12)


def test_stretches_and_departure_factor():
    lb = lambda_layer([10.0, 10.0, 10.0], [2.0, 3.0], 30.0)
    assert lb == pytest.approx((35 / 30) ** 2)
    lm = lambda_model(40.0, 30.0)
    assert departure_factor(lm, lb) == pytest.approx((64 - 49) / 49)
    assert departure_factor(lb, lb) == pytest.approx(0.0)
    assert total_separation([2.0, -1.0]) == 2.0
    assert total_separation([2.0, -1.0], clip=False) == 1.0


def test_layer_stretch_from_blocks():
    ids, pos, rad, tag, bonds = layer_chain()  # 3 blocks of 10, gaps 2 and 3, initially 30 long
    _, tab = find_blocks(ids, pos, rad, tag, bonds, LAYER)
    lb = lambda_layer(tab["length"], separations(tab), 30.0)
    assert lb == pytest.approx((35 / 30) ** 2)


def test_wall_extension():
    ts = pd.DataFrame({"left_pos": [0.0, -1.0, -2.0], "right_pos": [20.0, 21.0, 22.0]})
    assert wall_extension(ts) == pytest.approx([0.0, 0.1, 0.2])
