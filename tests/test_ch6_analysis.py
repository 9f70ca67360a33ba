"""Chapter 6.3 analysis (analysis/pure_shear.py) on synthetic data with known answers."""

from __future__ import annotations

import numpy as np
import pandas as pd
import pytest

from analysis.pure_shear import (
    linear_fit,
    run_summary,
    steady_rate,
    trend,
    viscosity_from_runs,
    viscosity_table,
    wall_strains,
)


def synthetic_series(mu=1000.0, sd=100.0, mean=500.0, depth=0.01, n=400, t_end=2.0,
                     t_compact=0.3):
    """Walls of an incompressible pure shear at sigma_diff = 2 mu d(eps_xx - eps_yy)/dt after
    an exponential compaction transient of the top/bottom walls."""
    t = np.linspace(0.0, t_end, n)
    rate = sd / (4.0 * mu)  # |d eps_yy / dt|
    eyy = -rate * t - 0.002 * (1.0 - np.exp(-t / t_compact * 5))
    exx = rate * t
    lx, ly = 0.1 * np.exp(exx), 0.1 * np.exp(eyy)
    syy, sxx = mean + sd / 2, mean - sd / 2
    return pd.DataFrame({
        "time": t, "left_pos": -lx / 2, "right_pos": lx / 2, "bottom_pos": -ly / 2,
        "top_pos": ly / 2, "top_force": syy * lx * depth, "bottom_force": -syy * lx * depth,
        "right_force": sxx * ly * depth, "left_force": -sxx * ly * depth,
    })


def test_linear_fit_exact_and_noisy():
    x = np.arange(10.0)
    f = linear_fit(x, 3.0 + 2.0 * x)
    assert f["slope"] == pytest.approx(2.0) and f["intercept"] == pytest.approx(3.0)
    assert f["r2"] == pytest.approx(1.0) and f["slope_se"] == pytest.approx(0.0, abs=1e-12)
    rng = np.random.default_rng(1)
    y = 2.0 * x + rng.normal(0, 0.1, x.size)
    g = linear_fit(x, y)
    assert abs(g["slope"] - 2.0) < 3 * g["slope_se"] and 0.99 < g["r2"] < 1.0


def test_wall_strains_definition_and_stresses():
    s = wall_strains(synthetic_series(), 0.01)
    assert s["eps_xx"].iloc[0] == 0.0 and s["eps_yy"].iloc[-1] < 0.0
    np.testing.assert_allclose(s["eps"], s["eps_xx"] - s["eps_yy"])
    np.testing.assert_allclose(s["sigma_diff"].iloc[1:], 100.0)
    np.testing.assert_allclose(s["sigma_mean"].iloc[1:], 500.0)


def test_steady_rate_after_compaction():
    ts = synthetic_series(mu=1000.0, sd=100.0)
    s = wall_strains(ts, 0.01)
    r = steady_rate(s["time"], s["eps"], 1.0)
    assert r["rate"] == pytest.approx(100.0 / 2000.0, rel=1e-6) and r["r2"] > 0.999999
    # including the compaction transient biases the rate
    early = steady_rate(s["time"], s["eps"], 0.0)
    assert abs(early["rate"] / r["rate"] - 1.0) > 1e-3


def test_run_summary_recovers_viscosity_and_incompressibility():
    s = run_summary(synthetic_series(mu=2000.0, sd=200.0, mean=700.0), 0.01)
    assert 200.0 / (2.0 * s["rate"]) == pytest.approx(2000.0, rel=1e-6)
    assert s["rate_vol"] == pytest.approx(0.0, abs=1e-9)
    assert s["sigma_mean"] == pytest.approx(700.0) and s["sigma_diff_measured"] == \
        pytest.approx(200.0)


def test_viscosity_fit_plane_strain_factor():
    rate = np.array([0.02, 0.05, 0.1, 0.15])
    v = viscosity_from_runs(2.0 * 1500.0 * rate, rate)
    assert v["viscosity"] == pytest.approx(1500.0) and v["r2"] == pytest.approx(1.0)
    assert v["intercept"] == pytest.approx(0.0, abs=1e-9)
    # with the eps_yy rate the factor is 4
    assert viscosity_from_runs(4.0 * 1500.0 * rate, rate, factor=4.0)["viscosity"] == \
        pytest.approx(1500.0)


def test_trend_detects_slope_and_accepts_flat():
    x = np.linspace(400, 1000, 6)
    rng = np.random.default_rng(2)
    flat = trend(x, 1000.0 + rng.normal(0, 5.0, x.size))
    assert flat["consistent_with_zero"]
    sloped = trend(x, 1000.0 + 0.5 * x + rng.normal(0, 5.0, x.size))
    assert not sloped["consistent_with_zero"] and sloped["slope"] == pytest.approx(0.5, abs=0.1)


def test_viscosity_table_targets():
    rows = []
    for mu in (500.0, 1000.0):
        for sd, mean in ((40.0, 900.0), (100.0, 400.0), (200.0, 700.0), (300.0, 600.0)):
            rows.append({"viscosity_applied": mu, "sigma_diff": sd, "sigma_mean": mean,
                         "rate": sd / (2.0 * mu * (0.9 if mu == 1000.0 else 1.0))})
    tab = viscosity_table(pd.DataFrame(rows)).set_index("viscosity_applied")
    assert tab.loc[500.0, "ratio"] == pytest.approx(1.0) and tab.loc[500.0, "pass_ratio"]
    assert tab.loc[1000.0, "ratio"] == pytest.approx(0.9) and not tab.loc[1000.0, "pass_ratio"]
    assert (tab["r2"] > 0.999).all() and (tab["n_runs"] == 4).all()
    assert tab["mean_stress_slope"].abs().max() < 1e-9
