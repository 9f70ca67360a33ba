"""Chapter 7 (issue 6): the boudinage_pure_shear family through the one runner at a tiny size:
contract, steps from the thesis's nt formula, side walls on their ramped targets, confining
walls holding f x current length, a weak layer that fractures and whose fracture traces get an
angle to the layer; the config's ch7 scenes resolve at every preset."""

from __future__ import annotations

import json
import subprocess

import numpy as np
import pandas as pd
import pytest
import specs
import yaml
from conftest import PY, ROOT, run_env

from analysis.boudinage import monotone_increasing, run_summary
from analysis.run_io import load_events, load_snapshots, load_timeseries

CH7 = ["ch7_structure", "ch7_cohesion", "ch7_rotation", "ch7_ends"]


def config():
    return yaml.safe_load((ROOT / "config.yaml").read_text())


def test_ch7_scenes_resolve_every_preset():
    cfg = config()
    for s in CH7:
        assert cfg["scenes"][s]["family"] == "boudinage_pure_shear"
        for preset in ("smoke", "quick", "paper"):
            for v in specs.preset_variants(cfg, s, preset):
                spec = specs.resolve(cfg, s, v, preset)
                ld = spec["loading"]
                nt = 0.5 * (ld["t0"] + ld["t1"]) + ld["final_strain"] / (
                    ld["strain_rate"] * specs.scene_dt(spec))
                assert spec["run"]["steps"] == int(np.ceil(nt))
    paper = specs.resolve(cfg, "ch7_structure", "c0.1_f0.01", "paper")
    assert paper["packing"]["width"] == 800 and paper["geometry"]["thickness"] == 20
    assert paper["material"]["density"] == 1.0


def test_ch7_schema_rejects_bad_dip():
    cfg = config()
    cfg["scenes"]["ch7_rotation"]["variants"]["c0.01_d5.s1"]["geometry"]["dip"] = 95.0
    with pytest.raises(specs.ConfigError, match="dip"):
        specs.validate_config(cfg)


def test_monotone_increasing_counts_nan_as_never():
    assert monotone_increasing([0.01, 0.02, np.nan])
    assert not monotone_increasing([0.02, 0.01, 0.03])
    assert not monotone_increasing([np.nan, np.nan])


def tiny_spec():
    spec = specs.resolve(config(), "ch7_rotation", "c0.01_d10.s1", "smoke")
    spec["material"]["cohesion"] = 0.0005  # weak layer: it must fracture at 5 % extension
    spec["run"]["snapshot_every"] = 350
    return spec


@pytest.mark.yade
def test_ch7_scene_runs_walls_follow_targets_and_layer_fractures(tmp_path):
    spec = tiny_spec()
    p = spec["packing"]
    pk = tmp_path / "p.npz"
    subprocess.run([PY, str(ROOT / "yade_scripts/make_packing.py"), "--width", str(p["width"]),
                    "--height", str(p["height"]), "--r-min", str(p["r_min"]), "--r-max",
                    str(p["r_max"]), "--seed", "1", "--out", str(pk)], check=True,
                   env=run_env(), capture_output=True, timeout=300)
    out = tmp_path / "run"
    out.mkdir()
    (out / "spec.json").write_text(json.dumps(spec))
    r = subprocess.run([PY, str(ROOT / "yade_scripts/run_scene.py"), "--spec",
                        str(out / "spec.json"), "--packing", str(pk), "--out", str(out)],
                       cwd=ROOT, env=run_env(), capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, r.stdout[-2000:] + r.stderr[-2000:]
    meta = json.loads((out / "meta.json").read_text())
    assert meta["status"] == "completed" and meta["steps"] == spec["run"]["steps"]
    assert meta["dt"] == pytest.approx(specs.scene_dt(spec))
    assert meta["particle_steps_per_s"] > 0
    ts = load_timeseries(out)
    # side walls: each at 0.5 rate W0 after the t0..t1 ramp (exact kinematics)
    ld, dt, w0 = spec["loading"], meta["dt"], p["width"]
    v = 0.5 * ld["strain_rate"] * w0
    k = np.arange(int(ts["step"].iloc[-1]))
    ramp = np.clip((k - ld["t0"]) / (ld["t1"] - ld["t0"]), 0, 1)
    shift = dt * v * np.concatenate([[0.0], np.cumsum(ramp)])
    assert ts["right_pos"].to_numpy() == pytest.approx(w0 + shift[ts["step"]], abs=1e-9)
    assert ts["left_pos"].to_numpy() == pytest.approx(-shift[ts["step"]], abs=1e-9)
    # confining walls: the particles push back with f x current side-wall distance (within
    # 10 % over the last half of the run, after the ramp; wall inertia makes the difference)
    tail = ts[ts["step"] > ts["step"].iloc[-1] // 2]
    want = ld["confining_stress"] * (tail["right_pos"] - tail["left_pos"])
    assert (tail["top_force"] / want).mean() == pytest.approx(1.0, abs=0.1)
    assert (-tail["bottom_force"] / want).mean() == pytest.approx(1.0, abs=0.1)
    # the weak layer fractures; traces are measured against the layer
    summary, traces, blocks, rot = run_summary(spec, ts, load_events(out), load_snapshots(out))
    assert summary["n_bonds0"] > 100 and summary["n_broken"] > 0
    assert summary["n_blocks"] >= 2
    assert summary["n_traces"] >= 1 and 0 <= summary["mean_angle_to_layer"] <= 90
    assert set(rot.columns) >= {"step", "block", "rotation_deg"}
    assert np.isfinite(summary["first_fracture_strain"])
    # only layer discs carry bonds
    snap = load_snapshots(out)[0]
    tag = dict(zip(snap["ids"].tolist(), snap["tag"].tolist(), strict=True))
    assert all(tag[a] == 1 and tag[b] == 1 for a, b in snap["bonds"][:200])
    assert isinstance(pd.read_csv(out / "events.csv"), pd.DataFrame)
