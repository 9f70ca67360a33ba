# Issue 16 item 1 (thesis ch. 9): the comparisons across chapters. Pure vs simple shear (ch. 7
# and ch. 8 runs), the boudin block shapes (Goscombe et al. 2004 classes; analysis.block_shape)
# of every ch. 7 and ch. 8 layer run, and SPH-DEM (ch. 6.4, ch6_boudinage) vs DEM-only (the
# ch. 7 pure-shear runs below) boudinage at matched competency contrast (Fig 9-1;
# analysis.comparison.competency_contrast).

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
# Fig 9-1: every ch. 6.4 run of the preset (SPH-DEM) against the pure-shear runs above
# (DEM-only); what each model's contrast is computed from (analysis.comparison)
CH9_SPH = [(CH6_BOUD, v) for v in CH6_VAR[CH6_BOUD]]
CH9_SPH_PARAMS = {f"{s}/{v}": {"stiffness": RUNS[(s, v)]["material"]["stiffness"],
                               "break_strain": RUNS[(s, v)]["material"]["break_strain"],
                               "viscosity": RUNS[(s, v)]["fluid"]["viscosity"],
                               "strain_rate": RUNS[(s, v)]["loading"]["strain_rate"]}
                  for s, v in CH9_SPH}
CH9_DEM_PARAMS = {f"{s}/{v}": {"cohesion": RUNS[(s, v)]["material"]["cohesion"],
                               "bond_model": RUNS[(s, v)]["material"]["bond_model"],
                               "micro_viscosity": RUNS[(s, v)]["material"]["viscosity"],
                               "strain_rate": RUNS[(s, v)]["loading"]["strain_rate"]}
                  for s, v in CH9_PURE}


localrules:
    ch9,


rule ch9:
    input:
        "results/claims/ch9.csv",
        "results/figures/fig_9_01.png",
        "results/figures/fig_9_02.png",


rule block_shapes:
    # the shape of every boudin block of a run's final state (analysis.block_shape): ch. 7/8
    # layers and the ch. 6.4 SPH-DEM layer (its DEM snapshots hold the layer discs, tag 1)
    input:
        meta=PATHS.run_path("meta.json"),
        snapshots=PATHS.run_path("snapshots"),
    output:
        "results/tables/shapes/{scene}/{variant}.csv",
    wildcard_constraints:
        scene="ch[78]_[a-z_]+|ch6_boudinage",
    log:
        "results/tables/shapes/{scene}/{variant}.log",
    script:
        "../scripts/ch9/block_shapes.py"


rule ch9_claims:
    input:
        shapes=[f"results/tables/shapes/{s}/{v}.csv" for s, v in CH9_SHAPE_RUNS],
        sph_shapes=[f"results/tables/shapes/{s}/{v}.csv" for s, v in CH9_SPH],
        ch6_runs="results/tables/ch6_runs.csv",
        ch7_runs="results/tables/ch7_runs.csv",
        ch8_runs="results/tables/ch8_runs.csv",
        materials="results/calibration/materials.csv",
    output:
        claims="results/claims/ch9.csv",
        shapes="results/tables/block_shapes_9.csv",
        choice="results/tables/ch9_pinch_and_swell.json",
        contrast="results/tables/ch9_contrast.csv",
        pairs="results/tables/ch9_fig_9_01.json",
    params:
        pure=[v for _, v in CH9_PURE],
        pure_scenes=sorted({s for s, _ in CH9_PURE}),
        simple=[v for _, v in CH9_SIMPLE],
        sph=CH9_SPH_PARAMS,
        dem=CH9_DEM_PARAMS,
    log:
        "results/claims/ch9.log",
    script:
        "../scripts/ch9/claims.py"


rule fig_9_01:
    # SPH-DEM at its lowest and highest competency contrast, each next to the DEM-only run
    # nearest in contrast (ch9_claims picks the pairs)
    input:
        unpack(run_inputs([f"{RUN_ROOT}/{s}/{v}/meta.json" for s, v in CH9_SPH + CH9_PURE])),
        pairs="results/tables/ch9_fig_9_01.json",
    output:
        REPORT.figure("results/figures/fig_9_01.png", "9-01", "ch9", "fig_9_01"),
    log:
        "results/figures/fig_9_01.log",
    script:
        "../scripts/ch9/fig_9_01.py"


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
