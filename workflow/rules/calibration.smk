# Stage 5 (issue 4): calibration of the DEM materials -> results/calibration/materials.csv, the
# table later chapters read (material, property, value, std, n_runs, thesis_value, ...).
# Include from the Snakefile after simulate.smk:  include: "workflow/rules/calibration.smk"


localrules:
    calibration_table,


rule calibration_viscous:
    input:
        specs=specs.family_run_files(RUNS, "viscous_pure_shear", "spec.json"),
        metas=specs.family_run_files(RUNS, "viscous_pure_shear", "meta.json"),
        series=specs.family_run_files(RUNS, "viscous_pure_shear", "timeseries.csv"),
    output:
        runs="results/calibration/viscous_runs.csv",
        rows="results/calibration/parts/viscous.csv",
        figure="results/calibration/fig_viscous_calibration.png",
    log:
        "results/calibration/viscous.log",
    resources:
        mem_mb=1000,
        runtime=5,
    script:
        "../scripts/calibration_viscous.py"


# the bonded calibration's runs at this preset: smoke one size and seed; quick/paper three
# resolutions x three seeds (config preset_variants); materials.csv from the preset's own size
CAL_T = specs.preset_variants(config, "bonded_calibration_tension", PRESET)
CAL_B = specs.preset_variants(config, "bonded_calibration_biaxial", PRESET)


rule calibration_bonded:
    input:
        t_specs=specs.scene_run_files("bonded_calibration_tension", CAL_T, "spec.json"),
        t_metas=specs.scene_run_files("bonded_calibration_tension", CAL_T, "meta.json"),
        t_series=specs.scene_run_files("bonded_calibration_tension", CAL_T, "timeseries.csv"),
        b_specs=specs.scene_run_files("bonded_calibration_biaxial", CAL_B, "spec.json"),
        b_metas=specs.scene_run_files("bonded_calibration_biaxial", CAL_B, "meta.json"),
        b_series=specs.scene_run_files("bonded_calibration_biaxial", CAL_B, "timeseries.csv"),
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
        "../scripts/calibration_bonded.py"


rule calibration_table:
    input:
        parts=["results/calibration/parts/viscous.csv", "results/calibration/parts/bonded.csv"],
    output:
        "results/calibration/materials.csv",
    log:
        "results/calibration/materials.log",
    script:
        "../scripts/calibration_table.py"


# Issue 4 item 6: our runner's overhead against bare YADE, 20k bonded particles, 1 and 2 threads,
# variants interleaved in rounds on one scene (not a timed test; a shared machine is indicative).
rule dem_overhead:
    output:
        "results/benchmarks/dem_overhead.csv",
    params:
        script=ROOT / "yade_scripts/bench_overhead.py",
        steps=100,
        rounds=5,
        py=PY,
    log:
        "results/benchmarks/dem_overhead.log",
    threads: 2
    resources:
        mem_mb=4000,
        runtime=60,
    shell:
        "rm -f {output}; for t in 1 2; do OMP_NUM_THREADS=$t {params.py} {params.script} --threads $t"
        " --steps {params.steps} --rounds {params.rounds} --out {output} >> {log} 2>&1; done"


# Issue 4 item 7: stability at the extremes (cohesion 1e-4..1, stiff walls, dt 0.1..0.9 of the
# critical step, one above it): each case run by the runner -> stable / refused / failed + reason.
rule dem_extremes:
    output:
        "results/benchmarks/dem_extremes.csv",
    params:
        script=ROOT / "yade_scripts/bench_extremes.py",
        workdir="results/benchmarks/dem_extremes_work",
        steps=12000,
        py=PY,
    log:
        "results/benchmarks/dem_extremes.log",
    threads: 1
    resources:
        mem_mb=2000,
        runtime=30,
    shell:
        "{params.py} {params.script} --out {output} --workdir {params.workdir}"
        " --steps {params.steps} > {log} 2>&1"
