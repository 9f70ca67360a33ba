# Issue 14 (thesis 6.4, 6.5): SPH-DEM boudinage and hydraulic fracturing against the fluid
# viscosity. The runs are the `simulate` rule's (scenes ch6_boudinage, ch6_hydrofrac, variants
# of the preset); per-run tables in results/tables/ch6/<scene>/<variant>/, the chapter's run and
# cost tables, the claims results/claims/ch6.csv and figures fig_6_09 .. fig_6_17.

CH6_BOUD, CH6_HF = BOUDINAGE, HYDROFRAC
CH6_VAR = {s: specs.preset_variants(config, s, PRESET) for s in (CH6_BOUD, CH6_HF)}


# the runs the rules read (workflow/ch6_runs.py): variants by viscosity, figure runs, summaries
CH6_RUNS = Ch6Runs(RUNS, CH6_VAR, PATHS)
CH6_FIG_RUN = CH6_RUNS.fig_runs()


localrules:
    ch6,


rule ch6:
    # everything of chapter 6 at the chosen preset: the 6.3 verification's table and figures
    # (ch6_pure_shear.smk; its benchmark and extremes: ch6_all), 6.4 and 6.5
    input:
        "results/tables/viscosity_6_3.csv",
        "results/figures/fig_6_6.png",
        "results/figures/fig_6_7.png",
        "results/claims/ch6.csv",
        "results/tables/ch6_runs.csv",
        "results/tables/ch6_cost.csv",
        [f"results/figures/fig_6_{n:02d}.png" for n in range(9, 18)],


# the run's files a per-run analysis reads
CH6_RUN_FILES = {"spec": PATHS.run_path("spec.json"), "meta": PATHS.run_path("meta.json"),
                 "events": PATHS.run_path("events.csv"),
                 "series": PATHS.run_path("timeseries.csv"),
                 "snapshots": PATHS.run_path("snapshots")}


rule ch6_hydrofrac_analysis:
    input:
        **CH6_RUN_FILES,
    output:
        summary="results/tables/ch6/{scene}/{variant}/summary.json",
        tips="results/tables/ch6/{scene}/{variant}/tips.csv",
    wildcard_constraints:
        scene=CH6_HF,
    log:
        "results/tables/ch6/{scene}/{variant}/analysis.log",
    resources:
        mem_mb=2000,
        runtime=10,
    script:
        "../scripts/ch6/hydrofrac_run.py"


rule ch6_boudinage_analysis:
    input:
        **CH6_RUN_FILES,
    output:
        summary="results/tables/ch6/{scene}/{variant}/summary.json",
        blocks="results/tables/ch6/{scene}/{variant}/blocks.csv",
    wildcard_constraints:
        scene=CH6_BOUD,
    log:
        "results/tables/ch6/{scene}/{variant}/analysis.log",
    resources:
        mem_mb=2000,
        runtime=10,
    script:
        "../scripts/ch6/boudinage_run.py"


rule ch6_tables:
    input:
        summaries=CH6_RUNS.summaries(CH6_BOUD) + CH6_RUNS.summaries(CH6_HF),
    output:
        runs="results/tables/ch6_runs.csv",
        cost=REPORT.table("results/tables/ch6_cost.csv", "ch6 cost", "ch6", "table_ch6_cost",
                          scenes=[CH6_BOUD, CH6_HF], sub="Cost"),
        claims="results/claims/ch6.csv",
    log:
        "results/tables/ch6_tables.log",
    script:
        "../scripts/ch6/tables.py"


rule fig_6_states:
    # set-up (6-09, 6-12), evolution (6-10 at mu = 1, 6-13 at mu = 0.5), the viscosity series
    # (6-11: seed 1 at the comparison state; 6-14: four viscosities at the Fig 6-17 step)
    input:
        unpack(run_inputs(lambda wc: CH6_RUNS.state_metas(wc.n))),
        events=lambda wc: [str(Path(m).with_name("events.csv")) for m in CH6_RUNS.state_metas(wc.n)],
    output:
        REPORT.figure("results/figures/fig_6_{n}.png", "6-{n}", "ch6", "fig_6_states"),
    wildcard_constraints:
        n="09|1[01234]",
    params:
        family=lambda wc: "boudinage" if wc.n in ("09", "10", "11") else "hydrofrac",
        mode=lambda wc: {"09": "setup", "12": "setup", "10": "evolution",
                         "13": "evolution"}.get(wc.n, "series"),
        title=lambda wc: {
            "09": "Fig 6-9: three-layer boudinage set-up",
            "10": f"Fig 6-10: evolution, {CH6_FIG_RUN['10'][1]} (layer coloured by u_x)",
            "11": "Fig 6-11: the viscosity series at the comparison strain (seed 1)",
            "12": "Fig 6-12: hydraulic fracturing set-up (notch, pump, piston)",
            "13": f"Fig 6-13: evolution, {CH6_FIG_RUN['13'][1]} (red: discs that lost a bond)",
            "14": "Fig 6-14: four viscosities at one step (seed 1)"}[wc.n],
    log:
        "results/figures/fig_6_{n}.log",
    script:
        "../scripts/ch6/fig_states.py"


rule fig_6_crack:
    # 6-15 tip depth against time, 6-16 arrival time against viscosity, 6-17 aspect ratio
    input:
        summaries=CH6_RUNS.summaries(CH6_HF),
        tips=[f"results/tables/ch6/{CH6_HF}/{v}/tips.csv" for v in CH6_VAR[CH6_HF]],
    output:
        REPORT.figure("results/figures/fig_6_{n}.png", "6-{n}", "ch6", "fig_6_crack",
                      scenes=[CH6_HF]),
    wildcard_constraints:
        n="1[567]",
    params:
        mode=lambda wc: {"15": "tip", "16": "arrival", "17": "aspect"}[wc.n],
        title=lambda wc: {"15": "Fig 6-15: crack tip depth against time",
                          "16": "Fig 6-16: time to reach the model bottom",
                          "17": "Fig 6-17: crack aspect ratio against viscosity"}[wc.n],
    log:
        "results/figures/fig_6_{n}.log",
    script:
        "../scripts/ch6/fig_crack.py"
