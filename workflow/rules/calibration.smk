# Stage 5 (issue 4): calibration of the DEM materials -> results/calibration/materials.csv, the
# table later chapters read (material, property, value, std, n_runs, thesis_value, ...).



localrules:
    calibration_table,


# the viscous calibration's runs at this preset: smoke one size; quick/paper three sample widths
# x three seeds x four rates (config preset_variants); materials.csv from the preset's own size
CAL_V = specs.preset_variants(config, "viscous_calibration", PRESET)


rule calibration_viscous:
    input:
        specs=PATHS.scene_run_files("viscous_calibration", CAL_V, "spec.json"),
        metas=PATHS.scene_run_files("viscous_calibration", CAL_V, "meta.json"),
        series=PATHS.scene_run_files("viscous_calibration", CAL_V, "timeseries.csv"),
    output:
        runs="results/calibration/viscous_runs.csv",
        rows="results/calibration/parts/viscous.csv",
        resolution="results/calibration/viscous_resolution.csv",
        figure=REPORT.figure("results/calibration/fig_viscous_calibration.png",
                             "viscous calibration (no thesis number)", "calibration",
                             "fig_viscous_calibration"),
    log:
        "results/calibration/viscous.log",
    resources:
        mem_mb=1000,
        runtime=5,
    script:
        "../scripts/calibration/viscous.py"


# Experiment (docs/calibration.md): dashpot length (r1+r2)/2 (thesis text) vs r1+r2 (ESyS source,
# default), micro-viscosity x4 and disc density / 4; preset's size, same seeds and rates. Its own
# target, not part of 'all'.
DASH_HALF = specs.preset_variants(config, "viscous_dashpot_half", PRESET)
ALPHA_X4 = specs.preset_variants(config, "viscous_alpha_x4", PRESET)
RHO_Q = specs.preset_variants(config, "viscous_density_quarter", PRESET)


rule calibration_viscous_dashpot:
    input:
        ref_specs=PATHS.scene_run_files("viscous_calibration", CAL_V, "spec.json"),
        ref_metas=PATHS.scene_run_files("viscous_calibration", CAL_V, "meta.json"),
        ref_series=PATHS.scene_run_files("viscous_calibration", CAL_V, "timeseries.csv"),
        exp_specs=PATHS.scene_run_files("viscous_dashpot_half", DASH_HALF, "spec.json"),
        exp_metas=PATHS.scene_run_files("viscous_dashpot_half", DASH_HALF, "meta.json"),
        exp_series=PATHS.scene_run_files("viscous_dashpot_half", DASH_HALF, "timeseries.csv"),
        x4_specs=PATHS.scene_run_files("viscous_alpha_x4", ALPHA_X4, "spec.json"),
        x4_metas=PATHS.scene_run_files("viscous_alpha_x4", ALPHA_X4, "meta.json"),
        x4_series=PATHS.scene_run_files("viscous_alpha_x4", ALPHA_X4, "timeseries.csv"),
        rho_specs=PATHS.scene_run_files("viscous_density_quarter", RHO_Q, "spec.json"),
        rho_metas=PATHS.scene_run_files("viscous_density_quarter", RHO_Q, "meta.json"),
        rho_series=PATHS.scene_run_files("viscous_density_quarter", RHO_Q, "timeseries.csv"),
    output:
        "results/calibration/viscous_dashpot_experiment.csv",
    log:
        "results/calibration/viscous_dashpot_experiment.log",
    resources:
        mem_mb=1000,
        runtime=5,
    script:
        "../scripts/calibration/viscous_dashpot.py"


# The bonded calibration of each bond model (config/calibration.yaml): esys_thesis, the
# chapters' material (quick/paper: three resolutions x three seeds), and brittle_beam, the
# previous one (the preset's size, three seeds), so that the change stays measurable.
# materials.csv: both, from the preset's own size.
CAL_BONDED = {
    model: {
        kind: (scene, specs.preset_variants(config, scene, PRESET))
        for kind, scene in (("t_", f"{prefix}_tension"), ("b_", f"{prefix}_biaxial"))
    }
    for model, prefix in (
        ("esys_thesis", "bonded_calibration"),
        ("brittle_beam", "bonded_brittle_beam"),
    )
}


rule calibration_bonded:
    input:
        unpack(
            lambda wc: {
                k: v
                for kind, (scene, variants) in CAL_BONDED[wc.model].items()
                for k, v in PATHS.series_inputs(scene, variants, kind).items()
            }
        ),
    output:
        runs="results/calibration/bonded_{model}_runs.csv",
        rows="results/calibration/parts/bonded_{model}.csv",
        resolution="results/calibration/bonded_{model}_resolution.csv",
        figure=REPORT.figure("results/calibration/fig_bonded_{model}_calibration.png",
                             "bonded calibration, {model} (no thesis number)", "calibration",
                             "fig_bonded_calibration"),
    wildcard_constraints:
        model="|".join(CAL_BONDED),
    log:
        "results/calibration/bonded_{model}.log",
    resources:
        mem_mb=1000,
        runtime=5,
    script:
        "../scripts/calibration/bonded.py"


# Experiments on the brittle_beam material (docs/calibration.md), against bonded_brittle_beam_*
# (preset's size, same seeds and confinements); their own targets, not part of 'all':
# rolling = bending/twisting moments on intact bonds only (material.rolling_resistance
# bonds_only) vs all contacts; etaroll = moments of every contact limited by material.eta_roll
# (YADE etaRoll, incremental moments) vs unlimited.
BONDED_EXPERIMENTS = {
    name: {
        kind: (scene, specs.preset_variants(config, scene, PRESET))
        for kind, scene in (
            ("ref_t_", "bonded_brittle_beam_tension"),
            ("ref_b_", "bonded_brittle_beam_biaxial"),
            ("exp_t_", f"bonded_{name}_tension"),
            ("exp_b_", f"bonded_{name}_biaxial"),
        )
    }
    for name in ("rolling", "etaroll")
}


rule calibration_bonded_experiment:
    input:
        unpack(
            lambda wc: {
                k: v
                for kind, (scene, variants) in BONDED_EXPERIMENTS[wc.name].items()
                for k, v in PATHS.series_inputs(scene, variants, kind).items()
            }
        ),
    output:
        table="results/calibration/bonded_{name}_experiment.csv",
        runs="results/calibration/bonded_{name}_runs.csv",
        figure="results/calibration/fig_bonded_{name}_experiment.png",
    wildcard_constraints:
        name="|".join(BONDED_EXPERIMENTS),
    log:
        "results/calibration/bonded_{name}_experiment.log",
    resources:
        mem_mb=1000,
        runtime=5,
    script:
        "../scripts/calibration/bonded_rolling.py"


rule calibration_table:
    input:
        parts=["results/calibration/parts/viscous.csv"]
        + expand("results/calibration/parts/bonded_{model}.csv", model=CAL_BONDED),
    output:
        REPORT.table("results/calibration/materials.csv", "materials", "calibration",
                     "table_materials"),
    log:
        "results/calibration/materials.log",
    script:
        "../scripts/calibration/table.py"


# Issue 4 item 6: our runner's overhead against bare YADE, 20k bonded particles, 1 and 2 threads,
# variants interleaved in rounds on one scene (not a timed test; a shared machine is indicative).
rule dem_overhead:
    output:
        "results/benchmarks/dem_overhead.csv",
    params:
        module="benchmarks.dem.overhead",
        steps=200,
        rounds=6,
        py=PY,
    log:
        "results/benchmarks/dem_overhead.log",
    threads: 2
    resources:
        mem_mb=4000,
        runtime=60,
    shell:
        "rm -f {output}; for t in 1 2; do OMP_NUM_THREADS=$t {params.py} -m {params.module} --threads $t"
        " --steps {params.steps} --rounds {params.rounds} --out {output} >> {log} 2>&1; done"


# Issue 4 item 7: stability at the extremes (cohesion 1e-4..1, stiff walls, dt 0.1..0.9 of the
# critical step, one above it): each case is a probe run of scene dem_extremes (config) ->
# stable / refused / failed + reason.
DEM_EXTREMES = specs.preset_variants(config, "dem_extremes", PRESET)


rule dem_extremes:
    input:
        outcomes=PATHS.scene_run_files("dem_extremes", DEM_EXTREMES, "outcome.json"),
        series=PATHS.scene_run_files("dem_extremes", DEM_EXTREMES, "outcome_timeseries.csv"),
        specs=PATHS.scene_run_files("dem_extremes", DEM_EXTREMES, "spec.json"),
    output:
        REPORT.extremes("results/benchmarks/dem_extremes.csv"),
    log:
        "results/benchmarks/dem_extremes.log",
    script:
        "../scripts/calibration/extremes.py"
