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
