"""Pure-shear reduction of the quasi-viscous matrix runs (pure functions, model units, 2D).

Walls: ``left``/``right`` (normal x, displacement-controlled, moving apart) and
``bottom``/``top`` (normal y, force-controlled confinement). Stresses are compression-positive
wall forces per unit length of the loaded face: sigma_xx = (F_right - F_left) / 2 / H,
sigma_yy = (F_top - F_bottom) / 2 / W, with W, H the current inner-face distances. The
differential stress is sigma_yy - sigma_xx (the extension direction x is the least compressive).

Strain rate: the imposed true extension rate d ln W / dt, fitted over the steady window. For an
incompressible Newtonian fluid in 2D pure shear sigma_yy - sigma_xx = 4 eta eps_dot; the thesis
(and Abe & Urai 2012) quote the slope of differential stress against strain rate as the
"macroscopic viscosity" (4.03 +/- 0.31 for alpha = 0.1): we tabulate that slope, and slope / 4.
"""

from __future__ import annotations

import numpy as np
import pandas as pd


def pure_shear_series(ts: pd.DataFrame) -> pd.DataFrame:
    """Per-row width, height, true strains, stresses, differential stress."""
    w = ts["right_pos"] - ts["left_pos"]
    h = ts["top_pos"] - ts["bottom_pos"]
    sxx = 0.5 * (ts["right_force"] - ts["left_force"]) / h
    syy = 0.5 * (ts["top_force"] - ts["bottom_force"]) / w
    return pd.DataFrame({
        "step": ts["step"], "time": ts["time"], "width": w, "height": h,
        "strain_x": np.log(w / float(w.iloc[0])), "strain_y": np.log(h / float(h.iloc[0])),
        "sigma_xx": sxx, "sigma_yy": syy, "sigma_diff": syy - sxx,
    })


def steady_state(series: pd.DataFrame, window: tuple[float, float]) -> dict:
    """Mean stresses and fitted strain rates over the rows whose x strain lies in ``window``
    (fractions of the final x strain), e.g. (0.4, 1.0)."""
    ex = series["strain_x"].to_numpy()
    lo, hi = window[0] * ex[-1], window[1] * ex[-1]
    sel = series[(ex >= lo) & (ex <= hi)]
    if len(sel) < 3:
        raise ValueError(f"steady window {window} holds {len(sel)} rows (< 3)")
    t = sel["time"].to_numpy()
    rate_x = np.polyfit(t, sel["strain_x"].to_numpy(), 1)[0]
    rate_y = np.polyfit(t, sel["strain_y"].to_numpy(), 1)[0]
    d = sel["sigma_diff"].to_numpy()
    return {
        "strain_rate": float(rate_x), "strain_rate_y": float(rate_y),
        "sigma_diff": float(d.mean()), "sigma_diff_sem": float(d.std(ddof=1) / np.sqrt(len(d))),
        "sigma_xx": float(sel["sigma_xx"].mean()), "sigma_yy": float(sel["sigma_yy"].mean()),
        "n_rows": int(len(sel)),
    }


def fit_viscosity(strain_rate, sigma_diff) -> dict:
    """Least-squares line sigma_diff = slope * strain_rate + intercept with standard errors.

    ``slope`` is the thesis's macroscopic viscosity; ``eta_newtonian`` = slope / 4.
    """
    x = np.asarray(strain_rate, float)
    y = np.asarray(sigma_diff, float)
    if len(x) < 2:
        raise ValueError("need at least two strain rates")
    if len(x) == 2:
        slope, icpt = np.polyfit(x, y, 1)
        s_slope = s_icpt = float("nan")
    else:
        (slope, icpt), cov = np.polyfit(x, y, 1, cov="unscaled")
        resid = y - (slope * x + icpt)
        s2 = float(resid @ resid) / (len(x) - 2)
        s_slope, s_icpt = float(np.sqrt(cov[0, 0] * s2)), float(np.sqrt(cov[1, 1] * s2))
    return {"slope": float(slope), "slope_std": s_slope, "intercept": float(icpt),
            "intercept_std": s_icpt, "eta_newtonian": float(slope) / 4.0,
            "eta_newtonian_std": s_slope / 4.0, "n_rates": int(len(x))}


THESIS_MACRO_VISCOSITY = (4.03, 0.31)  # alpha = 0.1 (Abe & Urai 2012, thesis 7.2)
STEADY_WINDOW = (0.4, 1.0)


def run_summary(spec: dict, meta: dict, ts: pd.DataFrame, window=STEADY_WINDOW) -> dict:
    """One row per run: identifiers, steady-state rates and stresses, wall time."""
    ss = steady_state(pure_shear_series(ts), window)
    return {"scene": spec["scene"], "variant": spec["variant"], "preset": spec["preset"],
            "seed": spec["seed"], "width": spec["packing"]["width"],
            "n_particles": meta.get("n_particles"),
            "viscosity_micro": spec["material"]["viscosity"],
            "dash_half": spec["material"].get("dash_half", False),
            "density": spec["material"].get("density", 1.0),
            "confining_stress": spec["loading"]["confining_stress"],
            "imposed_rate": spec["loading"]["strain_rate"], **ss,
            "wall_s": meta.get("wall_s")}


def calibration_rows(runs: pd.DataFrame) -> tuple[pd.DataFrame, dict]:
    """Per (scene, seed) linear fit; rows of the calibration table: mean +/- std over seeds
    of the slope (the thesis's macroscopic viscosity), the Newtonian eta = slope / 4, and the
    rate-independent intercept."""
    fits = {}
    for (scene, seed), g in runs.groupby(["scene", "seed"]):
        fits[(scene, seed)] = fit_viscosity(g["strain_rate"], g["sigma_diff"])
    rows = []
    for scene, g in runs.groupby("scene"):
        seeds = sorted(g["seed"].unique())
        f = [fits[(scene, s)] for s in seeds]
        pooled = fit_viscosity(g["strain_rate"], g["sigma_diff"])
        ident = {"material": f"quasi_viscous_matrix_alpha{g['viscosity_micro'].iloc[0]:g}"
                             + ("_halfD" if bool(g["dash_half"].iloc[0]) else ""),
                 "scene": scene, "preset": g["preset"].iloc[0],
                 "n_particles": int(g["n_particles"].mean()),
                 "wall_s_total": float(g["wall_s"].sum())}
        for prop, key, thesis, note in (
            ("macro_viscosity", "slope", THESIS_MACRO_VISCOSITY[0],
             "slope of sigma_diff vs d ln W/dt; thesis std 0.31; not proportional to alpha "
             "in this set-up (docs/calibration.md)"),
            ("newtonian_viscosity", "eta_newtonian", float("nan"), "slope / 4 (2D pure shear)"),
            ("rate_independent_stress", "intercept", float("nan"),
             f"intercept at confining {g['confining_stress'].iloc[0]:g}"),
        ):
            vals = np.array([x[key] for x in f])
            rows.append({**ident, "property": prop, "value": float(vals.mean()),
                         "std": float(vals.std(ddof=1)) if len(vals) > 1 else float("nan"),
                         "n_runs": int(len(g)), "n_seeds": int(len(seeds)),
                         "pooled_value": pooled[key],
                         "pooled_std": pooled.get(f"{key}_std", float("nan")),
                         "thesis_value": thesis, "note": note})
    cols = ["material", "property", "value", "std", "n_runs", "thesis_value", "n_seeds",
            "pooled_value", "pooled_std", "scene", "preset", "n_particles", "wall_s_total",
            "note"]
    return pd.DataFrame(rows)[cols], fits


def resolution_rows(runs: pd.DataFrame) -> pd.DataFrame:
    """Macroscopic viscosity (slope) and rate-independent stress per sample width: one row per
    (width, seed) with the fit's standard error and the wall time per run, and one row per width
    (``seed`` = "all") with mean +/- std over seeds, the mean per-seed fit error, and the pooled
    fit over all its runs. Runs need ``width``, ``seed``, ``strain_rate``, ``sigma_diff``,
    ``wall_s``, ``n_particles``, ``viscosity_micro``, ``dash_half``, ``preset``."""
    out = []
    for w, gw in runs.groupby("width", sort=True):
        mat = (f"quasi_viscous_matrix_alpha{gw['viscosity_micro'].iloc[0]:g}"
               + ("_halfD" if bool(gw["dash_half"].iloc[0]) else ""))
        ident = {"material": mat, "width": float(w), "preset": gw["preset"].iloc[0]}
        per_seed = {}
        for seed, g in gw.groupby("seed", sort=True):
            if g["strain_rate"].nunique() < 2:
                continue  # a seed with fewer than two rates (partial results) has no slope
            f = fit_viscosity(g["strain_rate"], g["sigma_diff"])
            per_seed[seed] = f
            for prop, key in (("macro_viscosity", "slope"),
                              ("rate_independent_stress", "intercept")):
                out.append({**ident, "seed": str(seed),
                            "n_particles": float(g["n_particles"].mean()), "property": prop,
                            "value": f[key], "std": f[f"{key}_std"], "fit_se": f[f"{key}_std"],
                            "n_seeds": 1, "n_runs": int(len(g)),
                            "wall_s_per_run_mean": float(g["wall_s"].mean()),
                            "wall_s_runs_total": float(g["wall_s"].sum())})
        if not per_seed:
            continue
        used = gw[gw["seed"].isin(list(per_seed))]
        pooled = fit_viscosity(used["strain_rate"], used["sigma_diff"])
        for prop, key in (("macro_viscosity", "slope"), ("rate_independent_stress", "intercept")):
            vals = np.array([f[key] for f in per_seed.values()])
            ses = np.array([f[f"{key}_std"] for f in per_seed.values()])
            out.append({**ident, "seed": "all", "n_particles": float(used["n_particles"].mean()),
                        "property": prop, "value": float(vals.mean()),
                        "std": float(vals.std(ddof=1)) if len(vals) > 1 else float("nan"),
                        "fit_se": float(ses.mean()), "n_seeds": int(len(vals)),
                        "n_runs": int(len(used)), "pooled_value": pooled[key],
                        "pooled_std": pooled[f"{key}_std"],
                        "wall_s_per_run_mean": float(used["wall_s"].mean()),
                        "wall_s_runs_total": float(used["wall_s"].sum())})
    cols = ["material", "width", "seed", "n_particles", "property", "value", "std", "fit_se",
            "n_seeds", "n_runs", "pooled_value", "pooled_std", "thesis_value",
            "wall_s_per_run_mean", "wall_s_runs_total", "preset"]
    if not out:
        return pd.DataFrame(columns=cols)
    df = pd.DataFrame(out)
    df["thesis_value"] = np.where(df["property"] == "macro_viscosity",
                                  THESIS_MACRO_VISCOSITY[0], np.nan)
    return df.reindex(columns=cols).reset_index(drop=True)
