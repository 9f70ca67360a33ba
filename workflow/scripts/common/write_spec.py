"""Snakemake script: write the resolved spec of one run (params.spec) as JSON."""

import json
from pathlib import Path

sm = snakemake  # noqa: F821 - injected by Snakemake
Path(sm.output[0]).write_text(json.dumps(sm.params.spec, indent=1, sort_keys=True))
Path(sm.log[0]).write_text("spec written\n")
