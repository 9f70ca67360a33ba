# Issue 6 (thesis ch. 7): oblique boudinage under pure shear, ductile matrix (DEM only).
# Runs are the `simulate` rule's (scenes ch7_*, variants of the preset); per-run analysis tables
# in results/tables/ch7/<scene>/<variant>/, chapter tables, claims and figures fig_7_NN.png.

CH7_SCENES = ["ch7_structure", "ch7_cohesion", "ch7_rotation", "ch7_ends", "ch7_elastic",
              "ch7_matrix", "ch7_double", "ch7_confining", "ch7_large"]
CH7_VARIANTS = {s: specs.preset_variants(config, s, PRESET)
                for s in CH7_SCENES + ["ch7_fidelity"]}
CH7_RUNS = [(s, v) for s in CH7_SCENES for v in CH7_VARIANTS[s]]
CH7_S1 = {s: [v for v in CH7_VARIANTS[s] if not v.endswith((".s2", ".s3"))] for s in CH7_SCENES}
# figures: structure-type variant shown by Figs 7-6..7-8, cohesion prefix of the rotation
# variants of Figs 7-20/7-21, scenes of the final-state figures
CH7_EVOLUTION = {"06": "c0.1_f0.015", "07": "c0.1_f0.01", "08": "c0.15_f0.01"}
CH7_ROTATION = {"20": "c0.01_", "21": "c0.015_"}
CH7_STATES = {"09": "ch7_large", "12": "ch7_confining", "14": "ch7_double",
              "18": "ch7_rotation", "19": "ch7_elastic"}
# ch7_fidelity variant -> the quick run it is compared with (issue 6 item 5)
CH7_FIDELITY = {"c0.1_f0.015": "ch7_structure/c0.1_f0.015",
                "c0.15_f0.01": "ch7_structure/c0.15_f0.01",
                "c0.01_f0.01": "ch7_rotation/c0.01_d10.s1"}


localrules:
    ch7,
    ch7_fidelity,


rule ch7:
    # everything of chapter 7 at the chosen preset
    input:
        "results/claims/ch7.csv",
        "results/tables/table_7_4.csv",
        "results/tables/ch7_cost.csv",
        "results/figures/fig_7_05.png",
        "results/figures/fig_7_10.png",
        "results/figures/fig_7_11.png",
        "results/figures/fig_7_16.png",
        "results/figures/fig_7_20.png",
        "results/figures/fig_7_22.png",
        [f"results/figures/fig_7_{n:02d}.png" for n in (9, 12, 13, 14, 15, 17, 18, 19)],
        [f"results/figures/fig_7_{n:02d}.png" for n in (6, 7, 8)
         if PRESET != "smoke"],
        ["results/figures/fig_7_21.png"] if PRESET != "smoke" else [],


rule ch7_fidelity:
    # issue 6 item 5: quick vs 4x slower loading for the thesis's pinch-and-swell and torn cases
    # (its own target: not part of the quick chapter's budget)
    input:
        "results/tables/ch7_fidelity.csv",


rule ch7_fidelity_table:
    input:
        fine=[f"results/tables/ch7/ch7_fidelity/{v}/summary.json"
              for v in CH7_VARIANTS["ch7_fidelity"]],
        quick=[f"results/tables/ch7/{CH7_FIDELITY[v]}/summary.json"
               for v in CH7_VARIANTS["ch7_fidelity"]],
        fine_specs=PATHS.scene_run_files("ch7_fidelity", CH7_VARIANTS["ch7_fidelity"],
                                         "spec.json"),
        quick_specs=[f"{RUN_ROOT}/{CH7_FIDELITY[v]}/spec.json"
                     for v in CH7_VARIANTS["ch7_fidelity"]],
    output:
        "results/tables/ch7_fidelity.csv",
    log:
        "results/tables/ch7_fidelity.log",
    script:
        "../scripts/ch7/fidelity.py"


rule ch7_run_analysis:
    input:
        spec=PATHS.run_path("spec.json"),
        snapshots=PATHS.run_path("snapshots"),
        meta=PATHS.run_path("meta.json"),
        events=PATHS.run_path("events.csv"),
        series=PATHS.run_path("timeseries.csv"),
    output:
        summary="results/tables/ch7/{scene}/{variant}/summary.json",
        traces="results/tables/ch7/{scene}/{variant}/traces.csv",
        blocks="results/tables/ch7/{scene}/{variant}/blocks.csv",
        rotation="results/tables/ch7/{scene}/{variant}/rotation.csv",
    wildcard_constraints:
        scene="ch7_[a-z]+",
    log:
        "results/tables/ch7/{scene}/{variant}/analysis.log",
    resources:
        mem_mb=2000,
        runtime=10,
    script:
        "../scripts/ch7/run_analysis.py"


rule ch7_tables:
    input:
        summaries=[f"results/tables/ch7/{s}/{v}/summary.json" for s, v in CH7_RUNS],
        blocks=[f"results/tables/ch7/{s}/{v}/blocks.csv" for s, v in CH7_RUNS],
    output:
        runs="results/tables/ch7_runs.csv",
        table_7_4=REPORT.table("results/tables/table_7_4.csv", "Table 7-4", "ch7", "table_7_4",
                               scenes=CH7_SCENES),
        cost=REPORT.table("results/tables/ch7_cost.csv", "ch7 cost", "ch7", "table_ch7_cost",
                          scenes=CH7_SCENES, sub="Cost"),
        claims="results/claims/ch7.csv",
    log:
        "results/tables/ch7_tables.log",
    script:
        "../scripts/ch7/tables.py"


rule fig_7_05:
    # structure types side by side (final states)
    input:
        unpack(run_inputs(
            PATHS.scene_run_files("ch7_structure", CH7_VARIANTS["ch7_structure"], "meta.json"))),
    output:
        REPORT.figure("results/figures/fig_7_05.png", "7-05", "ch7", "fig_7_05"),
    params:
        mode="final",
        title="Fig 7-5: boudin structures vs cohesion c and confining force f",
    log:
        "results/figures/fig_7_05.log",
    script:
        "../scripts/ch7/fig_states.py"


rule fig_7_06_08:
    # evolution of one structure type: 7-6 pinch-and-swell, 7-7 drawn, 7-8 torn
    input:
        unpack(run_inputs(
            lambda wc: [f"{RUN_ROOT}/ch7_structure/{CH7_EVOLUTION[wc.n]}/meta.json"])),
    output:
        REPORT.figure("results/figures/fig_7_{n}.png", "7-{n}", "ch7", "fig_7_06_08"),
    wildcard_constraints:
        n="0[678]",
    params:
        mode="evolution",
        title=lambda wc: f"Fig 7-{int(wc.n)}: evolution of {CH7_EVOLUTION[wc.n]}",
    log:
        "results/figures/fig_7_{n}.log",
    script:
        "../scripts/ch7/fig_states.py"


rule fig_7_10:
    input:
        unpack(run_inputs(
            [f"{RUN_ROOT}/ch7_cohesion/{v}/meta.json"
                for v in CH7_VARIANTS["ch7_cohesion"]
                if v.endswith(".s1")])),
    output:
        REPORT.figure("results/figures/fig_7_10.png", "7-10", "ch7", "fig_7_10"),
    params:
        mode="final",
        title="Fig 7-10: final stages vs layer cohesion (seed 1)",
    log:
        "results/figures/fig_7_10.log",
    script:
        "../scripts/ch7/fig_states.py"


rule fig_7_11:
    input:
        unpack(run_inputs(
            f"{RUN_ROOT}/ch7_cohesion/{CH7_VARIANTS['ch7_cohesion'][0]}/meta.json", "example")),
        runs="results/tables/ch7_runs.csv",
        materials="results/calibration/materials.csv",
    output:
        REPORT.figure("results/figures/fig_7_11.png", "7-11", "ch7", "fig_7_11",
                      scenes=["ch7_cohesion"]),
    params:
        scene="ch7_cohesion",
        by="cohesion",
        title="Fig 7-11: Mohr circles of the cohesion series",
        preset_note="materials.csv",
    log:
        "results/figures/fig_7_11.log",
    script:
        "../scripts/ch7/fig_mohr.py"


rule fig_7_16:
    input:
        unpack(run_inputs(
            f"{RUN_ROOT}/ch7_matrix/{CH7_VARIANTS['ch7_matrix'][0]}/meta.json", "example")),
        traces=[f"results/tables/ch7/{s}/{v}/traces.csv" for s, v in CH7_RUNS
                if s not in ("ch7_elastic", "ch7_double")],
        summaries=[f"results/tables/ch7/{s}/{v}/summary.json" for s, v in CH7_RUNS
                   if s not in ("ch7_elastic", "ch7_double")],
    output:
        REPORT.figure("results/figures/fig_7_16.png", "7-16", "ch7", "fig_7_16"),
    params:
        column="angle_to_layer_deg",
        xlabel="angle trace - layer [deg] (90 = normal to the layer)",
        title="Fig 7-16: fracture orientation in the ductile matrix (all ductile ch. 7 runs)",
    log:
        "results/figures/fig_7_16.log",
    script:
        "../scripts/ch7/fig_fractures.py"


rule fig_7_20_21:
    # 7-20: c = 0.01, 7-21: c = 0.015; dips 5, 10, 15, seed 1
    input:
        unpack(run_inputs(
            lambda wc: [f"{RUN_ROOT}/ch7_rotation/{v}/meta.json"
                for v in CH7_VARIANTS["ch7_rotation"]
                if v.startswith(CH7_ROTATION[wc.n])
                and v.endswith(".s1")])),
        rotation=lambda wc: [f"results/tables/ch7/ch7_rotation/{v}/rotation.csv"
                             for v in CH7_VARIANTS["ch7_rotation"]
                             if v.startswith(CH7_ROTATION[wc.n]) and v.endswith(".s1")],
    output:
        REPORT.figure("results/figures/fig_7_{n}.png", "7-{n}", "ch7", "fig_7_20_21"),
    wildcard_constraints:
        n="2[01]",
    params:
        title=lambda wc: f"Fig 7-{wc.n}: block rotation, {CH7_ROTATION[wc.n]}",
    log:
        "results/figures/fig_7_{n}.log",
    script:
        "../scripts/ch7/fig_rotation.py"


rule fig_7_22:
    input:
        unpack(run_inputs(
            PATHS.scene_run_files("ch7_ends", CH7_VARIANTS["ch7_ends"], "meta.json"))),
    output:
        REPORT.figure("results/figures/fig_7_22.png", "7-22", "ch7", "fig_7_22"),
    params:
        mode="final",
        title="Fig 7-22: layer ends (open, round welded, square welded)",
    log:
        "results/figures/fig_7_22.log",
    script:
        "../scripts/ch7/fig_states.py"


rule fig_7_17:
    input:
        unpack(run_inputs(
            f"{RUN_ROOT}/ch7_elastic/{CH7_VARIANTS['ch7_elastic'][0]}/meta.json", "example")),
        traces=[f"results/tables/ch7/ch7_elastic/{v}/traces.csv"
                for v in CH7_VARIANTS["ch7_elastic"]],
        summaries=[f"results/tables/ch7/ch7_elastic/{v}/summary.json"
                   for v in CH7_VARIANTS["ch7_elastic"]],
    output:
        REPORT.figure("results/figures/fig_7_17.png", "7-17", "ch7", "fig_7_17"),
    params:
        column="angle_to_sigma1_deg",
        xlabel="angle trace - sigma_1 (vertical) [deg] (0 = parallel)",
        title="Fig 7-17: fracture orientation in the elastic matrix (ch7_elastic runs)",
    log:
        "results/figures/fig_7_17.log",
    script:
        "../scripts/ch7/fig_fractures.py"


rule fig_7_states:
    # final states: 7-9 large model, 7-12 confining series, 7-14 double matrix, 7-18 ductile
    # matrix by cohesion (0.01, 0.015) and dip (5, 10, 15), 7-19 elastic matrix (c = 0.05,
    # 0.15; final state, not the first-fracture snapshot); seed 1
    input:
        unpack(run_inputs(
            lambda wc: PATHS.scene_run_files(CH7_STATES[wc.n], CH7_S1[CH7_STATES[wc.n]],
                                             "meta.json"))),
    output:
        REPORT.figure("results/figures/fig_7_{n}.png", "7-{n}", "ch7", "fig_7_states"),
    wildcard_constraints:
        n="09|12|14|18|19",
    params:
        mode="final",
        title=lambda wc: f"Fig 7-{int(wc.n)}: final states, {CH7_STATES[wc.n]} (seed 1)",
    log:
        "results/figures/fig_7_{n}.log",
    script:
        "../scripts/ch7/fig_states.py"


rule fig_7_15:
    input:
        unpack(run_inputs(
            PATHS.scene_run_files("ch7_double", CH7_VARIANTS["ch7_double"][:1], "meta.json"))),
    output:
        REPORT.figure("results/figures/fig_7_15.png", "7-15", "ch7", "fig_7_15"),
    params:
        mode="evolution",
        title="Fig 7-15: evolution in the double matrix (elastic band c = 0.1, layer c = 0.01)",
    log:
        "results/figures/fig_7_15.log",
    script:
        "../scripts/ch7/fig_states.py"


rule fig_7_13:
    input:
        unpack(run_inputs(
            f"{RUN_ROOT}/ch7_confining/{CH7_VARIANTS['ch7_confining'][0]}/meta.json", "example")),
        runs="results/tables/ch7_runs.csv",
        materials="results/calibration/materials.csv",
    output:
        REPORT.figure("results/figures/fig_7_13.png", "7-13", "ch7", "fig_7_13",
                      scenes=["ch7_confining"]),
    params:
        scene="ch7_confining",
        by="confining",
        title="Fig 7-13: Mohr circles of the confining-force series",
        preset_note="materials.csv",
    log:
        "results/figures/fig_7_13.log",
    script:
        "../scripts/ch7/fig_mohr.py"
