"""Run guards: stop a run with an error that names the cause, the step and a particle.

Checked after every step (numba, one pass): non-finite position/velocity/density of any particle;
fluid density outside ``rho0 * (1 +- density_band)``; a fluid particle outside a bounded
direction of the domain; more than ``max_negative_fraction`` of the fluid below
``-negative_pressure_tol * rho0 c0^2`` (the tensile-instability regime the thesis does not
treat). The state at failure is attached to the exception and, if a dump directory is set,
written to ``<dump_dir>/sph_failure_step<step>.npz``.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numba as nb
import numpy as np

from .state import FLUID

OK = 0
NON_FINITE = 1
DENSITY_BAND = 2
LEFT_DOMAIN = 3
NEGATIVE_PRESSURE = 4
CAUSES = {
    NON_FINITE: "non_finite",
    DENSITY_BAND: "density_band",
    LEFT_DOMAIN: "left_domain",
    NEGATIVE_PRESSURE: "negative_pressure",
}


@dataclass(frozen=True)
class GuardConfig:
    """Thresholds of the guards (dimensionless).

    Attributes:
        density_band: allowed relative deviation |rho/rho0 - 1| of fluid particles.
        negative_pressure_tol: a particle counts as "negative" when p < -tol * rho0 c0^2
            (tol = 1e-3 means a density deficit of about 0.1 %).
        max_negative_fraction: fraction of fluid particles allowed to be negative.
        domain_margin: tolerance beyond the domain bounds, in smoothing lengths.
        dump_dir: directory for the failure state (.npz), or None to keep it in memory only.
    """

    density_band: float = 0.05
    negative_pressure_tol: float = 1e-3
    max_negative_fraction: float = 0.2
    domain_margin: float = 0.0
    dump_dir: str | None = None


class SPHGuardError(RuntimeError):
    """A guard stopped the run.

    Attributes: ``cause`` (one of 'non_finite', 'density_band', 'left_domain',
    'negative_pressure'), ``step`` (index of the failed step), ``time`` [s], ``particle`` (index
    into the state arrays), ``particle_id`` (stable id), ``value`` (the offending value),
    ``state`` (copy of the ParticleState at failure), ``dump_path`` (npz path or None).
    """

    def __init__(self, cause, step, time, particle, particle_id, value, state, dump_path):
        self.cause = cause
        self.step = step
        self.time = time
        self.particle = particle
        self.particle_id = particle_id
        self.value = value
        self.state = state
        self.dump_path = dump_path
        where = f"; state saved to {dump_path}" if dump_path else ""
        super().__init__(
            f"SPH guard '{cause}' fired at step {step} (t = {time:.6g} s), particle id "
            f"{particle_id} (value {value:.6g}){where}"
        )


class SPHRefusedError(RuntimeError):
    """A run was refused before it started (e.g. far too many steps for the step budget).

    Attributes: ``n_steps`` (estimated steps), ``dt`` [s], ``criterion`` (limiting criterion),
    ``reason`` (text).
    """

    def __init__(self, n_steps, dt, criterion, reason):
        self.n_steps = n_steps
        self.dt = dt
        self.criterion = criterion
        self.reason = reason
        super().__init__(reason)


@nb.njit(cache=True)
def check_state(kind, x, v, rho, lo, hi, bounded, margin, rho0, band, p, p_neg, max_neg_frac):
    """Return (cause code, particle index, offending value); code 0 when all is well.

    ``p`` must hold current fluid pressures; ``p_neg`` [Pa] is the negative-pressure threshold
    (a particle is negative when p < -p_neg).
    """
    n, dim = x.shape
    n_fluid = 0
    n_neg = 0
    worst_neg = 0.0
    worst_i = -1
    for i in range(n):
        for d in range(dim):
            if not (np.isfinite(x[i, d]) and np.isfinite(v[i, d])):
                return 1, i, x[i, d] if not np.isfinite(x[i, d]) else v[i, d]
        if not np.isfinite(rho[i]):
            return 1, i, rho[i]
    for i in range(n):
        if kind[i] != FLUID:
            continue
        n_fluid += 1
        dev = rho[i] / rho0 - 1.0
        if abs(dev) > band:
            return 2, i, rho[i]
        for d in range(dim):
            if bounded[d] and (x[i, d] < lo[d] - margin or x[i, d] > hi[d] + margin):
                return 3, i, x[i, d]
        if p[i] < -p_neg:
            n_neg += 1
            if p[i] < worst_neg:
                worst_neg = p[i]
                worst_i = i
    if n_fluid > 0 and n_neg > max_neg_frac * n_fluid:
        return 4, worst_i, worst_neg
    return 0, -1, 0.0


def dump_state(state, dump_dir: str | None, step: int, **meta) -> str | None:
    """Write the state arrays and metadata to ``dump_dir/sph_failure_step<step>.npz``."""
    if dump_dir is None:
        return None
    path = Path(dump_dir)
    path.mkdir(parents=True, exist_ok=True)
    out = path / f"sph_failure_step{step}.npz"
    np.savez(out, **state.as_dict(), **{k: np.asarray(v) for k, v in meta.items()})
    return str(out)
