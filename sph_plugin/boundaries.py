"""Builders for fluid blocks and virtual boundary particles (several layers filling the kernel).

The thesis (6.2.1) places virtual particles with the fluid's properties along every boundary;
they do not move (fixed walls) or move with a prescribed wall velocity (moving walls, e.g. the
piston of the hydraulic-fracturing pump, 6.5). Enough layers must be laid behind a wall that the
kernel of a fluid particle at the wall is full: ``n_layers = ceil(support / dx)``.
Particles sit on a square (cubic) lattice of spacing dx, half a spacing from the wall surface, so
the wall surface lies midway between the last fluid row and the first boundary row.
"""

from __future__ import annotations

import math

import numpy as np

from . import kernels
from .state import BOUNDARY, FLUID, ParticleState, make_particles


def layers_needed(kernel: str | int, h: float, dx: float) -> int:
    """Number of boundary layers of spacing dx [m] that fill the kernel support."""
    return int(math.ceil(kernels.support_radius(kernel, h) / dx - 1e-9))


def lattice(lo, hi, dx: float) -> np.ndarray:
    """Cell-centred lattice points of spacing dx [m] filling the box [lo, hi) [m], shape (M, d)."""
    lo = np.asarray(lo, dtype=float)
    hi = np.asarray(hi, dtype=float)
    counts = np.maximum(np.rint((hi - lo) / dx).astype(int), 0)
    axes = [lo[d] + (np.arange(counts[d]) + 0.5) * dx for d in range(lo.size)]
    grids = np.meshgrid(*axes, indexing="ij")
    return np.stack([g.ravel() for g in grids], axis=1)


def fluid_block(lo, hi, dx: float, rho0: float, mu: float, v=None) -> ParticleState:
    """Fluid particles on a lattice in [lo, hi) [m]: density rho0 [kg/m^3], mass rho0 dx^d,
    viscosity mu [Pa s], velocity v [m/s] (zero by default)."""
    x = lattice(lo, hi, dx)
    return make_particles(x, FLUID, rho0, rho0 * dx ** x.shape[1], mu, v)


def boundary_block(lo, hi, dx: float, rho0: float, mu: float, v=None) -> ParticleState:
    """Virtual boundary particles on a lattice in [lo, hi) [m] moving with wall velocity v [m/s]."""
    x = lattice(lo, hi, dx)
    return make_particles(x, BOUNDARY, rho0, rho0 * dx ** x.shape[1], mu, v)


def channel_walls(length: float, width: float, dx: float, n_layers: int, rho0: float, mu: float,
                  v_bottom=(0.0, 0.0), v_top=(0.0, 0.0)) -> ParticleState:
    """Two 2D walls of a channel periodic in x: below y = 0 and above y = width [m].

    ``n_layers`` rows each; ``v_bottom``/``v_top`` are the wall velocities [m/s] (Couette flow
    uses a moving top wall).
    """
    bottom = boundary_block((0.0, -n_layers * dx), (length, 0.0), dx, rho0, mu, v_bottom)
    top = boundary_block((0.0, width), (length, width + n_layers * dx), dx, rho0, mu, v_top)
    return ParticleState.concatenate([bottom, top])


def tank_walls(width: float, height: float, dx: float, n_layers: int, rho0: float,
               mu: float) -> ParticleState:
    """A 2D open-top tank: bottom below y = 0 and side walls left of x = 0 and right of
    x = width [m], up to y = height [m], corners filled."""
    t = n_layers * dx
    bottom = boundary_block((-t, -t), (width + t, 0.0), dx, rho0, mu)
    left = boundary_block((-t, 0.0), (0.0, height), dx, rho0, mu)
    right = boundary_block((width, 0.0), (width + t, height), dx, rho0, mu)
    return ParticleState.concatenate([bottom, left, right])


def set_wall_velocity(state: ParticleState, indices, velocity) -> None:
    """Give boundary particles ``indices`` the wall velocity [m/s]; they move with it
    (x += v dt)."""
    idx = np.asarray(indices)
    if np.any(state.kind[idx] == FLUID):
        raise ValueError("set_wall_velocity is for boundary or virtual particles")
    state.v[idx] = np.asarray(velocity, dtype=float)


def hydrostatic_density(depth, rho0: float, b: float, gamma: float, g: float):
    """Density [kg/m^3] in hydrostatic equilibrium at depth [m] below a free surface
    (gauge pressure rho0 g depth [Pa] inverted through the Tait EOS of stiffness b [Pa];
    no background pressure)."""
    p = rho0 * g * np.asarray(depth, dtype=float)
    return rho0 * (p / b + 1.0) ** (1.0 / gamma)
