"""Chapter 8 (issue 13): the boudinage_shear family. Every ch8 scene resolves at every preset
(steps from the thesis's nt formula, the applied rates and the layer scaling, the two-stage runs
pointing at an existing first stage); bad keys are refused before any run; tiny runs through
the one runner: simple shear of the matrix (shear walls on their ramped targets, side walls
parallel to the sheared sample, bonded rows moving with their walls, markers tilting with
gamma), and a second stage continued from a first stage's final snapshot with exactly that
snapshot's bonds."""

from __future__ import annotations

import copy
import json
import math
import subprocess

import numpy as np
import pytest
from conftest import PY, ROOT, run_env

from analysis.run_io import load_events, load_snapshots, load_timeseries
from analysis.shear_boudinage import bulk_deformation
from analysis.shear_verification import marker_series
from scenes import ch8
from workflow import specs
from yade_scripts.timestep import scene_dt

CFG = specs.load_config()
CH8 = [s for s in CFG["scenes"] if s.startswith("ch8_")]


def test_ch8_scenes_resolve_every_preset():
    assert len(CH8) == 12
    for s in CH8:
        assert specs.scene_definition(CFG, s)["family"] == "boudinage_shear"
        for preset in ("smoke", "quick", "paper"):
            for v in specs.preset_variants(CFG, s, preset):
                spec = specs.resolve(CFG, s, v, preset)
                ld, m = spec["loading"], spec["material"]
                f, k = ld.get("speedup", 1.0), m.get("layer_scale", 1.0)
                a = ld["applied"]
                dt = scene_dt(spec)
                ramp = 0.5 * (ld["t0"] + ld["t1"])
                mode = ld["mode"]
                if mode == "pure":
                    nt = ramp + ld["final_strain"] / (a["strain_rate"] * dt)
                elif "final_shear_strain" in ld:
                    nt = ramp + ld["final_shear_strain"] / (a["shear_rate"] * dt)
                else:
                    nt = ld["duration"] / f / dt
                assert spec["run"]["steps"] == int(math.ceil(nt))
                assert m["applied"]["cohesion"] == pytest.approx(m["cohesion"] * k)
                assert m["applied"]["young"] == pytest.approx(m["young"] * k)
                if "shear_rate" in ld:
                    assert a["shear_rate"] == pytest.approx(ld["shear_rate"] * f)
                elif mode != "pure":
                    href = ld.get("reference_height", spec["packing"]["height"])
                    assert a["shear_rate"] == pytest.approx(2 * ld["shear_velocity"] / href * f)
                cf = spec.get("continue_from")
                if cf:
                    first = specs.resolve(CFG, cf["scene"], cf["variant"], preset)
                    assert first["loading"]["mode"] == "pure" and first["seed"] == spec["seed"]


def test_ch8_thesis_values_at_paper():
    p = specs.resolve(CFG, "ch8_layer", "d10.c0.005.s1", "paper")
    assert (p["packing"]["width"], p["packing"]["height"]) == (600.0, 290.0)
    # 2 v / H = 6.9e-5 per time = 2.76e-6 per thesis step of 0.04; 18 000 time units
    assert p["loading"]["applied"]["shear_rate"] * 0.04 == pytest.approx(2.76e-6, rel=1e-2)
    assert p["run"]["steps"] * scene_dt(p) == pytest.approx(18000.0, rel=1e-6)
    assert ch8.layer_angle(p) == 10.0
    assert ch8.layer_angle(specs.resolve(CFG, "ch8_indip", "c0.005.s1", "paper")) == -15.0
    r = {v: specs.resolve(CFG, "ch8_rate", v, "paper")["loading"]["applied"]["shear_rate"]
         for v in ("v0.005.s1", "v0.02.s1", "v0.03.s1")}
    # Table 8-3: 1.17e-6, 4.69e-6, 7.03e-6 per thesis step
    assert [r[v] * 0.04 for v in r] == pytest.approx([1.16e-6, 4.64e-6, 6.96e-6], rel=1e-2)
    q = specs.resolve(CFG, "ch8_layer", "d10.c0.005.s1", "quick")
    # quick: 20x faster at 1/10 size, the layer 20x stiffer and stronger, same ratios
    assert q["loading"]["applied"]["shear_rate"] == pytest.approx(
        20 * p["loading"]["applied"]["shear_rate"])
    assert q["material"]["applied"]["cohesion"] == pytest.approx(0.1)
    assert scene_dt(q) == pytest.approx(0.04)


def test_ch8_bad_keys_refused():
    cfg = copy.deepcopy(CFG)
    cfg["scenes"]["ch8_layer"]["base"]["geometry"]["dip_direction"] = "up"
    with pytest.raises(specs.ConfigError, match="dip_direction"):
        specs.validate_config(cfg)
    cfg = copy.deepcopy(CFG)
    del cfg["scenes"]["ch8_jeffery"]["base"]["geometry"]["block_width"]
    with pytest.raises(specs.ConfigError, match="block_width"):
        specs.validate_config(cfg)
    cfg = copy.deepcopy(CFG)
    cfg["scenes"]["ch8_jeffery"]["grids"][0]["axes"]["R"]["values"] = [40.0]
    with pytest.raises(specs.ConfigError, match="must fit"):
        specs.validate_config(cfg)
    cfg = copy.deepcopy(CFG)
    del cfg["scenes"]["ch8_verify_subsimple"]["base"]["loading"]["confining_force"]
    with pytest.raises(specs.ConfigError, match="confining_force"):
        specs.validate_config(cfg)


def run_tiny(spec, tmp_path, name, packing=None):
    p = spec["packing"]
    if packing is None:
        packing = tmp_path / f"{name}_p.npz"
        subprocess.run([PY, str(ROOT / "packing/make_packing.py"), "--width", str(p["width"]),
                        "--height", str(p["height"]), "--r-min", str(p["r_min"]), "--r-max",
                        str(p["r_max"]), "--seed", str(spec["seed"]), "--out", str(packing)],
                       check=True, env=run_env(), capture_output=True, timeout=600)
    out = tmp_path / name
    out.mkdir()
    (out / "spec.json").write_text(json.dumps(spec))
    r = subprocess.run([PY, str(ROOT / "scenes/run_scene.py"), "--spec", str(out / "spec.json"),
                        "--packing", str(packing), "--out", str(out)], cwd=ROOT, env=run_env(),
                       capture_output=True, text=True, timeout=1200)
    assert r.returncode == 0, r.stdout[-3000:] + r.stderr[-3000:]
    return out, json.loads((out / "meta.json").read_text())


@pytest.mark.yade
def test_ch8_simple_shear_walls_rows_and_markers(tmp_path):
    spec = specs.resolve(CFG, "ch8_verify_simple", "g0.7", "smoke")
    out, meta = run_tiny(spec, tmp_path, "simple")
    assert meta["status"] == "completed" and meta["steps"] == spec["run"]["steps"]
    ts = load_timeseries(out)
    ld, dt, h = spec["loading"], meta["dt"], spec["packing"]["height"]
    # shear walls: each at shear_rate H0 / 2 after the t0..t1 ramp (exact kinematics)
    v = 0.5 * ld["applied"]["shear_rate"] * h
    k = np.arange(int(ts["step"].iloc[-1]))
    ramp = np.clip((k - ld["t0"]) / (ld["t1"] - ld["t0"]), 0, 1)
    shift = dt * v * np.concatenate([[0.0], np.cumsum(ramp)])
    x0 = ts["top_shear_pos"].iloc[0]
    assert ts["top_shear_pos"].to_numpy() - x0 == pytest.approx(shift[ts["step"]], abs=1e-9)
    b = bulk_deformation(ts)
    assert b["gamma"].iloc[-1] == pytest.approx(2 * shift[-1] / h, rel=1e-9)
    assert b["gamma"].iloc[-1] == pytest.approx(ld["final_shear_strain"], rel=0.02)
    # simple shear keeps the height and the width
    assert np.ptp(ts["top_pos"]) < 1e-9 and np.ptp(ts["right_pos"] - ts["left_pos"]) < 1e-9
    snaps = load_snapshots(out)
    s0, s1 = snaps[0], snaps[-1]
    rows = s0["tag"] == ch8.ROW_TAG
    top = rows & (s0["pos"][:, 1] > 0.5 * h)
    assert top.sum() >= 5 and (rows & ~top).sum() >= 5
    # bonded rows move with their walls: x by the walls' shift, y not at all
    dx = s1["pos"][top, 0] - s0["pos"][top, 0]
    assert dx == pytest.approx(np.full(top.sum(), shift[s1["step"]]), abs=1e-6)
    assert np.abs(s1["pos"][rows, 1] - s0["pos"][rows, 1]).max() < 1e-9
    # markers in the interior tilt with the shear (loose: a tiny, fast smoke model)
    ms, _ = marker_series(snaps, b, (0.0, spec["packing"]["width"], 0.0, h), h / 5, 0.5)
    fin = ms.iloc[-1]
    assert fin["vertical_n"] >= 2
    assert 0.3 * fin["expected_deg"] < fin["vertical_mean_deg"] < 1.2 * fin["expected_deg"]


@pytest.mark.yade
def test_ch8_second_stage_continues_from_the_final_snapshot(tmp_path):
    """Stage 1 (pure shear of a weak layer) then stage 2 (simple shear) built from its final
    snapshot: the same discs at the same places, exactly the still-active bonds re-made (no
    spurious breaks at the start), the layer's tags kept, bonded rows taken at the new walls."""
    first = specs.resolve(CFG, "ch8_pure_stage", "s1", "smoke")
    # a weak, unscaled layer so that stage 1 breaks some bonds; derived values re-made
    first["material"].update(cohesion=0.002, layer_scale=1.0)
    first["run"].update(snapshot_every=500)
    ch8.derive(first)
    first["run"]["steps"] = 1500
    out1, meta1 = run_tiny(first, tmp_path, "stage1")
    last = load_snapshots(out1)[-1]
    assert last["step"] == meta1["steps"]
    assert len(load_events(out1)) > 0 and len(last["bonds"]) > 20
    second = specs.resolve(CFG, "ch8_two_stage", "s1", "smoke")
    second["run"].update(steps=300, snapshot_every=100)
    state = out1 / "snapshots" / f"snap_{meta1['steps']:09d}.npz"
    out2, meta2 = run_tiny(second, tmp_path, "stage2", packing=state)
    snaps = load_snapshots(out2)
    s0 = snaps[0]
    assert np.allclose(s0["pos"][:, :2], last["pos"][:, :2], atol=1e-12)
    assert np.array_equal(s0["tag"] == 1, last["tag"] == 1)
    assert (s0["tag"] == ch8.ROW_TAG).sum() >= 4
    made = {tuple(sorted(p)) for p in snaps[1]["bonds"].tolist()}
    want = {tuple(sorted(p)) for p in last["bonds"].tolist()}
    ev = load_events(out2)
    assert made | {tuple(sorted(p)) for p in ev[["id1", "id2"]].to_numpy().tolist()} == want
    assert (ev["step"] <= 1).sum() == 0  # nothing breaks at the (re)bonding step
