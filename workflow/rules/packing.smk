# Stage 1: packings, cached by geometry and seed (one file per packing id, reused by every run).


rule packing:
    output:
        npz="results/packings/{pid}.npz",
        quality="results/packings/{pid}.json",
    params:
        p=lambda wc: PACKINGS[wc.pid]["packing"],
        seed=lambda wc: PACKINGS[wc.pid]["seed"],
        py=PY,
    log:
        "results/packings/{pid}.log",
    threads: 1
    resources:
        mem_mb=4000,
        runtime=30,
    shell:
        "{params.py} -m packing.make_packing --width {params.p[width]} --height {params.p[height]}"
        " --r-min {params.p[r_min]} --r-max {params.p[r_max]} --seed {params.seed}"
        " --out {output.npz} > {log} 2>&1"
