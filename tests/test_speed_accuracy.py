"""The speed-accuracy analysis (issue 16 item 4) on synthetic levels with known answers."""

from __future__ import annotations

import math

import pandas as pd
import pytest

from analysis.speed_accuracy import level_rows, recommend


def _levels():
    # a property converging as 1/n: 1.2, 1.05, 1.0125 against the finest 1.0
    return [{"level": f"n{n}", "n_particles": n * n, "steps": 10 * n, "core_s": float(n ** 3),
             "p": 1.0 + 0.2 * (10.0 / n) ** 2, "p_se": 0.01} for n in (10, 20, 40, 80)]


def test_self_convergence_judges_every_level_but_the_finest():
    rows = level_rows("fam", "study", _levels(), {"p": 0.06})
    finest = rows[rows["level"] == "n80"].iloc[0]
    assert finest["reference_kind"] == "reference" and math.isnan(finest["rel_error"])
    assert finest["within"] is None
    ref = 1.0 + 0.2 / 64
    err = rows.set_index("level")["rel_error"]
    assert err["n10"] == pytest.approx(abs(1.2 - ref) / ref, rel=1e-12)
    assert err["n40"] == pytest.approx(abs(1.0125 - ref) / ref, rel=1e-12)
    # se of the difference: hypot of the two levels' se, relative to the reference
    assert rows.set_index("level")["se_rel"]["n10"] == pytest.approx(math.hypot(0.01, 0.01) / ref)
    rec = recommend(rows).iloc[0]
    # n10 is 19.6 % off, n20 (1.05 - 1.003125) / 1.003125 = 4.67 % < 6 %: the cheapest within
    assert rec["recommended"] == "n20"
    assert rec["cost_ratio"] == pytest.approx(80.0 ** 3 / 20.0 ** 3)


def test_exact_reference_and_error_metrics():
    levels = [{"level": "a", "n_particles": 1, "steps": 1, "core_s": 1.0, "v": 1.1, "e": 0.2},
              {"level": "b", "n_particles": 4, "steps": 2, "core_s": 8.0, "v": 1.01, "e": 0.009}]
    rows = level_rows("f", "s", levels, {"v": 0.02, "e": 0.01}, references={"v": 1.0},
                      errors=("e",))
    assert set(rows["reference_kind"]) == {"exact"}
    got = rows.set_index(["level", "metric"])["rel_error"]
    assert got[("a", "v")] == pytest.approx(0.1) and got[("b", "v")] == pytest.approx(0.01)
    assert got[("a", "e")] == 0.2 and got[("b", "e")] == 0.009
    rec = recommend(rows).iloc[0]
    assert rec["recommended"] == "b" and rec["cost_ratio"] == 1.0
    assert "finest level measured" in rec["advice"]


def test_no_level_within_tolerance_says_so():
    levels = [{"level": "a", "n_particles": 1, "steps": 1, "core_s": 1.0, "e": 0.3},
              {"level": "b", "n_particles": 2, "steps": 1, "core_s": 2.0, "e": 0.2}]
    rec = recommend(level_rows("f", "s", levels, {"e": 0.1}, errors=("e",))).iloc[0]
    assert rec["recommended"] == "" and rec["max_rel_error"] == pytest.approx(0.2)
    assert rec["advice"].startswith("no level within tolerance")
    assert "use b or finer" in rec["advice"]


def test_a_level_passes_only_if_every_metric_does():
    levels = [{"level": "a", "n_particles": 1, "steps": 1, "core_s": 1.0, "x": 1.0, "y": 2.0},
              {"level": "b", "n_particles": 1, "steps": 1, "core_s": 2.0, "x": 1.0, "y": 1.0},
              {"level": "c", "n_particles": 1, "steps": 1, "core_s": 3.0, "x": 1.0, "y": 1.0}]
    rows = level_rows("f", "s", levels, {"x": 0.1, "y": 0.1})
    per = rows.pivot(index="level", columns="metric", values="within")
    assert per.loc["a", "x"] and not per.loc["a", "y"]
    assert recommend(rows).iloc[0]["recommended"] == "b"
    assert isinstance(rows, pd.DataFrame) and list(rows["level"].unique()) == ["a", "b", "c"]
