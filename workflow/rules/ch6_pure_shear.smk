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
        table="results/tables/viscosity_6_3.csv",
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
        "results/figures/fig_6_6.png",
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
        "results/figures/fig_6_7.png",
    log:
        "results/figures/fig_6_7.log",
    script:
        "../scripts/ch6/fig_6_7.py"


# resolution levels (fluid particles across) of the benchmark, per preset
CH6_BENCH = {"smoke": [6, 8, 10], "quick": [10, 20, 30], "paper": [10, 20, 40]}
# coupling intervals k (fluid sub-steps per YADE step) benchmarked at the preset's resolution
CH6_INTERVALS = {"smoke": [1, 2], "quick": [1, 2, 4, 8], "paper": [1, 2, 4, 8]}


rule ch6_coupling_benchmark:
    input:
        spec=f"{RUN_ROOT}/{CH6}/mu1000_s100/spec.json",
    output:
        "results/benchmarks/coupling.csv",
    params:
        resolutions=CH6_BENCH[PRESET],
        intervals=CH6_INTERVALS[PRESET],
        quick_nx=RUNS[(CH6, "mu1000_s100")]["block"]["nx"],
        bench_steps=20,
        bench_rounds=100,
        py=PY,
        work="results/benchmarks/coupling_runs",
    threads: 1
    log:
        "results/benchmarks/coupling.log",
    script:
        "../scripts/ch6/benchmark.py"


rule ch6_extremes:
    input:
        spec=f"{RUN_ROOT}/{CH6}/mu1000_s100/spec.json",
    output:
        "results/benchmarks/coupling_extremes.csv",
    params:
        py=PY,
        work="results/benchmarks/coupling_extremes_runs",
    threads: 1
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
