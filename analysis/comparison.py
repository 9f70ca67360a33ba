"""Chapter 9's comparisons across chapters (pure functions on the per-run tables).

- :func:`shape_shares`: per run, the share of its boudin blocks in each shape class
  (``analysis.block_shape``); runs without two blocks or more have no boudins and are left out;
- :func:`most_common`: whether one class is the most common over the runs, resolved from the
  run-to-run scatter (mean share difference to the next class > 2 standard errors);
- :func:`pinch_and_swell_cohesion`: the highest cohesion whose runs are pinch-and-swell by
  majority (the thesis: ~0.01 in pure shear, ~0.003 in simple shear);
- SPH-DEM (ch. 6.4) vs DEM-only (ch. 7) boudinage (thesis 9.1, Fig 9-1): a competency
  contrast both models can state (:func:`competency_contrast`, :func:`sph_dem_contrast`,
  :func:`dem_contrast`), the overlap of the two series' contrasts (:func:`contrast_overlap`)
  and the nearest pairs across them (:func:`nearest_in_contrast`), the block irregularity of
  the two models compared over runs (:func:`rectangularity_comparison`) and the structure at
  the two ends of each model's contrast series (:func:`contrast_ends`).
"""

from __future__ import annotations

import numpy as np
import pandas as pd

from analysis.claims import mean_se

SHAPES = ("blocky", "lensoidal", "irregular")
PINCH = "pinch-and-swell"
TORN = "torn"
# incompressible plane-strain pure shear of a Newtonian fluid: sigma_1 - sigma_3 = 4 mu eps_dot
PURE_SHEAR_FACTOR = 4.0


def shape_shares(shapes: pd.DataFrame, min_blocks: int = 2) -> pd.DataFrame:
    """One row per run (``run`` column of ``shapes``, one row per block with ``shape``) with at
    least ``min_blocks`` classified blocks: ``run, n_blocks`` and the share of each class."""
    rows = []
    for run, g in shapes.groupby("run", sort=False):
        if len(g) < min_blocks:
            continue
        counts = g["shape"].value_counts()
        rows.append({"run": run, "n_blocks": len(g),
                     **{s: float(counts.get(s, 0)) / len(g) for s in SHAPES}})
    return pd.DataFrame(rows, columns=["run", "n_blocks", *SHAPES])


def most_common(shares: pd.DataFrame, shape: str, k: float = 2.0) -> dict:
    """``shape``'s mean share over the runs, the next class's, and whether ``shape`` leads by
    more than ``k`` standard errors of the per-run difference (``resolved``) or at all."""
    if len(shares) == 0:
        return {"mean": np.nan, "next": "", "next_mean": np.nan, "leads": False,
                "resolved": False, "n_runs": 0}
    means = {s: float(shares[s].mean()) for s in SHAPES}
    other = max((s for s in SHAPES if s != shape), key=lambda s: means[s])
    d, se = mean_se(shares[shape] - shares[other])
    return {"mean": means[shape], "next": other, "next_mean": means[other],
            "leads": bool(d > 0), "resolved": bool(d > k * se) if np.isfinite(se) else False,
            "n_runs": int(len(shares))}


def pinch_and_swell_cohesion(runs: pd.DataFrame) -> tuple[float, str]:
    """``(cohesion, detail)``: the highest ``cohesion`` at which most runs' ``structure`` is
    pinch-and-swell (NaN if none), and per cohesion the structures seen."""
    detail, best = [], np.nan
    for c, g in runs.groupby("cohesion", sort=True):
        counts = g["structure"].value_counts()
        detail.append(f"c={c:g}: " + ", ".join(f"{s} x{n}" for s, n in counts.items()))
        if counts.get(PINCH, 0) * 2 > len(g):
            best = float(c)
    return best, "; ".join(detail)


# ---- competency contrast: SPH-DEM (ch. 6.4, SI) vs DEM-only (ch. 7, model units) ----

def competency_contrast(tensile_strength: float, pure_shear_viscosity: float,
                        strain_rate: float) -> float:
    """Competency contrast K = T / (eta_ps eps_dot) [dimensionless]: the layer's tensile
    strength T over the differential stress the matrix needs to flow in pure shear at the
    run's strain rate (``pure_shear_viscosity`` eta_ps = d(sigma_1 - sigma_3)/d eps_dot, i.e.
    4 mu for a Newtonian fluid of shear viscosity mu in 2D; ``strain_rate`` eps_dot the
    layer-parallel stretching rate). Any consistent units (Pa and Pa s, or model units).

    Why this number: it is the one ratio both models can form from what each run has (the
    layer's strength and the matrix's viscous stress at the imposed rate), it is the thesis's
    knob in each series (ch. 6.4 varies the matrix viscosity: K ~ 1/mu; ch. 7 the layer's
    cohesion: K ~ c) and it orders the runs as the thesis reads them (9.1: low contrast ->
    pinch-and-swell, high -> torn boudins). It is 1 where the matrix's own flow stress
    equals the layer's strength.

    What it leaves out (so equal K is not an equal mechanical state):

    - geometry: the tensile stress the matrix's drag builds in a layer grows with its length
      over thickness (Mandl 2005, thesis Eq 2-1); the two chapters' layers have different
      aspect ratios, and the matrix thickness differs;
    - the confining stress (it sets the fracture mode in ch. 7: shear vs tensile) and the
      layer's shear strength and friction;
    - the DEM matrix is not Newtonian: its calibrated stress has a rate-independent part
      (~0.006 at confining 0.02, several times eta_ps eps_dot at the chapter-7 rates) that K
      leaves out, and its viscosity was calibrated at density 1 while the quick/smoke ch. 7
      runs are mass-scaled (x16): disc inertia changes the measured slope (docs/calibration.md);
    - elastic stiffness contrast, strain (the runs stop at different strains) and the fluid's
      pressure noise in the weakly compressible SPH matrix (docs/results/ch6_4.md);
    - the strain rate is the initial one: at constant wall speed the true rate drifts (up in
      ch. 6.4's shortening, down in ch. 7's extension).
    """
    t, eta, rate = float(tensile_strength), float(pure_shear_viscosity), float(strain_rate)
    if not (t >= 0 and eta > 0 and rate > 0):
        raise ValueError(f"competency_contrast: tensile_strength {t} must be >= 0, "
                         f"pure_shear_viscosity {eta} and strain_rate {rate} > 0")
    return t / (eta * rate)


def sph_dem_contrast(stiffness: float, break_strain: float, viscosity: float,
                     strain_rate: float) -> float:
    """K of a ch. 6.4 run (SI, 2D per metre of depth). Layer strength of the LSM central bonds
    (``scenes/ch6_dem.py``: F = k (r - r0), breaking at r - r0 = break_strain (r1 + r2)): a
    bond of length d = r1 + r2 breaks at F_b = k eps_b d [N/m]; a section through the layer
    crosses ~ h / d bonds across its thickness h, so T = (h/d) F_b / h = k eps_b [Pa],
    independent of the disc size (the ~5 Pa of docs/results/ch6_4.md for k = 5e3, eps_b =
    1e-3). Matrix: the SPH fluid of shear viscosity ``viscosity`` [Pa s] (eta_ps = 4 mu),
    ``strain_rate`` [1/s] the walls' initial engineering shortening rate (= the layer's
    stretching rate at constant area)."""
    return competency_contrast(float(stiffness) * float(break_strain),
                               PURE_SHEAR_FACTOR * float(viscosity), strain_rate)


def dem_contrast(materials: pd.DataFrame, cohesion: float, bond_model: str,
                 micro_viscosity: float, strain_rate: float) -> float:
    """K of a ch. 7 run (model units) from the calibration table ``materials``
    (``results/calibration/materials.csv``). Layer strength: the calibrated uniaxial tensile
    strength of the run's ``bond_model`` scaled with its micro ``cohesion`` over the calibrated
    one (:func:`analysis.boudinage.envelope_for`, as the Mohr diagrams of Fig 7-11 scale it;
    BrittleBeam fails at C + sigma_N tan phi, so at zero normal stress the strength is
    proportional to C). Matrix: the calibrated macroscopic viscosity of the quasi-viscous
    matrix of dashpot ``micro_viscosity`` (row ``quasi_viscous_matrix_alpha<alpha>``: the slope
    of sigma_1 - sigma_3 against the pure-shear rate, already eta_ps) at the run's
    ``strain_rate`` (engineering extension rate of the model)."""
    from analysis.boudinage import envelope_for

    t = envelope_for(materials, float(cohesion), prefix=f"bonded_{bond_model}_").tensile
    name = f"quasi_viscous_matrix_alpha{float(micro_viscosity):g}"
    row = materials[(materials["material"] == name)
                    & (materials["property"] == "macro_viscosity")]
    if len(row) != 1:
        raise ValueError(f"dem_contrast: no macro_viscosity row for material {name} in the "
                         f"calibration table (has {sorted(set(materials['material']))})")
    return competency_contrast(t, float(row["value"].iloc[0]), strain_rate)


def contrast_overlap(a, b) -> tuple[float, float] | None:
    """``(lo, hi)``: the range of contrasts both series ``a`` and ``b`` span, None where their
    ranges do not overlap."""
    lo = max(float(np.min(a)), float(np.min(b)))
    hi = min(float(np.max(a)), float(np.max(b)))
    return (lo, hi) if lo <= hi else None


def nearest_in_contrast(target: float, contrasts: pd.Series):
    """Index label of ``contrasts`` nearest to ``target`` in log K (a contrast is a ratio:
    a factor 2 above is as far as a factor 2 below); the first on a tie."""
    d = np.abs(np.log(contrasts.astype(float)) - np.log(float(target)))
    return d.idxmin()


def _runs_mean_rect(shapes: pd.DataFrame) -> pd.DataFrame:
    g = shapes.groupby("run", sort=False)
    return pd.DataFrame({"rect": g["rectangularity"].mean(),
                         "non_blocky": g["shape"].apply(lambda s: float((s != "blocky").mean())),
                         "n": g.size()})


def rectangularity_comparison(sph_shapes: pd.DataFrame, dem_shapes: pd.DataFrame,
                              k: float = 2.0) -> dict:
    """Whether the SPH-DEM blocks are less rectangular than the DEM-only ones: per run the
    mean ``rectangularity`` of its classified blocks (``analysis.block_shape``, one row per
    block, ``run`` column), then the difference of the two models' means over runs judged
    against ``k`` combined standard errors of the run-to-run scatter
    (:func:`analysis.claims.resolved_step`; the runs of a model differ in their contrast
    parameter and seed, so the scatter includes the parameter's effect: conservative).
    ``status``: pass (SPH-DEM lower, resolved), fail (DEM-only lower, resolved) or not
    resolved (within k SE, or a model without two runs with blocks)."""
    from analysis.claims import resolved_step

    s, d = _runs_mean_rect(sph_shapes), _runs_mean_rect(dem_shapes)
    diff, res = resolved_step(d["rect"].to_numpy(float), s["rect"].to_numpy(float), k)
    status = ("pass" if diff < 0 else "fail") if res else "not resolved"
    ms, ses = mean_se(s["rect"])
    md, sed = mean_se(d["rect"])
    return {"status": status, "pass": status == "pass", "diff": diff,
            "sph_mean": ms, "sph_se": ses, "sph_runs": len(s),
            "dem_mean": md, "dem_se": sed, "dem_runs": len(d),
            "sph_non_blocky": float(s["non_blocky"].mean()) if len(s) else np.nan,
            "dem_non_blocky": float(d["non_blocky"].mean()) if len(d) else np.nan,
            "sph_blocks": int(s["n"].sum()), "dem_blocks": int(d["n"].sum())}


def contrast_ends(runs: pd.DataFrame, low: str = PINCH, high: str = TORN) -> dict:
    """Whether a model's runs (``contrast``, ``structure``) are ``low`` (pinch-and-swell) by
    majority at the lowest contrast and ``high`` (torn) at the highest. Only contrasts run
    at least twice (seeds, or runs differing in a parameter K leaves out) are judged, a
    single run having no scatter (ch6_claims' rule); the others are listed. ``status``: pass,
    fail (an end's majority is another type: named), not resolved (fewer than two contrasts
    with two runs or more, or no strict majority at an end)."""
    key = runs["contrast"].astype(float).map(lambda x: float(f"{x:.6g}"))
    groups = {c: g["structure"].value_counts() for c, g in runs.groupby(key, sort=True)}
    detail = "; ".join(f"K={c:.3g}: " + ", ".join(f"{s} x{n}" for s, n in v.items())
                       for c, v in groups.items())
    judged = [c for c, v in groups.items() if v.sum() >= 2]
    if len(judged) < 2:
        return {"status": "not resolved", "pass": False, "detail": detail,
                "note": "fewer than two contrasts with two runs or more"}
    ends = {"lowest": (judged[0], low), "highest": (judged[-1], high)}
    verdict, notes = "pass", []
    for name, (c, want) in ends.items():
        v = groups[c]
        top, n = v.index[0], int(v.iloc[0])
        if 2 * n <= v.sum():
            notes.append(f"{name} K={c:.3g}: no majority")
            verdict = "not resolved" if verdict == "pass" else verdict
        elif top != want:
            notes.append(f"{name} K={c:.3g}: {top} (expected {want})")
            verdict = "fail"
        else:
            notes.append(f"{name} K={c:.3g}: {top} {n}/{int(v.sum())}")
    return {"status": verdict, "pass": verdict == "pass", "detail": detail,
            "note": "; ".join(notes)}
