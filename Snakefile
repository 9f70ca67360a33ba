# Reproduction workflow of Komoroczi (2014). `snakemake --cores 2` reproduces everything at the
# default preset; `snakemake --cores 2 results/figures/<name>.png` builds one figure.
import sys
from pathlib import Path

from snakemake.utils import min_version, validate

min_version("9.0")

ROOT = Path(workflow.basedir)

# the repository's config (also under --directory); --configfile/--config override it
configfile: str(ROOT / "config.yaml")
sys.path.insert(0, str(ROOT / "workflow"))
import specs  # noqa: E402

# friendly check first (names the key and the allowed range), then Snakemake's own validation
specs.validate_config(config)
validate(config, str(ROOT / "workflow/schemas/config.schema.yaml"))

# the venv's interpreter (Debian python3.11, the one that loads YADE), named the same however
# snakemake was started: `snakemake` runs as .venv/bin/python3.11, `python -m snakemake` as
# .venv/bin/python, and PY is a tracked param: a different name re-ran every packing and run
PY = specs.venv_python()
specs.setup_environment(ROOT)  # PYTHONPATH, NUMBA_CACHE_DIR, OMP_WAIT_POLICY for every job

PRESET = config["preset"]
# runs live under results/runs/<preset>/: switching presets neither overwrites nor re-runs the
# other preset's runs (tables and figures are remade from the chosen preset's runs)
RUN_ROOT = specs.run_root(PRESET)
for _moved in specs.migrate_flat_runs(Path.cwd()):  # runs of the former flat layout: kept
    print(f"[workflow] moved run {_moved}", file=sys.stderr)
RUNS = {(s, v): specs.resolve(config, s, v, PRESET)
        for s in config["scenes"] for v in config["scenes"][s]["variants"]}
PACKINGS = {spec["packing_id"]: spec for spec in RUNS.values()}


include: "workflow/rules/packing.smk"
include: "workflow/rules/simulate.smk"
include: "workflow/rules/analysis.smk"
include: "workflow/rules/figures.smk"
include: "workflow/rules/calibration.smk"
include: "workflow/rules/ch6_pure_shear.smk"
include: "workflow/rules/ch7.smk"
include: "workflow/rules/bench_sph.smk"


rule all:
    # every chapter's figures and tables at the chosen preset (benchmarks are separate targets:
    # sph_benchmarks, results/benchmarks/dem_overhead.csv, results/benchmarks/coupling.csv)
    default_target: True
    input:
        [f"results/figures/{sc['figure']}.png" for sc in config["scenes"].values()
         if sc["family"] == "bonded_compression" and "figure" in sc],
        "results/calibration/materials.csv",
        "results/tables/viscosity_6_3.csv",
        "results/figures/fig_6_6.png",
        "results/figures/fig_6_7.png",
        rules.ch7.input,
