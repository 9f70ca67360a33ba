"""Pure-shear analysis on synthetic time series (no YADE)."""

from __future__ import annotations

import numpy as np
import pandas as pd
import pytest

from analysis.viscous import (
    calibration_rows,
    fit_viscosity,
    pure_shear_series,
    steady_state,
)


def synthetic_ts(rate, eta_app, p=0.02, w0=40.0, h0=40.0, n=200, dt=1.0, noise=0.0, seed=0):
    """Isochoric pure shear at true rate `rate`: sigma_yy = p, sigma_xx = p - eta_app rate."""
    rng = np.random.default_rng(seed)
    t = np.arange(n) * dt
    w = w0 * np.exp(rate * t)
    h = h0 * np.exp(-rate * t)
    sxx = p - eta_app * rate + noise * rng.normal(size=n)
    fx = sxx * h  # force on each side wall
    fy = p * w
    return pd.DataFrame({"step": np.arange(n), "time": t, "left_pos": -0.5 * w,
                         "right_pos": 0.5 * w, "left_force": -fx, "right_force": fx,
                         "bottom_pos": -0.5 * h, "top_pos": 0.5 * h, "bottom_force": -fy,
                         "top_force": fy})


def test_series_and_steady_state_recover_inputs():
    s = pure_shear_series(synthetic_ts(1e-3, 4.0))
    assert np.allclose(s["sigma_yy"], 0.02)
    assert np.allclose(s["sigma_diff"], 4e-3)
    ss = steady_state(s, (0.4, 1.0))
    assert ss["strain_rate"] == pytest.approx(1e-3, rel=1e-9)
    assert ss["strain_rate_y"] == pytest.approx(-1e-3, rel=1e-9)
    assert ss["sigma_diff"] == pytest.approx(4e-3, rel=1e-9)


def test_fit_recovers_slope_and_intercept_with_uncertainty():
    rates = np.array([1e-4, 2e-4, 4e-4, 8e-4])
    rng = np.random.default_rng(3)
    diff = 0.009 + 4.0 * rates + rng.normal(0, 2e-5, len(rates))
    f = fit_viscosity(rates, diff)
    assert f["slope"] == pytest.approx(4.0, abs=3 * f["slope_std"] + 1e-9)
    assert f["intercept"] == pytest.approx(0.009, abs=3 * f["intercept_std"] + 1e-12)
    assert 0 < f["slope_std"] < 0.5
    assert f["eta_newtonian"] == pytest.approx(f["slope"] / 4)


def test_calibration_rows_mean_and_std_over_seeds():
    rows = []
    for seed, eta in ((1, 3.0), (2, 4.0), (3, 5.0)):
        for r in (1e-4, 2e-4, 4e-4):
            ss = steady_state(pure_shear_series(synthetic_ts(r, eta)), (0.4, 1.0))
            rows.append({"scene": "v", "seed": seed, "preset": "smoke", "n_particles": 100,
                         "wall_s": 1.0, "viscosity_micro": 0.1, "dash_half": False,
                         "confining_stress": 0.02, **ss})
    table, fits = calibration_rows(pd.DataFrame(rows))
    mv = table[table["property"] == "macro_viscosity"].iloc[0]
    assert mv["value"] == pytest.approx(4.0, rel=1e-6)
    assert mv["std"] == pytest.approx(1.0, rel=1e-6)
    assert mv["n_runs"] == 9 and mv["thesis_value"] == 4.03
    assert set(table.columns) >= {"material", "property", "value", "std", "n_runs",
                                  "thesis_value"}


def test_mohr_coulomb_fit_recovers_envelope():
    from analysis.bonded import mohr_coulomb_fit

    phi, c = np.radians(24.0), 0.01
    n = (1 + np.sin(phi)) / (1 - np.sin(phi))
    s3 = np.array([0.0, 0.005, 0.01, 0.02])
    s1 = 2 * c * np.sqrt(n) + n * s3
    f = mohr_coulomb_fit(s3, s1)
    assert f["phi_deg"] == pytest.approx(24.0, abs=1e-9)
    assert f["cohesion"] == pytest.approx(0.01, rel=1e-9)
    noisy = s1 + np.array([1e-4, -1e-4, 1e-4, -1e-4])
    g = mohr_coulomb_fit(s3, noisy)
    assert abs(g["phi_deg"] - 24.0) < 3 * g["phi_deg_std"] + 1e-9
    assert g["phi_deg_std"] > 0 and g["cohesion_std"] > 0


def test_bonded_curves_signs():
    from analysis.bonded import biaxial_curve, peak, tension_curve

    t = np.linspace(0, 1, 50)
    h = 20 * (1 - 0.01 * t)
    s1 = 0.05 * np.sin(np.pi * t)  # peak at t = 0.5
    ts = pd.DataFrame({"step": np.arange(50), "time": t, "left_pos": 0.0, "right_pos": 10.0,
                       "left_force": -0.01 * h, "right_force": 0.01 * h, "bottom_pos": 0.0,
                       "top_pos": h, "bottom_force": -s1 * 10, "top_force": s1 * 10,
                       "n_broken": 0, "top_row_fy": -s1 * 10, "bottom_row_fy": s1 * 10})
    b = peak(biaxial_curve(ts))
    assert b["peak_reached"]
    assert b["peak_stress"] == pytest.approx(s1.max())
    assert b["sigma_3_at_peak"] == pytest.approx(0.01)
    tc = tension_curve(ts, 10.0)
    assert tc["stress"].max() == pytest.approx(s1.max())


def test_resolution_rows_per_width_mean_std_and_wall_time():
    """Per sample width: MC fit per seed, mean/std over seeds, wall time per run."""
    from analysis.bonded import resolution_rows

    rows_t, rows_b = [], []
    for w, ucs in ((10.0, 0.10), (20.0, 0.12)):
        for seed, d in ((1, -0.01), (2, 0.0), (3, 0.01)):
            base = {"preset": "quick", "seed": seed, "cohesion_micro": 0.01, "width": w,
                    "n_particles": int(w * w * 1.8), "wall_s": w}
            rows_t.append({**base, "scene": "t", "peak_stress": 0.02 + d, "young_modulus": 1.5})
            for s3 in (0.0, 0.01, 0.02):
                rows_b.append({**base, "scene": "b", "confining_stress": s3,
                               "sigma_3_at_peak": s3, "peak_stress": ucs + d + 3.0 * s3,
                               "young_modulus": 2.7, "peak_reached": True})
    r = resolution_rows(pd.DataFrame(rows_t), pd.DataFrame(rows_b))
    assert sorted(r["width"].unique()) == [10.0, 20.0]
    ucs = r[r["property"] == "ucs"].set_index("width")
    assert ucs.loc[10.0, "value"] == pytest.approx(0.10)
    assert ucs.loc[20.0, "value"] == pytest.approx(0.12)
    assert ucs.loc[20.0, "std"] == pytest.approx(0.01)
    assert (ucs["n_seeds"] == 3).all()
    phi = r[r["property"] == "friction_angle_deg"]
    assert phi["value"].to_numpy() == pytest.approx([30.0, 30.0])  # N = 3 -> phi = 30 deg
    assert ucs.loc[20.0, "wall_s_per_run_mean"] == pytest.approx(20.0)
    assert ucs.loc[20.0, "n_runs_total"] == 12


def test_viscous_resolution_rows_per_width_and_seed():
    """Per width: per-seed slope with its fit error and wall time; mean/std over seeds."""
    from analysis.viscous import resolution_rows

    rows = []
    for w, base in ((20.0, 3.0), (40.0, 4.0)):
        for seed, d in ((1, -0.5), (2, 0.0), (3, 0.5)):
            for k, r in enumerate((1e-4, 2e-4, 4e-4, 8e-4)):
                ss = steady_state(pure_shear_series(synthetic_ts(r, base + d, w0=w, h0=w)),
                                  (0.4, 1.0))
                # a small non-linear wiggle so the fit has a finite error
                ss["sigma_diff"] += 1e-6 * (-1) ** k
                rows.append({"seed": seed, "preset": "quick", "n_particles": w * w,
                             "wall_s": w / 10, "viscosity_micro": 0.1, "dash_half": False,
                             "width": w, **ss})
    t = resolution_rows(pd.DataFrame(rows))
    mv = t[(t["property"] == "macro_viscosity")]
    summary = mv[mv["seed"] == "all"].set_index("width")
    assert summary.loc[20.0, "value"] == pytest.approx(3.0, rel=1e-3)
    assert summary.loc[40.0, "value"] == pytest.approx(4.0, rel=1e-3)
    assert summary.loc[40.0, "std"] == pytest.approx(0.5, rel=1e-2)
    assert summary.loc[40.0, "n_seeds"] == 3 and summary.loc[40.0, "n_runs"] == 12
    assert summary.loc[40.0, "wall_s_per_run_mean"] == pytest.approx(4.0)
    assert summary.loc[40.0, "thesis_value"] == 4.03
    seeds = mv[(mv["seed"] != "all") & (mv["width"] == 40.0)].set_index("seed")
    assert seeds.loc["3", "value"] == pytest.approx(4.5, rel=1e-3)
    assert 0 < seeds.loc["3", "fit_se"] < 0.05


def test_rolling_resistance_config_is_validated():
    """A wrong material.rolling_resistance is refused before any run, naming the key and the
    allowed values."""
    import copy
    import sys

    from conftest import ROOT

    sys.path.insert(0, str(ROOT / "workflow"))
    from workflow import specs

    cfg = specs.load_config()
    specs.validate_config(cfg)
    assert specs.resolve(cfg, "bonded_rolling_biaxial", "seed1_s0", "quick")["material"][
        "rolling_resistance"] == "bonds_only"
    bad = copy.deepcopy(cfg)
    bad["scenes"]["bonded_rolling_biaxial"]["base"]["material"]["rolling_resistance"] = "bends"
    with pytest.raises(specs.ConfigError, match=r"rolling_resistance = 'bends'.*all_contacts"):
        specs.validate_config(bad)
