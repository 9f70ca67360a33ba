# Stage 5 (issue 4): calibration of the DEM materials -> results/calibration/materials.csv, the
# table later chapters read (material, property, value, std, n_runs, thesis_value, ...).
# Include from the Snakefile after simulate.smk:  include: "workflow/rules/calibration.smk"


def _family_runs(family, name):
    return [f"results/runs/{s}/{v}/{name}" for (s, v), spec in RUNS.items()
            if spec["family"] == family]


localrules:
    calibration_table,


rule calibration_viscous:
    input:
        specs=_family_runs("viscous_pure_shear", "spec.json"),
        metas=_family_runs("viscous_pure_shear", "meta.json"),
        series=_family_runs("viscous_pure_shear", "timeseries.csv"),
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
        t_specs=_family_runs("bonded_tension", "spec.json"),
        t_metas=_family_runs("bonded_tension", "meta.json"),
        t_series=_family_runs("bonded_tension", "timeseries.csv"),
        b_specs=_family_runs("bonded_biaxial", "spec.json"),
        b_metas=_family_runs("bonded_biaxial", "meta.json"),
        b_series=_family_runs("bonded_biaxial", "timeseries.csv"),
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
    log:
        "results/benchmarks/dem_overhead.log",
    threads: 2
    resources:
        mem_mb=4000,
        runtime=60,
    shell:
        "rm -f {output}; for t in 1 2; do OMP_NUM_THREADS=$t {PY} {params.script} --threads $t"
        " --steps {params.steps} --out {output} >> {log} 2>&1; done"
