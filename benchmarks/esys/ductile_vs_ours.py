"""ESyS-Particle 2.3.5 and our YADE runner side by side on the SAME packings with the
quasi-viscous matrix (issue 12 item 3(b), (c)):

- ``viscous``: our ``viscous_calibration`` scene (config/calibration.yaml, quick: 40 x 40,
  ~1,480 discs; 4 rates x 3 seeds) and the same packing, walls and loading in ESyS
  (benchmarks/esys/esys_ductile.py with no bonds: ``NRotElasticPrms`` k 1 + ``LinearDashpotPrms``
  alpha 0.1, cutoff 1 on every pair, no second groups, no damping), both time series reduced by
  analysis/viscous.py (steady differential stress per rate, slope per seed = the thesis's
  macroscopic viscosity);
- ``ch7``: two chapter-7 quick scenes, ``ch7_rotation c0.01_d10.s1`` (tears) and
  ``ch7_structure c0.1_f0.01``, ours through ``scenes.run_scene`` (config unchanged:
  esys_thesis bonds, numba matrix), ESyS with the thesis's ductile script on our packing and
  our layer bond pairs (BrittleBeam in the thesis's order), ESyS's outputs turned into our run
  directory (benchmarks/esys/esys_run.py) and both reduced by analysis/boudinage.py
  (run_summary: broken layer bonds, first fracture, blocks, structure type).

    python -m benchmarks.esys.ductile_vs_ours                  # both -> results/benchmarks/
    python -m benchmarks.esys.ductile_vs_ours --tests ch7 --esys-double thesis --tag thesis_double

What is ESyS's and what is the same: see docs/esys_vs_ours.md (sections (b), (c)). ESyS's disc
density is set with ``setParticleDensity`` after 2D mode (m = rho pi r^2, I = 0.5 m r^2, as
ours; ch. 7 quick runs at density 16), its walls' k = E x mean radius (ours: kn = E r per disc),
its confining walls are ESyS's force-balanced ``applyForceToWall`` (ours: walls of mass
``loading.wall_mass``). ``--esys-double``: ``layer_layer`` (default: the second elastic and
dashpot groups on layer-layer pairs only, as ours) or ``thesis`` (tag mask (0,0,1,1): every
pair with a layer disc, as the thesis's script).

Writes ``results/benchmarks/esys_vs_ours_ductile.csv`` (the columns of esys_vs_ours.csv:
test, quantity, unit, ours, esys, thesis, target, pass, ours_std, esys_std, n_ours, n_esys,
ours_over_esys), ``..._runs.csv`` (one row per run and code) and
``..._broken_vs_strain.csv``; runs are kept under ``results/benchmarks/esys_vs_ours_ductile/``
and not redone when finished. One simulation at a time (``--slots 1``) by default.
"""

from __future__ import annotations

import argparse
import json
import os
import sys
from pathlib import Path

import numpy as np
import pandas as pd

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT))

from analysis import boudinage, viscous  # noqa: E402
from analysis.run_io import load_events, load_snapshots, load_timeseries  # noqa: E402
from analysis.strain import wall_extension  # noqa: E402
from benchmarks.esys import esys_run, geo  # noqa: E402
from benchmarks.esys.vs_ours import (  # noqa: E402
    Slots,
    deep_set,
    esys_process,
    make_packing,
    run_ours,
)

RATES = ("1.0e-4", "2.0e-4", "4.0e-4", "8.0e-4")
CH7 = (("ch7_rotation", "c0.01_d10.s1", "ch7_c0.01_f0.01"),
       ("ch7_structure", "c0.1_f0.01", "ch7_c0.1_f0.01"))
# the thesis's structure type of a scene (digest ch. 7: c 0.1, f 0.01 -> drawn boudins, necks)
THESIS_STRUCTURE = {"ch7_c0.1_f0.01": "drawn"}
RECORD_EVERY = 100


def resolved(scene: str, variant: str, preset: str, extra: dict) -> dict:
    from workflow import specs

    sp = json.loads(json.dumps(specs.resolve(specs.load_config(), scene, variant, preset)))
    for k, v in extra.items():
        deep_set(sp, k, v)
    return sp


def esys_args(spec: dict, pk: dict, geo_path: Path, out: Path, ch7: bool, double: str,
              wall_mass: bool = False, workers: int = 1) -> dict:
    from yade_scripts.timestep import scene_dt

    m, ld, r = spec["material"], spec["loading"], spec["run"]
    every = int(r["record_every"])
    snap = int(r.get("snapshot_every") or 0)
    return {
        "geo": str(geo_path), "out": str(out / "esys"), "workers": workers,
        "width": spec["packing"]["width"], "height": spec["packing"]["height"],
        "dt": scene_dt(spec), "warmup": 0, "steps": int(r["steps"]),
        "strain_rate": ld["strain_rate"], "t0": ld["t0"], "t1": ld["t1"],
        "confining_stress": ld["confining_stress"],
        "cohesion": m["cohesion"] if ch7 else None, "rmax": float(pk["radius"].max()),
        "stiffness": m["stiffness"], "viscosity": m["viscosity"], "cutoff": m.get("cutoff", 1.0),
        "double": double if ch7 and m.get("layer_double", True) else "none",
        "rot_damping": m.get("rot_damping", 0.0), "density": m["density"],
        # ours: YADE Box walls, kn = E r per disc (docs/esys_vs_ours.md); ESyS one k
        "wall_k": float(m["young"] * np.mean(pk["radius"])),
        "record_every": every,
        "wall_mass": ld.get("wall_mass", 10.0) if wall_mass else None,
        # snapshots on record steps (the bond saves): ours' interval rounded to them
        "snapshot_every": every * max(1, round(snap / every)) if snap else 0,
    }


def run_esys(args: dict, out: Path, slots) -> None:
    meta = esys_process("esys_ductile.py", args, out, slots)
    if meta is None:
        return
    info = esys_run.to_run_dir(out / "esys", out, int(args["record_every"]))
    meta.update({"n_particles": meta["particles"], **info})
    (out / "meta.json").write_text(json.dumps(meta, indent=1))


def viscous_jobs(a, extra) -> list:
    jobs = []
    for seed in a.seeds:
        for rate in a.rates:
            sp = resolved("viscous_calibration", f"r{rate}.s{seed}", a.preset, extra)
            pk_path = a.work / "packings" / f"viscous_w{sp['packing']['width']:g}_s{seed}.npz"
            pk_path.parent.mkdir(parents=True, exist_ok=True)
            pk = make_packing(sp, pk_path)
            gp = a.work / "geo" / f"viscous_s{seed}.geo"
            gp.parent.mkdir(parents=True, exist_ok=True)
            if not gp.exists():
                geo.write_geo(gp, pk["pos"][:, :2], pk["radius"], np.zeros((0, 2), int),
                              box=(0.0, 0.0, sp["packing"]["width"], sp["packing"]["height"]))
            name = f"viscous_r{rate}_s{seed}"
            jobs.append(("viscous", name, sp, pk_path, pk, gp))
    return jobs


def ch7_jobs(a, extra) -> list:
    from scenes import ch7

    jobs = []
    for (scene, variant, test), seed in ((c, s) for c in CH7 for s in a.ch7_seeds
                                         if not a.ch7_tests or c[2] in a.ch7_tests):
        sp = resolved(scene, variant, a.preset, {**extra, "seed": seed})
        sp["run"]["record_every"] = sp["run"]["events_every"] = RECORD_EVERY
        pk_path = a.work / "packings" / f"{scene}_{variant}_seed{sp['seed']}.npz"
        pk_path.parent.mkdir(parents=True, exist_ok=True)
        pk = make_packing(sp, pk_path)
        pos, rad = pk["pos"][:, :2], pk["radius"]
        layer = ch7.layer_mask(sp, pos)
        gp = a.work / "geo" / f"{scene}_{variant}_seed{sp['seed']}.geo"
        gp.parent.mkdir(parents=True, exist_ok=True)
        if not gp.exists():
            pairs = geo.bond_pairs(pos, rad, sp["material"]["bond_detection_factor"])
            pairs = pairs[layer[pairs[:, 0]] & layer[pairs[:, 1]]]
            geo.write_geo(gp, pos, rad, pairs, tags=layer.astype(int),
                          box=(0.0, 0.0, sp["packing"]["width"], sp["packing"]["height"]))
        jobs.append(("ch7", ch7_name(test, seed), sp, pk_path, pk, gp))
    return jobs


def ch7_name(test: str, seed: int) -> str:
    """Run name of a chapter-7 test at a seed (seed 1: the test's name)."""
    return test if seed == 1 else f"{test}_s{seed}"


def us_per_ps(meta: dict, n: int, steps: int) -> float:
    return 1e6 * float(meta["wall_s"]) / (n * steps)


def viscous_rows(runs: pd.DataFrame) -> list[dict]:
    """Per code and seed the slope (macroscopic viscosity) and intercept of
    analysis.viscous.fit_viscosity; rows: mean +/- std over seeds, paired by seed."""
    out = []
    fits = {}
    for (code, seed), g in runs.groupby(["code", "seed"]):
        if g["strain_rate"].nunique() >= 2:
            fits[(code, seed)] = viscous.fit_viscosity(g["strain_rate"], g["sigma_diff"])
    seeds = sorted({s for c, s in fits if (("ours", s) in fits and ("esys", s) in fits)})
    for q, key, unit, thesis, tgt in (
            ("macro_viscosity", "slope", "stress x time", viscous.THESIS_MACRO_VISCOSITY[0],
             "rel10"),
            ("rate_independent_stress", "intercept", "stress", float("nan"), "")):
        out.append(row("viscous (fit per seed)", q, unit,
                       [fits[("ours", s)][key] for s in seeds],
                       [fits[("esys", s)][key] for s in seeds], thesis, tgt))
    for rate, g in runs.groupby("imposed_rate"):
        vo = g[g["code"] == "ours"].sort_values("seed")
        ve = g[g["code"] == "esys"].sort_values("seed")
        out.append(row(f"viscous_r{rate:g}", "sigma_diff", "stress", vo["sigma_diff"],
                       ve["sigma_diff"]))
        out.append(row(f"viscous_r{rate:g}", "us_per_particle_step", "us",
                       vo["us_per_particle_step"], ve["us_per_particle_step"]))
    return out


def row(test, q, unit, vo, ve, thesis=float("nan"), ok=""):
    """One table row (the columns of benchmarks/esys/vs_ours.py's table)."""
    vo = np.asarray([x for x in np.asarray(vo, float) if np.isfinite(x)])
    ve = np.asarray([x for x in np.asarray(ve, float) if np.isfinite(x)])
    mo = float(vo.mean()) if len(vo) else float("nan")
    me = float(ve.mean()) if len(ve) else float("nan")
    target, passed = "", ""
    if ok == "rel10" and len(vo) and len(ve):
        target, passed = "within 10 % of ESyS", "yes" if abs(mo - me) <= 0.1 * abs(me) else "no"
    return {"test": test, "quantity": q, "unit": unit, "ours": mo, "esys": me, "thesis": thesis,
            "target": target, "pass": passed,
            "ours_std": float(vo.std(ddof=1)) if len(vo) > 1 else float("nan"),
            "esys_std": float(ve.std(ddof=1)) if len(ve) > 1 else float("nan"),
            "n_ours": len(vo), "n_esys": len(ve),
            "ours_over_esys": mo / me if me else float("nan")}


def ch7_rows(test: str, pairs: list, curve: pd.DataFrame) -> list[dict]:
    """Rows of one chapter-7 test: per quantity mean +/- std over the seeds in ``pairs``
    (list of (ours summary, ESyS summary)); structure types per seed; broken layer bonds at
    every 1 % of strain summed over the seeds (``curve``, esys_run.pooled_broken_vs_strain)."""
    so, se = [p[0] for p in pairs], [p[1] for p in pairs]
    out = [row(test, q, unit, [x[q] for x in so], [x[q] for x in se])
           for q, unit in (("first_fracture_strain", "-"), ("n_broken", "bonds"),
                           ("n_blocks", "-"), ("block_length_mean", "length"),
                           ("block_length_max", "length"), ("n_traces_crossing", "-"),
                           ("mean_angle_to_layer_normals", "deg"), ("mean_abs_rotation", "deg"))]
    st = row(test, "structure_type", "-", [], [])
    same = sum(o["structure"] == e["structure"] for o, e in pairs)
    st.update({"ours": ", ".join(o["structure"] for o in so),
               "thesis": THESIS_STRUCTURE.get(test, float("nan")),
               "esys": ", ".join(e["structure"] for e in se), "target": "same type",
               "pass": "yes" if same == len(pairs) else f"no ({same} of {len(pairs)} seeds)",
               "n_ours": len(pairs), "n_esys": len(pairs), "ours_over_esys": float("nan")})
    out.append(st)
    for _, c in curve.iterrows():
        r = row(test, f"n_broken_at_strain_{c['strain']:.2f} (sum of {len(pairs)} seeds)",
                "bonds", [c["a"]], [c["b"]])
        r.update({"target": "within 20 % of ESyS", "pass": "yes" if c["pass"] else "no"})
        out.append(r)
    out.append(row(test, "us_per_particle_step", "us", [x["us_per_particle_step"] for x in so],
                   [x["us_per_particle_step"] for x in se]))
    return out


def figure(path: Path, counts: dict, runs: pd.DataFrame) -> None:
    """Broken layer bonds vs extension of both codes per ch. 7 scene, and the viscous
    differential stress vs strain rate per seed."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axs = plt.subplots(1, 3, figsize=(14, 4))
    for k, (_scene, _variant, test) in enumerate(CH7):
        names = sorted(n for n in counts if n == test or n.startswith(test + "_s"))
        for i, name in enumerate(names):
            for code, ls in (("ours", "-"), ("esys", "--")):
                if code in counts[name]:
                    e, c = counts[name][code]
                    axs[k].plot(e, c, ls, color=f"C{i}", lw=1,
                                label=f"{name} ({'ours' if code == 'ours' else 'ESyS'})")
        axs[k].set_xlabel("extension (side walls)")
        axs[k].set_ylabel("broken layer bonds")
        axs[k].set_title(test, fontsize=8)
        if names:
            axs[k].legend(fontsize=6)
    axs = axs[1:]
    v = runs[runs["kind"] == "viscous"] if len(runs) else runs
    for (code, seed), g in (v.groupby(["code", "seed"]) if len(v) else []):
        g = g.sort_values("strain_rate")
        axs[1].plot(g["strain_rate"], g["sigma_diff"], "o-" if code == "ours" else "s--",
                    color=f"C{int(seed) - 1}", ms=4, lw=0.8,
                    label=f"{'ours' if code == 'ours' else 'ESyS'} seed {seed}")
    axs[1].set_xlabel("strain rate d ln W / dt")
    axs[1].set_ylabel("steady differential stress")
    axs[1].set_xlim(left=0)
    axs[1].ticklabel_format(axis="x", style="sci", scilimits=(0, 0))
    if len(v):
        axs[1].legend(fontsize=6)
    fig.suptitle("ours (YADE) vs ESyS-Particle 2.3.5, same packings: ch. 7 quick scenes and the "
                 "quasi-viscous matrix", fontsize=9)
    fig.tight_layout()
    fig.savefig(path, dpi=130)
    plt.close(fig)


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--tests", nargs="+", default=["viscous", "ch7"], choices=["viscous", "ch7"])
    ap.add_argument("--seeds", type=int, nargs="+", default=[1, 2, 3], help="viscous seeds")
    ap.add_argument("--rates", nargs="+", default=list(RATES), help="viscous rates")
    ap.add_argument("--ch7-seeds", type=int, nargs="+", default=[1, 2, 3],
                    help="packing seeds of the chapter-7 scenes")
    ap.add_argument("--ch7-tests", nargs="*", default=None, choices=[c[2] for c in CH7],
                    help="only these chapter-7 tests (default: both)")
    ap.add_argument("--preset", default="quick")
    ap.add_argument("--work", type=Path, default=ROOT / "results/benchmarks/esys_vs_ours_ductile")
    ap.add_argument("--out", type=Path,
                    default=ROOT / "results/benchmarks/esys_vs_ours_ductile.csv")
    ap.add_argument("--slots", type=int, default=1, help="busy processes at a time")
    ap.add_argument("--only", choices=["ours", "esys"], default=None)
    ap.add_argument("--table-only", action="store_true")
    ap.add_argument("--tag", default="", help="experiment name: runs go to <work>/<tag>/")
    ap.add_argument("--esys-double", default="layer_layer", choices=["layer_layer", "thesis"])
    ap.add_argument("--esys-wall-mass", action="store_true",
                    help="ESyS's top/bottom walls integrated with our loading.wall_mass "
                    "instead of ESyS's applyForceToWall")
    ap.add_argument("--esys-workers", type=int, default=1,
                    help="ESyS worker processes (domain split along x; 1: the table's runs)")
    ap.add_argument("--set", action="append", default=[],
                    help="our spec override key=json (ESyS reads it where it applies)")
    a = ap.parse_args(argv)
    extra = {kv.split("=", 1)[0]: json.loads(kv.split("=", 1)[1]) for kv in a.set}
    a.work = a.work / a.tag if a.tag else a.work
    slots = Slots(a.slots)
    jobs = (viscous_jobs(a, extra) if "viscous" in a.tests else []) + (
        ch7_jobs(a, extra) if "ch7" in a.tests else [])
    errors = []
    for kind, name, sp, pk_path, pk, gp in jobs:
        o_ours, o_esys = a.work / "ours" / name, a.work / "esys" / name
        if a.table_only:
            continue
        try:
            if a.only in (None, "ours"):
                print(f"[ours] {name} (load {os.getloadavg()[0]:.1f})", flush=True)
                if not (o_ours / "meta.json").exists():
                    load0 = os.getloadavg()[0]
                    run_ours(sp, pk_path, o_ours, slots)
                    (o_ours / "load.json").write_text(json.dumps(
                        {"load_start": load0, "load_end": os.getloadavg()[0]}))
            if a.only in (None, "esys"):
                print(f"[esys] {name} (load {os.getloadavg()[0]:.1f})", flush=True)
                run_esys(esys_args(sp, pk, gp, o_esys, kind == "ch7", a.esys_double,
                                   a.esys_wall_mass, a.esys_workers), o_esys, slots)
        except Exception as e:  # report all, table of what finished
            errors.append(str(e))
            print("FAILED:", e, flush=True)
    runs, summaries, curves, rows = [], {}, [], []
    for kind, name, sp, _pk_path, pk, _gp in jobs:
        n = len(pk["radius"])
        for code in ("ours", "esys"):
            out = a.work / code / name
            if not (out / "meta.json").exists():
                continue
            meta = json.loads((out / "meta.json").read_text())
            if (out / "load.json").exists():
                meta.update(json.loads((out / "load.json").read_text()))
            ts = load_timeseries(out)
            steps = int(sp["run"]["steps"])
            base = {"code": code, "test": name, "kind": kind, "n": n, "steps": steps,
                    "us_per_particle_step": us_per_ps(meta, n, steps),
                    "load_start": meta.get("load_start"), "wall_s": meta["wall_s"]}
            if kind == "viscous":
                r = viscous.run_summary(sp, {**meta, "n_particles": n}, ts)
                runs.append({**r, **base})
            else:
                s, _tr, _bl, _rot = boudinage.run_summary(sp, ts, load_events(out),
                                                          load_snapshots(out))
                s.update(base)
                summaries[(name, code)] = (s, ts)
                runs.append(s)
    runs = pd.DataFrame(runs)
    if not len(runs):
        print("no finished runs")
        return 1
    v = runs[runs["kind"] == "viscous"]
    if len(v):
        rows += viscous_rows(v)
    counts = {}
    for _scene, _variant, test in CH7:
        pairs, runs_o, runs_e, per_seed = [], [], [], []
        for seed in a.ch7_seeds:
            name = ch7_name(test, seed)
            for code in ("ours", "esys"):
                if (name, code) in summaries:
                    ts = summaries[(name, code)][1]
                    counts.setdefault(name, {})[code] = (wall_extension(ts),
                                                         layer_count(a.work / code / name, ts))
            if (name, "ours") in summaries and (name, "esys") in summaries:
                s_o, s_e = summaries[(name, "ours")][0], summaries[(name, "esys")][0]
                pairs.append((s_o, s_e))
                runs_o.append(counts[name]["ours"])
                runs_e.append(counts[name]["esys"])
                c = esys_run.broken_vs_strain(*counts[name]["ours"], *counts[name]["esys"],
                                              first_fracture(s_o, s_e))
                c.insert(0, "seed", seed)
                c.insert(0, "test", test)
                per_seed.append(c)
        if pairs:
            ff = np.nanmin([first_fracture(o, e) for o, e in pairs] + [np.inf])
            pooled = esys_run.pooled_broken_vs_strain(runs_o, runs_e,
                                                      ff if np.isfinite(ff) else np.nan)
            pooled.insert(0, "seed", "sum")
            pooled.insert(0, "test", test)
            curves += per_seed + [pooled]
            rows += ch7_rows(test, pairs, pooled)
    a.out.parent.mkdir(parents=True, exist_ok=True)
    out_csv = a.out if not a.tag else a.out.with_name(a.out.stem + f"_{a.tag}.csv")
    runs.to_csv(out_csv.with_name(out_csv.stem + "_runs.csv"), index=False)
    if curves:
        pd.concat(curves).rename(columns={"a": "ours", "b": "esys"}).to_csv(
            out_csv.with_name(out_csv.stem + "_broken_vs_strain.csv"), index=False)
    tab = pd.DataFrame(rows)
    tab.to_csv(out_csv, index=False)
    figure(out_csv.with_suffix(".png"), counts, runs)
    with pd.option_context("display.width", 200, "display.max_columns", 20,
                           "display.max_rows", 200):
        print(tab.to_string(index=False, float_format=lambda x: f"{x:.4g}"))
    if errors:
        print(f"{len(errors)} job(s) failed", flush=True)
    return 0


def first_fracture(s_o: dict, s_e: dict) -> float:
    """The earlier first-fracture strain of two run summaries (NaN if neither fractured)."""
    v = [x for x in (s_o["first_fracture_strain"], s_e["first_fracture_strain"]) if x == x]
    return min(v) if v else float("nan")


def layer_count(run_dir: Path, ts: pd.DataFrame) -> np.ndarray:
    """Broken layer-layer bonds at each time-series record (as analysis/boudinage.py)."""
    from analysis.fractures import broken_count_at, layer_events

    snaps = load_snapshots(run_dir)
    ev = layer_events(load_events(run_dir), snaps[-1]["ids"], snaps[-1]["tag"],
                      boudinage.LAYER_TAG)
    return broken_count_at(ts["step"], ev["step"]) if len(ev) else np.zeros(len(ts))


if __name__ == "__main__":
    sys.exit(main())
