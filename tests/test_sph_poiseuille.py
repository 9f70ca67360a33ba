"""2D Poiseuille start-up flow, Morris et al. (1997) set-up, against the series solution.

L = 1e-3 m, nu = 1e-6 m^2/s, rho = 1000 kg/m^3, F = 1e-4 m/s^2 (u_max = 1.25e-5 m/s,
Re = 0.0125), 30 particles across, quintic kernel h = dx, c0 = 10 u_max. Issue 3 target:
relative L2 error of the velocity profile <= 1 % at the start-up times checked and at steady
state. Measured (this commit): 0.47, 0.38, 0.45, 0.64 % at t = 0.0225, 0.045, 0.1125, 0.225 s
and 0.85 % at t = 1 s (steady: the slowest transient mode is down to 5e-5 of u_max).
"""

import numpy as np
import pytest

from sph_plugin.cases import PoiseuilleCase, poiseuille_series, relative_l2
from sph_plugin.state import FLUID

TOL = 0.01  # issue 3: 1 % relative L2
START_UP_TIMES = [0.0225, 0.045, 0.1125, 0.225]


@pytest.fixture(scope="module")
def run_morris():
    case = PoiseuilleCase(n_across=30)
    solver = case.make_solver()
    errors = {}
    for t in START_UP_TIMES + [1.0]:
        solver.run(t)
        errors[t] = case.error(solver)
    return case, solver, errors


def test_series_solution_limits():
    y = np.linspace(0, 1e-3, 101)
    assert np.abs(poiseuille_series(y, 0.0, 1e-3, 1e-6, 1e-4)).max() < 2e-9  # at rest at t = 0
    steady = 1e-4 / (2e-6) * y * (1e-3 - y)
    assert relative_l2(poiseuille_series(y, 50.0, 1e-3, 1e-6, 1e-4), steady) < 1e-12
    assert steady.max() == pytest.approx(1.25e-5)


@pytest.mark.parametrize("t", START_UP_TIMES)
def test_start_up_profile_within_1_percent(run_morris, t):
    _, _, errors = run_morris
    assert errors[t] < TOL, f"relative L2 error {errors[t]:.4%} at t = {t} s"


def test_steady_profile_within_1_percent(run_morris):
    case, solver, errors = run_morris
    assert solver.time == pytest.approx(1.0)
    assert errors[1.0] < TOL
    # also against the pure steady profile and the centre-line speed
    s = solver.state
    f = s.kind == FLUID
    y = s.x[f, 1]
    steady = case.force / (2 * case.nu) * y * (case.width - y)
    assert relative_l2(s.v[f, 0], steady) < TOL
    assert abs(s.v[f, 0].max() / case.u_max - 1.0) < TOL


def test_flow_stays_unidirectional_and_incompressible(run_morris):
    case, solver, _ = run_morris
    s = solver.state
    f = s.kind == FLUID
    assert np.abs(s.v[f, 1]).max() < 1e-3 * case.u_max
    assert np.abs(s.rho[f] / case.rho0 - 1.0).max() < 1e-3
    assert solver.last_criterion == "viscous"
