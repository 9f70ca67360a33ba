"""Calibration reductions of the bonded material (pure functions, model units, 2D,
compression positive): uniaxial tension and biaxial compression -> tensile strength, Young's
modulus, Mohr-Coulomb cohesion and friction angle.

Tension (family ``bonded_tension``): rows of discs bonded to the bottom and top walls; the
stress is the mean of the two rows' reactions per unit width, tension positive:
``0.5 (-top_row_fy + bottom_row_fy) / width``; strain = (H - H0) / H0 of the wall gap.

Biaxial (family ``bonded_biaxial``): sigma_1 = axial stress from the top/bottom walls,
sigma_3 from the left/right force walls (:func:`analysis.mohr.wall_stresses`); strain =
(H0 - H) / H0. Failure = peak sigma_1 (mode-free). Mohr-Coulomb in principal stresses:
sigma_1 = UCS + N sigma_3, N = (1 + sin phi) / (1 - sin phi), UCS = 2 c sqrt(N).
"""

from __future__ import annotations

import numpy as np
import pandas as pd

from analysis.mohr import wall_stresses
from analysis.stress_strain import modulus_and_peak


def tension_curve(ts: pd.DataFrame, width: float) -> pd.DataFrame:
    gap = ts["top_pos"] - ts["bottom_pos"]
    h0 = float(gap.iloc[0])
    return pd.DataFrame({
        "step": ts["step"], "time": ts["time"], "strain": (gap - h0) / h0,
        "stress": 0.5 * (-ts["top_row_fy"] + ts["bottom_row_fy"]) / width,
        "n_broken": ts["n_broken"],
    })


def biaxial_curve(ts: pd.DataFrame) -> pd.DataFrame:
    w = ts["right_pos"] - ts["left_pos"]
    h = ts["top_pos"] - ts["bottom_pos"]
    sxx, syy = wall_stresses(ts["left_force"], ts["right_force"], ts["bottom_force"],
                             ts["top_force"], w, h)
    h0 = float(h.iloc[0])
    return pd.DataFrame({
        "step": ts["step"], "time": ts["time"], "strain": (h0 - h) / h0, "stress": syy,
        "sigma_3": sxx, "n_broken": ts["n_broken"],
    })


def peak(curve: pd.DataFrame) -> dict:
    """Peak stress (and sigma_3 there, if present), strain at peak, Young's modulus."""
    r = modulus_and_peak(curve)
    st = curve["stress"].to_numpy()
    i = int(np.argmax(st))
    # failure counts if the stress fell by 2 % after its maximum, or ended on a plateau (tangent
    # modulus over the last 10 % of rows below 10 % of the initial modulus); else the run ended
    # before failure and its last value is only a lower bound
    tail = curve.iloc[-max(3, len(curve) // 10):]
    slope_end = float(np.polyfit(tail["strain"], tail["stress"], 1)[0]) if len(tail) >= 3 else 0
    drop = i < len(st) - 1 and st[-1] < 0.98 * st[i]
    plateau = np.isfinite(r["young_modulus"]) and slope_end < 0.1 * abs(r["young_modulus"])
    r["peak_reached"] = bool(drop or plateau)
    if "sigma_3" in curve:
        # confinement at failure: mean over the 10 % of rows before the peak (wall inertia)
        lo = max(0, i - max(1, len(curve) // 10))
        r["sigma_3_at_peak"] = float(curve["sigma_3"].iloc[lo:i + 1].mean())
    return r


def run_row(spec: dict, meta: dict, ts: pd.DataFrame, kind: str) -> tuple[dict, pd.DataFrame]:
    """One run's identifiers and :func:`peak` numbers (``kind`` "tension" or "biaxial") and its
    stress-strain curve, from the run's spec, meta and time series."""
    c = tension_curve(ts, spec["packing"]["width"]) if kind == "tension" else biaxial_curve(ts)
    row = {"scene": spec["scene"], "variant": spec["variant"], "kind": kind,
           "preset": spec["preset"], "seed": spec["seed"],
           "cohesion_micro": spec["material"]["cohesion"],
           "bond_model": spec["material"].get("bond_model", "yade_scaled"),
           "rolling_resistance": spec["material"].get("rolling_resistance", "all_contacts"),
           "eta_roll": spec["material"].get("eta_roll", float("nan")),
           "confining_stress": spec["loading"].get("confining_stress", 0.0),
           "n_particles": meta.get("n_particles"), "wall_s": meta.get("wall_s"),
           "width": spec["packing"]["width"], **peak(c)}
    return row, c

def mohr_coulomb_fit(sigma_3, sigma_1) -> dict:
    """Least-squares sigma_1 = UCS + N sigma_3 -> friction angle (deg), cohesion, with standard
    errors by first-order propagation (NaN with only two points)."""
    x = np.asarray(sigma_3, float)
    y = np.asarray(sigma_1, float)
    if len(x) < 2:
        raise ValueError("need at least two confining stresses")
    if len(x) > 2:
        (n, ucs), cov = np.polyfit(x, y, 1, cov="unscaled")
        res = y - (n * x + ucs)
        cov = cov * float(res @ res) / (len(x) - 2)
    else:
        n, ucs = np.polyfit(x, y, 1)
        cov = np.full((2, 2), np.nan)
    if n <= 1:
        return {"phi_deg": float("nan"), "cohesion": float("nan"), "ucs": float(ucs), "N": n,
                "phi_deg_std": float("nan"), "cohesion_std": float("nan"),
                "ucs_std": float(np.sqrt(cov[1, 1]))}
    sphi = (n - 1) / (n + 1)
    phi = np.degrees(np.arcsin(sphi))
    c = ucs / (2 * np.sqrt(n))
    dphi_dn = np.degrees(1.0 / np.sqrt(1 - sphi**2) * 2 / (n + 1) ** 2)
    dc_dn, dc_du = -ucs / (4 * n**1.5), 1 / (2 * np.sqrt(n))
    var_c = dc_dn**2 * cov[0, 0] + dc_du**2 * cov[1, 1] + 2 * dc_dn * dc_du * cov[0, 1]
    return {"phi_deg": float(phi), "cohesion": float(c), "ucs": float(ucs), "N": float(n),
            "phi_deg_std": float(abs(dphi_dn) * np.sqrt(cov[0, 0])),
            "cohesion_std": float(np.sqrt(var_c)), "ucs_std": float(np.sqrt(cov[1, 1]))}


THESIS_PHI_DEG = 24.0  # +/- 0.8 (thesis 7.2)
THESIS_COHESION_RATIO = 0.28  # macro cohesion / micro cohesion


def bonded_rows(tension: pd.DataFrame, biaxial: pd.DataFrame) -> pd.DataFrame:
    """Calibration-table rows from per-run peak tables (columns: scene, seed, cohesion_micro,
    peak_stress, young_modulus, confining_stress, sigma_3_at_peak, preset, n_particles,
    wall_s). Per seed: MC fit; value = mean over seeds, std = std over seeds (NaN for one)."""
    rows = []
    c_micro = float(biaxial["cohesion_micro"].iloc[0])
    model = biaxial["bond_model"].iloc[0] if "bond_model" in biaxial else "brittle_beam"
    ident = {"material": f"bonded_{model}_C{c_micro:g}", "preset": biaxial["preset"].iloc[0],
             "n_particles": int(biaxial["n_particles"].mean())}

    def add(prop, vals, n_runs, thesis, note, scene, wall):
        vals = np.asarray(vals, float)
        rows.append({**ident, "property": prop, "value": float(np.mean(vals)),
                     "std": float(np.std(vals, ddof=1)) if len(vals) > 1 else float("nan"),
                     "n_runs": int(n_runs), "thesis_value": thesis, "n_seeds": len(vals),
                     "scene": scene, "wall_s_total": float(wall), "note": note})

    failed = biaxial[biaxial["peak_reached"].astype(bool)]
    excluded = len(biaxial) - len(failed)
    fits = {s: mohr_coulomb_fit(g["sigma_3_at_peak"], g["peak_stress"])
            for s, g in failed.groupby("seed") if len(g) >= 2}
    if not fits:
        nan = float("nan")
        fits = {0: {"phi_deg": nan, "cohesion": nan, "ucs": nan}}
    bscene, bwall = biaxial["scene"].iloc[0], biaxial["wall_s"].sum()
    ex = f"; {excluded} run(s) without a peak excluded" if excluded else ""
    add("friction_angle_deg", [f["phi_deg"] for f in fits.values()], len(failed),
        THESIS_PHI_DEG, "MC fit of peak sigma_1 vs sigma_3; thesis +/- 0.8" + ex, bscene, bwall)
    add("cohesion", [f["cohesion"] for f in fits.values()], len(failed),
        THESIS_COHESION_RATIO * c_micro, "MC fit; thesis value = 0.28 x micro cohesion",
        bscene, bwall)
    add("ucs", [f["ucs"] for f in fits.values()], len(failed), float("nan"),
        "MC intercept (sigma_3 = 0)", bscene, bwall)
    unconf = biaxial[biaxial["confining_stress"] == 0]
    if len(unconf):
        add("young_modulus", unconf.groupby("seed")["young_modulus"].mean(), len(unconf),
            float("nan"), "initial slope, unconfined compression", bscene, bwall)
    tscene, twall = tension["scene"].iloc[0], tension["wall_s"].sum()
    add("tensile_strength", tension.groupby("seed")["peak_stress"].mean(), len(tension),
        THESIS_COHESION_RATIO * c_micro, "uniaxial tension peak; thesis: ~ macro cohesion",
        tscene, twall)
    add("young_modulus_tension", tension.groupby("seed")["young_modulus"].mean(), len(tension),
        float("nan"), "initial slope, uniaxial tension", tscene, twall)
    cols = ["material", "property", "value", "std", "n_runs", "thesis_value", "n_seeds",
            "scene", "preset", "n_particles", "wall_s_total", "note"]
    return pd.DataFrame(rows)[cols]


def resolution_rows(tension: pd.DataFrame, biaxial: pd.DataFrame) -> pd.DataFrame:
    """Each calibrated property per resolution (sample width; particles across = width / mean
    diameter): mean and std over seeds (:func:`bonded_rows` per width), with the mean and total
    wall time of the runs behind it, so a user sees what accuracy each size buys."""
    out = []
    for w in sorted(biaxial["width"].unique()):
        t, b = tension[tension["width"] == w], biaxial[biaxial["width"] == w]
        if not len(t) or not len(b):
            continue  # a size without both kinds of runs (partial results)
        r = bonded_rows(t, b)
        runs = pd.concat([t, b])
        r.insert(1, "width", float(w))
        r["wall_s_per_run_mean"] = float(runs["wall_s"].mean())
        r["wall_s_runs_total"] = float(runs["wall_s"].sum())
        r["n_runs_total"] = len(runs)
        out.append(r)
    cols = ["material", "width", "n_particles", "property", "value", "std", "n_seeds", "n_runs",
            "thesis_value", "wall_s_per_run_mean", "wall_s_runs_total", "n_runs_total", "preset"]
    return pd.concat(out)[cols].reset_index(drop=True)
