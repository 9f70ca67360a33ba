"""The force evaluation and the time-step loop in numba: neighbour update, SPH passes, dt
choice, integration, guards.

``evaluate`` is the one force evaluation of the package: the neighbour update and then the SPH
passes (``sph_passes``) in their fixed order. The stand-alone solver (``run_steps`` and
``integrator.Solver.evaluate``), the SPH-DEM bridge (``coupling.bridge.CouplingBridge.rates``,
which adds its fluid-solid forces to ``acc`` after it) and the benchmarks all call it, so the
order exists once.

``run_steps`` advances many steps in one call so Python is entered only once per output chunk
(the per-call cost of handing ~40 arrays to numba is then paid once, not twice per step, and no
memory is allocated inside the loop). The arrays and scalars travel as two namedtuples,
``Arrays`` and ``Params``, built by :class:`sph_plugin.integrator.Solver` (and by the bridge,
over its active rows).

Status codes returned: ``OK``; ``GROW_CANDIDATES`` / ``GROW_NEIGHBOURS`` (a neighbour row is
too short: the state has been restored to the start of the step, the caller enlarges the arrays
(``NeighbourList.grow``) and calls again); ``GUARD + cause`` (a guard fired at the end of a
step; the state is that of the failed step).
"""

from __future__ import annotations

import math
from collections import namedtuple

import numba as nb

from . import equations as eq
from . import guards as gd
from . import neighbours as nbs
from .neighbours import GROW_CANDIDATES, GROW_NEIGHBOURS, OK  # noqa: F401 (statuses here too)
from .state import FLUID
from .timestep import CFL, select_dt

GUARD = 10

Params = namedtuple(
    "Params",
    [
        "kid", "h", "sigma_d", "w0", "support", "skin",
        "rho0", "b", "gamma", "c0", "p_back", "p_min",
        "summation", "extrapolate", "noslip", "visc_id", "av_alpha", "av_beta", "xsph_eps",
        "lj_d", "lj_r0", "shift_d", "w_dx",
        "cfl", "viscous", "force", "factor", "dt_max",
        "band", "p_neg", "max_neg_frac", "margin",
    ],
)

Arrays = namedtuple(
    "Arrays",
    [
        "x", "v", "rho", "m", "mu", "kind", "p",
        "acc", "xdot", "drho", "vvisc", "c", "tau", "x0", "v0", "rho0", "wall_acc", "volume",
        "anchored",
        "body", "lo", "hi", "box", "periodic", "bounded",
        "grid_lo", "inv_cell", "ncell", "cell_of", "cell_start", "order", "cand", "ncand",
        "x_ref", "nbr", "ndx", "nw", "nf", "nn",
        "counters",
    ],
)


@nb.njit(cache=True)
def update_neighbours(a, p):
    """Verlet candidates (rebuilt when a particle moved > skin/2) and kernel-support rows
    (``neighbours.update_rows``; counters in ``a.counters``). Returns a status."""
    return nbs.update_rows(a.x, a.grid_lo, a.inv_cell, a.ncell, a.periodic, a.box, p.kid, p.h,
                           p.sigma_d, p.support + p.skin, p.skin, a.cell_of, a.cell_start,
                           a.order, a.cand, a.ncand, a.x_ref, a.nbr, a.ndx, a.nw, a.nf, a.nn,
                           a.counters)


@nb.njit(cache=True)
def sph_passes(a, p):
    """The SPH passes of one force evaluation, on current neighbour rows, in their order:

    1. summation density of the fluid (eq. 5-12), if ``p.summation``;
    2. Tait pressure and sound speed (eq. 5-26): of the fluid when the boundary pressure is
       extrapolated, of every particle otherwise;
    3. boundary fields: extrapolated pressure/density/mass of boundary and virtual particles and
       the velocity they show to the viscous terms (pair pass);
    4. viscous stress over rho^2 (strain-rate form) or the transposed-gradient term (full
       form), if that viscosity is selected (pair pass);
    5. momentum, continuity, XSPH and particle-shifting rates into ``acc`` [m/s^2], ``drho``
       [kg/m^3/s] and ``xdot`` [m/s] (pair pass; body force on fluid only).

    Each pass needs the fields of the one before (3 the pressures of 2, 4-5 the velocities
    of 3), so the order is physics, not style.
    """
    if p.summation:
        eq.summation_density(a.kind, a.m, a.nbr, a.nw, a.nn, p.w0, a.rho)
    eq.tait_eos(a.kind, a.rho, p.rho0, p.b, p.gamma, p.c0, p.p_back, p.extrapolate, a.p, a.c,
                p.p_min)
    eq.boundary_fields(a.kind, a.v, a.wall_acc, a.rho, a.p, a.c, a.m, a.volume, a.nbr, a.ndx,
                       a.nw, a.nn, a.body, p.extrapolate, p.noslip, p.rho0, p.b, p.gamma, p.c0,
                       p.p_back, a.vvisc)
    if p.visc_id == eq.VISC_STRAIN_RATE:
        eq.viscous_stress_over_rho2(a.kind, a.vvisc, a.rho, a.m, a.mu, a.nbr, a.ndx, a.nf,
                                    a.nn, a.tau)
    elif p.visc_id == eq.VISC_FULL:
        eq.transposed_gradient_over_rho2(a.kind, a.vvisc, a.rho, a.m, a.mu, a.nbr, a.ndx, a.nf,
                                         a.nn, a.tau)
    eq.rates(a.kind, a.v, a.vvisc, a.rho, a.p, a.c, a.m, a.mu, a.tau, a.nbr, a.ndx, a.nf, a.nw,
             a.nn, p.visc_id, p.av_alpha, p.av_beta, p.h, p.xsph_eps, p.lj_d, p.lj_r0, a.body,
             not p.summation, not p.extrapolate, p.shift_d, p.w_dx, p.w0, a.acc, a.drho, a.xdot)


@nb.njit(cache=True)
def evaluate(a, p):
    """Rates of the current state into acc, drho, xdot (and p, c, vvisc, tau; rho, m of
    non-fluid particles when extrapolated): neighbour update, then ``sph_passes``. Returns a
    status; on GROW_* no pass has run (enlarge the rows and call again)."""
    st = update_neighbours(a, p)
    if st != OK:
        return st
    sph_passes(a, p)
    return OK


@nb.njit(cache=True)
def step_extremes(kind, v, c, rho, mu, acc):
    """(c_max [m/s], |v|_max over all particles [m/s], nu_max [m^2/s], |a|_max of fluid [m/s^2])."""
    n, dim = v.shape
    cmax = 0.0
    vmax2 = 0.0
    numax = 0.0
    amax2 = 0.0
    for i in range(n):
        v2 = 0.0
        for d in range(dim):
            v2 += v[i, d] * v[i, d]
        if v2 > vmax2:
            vmax2 = v2
        if kind[i] != FLUID:
            continue
        if c[i] > cmax:
            cmax = c[i]
        nu = mu[i] / rho[i]
        if nu > numax:
            numax = nu
        a2 = 0.0
        for d in range(dim):
            a2 += acc[i, d] * acc[i, d]
        if a2 > amax2:
            amax2 = a2
    return cmax, math.sqrt(vmax2), numax, math.sqrt(amax2)


@nb.njit(cache=True)
def _restore(a):
    n, dim = a.x.shape
    for i in range(n):
        for d in range(dim):
            a.x[i, d] = a.x0[i, d]
            a.v[i, d] = a.v0[i, d]
        a.rho[i] = a.rho0[i]


@nb.njit(cache=True)
def run_steps(a, p, t, t_end, max_steps):
    """Advance from time t [s] towards t_end [s] by at most max_steps predictor-corrector steps.

    Returns (status, steps taken, new time [s], last dt taken [s], last controller dt [s] (before
    the cut to land on t_end), criterion code, particle, value); particle/value describe a
    fired guard (status >= GUARD).
    """
    eps = 1e-12 * max(abs(t_end), 1.0)
    nonfluid_density = not p.extrapolate
    dt = 0.0
    dt_ctrl = 0.0
    crit = CFL
    steps = 0
    for _ in range(max_steps):
        if t >= t_end - eps:
            break
        st = evaluate(a, p)
        if st != OK:
            return st, steps, t, dt, dt_ctrl, crit, -1, 0.0
        cmax, vmax, numax, amax = step_extremes(a.kind, a.v, a.c, a.rho, a.mu, a.acc)
        dt, crit = select_dt(p.h, cmax, vmax, numax, amax, p.cfl, p.viscous, p.force,
                             p.factor, p.dt_max)
        dt_ctrl = dt
        if t_end - t < dt:
            dt = t_end - t
        _save(a.x, a.v, a.rho, a.x0, a.v0, a.rho0)
        _advance(a.kind, a.anchored, a.x, a.v, a.rho, a.x0, a.v0, a.rho0, a.xdot, a.acc, a.drho,
                 0.5 * dt, nonfluid_density)
        _wrap_periodic(a.x, a.lo, a.box, a.periodic)
        st = evaluate(a, p)
        if st != OK:
            _restore(a)
            return st, steps, t, dt, dt_ctrl, crit, -1, 0.0
        _advance(a.kind, a.anchored, a.x, a.v, a.rho, a.x0, a.v0, a.rho0, a.xdot, a.acc, a.drho,
                 dt, nonfluid_density)
        _wrap_periodic(a.x, a.lo, a.box, a.periodic)
        t += dt
        steps += 1
        # end-of-step fluid pressures, for the tensile guard and for output
        eq.tait_eos(a.kind, a.rho, p.rho0, p.b, p.gamma, p.c0, p.p_back, True, a.p, a.c,
                    p.p_min)
        code, i, value = gd.check_state(a.kind, a.x, a.v, a.rho, a.lo, a.hi, a.bounded,
                                        p.margin, p.rho0, p.band, a.p, p.p_neg,
                                        p.max_neg_frac)
        if code != gd.OK:
            return GUARD + code, steps, t, dt, dt_ctrl, crit, i, value
    return OK, steps, t, dt, dt_ctrl, crit, -1, 0.0


@nb.njit(parallel=True, cache=True)
def _save(x, v, rho, x0, v0, rho0):
    n, dim = x.shape
    for i in nb.prange(n):
        for d in range(dim):
            x0[i, d] = x[i, d]
            v0[i, d] = v[i, d]
        rho0[i] = rho[i]


@nb.njit(parallel=True, cache=True)
def _advance(kind, anchored, x, v, rho, x0, v0, rho0, xdot, acc, drho, dt, nonfluid_density):
    """y = y0 + dt f for fluid (eqs. 6-2/6-3); kinematic x = x0 + dt v for the others, except
    anchored ones (``anchored[i] != 0``: a wall sliding along itself, e.g. a cavity lid, whose
    velocity is a surface velocity and whose particles stay in place)."""
    n, dim = x.shape
    for i in nb.prange(n):
        if anchored[i] == 0:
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
