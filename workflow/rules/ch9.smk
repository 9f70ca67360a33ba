# Issue 16 item 1 (thesis ch. 9): the comparisons across chapters. Pure vs simple shear (ch. 7
# and ch. 8 runs) and the boudin block shapes (Goscombe et al. 2004 classes; analysis.block_shape)
# of every ch. 7 and ch. 8 layer run. The SPH-DEM vs DEM-only comparisons (Fig 9-1) need the
# chapter 6.4 runs: not built yet.

# the runs of each comparison: pure shear = chapter 7's runs at confining 0.01 in a ductile
# matrix of the cohesion series (ch7_cohesion, ch7_structure, ch7_rotation); simple shear =
# chapter 8's oblique-layer series (ch8_layer, every dip and cohesion)
CH9_PURE = [(s, v) for s in ("ch7_cohesion", "ch7_structure", "ch7_rotation")
            for v in CH7_VARIANTS[s]
            if RUNS[(s, v)]["loading"]["confining_stress"] == 0.01
            and RUNS[(s, v)]["material"].get("matrix", "ductile") == "ductile"]
CH9_SIMPLE = [("ch8_layer", v) for v in CH8_VARIANTS["ch8_layer"]]
CH9_SHAPE_RUNS = CH7_RUNS + [(s, v) for s in CH8.variants if CH8_KIND[s] == "layer"
                             for v in CH8_VARIANTS[s]]


localrules:
    ch9,


rule ch9:
    input:
        "results/claims/ch9.csv",
        "results/figures/fig_9_02.png",


rule block_shapes:
    # the shape of every boudin block of a run's final state (analysis.block_shape)
    input:
        meta=PATHS.run_path("meta.json"),
        snapshots=PATHS.run_path("snapshots"),
    output:
        "results/tables/shapes/{scene}/{variant}.csv",
    wildcard_constraints:
        scene="ch[78]_[a-z_]+",
    log:
        "results/tables/shapes/{scene}/{variant}.log",
    script:
        "../scripts/ch9/block_shapes.py"


rule ch9_claims:
    input:
        shapes=[f"results/tables/shapes/{s}/{v}.csv" for s, v in CH9_SHAPE_RUNS],
        ch7_runs="results/tables/ch7_runs.csv",
        ch8_runs="results/tables/ch8_runs.csv",
    output:
        claims="results/claims/ch9.csv",
        shapes="results/tables/block_shapes_9.csv",
        choice="results/tables/ch9_pinch_and_swell.json",
    params:
        pure=[v for _, v in CH9_PURE],
        pure_scenes=sorted({s for s, _ in CH9_PURE}),
        simple=[v for _, v in CH9_SIMPLE],
    log:
        "results/claims/ch9.log",
    script:
        "../scripts/ch9/claims.py"


rule fig_9_02:
    input:
        unpack(run_inputs([f"{RUN_ROOT}/{s}/{v}/meta.json" for s, v in CH9_PURE + CH9_SIMPLE])),
        choice="results/tables/ch9_pinch_and_swell.json",
    output:
        REPORT.figure("results/figures/fig_9_02.png", "9-02", "ch9", "fig_9_02"),
    log:
        "results/figures/fig_9_02.log",
    script:
        "../scripts/ch9/fig_9_02.py"
