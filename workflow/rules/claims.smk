# Issue 16 item 2: the claims ledger results/claims/all.csv, every chapter's claims table in one
# (the chapters' tables are listed in workflow/claims_ledger.py: CHAPTER_CLAIMS); the pass / total
# per chapter is printed at the end of a successful run (Snakefile: onsuccess).

localrules:
    claims_ledger,


rule claims_ledger:
    input:
        **{chapter: REPORT.claims(path, chapter)
           for chapter, path in claims_ledger.CHAPTER_CLAIMS.items()},
    output:
        REPORT.ledger(claims_ledger.LEDGER),
    params:
        chapters=list(claims_ledger.CHAPTER_CLAIMS),
        preset=PRESET,
        seeds={chapter: claims_ledger.chapter_seeds(SELECTED_RUNS, chapter, PROBES)
               for chapter in claims_ledger.CHAPTER_CLAIMS},
    log:
        "results/claims/all.log",
    script:
        "../scripts/common/claims_ledger.py"
