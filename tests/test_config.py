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


def test_flat_run_dirs_move_under_their_preset(tmp_path):
    """Runs of the layout before the preset was in the path (results/runs/<scene>/<variant>/)
    move to results/runs/<preset>/<scene>/<variant>/ with their files; a run whose target
    exists stays, and so does one without a readable spec."""
    import json

    runs = tmp_path / "results/runs"
    flat = (("a", "v1", "quick"), ("a", "v2", "smoke"), ("b", "v1", "quick"))
    for scene, variant, preset in flat:
        d = runs / scene / variant
        d.mkdir(parents=True)
        (d / "spec.json").write_text(json.dumps({"preset": preset}))
        (d / "meta.json").write_text(f'{{"status": "completed", "who": "{scene}/{variant}"}}')
    (runs / "quick/b/v1").mkdir(parents=True)  # already there: b/v1 must not overwrite it
    (runs / "c/v1").mkdir(parents=True)
    (runs / "c/v1/spec.json").write_text("not json")
    moved = specs.migrate_flat_runs(tmp_path)
    assert sorted(moved) == ["results/runs/a/v1 -> results/runs/quick/a/v1",
                             "results/runs/a/v2 -> results/runs/smoke/a/v2"]
    assert json.loads((runs / "quick/a/v1/meta.json").read_text())["who"] == "a/v1"
    assert json.loads((runs / "smoke/a/v2/meta.json").read_text())["who"] == "a/v2"
    assert not (runs / "a").exists()  # emptied scene directory removed
    assert (runs / "b/v1/meta.json").exists() and not (runs / "quick/b/v1/meta.json").exists()
    assert (runs / "c/v1/spec.json").exists()
    assert specs.migrate_flat_runs(tmp_path) == []  # a second call moves nothing
