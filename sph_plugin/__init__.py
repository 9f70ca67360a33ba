"""Weakly compressible SPH fluid in numba (thesis ch. 5 / 6.2.1), usable alone or from YADE.

Quick start::

    from sph_plugin.cases import PoiseuilleCase
    case = PoiseuilleCase(n_across=20)
    solver = case.make_solver()
    solver.run(0.1)

See ``sph_plugin/README.md`` for the API, the formulations and the measured numbers.
"""

from .config import Domain, SPHConfig
from .guards import GuardConfig, SPHGuardError, SPHRefusedError
from .integrator import RunPlan, Solver, evaluate_rates
from .state import BOUNDARY, FLUID, VIRTUAL, ParticleState, make_particles
from .timestep import TimestepControl

__all__ = [
    "BOUNDARY",
    "FLUID",
    "VIRTUAL",
    "Domain",
    "GuardConfig",
    "ParticleState",
    "RunPlan",
    "SPHConfig",
    "SPHGuardError",
    "SPHRefusedError",
    "Solver",
    "TimestepControl",
    "evaluate_rates",
    "make_particles",
]
