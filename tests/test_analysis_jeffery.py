"""analysis.jeffery: the analytical rotation of a rigid inclusion in simple shear."""

import numpy as np
import pytest
from scipy.integrate import solve_ivp

from analysis.jeffery import (
    compare,
    jeffery_angle_deg,
    jeffery_rate,
    rotation_at,
    shape_factor,
)


@pytest.mark.parametrize("R", [1.0, 2.0, 5.0, 20.0])
def test_closed_form_solves_the_rate_equation(R):
    sol = solve_ivp(lambda g, p: [jeffery_rate(np.degrees(p[0]), R)], (0, 3),
                    [0.0], rtol=1e-10, atol=1e-12, dense_output=True)
    g = np.linspace(0, 3, 13)
    assert jeffery_angle_deg(g, R) == pytest.approx(np.degrees(sol.sol(g)[0]), abs=1e-6)


def test_known_values_and_thesis_form():
    assert jeffery_angle_deg(0.5, 1.0) == pytest.approx(np.degrees(0.25))  # square: gamma / 2
    for R in (2.0, 5.0, 10.0):
        # eq 8-11 read with sqrt(1 - K^2) = 2R / (R^2 + 1)
        k = shape_factor(R)
        assert jeffery_angle_deg(0.5, R) == pytest.approx(
            np.degrees(np.arctan(np.tan(0.5 * np.sqrt(1 - k * k) / 2) / R)))
    # longer blocks rotate less
    a = [float(jeffery_angle_deg(0.5, R)) for R in (1, 2, 3, 5, 10, 20)]
    assert all(x > y for x, y in zip(a, a[1:], strict=False))
    assert a[3] == pytest.approx(1.10, abs=0.01)
    # continuous through 90 deg (one half orbit of a square takes gamma = pi)
    assert jeffery_angle_deg(np.pi, 1.0) == pytest.approx(90.0)
    assert jeffery_angle_deg(1.5 * np.pi, 1.0) == pytest.approx(135.0)
    # from phi0: the same orbit
    assert jeffery_angle_deg(0.3, 3.0, float(jeffery_angle_deg(0.2, 3.0))) == pytest.approx(
        float(jeffery_angle_deg(0.5, 3.0)))


def test_compare_and_interpolation():
    g = np.linspace(0, 0.7, 15)
    meas = 1.1 * jeffery_angle_deg(g, 2.0)
    tab = compare(2.0, g, meas, gammas=(0.5, 0.9))
    assert list(tab.columns) == ["aspect_ratio", "gamma", "measured_deg", "jeffery_deg",
                                 "rel_error"]
    assert len(tab) == 1  # 0.9 is outside the measured range
    assert tab["rel_error"].iloc[0] == pytest.approx(0.1, abs=2e-3)
    assert np.isnan(rotation_at(g, meas, 1.0))
