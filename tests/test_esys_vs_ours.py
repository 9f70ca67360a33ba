"""benchmarks/esys/vs_ours.py table logic on synthetic runs (no ESyS, no YADE): mean +/- std
per code over seeds, the MC fit per seed, and pass/fail against the targets."""

import numpy as np
import pandas as pd

from benchmarks.esys.vs_ours import markdown, table


def _runs(esys_scale=1.0, esys_n=1.0):
    rows = []
    for code in ("ours", "esys"):
        for seed in (1, 2, 3):
            k = esys_scale if code == "esys" else 1.0
            n_mc = esys_n if code == "esys" else 1.0
            ucs = 0.025 * k * (1 + 0.01 * seed)
            rows.append({"code": code, "test": "tension", "kind": "tension", "seed": seed,
                         "peak_stress": 0.008 * k, "young_modulus": 1.0, "peak_strain": 0.007,
                         "us_per_particle_step": 2.0, "peak_reached": True})
            for s3 in (0.0, 0.0025, 0.005):
                rows.append({"code": code, "test": f"biaxial_s{s3:g}", "kind": "biaxial",
                             "seed": seed, "peak_stress": ucs + 4.0 * n_mc * s3,
                             "sigma_3_at_peak": s3, "young_modulus": 1.0, "peak_strain": 0.03,
                             "us_per_particle_step": 2.0, "peak_reached": True})
    return pd.DataFrame(rows)


def _get(tab, test, q):
    return tab[(tab["test"] == test) & (tab["quantity"] == q)].iloc[0]


def test_identical_codes_pass():
    tab = table(_runs(), 0.01)
    r = _get(tab, "biaxial (MC fit per seed)", "friction_angle")
    # N = 4 -> sin(phi) = 3/5, phi = 36.87 deg, for every seed
    assert abs(r["ours"] - np.degrees(np.arcsin(0.6))) < 1e-9 and r["n_ours"] == 3
    assert r["pass"] == "yes"
    t = _get(tab, "tension", "tensile_strength")
    assert t["pass"] == "yes" and t["n_esys"] == 3 and abs(t["thesis"] - 0.0028) < 1e-12
    u = _get(tab, "biaxial_s0", "peak_sigma_1")
    assert abs(u["ours_std"] - 0.025 * 0.01) < 1e-9  # seed scatter, ddof 1
    assert "+/-" in markdown(tab)


def test_targets_can_fail():
    tab = table(_runs(esys_scale=1.2, esys_n=2.0), 0.01)
    assert _get(tab, "tension", "tensile_strength")["pass"] == "no"  # 1/1.2: 17 % off
    assert _get(tab, "biaxial_s0", "peak_sigma_1")["pass"] == "no"
    phi = _get(tab, "biaxial (MC fit per seed)", "friction_angle")
    assert phi["pass"] == "no" and phi["esys"] > phi["ours"] + 3
