"""analysis.markers on synthetic disc fields deformed by a known homogeneous flow."""

import numpy as np
import pytest

from analysis.markers import expected_tilt_deg, line_angle, marker_angles, marker_sets


def field(n=4000, w=60.0, h=25.0, seed=2):
    rng = np.random.default_rng(seed)
    pos = np.column_stack([rng.uniform(0, w, n), rng.uniform(0, h, n)])
    return pos, rng.uniform(0.2, 1.0, n)


def test_marker_sets_pick_discs_on_the_lines():
    pos, rad = field()
    sets = marker_sets(pos, rad, 10.0, "vertical", 0.0, region=(5, 55, 0, 25))
    assert [x for x, _ in sets] == [10.0, 20.0, 30.0, 40.0, 50.0]
    for x, idx in sets:
        assert np.all(np.abs(pos[idx, 0] - x) <= rad[idx])
    hs = marker_sets(pos, rad, 5.0, "horizontal", 2.5)
    assert [y for y, _ in hs] == [2.5, 7.5, 12.5, 17.5, 22.5]
    with pytest.raises(ValueError):
        marker_sets(pos, rad, 5.0, "oblique")


@pytest.mark.parametrize("gamma", [0.2, 0.7, 1.5])
def test_simple_shear_tilts_vertical_markers_by_atan_gamma(gamma):
    """x' = x + gamma y: vertical lines tilt clockwise by atan(gamma) (35 deg at 0.7), the
    horizontal ones stay horizontal and straight."""
    pos, rad = field()
    new = pos.copy()
    new[:, 0] += gamma * pos[:, 1]
    v = marker_angles(pos, new, marker_sets(pos, rad, 10.0, "vertical"), "vertical")
    # the slope changes by gamma exactly; the discs scatter about the line by a radius, so a
    # marker starts with a small slope of its own (a fraction of a degree here)
    assert v["shear"].to_numpy() == pytest.approx(gamma, rel=1e-9)
    assert v["angle0_deg"].abs().max() < 1.0
    assert v["angle_deg"].to_numpy() == pytest.approx(expected_tilt_deg(gamma), abs=1.0)
    h = marker_angles(pos, new, marker_sets(pos, rad, 5.0, "horizontal", 2.5), "horizontal")
    # (their discs scatter across the line by a radius, so x' = x + gamma y shuffles them
    # along it slightly: a few tenths of a degree at most, the scatter unchanged)
    assert h["angle_deg"].abs().max() < 0.5
    assert h["rms"].to_numpy() == pytest.approx(h["rms0"].to_numpy(), rel=0.2)
    assert expected_tilt_deg(0.7) == pytest.approx(34.99, abs=0.01)


def test_sinistral_tilt_is_negative_and_bent_line_is_not_straight():
    y = np.linspace(0, 20, 41)
    ang, rms, dev = line_angle(np.column_stack([-0.5 * y, y]), "vertical")
    assert ang == pytest.approx(-np.degrees(np.arctan(0.5))) and rms < 1e-12
    # a horizontal marker bent into a parabola: angle 0 by symmetry, rms of the bend
    x = np.linspace(-10, 10, 201)
    ang, rms, dev = line_angle(np.column_stack([x, 0.01 * x**2]), "horizontal")
    assert abs(ang) < 1e-9
    assert dev == pytest.approx(2.0 / 3.0, rel=0.01)  # max |x^2/100 - mean| = 1 - 1/3
    assert 0.2 < rms < 0.4
