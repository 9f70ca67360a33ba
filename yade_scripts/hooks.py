"""Per-step Python hooks that act on YADE's bodies through bulk state reads and writes.

Quasi-viscous matrix: :class:`ViscousMatrixHook`, one bulk state read
(``Subdomain.getStateValuesFromIds``) and one bulk ``O.forces.setPermF`` write per step, the path
the SPH coupling uses; the pair forces are the numba kernel :mod:`dem_kernels.viscous`. Matrix
discs receive no torque.

Rotational damping 0.01 (thesis): YADE's NewtonIntegrator damping is Cundall's non-viscous
damping of forces and torques together, not this; :class:`RotationalDamping` scales angular
velocities by exp(-gamma dt every) every ``every`` steps (default: the interval that removes at
most 1 % per application; exact in total), in the bodies' memory (:mod:`yade_scripts.raw_state`,
~0.01 us per body) or, where that is refused, with one bulk read/write (~2 us per body).
"""

from __future__ import annotations

import math


class BulkState:
    """Cached bulk access to the state of a list of bodies (../shared/docs/yade-exchange.md)."""

    def __init__(self, O, ids):
        import struct

        import numpy as np

        self.np = np
        self.ids = [int(i) for i in ids]
        self.m = len(self.ids)
        # one buffer, filled in place by struct.pack_into from YADE's list of floats: ~0.05 us
        # per body cheaper than np.fromiter, and no allocation per read (measured, 1.8k discs)
        self.buf = np.zeros((self.m, 13))
        self._pack = struct.Struct(f"{13 * self.m}d").pack_into
        self.rebind(O)

    def rebind(self, O) -> None:
        """(Re)validate the ids and make a new Subdomain (after O.load / O.reset)."""
        from yade.wrapper import Subdomain

        n_bodies = len(O.bodies)
        for i in self.ids:  # getStateValuesFromIds aborts the process on an erased id
            if i < 0 or i >= n_bodies or O.bodies[i] is None:
                raise ValueError(f"body id {i} does not exist")
        self.sub = Subdomain()

    def read(self):
        """(M, 13) pos, vel, angVel, ori (x, y, z, w): the shared buffer, overwritten by the
        next read."""
        if self.m:
            self._pack(self.buf, 0, *self.sub.getStateValuesFromIds(self.ids))
        return self.buf

    def write(self, st):
        self.sub.setStateValuesFromIds(self.ids, st.ravel().tolist())


class ViscousMatrixHook:
    """Per-step force hook of the quasi-viscous matrix (called before every ``O.step()``).

    Forces are computed from the state at the start of the step and applied in that step with
    ``setPermF`` (same-step application, measured), so the update is YADE's own symplectic Euler.
    Use NewtonIntegrator(damping=0): Cundall damping would scale these forces too.
    """

    def __init__(self, O, ids, k: float, alpha: float, cutoff: float = 1.0,
                 double=None, dash_half: bool = False):
        import numpy as np

        from dem_kernels.viscous import MatrixForces

        self.bulk = BulkState(O, ids)
        self.ids = self.bulk.ids
        self.rad = np.array([O.bodies[i].shape.radius for i in self.ids])
        self.k, self.alpha, self.cutoff = float(k), float(alpha), float(cutoff)
        self.double = (np.zeros(len(self.ids), bool) if double is None
                       else np.asarray(double, bool))
        self.dash_half = bool(dash_half)
        self.out = np.zeros((len(self.ids), 3))
        self.f2 = np.zeros((len(self.ids), 2))
        self.kernel = MatrixForces(len(self.ids))
        self.setPermF = O.forces.setPermF
        self.n_pairs = 0
        self.forces()  # compiles / loads the numba kernel now, so `seconds` is the step cost
        self.seconds = 0.0
        self.calls = 0

    def rebind(self, O) -> None:
        self.bulk.rebind(O)
        self.setPermF = O.forces.setPermF

    def critical_dt(self, O) -> float:
        """sqrt(m / sum k/(r1+r2)) and the dashpot limit m / sum alpha (r1+r2)/d over pairs
        within 1.05 x cutoff (r1+r2) of the current state
        (:func:`dem_kernels.viscous.critical_dt`)."""
        import numpy as np

        from dem_kernels.viscous import critical_dt

        st = self.bulk.read()
        mass = np.array([O.bodies[i].state.mass for i in self.ids])
        return critical_dt(st[:, 0:2], self.rad, mass, self.k, self.alpha, self.cutoff,
                           self.double)

    def forces(self):
        """Matrix forces (M, 2) from the current state (no write): the hook's own buffer,
        overwritten by the next call."""
        st = self.bulk.read()
        # strided views of the read buffer go to numba as they are (no copies per step)
        self.n_pairs = self.kernel(st[:, 0:2], st[:, 3:5], self.rad, self.k, self.alpha,
                                   self.cutoff, self.double, self.dash_half, self.f2)
        return self.f2

    def apply(self, O, step: int) -> None:
        import time
        from collections import deque

        t = time.perf_counter()
        self.out[:, 0:2] = self.forces()
        # one flat list, regrouped in threes by zip: cheaper than a nested tolist (measured)
        it = iter(self.out.ravel().tolist())
        deque(map(self.setPermF, self.ids, zip(it, it, it, strict=True)), 0)
        self.seconds += time.perf_counter() - t
        self.calls += 1


class VelocityDamping:
    """Velocity components ``columns`` of the bodies' state rows (3:5 translational x, y; 6:9
    angular) scaled by exp(-gamma dt every) every ``every`` steps: F = -gamma m v (T = -gamma I
    w) integrated exactly over the interval and applied at its end, in the bodies' memory
    (``raw``, the default where :func:`yade_scripts.raw_state.bind` accepts the bodies) or with
    one bulk read and write of the state. By default ``every`` is the largest interval whose
    factor removes at most ``max_decay`` (1 %): max(1, floor(max_decay / (gamma dt))), e.g. 100
    steps for gamma = 0.01, dt = 0.01 (the damping time 1/gamma is ~10^4 steps). Cost per disc
    and application: ~2 us through the bulk API, ~0.01 us in memory
    (benchmarks/dem/overhead.py)."""

    columns = (6, 9)
    # the same components in the State object: (attribute, number of components from x)
    raw_target = ("angVel", 3)

    def __init__(self, O, ids, gamma: float, every: int | None = None, max_decay: float = 0.01,
                 raw: bool = True):
        self.bulk = BulkState(O, ids)
        self.gamma = float(gamma)
        if every is None:
            every = max(1, int(max_decay / max(self.gamma * O.dt, 1e-300))) if O.dt > 0 else 1
        self.every = int(every)
        self.seconds = 0.0
        self.use_raw = bool(raw)
        self._bind_raw(O)

    def _bind_raw(self, O) -> None:
        """The memory path if allowed and the layout checks pass, else the bulk API; ``path``
        says which and why (the same multiplication of the same doubles either way)."""
        self.raw = None
        self.path = "api: raw state access switched off"
        if self.use_raw and self.bulk.m and self.gamma > 0:
            from yade_scripts import raw_state

            self.raw, why = raw_state.bind([O.bodies[i].state for i in self.bulk.ids])
            self.path = "raw" if self.raw is not None else f"api: {why}"

    def rebind(self, O) -> None:
        self.bulk.rebind(O)
        self._bind_raw(O)

    def apply(self, O, step: int) -> None:
        import time

        if self.gamma <= 0 or step % self.every or not self.bulk.m:
            return
        t = time.perf_counter()
        factor = math.exp(-self.gamma * O.dt * self.every)
        if self.raw is not None:
            self.raw.scale(*self.raw_target, factor)
        else:
            st = self.bulk.read()
            a, b = self.columns
            st[:, a:b] *= factor
            self.bulk.write(st)
        self.seconds += time.perf_counter() - t


class RotationalDamping(VelocityDamping):
    """The thesis's rotational damping (0.01 on all particles): angular velocities."""

    columns = (6, 9)


class LinearDamping(VelocityDamping):
    """Translational viscous damping of the in-plane velocity (x, y)."""

    columns = (3, 5)
    raw_target = ("vel", 2)
