# Stage 2: one YADE run per scene variant. meta.json, timeseries.csv, events.csv and snapshots/
# are the declared outputs, written in <run>/work/ and moved into place when the run completes,
# so an interrupted run's checkpoints and partial outputs in <run>/work/ survive and the re-run
# resumes from them.

localrules:
    spec,


rule spec:
    output:
        PATHS.run_path("spec.json"),
    params:
        spec=lambda wc: RUNS[(wc.scene, wc.variant)],
    log:
        PATHS.run_path("spec.log"),
    script:
        "../scripts/common/write_spec.py"


rule simulate:
    input:
        spec=PATHS.run_path("spec.json"),
        packing=lambda wc: (
            [f"results/packings/{RUNS[(wc.scene, wc.variant)]['packing_id']}.npz"]
            if RUNS[(wc.scene, wc.variant)]["packing_id"]
            else []
        ),
    output:
        meta=PATHS.run_path("meta.json"),
        timeseries=PATHS.run_path("timeseries.csv"),
        events=PATHS.run_path("events.csv"),
        snapshots=directory(PATHS.run_path("snapshots")),
    wildcard_constraints:
        scene="|".join(RUN_SCENES),
    params:
        out=lambda wc, output: str(Path(output.meta).parent),
        py=PY,
        packing=lambda wc, input: f"--packing {input.packing}" if input.packing else "",
    log:
        PATHS.run_path("run.log"),
    benchmark:
        PATHS.run_path("benchmark.tsv")
    threads: config.get("threads_per_run", 1)
    resources:
        mem_mb=8000,
        runtime=1440,
    shell:
        "OMP_NUM_THREADS={threads} {params.py} -m scenes.run_scene --spec {input.spec}"
        " {params.packing} --out {params.out} --threads {threads} >> {log} 2>&1"


rule probe:
    # a stability probe: the run's outcome (stable / refused / diverged / budget / failed, with
    # its cause) is the product, so a failing run fails no job
    input:
        spec=PATHS.run_path("spec.json"),
        packing=lambda wc: (
            [f"results/packings/{RUNS[(wc.scene, wc.variant)]['packing_id']}.npz"]
            if RUNS[(wc.scene, wc.variant)]["packing_id"]
            else []
        ),
    output:
        outcome=PATHS.run_path("outcome.json"),
        timeseries=PATHS.run_path("outcome_timeseries.csv"),
    wildcard_constraints:
        scene="|".join(PROBES) or "^$",
    params:
        out=lambda wc, output: str(Path(output.outcome).parent),
        py=PY,
        packing=lambda wc, input: f"--packing {input.packing}" if input.packing else "",
    log:
        PATHS.run_path("run.log"),
    threads: 1
    resources:
        mem_mb=4000,
        runtime=120,
    shell:
        "OMP_NUM_THREADS=1 {params.py} -m scenes.run_scene --probe --spec {input.spec}"
        " {params.packing} --out {params.out} --threads 1 > {log} 2>&1"
