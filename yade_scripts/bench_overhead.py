"""Benchmark: our runner's per-step Python (controllers, hooks, recorder, bond-event scans)
against bare YADE on the same 20k-particle bonded scene (issue 4, item 6).

Usage: python yade_scripts/bench_overhead.py --threads N --steps S --out CSV [--width W]
Appends one row per variant to CSV: variant, particles, bonds, threads, steps, wall_s,
us_per_particle_step, overhead_vs_bare. Variants (same scene, rebuilt for each):
- ``bare``: ``O.run(S, True)``, no Python between steps;
- ``runner``: the runner's loop (O.step() per step; controllers + rotational damping hook each
  step; time series every 50 steps; bond-event scan every 50 steps);
- ``runner_no_rotdamp``: as runner without the rotational-damping hook;
- ``runner_events_every_step``: as runner with the bond-event scan every step.
Numbers from a shared 2-core machine are indicative; run it on an idle one for a clean figure.
"""

from __future__ import annotations

import argparse
import csv
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))


def main(argv=None) -> int:
    ap = argparse.ArgumentParser()
    ap.add_argument("--threads", type=int, default=1)
    ap.add_argument("--steps", type=int, default=300)
    ap.add_argument("--width", type=float, default=190.0)
    ap.add_argument("--height", type=float, default=120.0)
    ap.add_argument("--out", type=Path, required=True)
    ap.add_argument("--variants", default="bare,runner,runner_no_rotdamp,runner_events_every_step")
    a = ap.parse_args(argv)

    from yade_scripts.yade_env import import_yade

    import_yade(threads=a.threads, pypi_vtk=False)
    import yaml
    from yade import O

    from workflow import specs
    from yade_scripts import materials
    from yade_scripts.packing import generate
    from yade_scripts.recorder import Recorder
    from yade_scripts.scenes import FAMILIES

    cfg = yaml.safe_load((ROOT / "config.yaml").read_text())
    spec = specs.resolve(cfg, "bonded_calibration_biaxial", "s0.01", "quick")
    spec["packing"].update({"width": a.width, "height": a.height})
    pk = generate(a.width, a.height, spec["packing"]["r_min"], spec["packing"]["r_max"], 1)
    build, attach, hooks_of = FAMILIES["bonded_biaxial"]
    rows = []
    bare_us = None
    for variant in a.variants.split(","):
        O.reset()
        info = build(spec, O, pk)
        O.step()  # bonding step (not timed)
        materials.finish_bonding(O, info.get("bond_constants"))
        ctrls = attach(spec, info)
        hooks = [] if variant in ("bare", "runner_no_rotdamp") else hooks_of(spec, info, O)
        n = len(info["particle_ids"])
        with tempfile.TemporaryDirectory() as tmp:
            rec = Recorder(O, Path(tmp), {k: tuple(v) for k, v in info["walls"].items()},
                           info["particle_ids"], np.array(info["tags"]))
            rec.open(None)
            rec.init_bonds()
            nb = len(rec.bonds)
            ev_every = 1 if variant == "runner_events_every_step" else 50
            t = time.perf_counter()
            if variant == "bare":
                O.run(a.steps, True)
            else:
                for _ in range(a.steps):
                    step = O.iter
                    for c in ctrls:
                        c.apply(O, step)
                    for h in hooks:
                        h.apply(O, step)
                    O.step()
                    step = O.iter
                    if step % ev_every == 0:
                        rec.scan_bonds(step)
                    if step % 50 == 0:
                        rec.record(step)
            wall = time.perf_counter() - t
            rec.close()
        us = wall / (a.steps * n) * 1e6
        if variant == "bare":
            bare_us = us
        rows.append({"variant": variant, "particles": n, "bonds": nb, "threads": a.threads,
                     "steps": a.steps, "wall_s": round(wall, 3),
                     "us_per_particle_step": round(us, 4),
                     "overhead_vs_bare": round(us / bare_us - 1, 4) if bare_us else ""})
        print(rows[-1], flush=True)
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
