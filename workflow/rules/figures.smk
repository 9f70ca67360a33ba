# Stage 4: figures, thin plotting over analysis tables: results/figures/<figure>.png


# scenes that name a stress-strain figure in config.yaml (`figure:`)
STRESS_STRAIN_FIGURES = {sc["figure"]: s for s, sc in config["scenes"].items()
                         if sc["family"] == "bonded_compression" and "figure" in sc}


def _variant_tables(wc, kind):
    scene = STRESS_STRAIN_FIGURES[wc.name]
    return [f"results/tables/{scene}/{v}_{kind}.csv" for v in config["scenes"][scene]["variants"]]


localrules:
    figure_stress_strain,


rule figure_stress_strain:
    input:
        tables=lambda wc: _variant_tables(wc, "stress_strain"),
        summaries=lambda wc: _variant_tables(wc, "summary"),
    output:
        "results/figures/{name}.png",
    wildcard_constraints:
        name="|".join(STRESS_STRAIN_FIGURES) or "^$",
    params:
        preset=PRESET,
        scene=lambda wc: STRESS_STRAIN_FIGURES[wc.name],
    log:
        "results/figures/{name}.log",
    script:
        "../scripts/fig_stress_strain.py"
