# Issue 16 item 5: every family's stability-at-the-extremes table, built and put in the report
# (workflow/extremes_tables.py: which table probes which scene family; each rule's output is
# flagged with REPORT.extremes). Not part of `all`
# (probe runs and the SPH benchmark); `make report` builds it.

localrules:
    stability,


rule stability:
    input:
        list(extremes_tables.EXTREMES),
