"""Struct-of-arrays particle state of the SPH fluid.

All arrays are contiguous numpy arrays of one row per particle, SI units. Three kinds of
particles share the arrays so one neighbour search and one force routine serve them all:

* ``FLUID`` - moved by the integrator (momentum + continuity equations);
* ``BOUNDARY`` - virtual wall particles (thesis 6.2.1): they fill the kernel at walls, carry a
  prescribed velocity (zero for fixed walls) and move kinematically with it, ``x += v dt``;
* ``VIRTUAL`` - particles whose position and velocity are set from outside every step, e.g. DEM
  particles in an SPH-type coupling (thesis 6.2.3). They enter the SPH sums like boundary
  particles and the solver reports the SPH force acting on them.

In 2D a "mass" is a mass per unit depth [kg/m] and forces are per unit depth [N/m].
"""

from __future__ import annotations

from dataclasses import dataclass, field, fields

import numpy as np

FLUID = 0
BOUNDARY = 1
VIRTUAL = 2

KIND_NAMES = {FLUID: "fluid", BOUNDARY: "boundary", VIRTUAL: "virtual"}


@dataclass
class ParticleState:
    """Particle arrays (N particles, dimension d).

    Attributes:
        x: positions [m], shape (N, d).
        v: velocities [m/s], shape (N, d). For boundary particles the wall velocity.
        rho: densities [kg/m^3], shape (N,).
        m: masses [kg] (3D) or [kg/m] (2D, per unit depth), shape (N,).
        mu: dynamic viscosities [Pa s], shape (N,), per particle so that a non-Newtonian
            (e.g. power-law) fluid only has to update this array between steps.
        kind: FLUID / BOUNDARY / VIRTUAL flags, int8, shape (N,).
        p: pressures [Pa], shape (N,), filled by the solver.
        pid: stable particle ids (int64), reported by the guards.
    """

    x: np.ndarray
    v: np.ndarray
    rho: np.ndarray
    m: np.ndarray
    mu: np.ndarray
    kind: np.ndarray
    p: np.ndarray = field(default=None)
    pid: np.ndarray = field(default=None)

    def __post_init__(self):
        self.x = np.ascontiguousarray(self.x, dtype=np.float64)
        if self.x.ndim != 2 or self.x.shape[1] not in (1, 2, 3):
            raise ValueError("x must have shape (N, d) with d in 1..3")
        n = self.x.shape[0]
        self.v = np.ascontiguousarray(self.v, dtype=np.float64).reshape(n, self.x.shape[1])
        self.rho = _column(self.rho, n, np.float64)
        self.m = _column(self.m, n, np.float64)
        self.mu = _column(self.mu, n, np.float64)
        self.kind = _column(self.kind, n, np.int8)
        self.p = np.zeros(n) if self.p is None else _column(self.p, n, np.float64)
        self.pid = np.arange(n, dtype=np.int64) if self.pid is None else _column(
            self.pid, n, np.int64
        )
        if not np.isin(self.kind, (FLUID, BOUNDARY, VIRTUAL)).all():
            raise ValueError("kind must be FLUID (0), BOUNDARY (1) or VIRTUAL (2)")

    @property
    def n(self) -> int:
        """Number of particles."""
        return self.x.shape[0]

    @property
    def dim(self) -> int:
        """Spatial dimension d."""
        return self.x.shape[1]

    def indices(self, kind: int) -> np.ndarray:
        """Indices of the particles of a kind (FLUID, BOUNDARY or VIRTUAL)."""
        return np.flatnonzero(self.kind == kind)

    def copy(self) -> ParticleState:
        """Deep copy."""
        return ParticleState(**{f.name: getattr(self, f.name).copy() for f in fields(self)})

    def as_dict(self) -> dict[str, np.ndarray]:
        """The arrays by name (e.g. for ``np.savez``)."""
        return {f.name: getattr(self, f.name) for f in fields(self)}

    def linear_momentum(self, kind: int | None = FLUID) -> np.ndarray:
        """Total linear momentum sum m v [kg m/s] of one kind of particle (all if None)."""
        sel = slice(None) if kind is None else self.kind == kind
        return (self.m[sel, None] * self.v[sel]).sum(axis=0)

    def angular_momentum(self, kind: int | None = FLUID, origin=None) -> np.ndarray:
        """Total angular momentum sum m (x - origin) x v [kg m^2/s] (z component in 2D)."""
        sel = slice(None) if kind is None else self.kind == kind
        x = self.x[sel] - (0.0 if origin is None else np.asarray(origin))
        mv = self.m[sel, None] * self.v[sel]
        if self.dim == 2:
            return np.array([(x[:, 0] * mv[:, 1] - x[:, 1] * mv[:, 0]).sum()])
        if self.dim == 3:
            return np.cross(x, mv).sum(axis=0)
        return np.zeros(1)

    @staticmethod
    def concatenate(states: list[ParticleState]) -> ParticleState:
        """Join several states (e.g. fluid block + walls); particle ids are renumbered."""
        out = {
            f.name: np.concatenate([getattr(s, f.name) for s in states])
            for f in fields(ParticleState)
            if f.name != "pid"
        }
        return ParticleState(**out)


def _column(a, n: int, dtype) -> np.ndarray:
    a = np.asarray(a, dtype=dtype)
    if a.ndim == 0:
        a = np.full(n, a, dtype=dtype)
    if a.shape != (n,):
        raise ValueError(f"expected shape ({n},), got {a.shape}")
    return np.ascontiguousarray(a)


def make_particles(x, kind: int, rho: float, m, mu: float, v=None) -> ParticleState:
    """Particles of one kind at positions x [m] with uniform density [kg/m^3] and viscosity [Pa s].

    ``m`` is the particle mass [kg, or kg/m in 2D], scalar or per particle; ``v`` the initial
    (or, for boundary particles, wall) velocity [m/s], zero if omitted.
    """
    x = np.atleast_2d(np.asarray(x, dtype=float))
    n = x.shape[0]
    v = np.zeros_like(x) if v is None else np.broadcast_to(np.asarray(v, float), x.shape).copy()
    return ParticleState(
        x=x, v=v, rho=np.full(n, rho), m=m, mu=mu, kind=np.full(n, kind, dtype=np.int8)
    )
