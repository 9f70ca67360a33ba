"""Benchmark: the cost of a chapter-7 ductile-matrix scene per particle and step, four ways
side by side (issue 15 item 4) -> ``results/benchmarks/matrix_speed.csv``.

    python -m benchmarks.dem.matrix_speed --sizes 20000,80000 --threads 1,2 --rounds 3 \
        --out results/benchmarks/matrix_speed.csv

The scene: the ``boudinage_pure_shear`` family (scenes/ch7.py) with ch7_structure's quick
material and loading (c = 0.1, f = 0.01, loading from step 0), on packings of ~N discs
(width / height 10 / 3, r 0.2..1.0), the layer 8 % of the height thick (~9 % of the discs).
Variants:

- ``yade_hook``: the runner's step loop (scenes/runner.py StepLoop: controllers, hooks,
  ``O.step()``, bond watch every step, time series every 100 steps) with every disc in YADE and
  the matrix forces by the YADE-side hook (today's ``matrix.stepper: yade_hook``);
- ``numba_matrix``: the same loop with ``matrix.stepper: numba`` (coupling/matrix_band.py);
- ``bare_yade``: YADE alone on the yade_hook scene, ``O.run`` with no Python between steps and
  no matrix forces (the hook's last permanent forces stay): what YADE costs for these discs;
- ``esys``: ESyS-Particle 2.3.5 (Debian) on the same packing and bonds, the thesis's ductile
  setup (benchmarks/esys/esys_ductile.py), ``threads`` workers.

Each measurement is its own process (YADE's thread count is fixed at import): build, bonding
step, ``--warmup`` steps, then ``steps`` timed steps (wall clock; the build is not timed).
Rounds: every variant once per round, the order turned by one each round (load from other
jobs on a shared machine hits all variants alike); per (variant, particles, threads) the CSV
keeps the best round (columns variant, particles, threads, us_per_particle_step, then
us_per_particle_step_cpu (process CPU time; YADE variants only), steps, rounds,
layer_fraction, load_avg (1-min load average at the start of the best round), note).
"""

from __future__ import annotations

import argparse
import csv
import json
import os
import subprocess
import sys
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT))

VARIANTS = ("yade_hook", "numba_matrix", "bare_yade", "esys")
ESYS = "/usr/bin/esysparticle"
DENSITY = 0.91  # discs per unit area of our r 0.2..1.0 packings (quick: 1752 on 80 x 24)
LAYER = 0.08  # layer thickness / model height


def box_for(n: int) -> tuple[float, float]:
    """Width, height (10 : 3) of a packing of ~n discs."""
    area = n / DENSITY
    w = float(np.sqrt(area / 0.3))
    return round(w, 1), round(0.3 * w, 1)


def scene_spec(n: int, stepper: str) -> dict:
    from workflow import specs

    sp = specs.resolve(specs.load_config(), "ch7_structure", "c0.1_f0.01", "quick")
    w, h = box_for(n)
    sp["packing"].update({"width": w, "height": h})
    sp["geometry"]["thickness"] = round(LAYER * h, 2)
    sp["loading"].update({"t0": 0, "t1": 1})  # walls moving from the start: a loaded scene
    sp["matrix"] = {"stepper": stepper}
    return sp


def packing(n: int, work: Path) -> Path:
    from packing.generate import generate

    w, h = box_for(n)
    path = work / "packings" / f"w{w:g}_h{h:g}_s1.npz"
    if not path.exists():
        path.parent.mkdir(parents=True, exist_ok=True)
        pk = generate(w, h, 0.2, 1.0, 1)
        np.savez(path, pos=pk["pos"], radius=pk["radius"])
    return path


# ---------------------------------------------------------------------- worker (one process)
def worker(variant: str, n: int, threads: int, steps: int, warmup: int, pk_path: Path) -> dict:
    from yade_scripts.yade_env import import_yade

    import_yade(threads=threads, pypi_vtk=False)
    import tempfile

    from yade import O

    from scenes.runner import start_in_memory

    spec = scene_spec(n, "numba" if variant == "numba_matrix" else "yade_hook")
    pk = dict(np.load(pk_path))
    tmp = tempfile.TemporaryDirectory()
    loop = start_in_memory(spec, O, pk, tmp.name, target=10**9)
    loop.step()  # bonding step: bonds, their constants, the time-step check
    for _ in range(warmup):
        loop.step()
    n_disc = len(loop.info["particle_ids"])
    tags = np.asarray(loop.info["tags"])
    t, c = time.perf_counter(), time.process_time()
    if variant == "bare_yade":
        for ctl in loop.ctrls:  # velocities / forces constant within the timed steps
            ctl.apply(O, O.iter)
        O.run(steps)
        while O.running:
            time.sleep(0.001)
    else:
        for _ in range(steps):
            loop.step()
    wall, cpu = time.perf_counter() - t, time.process_time() - c
    res = {"wall_s": wall, "cpu_s": cpu, "particles": n_disc, "steps": steps,
           "layer_fraction": float((tags != 0).mean())}
    if loop.stepper is not None:
        res["stepper"] = loop.stepper.meta()["matrix_stepper"]
    loop.rec.close()
    return res


def esys_run(n: int, threads: int, steps: int, warmup: int, pk_path: Path, work: Path) -> dict:
    from benchmarks.esys import geo
    from scenes import ch7
    from yade_scripts.bonds import bond_pairs
    from yade_scripts.timestep import scene_dt

    spec = scene_spec(n, "yade_hook")
    pk = dict(np.load(pk_path))
    pos, rad = np.asarray(pk["pos"])[:, :2], np.asarray(pk["radius"])
    layer = ch7.layer_mask(spec, pos)
    gpath = work / "esys" / f"{pk_path.stem}.geo"
    if not gpath.exists():
        gpath.parent.mkdir(parents=True, exist_ok=True)
        pairs = bond_pairs(pos, rad, spec["material"]["bond_detection_factor"])
        pairs = pairs[layer[pairs[:, 0]] & layer[pairs[:, 1]]]
        geo.write_geo(gpath, pos, rad, np.sort(pairs, axis=1), tags=layer.astype(int),
                      box=(0.0, 0.0, spec["packing"]["width"], spec["packing"]["height"]))
    ld = spec["loading"]
    args = {"geo": str(gpath), "workers": threads, "width": spec["packing"]["width"],
            "height": spec["packing"]["height"], "dt": scene_dt(spec), "warmup": warmup,
            "steps": steps, "strain_rate": ld["strain_rate"],
            "confining_stress": ld["confining_stress"], "cohesion": spec["material"]["cohesion"],
            "rmax": float(rad.max())}
    apath = work / "esys" / f"args_{n}_{threads}.json"
    apath.write_text(json.dumps(args))
    cmd = ["mpirun", "--allow-run-as-root", "--oversubscribe", "--mca", "mpi_yield_when_idle",
           "1", "-np", str(threads + 1), ESYS, str(ROOT / "benchmarks/esys/esys_ductile.py"),
           "--args", str(apath)]
    p = subprocess.run(cmd, cwd=apath.parent, capture_output=True, text=True)
    res = [ln for ln in p.stdout.splitlines() if ln.startswith("RESULT ")]
    if p.returncode or not res:
        raise RuntimeError(f"ESyS failed (rc {p.returncode}): {p.stdout[-1500:]}"
                           f"{p.stderr[-1500:]}")
    r = json.loads(res[-1][7:])
    return {"wall_s": r["loop_s"], "cpu_s": float("nan"), "particles": r["particles"],
            "steps": r["steps"], "layer_fraction": float(layer.mean())}


def measure(variant, n, threads, steps, warmup, pk_path, work) -> dict:
    if variant == "esys":
        return esys_run(n, threads, steps, warmup, pk_path, work)
    env = {**os.environ, "OMP_NUM_THREADS": str(threads), "OMP_WAIT_POLICY": "PASSIVE"}
    cmd = [sys.executable, "-m", "benchmarks.dem.matrix_speed", "--worker", variant,
           "--sizes", str(n), "--threads", str(threads), "--steps", str(steps), "--warmup",
           str(warmup), "--packing", str(pk_path), "--out", "-"]
    p = subprocess.run(cmd, cwd=ROOT, env=env, capture_output=True, text=True)
    res = [ln for ln in p.stdout.splitlines() if ln.startswith("RESULT ")]
    if p.returncode or not res:
        raise RuntimeError(f"{variant} failed (rc {p.returncode}): {p.stdout[-1500:]}"
                           f"{p.stderr[-1500:]}")
    return json.loads(res[-1][7:])


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--sizes", default="20000,80000")
    ap.add_argument("--threads", default="1,2")
    ap.add_argument("--variants", default=",".join(VARIANTS))
    ap.add_argument("--rounds", type=int, default=3)
    ap.add_argument("--steps", type=int, default=0,
                    help="timed steps per run (default: 4e6 / particles, at least 40)")
    ap.add_argument("--warmup", type=int, default=20)
    ap.add_argument("--work", type=Path, default=ROOT / "results/benchmarks/matrix_speed")
    ap.add_argument("--out", required=True)
    ap.add_argument("--note", default="")
    ap.add_argument("--worker", default="")
    ap.add_argument("--packing", type=Path, default=None)
    a = ap.parse_args(argv)
    sizes = [int(s) for s in a.sizes.split(",")]
    threads = [int(t) for t in a.threads.split(",")]
    if a.worker:
        res = worker(a.worker, sizes[0], threads[0], a.steps, a.warmup, a.packing)
        print("RESULT " + json.dumps(res), flush=True)
        return 0
    variants = a.variants.split(",")
    best = {}
    for n in sizes:
        pk_path = packing(n, a.work)
        steps = a.steps or max(40, int(4e6 / n))
        for t in threads:
            for r in range(a.rounds):
                k = r % len(variants)
                for v in variants[k:] + variants[:k]:
                    load = os.getloadavg()[0]
                    res = measure(v, n, t, steps, a.warmup, pk_path, a.work)
                    us = res["wall_s"] / (res["steps"] * res["particles"]) * 1e6
                    usc = res["cpu_s"] / (res["steps"] * res["particles"]) * 1e6
                    print(f"[bench] n {res['particles']} threads {t} round {r} {v}: "
                          f"{us:.3f} us/particle-step (cpu {usc:.3f}), load {load:.1f}"
                          + (f", stepper {res['stepper']}" if "stepper" in res else ""),
                          flush=True)
                    key = (v, n, t)
                    row = {"variant": v, "particles": res["particles"], "threads": t,
                           "us_per_particle_step": round(us, 4),
                           "us_per_particle_step_cpu": round(usc, 4) if usc == usc else "",
                           "steps": res["steps"], "rounds": a.rounds,
                           "layer_fraction": round(res["layer_fraction"], 4),
                           "load_avg": round(load, 2), "note": a.note}
                    if key not in best or us < best[key]["us_per_particle_step"]:
                        best[key] = row
    rows = [best[(v, n, t)] for n in sizes for t in threads for v in variants
            if (v, n, t) in best]
    out = Path(a.out)
    out.parent.mkdir(parents=True, exist_ok=True)
    with open(out, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0]))
        w.writeheader()
        w.writerows(rows)
    for r in rows:
        print(r, flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
