"""The config schema rejects each kind of bad value with a message naming key and range."""

from __future__ import annotations

import copy
import subprocess

import pytest
import yaml
from conftest import PY, ROOT

from workflow import specs

CFG = specs.load_config()


def bad(mutate):
    cfg = copy.deepcopy(CFG)
    mutate(cfg)
    with pytest.raises(specs.ConfigError) as exc:
        specs.validate_config(cfg)
    return str(exc.value)


def base(cfg):
    return cfg["scenes"]["bonded_compression"]["base"]


def test_shipped_config_is_valid():
    specs.validate_config(CFG)


def test_negative_viscosity_names_key_and_range():
    msg = bad(lambda c: base(c)["material"].update(viscosity=-1.0))
    assert "scenes.bonded_compression.base.material.viscosity = -1.0" in msg
    assert ">= 0" in msg


def test_dip_outside_range():
    msg = bad(lambda c: base(c).update(geometry={"dip": 90}))
    assert "geometry.dip = 90" in msg and "< 90" in msg
    msg = bad(lambda c: base(c).update(geometry={"dip": -5}))
    assert "geometry.dip = -5" in msg and ">= 0" in msg


def test_zero_particles():
    msg = bad(lambda c: base(c)["packing"].update(n_particles=0))
    assert "packing.n_particles = 0" in msg and ">= 1" in msg
    # a packing too small to hold particles is refused at resolution, before any job
    msg = bad(lambda c: base(c)["packing"].update(width=1.0, height=1.0))
    assert "packing.width and height must be >= 4 r_max" in msg


def test_unknown_key_and_wrong_type():
    msg = bad(lambda c: base(c)["run"].update(stepz=10))
    assert "scenes.bonded_compression.base.run" in msg and "'stepz' was unexpected" in msg
    msg = bad(lambda c: base(c)["run"].update(steps="many"))
    assert "run.steps = 'many'" in msg and "integer" in msg
    msg = bad(lambda c: c.update(preset="fast"))
    assert "preset = 'fast'" in msg and "smoke" in msg


def test_inconsistent_values_refused():
    msg = bad(lambda c: base(c)["loading"].update(t0=500, t1=100))
    assert "loading.t1 = 100 must be >= loading.t0 = 500" in msg
    msg = bad(lambda c: base(c)["run"].update(steps=10**7))
    assert "exceeds run.max_steps" in msg


def test_preset_and_variant_merge():
    s = specs.resolve(CFG, "bonded_compression", "c0.02", "smoke")
    assert s["material"]["cohesion"] == 0.02  # variant wins
    assert (
        s["run"]["steps"] == CFG["scenes"]["bonded_compression"]["presets"]["smoke"]["run"]["steps"]
    )
    assert (
        s["material"]["young"] == CFG["scenes"]["bonded_compression"]["base"]["material"]["young"]
    )


def test_snakemake_stops_before_any_job(tmp_path):
    cfg = copy.deepcopy(CFG)
    base(cfg)["material"]["viscosity"] = -3.0
    p = tmp_path / "bad.yaml"
    p.write_text(yaml.safe_dump(cfg))
    r = subprocess.run(
        [
            PY,
            "-m",
            "snakemake",
            "-n",
            "-s",
            str(ROOT / "Snakefile"),
            "--configfile",
            str(p),
            "--directory",
            str(tmp_path),
        ],
        capture_output=True,
        text=True,
        timeout=120,
    )
    assert r.returncode != 0
    assert "material.viscosity = -3.0" in (r.stdout + r.stderr)
    assert not (tmp_path / "results").exists()


def test_grid_names_and_specs():
    """A grid expands to the product of its axes, last axis fastest, with readable names; a
    list key moves several spec keys together; preset_values replace an axis at a preset."""
    grid = {"name": "w{w}.r{rate}.s{seed}",
            "axes": {"w": {"key": ["packing.width", "packing.height"], "values": [[20.0, 40.0]]},
                     "seed": {"key": "seed", "values": [1, 2]},
                     "rate": {"key": "loading.strain_rate", "values": [1.0e-4, 2.5e-4]}},
            "preset_values": {"paper": {"seed": [3]}}}
    got = specs.expand_grid(grid, "quick", "g")
    assert list(got) == ["w20.r1.0e-4.s1", "w20.r2.5e-4.s1", "w20.r1.0e-4.s2", "w20.r2.5e-4.s2"]
    assert got["w20.r2.5e-4.s2"] == {"packing": {"width": 20.0, "height": 40.0}, "seed": 2,
                                      "loading": {"strain_rate": 2.5e-4}}
    assert list(specs.expand_grid(grid, "paper", "g")) == ["w20.r1.0e-4.s3", "w20.r2.5e-4.s3"]
    assert specs.expand_grid({**grid, "presets": ["paper"]}, "quick", "g") == {}
    assert [specs.format_value(v) for v in (0.0, 0.005, 0.015, 10.0, 3, 6.25e-5, "open")] == \
        ["0", "0.005", "0.015", "10", "3", "6.25e-5", "open"]


def test_grid_name_must_hold_every_axis():
    grid = {"name": "s{seed}", "axes": {"seed": {"key": "seed", "values": [1, 2]},
                                        "c": {"key": "material.cohesion", "values": [0.1, 0.2]}}}
    with pytest.raises(specs.ConfigError, match="both named"):
        specs.expand_grid(grid, "quick", "g")


def test_catalogue_names_unchanged():
    """The variant names the chapter rules read at quick (a sample of every grid form)."""
    assert specs.preset_variants(CFG, "viscous_calibration", "quick")[:2] == \
        ["r1.0e-4.s1", "r2.0e-4.s1"]
    assert "w28.r8.0e-4.s3" in specs.preset_variants(CFG, "viscous_calibration", "quick")
    assert specs.preset_variants(CFG, "bonded_calibration_tension", "quick") == \
        ["c0.01", "w20_seed2", "w20_seed3", "w14_seed1", "w14_seed2", "w14_seed3",
         "w10_seed1", "w10_seed2", "w10_seed3"]
    assert specs.preset_variants(CFG, "bonded_calibration_biaxial", "smoke") == \
        ["s0", "s0.0025", "s0.005", "s0.01"]
    # the previous material (bond_model brittle_beam), kept beside the chapters' esys_thesis
    assert specs.preset_variants(CFG, "bonded_brittle_beam_biaxial", "quick") == \
        [f"seed{k}_s{s}" for k in (1, 2, 3) for s in ("0", "0.01", "0.02")]
    for scene, model in (("bonded_calibration_biaxial", "esys_thesis"),
                         ("bonded_brittle_beam_biaxial", "brittle_beam"),
                         ("bonded_rolling_biaxial", "brittle_beam"),
                         ("ch7_cohesion", "esys_thesis")):
        variant = specs.preset_variants(CFG, scene, "quick")[0]
        assert specs.resolve(CFG, scene, variant, "quick")["material"]["bond_model"] == model
    assert specs.preset_variants(CFG, "ch7_ends", "quick") == \
        ["open", "round_welded", "square_welded", "open.s2", "round_welded.s2",
         "square_welded.s2", "open.s3", "round_welded.s3", "square_welded.s3"]


def test_family_list_comes_from_the_registry():
    from scenes.registry import families

    schema = specs.load_schema()
    assert schema["$defs"]["scene"]["properties"]["family"]["enum"] == sorted(families())
    cfg = copy.deepcopy(CFG)
    cfg["scenes"]["bonded_compression"]["family"] = "no_such_family"
    with pytest.raises(specs.ConfigError, match="no_such_family"):
        specs.validate_config(cfg)
