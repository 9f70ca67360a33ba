"""Weakly compressible SPH fluid in numba (thesis ch. 5 / 6.2.1), usable alone or from YADE.

Quick start::

    from sph_plugin.cases import PoiseuilleCase
    case = PoiseuilleCase(n_across=20)
    solver = case.make_solver()
    solver.run(0.1)

See ``sph_plugin/README.md`` for the API, the formulations and the measured numbers.
"""

import os as _os

# Threading layer: numba's default pick (TBB) leaks memory on every parallel launch with
# numba 0.68 here (measured: +100 kB and a growing cost per step; numba issue #10225), so
# prefer OpenMP with a passive wait policy (spinning workers starve the main thread on a shared
# 2-core machine). Users who set NUMBA_THREADING_LAYER / OMP_WAIT_POLICY keep their choice.
_os.environ.setdefault("OMP_WAIT_POLICY", "PASSIVE")
if "NUMBA_THREADING_LAYER" not in _os.environ:
    import numba as _numba

    _numba.config.THREADING_LAYER_PRIORITY = ["omp", "workqueue", "tbb"]

from .config import Domain, SPHConfig  # noqa: E402
from .guards import GuardConfig, SPHGuardError, SPHRefusedError  # noqa: E402
from .integrator import RunPlan, Solver, evaluate_rates  # noqa: E402
from .state import BOUNDARY, FLUID, VIRTUAL, ParticleState, make_particles  # noqa: E402
from .timestep import TimestepControl  # noqa: E402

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
