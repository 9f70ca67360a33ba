"""The hooks an SPH-DEM coupling needs: virtual particles driven from outside, forces back.

Virtual particles (kind VIRTUAL) get x, v from the caller before each step, move kinematically
during it, enter the SPH sums, and the solver reports the SPH force on them. Momentum balance
must close exactly: force on the fluid from virtual particles = - force on virtual particles.
"""

import numpy as np
import pytest

from sph_plugin import VIRTUAL, Domain, Solver, SPHConfig, TimestepControl
from sph_plugin.boundaries import fluid_block
from sph_plugin.state import FLUID

RHO0 = 1000.0
DX = 0.01


@pytest.fixture
def fluid_with_disc():
    st = fluid_block((0.0, 0.0), (16 * DX, 16 * DX), DX, RHO0, mu=0.5)
    disc = np.linalg.norm(st.x - 8 * DX, axis=1) < 2.5 * DX
    st.kind[disc] = VIRTUAL  # e.g. the SPH-type representation of a DEM particle
    st.v[disc] = (0.02, -0.01)
    dom = Domain(lo=(0.0, 0.0), hi=(16 * DX, 16 * DX), periodic=(True, True))
    cfg = SPHConfig(domain=dom, h=DX, c0=2.0, rho0=RHO0, body_force=(0.0, -9.81),
                    timestep=TimestepControl(dt_max=1e-4))
    return st, Solver(st, cfg), np.flatnonzero(disc)


def test_forces_on_virtual_particles_balance_the_fluid(fluid_with_disc):
    st, solver, disc = fluid_with_disc
    solver.evaluate()
    fluid = st.kind == FLUID
    g = np.array([0.0, -9.81])
    on_fluid = (st.m[fluid, None] * (solver.acc[fluid] - g)).sum(axis=0)
    on_disc = solver.nonfluid_forces(disc).sum(axis=0)
    assert np.linalg.norm(on_disc) > 0
    assert np.abs(on_fluid + on_disc).max() < 1e-12 * np.abs(solver.forces()).sum()


def test_step_exchanges_dt_times_force_and_moves_virtual_particles(fluid_with_disc):
    st, solver, disc = fluid_with_disc
    fluid = st.kind == FLUID
    x_disc = st.x[disc].copy()
    v_disc = st.v[disc].copy()
    p_fluid = st.linear_momentum(FLUID)
    dt = solver.step()
    # virtual particles moved kinematically and kept their velocity
    assert np.allclose(st.x[disc], x_disc + dt * v_disc, rtol=0, atol=1e-15)
    assert np.array_equal(st.v[disc], v_disc)
    # fluid momentum change = dt (body force - mid-step force on the disc)
    gravity = np.array([0.0, -9.81]) * st.m[fluid].sum()
    expect = p_fluid + dt * (gravity - solver.nonfluid_forces(disc).sum(axis=0))
    assert np.abs(st.linear_momentum(FLUID) - expect).max() < 1e-12 * np.abs(expect).max()


def test_set_nonfluid_motion_and_refusal_of_fluid_indices(fluid_with_disc):
    st, solver, disc = fluid_with_disc
    new_x = st.x[disc] + 0.1 * DX
    solver.set_nonfluid_motion(disc, new_x, np.zeros((disc.size, 2)))
    assert np.allclose(st.x[disc], new_x)
    with pytest.raises(ValueError):
        solver.set_nonfluid_motion([0], st.x[[0]], st.v[[0]])  # particle 0 is fluid


def test_lennard_jones_reaction_acts_on_the_wall():
    # one fluid particle inside the LJ range of a fixed virtual particle (eq. 5-25): the force
    # on the virtual particle is exactly minus the LJ force on the fluid particle
    from sph_plugin import BOUNDARY, ParticleState, make_particles

    r0 = DX
    fluid = make_particles([[0.5 * r0 + 0.4 * DX, 0.5]], FLUID, RHO0, RHO0 * DX * DX, 0.0)
    wall = make_particles([[0.5 * r0 - 0.4 * DX, 0.5]], BOUNDARY, RHO0, RHO0 * DX * DX, 0.0)
    st = ParticleState.concatenate([fluid, wall])
    dom = Domain(lo=(-0.5, 0.0), hi=(0.5, 1.0), periodic=(True, True))
    cfg = SPHConfig(domain=dom, h=DX, c0=1.0, rho0=RHO0, viscosity="none", lj_d=2.0, lj_r0=r0,
                    boundary_pressure="continuity")
    solver = Solver(st, cfg)
    solver.evaluate()
    r = 0.8 * DX
    lj = 2.0 * ((r0 / r) ** 12 - (r0 / r) ** 4) / r  # |acceleration| from eq. 5-25
    assert solver.acc[0, 0] == pytest.approx(lj, rel=1e-12)  # repulsive, pointing away (+x)
    f = solver.forces()
    assert f[1, 0] == pytest.approx(-f[0, 0], rel=1e-14)
    assert solver.acc[0, 1] == 0.0
