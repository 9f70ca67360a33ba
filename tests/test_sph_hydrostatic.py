"""Hydrostatic water column under gravity: pressure = rho g depth within 2 %, no drift.

Depth 1 m, 20 particles deep, 10 wide, in a tank of virtual boundary particles (pressure
extrapolated from the fluid, Adami et al. 2012), quintic kernel h = dx, c0 = 10 sqrt(g H),
water viscosity plus Monaghan artificial viscosity alpha = 0.2 to damp the acoustic start-up
noise (without it the undamped noise reaches 4 % of the local pressure by t = 2 s). Measured:
worst particle 0.9 % (depth > 3 dx), largest displacement 0.02 dx over 2 s.
"""

import numpy as np
import pytest

from sph_plugin.cases import HydrostaticCase
from sph_plugin.state import FLUID


@pytest.fixture(scope="module")
def column():
    case = HydrostaticCase(n_deep=20, av_alpha=0.2)
    solver = case.make_solver()
    f = solver.state.kind == FLUID
    x_start = solver.state.x[f].copy()
    solver.run(2.0)
    return case, solver, f, x_start


def test_pressure_is_hydrostatic_within_2_percent(column):
    case, solver, f, _ = column
    s = solver.state
    depth = case.depth - s.x[f, 1]
    away = depth > 3 * case.dx  # away from the free surface
    p_exact = case.rho0 * case.g * depth[away]
    rel = np.abs(s.p[f][away] - p_exact) / p_exact
    assert rel.max() < 0.02, f"worst relative pressure error {rel.max():.4f}"


def test_no_drift(column):
    case, solver, f, x_start = column
    s = solver.state
    assert np.abs(s.x[f] - x_start).max() < 0.1 * case.dx
    assert np.abs(s.v[f]).max() < 1e-3 * np.sqrt(case.g * case.depth)
    # the column keeps its height: top row within a tenth of a spacing
    assert abs(s.x[f, 1].max() - (case.depth - 0.5 * case.dx)) < 0.1 * case.dx
