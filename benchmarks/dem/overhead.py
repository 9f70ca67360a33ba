"""Benchmark: our runner's per-step Python (controllers, hooks, recorder, bond-event detection,
guards) against bare YADE on the same 20k-particle bonded scene (issue 4, item 6).

Usage: python benchmarks/dem/overhead.py --threads N --steps S --out CSV [--rounds R]

One scene is built once (bonding step and a warm-up not timed); the variants then run in
interleaved rounds of S steps on the same, continuing scene (bare, ours, bare, ours, ...), so
that load from other jobs on a shared machine hits all variants alike; the order turns by one
variant each round, since the loaded scene's step gets dearer as it goes. Per variant the CSV gets
the best round's wall and process CPU time (columns variant, particles, bonds, threads, steps,
rounds, wall_s, cpu_s, us_per_particle_step, us_per_particle_step_cpu, overhead_vs_bare,
overhead_vs_bare_cpu), and, measured inside each round, the time of our Python between steps
over the time inside ``O.step()`` (python_over_step_min / _median: the overhead a loaded
machine cannot fake, since both are timed in the same loop), full_scans, note. Variants:
- ``bare``: ``O.run(S)`` with no Python between steps (the Python thread sleeps in 1 ms polls);
- ``runner``: the runner's per-step work as ``scenes/run_scene.py`` does it: controllers,
  hooks (rotational damping at its default interval), ``O.step()``, ``Recorder.watch`` after
  every step (bond-break events recorded every step: every bond read from memory by
  ``yade_scripts/raw_bonds.py``, checked against the API every 1000 steps), time series +
  guards every 50 steps;
- ``runner_api``: as runner on the recorder's API path (used where the raw reads are refused):
  C++ triggers, a full scan when one fires (shear checks within a budget) and every 50 steps;
- ``step_loop``: a Python loop of ``O.step()`` with nothing else (the cost of driving YADE
  from Python at all, before any of our work);
- ``runner_before``: as runner_api with the recorder of commit fcf6eeb (walls' contacts counted
  after every step, attribute reads by ``attrgetter``), for a side-by-side comparison;
- ``runner_damping_api``: as runner with the velocity dampings through the bulk API (one
  read and write of every body's state per application) instead of the bodies' memory;
- ``runner_events_every_50``: as runner with ``run.event_triggers: false`` (no per-step
  triggers; a full bond scan every 50 steps, events carry the step of that scan);
- ``only_ctrl``, ``only_hooks``, ``only_watch``, ``only_record``: step_loop plus one part of
  the runner's work (controllers; hooks = rotational damping; ``Recorder.watch`` every step;
  time series + guards every 50 steps), to attribute the overhead;
- ``runner_scan_every_step``: as runner with a full bond scan through the API after every
  step;
- ``legacy``: the previous runner (commit 47d21b5): rotational damping every 10 steps, Python
  loop over the bonds every 50 steps;
- ``legacy_events_every_step``: legacy with its Python bond loop after every step.
Numbers from a shared 2-core machine are indicative; run it on an idle one for a clean figure.
"""

from __future__ import annotations

import argparse
import csv
import math
import statistics
import sys
import tempfile
import time
from operator import attrgetter
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT))


def legacy_scan(rec, step: int) -> int:
    """The bond scan of commit 47d21b5: one Python lookup per active bond."""
    O = rec.O
    n = 0
    for k in np.flatnonzero(rec.active):
        i, j = int(rec.bonds[k, 0]), int(rec.bonds[k, 1])
        inter = O.interactions[i, j] if O.interactions.has(i, j) else None
        if inter is not None and inter.isReal and not inter.phys.cohesionBroken:
            continue
        rec.active[k] = False
        n += 1
    return n


def main(argv=None) -> int:
    ap = argparse.ArgumentParser()
    ap.add_argument("--threads", type=int, default=1)
    ap.add_argument("--steps", type=int, default=100, help="steps per round")
    ap.add_argument("--rounds", type=int, default=3)
    ap.add_argument("--warmup", type=int, default=100)
    ap.add_argument("--width", type=float, default=190.0)
    ap.add_argument("--height", type=float, default=120.0)
    ap.add_argument("--out", type=Path, required=True)
    ap.add_argument("--variants", default="bare,step_loop,runner,runner_api,runner_before,"
                    "runner_events_every_50,runner_scan_every_step,legacy")
    ap.add_argument("--slow-variants", default="legacy_events_every_step",
                    help="run in the first round only (too slow to repeat)")
    ap.add_argument("--note", default="")
    ap.add_argument("--bond-model", default="",
                    help="material.bond_model of the scene (default: the config's, brittle_beam); "
                         "esys_thesis adds ESyS's failure check to every step's bond scan")
    a = ap.parse_args(argv)

    from yade_scripts.yade_env import import_yade

    import_yade(threads=a.threads, pypi_vtk=False)
    from yade import O

    from packing.generate import generate
    from scenes.run_scene import check_guards
    from scenes.runner import start_in_memory
    from workflow import specs
    from yade_scripts import hooks as hk

    cfg = specs.load_config()
    spec = specs.resolve(cfg, "bonded_calibration_biaxial", "s0.005", "quick")
    spec["packing"].update({"width": a.width, "height": a.height})
    if a.bond_model:
        spec["material"]["bond_model"] = a.bond_model
    # loading from the first step, so the timed rounds see a loaded, evolving sample
    spec["loading"].update({"t0": 0, "t1": 1})
    pk = generate(a.width, a.height, spec["packing"]["r_min"], spec["packing"]["r_max"], 1)
    tmp = tempfile.TemporaryDirectory()
    # the runner's own step loop (scenes.runner), on the scene the runner would build
    loop = start_in_memory(spec, O, pk, tmp.name, target=10**9)
    loop.step()  # bonding step (not timed): bond constants, the recorder's bonds, dt check
    ctrls, hooks, rec, info = loop.ctrls, loop.hooks, loop.rec, loop.info
    rd = hooks[0]
    legacy_rd = hk.RotationalDamping(O, info["particle_ids"], rd.gamma, every=10)
    n = len(info["particle_ids"])
    nb = len(rec.bonds)
    print(f"[bench] {n} particles, {nb} bonds, dt {O.dt:.4g}, rot. damping every {rd.every} "
          f"steps (legacy 10), {a.threads} thread(s)", flush=True)
    guards = spec["guards"]
    ev_every = loop.ev_every

    in_step = [0.0]  # seconds inside O.step() of the current round (the rest is ours)
    clock = time.perf_counter

    ALL = ("ctrl", "hooks", "watch", "record")

    def ours(steps, scan_every_step=False, triggers=True, parts=ALL, before=False, api=False):
        """The runner's step loop (parts = ALL), with the recorder switched to one of its
        paths; parts = one of ALL: only that part of the runner's work on top of O.step()
        (attribution, not the runner)."""
        rec.triggers = triggers
        fast_getters, raw = (rec._is_real, rec._coh_broken), rec._raw
        if api or before:  # the recorder's API path (its fallback when raw reads are refused)
            rec._compact()  # (the raw path's recorded bonds out of the held lists first)
            rec._raw = None
        if before:  # the recorder of commit fcf6eeb: attrgetter reads
            rec._is_real, rec._coh_broken = attrgetter("isReal"), attrgetter("cohesionBroken")
        if parts == ALL:
            loop.ev_every = 1 if scan_every_step else ev_every
            loop.in_step = 0.0
            for _ in range(steps):
                if before:  # ... and the walls' contacts counted after every step
                    rec._last_total = -1
                loop.step()
            in_step[0] += loop.in_step
            loop.ev_every = ev_every
        else:
            for c in ctrls:  # the round's constant wall velocities
                c.apply(O, O.iter)
            for _ in range(steps):
                step = O.iter
                if "ctrl" in parts:
                    for c in ctrls:
                        c.apply(O, step)
                if "hooks" in parts:
                    for h in hooks:
                        h.apply(O, step)
                t = clock()
                O.step()
                in_step[0] += clock() - t
                step = O.iter
                if "watch" in parts:
                    rec.watch(step, 50)
                if "record" in parts and step % 50 == 0:
                    rec.record(step)
                    check_guards(rec, info, guards, step)
        rec._is_real, rec._coh_broken = fast_getters
        if raw is not None and rec._raw is None:
            # bonds the API path dropped must leave the raw reader too: bind it afresh
            rec._bind_raw()

    def damping_api(steps):
        """The runner with its velocity dampings on the bulk-API path (the runner before
        the dampings scaled the bodies' memory)."""
        held = [(h, h.raw) for h in hooks if hasattr(h, "raw")]
        for h, _ in held:
            h.raw = None
        try:
            ours(steps)
        finally:
            for h, raw in held:
                h.raw = raw

    def legacy(steps, every):
        for _ in range(steps):
            step = O.iter
            for c in ctrls:
                c.apply(O, step)
            legacy_rd.apply(O, step)
            t = clock()
            O.step()
            in_step[0] += clock() - t
            step = O.iter
            if step % every == 0:
                legacy_scan(rec, step)
            if step % 50 == 0:
                rec.record(step)

    def bare(steps):
        for c in ctrls:  # the controllers' velocities/forces are constant within a round
            c.apply(O, O.iter)
        t = clock()
        O.run(steps)
        while O.running:
            time.sleep(0.001)
        in_step[0] += clock() - t

    def step_loop(steps):
        for c in ctrls:
            c.apply(O, O.iter)
        for _ in range(steps):
            t = clock()
            O.step()
            in_step[0] += clock() - t

    run = {"bare": bare, "runner": ours, "step_loop": step_loop,
           "runner_scan_every_step": lambda s: ours(s, True, api=True),
           "runner_events_every_50": lambda s: ours(s, triggers=False),
           "runner_api": lambda s: ours(s, api=True),
           "runner_before": lambda s: ours(s, before=True),
           "runner_damping_api": damping_api,
           # one part of the runner's work at a time on top of step_loop (attribution)
           **{f"only_{p}": (lambda s, p=p: ours(s, parts=(p,))) for p in ALL},
           "legacy": lambda s: legacy(s, 50),
           "legacy_events_every_step": lambda s: legacy(s, 1)}
    bare(a.warmup)
    rec.rebind(O)
    times, scans, tokens = {}, {}, {}
    print(f"[bench] bond reader: {rec.raw_reason}, model "
          f"{spec['material'].get('bond_model')}, ESyS check {rec.esys}", flush=True)
    fast = a.variants.split(",")
    slow = [v for v in a.slow_variants.split(",") if v]
    for r in range(a.rounds):
        # the scene stiffens as it is loaded (a step costs up to 1.5x more by the last round),
        # so the order of the variants turns by one each round: no variant always runs first
        k = r % len(fast)
        for variant in fast[k:] + fast[:k] + (slow if r == 0 else []):
            # the bond references and the shear-check budget carry over between rounds, as in
            # a run (a fresh budget per round made every round start with a burst of checks);
            # only the triggers' reference values are refreshed after the other variants' steps
            rec.rearm()
            # each API-path variant has its own shear-check budget: other variants that call
            # watch must not refill it between its rounds
            rec._tokens = tokens.get(variant, rec.SHEAR_BURST)
            s0, t0, h0 = rec.n_scans, rec.n_trig_tensile, rec.n_trig_shear
            in_step[0] = 0.0
            t, c = time.perf_counter(), time.process_time()
            run[variant](a.steps)
            tokens[variant] = rec._tokens
            times.setdefault(variant, []).append((time.perf_counter() - t, time.process_time() - c,
                                                  in_step[0]))
            scans.setdefault(variant, []).append(rec.n_scans - s0)
            print(f"[bench] round {r} {variant}: wall {times[variant][-1][0]:.3f} s, cpu "
                  f"{times[variant][-1][1]:.3f} s, scans {rec.n_scans - s0} (triggered: tensile "
                  f"{rec.n_trig_tensile - t0}, shear {rec.n_trig_shear - h0}), "
                  f"bonds broken so far {int((~rec.active).sum())}", flush=True)
    rec.close()
    rows = []
    # best (least disturbed) round of each variant; the share of our Python per round is
    # measured inside the same round (time outside O.step / time inside), robust to load drift
    med = {v: (min(x[0] for x in ts), min(x[1] for x in ts)) for v, ts in times.items()}
    for v, (wall, cpu) in med.items():
        ratio = [(x[0] - x[2]) / x[2] for x in times[v]]
        us, usc = wall / (a.steps * n) * 1e6, cpu / (a.steps * n) * 1e6
        rows.append({"variant": v, "particles": n, "bonds": nb, "threads": a.threads,
                     "steps": a.steps, "rounds": len(times[v]), "wall_s": round(wall, 3),
                     "cpu_s": round(cpu, 3), "us_per_particle_step": round(us, 4),
                     "us_per_particle_step_cpu": round(usc, 4),
                     "overhead_vs_bare": round(wall / med["bare"][0] - 1, 4),
                     "overhead_vs_bare_cpu": round(cpu / med["bare"][1] - 1, 4),
                     "python_over_step_min": round(min(ratio), 4),
                     "python_over_step_median": round(statistics.median(ratio), 4),
                     "full_scans": statistics.median(scans[v]),
                     "rot_damping_every": rd.every if v.startswith("runner") else
                     (10 if v.startswith("legacy") else ""),
                     "bond_model": spec["material"].get("bond_model", ""), "note": a.note})
        print(rows[-1], flush=True)
    assert all(math.isfinite(r["wall_s"]) for r in rows)
    new = not a.out.exists()
    a.out.parent.mkdir(parents=True, exist_ok=True)
    with open(a.out, "a", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0]))
        if new:
            w.writeheader()
        w.writerows(rows)
    return 0


if __name__ == "__main__":
    sys.exit(main())
