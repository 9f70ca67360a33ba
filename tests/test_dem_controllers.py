"""Boundary controllers in YADE: each follows its target within a stated tolerance."""

from __future__ import annotations

import math

import pytest
from test_dem_materials import run_case

from yade_scripts.controllers import DisplacementWall, ramp

pytestmark = pytest.mark.yade


def test_ramp_factor():
    assert ramp(0, 10, 20) == 0 and ramp(15, 10, 20) == 0.5 and ramp(25, 10, 20) == 1
    w = DisplacementWall("w", 0, 0, 2.0, 10, 20)
    assert w.target_velocity(15) == 1.0
    # ramp costs half its length: x(t1) = v dt (t1 - t0) / 2
    assert w.target_position(0.0, 20, 0.1) == pytest.approx(2.0 * 0.1 * 4.5)


@pytest.fixture(scope="module")
def walls():
    return run_case("walls")


def test_displacement_wall_follows_ramp(walls):
    assert walls["right_pos"] == pytest.approx(walls["right_target"], abs=1e-9)


def test_force_wall_applies_requested_force(walls):
    # free wall of mass 2: v = sum F dt / m exactly (no contacts)
    assert walls["force_wall_vel"] == pytest.approx(walls["force_wall_vel_expect"], rel=1e-9)
    # force + force_per_length * current length (length read before the last step: 1e-3)
    assert walls["requested_last"] == pytest.approx(walls["requested_expect"], rel=1e-3)


def test_bonded_row_moves_with_wall(walls):
    assert walls["bonded_disp"] == pytest.approx(walls["top_disp"], abs=1e-9)


def test_soft_row_slides_along_wall(walls):
    # the top wall moves along x (tangential for the soft row): the soft disc keeps its own
    # x velocity and its y follows the wall (which does not move in y)
    assert walls["soft_disp"][0] == pytest.approx(walls["soft_expect_x"], abs=1e-9)
    assert walls["soft_disp"][1] == pytest.approx(walls["top_disp"][1], abs=1e-12)


def test_rotating_side_wall_angle(walls):
    assert walls["rot_angle"] == pytest.approx(walls["rot_expect"], abs=1e-9)
    assert walls["rot_angle"] > 0.01
    assert math.isfinite(walls["rot_angle"])


@pytest.fixture(scope="module")
def shear():
    return run_case("shear_walls")


@pytest.mark.parametrize("mode", ["simple", "sub_simple"])
def test_shear_walls_follow_the_shear(shear, mode):
    r = shear[mode]
    assert r["top_x"] == pytest.approx(r["top_x_target"], abs=1e-12)
    assert r["bottom_x"] == pytest.approx(-r["top_x_target"], abs=1e-12)
    assert r["gamma"] == pytest.approx(r["gamma_expect"], rel=1e-9)
    # side walls parallel to the sheared sample: angle atan(2 shift / height0)
    for a in r["angles"]:
        assert a == pytest.approx(r["angle_expect"], abs=1e-12)
    # bonded rows move with their walls (along the shear exactly)
    for k in ("top", "bottom"):
        assert r["row_disp"][k][0] == pytest.approx(r["wall_disp"][k][0], abs=1e-12)


def test_simple_shear_keeps_the_height(shear):
    r = shear["simple"]
    for k in ("top", "bottom"):
        assert r["wall_disp"][k][1] == 0.0 and r["row_disp"][k][1] == 0.0


def test_sub_simple_shear_extends_and_confines(shear):
    r = shear["sub_simple"]
    # side walls move apart at strain_rate * width0 / 2 each, while they turn
    assert r["side_x"][1] == pytest.approx(r["side_x_target"], abs=1e-12)
    assert r["side_x"][0] == pytest.approx(-r["side_x_target"], abs=1e-12)
    # the force walls: requested force plus their bonded row's force, F = m a exactly
    assert r["top_row_force"] == pytest.approx(0.02, abs=1e-15)
    for k in ("top", "bottom"):
        assert r["wall_vy"][k] == pytest.approx(r["wall_vy_expect"][k], rel=1e-9)
        # the row follows the wall one step behind: at most dt x the wall's speed apart
        lag = abs(r["row_disp"][k][1] - r["wall_disp"][k][1])
        assert lag <= r["dt"] * abs(r["wall_vy"][k]) * (1 + 1e-9)
