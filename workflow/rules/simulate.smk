# Stage 2: one YADE run per scene variant. Only meta.json, timeseries.csv and events.csv are
# declared outputs (moved into place when the run completes), so an interrupted run's
# checkpoints in <run>/work/ survive and the re-run resumes from them.

localrules:
    spec,


rule spec:
    output:
        "results/runs/{scene}/{variant}/spec.json",
    params:
        spec=lambda wc: RUNS[(wc.scene, wc.variant)],
    log:
        "results/runs/{scene}/{variant}/spec.log",
    run:
        import json

        Path(output[0]).write_text(json.dumps(params.spec, indent=1, sort_keys=True))
        Path(log[0]).write_text("spec written\n")


rule simulate:
    input:
        spec="results/runs/{scene}/{variant}/spec.json",
        packing=lambda wc: f"results/packings/{RUNS[(wc.scene, wc.variant)]['packing_id']}.npz",
    output:
        meta="results/runs/{scene}/{variant}/meta.json",
        timeseries="results/runs/{scene}/{variant}/timeseries.csv",
        events="results/runs/{scene}/{variant}/events.csv",
    params:
        out="results/runs/{scene}/{variant}",
        script=ROOT / "yade_scripts/run_scene.py",
    log:
        "results/runs/{scene}/{variant}/run.log",
    threads: config.get("threads_per_run", 1)
    resources:
        mem_mb=8000,
        runtime=1440,
    shell:
        "OMP_NUM_THREADS={threads} {PY} {params.script} --spec {input.spec}"
        " --packing {input.packing} --out {params.out} --threads {threads} >> {log} 2>&1"
