# Stage 4: figures, thin plotting over analysis tables: results/figures/<figure>.png

# scenes that name a stress-strain figure in config.yaml (`figure:`)
STRESS_STRAIN_FIGURES = specs.figure_scenes(config, "bonded_compression")

localrules:
    figure_stress_strain,


rule figure_stress_strain:
    input:
        tables=lambda wc: PATHS.variant_files(
            config, STRESS_STRAIN_FIGURES[wc.name],
            "results/tables/{scene}/{variant}_stress_strain.csv"),
        summaries=lambda wc: PATHS.variant_files(
            config, STRESS_STRAIN_FIGURES[wc.name], "results/tables/{scene}/{variant}_summary.csv"),
    output:
        REPORT.figure("results/figures/{name}.png", "{name} (no thesis number)", "calibration",
                      "fig_stress_strain", scenes=lambda wc: [STRESS_STRAIN_FIGURES[wc.name]]),
    wildcard_constraints:
        name="|".join(STRESS_STRAIN_FIGURES) or "^$",
    params:
        preset=PRESET,
        scene=lambda wc: STRESS_STRAIN_FIGURES[wc.name],
    log:
        "results/figures/{name}.log",
    script:
        "../scripts/common/fig_stress_strain.py"
