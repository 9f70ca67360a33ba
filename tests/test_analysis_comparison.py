"""Chapter 9's SPH-DEM vs DEM-only comparison (analysis.comparison): the competency contrast
against hand-computed values, the overlap and nearest-pair rules, and the claim logic on
synthetic tables."""

import math

import numpy as np
import pandas as pd
import pytest

from analysis.comparison import (
    competency_contrast,
    contrast_ends,
    contrast_overlap,
    dem_contrast,
    nearest_in_contrast,
    rectangularity_comparison,
    sph_dem_contrast,
)


def test_sph_dem_contrast_by_hand():
    # ch. 6.4 base: k = 5e3 N/m per m, eps_b = 1e-3 -> T = 5 Pa; walls at 0.86 /s;
    # matrix stress 4 mu eps_dot = 3.44 Pa at mu = 1, 34.4 Pa at mu = 10
    assert sph_dem_contrast(5e3, 1e-3, 1.0, 0.86) == pytest.approx(5.0 / 3.44, rel=1e-12)
    assert sph_dem_contrast(5e3, 1e-3, 10.0, 0.86) == pytest.approx(0.5 / 3.44, rel=1e-12)
    # ten times stiffer at the same break strain: ten times the contrast
    assert sph_dem_contrast(5e4, 1e-3, 1.0, 0.86) == pytest.approx(50.0 / 3.44, rel=1e-12)


MATERIALS = pd.DataFrame([
    ("bonded_esys_thesis_C0.01", "friction_angle_deg", 37.0),
    ("bonded_esys_thesis_C0.01", "cohesion", 0.0068),
    ("bonded_esys_thesis_C0.01", "tensile_strength", 0.0073),
    ("bonded_brittle_beam_C0.01", "friction_angle_deg", 42.6),
    ("bonded_brittle_beam_C0.01", "cohesion", 0.0247),
    ("bonded_brittle_beam_C0.01", "tensile_strength", 0.0265),
    ("quasi_viscous_matrix_alpha0.1", "macro_viscosity", 4.76),
    ("quasi_viscous_matrix_alpha0.1", "newtonian_viscosity", 1.19)],
    columns=["material", "property", "value"])


def test_dem_contrast_by_hand():
    # calibrated tensile strength 0.0073 at C = 0.01, macro viscosity 4.76, quick rate 2.5e-4:
    # c = 0.002 -> T = 0.00146, matrix stress 4.76 x 2.5e-4 = 0.00119 -> K = 1.2269
    k = dem_contrast(MATERIALS, 0.002, "esys_thesis", 0.1, 2.5e-4)
    assert k == pytest.approx(0.00146 / 0.00119, rel=1e-12)
    assert dem_contrast(MATERIALS, 0.1, "esys_thesis", 0.1, 2.5e-4) == pytest.approx(
        61.34453781, rel=1e-9)
    # the run's own bond model: brittle_beam's 0.0265 at C = 0.01, smoke rate 1e-3
    assert dem_contrast(MATERIALS, 0.01, "brittle_beam", 0.1, 1e-3) == pytest.approx(
        0.0265 / 0.00476, rel=1e-12)
    with pytest.raises(ValueError, match="quasi_viscous_matrix_alpha0.4"):
        dem_contrast(MATERIALS, 0.01, "esys_thesis", 0.4, 1e-3)


def test_contrast_refuses_a_non_positive_matrix_stress():
    with pytest.raises(ValueError, match="pure_shear_viscosity"):
        competency_contrast(5.0, 0.0, 1.0)
    with pytest.raises(ValueError, match="strain_rate"):
        competency_contrast(5.0, 4.0, -1.0)


def test_overlap_and_nearest_pair_in_log_contrast():
    sph = [5 / 3.44, 0.5 / 3.44]
    dem = [1.2269, 3.07, 61.3]
    assert contrast_overlap(sph, dem) == pytest.approx((1.2269, 5 / 3.44))
    assert contrast_overlap([0.1, 0.2], [1.0, 2.0]) is None
    # nearest in log: from K = 1, 1.9 (log distance 0.642) beats 0.5 (0.693), which would win
    # in linear distance
    cands = pd.Series([0.5, 1.9], index=["a", "b"])
    assert nearest_in_contrast(1.0, cands) == "b"
    assert nearest_in_contrast(0.145, pd.Series(dem)) == 0


def shapes(per_run: dict) -> pd.DataFrame:
    rows = [{"run": r, "rectangularity": x, "shape": "blocky" if x >= 0.8 else "irregular"}
            for r, xs in per_run.items() for x in xs]
    return pd.DataFrame(rows)


def test_rectangularity_comparison_resolved_within_and_reversed():
    sph = shapes({"a": [0.6, 0.7], "b": [0.7], "c": [0.6, 0.8]})
    dem = shapes({"d": [0.9, 0.92], "e": [0.88], "f": [0.93, 0.95]})
    r = rectangularity_comparison(sph, dem)
    # run means 0.65, 0.7, 0.7 vs 0.91, 0.88, 0.94: -0.2267, SE hypot(0.01667, 0.01732)
    se = math.hypot(np.std([0.65, 0.7, 0.7], ddof=1) / math.sqrt(3),
                    np.std([0.91, 0.88, 0.94], ddof=1) / math.sqrt(3))
    assert r["diff"] == pytest.approx(0.7 * 2 / 3 + 0.65 / 3 - 0.91, rel=1e-9)
    assert abs(r["diff"]) > 2 * se and r["status"] == "pass" and r["pass"]
    assert r["sph_non_blocky"] == pytest.approx((1.0 + 1.0 + 0.5) / 3)
    assert r["sph_blocks"] == 5 and r["dem_runs"] == 3
    # within the scatter: not resolved
    wide = shapes({"a": [0.95], "b": [0.6], "c": [0.9]})
    assert rectangularity_comparison(wide, dem)["status"] == "not resolved"
    # DEM-only less rectangular, resolved: a failure stays a failure
    rev = rectangularity_comparison(dem, sph)
    assert rev["status"] == "fail" and not rev["pass"]
    # one SPH-DEM run with blocks: no scatter, not resolved
    one = rectangularity_comparison(shapes({"a": [0.5, 0.5]}), dem)
    assert one["status"] == "not resolved" and one["sph_runs"] == 1
    # no SPH-DEM block of MIN_DISCS discs (a layer torn into single discs): not resolved
    none = rectangularity_comparison(shapes({}).reindex(columns=sph.columns), dem)
    assert none["status"] == "not resolved" and none["sph_runs"] == 0


def ends_table(groups: dict) -> pd.DataFrame:
    return pd.DataFrame([{"contrast": k, "structure": s} for k, ss in groups.items()
                         for s in ss])


P, T, D = "pinch-and-swell", "torn", "drawn"


def test_contrast_ends_pass_skips_single_runs():
    r = contrast_ends(ends_table({0.5: [P, P, D], 2.0: [D, D], 10.0: [T, T, T], 50.0: [P]}))
    assert r["status"] == "pass" and r["pass"]
    assert "lowest K=0.5: pinch-and-swell 2/3" in r["note"]
    assert "highest K=10: torn 3/3" in r["note"]
    assert "K=50: pinch-and-swell x1" in r["detail"]  # listed, not judged


def test_contrast_ends_fail_and_not_resolved():
    r = contrast_ends(ends_table({0.5: [P, P], 10.0: [P, P, T]}))
    assert r["status"] == "fail" and "pinch-and-swell (expected torn)" in r["note"]
    # no strict majority at the low end
    r = contrast_ends(ends_table({0.5: [P, T], 10.0: [T, T]}))
    assert r["status"] == "not resolved" and "no majority" in r["note"]
    # one run per contrast (the smoke preset): nothing to judge
    r = contrast_ends(ends_table({0.15: [P], 1.45: [T]}))
    assert r["status"] == "not resolved" and not r["pass"]
