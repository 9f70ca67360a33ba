# Issue 5 (thesis 6.3, Figs 6-6, 6-7): pure-shear viscosity verification of the coupled SPH-DEM
# model, the coupling speed/accuracy benchmark and the stability extremes.
# The runs are the `simulate` rule's (scene ch6_pure_shear, variants of the preset).

CH6 = "ch6_pure_shear"
CH6_VARIANTS = specs.preset_variants(config, CH6, PRESET)


localrules:
    ch6_viscosity_table,
    fig_6_6,
    fig_6_7,


rule ch6_viscosity_table:
    input:
        metas=PATHS.scene_run_files(CH6, CH6_VARIANTS, "meta.json"),
        series=PATHS.scene_run_files(CH6, CH6_VARIANTS, "timeseries.csv"),
    output:
        runs="results/tables/pure_shear_6_3_runs.csv",
        table=REPORT.table("results/tables/viscosity_6_3.csv", "viscosity 6.3", "ch6",
                           "table_viscosity_6_3"),
    log:
        "results/tables/viscosity_6_3.log",
    script:
        "../scripts/ch6/viscosity_table.py"


rule fig_6_6:
    input:
        runs="results/tables/pure_shear_6_3_runs.csv",
        series=PATHS.scene_run_files(CH6, CH6_VARIANTS, "timeseries.csv"),
        specs=PATHS.scene_run_files(CH6, CH6_VARIANTS, "spec.json"),
    output:
        REPORT.figure("results/figures/fig_6_6.png", "6-6", "ch6", "fig_6_6"),
    params:
        viscosity=1000.0,
    log:
        "results/figures/fig_6_6.log",
    script:
        "../scripts/ch6/fig_6_6.py"


rule fig_6_7:
    input:
        runs="results/tables/pure_shear_6_3_runs.csv",
        table="results/tables/viscosity_6_3.csv",
    output:
        REPORT.figure("results/figures/fig_6_7.png", "6-7", "ch6", "fig_6_7", scenes=[CH6]),
    log:
        "results/figures/fig_6_7.log",
    script:
        "../scripts/ch6/fig_6_7.py"


# the coupling benchmark's and the extremes' cases are probe runs of scenes ch6_coupling_bench
# and ch6_extremes (config/ch6.yaml)
CH6_BENCH = specs.preset_variants(config, "ch6_coupling_bench", PRESET)
CH6_EXTREMES = specs.preset_variants(config, "ch6_extremes", PRESET)



rule ch6_coupling_benchmark:
    input:
        **PATHS.probe_inputs("ch6_coupling_bench", CH6_BENCH),
    output:
        "results/benchmarks/coupling.csv",
    params:
        quick_nx=RUNS[(CH6, "mu1000_s100")]["block"]["nx"],
        bench_steps=20,
        bench_rounds=100,
        py=PY,
    threads: 1
    log:
        "results/benchmarks/coupling.log",
    script:
        "../scripts/ch6/benchmark.py"


rule ch6_extremes:
    input:
        **PATHS.probe_inputs("ch6_extremes", CH6_EXTREMES),
    output:
        REPORT.extremes("results/benchmarks/coupling_extremes.csv"),
    log:
        "results/benchmarks/coupling_extremes.log",
    script:
        "../scripts/ch6/extremes.py"


rule ch6_all:
    input:
        "results/figures/fig_6_6.png",
        "results/figures/fig_6_7.png",
        "results/tables/viscosity_6_3.csv",
        "results/benchmarks/coupling.csv",
        "results/benchmarks/coupling_extremes.csv",
