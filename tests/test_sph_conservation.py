"""Linear and angular momentum conservation without boundaries.

* Closed periodic box full of fluid, random velocities and densities, every formulation on:
  total linear momentum is conserved to round-off over many steps (pair forces are exactly
  antisymmetric and the midpoint integrator preserves linear invariants).
* Free fluid blob (no periodic images in reach, so angular momentum is defined), spinning with
  random perturbations: with the central-force terms (pressure, Monaghan artificial viscosity)
  the total force and the total torque vanish to round-off. The Morris (1997) viscous force is
  along v_ij and the thesis strain-rate force along tau . x_ij, so neither is central: they
  conserve linear but not exactly angular momentum (a property of those formulations, checked
  here as such). Over time the midpoint scheme itself changes L by O(dt^3) per step (measured:
2e-7 relative after 0.01 s with dt = 1e-4 s, second order in dt).
"""

import numpy as np
import pytest

from sph_plugin import Domain, GuardConfig, Solver, SPHConfig, TimestepControl
from sph_plugin.boundaries import fluid_block
from sph_plugin.state import FLUID, ParticleState

RHO0 = 1000.0
DX = 0.01
# fixed step (the test is about conservation, not step control) and guards that tolerate the
# random initial state: these boxes are meant to be rough
COMMON = dict(h=DX, c0=5.0, rho0=RHO0, timestep=TimestepControl(dt_max=1e-4),
              guards=GuardConfig(density_band=0.5, max_negative_fraction=1.0))


def _random_box(seed, periodic=True, n=16, pad=0):
    rng = np.random.default_rng(seed)
    st = fluid_block((0.0, 0.0), (n * DX, n * DX), DX, RHO0, mu=1.0)
    st.x += rng.uniform(-0.1, 0.1, st.x.shape) * DX
    st.v[:] = rng.normal(scale=0.05, size=st.v.shape)
    st.rho[:] = RHO0 * (1.0 + rng.uniform(-0.005, 0.005, st.n))
    st.m[:] = st.m * rng.uniform(0.9, 1.1, st.n)
    st.mu[:] = rng.uniform(0.5, 2.0, st.n)
    lo, hi = (-pad * DX, -pad * DX), ((n + pad) * DX, (n + pad) * DX)
    return st, Domain(lo=lo, hi=hi, periodic=(periodic, periodic))


FORMULATIONS = [
    dict(viscosity="morris"),
    dict(viscosity="strain_rate"),
    dict(viscosity="none", av_alpha=1.0, av_beta=2.0),
    dict(viscosity="morris", av_alpha=1.0, av_beta=2.0, xsph_eps=0.5),
    dict(viscosity="morris", density="summation"),
]


@pytest.mark.parametrize("kw", FORMULATIONS)
def test_linear_momentum_conserved_in_periodic_box(kw):
    st, dom = _random_box(11)
    cfg = SPHConfig(domain=dom, **COMMON, **kw)
    solver = Solver(st, cfg)
    p0 = st.linear_momentum()
    scale = np.sum(st.m * np.linalg.norm(st.v, axis=1))
    solver.run(200 * 1e-4, chunk=50)
    assert solver.step_count == 200
    drift = np.abs(st.linear_momentum() - p0).max() / scale
    assert drift < 1e-13, f"relative linear-momentum drift {drift:.2e}"
    # and the instantaneous total force is zero to round-off
    solver.evaluate()
    f = solver.forces()
    assert np.abs(f.sum(axis=0)).max() < 1e-13 * np.abs(f).sum()


def _blob():
    rng = np.random.default_rng(5)
    st = fluid_block((0.0, 0.0), (12 * DX, 12 * DX), DX, RHO0, mu=1.0)
    keep = np.linalg.norm(st.x - 6 * DX, axis=1) < 6 * DX
    st = ParticleState(x=st.x[keep], v=st.v[keep], rho=st.rho[keep], m=st.m[keep],
                       mu=st.mu[keep], kind=st.kind[keep])
    c = st.x.mean(axis=0)
    r = st.x - c
    st.v[:] = 0.2 * np.stack([-r[:, 1], r[:, 0]], axis=1) / DX * 0.01  # rigid spin
    st.v += rng.normal(scale=0.02, size=st.v.shape)
    st.rho[:] = RHO0 * (1.0 + rng.uniform(0.0, 0.01, st.n))  # compressed: positive pressure
    return st, Domain(lo=(-10 * DX, -10 * DX), hi=(22 * DX, 22 * DX), periodic=(True, True))


def _torque(x, f):
    return float(np.sum(x[:, 0] * f[:, 1] - x[:, 1] * f[:, 0]))


@pytest.mark.parametrize("kw", [dict(viscosity="none"),
                                dict(viscosity="none", av_alpha=1.0, av_beta=2.0)])
def test_central_forces_conserve_angular_momentum_to_round_off(kw):
    st, dom = _blob()
    solver = Solver(st, SPHConfig(domain=dom, **COMMON, **kw))
    solver.evaluate()
    f = solver.forces()
    x = st.x - st.x.mean(axis=0)
    scale = np.sum(np.linalg.norm(x, axis=1) * np.linalg.norm(f, axis=1))
    assert abs(_torque(x, f)) < 1e-13 * scale
    assert np.abs(f.sum(axis=0)).max() < 1e-13 * np.abs(f).sum()
    # over time: linear momentum to round-off; angular momentum changes only through the
    # O(dt^3)-per-step error of the midpoint scheme, so halving dt cuts the drift ~4x
    drifts = []
    for dt in (1e-4, 0.5e-4):
        st, dom = _blob()
        common = dict(COMMON, timestep=TimestepControl(dt_max=dt))
        solver = Solver(st, SPHConfig(domain=dom, **common, **kw))
        p0, l0 = st.linear_momentum(), st.angular_momentum()[0]
        solver.run(0.01, chunk=25)
        pscale = np.sum(st.m * np.abs(st.v).sum(1))
        assert np.abs(st.linear_momentum() - p0).max() < 1e-13 * pscale
        drifts.append(abs(st.angular_momentum()[0] - l0) / abs(l0))
    assert drifts[1] < drifts[0] / 3.0, drifts


@pytest.mark.parametrize("visc", ["morris", "strain_rate"])
def test_viscous_forms_are_not_central(visc):
    st, dom = _blob()
    solver = Solver(st, SPHConfig(domain=dom, **COMMON, viscosity=visc))
    solver.evaluate()
    f = solver.forces()
    x = st.x - st.x.mean(axis=0)
    scale = np.sum(np.linalg.norm(x, axis=1) * np.linalg.norm(f, axis=1))
    assert np.abs(f.sum(axis=0)).max() < 1e-13 * np.abs(f).sum()  # linear: exact
    assert abs(_torque(x, f)) > 1e-10 * scale  # angular: not by construction
    assert (st.kind == FLUID).all()
