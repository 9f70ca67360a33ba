"""The config schema rejects each kind of bad value with a message naming key and range."""

from __future__ import annotations

import copy
import subprocess

import pytest
import specs
import yaml
from conftest import PY, ROOT

CFG = yaml.safe_load((ROOT / "config.yaml").read_text())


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
