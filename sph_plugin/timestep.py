"""Time-step control: CFL (sound + flow speed), viscous diffusion and acceleration limits.

``dt = min(factor * min(dt_cfl, dt_visc, dt_force), dt_max)`` with

* ``dt_cfl   = cfl * h / (c_max + |v|_max)`` - acoustic CFL including the flow speed;
* ``dt_visc  = viscous * h^2 / nu_max``, ``nu = mu / rho`` - explicit diffusion stability;
* ``dt_force = force * sqrt(h / |a|_max)`` - particles must not move more than a fraction of h
  under their acceleration (body force included) in one step.

Default safety factors are those of Morris et al. (1997), sect. 2.4: 0.25 (CFL), 0.125
(viscous) and 0.25 (force), which they found stable for the quintic kernel with h = dx.
``factor`` (<= 1 recommended) is the overall "dt safety factor" swept in the benchmarks;
the cap ``dt_max`` [s] is absolute.

The rule is written once, in the numba functions ``step_limits`` / ``select_dt`` that the step
loop calls; ``limits``, ``choose_dt`` and ``estimate_dt`` are their Python interface, so a plan
made before a run picks the step the run itself picks.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numba as nb
import numpy as np

#: criterion names, indexed by the codes of ``select_dt``
CRITERIA = ("cfl", "viscous", "force", "dt_max")
#: criterion codes returned by ``select_dt`` (indices into ``CRITERIA``)
CFL, VISCOUS, FORCE, DT_MAX = 0, 1, 2, 3


@dataclass(frozen=True)
class TimestepControl:
    """Safety factors of the step limits (dimensionless) and an absolute cap dt_max [s]."""

    cfl: float = 0.25
    viscous: float = 0.125
    force: float = 0.25
    factor: float = 1.0
    dt_max: float = math.inf


@nb.njit(cache=True)
def step_limits(h, c_max, v_max, nu_max, a_max, cfl, viscous, force):
    """(dt_cfl, dt_visc, dt_force) [s] before the overall factor; inf where the speed, viscosity
    or acceleration it divides by is zero."""
    dt_cfl = cfl * h / (c_max + v_max) if c_max + v_max > 0.0 else math.inf
    dt_visc = viscous * h * h / nu_max if nu_max > 0.0 else math.inf
    dt_force = force * math.sqrt(h / a_max) if a_max > 0.0 else math.inf
    return dt_cfl, dt_visc, dt_force


@nb.njit(cache=True)
def select_dt(h, c_max, v_max, nu_max, a_max, cfl, viscous, force, factor, dt_max):
    """(dt [s], criterion code): ``factor`` x the smallest of the three limits, or ``dt_max``
    if that is smaller (the cap is absolute, not scaled by the factor). Ties go to the earlier
    criterion in ``CRITERIA``. Numba, so the step loop (``stepper.run_steps``) calls it."""
    dt_cfl, dt_visc, dt_force = step_limits(h, c_max, v_max, nu_max, a_max, cfl, viscous,
                                            force)
    best = dt_cfl
    crit = CFL
    if dt_visc < best:
        best = dt_visc
        crit = VISCOUS
    if dt_force < best:
        best = dt_force
        crit = FORCE
    best *= factor
    if dt_max < best:
        return dt_max, DT_MAX
    return best, crit


def limits(h: float, c_max: float, v_max: float, nu_max: float, a_max: float,
           control: TimestepControl) -> dict[str, float]:
    """Each step limit [s] (before the overall factor), keyed by criterion name."""
    lim = step_limits(float(h), float(c_max), float(v_max), float(nu_max), float(a_max),
                      float(control.cfl), float(control.viscous), float(control.force))
    return dict(zip(CRITERIA, (*lim, control.dt_max), strict=True))


def choose_dt(h: float, c_max: float, v_max: float, nu_max: float, a_max: float,
              control: TimestepControl) -> tuple[float, str]:
    """The step [s] and the name of the limiting criterion ('cfl', 'viscous', 'force', 'dt_max'),
    as the step loop chooses it (``select_dt``).

    Args:
        h: smoothing length [m]; c_max: largest sound speed [m/s]; v_max: largest particle speed
        [m/s]; nu_max: largest kinematic viscosity [m^2/s]; a_max: largest fluid acceleration
        including body force [m/s^2].
    """
    dt, code = select_dt(float(h), float(c_max), float(v_max), float(nu_max), float(a_max),
                         float(control.cfl), float(control.viscous), float(control.force),
                         float(control.factor), float(control.dt_max))
    return dt, CRITERIA[code]


def estimate_dt(h: float, c0: float, flow_speed: float, nu_max: float, body_accel,
                control: TimestepControl) -> tuple[float, str]:
    """A-priori step [s] for planning a run, from c0 [m/s], the expected flow speed [m/s], the
    largest kinematic viscosity [m^2/s] and the body acceleration [m/s^2]."""
    a = float(np.linalg.norm(np.asarray(body_accel, dtype=float)))
    return choose_dt(h, c0, flow_speed, nu_max, a, control)
