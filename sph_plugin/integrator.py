"""The SPH solver object: preallocated work arrays, force evaluation and the thesis integrator.

Time integration is the predictor-corrector (midpoint) scheme of thesis eqs. 6-2/6-3 for
position, velocity and density: ``y_half = y_n + dt/2 f(y_n)``, ``y_{n+1} = y_n + dt f(y_half)``;
two force evaluations per step. Boundary and virtual particles move kinematically with their
own velocity (``x += v dt``) and keep it; an SPH-DEM coupling overwrites their x and v between
steps (``set_nonfluid_motion``) and reads back the SPH force on them (``nonfluid_forces``).

Python only orchestrates: the step loop itself runs in numba (``stepper.run_steps``), every
per-particle and per-pair loop is a numba function, and nothing is allocated inside the loop
(the neighbour rows are enlarged, between steps, only if a particle gains more neighbours than
ever before).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from . import equations as eq
from . import guards as gd
from . import kernels
from . import neighbours as nbs
from . import stepper as sp
from .config import SPHConfig
from .neighbours import grid_and_list
from .state import FLUID, ParticleState
from .timestep import CRITERIA, estimate_dt, select_dt


def particle_spacing(state: ParticleState) -> float:
    """Mean fluid particle spacing dx = <m/rho>^(1/d) [m] (of all particles if no fluid); the
    reference distance of the shifting's anti-pairing term."""
    sel = state.kind == FLUID
    if not sel.any():
        sel = slice(None)
    vol = float(np.mean(state.m[sel] / state.rho[sel]))
    return vol ** (1.0 / state.dim)


def make_params(cfg: SPHConfig, dim: int, support: float, skin: float,
                spacing: float | None = None) -> sp.Params:
    """The scalars of ``stepper.evaluate`` / ``run_steps`` for config ``cfg`` in ``dim``
    dimensions, kernel support [m] and Verlet skin [m] (from ``grid_and_list``). Shared by the
    solver and the coupling bridge so both evaluate with the same numbers (and the same numba
    types, hence the same compiled code). ``spacing`` [m] is the particle spacing
    (``particle_spacing``; default h), used only by particle shifting."""
    kid = kernels.kernel_id(cfg.kernel)
    sigma_d = kernels.sigma(kid, dim)
    dx = float(cfg.h if spacing is None else spacing)
    tc, g = cfg.timestep, cfg.guards
    return sp.Params(
        kid=kid, h=float(cfg.h), sigma_d=float(sigma_d),
        w0=float(sigma_d / cfg.h**dim * kernels.shape(kid, dim, 0.0)),
        support=float(support), skin=float(skin),
        rho0=float(cfg.rho0), b=float(cfg.tait_b), gamma=float(cfg.gamma), c0=float(cfg.c0),
        p_back=float(cfg.background_pressure), p_min=float(cfg.pressure_floor),
        summation=cfg.density == "summation",
        extrapolate=cfg.boundary_pressure == "extrapolated",
        noslip=cfg.boundary_velocity == "noslip", visc_id=eq.VISCOSITY_IDS[cfg.viscosity],
        av_alpha=float(cfg.av_alpha), av_beta=float(cfg.av_beta),
        xsph_eps=float(cfg.xsph_eps), lj_d=float(cfg.lj_d), lj_r0=float(cfg.lj_r0),
        shift_d=float(cfg.shift_coefficient * cfg.shift_speed * support),
        w_dx=float(sigma_d / cfg.h**dim * kernels.shape(kid, dim, dx / cfg.h)),
        cfl=float(tc.cfl), viscous=float(tc.viscous), force=float(tc.force),
        factor=float(tc.factor), dt_max=float(tc.dt_max),
        band=float(g.density_band), p_neg=float(g.negative_pressure_tol * cfg.rho0 * cfg.c0**2),
        max_neg_frac=float(g.max_negative_fraction), margin=float(g.domain_margin * cfg.h),
    )


@dataclass(frozen=True)
class RunPlan:
    """A-priori estimate of a run: step dt [s], limiting criterion, number of steps."""

    dt: float
    criterion: str
    n_steps: int


class Solver:
    """Weakly compressible SPH solver for one ParticleState (arrays are updated in place).

    Args:
        state: the particles (fluid, boundary and virtual); its arrays are used directly.
        config: the SPHConfig.

    Main methods: ``run(t_end)``, ``step()``, ``plan(t_end)``, ``evaluate()`` (rates of the
    current state), and for couplings ``set_nonfluid_motion(idx, x, v)`` and
    ``nonfluid_forces(idx)``. Attributes after a step: ``time`` [s], ``step_count``,
    ``last_dt`` [s], ``controller_dt`` [s] (before the cut to land on t_end),
    ``last_criterion`` (which limit set dt).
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
        self.support, skin, self.grid, self.nlist = grid_and_list(
            dom, self.kid, cfg.h, cfg.skin_fraction, n)
        self.params = make_params(cfg, dim, self.support, skin, particle_spacing(state))
        self.w0 = self.params.w0
        self.b = self.params.b
        self.visc_id = self.params.visc_id
        self.body = np.zeros(3)
        if cfg.body_force:
            self.body[:dim] = cfg.body_force
        self.lo = np.asarray(dom.lo, dtype=float)
        self.hi = np.asarray(dom.hi, dtype=float)
        self.box = self.hi - self.lo
        self.periodic_i8 = np.asarray(dom.periodic, dtype=np.int8)
        self.bounded_i8 = (1 - self.periodic_i8).astype(np.int8)
        # work arrays, allocated once
        self.acc = np.zeros((n, dim))
        self.xdot = np.zeros((n, dim))
        self.drho = np.zeros(n)
        self.vvisc = np.zeros((n, dim))
        self.c = np.full(n, cfg.c0)
        self.tau = np.zeros((n if self.visc_id in (eq.VISC_STRAIN_RATE, eq.VISC_FULL) else 1,
                             dim, dim))
        self.x0 = np.zeros((n, dim))
        self.v0 = np.zeros((n, dim))
        self.rho0 = np.zeros(n)
        #: lattice volume of boundary/virtual particles [m^d], kept when their density changes
        self.volume = state.m / np.where(state.kind == FLUID, state.rho, cfg.rho0)
        #: acceleration of boundary/virtual particles [m/s^2] used by the pressure extrapolation
        self.wall_acc = np.zeros((n, dim))
        #: 1 for boundary particles that keep their place while carrying a wall velocity
        #: (``anchor_walls``)
        self.anchored = np.zeros(n, dtype=np.int8)
        #: neighbour-list counters (builds, updates, pairs, ...; ``neighbours.N_BUILDS`` etc.)
        self.counters = self.nlist.counters
        self.time = 0.0
        self.step_count = 0
        self.last_dt = math.nan  # last step taken [s]
        self.controller_dt = math.nan  # last step the controller chose, before the t_end cut [s]
        self.last_criterion = ""
        self._pack()
        sp._wrap_periodic(state.x, self.lo, self.box, self.periodic_i8)

    def _pack(self) -> None:
        """(Re)build the array bundle handed to numba (after the neighbour rows grew)."""
        s, nl, g = self.state, self.nlist, self.grid
        self.arrays = sp.Arrays(
            x=s.x, v=s.v, rho=s.rho, m=s.m, mu=s.mu, kind=s.kind, p=s.p,
            acc=self.acc, xdot=self.xdot, drho=self.drho, vvisc=self.vvisc, c=self.c,
            tau=self.tau, x0=self.x0, v0=self.v0, rho0=self.rho0, wall_acc=self.wall_acc,
            volume=self.volume, anchored=self.anchored, body=self.body, lo=self.lo, hi=self.hi,
            box=self.box, periodic=self.periodic_i8, bounded=self.bounded_i8, grid_lo=g.lo,
            inv_cell=g.inv_cell, ncell=g.ncell, cell_of=nl.cell_of, cell_start=nl.cell_start,
            order=nl.order, cand=nl.cand, ncand=nl.ncand, x_ref=nl.x_ref, nbr=nl.nbr,
            ndx=nl.ndx, nw=nl.nw, nf=nl.nf, nn=nl.nn, counters=self.counters,
        )

    def _grow(self, status: int) -> None:
        self.nlist.grow(status)
        self._pack()

    @property
    def pair_evaluations(self) -> int:
        """Ordered neighbour pairs processed by all force evaluations so far."""
        return int(self.counters[nbs.N_PAIRS])

    @property
    def neighbour_builds(self) -> int:
        """Number of cell-scan (Verlet candidate) rebuilds so far."""
        return int(self.counters[nbs.N_BUILDS])

    # ------------------------------------------------------------------ evaluation
    def evaluate(self) -> None:
        """Rates for the current state: fills ``acc`` [m/s^2], ``drho`` [kg/m^3/s], ``xdot``
        [m/s] and the state's ``p`` [Pa] (and rho, m of non-fluid particles when their pressure
        is extrapolated). This is the "accelerations of all particles from arrays" entry point
        for a coupling; ``forces()`` / ``nonfluid_forces()`` turn it into forces."""
        while True:
            status = sp.evaluate(self.arrays, self.params)
            if status == sp.OK:
                return
            self._grow(status)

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
        sp._wrap_periodic(self.state.x, self.lo, self.box, self.periodic_i8)

    def anchor_walls(self, indices) -> None:
        """Boundary/virtual particles ``indices`` keep their positions; their velocity is then
        the surface velocity of a wall that slides along itself (a cavity lid, a belt): it
        enters the no-slip ghost velocity and the continuity sum, but does not move them."""
        idx = np.asarray(indices)
        if np.any(self.state.kind[idx] == FLUID):
            raise ValueError("anchor_walls is for boundary or virtual particles only")
        self.anchored[idx] = 1

    # ------------------------------------------------------------------ time stepping
    def current_dt(self) -> tuple[float, str]:
        """Step [s] and limiting criterion for the current rates (call after evaluate())."""
        s, p = self.state, self.params
        cmax, vmax, numax, amax = sp.step_extremes(s.kind, s.v, self.c, s.rho, s.mu, self.acc)
        dt, code = select_dt(p.h, cmax, vmax, numax, amax, p.cfl, p.viscous, p.force,
                             p.factor, p.dt_max)
        return dt, CRITERIA[code]

    def _advance(self, t_end: float, max_steps: int) -> int:
        """Run the numba step loop; handles array growth and guards. Returns steps taken."""
        taken = 0
        while True:
            status, steps, t, dt, dt_ctrl, crit, i, value = sp.run_steps(
                self.arrays, self.params, self.time, t_end, max_steps - taken
            )
            taken += steps
            self.step_count += steps
            self.time = t
            if steps:
                self.last_dt, self.last_criterion = dt, CRITERIA[crit]
                self.controller_dt = dt_ctrl
            if status == sp.OK:
                return taken
            if status in (sp.GROW_CANDIDATES, sp.GROW_NEIGHBOURS):
                self._grow(status)
                continue
            self._raise_guard(status - sp.GUARD, int(i), float(value))

    def step(self, dt_cap: float = math.inf) -> float:
        """One predictor-corrector step (eqs. 6-2, 6-3) with automatic dt (<= dt_cap [s]).
        Returns dt [s]."""
        t0 = self.time
        self._advance(t0 + dt_cap if math.isfinite(dt_cap) else math.inf, 1)
        return self.time - t0

    def _raise_guard(self, code: int, i: int, value: float) -> None:
        s, g = self.state, self.cfg.guards
        cause = gd.CAUSES[code]
        snapshot = s.copy()
        path = gd.dump_state(snapshot, g.dump_dir, self.step_count, time=self.time, cause=cause,
                             particle=i)
        raise gd.SPHGuardError(cause, self.step_count, self.time, i, int(s.pid[i]), value,
                               snapshot, path)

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
            callback=None, chunk: int = 100_000) -> int:
        """Advance to time t_end [s]; returns the number of steps taken.

        If ``max_steps`` is given, the run is refused up front (SPHRefusedError, with the
        estimated step count and the limiting criterion) when the a-priori estimate exceeds it,
        and stopped the same way if the controller needs more than ``2 * max_steps``.
        ``callback(solver)``, if given, is called after every step (e.g. a coupling); without
        it the numba loop runs ``chunk`` steps per call.
        """
        if max_steps is not None:
            plan = self.plan(t_end, flow_speed)
            if plan.n_steps > max_steps:
                raise gd.SPHRefusedError(
                    plan.n_steps, plan.dt, plan.criterion,
                    f"refused: {plan.n_steps} steps of dt = {plan.dt:.3g} s ({plan.criterion} "
                    f"limit) needed to reach t = {t_end:g} s, budget {max_steps}",
                )
        budget = 2 * max_steps if max_steps is not None else None
        per_call = 1 if callback is not None else chunk
        taken = 0
        eps = 1e-12 * max(abs(t_end), 1.0)
        while self.time < t_end - eps:
            if budget is not None and taken >= budget:
                raise gd.SPHRefusedError(
                    taken, self.last_dt, self.last_criterion,
                    f"stopped: step budget {max_steps} exceeded at t = {self.time:.4g} s",
                )
            n = per_call if budget is None else min(per_call, budget - taken)
            taken += self._advance(t_end, n)
            if callback is not None:
                callback(self)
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
