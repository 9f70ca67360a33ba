# Snakemake 9 workflow profile for a SLURM cluster (snakemake-executor-plugin-slurm).
# Use: snakemake --profile profiles/slurm   (edit slurm_account / slurm_partition first)
executor: slurm
jobs: 100
latency-wait: 60
retries: 1
rerun-incomplete: true   # an interrupted run resumes from its checkpoint (results/runs/*/work)
default-resources:
  slurm_account: "CHANGE_ME"
  slurm_partition: "CHANGE_ME"
  mem_mb: 4000
  runtime: 60            # minutes
  cpus_per_task: 1
set-threads:
  simulate: 8            # OpenMP threads per YADE run (thesis: 8 cores per run)
  packing: 1
set-resources:
  simulate:
    mem_mb: 16000
    runtime: 1440
    cpus_per_task: 8
  packing:
    mem_mb: 8000
    runtime: 60
    cpus_per_task: 1
