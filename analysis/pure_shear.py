"""Chapter 6.3 pure-shear viscosity verification: strains, steady strain rates, viscosity fits.

Strain definition (stated, used everywhere): natural (logarithmic) strains from the wall
positions, ``eps_xx = ln(Lx / Lx0)`` (side walls, extension positive) and
``eps_yy = ln(Ly / Ly0)`` (top/bottom walls, shortening negative); the thesis's strain is
``eps = eps_xx - eps_yy``. For an incompressible Newtonian fluid in plane-strain pure shear
``sigma_1 - sigma_3 = 2 mu d(eps_xx - eps_yy)/dt = 4 mu |d eps_yy/dt|``, so the measured
viscosity is half the slope of sigma_diff against d(eps_xx - eps_yy)/dt.

Pure functions on arrays / DataFrames (no I/O).
"""

from __future__ import annotations

import math

import numpy as np
import pandas as pd

PLANE_STRAIN_FACTOR = 2.0  # sigma_diff = 2 mu d(eps_xx - eps_yy)/dt


def linear_fit(x, y) -> dict:
    """Least-squares line y = a + b x: slope b, intercept a, R^2, standard error of b."""
    x = np.asarray(x, dtype=float)
    y = np.asarray(y, dtype=float)
    n = x.size
    if n < 2:
        raise ValueError("a line needs at least two points")
    xm, ym = x.mean(), y.mean()
    sxx = float(((x - xm) ** 2).sum())
    if sxx == 0.0:
        raise ValueError("all x equal: no slope")
    b = float(((x - xm) * (y - ym)).sum() / sxx)
    a = float(ym - b * xm)
    res = y - (a + b * x)
    ss_res = float((res**2).sum())
    ss_tot = float(((y - ym) ** 2).sum())
    r2 = 1.0 - ss_res / ss_tot if ss_tot > 0 else 1.0
    se = math.sqrt(ss_res / (n - 2) / sxx) if n > 2 else float("nan")
    return {"slope": b, "intercept": a, "r2": r2, "slope_se": se, "n": n}


def wall_strains(ts: pd.DataFrame, depth: float) -> pd.DataFrame:
    """Lengths, natural strains and wall stresses from a run's time series.

    ``ts`` has ``time`` and ``<wall>_pos`` / ``<wall>_force`` for bottom, top, left, right
    (force of the fluid on the wall along its axis, N; ``depth`` [m] is the out-of-plane
    thickness). Stresses are compression positive [Pa]."""
    lx = ts["right_pos"] - ts["left_pos"]
    ly = ts["top_pos"] - ts["bottom_pos"]
    out = pd.DataFrame({"time": ts["time"], "lx": lx, "ly": ly})
    out["eps_xx"] = np.log(lx / lx.iloc[0])
    out["eps_yy"] = np.log(ly / ly.iloc[0])
    out["eps"] = out["eps_xx"] - out["eps_yy"]
    out["eps_vol"] = out["eps_xx"] + out["eps_yy"]
    out["sigma_yy"] = (ts["top_force"] - ts["bottom_force"]) / (2.0 * lx * depth)
    out["sigma_xx"] = (ts["right_force"] - ts["left_force"]) / (2.0 * ly * depth)
    out["sigma_diff"] = out["sigma_yy"] - out["sigma_xx"]
    out["sigma_mean"] = 0.5 * (out["sigma_yy"] + out["sigma_xx"])
    return out


def steady_rate(t, eps, t_start: float) -> dict:
    """Steady strain rate: linear fit of eps(t) for t >= t_start (after the compaction)."""
    t = np.asarray(t, dtype=float)
    eps = np.asarray(eps, dtype=float)
    sel = t >= t_start
    fit = linear_fit(t[sel], eps[sel])
    return {"rate": fit["slope"], "r2": fit["r2"], "rate_se": fit["slope_se"],
            "n": fit["n"], "t_start": float(t_start)}


def run_summary(ts: pd.DataFrame, depth: float, fit_from: float = 0.5) -> dict:
    """Steady-state numbers of one run: rates of eps, eps_yy and eps_vol over the last
    (1 - fit_from) of the run, mean wall stresses there, apparent viscosity."""
    s = wall_strains(ts, depth)
    t_start = fit_from * float(s["time"].iloc[-1])
    tail = s[s["time"] >= t_start]
    r = steady_rate(s["time"], s["eps"], t_start)
    r_yy = steady_rate(s["time"], s["eps_yy"], t_start)
    r_vol = steady_rate(s["time"], s["eps_vol"], t_start)
    sd = float(tail["sigma_diff"].mean())
    return {
        "rate": r["rate"], "rate_r2": r["r2"], "rate_yy": r_yy["rate"],
        "rate_vol": r_vol["rate"], "sigma_diff_measured": sd,
        "sigma_mean": float(tail["sigma_mean"].mean()),
        "sigma_yy": float(tail["sigma_yy"].mean()), "sigma_xx": float(tail["sigma_xx"].mean()),
        "eps_final": float(s["eps"].iloc[-1]), "eps_vol_final": float(s["eps_vol"].iloc[-1]),
        "t_start": t_start,
    }


def run_row(meta: dict, ts: pd.DataFrame) -> dict:
    """One run of the pure-shear family as a row of the runs table: its spec's loading and
    fluid, :func:`run_summary` of its time series, the run's apparent viscosity
    ``sigma_diff / (2 rate)`` [Pa s] and its cost (``meta.json``'s steps, wall_s, SPH plan)."""
    spec = meta["spec"]
    depth = spec["block"]["width"] / spec["block"]["nx"]
    s = run_summary(ts, depth)
    plan = meta["sph_plan"]
    return {"variant": spec["variant"], "viscosity_applied": spec["fluid"]["viscosity"],
            "sigma_diff": spec["loading"]["differential_stress"],
            "mean_stress_initial": spec["loading"]["mean_stress"], **s,
            "viscosity_run": spec["loading"]["differential_stress"]
            / (PLANE_STRAIN_FACTOR * s["rate"]),
            "coupling_interval": int(spec["fluid"].get("coupling_interval", 1)),
            "dt": meta["dt"], "steps": meta["steps"], "wall_s": meta["wall_s"],
            "density": plan["rho"], "c0": plan["c0"], "reynolds": plan["reynolds"],
            "dt_criterion": plan["dt_criterion"],
            "viscosity_model": spec["fluid"]["viscosity_model"]}


def viscosity_from_runs(sigma_diff, rate, factor: float = PLANE_STRAIN_FACTOR) -> dict:
    """Fit sigma_diff = a + factor mu rate over the runs of one viscosity: mu, its standard
    error, the intercept a [Pa] and R^2."""
    fit = linear_fit(rate, sigma_diff)
    return {"viscosity": fit["slope"] / factor, "viscosity_se": fit["slope_se"] / factor,
            "intercept": fit["intercept"], "r2": fit["r2"], "n": fit["n"]}


def trend(x, y) -> dict:
    """Slope of y against x with its standard error and whether it is consistent with zero
    (|slope| <= 2 standard errors; with two points, undefined)."""
    fit = linear_fit(x, y)
    se = fit["slope_se"]
    return {"slope": fit["slope"], "slope_se": se,
            "consistent_with_zero": bool(np.isfinite(se) and abs(fit["slope"]) <= 2.0 * se)}


def viscosity_table(runs: pd.DataFrame, r2_min: float = 0.99, tol: float = 0.05) -> pd.DataFrame:
    """One row per applied viscosity from per-run results (columns ``viscosity_applied``,
    ``sigma_diff`` (applied), ``rate``, ``sigma_mean``): measured viscosity (slope / 2), ratio,
    R^2, the slope of the runs' apparent viscosity sigma_diff/(2 rate) against mean stress
    (Pa s / Pa) with its error, and pass flags for the targets."""
    rows = []
    for mu, g in runs.groupby("viscosity_applied", sort=True):
        row = {"viscosity_applied": float(mu), "n_runs": int(len(g))}
        if len(g) >= 2:
            v = viscosity_from_runs(g["sigma_diff"], g["rate"])
            row.update({"viscosity_measured": v["viscosity"], "viscosity_se": v["viscosity_se"],
                        "intercept_pa": v["intercept"], "r2": v["r2"]})
        else:
            row.update({"viscosity_measured": float("nan"), "viscosity_se": float("nan"),
                        "intercept_pa": float("nan"), "r2": float("nan")})
        row["ratio"] = row["viscosity_measured"] / float(mu)
        app = g["sigma_diff"] / (PLANE_STRAIN_FACTOR * g["rate"])
        if len(g) >= 3 and g["sigma_mean"].nunique() > 1:
            t = trend(g["sigma_mean"], app)
            row.update({"mean_stress_slope": t["slope"], "mean_stress_slope_se": t["slope_se"],
                        "no_mean_stress_trend": t["consistent_with_zero"]})
        else:
            row.update({"mean_stress_slope": float("nan"), "mean_stress_slope_se": float("nan"),
                        "no_mean_stress_trend": False})
        row["pass_r2"] = bool(row["r2"] >= r2_min)
        row["pass_ratio"] = bool(abs(row["ratio"] - 1.0) <= tol)
        rows.append(row)
    return pd.DataFrame(rows)
