"""ESyS-Particle 2.3.5 and our YADE runner side by side on the SAME packings and bond pairs
(issue 12 item 3(a)): uniaxial tension and biaxial compression of the bonded material with
``material.bond_model: esys_thesis`` and ``material.rolling_resistance: bonds_only`` (set here as
overrides of the resolved ``bonded_calibration_tension`` / ``bonded_calibration_biaxial`` specs;
config/calibration.yaml is not changed), 3 seeds x (tension + 3 confinements).

    python -m benchmarks.esys.vs_ours                       # everything -> results/benchmarks/
    python -m benchmarks.esys.vs_ours --seeds 1 --table-only  # re-read finished runs

Per seed: our packing (packing.make_packing, the spec's size and seed) -> our bond pairs
(``yade_scripts.bonds.bond_pairs``: d < 1.05 (r1 + r2)) -> an LSMGeometry file with them as the
connection list (benchmarks/esys/geo.py), so ESyS bonds exactly our pairs. Our side:
``python -m scenes.run_scene``; ESyS's: benchmarks/esys/esys_bonded.py under ``esysparticle``
with our run's dt (dt_factor x esys_thesis_critical_dt of the packing, checked against our
run's meta.json), the same wall speeds, ramps, confining forces, wall mass, damping (Cundall
0.2 + viscous spin 0.01), density 1, E 1, nu 0.3, C 0.01, tan phi 0.6, RotFriction mu 0.6.
Both runs' time series go through the same reduction (analysis.bonded.run_row: peak stress,
Young's modulus; analysis.mohr.mohr_coulomb_fit per seed: friction angle, cohesion).

Writes ``results/benchmarks/esys_vs_ours.csv`` (test, quantity, unit, ours, esys, thesis, target,
pass, plus ours_std, esys_std, n_ours, n_esys; ``--extra-tables``: the rows of items 3(b), (c),
benchmarks/esys/ductile_vs_ours.py, appended) and ``esys_vs_ours_runs.csv`` (one row per run).
Runs are kept under ``results/benchmarks/esys_vs_ours/`` and not redone when finished.
Jobs: at most ``--slots`` (2) busy processes; an ESyS job (master + 1 worker) takes both.
"""

from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
import threading
import time
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

import numpy as np
import pandas as pd

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT))

from analysis.bonded import (  # noqa: E402
    THESIS_COHESION_RATIO,
    THESIS_PHI_DEG,
    mohr_coulomb_fit,
    run_row,
)
from benchmarks.esys import geo  # noqa: E402

HERE = Path(__file__).resolve().parent
ESYS = "/usr/bin/esysparticle"
OVERRIDES = {"material": {"bond_model": "esys_thesis", "rolling_resistance": "bonds_only"}}
CONFINEMENTS = (0.0, 0.0025, 0.005)


def deep_set(d: dict, dotted: str, v) -> None:
    *head, last = dotted.split(".")
    for k in head:
        d = d.setdefault(k, {})
    d[last] = v


def specs_for(seed: int, confinements, steps_t: int, steps_b: int, preset: str = "quick",
              extra: dict | None = None) -> dict:
    """name -> (kind, resolved spec with our overrides)."""
    from workflow import specs

    cfg = specs.load_config()
    base_t = specs.resolve(cfg, "bonded_calibration_tension", "c0.01", preset)
    base_b = specs.resolve(cfg, "bonded_calibration_biaxial",
                           specs.preset_variants(cfg, "bonded_calibration_biaxial", preset)[0],
                           preset)
    out = {}
    todo = [("tension", base_t, None, steps_t)] + [("biaxial", base_b, s, steps_b)
                                                   for s in confinements]
    for kind, base, s3, steps in todo:
        sp = specs.deep_merge(json.loads(json.dumps(base)), OVERRIDES)
        sp["seed"] = seed
        sp["run"]["steps"] = int(steps)
        sp["run"]["record_every"] = sp["run"]["events_every"] = 25
        name = "tension" if kind == "tension" else f"biaxial_s{s3:g}"
        if s3 is not None:
            sp["loading"]["confining_stress"] = float(s3)
        for k, v in (extra or {}).items():
            deep_set(sp, k, v)
        sp["variant"] = f"esys_vs_ours_{name}_seed{seed}"
        out[name] = (kind, sp)
    return out


def make_packing(spec: dict, path: Path) -> dict:
    if not path.exists():
        p = spec["packing"]
        subprocess.run([sys.executable, "-m", "packing.make_packing", "--width", str(p["width"]),
                        "--height", str(p["height"]), "--r-min", str(p["r_min"]),
                        "--r-max", str(p["r_max"]), "--seed", str(spec["seed"]),
                        "--out", str(path)], check=True, cwd=ROOT)
    return dict(np.load(path))


def packing_path(a, seed: int) -> Path:
    if a.geo_packings:
        return a.work / "packings" / f"{a.tag or 'geo'}_{seed}.npz"
    return a.work / "packings" / f"seed{seed}.npz"


def packing_from_geo(geo_path: Path, path: Path) -> dict:
    """A packing npz (pos, radius; index = rank of the file's particle id: gengeo's ids have
    gaps) from an LSMGeometry file; the file's own bonds (in those indices) beside it."""
    g = geo.read_geo(geo_path)
    order = np.argsort(g["id"])
    pk = {"pos": g["pos"][order], "radius": g["radius"][order]}
    if not path.exists():
        np.savez(path, **pk)
        if "bonds" in g:  # the file's own bond list, for comparison with ours
            rank = {int(i): k for k, i in enumerate(g["id"][order])}
            b = np.array([[rank[int(x)], rank[int(y)]] for x, y in g["bonds"]], int)
            np.save(path.with_suffix(".bonds.npy"), np.sort(b.reshape(-1, 2), axis=1))
    return pk


def scene_dt(spec: dict, pk: dict) -> float:
    """Our scenes' dt for esys_thesis / brittle_beam (scenes/calibration.py _bonded_setup)."""
    from yade_scripts.timestep import brittle_beam_critical_dt, esys_thesis_critical_dt

    m = spec["material"]
    crit = (brittle_beam_critical_dt if m["bond_model"] == "brittle_beam"
            else esys_thesis_critical_dt)
    return spec["run"]["dt_factor"] * crit(
        pk["pos"], pk["radius"], m["density"], m["young"], m["poisson"],
        m["bond_detection_factor"])


class Slots:
    """At most ``n`` busy processes: a job takes ``k`` of them."""

    def __init__(self, n: int):
        self.n, self.free, self.cv = n, n, threading.Condition()

    def __call__(self, k: int):
        slots = self

        class _Ctx:
            def __enter__(self):
                with slots.cv:
                    slots.cv.wait_for(lambda: slots.free >= min(k, slots.n))
                    slots.free -= min(k, slots.n)

            def __exit__(self, *exc):
                with slots.cv:
                    slots.free += min(k, slots.n)
                    slots.cv.notify_all()

        return _Ctx()


def run_ours(spec: dict, packing: Path, out: Path, slots) -> None:
    if (out / "meta.json").exists():
        return
    out.mkdir(parents=True, exist_ok=True)
    (out / "spec.json").write_text(json.dumps(spec, indent=1))
    env = dict(os.environ, OMP_WAIT_POLICY="PASSIVE", OMP_NUM_THREADS="1",
               NUMBA_CACHE_DIR=str(ROOT / ".numba_cache"))
    with slots(1), open(out / "run.log", "w") as log:
        subprocess.run(["nice", "-n", "10", sys.executable, "-m", "scenes.run_scene", "--spec",
                        str(out / "spec.json"), "--packing", str(packing), "--out", str(out)],
                       check=True, cwd=ROOT, env=env, stdout=log, stderr=subprocess.STDOUT)


def check_pairs(spec: dict, packing: Path, out: Path, pairs: np.ndarray, slots) -> dict:
    """Run our scene for 1 step (the bonding step) with a snapshot and compare the bonds YADE
    made (intact after the step + the ones broken in it, events.csv) with ``pairs``."""
    sp = json.loads(json.dumps(spec))
    sp["run"].update({"steps": 1, "snapshot_every": 1, "record_every": 1, "events_every": 1})
    run_ours(sp, packing, out, slots)
    z = np.load(out / "snapshots" / "snap_000000001.npz")
    ev = pd.read_csv(out / "events.csv")
    made = {tuple(sorted(map(int, b))) for b in z["bonds"].reshape(-1, 2).tolist()}
    made |= {tuple(sorted((int(a), int(b)))) for a, b in zip(ev["id1"], ev["id2"], strict=True)}
    ids = z["ids"].astype(int)
    if not (ids == np.arange(len(ids))).all():
        raise ValueError("particle body ids are not 0..n-1: pair ids need mapping")
    want = {tuple(map(int, q)) for q in pairs.tolist()}
    return {"ours_bonds_made": len(made), "pairs_listed": len(want),
            "pairs_only_ours": len(made - want), "pairs_only_list": len(want - made),
            "broken_in_bonding_step": int((ev["step"] == 1).sum())}


def esys_args(kind: str, spec: dict, pk: dict, dt: float, geo_path: Path, out: Path,
              wall_k: float | None, row_k: float, order: str) -> dict:
    m, ld, r = spec["material"], spec["loading"], spec["run"]
    return {
        "geo": str(geo_path), "out": str(out / "timeseries.csv"), "kind": kind,
        "width": spec["packing"]["width"], "height": spec["packing"]["height"], "dt": dt,
        "steps": int(r["steps"]), "strain_rate": ld["strain_rate"], "t0": ld["t0"],
        "t1": ld["t1"], "confining_stress": ld.get("confining_stress", 0.0),
        "young": m["young"], "poisson": m["poisson"], "cohesion": m["cohesion"],
        "tan_phi": m["tan_phi"], "newton_damping": r["newton_damping"],
        "rot_damping": m.get("rot_damping", 0.0),
        # ours: YADE Box walls, kn = E r per disc (measured); ESyS's wall spring is one k
        "wall_k": float(wall_k if wall_k is not None else m["young"] * np.mean(pk["radius"])),
        "row_k": row_k, "wall_mass": ld.get("wall_mass", 10.0),
        "record_every": int(r["record_every"]), "order": order,
        "friction_k": 1.0, "friction_mu": m["tan_phi"], "check_geo": True,
    }


def esys_process(script: str, args: dict, out: Path, slots) -> dict | None:
    """Run ``benchmarks/esys/<script>`` under ESyS (``mpirun``, nice 10, 1 master +
    ``args["workers"]`` (1) workers, both slots) with ``out/args.json``; its ``RESULT`` json
    plus wall_s_total and the load average at the start and end. None when ``out/meta.json``
    exists (finished before); RuntimeError when the run fails."""
    if (out / "meta.json").exists():
        return None
    out.mkdir(parents=True, exist_ok=True)
    (out / "args.json").write_text(json.dumps(args, indent=1))
    cmd = ["nice", "-n", "10", "mpirun", "--allow-run-as-root", "--oversubscribe", "--mca",
           "mpi_yield_when_idle", "1", "-np", str(int(args.get("workers", 1)) + 1), ESYS,
           str(HERE / script), "--args", str(out / "args.json")]
    with slots(2), open(out / "run.log", "w") as log:
        load0 = os.getloadavg()[0]
        t0 = time.time()
        p = subprocess.run(cmd, cwd=out, stdout=subprocess.PIPE, stderr=log, text=True)
        wall = time.time() - t0
    (out / "run.stdout").write_text(p.stdout)
    res = [ln for ln in p.stdout.splitlines() if ln.startswith("RESULT ")]
    if p.returncode or not res:
        raise RuntimeError(f"ESyS run {out} failed (rc {p.returncode}); see {out}/run.log")
    return {**json.loads(res[-1][7:]), "wall_s_total": wall, "load_start": load0,
            "load_end": os.getloadavg()[0]}


def run_esys(args: dict, out: Path, slots) -> None:
    meta = esys_process("esys_bonded.py", args, out, slots)
    if meta is not None:
        meta["n_particles"] = None
        (out / "meta.json").write_text(json.dumps(meta, indent=1))


def ours_series(out: Path) -> pd.DataFrame:
    for p in (out / "timeseries.csv", out / "work" / "timeseries.csv"):
        if p.exists():
            return pd.read_csv(p)
    raise FileNotFoundError(out / "timeseries.csv")


def esys_checks(out: Path, ts: pd.DataFrame, pk: dict):
    """ESyS's bond count per record (its field saver: intact bonds of the group) -> n_broken,
    the bonds ESyS made (== our pair count?) and the geometry ESyS read back (ids, positions,
    radii, disc masses pi r^2 against our packing)."""
    chk = {}
    cnt_path = out / "timeseries.csv.bonds"
    args = json.loads((out / "args.json").read_text())
    if cnt_path.exists():
        cnt = np.loadtxt(cnt_path, ndmin=1)
        every = int(args["record_every"])
        by_step = {k * every: c for k, c in enumerate(cnt)}
        ts = ts.copy()
        ts["n_broken"] = [int(cnt[0] - by_step.get(int(s), np.nan)) if int(s) in by_step
                          else -1 for s in ts["step"]]
        chk["esys_bonds_initial"] = int(cnt[0])
    else:
        ts = ts.copy()
        ts["n_broken"] = -1
    pj = out / "timeseries.csv.particles.json"
    if pj.exists():
        c = np.array(json.loads(pj.read_text()))
        c = c[np.argsort(c[:, 0])]
        chk["esys_particles"] = len(c)
        if len(c) == len(pk["radius"]):
            chk["esys_pos_err"] = float(np.abs(c[:, 1:3] - pk["pos"]).max())
            chk["esys_rad_err"] = float(np.abs(c[:, 4] - pk["radius"]).max())
            chk["esys_mass_err"] = float(np.abs(c[:, 6] / (np.pi * pk["radius"] ** 2) - 1).max())
    return ts, chk


CURVES: dict = {}


def per_run(kind, spec, meta, ts, code, n, name) -> dict:
    row, curve = run_row(spec, {**meta, "n_particles": n}, ts, kind)
    CURVES[(code, name, int(spec["seed"]))] = curve
    steps = int(meta.get("steps") or spec["run"]["steps"])
    wall = meta["wall_s"]
    row.update({"code": code, "test": name, "us_per_particle_step": 1e6 * wall / (n * steps),
                "dt": meta.get("dt")})
    return row


def mean_std(v):
    v = np.asarray([x for x in v if np.isfinite(x)], float)
    if not len(v):
        return float("nan"), float("nan"), 0
    return float(v.mean()), float(v.std(ddof=1)) if len(v) > 1 else float("nan"), len(v)


def table(runs: pd.DataFrame, c_micro: float) -> pd.DataFrame:
    """Rows: per test peak stress and Young's modulus; MC fit per seed; tensile strength;
    cost. mean +/- std over seeds for each code; targets from issue 12 item 3(a)."""
    rows = []

    def add(test, q, unit, vo, ve, thesis=float("nan"), target="", ok=None):
        mo, so, no = mean_std(vo)
        me, se, ne = mean_std(ve)
        if ok == "rel10":
            target = "within 10 % of ESyS"
            ok = bool(abs(mo - me) <= 0.10 * abs(me)) if no and ne else None
        elif ok == "abs3":
            target = "within 3 deg of ESyS"
            ok = bool(abs(mo - me) <= 3.0) if no and ne else None
        rows.append({"test": test, "quantity": q, "unit": unit, "ours": mo, "esys": me,
                     "thesis": thesis, "target": target,
                     "pass": "" if ok is None else ("yes" if ok else "no"),
                     "ours_std": so, "esys_std": se, "n_ours": no, "n_esys": ne,
                     "ours_over_esys": mo / me if me else float("nan")})

    def vals(code, test, col):
        r = runs[(runs["code"] == code) & (runs["test"] == test)].sort_values("seed")
        return r[col].to_numpy(float)

    for test in sorted(runs["test"].unique(), key=lambda t: (t != "tension", t)):
        q = "tensile_strength" if test == "tension" else "peak_sigma_1"
        add(test, q, "stress (model units)", vals("ours", test, "peak_stress"),
            vals("esys", test, "peak_stress"),
            THESIS_COHESION_RATIO * c_micro if test == "tension" else float("nan"),
            ok="rel10")
        add(test, "young_modulus", "stress", vals("ours", test, "young_modulus"),
            vals("esys", test, "young_modulus"))
        add(test, "strain_at_peak", "-", vals("ours", test, "peak_strain"),
            vals("esys", test, "peak_strain"))
        add(test, "us_per_particle_step", "us", vals("ours", test, "us_per_particle_step"),
            vals("esys", test, "us_per_particle_step"))
    fits = {}
    for code in ("ours", "esys"):
        b = runs[(runs["code"] == code) & (runs["kind"] == "biaxial")]
        b = b[b["peak_reached"].astype(bool)]
        fits[code] = [mohr_coulomb_fit(g["sigma_3_at_peak"], g["peak_stress"])
                      for _, g in b.groupby("seed") if len(g) >= 2]
    add("biaxial (MC fit per seed)", "friction_angle", "deg",
        [f["phi_deg"] for f in fits["ours"]], [f["phi_deg"] for f in fits["esys"]],
        THESIS_PHI_DEG, ok="abs3")
    add("biaxial (MC fit per seed)", "cohesion", "stress",
        [f["cohesion"] for f in fits["ours"]], [f["cohesion"] for f in fits["esys"]],
        THESIS_COHESION_RATIO * c_micro)
    add("biaxial (MC fit per seed)", "ucs_intercept", "stress",
        [f["ucs"] for f in fits["ours"]], [f["ucs"] for f in fits["esys"]])
    return pd.DataFrame(rows)


def markdown(tab: pd.DataFrame) -> str:
    """The table as markdown: mean +/- std (n) per code."""

    def num(x):
        try:
            return float(x)
        except (TypeError, ValueError):  # a category (the structure types of ductile_vs_ours)
            return None

    def f(m, sd, n):
        if num(m) is None:
            return str(m)
        m, sd, n = num(m), num(sd), int(num(n) or 0)
        if not n:
            return "-"
        if not np.isfinite(sd):
            return f"{m:.4g} (n {n})"
        return f"{m:.4g} +/- {sd:.2g} (n {n})"

    lines = ["| test | quantity | ours | ESyS | ours / ESyS | thesis | target | pass |",
             "|---|---|---|---|---|---|---|---|"]
    for _, r in tab.iterrows():
        t = num(r["thesis"])
        th = str(r["thesis"]) if t is None else "" if not np.isfinite(t) else f"{t:.4g}"
        lines.append(f"| {r['test']} | {r['quantity']} | "
                     f"{f(r['ours'], r['ours_std'], r['n_ours'])} | "
                     f"{f(r['esys'], r['esys_std'], r['n_esys'])} | {r['ours_over_esys']:.3f} | "
                     f"{th} | {'' if pd.isna(r['target']) else r['target']} | "
                     f"{'' if pd.isna(r['pass']) else r['pass']} |")
    return "\n".join(lines) + "\n"


def figure(path: Path, seed: int) -> None:
    """Stress-strain curves of both codes for one seed (tension stress shown negative)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(6.5, 4))
    names = sorted({k[1] for k in CURVES if k[2] == seed})
    for i, name in enumerate(names):
        for code, ls in (("ours", "-"), ("esys", "--")):
            c = CURVES.get((code, name, seed))
            if c is None:
                continue
            sgn = -1.0 if name == "tension" else 1.0
            ax.plot(sgn * c["strain"], sgn * c["stress"], ls, color=f"C{i}", lw=0.9,
                    label=f"{name} ({'ours' if code == 'ours' else 'ESyS'})")
    ax.set_xlabel("axial strain (compression +)")
    ax.set_ylabel("axial stress (compression +)")
    ax.set_xlim(-0.03, 0.08)
    ax.legend(fontsize=6)
    ax.set_title(f"ours (YADE, esys_thesis) vs ESyS-Particle 2.3.5, same packing, seed {seed}",
                 fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=130)
    plt.close(fig)


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--seeds", type=int, nargs="+", default=[1, 2, 3])
    ap.add_argument("--confinements", type=float, nargs="*", default=list(CONFINEMENTS),
                    help="biaxial confining stresses (none: tension only)")
    ap.add_argument("--steps-tension", type=int, default=5000)
    ap.add_argument("--steps-biaxial", type=int, default=10000)
    ap.add_argument("--preset", default="quick")
    ap.add_argument("--work", type=Path, default=ROOT / "results/benchmarks/esys_vs_ours")
    ap.add_argument("--out", type=Path, default=ROOT / "results/benchmarks/esys_vs_ours.csv")
    ap.add_argument("--slots", type=int, default=2)
    ap.add_argument("--only", choices=["ours", "esys"], default=None)
    ap.add_argument("--table-only", action="store_true")
    ap.add_argument("--tag", default="", help="experiment name: runs go to <work>/<tag>/")
    ap.add_argument("--set", action="append", default=[],
                    help="our spec override key=json (both codes read it where it applies)")
    ap.add_argument("--esys-wall-k", type=float, default=None)
    ap.add_argument("--esys-row-k", type=float, default=10.0)
    ap.add_argument("--esys-order", default="thesis", choices=["thesis", "2dfirst"])
    ap.add_argument("--geo-packings", type=Path, nargs="+", default=None,
                    help="LSMGeometry files (e.g. benchmarks/esys/gengeo_packing.py) used as the "
                    "packings instead of packing.make_packing; seeds are their ranks 1..n")
    ap.add_argument("--extra-tables", type=Path, nargs="*", default=[],
                    help="tables of the same columns appended to this one (e.g. "
                    "benchmarks/esys/ductile_vs_ours.py's esys_vs_ours_ductile.csv)")
    a = ap.parse_args(argv)
    if a.geo_packings:
        a.seeds = list(range(1, len(a.geo_packings) + 1))
    extra = {kv.split("=", 1)[0]: json.loads(kv.split("=", 1)[1]) for kv in a.set}
    work = a.work / a.tag if a.tag else a.work
    slots = Slots(a.slots)
    jobs, todo = [], []
    for seed in a.seeds:
        sp = specs_for(seed, a.confinements, a.steps_tension, a.steps_biaxial, a.preset, extra)
        first = next(iter(sp.values()))[1]
        pk_path = packing_path(a, seed)
        pk_path.parent.mkdir(parents=True, exist_ok=True)
        if a.geo_packings:
            pk = packing_from_geo(a.geo_packings[seed - 1], pk_path)
        else:
            pk = make_packing(first, pk_path)
        pairs = geo.bond_pairs(pk["pos"], pk["radius"], first["material"]["bond_detection_factor"])
        dt = scene_dt(first, pk)
        for name, (kind, spec) in sp.items():
            tags = (geo.row_tags(pk["pos"], spec["packing"]["height"], float(pk["radius"].max()))
                    if kind == "tension" else None)
            gp = work / "geo" / f"seed{seed}_{kind}.geo"
            gp.parent.mkdir(parents=True, exist_ok=True)
            geo.write_geo(gp, pk["pos"], pk["radius"], pairs, tags=tags,
                          box=(0.0, 0.0, spec["packing"]["width"], spec["packing"]["height"]))
            o_ours = work / "ours" / f"{name}_seed{seed}"
            o_esys = work / "esys" / f"{name}_seed{seed}"
            todo.append((seed, name, kind, spec, o_ours, o_esys, len(pk["radius"]), len(pairs)))
            if a.table_only:
                continue
            if a.only in (None, "ours"):
                jobs.append(("ours", (spec, pk_path, o_ours, slots)))
            if a.only in (None, "esys"):
                ea = esys_args(kind, spec, pk, dt, gp, o_esys, a.esys_wall_k, a.esys_row_k,
                               a.esys_order)
                jobs.append(("esys", (ea, o_esys, slots)))
    pair_checks = {}
    if not a.table_only and a.only in (None, "ours"):
        for seed, _name, kind, spec, *_rest in todo:
            if kind == "tension":  # the bonding step is the same in every test
                pk = dict(np.load(packing_path(a, seed)))
                pairs = geo.bond_pairs(pk["pos"], pk["radius"],
                                       spec["material"]["bond_detection_factor"])
                try:
                    pair_checks[seed] = check_pairs(spec, packing_path(a, seed), work
                                                    / "paircheck" / f"seed{seed}", pairs, slots)
                except Exception as e:  # reported, not fatal: the runs still compare
                    pair_checks[seed] = {"pair_check_error": str(e)}
                print("pair check", seed, pair_checks[seed], flush=True)
        (work / "paircheck").mkdir(parents=True, exist_ok=True)
        (work / "paircheck" / "pairs.json").write_text(json.dumps(pair_checks, indent=1))
    if jobs:
        with ThreadPoolExecutor(max_workers=max(2, a.slots)) as ex:
            futs = [ex.submit(run_ours if k == "ours" else run_esys, *args) for k, args in jobs]
            errors = []
            for f in futs:
                try:
                    f.result()
                except Exception as e:  # report all, fail at the end
                    errors.append(str(e))
                    print("FAILED:", e, flush=True)
            if errors:
                print(f"{len(errors)} job(s) failed", flush=True)
    rows = []
    pks = {}

    def pk_of(seed):
        if seed not in pks:
            pks[seed] = dict(np.load(packing_path(a, seed)))
        return pks[seed]

    for seed, name, kind, spec, o_ours, o_esys, n, nb in todo:
        for code, out in (("ours", o_ours), ("esys", o_esys)):
            if not (out / "meta.json").exists():
                continue
            meta = json.loads((out / "meta.json").read_text())
            ts = ours_series(out)
            if code == "esys":
                ts, chk = esys_checks(out, ts, pk_of(seed))
            else:
                chk = {}
            r = per_run(kind, spec, meta, ts, code, n, name)
            r["n_bonds"] = nb
            r.update(chk)
            pcf = work / "paircheck" / "pairs.json"
            if code == "ours" and pcf.exists():
                r.update(json.loads(pcf.read_text()).get(str(seed), {}))
            if code == "esys" and "step_s" in meta:  # ESyS's own stepping, no Python loading
                r["us_per_particle_step_esys_core"] = 1e6 * meta["step_s"] / (
                    n * int(meta["steps"]))
            if code == "ours" and meta.get("dt") is not None:
                r["dt_check"] = abs(meta["dt"] / scene_dt(spec, pk_of(seed)) - 1.0)
            rows.append(r)
    if not rows:
        print("no finished runs")
        return 1
    runs = pd.DataFrame(rows)
    out_csv = a.out if not a.tag else a.out.with_name(a.out.stem + f"_{a.tag}.csv")
    out_csv.parent.mkdir(parents=True, exist_ok=True)
    runs.to_csv(out_csv.with_name(out_csv.stem + "_runs.csv"), index=False)
    tab = table(runs, float(todo[0][3]["material"]["cohesion"]))
    tab = pd.concat([tab] + [pd.read_csv(p) for p in a.extra_tables], ignore_index=True)
    tab.to_csv(out_csv, index=False)
    figure(out_csv.with_suffix(".png"), min(a.seeds))
    out_csv.with_suffix(".md").write_text(markdown(tab))
    with pd.option_context("display.width", 200, "display.max_columns", 20):
        print(tab.to_string(index=False, float_format=lambda x: f"{x:.4g}"))
    return 0


if __name__ == "__main__":
    sys.exit(main())
