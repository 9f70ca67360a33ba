# Issue 15: the quasi-viscous matrix stepped in numba outside YADE (matrix.stepper: numba).
# Not in `all`; both rules take both cores and want an otherwise idle machine.
#   snakemake --cores 2 results/benchmarks/matrix_speed.csv
#   snakemake --cores 2 matrix_equivalence --config preset=smoke


rule matrix_speed:
    """us per particle-step of the ch. 7 ductile-matrix scene at ~20k and ~80k discs, 1 and 2
    threads: today's path (yade_hook), the numba matrix (numba_matrix), bare YADE, ESyS-Particle
    (Debian esys-particle, installed here when missing); variant order turned each round
    (benchmarks/dem/matrix_speed.py)."""
    output:
        "results/benchmarks/matrix_speed.csv",
    params:
        module="benchmarks.dem.matrix_speed",
        sizes="20000,80000",
        rounds=3,
        py=PY,
    log:
        "results/benchmarks/matrix_speed.log",
    threads: 2
    resources:
        mem_mb=8000,
        runtime=180,
    shell:
        "bash scripts/install_esys.sh > {log} 2>&1 && OMP_WAIT_POLICY=PASSIVE"
        " {params.py} -m {params.module} --sizes {params.sizes} --threads 1,2"
        " --rounds {params.rounds} --out {output} >> {log} 2>&1"


rule matrix_equivalence:
    """Both matrix steppers on every ch. 7 scene's first variant at the preset, their time series
    compared (benchmarks/dem/matrix_equivalence.py)."""
    output:
        f"results/benchmarks/matrix_equivalence_{PRESET}.csv",
    params:
        module="benchmarks.dem.matrix_equivalence",
        preset=PRESET,
        py=PY,
    log:
        f"results/benchmarks/matrix_equivalence_{PRESET}.log",
    threads: 2
    resources:
        mem_mb=4000,
        runtime=240,
    shell:
        "OMP_WAIT_POLICY=PASSIVE {params.py} -m {params.module} --preset {params.preset}"
        " --jobs {threads} --out {output} > {log} 2>&1"
