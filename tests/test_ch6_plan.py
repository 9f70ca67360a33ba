"""Ch. 6.3 plan (workflow.specs.sph_pure_shear_plan): the bulk modulus follows the largest
stress in the block, and the quick/paper grids stay limited by the viscous time step."""

from __future__ import annotations

import specs
import yaml
from conftest import ROOT


def _spec(variant, preset="quick"):
    config = yaml.safe_load((ROOT / "config.yaml").read_text())
    return specs.resolve(config, "ch6_pure_shear", variant, preset)


def test_bulk_modulus_from_largest_stress():
    s = _spec("mu1000_s40")  # mean stress 1000 Pa, sigma_diff 40 Pa
    p = specs.sph_pure_shear_plan(s)
    k = s["fluid"]["bulk_over_stress"]
    assert p["bulk_modulus"] == k * (1000.0 + 20.0)
    assert abs(p["rho"] * p["c0"] ** 2 - p["bulk_modulus"]) < 1e-9 * p["bulk_modulus"]
    # sigma_diff dominates when the mean stress is small
    s["loading"]["mean_stress"] = 10.0
    assert specs.sph_pure_shear_plan(s)["bulk_modulus"] == k * 40.0


def test_grids_stay_viscous_limited():
    config = yaml.safe_load((ROOT / "config.yaml").read_text())
    scene = config["scenes"]["ch6_pure_shear"]
    for preset in ("quick", "paper"):
        for variant in scene["variants"]:
            p = specs.sph_pure_shear_plan(_spec(variant, preset))
            assert p["dt_criterion"] == "viscous", (preset, variant)
