"""Guards stop a run with the right cause, step and particle, and keep the failed state."""

import numpy as np
import pytest

from sph_plugin import Domain, GuardConfig, Solver, SPHConfig, SPHGuardError
from sph_plugin.boundaries import fluid_block

RHO0 = 1000.0
DX = 0.01


def _box(periodic=True, n=12, top_pad=3):
    st = fluid_block((0.0, 0.0), (n * DX, n * DX), DX, RHO0, mu=1e-3)
    if periodic:
        dom = Domain(lo=(0.0, 0.0), hi=(n * DX, n * DX), periodic=(True, True))
    else:
        pad = top_pad * DX
        dom = Domain(lo=(-pad, -pad), hi=(n * DX + pad, n * DX + pad), periodic=(False, False))
    return st, dom


def _solver(st, dom, tmp_path, **guards):
    g = GuardConfig(dump_dir=str(tmp_path), **guards)
    return Solver(st, SPHConfig(domain=dom, h=DX, c0=10.0, rho0=RHO0, guards=g))


def _fire(solver, t_end=1.0):
    with pytest.raises(SPHGuardError) as info:
        solver.run(t_end)
    return info.value


def _check_dump(err, solver):
    assert err.dump_path is not None
    data = np.load(err.dump_path)
    assert str(data["cause"]) == err.cause
    assert int(data["particle"]) == err.particle
    assert np.array_equal(data["x"], err.state.x, equal_nan=True)
    assert err.step == solver.step_count
    assert err.particle_id == int(solver.state.pid[err.particle])


def test_non_finite_velocity(tmp_path):
    st, dom = _box()
    st.v[40, 0] = np.nan
    solver = _solver(st, dom, tmp_path)
    err = _fire(solver)
    assert err.cause == "non_finite"
    assert err.step == 1
    assert not np.all(np.isfinite(err.state.v[err.particle]))
    _check_dump(err, solver)


def test_density_outside_band(tmp_path):
    st, dom = _box()
    st.rho[17] = 1.08 * RHO0  # outside the default 5 % band
    solver = _solver(st, dom, tmp_path)
    err = _fire(solver)
    assert err.cause == "density_band"
    assert err.step == 1
    assert err.particle_id == 17
    assert err.value == pytest.approx(st.rho[17], rel=0.01)
    _check_dump(err, solver)


def test_band_is_configurable(tmp_path):
    st, dom = _box()
    st.rho[17] = 1.08 * RHO0
    solver = _solver(st, dom, tmp_path, density_band=0.2, max_negative_fraction=1.0)
    solver.run(0.002)  # no guard fires within a wider band
    assert solver.step_count > 0


def test_particle_leaving_the_domain(tmp_path):
    st, dom = _box(periodic=False)
    top = int(np.argmax(st.x[:, 1] + 1e-9 * st.x[:, 0]))
    st.v[top] = (0.0, 50.0)
    solver = _solver(st, dom, tmp_path, max_negative_fraction=1.0, density_band=0.5)
    err = _fire(solver)
    assert err.cause == "left_domain"
    assert err.particle_id == top
    assert err.state.x[err.particle, 1] > dom.hi[1]
    assert err.step > 1
    _check_dump(err, solver)


def test_large_fraction_of_negative_pressure(tmp_path):
    st, dom = _box()
    st.rho[:] = 0.995 * RHO0  # uniform tension: the tensile-instability regime
    st.rho[23] = 0.99 * RHO0  # the most negative particle is reported
    solver = _solver(st, dom, tmp_path)
    err = _fire(solver)
    assert err.cause == "negative_pressure"
    assert err.step == 1
    assert err.particle_id == 23
    assert err.value < 0
    _check_dump(err, solver)


def test_small_fraction_of_negative_pressure_is_tolerated(tmp_path):
    st, dom = _box()
    st.rho[:5] = 0.995 * RHO0  # 5 of 144 particles in tension: below the 20 % default
    solver = _solver(st, dom, tmp_path)
    solver.run(0.001)
    assert solver.step_count > 0
