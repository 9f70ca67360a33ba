"""Time-step control: CFL (sound + flow speed), viscous diffusion and acceleration limits.

``dt = factor * min(dt_cfl, dt_visc, dt_force, dt_max)`` with

* ``dt_cfl   = cfl * h / (c_max + |v|_max)`` - acoustic CFL including the flow speed;
* ``dt_visc  = viscous * h^2 / nu_max``, ``nu = mu / rho`` - explicit diffusion stability;
* ``dt_force = force * sqrt(h / |a|_max)`` - particles must not move more than a fraction of h
  under their acceleration (body force included) in one step.

Default safety factors are those of Morris et al. (1997), sect. 2.4: 0.25 (CFL), 0.125
(viscous) and 0.25 (force), which they found stable for the quintic kernel with h = dx.
``factor`` (<= 1 recommended) is the overall "dt safety factor" swept in the benchmarks.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

#: criterion names, indexed by the codes of ``stepper.choose_dt``
CRITERIA = ("cfl", "viscous", "force", "dt_max")


@dataclass(frozen=True)
class TimestepControl:
    """Safety factors of the step limits (dimensionless) and an absolute cap dt_max [s]."""

    cfl: float = 0.25
    viscous: float = 0.125
    force: float = 0.25
    factor: float = 1.0
    dt_max: float = math.inf


def limits(h: float, c_max: float, v_max: float, nu_max: float, a_max: float,
           control: TimestepControl) -> dict[str, float]:
    """Each step limit [s] (before the overall factor), keyed by criterion name."""
    return {
        "cfl": control.cfl * h / (c_max + v_max) if c_max + v_max > 0 else math.inf,
        "viscous": control.viscous * h * h / nu_max if nu_max > 0 else math.inf,
        "force": control.force * math.sqrt(h / a_max) if a_max > 0 else math.inf,
        "dt_max": control.dt_max,
    }


def choose_dt(h: float, c_max: float, v_max: float, nu_max: float, a_max: float,
              control: TimestepControl) -> tuple[float, str]:
    """The step [s] and the name of the limiting criterion ('cfl', 'viscous', 'force', 'dt_max').

    Args:
        h: smoothing length [m]; c_max: largest sound speed [m/s]; v_max: largest particle speed
        [m/s]; nu_max: largest kinematic viscosity [m^2/s]; a_max: largest fluid acceleration
        including body force [m/s^2].
    """
    lim = limits(h, c_max, v_max, nu_max, a_max, control)
    name = min(lim, key=lim.get)
    dt = lim[name]
    if dt == control.dt_max:
        return dt, name  # the cap is absolute, not scaled by the factor
    return control.factor * dt, name


def estimate_dt(h: float, c0: float, flow_speed: float, nu_max: float, body_accel,
                control: TimestepControl) -> tuple[float, str]:
    """A-priori step [s] for planning a run, from c0 [m/s], the expected flow speed [m/s], the
    largest kinematic viscosity [m^2/s] and the body acceleration [m/s^2]."""
    a = float(np.linalg.norm(np.asarray(body_accel, dtype=float)))
    return choose_dt(h, c0, flow_speed, nu_max, a, control)
