"""Equivalence of the two matrix steppers on chapter-7 scenes (issue 15 item 3): every run of
the list made with ``matrix.stepper: yade_hook`` (every disc in YADE) and ``numba`` (the matrix
discs outside YADE, coupling/matrix_band.py), same spec, packing and thread count otherwise,
through the one runner; their time series compared.

    python -m benchmarks.dem.matrix_equivalence --preset smoke \
        --out docs/results/ch7/matrix_equivalence_smoke.csv
    python -m benchmarks.dem.matrix_equivalence --preset quick \
        --runs ch7_rotation/c0.01_d10.s1,... --out docs/results/ch7/matrix_equivalence_quick.csv

Per run (one row): particles, matrix discs outside YADE and the band (YADE discs the matrix law
acts on); per wall force and for the kinetic energy the largest difference over the run
relative to the hook run's largest value (``*_max_rel``), and the mean absolute difference over
the mean absolute value (``*_mean_rel``); the first recorded step where a wall force or the
kinetic energy differs by more than 1e-6 of its scale (bond breaks and contact changes then
make the two runs' round-off grow, as between two thread counts); bonds broken by each (``_a``,
``_b``: the pair's first and second configuration); wall time of each (a loaded machine's:
indicative only). ``within_1pct``: every wall force and the kinetic energy within 1 % of its scale
at every record. Runs are kept under ``--work`` and not redone when complete (same spec).
Jobs: at most ``--jobs`` runs at a time (one thread each).

``--pair A,B`` (default ``yade_hook,numba``): the two configurations compared, each
``stepper[:api][@threads]`` (``numba:api``: the band through YADE's API, not memory;
``@2``: two threads): a pair that differs only in round-off (``yade_hook,yade_hook@2``,
``numba,numba:api``) is the control that shows how far round-off alone carries two runs apart.
``*_smooth_max_rel``: as ``*_max_rel`` after a running mean over ``--smooth`` records (the
wall forces of the side walls are contact noise). ``<quantity>_a``, ``_b``: the per-run
quantities of the chapter-7 claims (:data:`SUMMARY`, ``analysis.boudinage.run_summary``).

``--reference DIR``: take the yade_hook runs from ``DIR/<scene>/<variant>`` (a workflow's
``results/runs/<preset>``) instead of running them, where their meta.json is complete and its
``spec_hash`` is the hash of the spec this script would run (same spec, same packing seed);
the hook runs' commit is then theirs (``hook_commit`` column).
"""

from __future__ import annotations

import argparse
import copy
import json
import os
import subprocess
import sys
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

import numpy as np
import pandas as pd

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT))

STEPPERS = ("yade_hook", "numba")


def parse_config(label: str) -> tuple[str, bool, int]:
    """``stepper[:api][@threads]`` -> (stepper, memory exchange, threads)."""
    name, _, th = label.partition("@")
    stepper, _, api = name.partition(":")
    if stepper not in STEPPERS or api not in ("", "api"):
        raise ValueError(f"--pair: {label!r} is not stepper[:api][@threads]")
    return stepper, api != "api", int(th or 1)


def spec_for(scene: str, variant: str, preset: str, config: str) -> dict:
    from workflow import specs

    stepper, raw, _ = parse_config(config)
    sp = copy.deepcopy(specs.resolve(specs.load_config(), scene, variant, preset))
    if stepper == "yade_hook":  # the spec as it was before the key existed (its default)
        sp.pop("matrix", None)
    else:
        sp["matrix"] = {**sp.get("matrix", {}), "stepper": stepper}
        if not raw:
            sp["matrix"]["raw_exchange"] = False
    return sp


def packing_for(spec: dict, work: Path) -> Path:
    p = spec["packing"]
    out = work / "packings" / f"{spec['packing_id']}.npz"
    if not out.exists():
        subprocess.run([sys.executable, str(ROOT / "packing/make_packing.py"), "--width",
                        str(p["width"]), "--height", str(p["height"]), "--r-min", str(p["r_min"]),
                        "--r-max", str(p["r_max"]), "--seed", str(spec["seed"]), "--out",
                        str(out)], check=True, capture_output=True, env=dict(os.environ))
    return out


def run_one(spec: dict, packing: Path, out: Path, threads: int = 1) -> dict:
    out.mkdir(parents=True, exist_ok=True)
    (out / "spec.json").write_text(json.dumps(spec))
    env = {**os.environ, "OMP_NUM_THREADS": str(threads), "OMP_WAIT_POLICY": "PASSIVE"}
    r = subprocess.run(["nice", "-n", "10", sys.executable, str(ROOT / "scenes/run_scene.py"),
                        "--spec", str(out / "spec.json"), "--packing", str(packing), "--out",
                        str(out), "--threads", str(threads)], env=env, capture_output=True,
                       text=True)
    (out / "run.log").write_text(r.stdout + r.stderr)
    if r.returncode != 0:
        raise RuntimeError(f"{out}: exit {r.returncode}\n{r.stdout[-2000:]}{r.stderr[-2000:]}")
    return json.loads((out / "meta.json").read_text())


# the chapter-7 run summary's quantities the claims use (analysis/boudinage.py run_summary)
SUMMARY = ("structure", "n_blocks", "block_length_mean", "first_fracture_strain",
           "mean_angle_to_layer_normals", "frac_tensile", "rotation_mean_sign", "s1_tail")


def summary(run: Path) -> dict:
    """The claims' per-run quantities of a finished ch. 7 run."""
    from analysis.boudinage import run_summary
    from analysis.run_io import load_events, load_snapshots, load_timeseries

    spec = json.loads((run / "meta.json").read_text())["spec"]
    s = run_summary(spec, load_timeseries(run), load_events(run), load_snapshots(run))[0]
    return {k: s.get(k) for k in SUMMARY}


def compare(hook: Path, numba: Path, smooth: int = 10) -> dict:
    """The row of one run pair (see the module doc): ``hook`` the reference (A), ``numba`` the
    other (B)."""
    a, b = pd.read_csv(hook / "timeseries.csv"), pd.read_csv(numba / "timeseries.csv")
    if list(a["step"]) != list(b["step"]):
        raise ValueError(f"{hook} and {numba} recorded different steps")
    ma, mb = (json.loads((p / "meta.json").read_text()) for p in (hook, numba))
    cols = [c for c in a.columns if c.endswith("_force")] + ["kinetic_energy"]
    row = {"steps": int(a["step"].iloc[-1]), "particles": ma["n_particles"]}
    st = mb.get("matrix_stepper") or {}
    row["matrix_discs"] = st.get("matrix_discs", 0)
    row["band_discs"] = st.get("band_discs", 0)
    first = None
    ok = True
    for c in cols:
        x, y = a[c].to_numpy(), b[c].to_numpy()
        scale = float(np.abs(x).max())
        d = np.abs(x - y)
        rel = d / scale if scale > 0 else d
        key = "ke" if c == "kinetic_energy" else c.removesuffix("_force")
        row[f"{key}_max_rel"] = float(rel.max())
        row[f"{key}_mean_rel"] = float(d.mean() / max(np.abs(x).mean(), 1e-300))
        xs = pd.Series(x).rolling(smooth, min_periods=1).mean().to_numpy()
        ys = pd.Series(y).rolling(smooth, min_periods=1).mean().to_numpy()
        row[f"{key}_smooth_max_rel"] = float(np.abs(xs - ys).max() / scale) if scale > 0 \
            else 0.0
        ok &= bool(rel.max() <= 0.01)
        above = np.flatnonzero(rel > 1e-6)
        if len(above):
            s = int(a["step"].iloc[above[0]])
            first = s if first is None else min(first, s)
    row["first_step_diff_1e-6"] = first if first is not None else ""
    row["within_1pct"] = ok
    for tag, ts in (("a", a), ("b", b)):
        row[f"n_broken_{tag}"] = int(ts["n_broken"].iloc[-1])
        broke = ts.loc[ts["n_broken"] > 0, "step"]
        row[f"first_break_step_{tag}"] = int(broke.iloc[0]) if len(broke) else ""
    if ma["spec"].get("family") == "boudinage_pure_shear":
        sa, sb = summary(hook), summary(numba)
        for k in SUMMARY:
            row[f"{k}_a"], row[f"{k}_b"] = sa[k], sb[k]
    row["wall_s_a"] = round(ma["wall_s"], 1)
    row["wall_s_b"] = round(mb["wall_s"], 1)
    return row


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--preset", default="smoke")
    ap.add_argument("--runs", default="", help="scene/variant,... (default: every ch7 scene's "
                    "first variant at the preset)")
    ap.add_argument("--work", type=Path, default=ROOT / "results/benchmarks/matrix_equivalence")
    ap.add_argument("--out", type=Path, required=True)
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--reference", type=Path, default=None,
                    help="existing yade_hook runs: DIR/<scene>/<variant> (same spec hash)")
    ap.add_argument("--pair", default="yade_hook,numba",
                    help="the two configurations, stepper[:api][@threads] each")
    ap.add_argument("--smooth", type=int, default=10, help="records of the running mean")
    a = ap.parse_args(argv)
    from scenes.run_scene import spec_hash
    from workflow import specs

    cfg = specs.load_config()
    if a.runs:
        runs = [tuple(r.split("/", 1)) for r in a.runs.split(",")]
    else:
        runs = [(s, specs.preset_variants(cfg, s, a.preset)[0]) for s in cfg["scenes"]
                if s.startswith("ch7_") and s != "ch7_fidelity"]
    work = a.work / a.preset
    pair = a.pair.split(",")
    if len(pair) != 2:
        raise SystemExit("--pair: two configurations")
    jobs, hook_dir = [], {}
    for scene, variant in runs:
        for conf in pair:
            sp = spec_for(scene, variant, a.preset, conf)
            ref = a.reference / scene / variant if a.reference else None
            if conf == "yade_hook" and ref is not None and (ref / "meta.json").exists():
                m = json.loads((ref / "meta.json").read_text())
                if m.get("status") == "completed" and m.get("spec_hash") == spec_hash(sp):
                    hook_dir[(scene, variant)] = ref
                    continue
            jobs.append((scene, variant, conf, sp, packing_for(sp, work)))
    with ThreadPoolExecutor(max_workers=max(1, a.jobs)) as pool:
        list(pool.map(lambda j: run_one(j[3], j[4], work / j[0] / j[1] / j[2],
                                        parse_config(j[2])[2]), jobs))
    rows = []
    for scene, variant in runs:
        base = work / scene / variant
        first = hook_dir.get((scene, variant), base / pair[0])
        commit = json.loads((first / "meta.json").read_text()).get("git_commit", "")
        rows.append({"scene": scene, "variant": variant, "preset": a.preset, "a": pair[0],
                     "b": pair[1], **compare(first, base / pair[1], a.smooth),
                     "hook_run": str(first), "hook_commit": commit[:8]})
        print(rows[-1], flush=True)
    a.out.parent.mkdir(parents=True, exist_ok=True)
    pd.DataFrame(rows).to_csv(a.out, index=False)
    return 0


if __name__ == "__main__":
    sys.exit(main())
