"""Ch. 6.3 plan (workflow.sph_pure_shear_plan): the bulk modulus follows the largest
stress in the block, and the quick/paper grids stay limited by the viscous time step."""

from __future__ import annotations

import pytest

from scenes.ch6_3 import sph_pure_shear_plan
from workflow import specs


def _spec(variant, preset="quick"):
    config = specs.load_config()
    return specs.resolve(config, "ch6_pure_shear", variant, preset)


def test_bulk_modulus_from_largest_stress():
    s = _spec("mu1000_s40")  # mean stress 1000 Pa, sigma_diff 40 Pa
    p = sph_pure_shear_plan(s)
    k = s["fluid"]["bulk_over_stress"]
    assert p["bulk_modulus"] == k * (1000.0 + 20.0)
    assert abs(p["rho"] * p["c0"] ** 2 - p["bulk_modulus"]) < 1e-9 * p["bulk_modulus"]
    # sigma_diff dominates when the mean stress is small
    s["loading"]["mean_stress"] = 10.0
    assert sph_pure_shear_plan(s)["bulk_modulus"] == k * 40.0


def test_grids_stay_viscous_limited():
    config = specs.load_config()
    scene = config["scenes"]["ch6_pure_shear"]
    for preset in ("quick", "paper"):
        for variant in scene["variants"]:
            p = sph_pure_shear_plan(_spec(variant, preset))
            assert p["dt_criterion"] == "viscous", (preset, variant)


def test_coupling_interval_plan_and_validation():
    s = _spec("mu1000_s100")
    assert s["fluid"]["coupling_interval"] == 4  # the quick preset's multi-rate scheme
    s["fluid"]["coupling_interval"] = 1
    p1 = sph_pure_shear_plan(s)
    assert p1["interval"] == 1 and p1["fluid_steps"] == p1["steps"]
    s["fluid"]["coupling_interval"] = 4
    p4 = sph_pure_shear_plan(s)
    # same fluid step; YADE steps 4 dt; enough intervals to reach t_end
    assert p4["dt"] == p1["dt"] and p4["dt_dem"] == 4 * p1["dt"]
    assert p4["steps"] == -(-p1["steps"] // 4) and p4["fluid_steps"] == 4 * p4["steps"]
    assert p4["steps"] * p4["dt_dem"] >= p4["t_end"]
    for bad in (0, 1.5):
        s["fluid"]["coupling_interval"] = bad
        with pytest.raises(specs.ConfigError, match="fluid.coupling_interval"):
            sph_pure_shear_plan(s)


def test_coupling_interval_schema_error_names_key():
    config = specs.load_config()
    config["scenes"]["ch6_pure_shear"]["base"]["fluid"]["coupling_interval"] = 0
    with pytest.raises(specs.ConfigError, match="fluid.coupling_interval = 0") as e:
        specs.validate_config(config)  # the schema names the key and the allowed range
    assert ">= 1" in str(e.value)
