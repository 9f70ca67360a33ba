# Issue 12 item 3(a): ESyS-Particle 2.3.5 and our runner side by side on the same packings and
# bond pairs (esys_thesis bonds, rolling resistance on bonds only): 3 seeds x (tension + 3
# confinements) -> results/benchmarks/esys_vs_ours.csv (docs/esys_vs_ours.md). Installs the
# Debian package esys-particle when missing (scripts/install_esys.sh). Not in `all`; not needed
# by `make reproduce` or `make test`. Runs are kept under results/benchmarks/esys_vs_ours/.
# Items 3(b), (c) (rule esys_vs_ours_ductile): the quasi-viscous matrix under pure shear and two
# chapter-7 quick scenes in both codes; their rows are appended to esys_vs_ours.csv.


rule esys_vs_ours_ductile:
    output:
        table="results/benchmarks/esys_vs_ours_ductile.csv",
        runs="results/benchmarks/esys_vs_ours_ductile_runs.csv",
    params:
        module="benchmarks.esys.ductile_vs_ours",
        py=PY,
    log:
        "results/benchmarks/esys_vs_ours_ductile.log",
    threads: 2
    resources:
        mem_mb=2000,
        runtime=120,
    shell:
        "bash scripts/install_esys.sh > {log} 2>&1 && OMP_WAIT_POLICY=PASSIVE"
        " {params.py} -m {params.module} --out {output.table} >> {log} 2>&1"


rule esys_vs_ours:
    input:
        ductile="results/benchmarks/esys_vs_ours_ductile.csv",
    output:
        table="results/benchmarks/esys_vs_ours.csv",
        runs="results/benchmarks/esys_vs_ours_runs.csv",
    params:
        module="benchmarks.esys.vs_ours",
        # the steps of the table in docs/esys_vs_ours.md (every run past its peak at dt ~0.07)
        steps_tension=8000,
        steps_biaxial=15000,
        py=PY,
    log:
        "results/benchmarks/esys_vs_ours.log",
    threads: 2
    resources:
        mem_mb=2000,
        runtime=120,
    shell:
        "bash scripts/install_esys.sh > {log} 2>&1 && OMP_WAIT_POLICY=PASSIVE"
        " {params.py} -m {params.module} --slots {threads} --steps-tension {params.steps_tension}"
        " --steps-biaxial {params.steps_biaxial} --extra-tables {input.ductile}"
        " --out {output.table} >> {log} 2>&1"
