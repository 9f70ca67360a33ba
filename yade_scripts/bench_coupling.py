"""Bare costs for the coupling benchmark (issue 5): the YADE step and the SPH force evaluation
of a ch. 6.3 scene with the same particle counts, each without the other.

``python yade_scripts/bench_coupling.py SPEC.json [steps]`` prints ``RESULT {json}``:
``yade_bare_ms`` (``O.step()`` of the scene's DEM boundary bodies and walls, no coupling),
``sph_bare_ms`` (stand-alone ``sph_plugin`` Solver: one force evaluation incl. neighbour
update, the fluid plus the boundary particles as fixed SPH boundary particles, plus the
leapfrog update of the fluid arrays), particle counts.
"""

from __future__ import annotations

import json
import sys
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))


def main(argv=None) -> int:
    argv = sys.argv[1:] if argv is None else argv
    spec = json.loads(Path(argv[0]).read_text())
    steps = int(argv[1]) if len(argv) > 1 else 500
    from yade_scripts.yade_env import import_yade

    import_yade(threads=1, pypi_vtk=False)
    import numba
    from yade import O

    numba.set_num_threads(1)
    from sph_plugin.coupling import _kick_drift
    from sph_plugin.integrator import Solver
    from sph_plugin.state import BOUNDARY, FLUID, ParticleState, make_particles
    from yade_scripts import scenes_coupled as sc

    info = sc.build_sph_pure_shear(spec, O, {})
    stepper = sc.PureShearStepper(spec, info, O)  # same SPH config as the coupled run
    cfg = stepper.br.cfg
    O.step()
    t0 = time.perf_counter()
    for _ in range(steps):
        O.step()
    yade_ms = 1e3 * (time.perf_counter() - t0) / steps
    p = info["plan"]
    sites = sc.lattice_sites(p, spec["block"]["nx"], spec["block"]["ny"], spec["block"]["layers"],
                             spec["block"].get("extension", 3))
    m = p["rho"] * p["dx"] * p["dy"]
    mu = float(spec["fluid"]["viscosity"])
    parts = [make_particles(sites["fluid"], FLUID, p["rho"], m, mu)]
    parts += [make_particles(sites[g], BOUNDARY, p["rho"], m, mu) for g in sc.GROUPS]
    state = ParticleState.concatenate(parts)
    solver = Solver(state, cfg)
    solver.evaluate()
    s = solver.state
    t0 = time.perf_counter()
    for _ in range(steps):
        solver.evaluate()
        _kick_drift(s.kind, s.x, s.v, s.rho, solver.acc, solver.drho, solver.xdot, 1e-12, True,
                    np.asarray(cfg.domain.lo, float),
                    np.asarray(cfg.domain.hi, float) - np.asarray(cfg.domain.lo, float),
                    np.zeros(2, dtype=np.int8))
    sph_ms = 1e3 * (time.perf_counter() - t0) / steps
    out = {"yade_bare_ms": yade_ms, "sph_bare_ms": sph_ms,
           "particles_sph": int(len(sites["fluid"])), "particles_dem": len(info["particle_ids"]),
           "steps": steps}
    print("RESULT " + json.dumps(out), flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
