"""Snakemake script: the claims ledger results/claims/all.csv from every chapter's claims table
(workflow/claims_ledger.py: CHAPTER_CLAIMS, the columns, the seeds)."""

import sys

import pandas as pd

from workflow import claims_ledger

sm = snakemake  # noqa: F821 - injected by Snakemake
sys.stderr = open(sm.log[0], "w")
tables = {chapter: pd.read_csv(sm.input[chapter]) for chapter in sm.params.chapters}
ledger = claims_ledger.build(tables, sm.params.preset, dict(sm.params.seeds))
ledger.to_csv(sm.output[0], index=False)
print(claims_ledger.summary(ledger).to_string(index=False), file=sys.stderr)
