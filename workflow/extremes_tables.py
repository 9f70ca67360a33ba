"""Stability at the extremes, collected: which table probes which scene family.

``EXTREMES`` (table -> the rule that writes it, the families whose scenes it probes, its caption)
and ``COVERED_BY`` (family -> the table that covers it, with what it covers and what it does not)
are the one place this is recorded. ``tests/test_stability_tables.py`` fails for a family of
``scenes.registry.families()`` that is in neither, so a new family comes with its extremes table
or an explicit entry here. Rule ``stability`` (workflow/rules/stability.smk) builds every table
and puts it in the report.
"""

from __future__ import annotations

EXTREMES = {
    "results/benchmarks/dem_extremes.csv": {
        "rule": "dem_extremes",
        "name": "DEM bonded material",
        "families": ["bonded_biaxial"],
        "scenes": ["dem_extremes"],
        "caption": "extremes_dem",
    },
    "results/benchmarks/coupling_extremes.csv": {
        "rule": "ch6_extremes",
        "name": "coupled SPH-DEM (6.3)",
        "families": ["sph_pure_shear"],
        "scenes": ["ch6_extremes"],
        "caption": "extremes_coupling",
    },
    "results/benchmarks/sph_extremes.csv": {
        "rule": "sph_extremes_bench",
        "name": "SPH fluid alone",
        # the SPH plugin without a scene: the fluid of sph_pure_shear
        "families": [],
        "caption": "extremes_sph",
    },
}

# family -> (table, what of the family that table probes, what it does not)
COVERED_BY = {
    "bonded_compression": (
        "results/benchmarks/dem_extremes.csv",
        "the same bonded material (bond model, cohesion 1e-4..1), wall stiffness and the "
        "runner's critical-step check and refusal (dt 0.1..1.2 of critical)",
        "the uniaxial loading path (two walls, free sides)",
    ),
    "bonded_tension": (
        "results/benchmarks/dem_extremes.csv",
        "the same bonded material, wall stiffness and critical-step check",
        "tensile loading to rupture",
    ),
    "viscous_pure_shear": (
        "results/benchmarks/dem_extremes.csv",
        "the runner's critical-step check and refusal, the guards (finite state, domain, speed)",
        "the quasi-viscous matrix at extreme viscosity or stiffness (no probe yet)",
    ),
    "boudinage_pure_shear": (
        "results/benchmarks/dem_extremes.csv",
        "the bonded layer's material at extreme cohesion, the critical-step check and refusal",
        "the layer in its viscous matrix (matrix viscosity, confining force) at the extremes "
        "(no probe yet)",
    ),
    "boudinage_shear": (
        "results/benchmarks/dem_extremes.csv",
        "the layer's material (ch. 7's, material_from) at extreme cohesion, the critical-step "
        "check and refusal",
        "the sheared matrix and layer (shear rate, sub-simple confinement, the two-stage "
        "switch) at the extremes (no probe yet)",
    ),
    "sph_boudinage": (
        "results/benchmarks/coupling_extremes.csv",
        "the coupled runner's fluid at 10x below / above the thesis's viscosity range, with and "
        "without density scaling, and its refusal of unstable coupling intervals (SPH-type "
        "coupling, ch. 6.3)",
        "DEM-type coupling of the fluid to the bonded layer, the fluid's pressure and density "
        "floors, large strain (no probe yet)",
    ),
    "sph_hydrofrac": (
        "results/benchmarks/coupling_extremes.csv",
        "the coupled runner's fluid at extreme viscosity and density scaling and its refusal of "
        "unstable coupling intervals (SPH-type coupling, ch. 6.3)",
        "DEM-type coupling, the piston's speed, water-like viscosity 1e-3 Pa s in a crack (no "
        "probe yet)",
    ),
}


def family_tables() -> dict[str, str]:
    """family -> the extremes table that probes or covers it."""
    out = {f: t for t, e in EXTREMES.items() for f in e["families"]}
    out.update({f: c[0] for f, c in COVERED_BY.items()})
    return out


def uncovered(families) -> list[str]:
    """The families (names) with no extremes table of their own and no COVERED_BY entry."""
    have = family_tables()
    return sorted(f for f in families if f not in have)
