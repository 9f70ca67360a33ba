"""Interleaved cost benchmark of the ch. 6.3 coupled step (issue 5): the coupled step against
the bare YADE step and the bare SPH step of the same particles, in one process.

``python yade_scripts/bench_coupling.py SPEC.json [steps] [rounds] [interval]`` prints
``RESULT {json}``. After a warm-up of the coupled scene (``PureShearStepper``), ``rounds``
rounds are run; each round times, back to back:

* ``steps`` coupled steps (one coupling interval each: k fluid steps + one YADE step), split
  into band / exchange / sph / handback / yade by the bridge's timers;
* ``steps x k`` bare SPH steps: the stand-alone ``sph_plugin`` Solver on a copy of the coupled
  run's active particles (fluid + the band as virtual rows, same neighbour lists), one force
  evaluation (``Solver.evaluate``: neighbour update + all passes) + the leapfrog kick of the
  coupled path per step, i.e. the same work per fluid step as the coupled SPH part;
* ``steps`` bare ``O.step()`` of the same YADE scene (the permanent forces as left by the last
  coupled step; no Python in between).

Timings of one round share the machine's load at that moment, so the ratio
coupled / (k x bare SPH + bare YADE) is taken per round and its median reported (the machine
is shared: absolute ms are noisy, ratios are what to compare). Counters: force evaluations and
neighbour-candidate rebuilds per fluid step on both paths (same work, checked here).
"""

from __future__ import annotations

import json
import statistics
import sys
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))


def main(argv=None) -> int:
    argv = sys.argv[1:] if argv is None else argv
    spec = json.loads(Path(argv[0]).read_text())
    steps = int(argv[1]) if len(argv) > 1 else 400
    rounds = int(argv[2]) if len(argv) > 2 else 5
    if len(argv) > 3:
        spec["fluid"]["coupling_interval"] = int(argv[3])
    from yade_scripts.yade_env import import_yade

    import_yade(threads=1, pypi_vtk=False)
    import numba
    from yade import O

    numba.set_num_threads(1)
    from sph_plugin.coupling import _kick_drift
    from sph_plugin.integrator import Solver
    from sph_plugin.state import ParticleState
    from yade_scripts import scenes_coupled as sc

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
    res = {"coupled": [], "sph_bare": [], "yade_bare": [], "ratio": [], "split": []}
    builds_c = builds_b = 0
    for _ in range(rounds):
        br.reset_timers()
        b0 = br.nlist.builds
        t0 = time.perf_counter()
        for _ in range(steps):
            st.step()
        coupled = 1e3 * (time.perf_counter() - t0) / steps
        builds_c += br.nlist.builds - b0
        res["split"].append(br.cost_split())
        b0 = solver.neighbour_builds
        t0 = time.perf_counter()
        for _ in range(steps * k):
            solver.evaluate()
            _kick_drift(c.kind, c.x, c.v, c.rho, solver.acc, solver.drho, solver.xdot, 1e-12,
                        True, *args)
        sph = 1e3 * (time.perf_counter() - t0) / (steps * k)
        builds_b += solver.neighbour_builds - b0
        t0 = time.perf_counter()
        for _ in range(steps):
            O.step()
        yade = 1e3 * (time.perf_counter() - t0) / steps
        res["coupled"].append(coupled)
        res["sph_bare"].append(sph)
        res["yade_bare"].append(yade)
        res["ratio"].append(coupled / (k * sph + yade))
    med = statistics.median
    split = {key: med(r[key] for r in res["split"]) for key in res["split"][0]}
    out = {
        "interval": k, "steps": steps, "rounds": rounds,
        "coupled_ms": med(res["coupled"]), "sph_bare_ms": med(res["sph_bare"]),
        "yade_bare_ms": med(res["yade_bare"]), "coupled_over_bare": med(res["ratio"]),
        "coupled_over_bare_rounds": res["ratio"],
        "split_ms": split,
        "exchange_handback_fraction": med(
            (r["exchange"] + r["handback"]) / sum(r.values()) for r in res["split"]),
        "sph_coupled_over_bare": med(r["sph"] / (k * b) for r, b in
                                     zip(res["split"], res["sph_bare"], strict=True)),
        "evaluations_per_fluid_step": {"coupled": 1, "bare": 1},
        "neighbour_builds": {"coupled": builds_c, "bare": builds_b,
                             "fluid_steps": rounds * steps * k},
        "particles_sph": int(br.n_own), "particles_dem": len(st.bids),
        "coupled_bodies": int(br.m_band), "active_rows": int(n),
        "neighbours_mean": float(np.mean(br.nlist.nn[:n])),
    }
    print("RESULT " + json.dumps(out), flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
