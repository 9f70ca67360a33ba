# Stage 3: pure reductions of run outputs to tables (analysis/).


rule stress_strain:
    input:
        spec=PATHS.run_path("spec.json"),
        meta=PATHS.run_path("meta.json"),
        ts=PATHS.run_path("timeseries.csv"),
    output:
        table="results/tables/{scene}/{variant}_stress_strain.csv",
        summary="results/tables/{scene}/{variant}_summary.csv",
    log:
        "results/tables/{scene}/{variant}_stress_strain.log",
    resources:
        mem_mb=1000,
        runtime=5,
    script:
        "../scripts/common/stress_strain_table.py"
