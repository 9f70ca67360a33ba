"""analysis.mohr: stresses from known wall forces, circles, envelope contact and mode."""

import numpy as np
import pandas as pd
import pytest

from analysis.mohr import (
    MohrCoulomb,
    circle_points,
    envelope_from_row,
    failure_check,
    mohr_circle,
    principal_stresses,
    sigma3_at_failure,
    stresses_from_timeseries,
    wall_stresses,
)

ENV = MohrCoulomb(cohesion=1.0, phi_deg=30.0, tensile=0.5)


def test_wall_stresses_compression_positive():
    sxx, syy = wall_stresses(f_left=-10.0, f_right=10.0, f_bottom=-30.0, f_top=30.0,
                             width=10.0, height=5.0)
    assert (sxx, syy) == (pytest.approx(2.0), pytest.approx(3.0))
    s1, s3, th = principal_stresses(sxx, syy)
    assert (s1, s3, th) == (pytest.approx(3.0), pytest.approx(2.0), pytest.approx(90.0))
    c, r = mohr_circle(s1, s3)
    assert (c, r) == (pytest.approx(2.5), pytest.approx(0.5))


def test_principal_stresses_with_shear():
    s1, s3, th = principal_stresses(3.0, 1.0, 1.0)
    assert s1 == pytest.approx(2 + np.sqrt(2)) and s3 == pytest.approx(2 - np.sqrt(2))
    assert th == pytest.approx(22.5)


def test_timeseries_wrapper():
    ts = pd.DataFrame({"step": [0, 10], "time": [0.0, 1.0],
                       "left_pos": [0.0, -1.0], "right_pos": [10.0, 11.0],
                       "bottom_pos": [0.0, 0.5], "top_pos": [5.0, 4.5],
                       "left_force": [-10.0, -8.0], "right_force": [10.0, 8.0],
                       "bottom_force": [-30.0, -36.0], "top_force": [30.0, 36.0]})
    st = stresses_from_timeseries(ts)
    assert st["sxx"].to_numpy() == pytest.approx([2.0, 2.0])
    assert st["syy"].to_numpy() == pytest.approx([3.0, 3.0])
    assert st["s1"].to_numpy() == pytest.approx([3.0, 3.0])
    assert st["radius"].to_numpy() == pytest.approx([0.5, 0.5])


def test_envelope_and_cutoff():
    assert ENV.tau(0.0) == pytest.approx(1.0)
    assert ENV.tau(np.sqrt(3.0)) == pytest.approx(2.0)
    assert np.isnan(ENV.tau(-0.6))
    row = pd.Series({"cohesion": 1.0, "phi_deg": 30.0, "tensile": 0.5})
    assert envelope_from_row(row) == ENV


def test_failure_modes():
    # low mean stress: the cut-off is reached first -> tensile
    t = failure_check(0.0, 1.0, ENV)
    assert t["fails"] and t["mode"] == "tensile"
    assert t["tensile_margin"] == pytest.approx(-0.5)
    # high mean stress, below the line: safe, would fail in shear
    s = failure_check(5.0, 3.0, ENV)
    assert not s["fails"] and s["mode"] == "shear"
    assert s["shear_margin"] == pytest.approx(np.cos(np.radians(30)) + 2.5 - 3.0)
    assert failure_check(5.0, 3.5, ENV)["fails"]
    # the crossover centre (c cos phi - T) / (1 - sin phi)
    cx = (np.cos(np.radians(30)) - 0.5) / 0.5
    assert failure_check(cx - 1e-6, 0.1, ENV)["mode"] == "tensile"
    assert failure_check(cx + 1e-6, 0.1, ENV)["mode"] == "shear"


def test_critical_circle_is_tangent_to_the_line():
    s3, mode = sigma3_at_failure(10.0, ENV)
    assert mode == "shear"
    assert s3 == pytest.approx((10 * 0.5 - 2 * np.cos(np.radians(30))) / 1.5)
    c, r = mohr_circle(10.0, s3)
    chk = failure_check(c, r, ENV)
    assert chk["shear_margin"] == pytest.approx(0.0, abs=1e-12) and chk["fails"]
    sig, tau = circle_points(c, r, 20001)
    gap = ENV.tau(sig) - tau
    assert np.nanmin(gap) == pytest.approx(0.0, abs=1e-6)  # touches, never crosses
    s3, mode = sigma3_at_failure(0.5, ENV)
    assert (s3, mode) == (pytest.approx(-0.5), "tensile")
