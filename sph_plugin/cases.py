"""Verification cases: 2D Poiseuille flow (Morris et al. 1997) and a hydrostatic water column.

Used by the tests and the benchmarks so both run exactly the same set-up.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from . import boundaries as bd
from .config import Domain, SPHConfig
from .integrator import Solver
from .state import FLUID, ParticleState
from .timestep import TimestepControl


def poiseuille_series(y, t: float, width: float, nu: float, force: float, n_terms: int = 200):
    """Start-up Poiseuille velocity u(y, t) [m/s] between walls at y = 0 and y = width [m],
    fluid at rest at t = 0, driven by a body acceleration ``force`` [m/s^2] (Morris et al. 1997,
    eq. 23):

    ``u = F/(2 nu) y (L - y) - sum_n 4 F L^2 / (nu pi^3 (2n+1)^3) sin((2n+1) pi y / L)
    exp(-(2n+1)^2 pi^2 nu t / L^2)``.
    """
    y = np.asarray(y, dtype=float)
    u = force / (2.0 * nu) * y * (width - y)
    for k in range(n_terms):
        m = 2 * k + 1
        amp = 4.0 * force * width**2 / (nu * math.pi**3 * m**3)
        decay = math.exp(-(m**2) * math.pi**2 * nu * t / width**2)
        if decay * amp < 1e-300:
            break
        u -= amp * np.sin(m * math.pi * y / width) * decay
    return u


def relative_l2(u, u_ref) -> float:
    """Relative L2 error ||u - u_ref|| / ||u_ref|| (dimensionless)."""
    u = np.asarray(u, dtype=float)
    u_ref = np.asarray(u_ref, dtype=float)
    return float(np.sqrt(np.sum((u - u_ref) ** 2) / np.sum(u_ref**2)))


@dataclass
class PoiseuilleCase:
    """Morris et al. (1997) Poiseuille flow: L = 1e-3 m, nu = 1e-6 m^2/s, rho = 1000 kg/m^3,
    F = 1e-4 m/s^2, so u_max = F L^2 / (8 nu) = 1.25e-5 m/s, Re = 0.0125.

    The channel is periodic in x (length ``length_cells`` particle spacings, at least three
    kernel supports) with ``n_across`` fluid rows between two walls of boundary particles.
    c0 = ``c0_factor`` x u_max.
    """

    n_across: int = 20
    width: float = 1e-3
    nu: float = 1e-6
    rho0: float = 1000.0
    force: float = 1e-4
    kernel: str = "quintic"
    h_factor: float = 1.0
    c0_factor: float = 10.0
    length_cells: int = 0
    viscosity: str = "morris"
    density: str = "continuity"
    boundary_velocity: str = "noslip"
    timestep: TimestepControl = field(default_factory=TimestepControl)

    @property
    def dx(self) -> float:
        return self.width / self.n_across

    @property
    def h(self) -> float:
        return self.h_factor * self.dx

    @property
    def u_max(self) -> float:
        return self.force * self.width**2 / (8.0 * self.nu)

    def make_state(self) -> ParticleState:
        dx = self.dx
        support = (3.0 if self.kernel == "quintic" else 2.0) * self.h
        n_len = self.length_cells or max(int(math.ceil(3.0 * support / dx)) + 1, 10)
        self._length = n_len * dx
        layers = bd.layers_needed(self.kernel, self.h, dx)
        mu = self.nu * self.rho0
        fluid = bd.fluid_block((0.0, 0.0), (self._length, self.width), dx, self.rho0, mu)
        walls = bd.channel_walls(self._length, self.width, dx, layers, self.rho0, mu)
        self._layers = layers
        return ParticleState.concatenate([fluid, walls])

    def make_config(self) -> SPHConfig:
        t = self._layers * self.dx
        domain = Domain(lo=(0.0, -t), hi=(self._length, self.width + t), periodic=(True, False))
        return SPHConfig(
            domain=domain, h=self.h, c0=self.c0_factor * self.u_max, rho0=self.rho0,
            kernel=self.kernel, density=self.density, viscosity=self.viscosity,
            body_force=(self.force, 0.0), boundary_velocity=self.boundary_velocity,
            timestep=self.timestep,
        )

    def make_solver(self) -> Solver:
        state = self.make_state()
        return Solver(state, self.make_config())

    def error(self, solver: Solver) -> float:
        """Relative L2 error of the fluid x-velocity against the series at the solver's time."""
        s = solver.state
        f = s.kind == FLUID
        u_ref = poiseuille_series(s.x[f, 1], solver.time, self.width, self.nu, self.force)
        return relative_l2(s.v[f, 0], u_ref)


@dataclass
class HydrostaticCase:
    """A 2D water column of depth ``depth`` [m] in a tank (walls at x = 0, x = width, y = 0),
    free surface on top, gravity g [m/s^2]; c0 = ``c0_factor`` x sqrt(g depth). Particles start
    on a lattice at the hydrostatic density."""

    n_deep: int = 20
    depth: float = 1.0
    width_cells: int = 10
    g: float = 9.81
    rho0: float = 1000.0
    c0_factor: float = 10.0
    kernel: str = "quintic"
    mu: float = 1e-3
    av_alpha: float = 0.0
    boundary_pressure: str = "extrapolated"
    lj_d: float = 0.0

    @property
    def dx(self) -> float:
        return self.depth / self.n_deep

    @property
    def c0(self) -> float:
        return self.c0_factor * math.sqrt(self.g * self.depth)

    def make_solver(self, **config_overrides) -> Solver:
        dx = self.dx
        h = dx
        width = self.width_cells * dx
        layers = bd.layers_needed(self.kernel, h, dx)
        fluid = bd.fluid_block((0.0, 0.0), (width, self.depth), dx, self.rho0, self.mu)
        walls = bd.tank_walls(width, 1.5 * self.depth, dx, layers, self.rho0, self.mu)
        b = self.c0**2 * self.rho0 / 7.0
        fluid.rho[:] = bd.hydrostatic_density(self.depth - fluid.x[:, 1], self.rho0, b, 7.0,
                                              self.g)
        fluid.m[:] = fluid.rho * dx * dx
        if self.boundary_pressure == "continuity":
            # thesis-style walls integrate their own density: start them hydrostatic as well
            # (starting at rho0 they are far from equilibrium: 20-60 % pressure errors)
            walls.rho[:] = bd.hydrostatic_density(np.maximum(self.depth - walls.x[:, 1], 0.0),
                                                  self.rho0, b, 7.0, self.g)
        state = ParticleState.concatenate([fluid, walls])
        t = layers * dx
        domain = Domain(lo=(-t, -t), hi=(width + t, 1.5 * self.depth), periodic=(False, False))
        kw = dict(
            domain=domain, h=h, c0=self.c0, rho0=self.rho0, kernel=self.kernel,
            body_force=(0.0, -self.g), av_alpha=self.av_alpha,
            boundary_pressure=self.boundary_pressure, lj_d=self.lj_d, lj_r0=dx,
        )
        kw.update(config_overrides)
        return Solver(state, SPHConfig(**kw))
