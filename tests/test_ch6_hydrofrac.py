"""The ch. 6.5 hydraulic-fracturing scene (scenes/ch6_5.py) at smoke size through the one
runner: the plan (who sub-cycles, refusal over budget, config errors) and the physics checks
of issue 14 item 5 on two runs: the pump against intact (unbreakable) rock and the default
breakable smoke case."""

from __future__ import annotations

import json
import math
import subprocess

import numpy as np
import pandas as pd
import pytest
from conftest import PY, ROOT, run_env

from scenes import ch6_5 as hf
from scenes import ch6_dem as cd
from scenes.ch6_3 import CoupledRefused
from scenes.registry import ConfigError
from workflow import specs


def smoke_spec(variant="mu0.5.s1", **over) -> dict:
    spec = specs.resolve(specs.load_config(), "ch6_hydrofrac", variant, "smoke")
    for k, v in over.items():
        blk, key = k.split(".")
        spec[blk][key] = v
    spec["run"]["steps"] = hf.hydrofrac_plan(spec)["steps"]
    return spec


def packing(spec, out):
    p = spec["packing"]
    subprocess.run([PY, "-m", "packing.make_packing", "--width", str(p["width"]), "--height",
                    str(p["height"]), "--r-min", str(p["r_min"]), "--r-max", str(p["r_max"]),
                    "--seed", str(spec["seed"]), "--out", str(out)], cwd=ROOT, env=run_env(),
                   check=True, capture_output=True, timeout=600)
    return out


def run(spec, pk, out):
    out.mkdir(parents=True, exist_ok=True)
    (out / "spec.json").write_text(json.dumps(spec))
    r = subprocess.run([PY, "-m", "scenes.run_scene", "--spec", str(out / "spec.json"),
                        "--packing", str(pk), "--out", str(out)], cwd=ROOT, env=run_env(),
                       capture_output=True, text=True, timeout=1200)
    return r


# ----------------------------------------------------------------------------- plan
def test_quintic_support_is_sph_plugins():
    from sph_plugin.kernels import support_radius

    assert cd.QUINTIC_SUPPORT * 1e-3 == pytest.approx(support_radius("quintic", 1e-3))


def test_plan_says_which_side_subcycles():
    base = smoke_spec()
    p = hf.hydrofrac_plan(base)
    assert p["dt_criterion"] == "cfl"  # thesis B = 1.013e5 Pa: c0 = 26.6 m/s
    assert p["c0"] == pytest.approx(math.sqrt(7 * 1.013e5 / 1000.0))
    # a soft, light rock: the DEM step is the larger, the fluid sub-cycles k steps per YADE step
    soft = smoke_spec(**{"material.stiffness": 5e4, "fluid.coupling_interval": 4,
                         "coupling.stiffness": 8e3})
    ps = hf.hydrofrac_plan(soft)
    assert ps["subcycling"] == "fluid" and ps["interval"] == 4 and ps["substeps"] == 1
    assert ps["dt_yade"] == pytest.approx(4 * ps["dt_fluid"])
    assert ps["fluid_steps"] == 4 * ps["steps"]
    # a stiff rock: YADE sub-cycles n steps per fluid step, n dt_yade = dt_fluid
    stiff = smoke_spec(**{"material.stiffness": 5e8})
    pd_ = hf.hydrofrac_plan(stiff)
    n = math.ceil(pd_["dt_fluid"] / pd_["dt_dem"])
    assert pd_["subcycling"] == "dem" and pd_["substeps"] == n > 1
    assert pd_["dt_yade"] * n == pytest.approx(pd_["dt_fluid"])


def test_plan_refuses_over_budget_with_the_number():
    spec = smoke_spec(**{"run.max_steps": 1000})
    plan = hf.hydrofrac_plan(spec)
    with pytest.raises(CoupledRefused, match=f"needs {plan['steps']} YADE steps"):
        cd.refuse_over_budget(plan, spec)


@pytest.mark.parametrize(("key", "value", "match"), [
    ("pump.notch_width", 0.0025, "pump.notch_width = 0.0025: must be a multiple"),
    ("run.checkpoint_every", 100, "run.checkpoint_every = 100"),
    ("material.bond_model", "esys_thesis", "material.bond_model = 'esys_thesis'"),
    ("pump.travel", 0.02, "pump.travel = 0.02 must be < pump.column_height"),
])
def test_bad_config_names_the_key(key, value, match):
    cfg = specs.load_config()
    blk, k = key.split(".")
    cfg["scenes"]["ch6_hydrofrac"]["presets"]["smoke"].setdefault(blk, {})[k] = value
    with pytest.raises(ConfigError, match=match):
        specs.resolve(cfg, "ch6_hydrofrac", "mu0.5.s1", "smoke")


# ----------------------------------------------------------------------------- runs
@pytest.fixture(scope="module")
def runs(tmp_path_factory):
    """Two smoke runs: ``intact`` (bonds that cannot break, YADE sub-cycling 2 steps per fluid
    step through material.dt_factor, 2 mm of travel: the rigid notch and column hold ~41 mm^2
    of fluid, 3 mm of travel sweeps 9 mm^2 and drove the density past the 10 % band at 2.1 mm)
    and ``default``."""
    d = tmp_path_factory.mktemp("hydrofrac")
    base = smoke_spec()
    pk = packing(base, d / "p.npz")
    intact = smoke_spec(**{"material.break_strain": 1.0, "material.dt_factor": 0.4,
                           "pump.travel": 0.002, "run.record_every": 20})
    out = {}
    for name, spec in (("intact", intact), ("default", base)):
        r = run(spec, pk, d / name)
        assert r.returncode == 0, r.stdout[-3000:] + r.stderr[-3000:]
        out[name] = (spec, d / name)
    return out


def load(run_dir):
    return (pd.read_csv(run_dir / "fluid.csv"), pd.read_csv(run_dir / "events.csv"),
            json.loads((run_dir / "meta.json").read_text()))


def test_newtons_third_law_fluid_solids_over_the_runs(runs):
    for name, (_, d) in runs.items():
        fl, _, meta = load(d)
        # sum of the impulses on the fluid, on its SPH borders, on the solids over the whole
        # run, against the sum of their magnitudes (measured ~1e-16)
        assert meta["impulse_residual_rel"] < 1e-12, name
        scale = float(fl["impulse_scale"].iloc[-1])
        # what YADE was handed (permanent force x its time) = what the fluid gave the solids
        assert np.abs(meta["handed_minus_solids"]).max() < 1e-12 * scale, name
        assert meta["coupled_bodies"] > 0


def test_no_fluid_particle_inside_a_disc(runs):
    for name, (_, d) in runs.items():
        fl, _, meta = load(d)
        assert (fl["n_inside_discs"] == 0).all() and meta["max_inside_discs"] == 0, name
        # the contact stiffness holds the fluid off the rock: overlap < 10 % of its radius
        assert meta["max_overlap_rel"] < 0.1, name


def primed_window(fl):
    """Records after the pump filled the notch's rough walls: notch pressure above 1 kPa."""
    return fl[fl["notch_pressure"].rolling(10).mean() > 1000.0]


def test_pump_against_intact_rock(runs):
    spec, d = runs["intact"]
    fl, ev, meta = load(d)
    assert meta["sph_plan"]["subcycling"] == "dem" and meta["sph_plan"]["substeps"] == 2
    assert len(ev) == 0  # nothing broke
    # no leak through intact bonded rock (no fluid beyond the notch walls or bottom) nor
    # through the pump (above the piston, inside the column's borders)
    assert (fl["n_outside"] == 0).all() and (fl["n_escaped"] == 0).all()
    # fluid mass: the particle count and masses are those of the start, to the last bit
    f0 = np.load(d / "snapshots" / "fluid_000000000.npz")
    f1 = np.load(sorted((d / "snapshots").glob("fluid_*.npz"))[-1])
    assert (f0["kind"] == 0).sum() == (f1["kind"] == 0).sum() == meta["particles_sph"]
    # density within the guard band, never below rho0 (cavitation floor)
    assert fl["rho_max_rel"].max() < spec["fluid"]["density_band"]
    assert fl["rho_min_rel"].min() >= 0.0
    # the pump compresses: once primed, the fluid's volume shrinks and never by more than the
    # swept volume (the container only grows under pressure)
    w = primed_window(fl)
    assert len(w) > 20
    dv_fluid = w["fluid_volume"].iloc[-1] - w["fluid_volume"].iloc[0]
    dv_swept = w["swept_volume"].iloc[-1] - w["swept_volume"].iloc[0]
    assert 0.0 < -dv_fluid <= dv_swept


@pytest.mark.xfail(strict=True, reason="not reproduced at smoke (docs/results/ch6_5.md): the "
                   "notch is 1-3 fluid particles wide between rough rock, its fluid keeps "
                   "spreading into the walls' pockets: after priming -dV_fluid / dV_swept = 0.18 "
                   "and the notch pressure is 1.27 x the pump's (6.0 vs 4.8 kPa; seed 1, "
                   "2 mm travel; 0.04-0.25 and 1.2-2.7 x over earlier smoke settings)")
def test_pump_volume_and_notch_pressure_within_2_percent(runs):
    _, d = runs["intact"]
    fl, _, _ = load(d)
    w = primed_window(fl)
    dv_fluid = w["fluid_volume"].iloc[-1] - w["fluid_volume"].iloc[0]
    dv_swept = w["swept_volume"].iloc[-1] - w["swept_volume"].iloc[0]
    assert -dv_fluid / dv_swept == pytest.approx(1.0, abs=0.05)
    assert w["notch_pressure"].mean() == pytest.approx(w["pump_pressure"].mean(), rel=0.02)


def test_default_smoke_fractures_from_the_notch(runs):
    from analysis import hydrofrac as ha

    spec, d = runs["default"]
    fl, ev, meta = load(d)
    g = meta["sph_plan"]["geometry"]
    assert len(ev) > 0
    crack = ha.crack_events(ev, g["xc"], 0.5 * g["notch_width"], g["tip0"],
                            2.5 * spec["packing"]["r_max"])
    assert len(crack) > 0
    tips = ha.tip_series(crack, g["tip0"], meta["dt"], steps=fl["step"])
    assert tips["tip_y"].iloc[-1] < g["tip0"]  # the crack grew below the notch bottom
    # fluid enters the rock only where bonds broke: not before the first break
    first_out = fl.loc[fl["n_outside"] > 0, "step"]
    if len(first_out):
        assert first_out.iloc[0] >= ev["step"].min()
