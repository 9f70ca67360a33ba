# SPH benchmarks (issue 3): accuracy and cost of sph_plugin next to PySPH, stability at the
# extremes, scaling with N, and the neighbour-strategy measurement. Not part of `all`:
#   snakemake --cores 2 sph_benchmarks
# The machine should be otherwise idle for meaningful timings (the rules take both cores).
PYSPH_VENV = Path(workflow.basedir) / ".venv-pysph"


localrules:
    sph_benchmarks,


rule sph_pysph_venv:
    """PySPH in a venv of its own (builds from source, ~2-7 min; needs Cython 3, numpy 2 and
    cyarray). Never fails: the status line (ok / failed: reason) goes to the output, and the
    Poiseuille benchmark records PySPH as not run, with the reason, if it is not ok."""
    output:
        "results/benchmarks/pysph_venv.txt",
    params:
        venv=PYSPH_VENV,
    log:
        "results/benchmarks/pysph_venv.log",
    shell:
        r"""
        (
          set -e
          if [ ! -x {params.venv}/bin/python ]; then
            /usr/bin/python3.11 -m venv {params.venv}
            {params.venv}/bin/pip install --upgrade pip setuptools wheel
            {params.venv}/bin/pip install "numpy>=2" "cython>=3" mako pytools compyle beaker cyarray
            {params.venv}/bin/pip install --no-build-isolation pysph
          fi
          {params.venv}/bin/python -c "import pysph, pysph.examples.poiseuille; print(pysph.__version__)"
        ) > {log} 2>&1 && echo "ok $(tail -1 {log})" > {output} \
          || echo "failed: $(tail -3 {log} | tr '\n' ' ')" > {output}
        """


rule sph_poiseuille_bench:
    input:
        venv="results/benchmarks/pysph_venv.txt",
    output:
        csv="results/benchmarks/sph_poiseuille.csv",
        png="results/benchmarks/sph_poiseuille.png",
    params:
        module="benchmarks.sph.poiseuille_bench",
        py=PY,
        pysph=PYSPH_VENV / "bin/python",
    log:
        "results/benchmarks/sph_poiseuille.log",
    threads: 2
    shell:
        "{params.py} -m {params.module} --out {output.csv} --png {output.png}"
        " --pysph-python {params.pysph} > {log} 2>&1"


rule sph_extremes_bench:
    output:
        REPORT.extremes("results/benchmarks/sph_extremes.csv"),
    params:
        module="benchmarks.sph.extremes_bench",
        py=PY,
    log:
        "results/benchmarks/sph_extremes.log",
    threads: 2
    shell:
        "{params.py} -m {params.module} --out {output} > {log} 2>&1"


rule sph_scaling_bench:
    output:
        csv="results/benchmarks/sph_scaling.csv",
        summary="results/benchmarks/sph_scaling_summary.json",
    params:
        module="benchmarks.sph.scaling_bench",
        py=PY,
    log:
        "results/benchmarks/sph_scaling.log",
    threads: 2
    shell:
        "{params.py} -m {params.module} --out {output.csv} > {log} 2>&1"


rule sph_neighbour_strategy:
    output:
        "results/benchmarks/sph_neighbour_strategy.csv",
    params:
        module="benchmarks.sph.neighbour_strategy",
        py=PY,
    log:
        "results/benchmarks/sph_neighbour_strategy.log",
    threads: 2
    shell:
        "{params.py} -m {params.module} --out {output} > {log} 2>&1"


rule sph_benchmarks:
    input:
        "results/benchmarks/sph_poiseuille.csv",
        "results/benchmarks/sph_extremes.csv",
        "results/benchmarks/sph_scaling.csv",
        "results/benchmarks/sph_neighbour_strategy.csv",
