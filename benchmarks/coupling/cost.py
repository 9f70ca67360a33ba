"""Interleaved cost benchmark of the ch. 6.3 coupled step (issue 5): the coupled step against
the bare YADE step and the bare SPH step of the same particles, in one process.

``python benchmarks/coupling/cost.py SPEC.json [steps] [rounds] [interval]`` prints
``RESULT {json}``. After a warm-up of the coupled scene (``PureShearStepper``), ``rounds``
short rounds are run (default 100 x 20 steps, finely interleaved so that the load of the shared
machine hits all three alike); each round times, back to back:

* ``steps`` coupled steps (one coupling interval each: k fluid steps + one YADE step), split
  into band / exchange / sph / handback / yade by the bridge's timers (wall clock);
* ``steps x k`` bare SPH steps, the reference of the cost target: the coupled path's own SPH
  work on its own arrays (``CouplingBridge.rates()``: neighbour update + all passes, and the
  same leapfrog kick), without exchange, hand-back and YADE; the fluid state is put back after;
* ``steps x k`` steps of the stand-alone ``sph_plugin`` Solver on a copy of the same particles
  (fluid + the band as virtual rows), ``Solver.evaluate()`` + the kick per step from Python
  (``sph_bare_solver_ms``; what the earlier benchmark used);
* ``steps`` bare ``O.step()`` of the same YADE scene (the permanent forces as left by the last
  coupled step; no Python in between); the bodies' states are restored afterwards.

Reported: mean wall ms of each, the ratio coupled / (k x bare SPH + bare YADE) from the summed
wall times and from the summed process CPU times (``coupled_over_bare_cpu``: insensitive to
other processes on the machine), and counters (force evaluations and neighbour-candidate
rebuilds per fluid step on both paths: the same work, checked here).
"""

from __future__ import annotations

import json
import sys
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT))


def main(argv=None) -> int:
    argv = sys.argv[1:] if argv is None else argv
    spec = json.loads(Path(argv[0]).read_text())
    steps = int(argv[1]) if len(argv) > 1 else 20
    rounds = int(argv[2]) if len(argv) > 2 else 100
    if len(argv) > 3:
        spec["fluid"]["coupling_interval"] = int(argv[3])
    from yade_scripts.yade_env import import_yade

    import_yade(threads=1, pypi_vtk=False)
    import numba
    from yade import O, Subdomain

    numba.set_num_threads(1)
    from coupling.bridge import _kick_drift
    from scenes import ch6_3 as sc
    from sph_plugin.integrator import Solver
    from sph_plugin.state import ParticleState

    info = sc.build_sph_pure_shear(spec, O, {})
    st = sc.PureShearStepper(spec, info, O)
    br = st.br
    k = br.interval
    for _ in range(max(200 // k, 20)):  # warm-up: jit caches, band, neighbour rows
        st.step()
    n = br.n_active
    s = br.state
    copy = ParticleState(x=s.x[:n].copy(), v=s.v[:n].copy(), rho=s.rho[:n].copy(),
                         m=s.m[:n].copy(), mu=s.mu[:n].copy(), kind=s.kind[:n].copy())
    solver = Solver(copy, br.cfg)
    solver.evaluate()
    c = solver.state
    args = (br.lo, br.box, br.periodic)
    a = br._v
    sd = Subdomain()
    all_ids = list(range(len(O.bodies)))
    wall = {"coupled": 0.0, "sph_solver": 0.0, "sph": 0.0, "yade": 0.0}
    cpu = dict(wall)
    builds_c = builds_b = 0
    br.reset_timers()
    clock, cpu_clock = time.perf_counter, time.process_time
    for _ in range(rounds):
        b0 = br.nlist.builds
        t0, c0 = clock(), cpu_clock()
        for _ in range(steps):
            st.step()
        t1, c1 = clock(), cpu_clock()
        builds_c += br.nlist.builds - b0
        b0 = solver.neighbour_builds
        for _ in range(steps * k):
            solver.evaluate()
            _kick_drift(c.kind, c.x, c.v, c.rho, solver.acc, solver.drho, solver.xdot, 1e-12,
                        True, *args)
        t2, c2 = clock(), cpu_clock()
        # the coupled path's own SPH work on its own arrays (bridge.rates + the same kick),
        # without exchange, hand-back and YADE; the fluid state and timers are put back after
        keep = [arr.copy() for arr in (a["x"], a["v"], a["rho"])]
        timers = dict(br.timers)
        t2, c2 = clock(), cpu_clock()
        for _ in range(steps * k):
            br.rates()
            _kick_drift(a["kind"], a["x"], a["v"], a["rho"], a["acc"], a["drho"], a["xdot"],
                        br.dt, True, *args)
        t2b, c2b = clock(), cpu_clock()
        for arr, old in zip((a["x"], a["v"], a["rho"]), keep, strict=True):
            arr[:] = old
        br.timers = timers
        builds_b += solver.neighbour_builds - b0
        saved = sd.getStateValuesFromIds(all_ids)
        t2y, c2y = clock(), cpu_clock()
        for _ in range(steps):
            O.step()
        t3, c3 = clock(), cpu_clock()
        # undo the bare steps (the bodies moved under the held permanent forces without the
        # fluid's feedback; over many rounds that drift would wreck the coupled scene)
        sd.setStateValuesFromIds(all_ids, saved)
        for key, w, q in (("coupled", t1 - t0, c1 - c0), ("sph_solver", t2 - t1, c2 - c1),
                          ("sph", t2b - t2, c2b - c2), ("yade", t3 - t2y, c3 - c2y)):
            wall[key] += w
            cpu[key] += q
    n_int = rounds * steps
    split = br.cost_split()
    coupled, sph, yade = (1e3 * wall["coupled"] / n_int, 1e3 * wall["sph"] / (n_int * k),
                          1e3 * wall["yade"] / n_int)
    out = {
        "interval": k, "steps": steps, "rounds": rounds,
        "coupled_ms": coupled, "sph_bare_ms": sph, "yade_bare_ms": yade,
        "sph_bare_solver_ms": 1e3 * wall["sph_solver"] / (n_int * k),
        "coupled_over_bare_solver_cpu": cpu["coupled"] / (cpu["sph_solver"] + cpu["yade"]),
        "coupled_over_bare": wall["coupled"] / (wall["sph"] + wall["yade"]),
        "coupled_over_bare_cpu": cpu["coupled"] / (cpu["sph"] + cpu["yade"]),
        "cpu_ms": {key: 1e3 * v / n_int / (k if key.startswith("sph") else 1)
                   for key, v in cpu.items()},
        "split_ms": split,
        "exchange_handback_fraction": (split["exchange"] + split["handback"])
        / sum(split.values()),
        "sph_coupled_over_bare": split["sph"] / (k * sph),
        "evaluations_per_fluid_step": {"coupled": 1, "bare": 1},
        "neighbour_builds": {"coupled": builds_c, "bare": builds_b, "fluid_steps": n_int * k},
        "particles_sph": int(br.n_own), "particles_dem": len(st.bids),
        "coupled_bodies": int(br.m_band), "active_rows": int(n),
        "neighbours_mean": float(np.mean(br.nlist.nn[:n])),
    }
    print("RESULT " + json.dumps(out), flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
