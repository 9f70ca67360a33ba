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


rule calibration_bonded:
    input:
        t_specs=specs.family_run_files(RUNS, "bonded_tension", "spec.json"),
        t_metas=specs.family_run_files(RUNS, "bonded_tension", "meta.json"),
        t_series=specs.family_run_files(RUNS, "bonded_tension", "timeseries.csv"),
        b_specs=specs.family_run_files(RUNS, "bonded_biaxial", "spec.json"),
        b_metas=specs.family_run_files(RUNS, "bonded_biaxial", "meta.json"),
        b_series=specs.family_run_files(RUNS, "bonded_biaxial", "timeseries.csv"),
    output:
        runs="results/calibration/bonded_runs.csv",
        rows="results/calibration/parts/bonded.csv",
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


# Issue 4 item 6: our runner's overhead against bare YADE, 20k bonded particles, 1 and 2 threads
# (not a timed test; numbers from a shared machine are indicative).
rule dem_overhead:
    output:
        "results/benchmarks/dem_overhead.csv",
    params:
        script=ROOT / "yade_scripts/bench_overhead.py",
        steps=300,
        py=PY,
    log:
        "results/benchmarks/dem_overhead.log",
    threads: 2
    resources:
        mem_mb=4000,
        runtime=60,
    shell:
        "rm -f {output}; for t in 1 2; do OMP_NUM_THREADS=$t {params.py} {params.script} --threads $t"
        " --steps {params.steps} --out {output} >> {log} 2>&1; done"
