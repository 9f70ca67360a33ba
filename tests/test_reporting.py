"""The report's labels (workflow/reporting.py): which runs an entry read, their seeds and the
parameters that differ between them; a missing caption stops the workflow."""

from __future__ import annotations

import pytest

from workflow import reporting


def test_runs_read_finds_the_runs_under_the_run_root_in_order():
    paths = ["results/runs/smoke/ch7_a/c0.1.s1/meta.json",
             "results/runs/smoke/ch7_a/c0.1.s1/spec.json",
             "results/runs/smoke/ch7_b/x/snapshots",
             "results/runs/quick/ch7_a/c0.1.s2/meta.json",  # another preset's: not this root
             "results/tables/ch7_runs.csv"]
    assert reporting.runs_read(paths, "results/runs/smoke") == [("ch7_a", "c0.1.s1"),
                                                                ("ch7_b", "x")]


def test_provenance_gives_seeds_runs_and_the_varied_keys():
    runs = {("s", "a"): {"seed": 2, "variant": "a", "material": {"cohesion": 0.1, "young": 1},
                         "packing_id": "p2"},
            ("s", "b"): {"seed": 1, "variant": "b", "material": {"cohesion": 0.2, "young": 1},
                         "packing_id": "p1"},
            ("t", "c"): {"seed": 1, "variant": "c", "material": {"cohesion": 0.2, "young": 1},
                         "packing_id": "p1"}}
    p = reporting.provenance(runs, list(runs), "quick")
    assert p == {"preset": "quick", "seeds": "1 2", "runs": "s x2, t x1",
                 "varied": "material.cohesion"}
    assert reporting.provenance(runs, [], "quick")["seeds"] == "-"


def test_a_missing_caption_stops_the_workflow_at_parse_time(tmp_path):
    # Report.caption is called when the rules are parsed: every dry run (tests/test_workflow.py)
    # therefore checks that every caption the rules name exists
    (tmp_path / "there.rst").write_text("x")
    rep = reporting.Report({}, "smoke", "results/runs/smoke", tmp_path)
    assert rep.caption("there") == str(tmp_path / "there.rst")
    with pytest.raises(FileNotFoundError, match="missing.rst"):
        rep.figure("results/figures/fig_9_01.png", "9-01", "ch9", "missing")
