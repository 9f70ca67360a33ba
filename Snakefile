# Reproduction workflow of Komoroczi (2014). `snakemake --cores 2` reproduces everything at the
# default preset; `snakemake --cores 2 results/figures/<name>.png` builds one figure.
import sys
from pathlib import Path

from snakemake.utils import min_version

min_version("9.0")

ROOT = Path(workflow.basedir)

# the repository's config (also under --directory); --configfile/--config override it. The
# catalogue of scenes lives in the files config.yaml includes (one per chapter).
configfile: str(ROOT / "config.yaml")
sys.path.insert(0, str(ROOT))
from workflow import claims_ledger, extremes_tables, reporting, specs  # noqa: E402, F401
from workflow.environment import setup_environment, venv_python  # noqa: E402
from workflow.runs import RunPaths, run_inputs  # noqa: E402, F401 - run_inputs: rules
from workflow.ch6_runs import BOUDINAGE, HYDROFRAC, Ch6Runs  # noqa: E402, F401 - rules

config.update(specs.with_includes(config, ROOT))
# the schema (workflow/schemas/config.schema.yaml, its family list from the registry) and every
# grid point and resolved spec, before any job: the message names the key and the allowed range
specs.validate_config(config)

# the venv's interpreter by the name PATH finds it under (no absolute path in tracked params:
# moving the checkout re-runs nothing)
PY = venv_python()
setup_environment(ROOT)  # PYTHONPATH, NUMBA_CACHE_DIR, OMP_WAIT_POLICY for every job

PRESET = config["preset"]
# runs live under results/runs/<preset>/: switching presets neither overwrites nor re-runs the
# other preset's runs (tables and figures are remade from the chosen preset's runs)
PATHS = RunPaths(PRESET)
RUN_ROOT = PATHS.root
RUNS = specs.resolve_all(config, PRESET)
PACKINGS = {spec["packing_id"]: spec for spec in RUNS.values() if spec["packing_id"]}
# stability probes (rule probe): runs whose failure is an outcome; the other scenes' runs are
# the simulate rule's
PROBES = sorted(s for s, sc in config["scenes"].items() if sc.get("probe"))
RUN_SCENES = sorted(s for s in config["scenes"] if s not in PROBES)
# the runs the preset's chapter rules read (each scene's preset_variants)
SELECTED_RUNS = {(s, v): RUNS[(s, v)] for s in config["scenes"]
                 for v in specs.preset_variants(config, s, PRESET)}
# report() flags of the rules (snakemake --report results/report.html: `make report`)
REPORT = reporting.Report(RUNS, PRESET, RUN_ROOT, ROOT / "workflow/report",
                          variants=lambda scene: specs.preset_variants(config, scene, PRESET),
                          probes=PROBES)


report: "workflow/report/workflow.rst"


include: "workflow/rules/packing.smk"
include: "workflow/rules/simulate.smk"
include: "workflow/rules/analysis.smk"
include: "workflow/rules/figures.smk"
include: "workflow/rules/calibration.smk"
include: "workflow/rules/ch6_pure_shear.smk"
include: "workflow/rules/ch6.smk"
include: "workflow/rules/ch7.smk"
include: "workflow/rules/ch8.smk"
include: "workflow/rules/ch9.smk"
include: "workflow/rules/bench_sph.smk"
include: "workflow/rules/bench_esys.smk"
include: "workflow/rules/bench_matrix.smk"
include: "workflow/rules/claims.smk"
include: "workflow/rules/stability.smk"
include: "workflow/rules/speed_accuracy.smk"


rule all:
    # every chapter's figures and tables at the chosen preset, and the speed-accuracy trade per
    # family (it includes results/benchmarks/coupling.csv; the other benchmarks are separate
    # targets: sph_benchmarks, results/benchmarks/dem_overhead.csv)
    default_target: True
    input:
        [f"results/figures/{fig}.png" for fig in specs.figure_scenes(config, "bonded_compression")],
        "results/calibration/materials.csv",
        "results/tables/viscosity_6_3.csv",
        "results/figures/fig_6_6.png",
        "results/figures/fig_6_7.png",
        rules.ch6.input,
        rules.ch7.input,
        rules.ch8.input,
        rules.ch9.input,
        rules.speed_accuracy.input,
        claims_ledger.LEDGER,


onsuccess:
    # pass / total per chapter from the claims ledger, if this checkout has one
    summary = claims_ledger.summary_text(Path.cwd())
    if summary:
        print(summary)
