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
from conftest import PY, ROOT, run_env

from analysis.boudinage import run_summary
from analysis.run_io import load_events, load_snapshots, load_timeseries
from workflow import specs
from yade_scripts.timestep import scene_dt

CH7 = ["ch7_structure", "ch7_cohesion", "ch7_rotation", "ch7_ends", "ch7_elastic", "ch7_matrix",
       "ch7_double", "ch7_confining", "ch7_large", "ch7_fidelity"]


def config():
    return specs.load_config()


def test_ch7_scenes_resolve_every_preset():
    cfg = config()
    for s in CH7:
        assert specs.scene_definition(cfg, s)["family"] == "boudinage_pure_shear"
        for preset in ("smoke", "quick", "paper"):
            for v in specs.preset_variants(cfg, s, preset):
                spec = specs.resolve(cfg, s, v, preset)
                ld = spec["loading"]
                nt = 0.5 * (ld["t0"] + ld["t1"]) + ld["final_strain"] / (
                    ld["strain_rate"] * scene_dt(spec))
                assert spec["run"]["steps"] == int(np.ceil(nt))
    paper = specs.resolve(cfg, "ch7_structure", "c0.1_f0.01", "paper")
    assert paper["packing"]["width"] == 800 and paper["geometry"]["thickness"] == 20
    assert paper["material"]["density"] == 1.0


def test_ch7_schema_rejects_bad_dip():
    cfg = config()
    # a bad value in a grid is refused with its scene, variant and key named
    cfg["scenes"]["ch7_rotation"]["grids"][0]["axes"]["dip"] = {"key": "geometry.dip",
                                                                "values": [5.0, 95.0]}
    with pytest.raises(specs.ConfigError, match=r"ch7_rotation\.variants\.c0\.01_d95\.s1"
                                                 r"\.geometry\.dip = 95\.0"):
        specs.validate_config(cfg)


def test_ch7_matrix_keys_checked_before_any_run():
    cfg = config()
    cfg["scenes"]["ch7_double"]["presets"]["smoke"]["geometry"]["band_thickness"] = 1.0
    with pytest.raises(specs.ConfigError, match="band_thickness"):
        specs.validate_config(cfg)
    cfg = config()
    del cfg["scenes"]["ch7_elastic"]["base"]["material"]["matrix_cohesion"]
    with pytest.raises(specs.ConfigError, match="matrix_cohesion"):
        specs.validate_config(cfg)
    cfg = config()
    cfg["scenes"]["ch7_elastic"]["base"]["material"]["matrix"] = "plastic"
    with pytest.raises(specs.ConfigError, match="matrix"):
        specs.validate_config(cfg)


def test_trend_passes_only_beyond_two_standard_errors():
    from analysis.claims import resolved_sign, resolved_step, resolved_trend

    a, b = [1.0, 1.1, 0.9], [2.0, 2.1, 1.9]  # means 1 and 2, SE 0.0577 each
    assert resolved_trend([a, b]) == (True, "every step resolved (> 2 SE)")
    assert not resolved_trend([b, a])[0] and "reversed" in resolved_trend([b, a])[1]
    # a difference of 0.1 with SE 0.0816 combined: 1.2 SE, not resolved
    ok, note = resolved_trend([a, [1.1, 1.2, 1.0]])
    assert not ok and "not resolved" in note
    d, res = resolved_step(a, b)
    assert abs(d - 1.0) < 1e-12 and res
    # one run per group: no scatter estimate, never resolved
    assert resolved_step([1.0], [5.0]) == (4.0, False)
    # "never" (all NaN) above any finite group only with never_as_inf
    assert resolved_trend([a, [np.nan] * 3], never_as_inf=True)[0]
    assert not resolved_trend([a, [np.nan] * 3])[0]  # skipped: one group left
    assert resolved_sign([-1.0, -1.1, -0.9])[0] and not resolved_sign([-0.1, 0.2, -0.3])[0]


def tiny_spec():
    spec = specs.resolve(config(), "ch7_rotation", "c0.01_d10.s1", "smoke")
    spec["material"]["cohesion"] = 0.0005  # weak layer: it must fracture at 5 % extension
    spec["run"]["snapshot_every"] = 350
    return spec


def run_tiny(spec, tmp_path, name="run"):
    """Packing + one run through the runner; returns (run dir, meta)."""
    p = spec["packing"]
    pk = tmp_path / "p.npz"
    if not pk.exists():
        subprocess.run([PY, str(ROOT / "packing/make_packing.py"), "--width",
                        str(p["width"]), "--height", str(p["height"]), "--r-min",
                        str(p["r_min"]), "--r-max", str(p["r_max"]), "--seed",
                        str(spec["seed"]), "--out", str(pk)], check=True, env=run_env(),
                       capture_output=True, timeout=300)
    out = tmp_path / name
    out.mkdir()
    (out / "spec.json").write_text(json.dumps(spec))
    r = subprocess.run([PY, str(ROOT / "scenes/run_scene.py"), "--spec",
                        str(out / "spec.json"), "--packing", str(pk), "--out", str(out)],
                       cwd=ROOT, env=run_env(), capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, r.stdout[-2000:] + r.stderr[-2000:]
    return out, json.loads((out / "meta.json").read_text())


@pytest.mark.yade
def test_ch7_scene_runs_walls_follow_targets_and_layer_fractures(tmp_path):
    spec = tiny_spec()
    p = spec["packing"]
    out, meta = run_tiny(spec, tmp_path)
    assert meta["status"] == "completed" and meta["steps"] == spec["run"]["steps"]
    assert meta["dt"] == pytest.approx(scene_dt(spec))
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


def pair_tags(snap):
    tag = dict(zip(snap["ids"].tolist(), snap["tag"].tolist(), strict=True))
    return [tuple(sorted((tag[a], tag[b]))) for a, b in snap["bonds"]]


def check_soft_rows(out, snaps, ts, rmax):
    """Elastic-matrix discs within r_max of a side edge move with their wall along x (exactly)
    and slide freely along it."""
    first, last = snaps[0], snaps[-1]
    x0 = first["pos"][:, 0]
    el = first["tag"] == 2
    w0 = ts["right_pos"].iloc[0]
    end = ts[ts["step"] == last["step"]].iloc[0]
    for sel, wall in ((el & (x0 < rmax), "left"), (el & (x0 > w0 - rmax), "right")):
        assert sel.sum() >= 3
        dx = last["pos"][sel, 0] - x0[sel]
        assert dx == pytest.approx(np.full(sel.sum(), end[f"{wall}_pos"] - ts[f"{wall}_pos"]
                                           .iloc[0]), abs=1e-9)
        assert np.abs(last["pos"][sel, 1] - first["pos"][sel, 1]).max() > 1e-6


@pytest.mark.yade
def test_ch7_elastic_matrix_layer_bonds_get_the_layer_strength(tmp_path):
    """Elastic matrix: all discs bonded; interface bonds are matrix bonds; the layer-layer bonds
    get the layer's strength after the bonding step (LayerBonds). With a weak layer
    (C2 = 0.0005) in a strong matrix (C1 = 0.5) nearly all breaks are layer-layer; with the
    strengths swapped nearly none are (without LayerBonds both runs would be identical)."""
    base = specs.resolve(config(), "ch7_elastic", "c0.05.s1", "smoke")
    frac = {}
    for name, c_layer, c_matrix in (("weak", 0.0005, 0.5), ("strong", 0.5, 0.0005)):
        spec = json.loads(json.dumps(base))
        spec["material"].update(cohesion=c_layer, matrix_cohesion=c_matrix)
        out, meta = run_tiny(spec, tmp_path, name)
        assert meta["status"] == "completed"
        snaps = load_snapshots(out)
        ts = load_timeseries(out)
        pairs = set(pair_tags(snaps[1]))  # snapshot 0 is before the bonding step
        assert {(1, 1), (1, 2), (2, 2)} <= pairs and set(snaps[0]["tag"].tolist()) == {1, 2}
        ev = load_events(out)
        assert len(ev) >= 10
        tag = dict(zip(snaps[0]["ids"].tolist(), snaps[0]["tag"].tolist(), strict=True))
        frac[name] = float(np.mean([tag[a] == 1 and tag[b] == 1
                                    for a, b in zip(ev["id1"], ev["id2"], strict=True)]))
        check_soft_rows(out, snaps, ts, spec["packing"]["r_max"])
        if name == "weak":
            summary, *_ = run_summary(spec, ts, ev, snaps)
            assert summary["matrix"] == "elastic" and summary["n_broken"] >= 10
            assert np.isfinite(summary["first_fracture_strain"])
    assert frac["weak"] >= 0.9
    assert frac["strong"] <= 0.1


@pytest.mark.yade
def test_ch7_double_matrix_band_bonded_viscous_outside(tmp_path):
    """Double matrix: layer (1) inside a bonded elastic band (2) of band_thickness inside the
    quasi-viscous matrix (0): no bond touches a viscous disc, band discs lie within half the
    band thickness of the layer's centre line, the band's edge discs follow the side walls,
    and the viscous law ran (the YADE-side hook, or the numba stepper on the quasi-viscous discs
    with layer and band as its interface)."""
    spec = specs.resolve(config(), "ch7_double", "cm0.1_cl0.01", "smoke")
    out, meta = run_tiny(spec, tmp_path)
    snaps = load_snapshots(out)
    first = snaps[0]
    assert set(first["tag"].tolist()) == {0, 1, 2}
    if spec.get("matrix", {}).get("stepper") == "numba":
        st = meta["matrix_stepper"]
        assert st["matrix_discs"] == int((first["tag"] == 0).sum())
        assert st["band_discs"] == int((first["tag"] != 0).sum())
    else:
        assert meta["hook_seconds"].get("ViscousMatrixHook") is not None
    pairs = pair_tags(snaps[1])  # snapshot 0 is before the bonding step
    assert len(pairs) > 50 and all(0 not in p for p in pairs)
    w, h = spec["packing"]["width"], spec["packing"]["height"]
    a = np.radians(-spec["geometry"]["dip"])
    rel = first["pos"][:, :2] - (0.5 * w, 0.5 * h)
    dist = np.abs(-rel[:, 0] * np.sin(a) + rel[:, 1] * np.cos(a))
    band = spec["geometry"]["band_thickness"]
    assert dist[first["tag"] == 2].max() <= 0.5 * band + 1e-9
    assert dist[first["tag"] == 0].min() > 0.5 * band - 1e-9
    check_soft_rows(out, snaps, load_timeseries(out), spec["packing"]["r_max"])
