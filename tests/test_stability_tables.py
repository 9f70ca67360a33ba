"""Stability at the extremes, collected (workflow/extremes_tables.py): every scene family of
the registry has an extremes table of its own or an explicit COVERED_BY entry, and every table
listed is written by the rule named for it (rule `stability` builds them all)."""

from __future__ import annotations

from conftest import ROOT, snakemake

from scenes.registry import families
from workflow import extremes_tables as xt


def test_every_registered_family_has_an_extremes_table():
    assert xt.uncovered(families()) == []


def test_a_new_family_without_a_table_is_reported():
    assert xt.uncovered([*families(), "ch99_new_family"]) == ["ch99_new_family"]


def test_entries_name_registered_families_and_listed_tables():
    fams = set(families())
    probed = {f for e in xt.EXTREMES.values() for f in e["families"]}
    assert probed <= fams and set(xt.COVERED_BY) <= fams
    assert not probed & set(xt.COVERED_BY), "a family with its own table needs no cover"
    for fam, (table, covers, not_covered) in xt.COVERED_BY.items():
        assert table in xt.EXTREMES, fam
        assert covers and not_covered, f"{fam}: say what the table covers and what not"
    for e in xt.EXTREMES.values():
        assert (ROOT / "workflow/report" / f"{e['caption']}.rst").exists()


def test_rule_stability_builds_every_table_by_its_rule(tmp_path):
    r = snakemake("-n", "stability", "--config", "preset=smoke", "--directory", str(tmp_path),
                  timeout=600)
    assert r.returncode == 0, r.stderr[-3000:]
    out = r.stdout + r.stderr
    for table, e in xt.EXTREMES.items():
        block = out.split(f"rule {e['rule']}:", 1)
        assert len(block) == 2, f"rule {e['rule']} not planned"
        assert f"output: {table}" in block[1].split("\n\n", 1)[0], table
