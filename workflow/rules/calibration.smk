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
        figure="results/calibration/fig_viscous_calibration.png",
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


# the bonded calibration's runs at this preset: smoke one size and seed; quick/paper three
# resolutions x three seeds (config preset_variants); materials.csv from the preset's own size
CAL_T = specs.preset_variants(config, "bonded_calibration_tension", PRESET)
CAL_B = specs.preset_variants(config, "bonded_calibration_biaxial", PRESET)


rule calibration_bonded:
    input:
        t_specs=PATHS.scene_run_files("bonded_calibration_tension", CAL_T, "spec.json"),
        t_metas=PATHS.scene_run_files("bonded_calibration_tension", CAL_T, "meta.json"),
        t_series=PATHS.scene_run_files("bonded_calibration_tension", CAL_T, "timeseries.csv"),
        b_specs=PATHS.scene_run_files("bonded_calibration_biaxial", CAL_B, "spec.json"),
        b_metas=PATHS.scene_run_files("bonded_calibration_biaxial", CAL_B, "meta.json"),
        b_series=PATHS.scene_run_files("bonded_calibration_biaxial", CAL_B, "timeseries.csv"),
    output:
        runs="results/calibration/bonded_runs.csv",
        rows="results/calibration/parts/bonded.csv",
        resolution="results/calibration/bonded_resolution.csv",
        figure="results/calibration/fig_bonded_calibration.png",
    log:
        "results/calibration/bonded.log",
    resources:
        mem_mb=1000,
        runtime=5,
    script:
        "../scripts/calibration/bonded.py"


# Experiment (docs/calibration.md): bending/twisting moments on intact bonds only
# (material.rolling_resistance bonds_only) vs all contacts (default), preset's size, same seeds
# and confinements. Its own target, not part of 'all'.
RR_T = specs.preset_variants(config, "bonded_rolling_tension", PRESET)
RR_B = specs.preset_variants(config, "bonded_rolling_biaxial", PRESET)


rule calibration_bonded_rolling:
    input:
        ref_t_specs=PATHS.scene_run_files("bonded_calibration_tension", CAL_T, "spec.json"),
        ref_t_metas=PATHS.scene_run_files("bonded_calibration_tension", CAL_T, "meta.json"),
        ref_t_series=PATHS.scene_run_files("bonded_calibration_tension", CAL_T, "timeseries.csv"),
        ref_b_specs=PATHS.scene_run_files("bonded_calibration_biaxial", CAL_B, "spec.json"),
        ref_b_metas=PATHS.scene_run_files("bonded_calibration_biaxial", CAL_B, "meta.json"),
        ref_b_series=PATHS.scene_run_files("bonded_calibration_biaxial", CAL_B, "timeseries.csv"),
        exp_t_specs=PATHS.scene_run_files("bonded_rolling_tension", RR_T, "spec.json"),
        exp_t_metas=PATHS.scene_run_files("bonded_rolling_tension", RR_T, "meta.json"),
        exp_t_series=PATHS.scene_run_files("bonded_rolling_tension", RR_T, "timeseries.csv"),
        exp_b_specs=PATHS.scene_run_files("bonded_rolling_biaxial", RR_B, "spec.json"),
        exp_b_metas=PATHS.scene_run_files("bonded_rolling_biaxial", RR_B, "meta.json"),
        exp_b_series=PATHS.scene_run_files("bonded_rolling_biaxial", RR_B, "timeseries.csv"),
    output:
        table="results/calibration/bonded_rolling_experiment.csv",
        runs="results/calibration/bonded_rolling_runs.csv",
        figure="results/calibration/fig_bonded_rolling_experiment.png",
    log:
        "results/calibration/bonded_rolling_experiment.log",
    resources:
        mem_mb=1000,
        runtime=5,
    script:
        "../scripts/calibration/bonded_rolling.py"


# Experiment 2 (docs/calibration.md): moments of every contact limited by material.eta_roll
# (YADE etaRoll, incremental moments) vs unlimited (default). Same script; not part of 'all'.
ETA_T = specs.preset_variants(config, "bonded_etaroll_tension", PRESET)
ETA_B = specs.preset_variants(config, "bonded_etaroll_biaxial", PRESET)


rule calibration_bonded_etaroll:
    input:
        ref_t_specs=PATHS.scene_run_files("bonded_calibration_tension", CAL_T, "spec.json"),
        ref_t_metas=PATHS.scene_run_files("bonded_calibration_tension", CAL_T, "meta.json"),
        ref_t_series=PATHS.scene_run_files("bonded_calibration_tension", CAL_T, "timeseries.csv"),
        ref_b_specs=PATHS.scene_run_files("bonded_calibration_biaxial", CAL_B, "spec.json"),
        ref_b_metas=PATHS.scene_run_files("bonded_calibration_biaxial", CAL_B, "meta.json"),
        ref_b_series=PATHS.scene_run_files("bonded_calibration_biaxial", CAL_B, "timeseries.csv"),
        exp_t_specs=PATHS.scene_run_files("bonded_etaroll_tension", ETA_T, "spec.json"),
        exp_t_metas=PATHS.scene_run_files("bonded_etaroll_tension", ETA_T, "meta.json"),
        exp_t_series=PATHS.scene_run_files("bonded_etaroll_tension", ETA_T, "timeseries.csv"),
        exp_b_specs=PATHS.scene_run_files("bonded_etaroll_biaxial", ETA_B, "spec.json"),
        exp_b_metas=PATHS.scene_run_files("bonded_etaroll_biaxial", ETA_B, "meta.json"),
        exp_b_series=PATHS.scene_run_files("bonded_etaroll_biaxial", ETA_B, "timeseries.csv"),
    output:
        table="results/calibration/bonded_etaroll_experiment.csv",
        runs="results/calibration/bonded_etaroll_runs.csv",
        figure="results/calibration/fig_bonded_etaroll_experiment.png",
    log:
        "results/calibration/bonded_etaroll_experiment.log",
    resources:
        mem_mb=1000,
        runtime=5,
    script:
        "../scripts/calibration/bonded_rolling.py"


rule calibration_table:
    input:
        parts=["results/calibration/parts/viscous.csv", "results/calibration/parts/bonded.csv"],
    output:
        "results/calibration/materials.csv",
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
        "results/benchmarks/dem_extremes.csv",
    log:
        "results/benchmarks/dem_extremes.log",
    script:
        "../scripts/calibration/extremes.py"
