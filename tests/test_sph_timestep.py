"""Time-step control: each limit, the reported criterion, safety factors, refusal up front."""

import math

import pytest

from sph_plugin import SPHRefusedError, TimestepControl
from sph_plugin.cases import PoiseuilleCase
from sph_plugin.timestep import CRITERIA, choose_dt, limits, select_dt


@pytest.mark.parametrize(
    "args, expect",
    [
        ((1e-3, 10.0, 1.0, 1e-6, 0.0), "cfl"),  # fast sound, little viscosity
        ((1e-3, 0.1, 0.0, 10.0, 0.0), "viscous"),  # very viscous
        ((1e-3, 0.01, 0.0, 0.0, 1e6), "force"),  # huge acceleration
    ],
)
def test_limiting_criterion_and_value(args, expect):
    ctl = TimestepControl()
    h, c, v, nu, a = args
    dt, name = choose_dt(h, c, v, nu, a, ctl)
    assert name == expect
    lim = limits(h, c, v, nu, a, ctl)
    assert dt == pytest.approx(min(lim.values()))
    expected = {
        "cfl": 0.25 * h / (c + v),
        "viscous": 0.125 * h * h / nu if nu else math.inf,
        "force": 0.25 * math.sqrt(h / a) if a else math.inf,
    }[expect]
    assert dt == pytest.approx(expected)
    # the numba rule the step loop calls (choose_dt wraps it) agrees
    dt_nb, code = select_dt(h, c, v, nu, a, ctl.cfl, ctl.viscous, ctl.force, ctl.factor,
                            ctl.dt_max)
    assert dt_nb == pytest.approx(dt) and CRITERIA[code] == name


def test_factor_and_cap():
    ctl = TimestepControl(factor=0.5)
    dt, name = choose_dt(1e-3, 10.0, 0.0, 0.0, 0.0, ctl)
    assert dt == pytest.approx(0.5 * 0.25 * 1e-3 / 10.0) and name == "cfl"
    dt, name = choose_dt(1e-3, 10.0, 0.0, 0.0, 0.0, TimestepControl(dt_max=1e-7))
    assert dt == 1e-7 and name == "dt_max"


def test_solver_reports_the_limit_and_refuses_hopeless_runs():
    case = PoiseuilleCase(n_across=10)
    solver = case.make_solver()
    solver.step()
    assert solver.last_criterion == "viscous"
    assert solver.last_dt == pytest.approx(0.125 * case.h**2 / case.nu, rel=1e-3)
    plan = solver.plan(1.0)
    assert plan.criterion == "viscous"
    with pytest.raises(SPHRefusedError) as info:
        solver.run(1000.0, max_steps=10_000)
    err = info.value
    assert err.criterion == "viscous"
    assert err.n_steps == pytest.approx(1000.0 / plan.dt, rel=1e-3)
    assert "refused" in err.reason and "viscous" in err.reason
    assert solver.step_count == 1  # nothing was run
