"""Chapter 8 (issue 13): the boudinage_shear family. Every ch8 scene resolves at every preset
(steps from the thesis's nt formula, the applied rates and the layer scaling, the two-stage runs
pointing at an existing first stage); bad keys are refused before any run; tiny runs through
the one runner: simple shear of the matrix (shear walls on their ramped targets, side walls
parallel to the sheared sample, bonded rows moving with their walls, markers tilting with
gamma), and a second stage continuing a first stage's run from its saved final state, step for
step as the first stage would have gone on with the new loading."""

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
    from workflow.scripts.ch8.inputs import FIDELITY, SCENES

    # the chapter's 12 scenes, plus the speed-accuracy levels (not the chapter's claims)
    assert len(SCENES) == 12 and sorted(CH8) == sorted(SCENES + FIDELITY)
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


def test_ch8_material_is_chapter_7s():
    """The layer's (and matrix's) material of every ch. 8 scene is ch. 7's base material
    (material_from), only the cohesion is the chapter's: a switch of ch. 7's bond model is
    followed; a bad material_from or a first stage that saves no state is refused by name."""
    ch7m = CFG["scenes"]["ch7_structure"]["base"]["material"]
    for preset in specs.PRESETS:
        for s in CH8:
            for v in specs.scene_variants(CFG, s, preset):
                m = specs.resolve(CFG, s, v, preset)["material"]
                for k, val in ch7m.items():
                    if k != "cohesion":
                        assert m[k] == val, (s, v, preset, k)
    cfg = copy.deepcopy(CFG)
    cfg["scenes"]["ch7_structure"]["base"]["material"].update(
        bond_model="esys_thesis", rolling_resistance="bonds_only")
    specs.validate_config(cfg)
    for s, v in (("ch8_layer", "d10.c0.005.s1"), ("ch8_two_stage", "s1"), ("ch8_jeffery", "R1")):
        m = specs.resolve(cfg, s, v, "smoke")["material"]
        assert m["bond_model"] == "esys_thesis" and m["rolling_resistance"] == "bonds_only"
    bad = copy.deepcopy(CFG)
    bad["scenes"]["ch8_layer"]["material_from"] = "ch7_nonexistent"
    with pytest.raises(specs.ConfigError, match="ch8_layer.material_from"):
        specs.validate_config(bad)
    bad = copy.deepcopy(CFG)
    bad["scenes"]["ch8_pure_stage"]["base"]["run"]["save_state"] = False
    with pytest.raises(specs.ConfigError, match="run.save_state"):
        specs.validate_config(bad)


def run_tiny(spec, tmp_path, name, packing=None, state=None):
    p = spec["packing"]
    if packing is None and state is None:
        packing = tmp_path / f"{name}_p.npz"
        subprocess.run([PY, str(ROOT / "packing/make_packing.py"), "--width", str(p["width"]),
                        "--height", str(p["height"]), "--r-min", str(p["r_min"]), "--r-max",
                        str(p["r_max"]), "--seed", str(spec["seed"]), "--out", str(packing)],
                       check=True, env=run_env(), capture_output=True, timeout=600)
    out = tmp_path / name
    out.mkdir()
    (out / "spec.json").write_text(json.dumps(spec))
    src = ["--state", str(state)] if state is not None else ["--packing", str(packing)]
    r = subprocess.run([PY, str(ROOT / "scenes/run_scene.py"), "--spec", str(out / "spec.json"),
                        *src, "--out", str(out)], cwd=ROOT, env=run_env(),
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


def _two_stage_specs(bond_model="brittle_beam"):
    """Smoke stage 1 (pure shear of a weak, unscaled layer: some bonds break) and its stage 2
    (simple shear), with the same material (the runner refuses a material change)."""
    first = specs.resolve(CFG, "ch8_pure_stage", "s1", "smoke")
    second = specs.resolve(CFG, "ch8_two_stage", "s1", "smoke")
    extra = ({"bond_model": "esys_thesis", "rolling_resistance": "bonds_only"}
             if bond_model == "esys_thesis" else {"bond_model": bond_model})
    for sp in (first, second):
        sp["material"].update(cohesion=0.002, layer_scale=1.0, **extra)
        sp["material"].pop("applied")
        ch8.derive(sp)
    first["run"].update(steps=1500, snapshot_every=500)
    second["run"].update(steps=12, snapshot_every=1, record_every=1)
    return first, second


@pytest.mark.yade
@pytest.mark.parametrize("bond_model", ["brittle_beam", "esys_thesis"])
def test_ch8_second_stage_continues_the_first_stages_run(tmp_path, bond_model):
    """Stage 2 loads stage 1's final state (O.save/O.load) and swaps in its own loading: its
    first steps equal, to round-off, stage 1 stepped on in memory with the new loading (no file
    in between: tests/ch8_cases.py), so nothing of the state is lost (bond prestress, contact
    history, velocities); its files count from 0; a bad state is refused with its cause."""
    first, second = _two_stage_specs(bond_model)
    assert first["run"]["save_state"] and not second["run"]["save_state"]
    out1, meta1 = run_tiny(first, tmp_path, "stage1")
    st = out1 / "snapshots" / "final_state.yade.gz"
    side = json.loads(st.with_name("final_state.json").read_text())
    assert side["step"] == meta1["steps"] == 1500 and side["iter"] == 1500
    last = load_snapshots(out1)[-1]
    assert last["step"] == 1500
    if bond_model == "brittle_beam":  # measured: 1500 steps break bonds (esys_thesis: not known)
        assert len(load_events(out1)) > 0
    out2, meta2 = run_tiny(second, tmp_path, "stage2", state=st)
    assert meta2["steps"] == 12 and meta2["continued_from"]["yade_step0"] == 1500
    snaps = load_snapshots(out2)
    assert [s["step"] for s in snaps] == list(range(13)) and snaps[0]["time"] == 0.0
    # stage 2 starts exactly where stage 1 ended: same positions, velocities, layer, bonds
    s0 = snaps[0]
    assert np.array_equal(s0["ids"], last["ids"])
    rows = s0["tag"] == ch8.ROW_TAG  # the new stage's rows: at rest with their walls
    assert np.array_equal(s0["pos"], last["pos"])
    assert np.array_equal(s0["vel"][~rows], last["vel"][~rows]) and not s0["vel"][rows].any()
    assert np.abs(last["vel"][~rows]).max() > 0
    assert np.array_equal(s0["tag"] == 1, last["tag"] == 1)
    assert rows.sum() >= 4 and (last["tag"] == ch8.ROW_TAG).sum() == 0
    assert {tuple(p) for p in s0["bonds"].tolist()} == {tuple(p) for p in last["bonds"].tolist()}
    ts = load_timeseries(out2)
    assert ts["step"].iloc[0] == 0 and ts["time"].iloc[0] == 0.0
    assert ts["n_bonds"].iloc[0] == len(last["bonds"])
    # the reference: stage 1 stepped on in memory, then the new loading, no file in between
    pk = tmp_path / "stage1_p.npz"
    (tmp_path / "first.json").write_text(json.dumps(first))
    (tmp_path / "second.json").write_text(json.dumps(second))
    r = subprocess.run([PY, str(ROOT / "tests/ch8_cases.py"), "continued",
                        str(tmp_path / "first.json"), str(tmp_path / "second.json"), str(pk),
                        str(tmp_path / "ref.npz")], cwd=ROOT, env=run_env(),
                       capture_output=True, text=True, timeout=1200)
    assert r.returncode == 0, r.stdout[-3000:] + r.stderr[-3000:]
    ref = np.load(tmp_path / "ref.npz")
    assert int(ref["step0"]) == 1500 and int(ref["n_active"]) == len(last["bonds"])
    # the bonds are prestressed at the switch (what re-making them at rest would lose)
    assert ref["bond_fn"].max() > 0
    for k in (1, 12):
        dpos = np.abs(snaps[k]["pos"][:, :2] - ref["pos"][k - 1]).max()
        dvel = np.abs(snaps[k]["vel"][:, :2] - ref["vel"][k - 1]).max()
        vscale = np.abs(ref["vel"][k - 1]).max()
        print(f"[continued] step {k}: max |dpos| {dpos:.3g}, max |dvel| {dvel:.3g} "
              f"(max |vel| {vscale:.3g})")
        assert dpos < 1e-9, (k, dpos)
        assert dvel < 1e-6 * vscale, (k, dvel, vscale)
    # the new loading ramps from the stage's own step 0 (t0 = 50: walls still at rest; with
    # YADE's step 1500 the ramp would be over and the walls at full speed)
    assert second["loading"]["t0"] > 12 and np.ptp(ts["top_shear_pos"]) == 0.0
    # a state missing or for another material is refused (exit 2) naming the cause
    bad = copy.deepcopy(second)
    bad["material"]["tan_phi"] = 0.5
    out3 = tmp_path / "stage2_bad"
    out3.mkdir()
    (out3 / "spec.json").write_text(json.dumps(bad))
    r = subprocess.run([PY, str(ROOT / "scenes/run_scene.py"), "--spec", str(out3 / "spec.json"),
                        "--state", str(st), "--out", str(out3)], cwd=ROOT, env=run_env(),
                       capture_output=True, text=True, timeout=600)
    assert r.returncode == 2 and "material differs" in (out3 / "FAILED.json").read_text()
