# Issue 16 item 4: the speed-accuracy trade per scene family, measured (table, recommendation,
# figure; in the report). Levels are the resolution / loading-rate steps each family already
# measures (workflow/scripts/speed_accuracy/table.py says which); extra runs: ch. 7's c = 0.01
# case loaded 4x slower (ch7_fidelity), ch. 8's simple-shear verification loaded 2x and 4x slower
# (ch8_fidelity_simple), and our Poiseuille channel at a few resolutions.

# the resolutions of the Poiseuille levels (n_across; PoiseuilleCase's channel, to t = 1 s)
SA_POISEUILLE = {"smoke": [10, 20], "quick": [10, 20, 30, 40], "paper": [10, 20, 30, 40, 60]}
# the tolerance a level must meet (relative), per family: the family's own verification target
# (SPH: Poiseuille L2 1 %, issue 3; coupled 6.3: viscosity ratio 5 %, analysis.pure_shear),
# else a stated choice: 10 % for a macroscopic material property, 25 % for chapter 7's block and
# fracture numbers of one seed, and the same structure type (structure_same: 0 allowed error)
SA_TOLERANCE = {
    "sph_verification": 0.01,
    "coupled_6_3": 0.05,
    "dem_materials": {"friction_angle_deg": 0.10, "cohesion": 0.10, "ucs": 0.10,
                      "tensile_strength": 0.10, "young_modulus": 0.10,
                      "macro_viscosity": 0.10, "rate_independent_stress": 0.10},
    "ch7": {"structure_same": 0.0, "n_blocks": 0.25, "block_length_mean": 0.25,
            "n_broken": 0.25, "mean_angle_to_layer": 0.25, "frac_tensile": 0.25},
    # issue 13's verification target: vertical markers within 2 deg of atan(gamma) (35 deg at
    # gamma 0.7): 2 / 35 relative; the interior's shear rate within the same share of the walls'
    "ch8": {"marker_angle_error": 2.0 / 35.0, "interior_rate_error": 2.0 / 35.0},
}
# ch. 8's levels: the simple-shear verification at its preset's speed-up and loaded slower
SA_CH8 = [("ch8_verify_simple", "g0.7")] + [
    ("ch8_fidelity_simple", v) for v in specs.preset_variants(config, "ch8_fidelity_simple",
                                                               PRESET)]


localrules:
    speed_accuracy,


rule speed_accuracy_poiseuille:
    output:
        csv="results/tables/speed_accuracy/poiseuille.csv",
        png="results/tables/speed_accuracy/poiseuille.png",
    params:
        resolutions=" ".join(str(n) for n in SA_POISEUILLE[PRESET]),
        py=PY,
    log:
        "results/tables/speed_accuracy/poiseuille.log",
    threads: 1
    shell:
        "{params.py} -m benchmarks.sph.poiseuille_bench --resolutions {params.resolutions}"
        " --kernels quintic --dt-factors 1.0 --threads 1 --no-pysph"
        " --out {output.csv} --png {output.png} > {log} 2>&1"


rule speed_accuracy_table:
    input:
        sph="results/tables/speed_accuracy/poiseuille.csv",
        materials=["results/calibration/viscous_resolution.csv"]
        + expand("results/calibration/bonded_{model}_resolution.csv", model=CAL_BONDED),
        coupling="results/benchmarks/coupling.csv",
        ch7_quick=f"results/tables/ch7/{CH7_FIDELITY['c0.01_f0.01']}/summary.json",
        ch7_fine="results/tables/ch7/ch7_fidelity/c0.01_f0.01/summary.json",
        ch8=[f"results/tables/ch8/{s}/{v}/summary.json" for s, v in SA_CH8],
        # the runs behind the levels, for the report's provenance labels
        runs=[f"{RUN_ROOT}/{CH7_FIDELITY['c0.01_f0.01']}/spec.json",
              f"{RUN_ROOT}/ch7_fidelity/c0.01_f0.01/spec.json"]
        + [f"{RUN_ROOT}/{s}/{v}/spec.json" for s, v in SA_CH8]
        + PATHS.scene_run_files("ch6_coupling_bench", CH6_BENCH, "spec.json"),
    output:
        table=REPORT.table("results/tables/speed_accuracy.csv", "speed vs accuracy", "speed",
                           "table_speed_accuracy"),
        summary=REPORT.table("results/tables/speed_accuracy_summary.csv",
                             "speed vs accuracy: recommendation", "speed",
                             "table_speed_accuracy_summary"),
        figure=REPORT.figure("results/figures/fig_speed_accuracy.png",
                             "speed vs accuracy (no thesis number)", "speed",
                             "fig_speed_accuracy"),
    params:
        tolerance=SA_TOLERANCE,
    log:
        "results/tables/speed_accuracy.log",
    script:
        "../scripts/speed_accuracy/table.py"


rule speed_accuracy:
    input:
        rules.speed_accuracy_table.output,
