# Issue 13 (thesis ch. 8): boudinage under simple and sub-simple shear, DEM only.
# Runs are the `simulate` rule's (scenes ch8_*, variants of the preset), except the second
# stages of the two-stage runs (`continue_from`): `ch8_simulate_continued` continues the first
# stage's run from its final state (O.save), a declared input (the first stage is a
# dependency). Per-run analysis tables in results/tables/ch8/<scene>/<variant>/, chapter tables, claims and figures
# fig_8_NN.png. Input paths: workflow/scripts/ch8/inputs.py; run_inputs: workflow/runs.py.

from workflow.scripts.ch8.inputs import KIND as CH8_KIND, Ch8Inputs  # noqa: E402

CH8 = Ch8Inputs(config, PRESET, RUNS, RUN_ROOT)
CH8_VARIANTS = CH8.variants
CH8_CONTINUED = CH8.continued


localrules:
    ch8,


rule ch8:
    # everything of chapter 8 at the chosen preset
    input:
        "results/claims/ch8.csv",
        "results/tables/jeffery_8.csv",
        "results/tables/verification_8.csv",
        "results/tables/table_8_3.csv",
        "results/tables/ch8_cost.csv",
        [f"results/figures/fig_8_{n:02d}.png" for n in (6, 7, 9, 10, 11, 13, 14, 16, 17, 18,
                                                         24, 25, 26)],
        [f"results/figures/fig_8_{n:02d}.png" for n in (15, 19, 20, 27, 30, 31, 32, 33, 34,
                                                         35) if PRESET != "smoke"],


if CH8_CONTINUED:

    ruleorder: ch8_simulate_continued > simulate

    rule ch8_simulate_continued:
        # a second stage: the runner loads the first stage's final state (O.save at its last
        # step: snapshots/final_state.yade.gz) and continues it with this stage's loading
        # (scenes/run_scene.py, scenes/ch8.py continue_boudinage_shear)
        input:
            spec=PATHS.run_path("spec.json"),
            state=lambda wc: f"{CH8.first_stage(wc)}/snapshots",
            state_meta=lambda wc: f"{CH8.first_stage(wc)}/meta.json",
        output:
            meta=PATHS.run_path("meta.json"),
            timeseries=PATHS.run_path("timeseries.csv"),
            events=PATHS.run_path("events.csv"),
            snapshots=directory(PATHS.run_path("snapshots")),
        wildcard_constraints:
            scene="|".join(CH8_CONTINUED),
        params:
            out=lambda wc, output: str(Path(output.meta).parent),
            py=PY,
            state=lambda wc, input: f"{input.state}/final_state.yade.gz",
        log:
            PATHS.run_path("run.log"),
        benchmark:
            PATHS.run_path("benchmark.tsv")
        threads: config.get("threads_per_run", 1)
        resources:
            mem_mb=8000,
            runtime=1440,
        shell:
            "OMP_NUM_THREADS={threads} {params.py} -m scenes.run_scene --spec {input.spec}"
            " --state {params.state} --out {params.out} --threads {threads} >> {log} 2>&1"


rule ch8_run_analysis:
    input:
        spec=PATHS.run_path("spec.json"),
        snapshots=PATHS.run_path("snapshots"),
        meta=PATHS.run_path("meta.json"),
        events=PATHS.run_path("events.csv"),
        series=PATHS.run_path("timeseries.csv"),
    output:
        summary="results/tables/ch8/{scene}/{variant}/summary.json",
        series="results/tables/ch8/{scene}/{variant}/series.csv",
        detail="results/tables/ch8/{scene}/{variant}/detail.csv",
        extra="results/tables/ch8/{scene}/{variant}/extra.csv",
    wildcard_constraints:
        scene="ch8_[a-z_]+",
    params:
        kind=lambda wc: CH8_KIND[wc.scene],
    log:
        "results/tables/ch8/{scene}/{variant}/analysis.log",
    resources:
        mem_mb=2000,
        runtime=10,
    script:
        "../scripts/ch8/run_analysis.py"


rule ch8_tables:
    # per-run summaries -> ch8_runs.csv, jeffery_8.csv, verification_8.csv, table_8_3.csv,
    # ch8_cost.csv and the claims
    input:
        summaries=CH8.tables("summary.json"),
        series=CH8.tables("series.csv"),
        details=CH8.tables("detail.csv"),
    output:
        runs="results/tables/ch8_runs.csv",
        jeffery=REPORT.table("results/tables/jeffery_8.csv", "Jeffery 8", "ch8",
                             "table_jeffery_8", scenes=["ch8_jeffery"]),
        verification=REPORT.table("results/tables/verification_8.csv", "verification 8",
                                  "ch8", "table_verification_8",
                                  scenes=["ch8_verify_simple", "ch8_verify_subsimple",
                                          "ch8_verify_subsimple_pl"]),
        table_8_3=REPORT.table("results/tables/table_8_3.csv", "Table 8-3", "ch8",
                               "table_8_3", scenes=["ch8_rate", "ch8_layer"]),
        cost=REPORT.table("results/tables/ch8_cost.csv", "ch8 cost", "ch8", "table_ch8_cost",
                          scenes=list(CH8_VARIANTS), sub="Cost"),
        claims="results/claims/ch8.csv",
    log:
        "results/tables/ch8_tables.log",
    script:
        "../scripts/ch8/tables.py"


# ---- figures (parameters in each figure's caption) ----

rule fig_8_verify_series:
    # 8-06 simple shear, 8-09 sub-simple: strain vs time and the fitted line
    input:
        unpack(run_inputs(lambda wc: CH8.metas(
            {"06": "ch8_verify_simple", "09": "ch8_verify_subsimple_pl"}[wc.n]))),
        markers=lambda wc: CH8.tables("series.csv", [
            {"06": "ch8_verify_simple", "09": "ch8_verify_subsimple_pl"}[wc.n]]),
    output:
        REPORT.figure("results/figures/fig_8_{n}.png", "8-{n}", "ch8", "fig_8"),
    wildcard_constraints:
        n="06|09",
    params:
        title=lambda wc: {"06": "Fig 8-6: shear strain vs time, simple shear of the matrix",
                          "09": "Fig 8-9: strain and shear strain vs time, sub-simple shear"}[
                              wc.n],
    log:
        "results/figures/fig_8_{n}.log",
    script:
        "../scripts/ch8/fig_strain_time.py"


rule fig_8_markers:
    # 8-07 simple, 8-10 sub-simple: passive marker lines, initial and final
    input:
        unpack(run_inputs(lambda wc: CH8.metas(
            {"07": "ch8_verify_simple", "10": "ch8_verify_subsimple_pl"}[wc.n]))),
    output:
        REPORT.figure("results/figures/fig_8_{n}.png", "8-{n}", "ch8", "fig_8"),
    wildcard_constraints:
        n="07|10",
    params:
        title=lambda wc: {"07": "Fig 8-7: passive markers, simple shear of the matrix",
                          "10": "Fig 8-10: passive markers, sub-simple shear"}[wc.n],
    log:
        "results/figures/fig_8_{n}.log",
    script:
        "../scripts/ch8/fig_markers.py"


rule fig_8_11:
    # particle velocities of the interior and the flow apophyses (sub-simple and simple)
    input:
        unpack(run_inputs(CH8.metas("ch8_verify_subsimple_pl") + CH8.metas("ch8_verify_subsimple")
                          + CH8.metas("ch8_verify_simple"))),
        flow=CH8.tables("extra.csv", ["ch8_verify_subsimple_pl", "ch8_verify_subsimple",
                                      "ch8_verify_simple"]),
    output:
        REPORT.figure("results/figures/fig_8_11.png", "8-11", "ch8", "fig_8"),
    params:
        title="Fig 8-8 / 8-11: particle velocities and flow apophyses (interior fit)",
    log:
        "results/figures/fig_8_11.log",
    script:
        "../scripts/ch8/fig_flow.py"


rule fig_8_jeffery:
    # 8-13 rotation vs time, 8-14 vs Jeffery's solution
    input:
        unpack(run_inputs(CH8.metas("ch8_jeffery"))),
        rotation=CH8.tables("series.csv", ["ch8_jeffery"]),
        jeffery="results/tables/jeffery_8.csv",
    output:
        REPORT.figure("results/figures/fig_8_{n}.png", "8-{n}", "ch8", "fig_8"),
    wildcard_constraints:
        n="13|14",
    params:
        mode=lambda wc: {"13": "time", "14": "jeffery"}[wc.n],
        title=lambda wc: {"13": "Fig 8-13: rigid block rotation vs time",
                          "14": "Fig 8-14: rigid block rotation vs Jeffery (1922)"}[wc.n],
    log:
        "results/figures/fig_8_{n}.log",
    script:
        "../scripts/ch8/fig_jeffery.py"


CH8_STATES = {
    # figure: (scene, variant filter, mode)
    "15": ("ch8_layer", lambda v: v == "d10.c0.005.s1", "evolution"),
    "16": ("ch8_layer", lambda v: v.endswith(".s1"), "final"),
    "19": ("ch8_layer", lambda v: v.startswith("d15.") and v.endswith(".s1"), "final"),
    "20": ("ch8_rate", lambda v: v.endswith(".s1"), "final"),
    "27": ("ch8_indip", lambda v: v.endswith(".s1"), "final"),
    "30": ("ch8_subsimple", lambda v: v.startswith("left.") and v.endswith(".s1"), "final"),
    "31": ("ch8_subsimple", lambda v: v.startswith("right."), "final"),
    "32": ("ch8_two_stage", lambda v: v == "s1", "evolution"),
    "33": ("ch8_one_stage", lambda v: v == "s1", "evolution"),
    "34": ("ch8_simple_stage", lambda v: v == "s1", "evolution"),
}


rule fig_8_states:
    input:
        unpack(run_inputs(lambda wc: CH8.metas(CH8_STATES[wc.n][0], CH8_STATES[wc.n][1]))),
    output:
        REPORT.figure("results/figures/fig_8_{n}.png", "8-{n}", "ch8", "fig_8"),
    wildcard_constraints:
        n="|".join(CH8_STATES),
    params:
        mode=lambda wc: CH8_STATES[wc.n][2],
        title=lambda wc: f"Fig 8-{int(wc.n)}: {CH8_STATES[wc.n][0]} ({CH8_STATES[wc.n][2]})",
    log:
        "results/figures/fig_8_{n}.log",
    script:
        "../scripts/ch8/fig_states.py"


rule fig_8_35:
    # pure shear, sub-simple in one and two stages, simple shear: final states, seed 1
    input:
        unpack(run_inputs([f"{RUN_ROOT}/{s}/s1/meta.json" for s in
                           ("ch8_pure_stage", "ch8_one_stage", "ch8_two_stage",
                            "ch8_simple_stage")])),
    output:
        REPORT.figure("results/figures/fig_8_35.png", "8-35", "ch8", "fig_8"),
    params:
        mode="final",
        title="Fig 8-35: pure shear, sub-simple (one stage), pure then simple (two stages), "
              "simple shear (seed 1)",
    log:
        "results/figures/fig_8_35.log",
    script:
        "../scripts/ch8/fig_states.py"


CH8_PLOTS = {
    # figure: (scenes, csv, x, y, title)
    "17": (["ch8_layer"], "summary.json", "dip", "total_separation",
           "Fig 8-17: total separation of the blocks vs dip, by cohesion"),
    "18": (["ch8_layer"], "summary.json", "dip", "block_length_mean",
           "Fig 8-18: mean block length vs dip, by cohesion"),
    "24": (["ch8_rate", "ch8_layer"], "timeseries", "time", "n_bonds",
           "Fig 8-24: bonds in the layer vs time, strain-rate series (dip 15, c = 0.005)"),
    "25": (["ch8_layer"], "series.csv", "lambda_m", "lambda_b",
           "Fig 8-25: boudinage strain lambda_b vs bulk strain lambda_m"),
    "26": (["ch8_layer"], "series.csv", "lambda_m", "delta",
           "Fig 8-26: departure factor delta vs bulk strain lambda_m"),
}


rule fig_8_plots:
    input:
        unpack(run_inputs(lambda wc: [f"{RUN_ROOT}/{s}/{v}/meta.json"
                                      for s, v in CH8.plot_runs(wc.n, CH8_PLOTS[wc.n][0])])),
        tables=lambda wc: [CH8.table(s, v, "series.csv") for s, v in CH8.plot_runs(wc.n, CH8_PLOTS[wc.n][0])],
        summaries=lambda wc: [CH8.table(s, v, "summary.json") for s, v in CH8.plot_runs(wc.n, CH8_PLOTS[wc.n][0])],
    output:
        REPORT.figure("results/figures/fig_8_{n}.png", "8-{n}", "ch8", "fig_8"),
    wildcard_constraints:
        n="|".join(CH8_PLOTS),
    params:
        source=lambda wc: CH8_PLOTS[wc.n][1],
        x=lambda wc: CH8_PLOTS[wc.n][2],
        y=lambda wc: CH8_PLOTS[wc.n][3],
        title=lambda wc: CH8_PLOTS[wc.n][4],
    log:
        "results/figures/fig_8_{n}.log",
    script:
        "../scripts/ch8/fig_plot.py"
