"""The SPH solver object: preallocated work arrays, force evaluation and the thesis integrator.

Time integration is the predictor-corrector (midpoint) scheme of thesis eqs. 6-2/6-3 for
position, velocity and density: ``y_half = y_n + dt/2 f(y_n)``, ``y_{n+1} = y_n + dt f(y_half)``;
two force evaluations per step. Boundary and virtual particles move kinematically with their
own velocity (``x += v dt``) and keep it; an SPH-DEM coupling overwrites their x and v between
steps (``set_nonfluid_motion``) and reads back the SPH force on them (``nonfluid_forces``).

Python only orchestrates: every per-particle and per-pair loop is a numba function, and the step
loop allocates no arrays (the neighbour list is enlarged only if a particle gains more
neighbours than ever before).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numba as nb
import numpy as np

from . import equations as eq
from . import guards as gd
from . import kernels
from .config import SPHConfig
from .neighbours import CellGrid, NeighbourList
from .state import FLUID, ParticleState
from .timestep import choose_dt, estimate_dt, step_extremes


@dataclass(frozen=True)
class RunPlan:
    """A-priori estimate of a run: step dt [s], limiting criterion, number of steps."""

    dt: float
    criterion: str
    n_steps: int


@nb.njit(parallel=True, cache=True)
def _save(x, v, rho, x0, v0, rho0):
    n, dim = x.shape
    for i in nb.prange(n):
        for d in range(dim):
            x0[i, d] = x[i, d]
            v0[i, d] = v[i, d]
        rho0[i] = rho[i]


@nb.njit(parallel=True, cache=True)
def _advance(kind, x, v, rho, x0, v0, rho0, xdot, acc, drho, dt, nonfluid_density):
    """y = y0 + dt * f for fluid; kinematic x += v dt for the others (velocity kept)."""
    n, dim = x.shape
    for i in nb.prange(n):
        for d in range(dim):
            x[i, d] = x0[i, d] + dt * xdot[i, d]
        if kind[i] == FLUID:
            for d in range(dim):
                v[i, d] = v0[i, d] + dt * acc[i, d]
            rho[i] = rho0[i] + dt * drho[i]
        elif nonfluid_density:
            rho[i] = rho0[i] + dt * drho[i]


@nb.njit(parallel=True, cache=True)
def _wrap_periodic(x, lo, box, periodic):
    n, dim = x.shape
    for i in nb.prange(n):
        for d in range(dim):
            if periodic[d]:
                s = x[i, d] - lo[d]
                if s < 0.0 or s >= box[d]:
                    x[i, d] = lo[d] + s - box[d] * math.floor(s / box[d])


class Solver:
    """Weakly compressible SPH solver for one ParticleState (arrays are updated in place).

    Args:
        state: the particles (fluid, boundary and virtual); its arrays are used directly.
        config: the SPHConfig.

    Main methods: ``evaluate()`` (rates for the current state), ``step()`` (one
    predictor-corrector step with automatic dt), ``run(t_end)``, ``plan(t_end)``,
    ``set_nonfluid_motion(idx, x, v)`` and ``nonfluid_forces(idx)`` for couplings.
    """

    def __init__(self, state: ParticleState, config: SPHConfig):
        cfg = config
        dom = cfg.domain
        if state.dim != dom.dim:
            raise ValueError("state and domain dimensions differ")
        self.state = state
        self.cfg = cfg
        self.dim = state.dim
        n, dim = state.n, state.dim
        self.kid = kernels.kernel_id(cfg.kernel)
        self.support = kernels.support_radius(self.kid, cfg.h)
        skin = cfg.skin_fraction * self.support
        for d in range(dim):
            if dom.periodic[d]:
                # the cell grid needs >= 3 cells of support + skin along a periodic direction
                skin = min(skin, max((dom.hi[d] - dom.lo[d]) / 3.0 - self.support, 0.0))
        self.grid = CellGrid(dom.lo, dom.hi, dom.periodic, self.support + skin)
        self.nlist = NeighbourList(self.grid, n, self.kid, cfg.h, skin=skin)
        self.w0 = kernels.sigma(self.kid, dim) / cfg.h**dim * kernels.shape(self.kid, dim, 0.0)
        self.b = cfg.tait_b
        self.visc_id = eq.VISCOSITY_IDS[cfg.viscosity]
        self.body = np.zeros(3)
        if cfg.body_force:
            self.body[:dim] = cfg.body_force
        self.bounded = ~np.asarray(dom.periodic, dtype=bool)
        self.lo = np.asarray(dom.lo, dtype=float)
        self.hi = np.asarray(dom.hi, dtype=float)
        self.box = self.hi - self.lo
        self.periodic_i8 = np.asarray(dom.periodic, dtype=np.int8)
        # work arrays, allocated once
        self.acc = np.zeros((n, dim))
        self.xdot = np.zeros((n, dim))
        self.drho = np.zeros(n)
        self.vvisc = np.zeros((n, dim))
        self.c = np.full(n, cfg.c0)
        self.tau = np.zeros((n if self.visc_id == eq.VISC_STRAIN_RATE else 1, dim, dim))
        self.x0 = np.zeros((n, dim))
        self.v0 = np.zeros((n, dim))
        self.rho0 = np.zeros(n)
        #: lattice volume of boundary/virtual particles [m^d], kept when their density changes
        self.volume = state.m / np.where(state.kind == FLUID, state.rho, cfg.rho0)
        #: acceleration of boundary/virtual particles [m/s^2] used by the pressure extrapolation
        self.wall_acc = np.zeros((n, dim))
        self.time = 0.0
        self.step_count = 0
        self.last_dt = math.nan
        self.last_criterion = ""
        self.pair_evaluations = 0  # ordered neighbour pairs processed in force evaluations
        self._extrapolate = cfg.boundary_pressure == "extrapolated"
        self._noslip = cfg.boundary_velocity == "noslip"
        self._summation = cfg.density == "summation"
        _wrap_periodic(state.x, self.lo, self.box, self.periodic_i8)

    # ------------------------------------------------------------------ evaluation
    def evaluate(self) -> None:
        """Rates for the current state: fills ``acc`` [m/s^2], ``drho`` [kg/m^3/s], ``xdot``
        [m/s], and the state's ``p`` [Pa] (and rho of non-fluid particles when extrapolated)."""
        s, cfg = self.state, self.cfg
        nl = self.nlist
        nl.update(s.x)
        if self._summation:
            eq.summation_density(s.kind, s.m, nl.nbr, nl.nw, nl.nn, self.w0, s.rho)
        eq.tait_eos(s.kind, s.rho, cfg.rho0, self.b, cfg.gamma, cfg.c0, cfg.background_pressure,
                    self._extrapolate, s.p, self.c)
        eq.boundary_fields(
            s.kind, s.v, self.wall_acc, s.rho, s.p, self.c, s.m, self.volume, nl.nbr, nl.ndx,
            nl.nw, nl.nn, self.body, self._extrapolate, self._noslip, cfg.rho0, self.b,
            cfg.gamma, cfg.c0, cfg.background_pressure, self.vvisc,
        )
        if self.visc_id == eq.VISC_STRAIN_RATE:
            eq.viscous_stress_over_rho2(s.kind, self.vvisc, s.rho, s.m, s.mu, nl.nbr, nl.ndx,
                                        nl.nf, nl.nn, self.tau)
        eq.rates(
            s.kind, s.v, self.vvisc, s.rho, s.p, self.c, s.m, s.mu, self.tau, nl.nbr, nl.ndx,
            nl.nf, nl.nw, nl.nn, self.visc_id, cfg.av_alpha, cfg.av_beta, cfg.h, cfg.xsph_eps,
            cfg.lj_d, cfg.lj_r0, self.body, not self._summation, not self._extrapolate,
            self.acc, self.drho, self.xdot,
        )
        self.pair_evaluations += nl.n_pairs()

    def forces(self) -> np.ndarray:
        """m_i a_i of every particle from the last evaluation [N, or N/m in 2D]; for non-fluid
        particles this is the SPH force on them (no body force), for fluid it includes it."""
        return self.state.m[:, None] * self.acc

    def nonfluid_forces(self, indices=None) -> np.ndarray:
        """SPH force [N, or N/m in 2D] on boundary/virtual particles ``indices`` (all non-fluid
        if None), shape (k, d). After ``step()`` this is the mid-step force, i.e. the one whose
        reaction changed the fluid momentum during that step (momentum exchanged = dt x force).
        """
        if indices is None:
            indices = np.flatnonzero(self.state.kind != FLUID)
        indices = np.asarray(indices)
        return self.state.m[indices, None] * self.acc[indices]

    def set_nonfluid_motion(self, indices, x, v, acc=None) -> None:
        """Set positions x [m] and velocities v [m/s] (and optionally accelerations [m/s^2],
        used by the pressure extrapolation) of boundary/virtual particles before a step."""
        idx = np.asarray(indices)
        if np.any(self.state.kind[idx] == FLUID):
            raise ValueError("set_nonfluid_motion is for boundary or virtual particles only")
        self.state.x[idx] = x
        self.state.v[idx] = v
        if acc is not None:
            self.wall_acc[idx] = acc
        _wrap_periodic(self.state.x, self.lo, self.box, self.periodic_i8)

    # ------------------------------------------------------------------ time stepping
    def current_dt(self) -> tuple[float, str]:
        """Step [s] and limiting criterion for the current rates (call after evaluate())."""
        s = self.state
        cmax, vmax, numax, amax = step_extremes(s.kind, s.v, self.c, s.rho, s.mu, self.acc)
        return choose_dt(self.cfg.h, cmax, vmax, numax, amax, self.cfg.timestep)

    def step(self, dt_cap: float = math.inf) -> float:
        """One predictor-corrector step (eqs. 6-2, 6-3); returns dt [s] (<= dt_cap)."""
        s = self.state
        self.evaluate()
        dt, crit = self.current_dt()
        if dt_cap < dt:
            dt = dt_cap
        self.last_dt, self.last_criterion = dt, crit
        nonfluid_density = not self._extrapolate
        _save(s.x, s.v, s.rho, self.x0, self.v0, self.rho0)
        _advance(s.kind, s.x, s.v, s.rho, self.x0, self.v0, self.rho0, self.xdot, self.acc,
                 self.drho, 0.5 * dt, nonfluid_density)
        _wrap_periodic(s.x, self.lo, self.box, self.periodic_i8)
        self.evaluate()
        _advance(s.kind, s.x, s.v, s.rho, self.x0, self.v0, self.rho0, self.xdot, self.acc,
                 self.drho, dt, nonfluid_density)
        _wrap_periodic(s.x, self.lo, self.box, self.periodic_i8)
        self.time += dt
        self.step_count += 1
        self._check_guards()
        return dt

    def _check_guards(self) -> None:
        s, cfg, g = self.state, self.cfg, self.cfg.guards
        # end-of-step fluid pressures for the tensile check (and for output)
        eq.tait_eos(s.kind, s.rho, cfg.rho0, self.b, cfg.gamma, cfg.c0, cfg.background_pressure,
                    True, s.p, self.c)
        p_neg = g.negative_pressure_tol * cfg.rho0 * cfg.c0**2
        code, i, value = gd.check_state(
            s.kind, s.x, s.v, s.rho, self.lo, self.hi, self.bounded, g.domain_margin * cfg.h,
            cfg.rho0, g.density_band, s.p, p_neg, g.max_negative_fraction,
        )
        if code == gd.OK:
            return
        cause = gd.CAUSES[code]
        snapshot = s.copy()
        path = gd.dump_state(snapshot, g.dump_dir, self.step_count, time=self.time, cause=cause,
                             particle=i)
        raise gd.SPHGuardError(cause, self.step_count, self.time, int(i), int(s.pid[i]),
                               float(value), snapshot, path)

    def plan(self, t_end: float, flow_speed: float = 0.0) -> RunPlan:
        """Estimate dt [s], its limiting criterion and the number of steps to reach t_end [s]
        from the current time, for an expected flow speed [m/s]."""
        s, cfg = self.state, self.cfg
        fluid = s.kind == FLUID
        nu_max = float((s.mu[fluid] / s.rho[fluid]).max()) if fluid.any() else 0.0
        vmax = max(flow_speed, float(np.abs(s.v).max()) if s.n else 0.0)
        dt, crit = estimate_dt(cfg.h, cfg.c0, vmax, nu_max, self.body[: self.dim],
                               cfg.timestep)
        remaining = max(t_end - self.time, 0.0)
        return RunPlan(dt, crit, int(math.ceil(remaining / dt)) if remaining > 0 else 0)

    def run(self, t_end: float, max_steps: int | None = None, flow_speed: float = 0.0,
            callback=None) -> int:
        """Advance to time t_end [s]; returns the number of steps taken.

        If ``max_steps`` is given, the run is refused up front (SPHRefusedError, with the
        estimated step count and the limiting criterion) when the a-priori estimate exceeds it,
        and stopped the same way if the controller needs more than ``2 * max_steps``.
        ``callback(solver)`` is called after every step (e.g. a coupling or output).
        """
        if max_steps is not None:
            plan = self.plan(t_end, flow_speed)
            if plan.n_steps > max_steps:
                raise gd.SPHRefusedError(
                    plan.n_steps, plan.dt, plan.criterion,
                    f"refused: {plan.n_steps} steps of dt = {plan.dt:.3g} s ({plan.criterion} "
                    f"limit) needed to reach t = {t_end:g} s, budget {max_steps}",
                )
        taken = 0
        eps = 1e-12 * max(abs(t_end), 1.0)
        while self.time < t_end - eps:
            self.step(dt_cap=t_end - self.time)
            taken += 1
            if callback is not None:
                callback(self)
            if max_steps is not None and taken > 2 * max_steps:
                raise gd.SPHRefusedError(
                    taken, self.last_dt, self.last_criterion,
                    f"stopped: step budget {max_steps} exceeded at t = {self.time:.4g} s",
                )
        return taken

    def nbytes(self) -> int:
        """Memory held by the solver's work arrays, neighbour list and state [bytes]."""
        own = (self.acc, self.xdot, self.drho, self.vvisc, self.c, self.tau, self.x0, self.v0,
               self.rho0, self.wall_acc, self.volume)
        st = self.state.as_dict().values()
        return sum(a.nbytes for a in own) + sum(a.nbytes for a in st) + self.nlist.nbytes()


def evaluate_rates(state: ParticleState, config: SPHConfig) -> dict[str, np.ndarray]:
    """Convenience (allocating) evaluation of the rates of a state, for tests and couplings:
    returns copies of 'acc' [m/s^2], 'drho' [kg/m^3/s], 'xdot' [m/s], 'force' [N or N/m],
    'p' [Pa]. The state's pressure (and non-fluid densities, if extrapolated) are updated."""
    solver = Solver(state, config)
    solver.evaluate()
    return {
        "acc": solver.acc.copy(),
        "drho": solver.drho.copy(),
        "xdot": solver.xdot.copy(),
        "force": solver.forces(),
        "p": state.p.copy(),
    }
