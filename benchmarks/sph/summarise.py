"""Markdown summary of the SPH benchmark tables (for docs/benchmarks/sph.md).

Usage: python summarise.py RESULTS_DIR > docs/benchmarks/sph.md
"""

from __future__ import annotations

import json
import sys
from pathlib import Path

import pandas as pd


def fmt(x, digits=3):
    if isinstance(x, float):
        if x != x:
            return "-"
        return f"{x:.{digits}g}"
    return str(x)


def table(df, cols):
    lines = ["| " + " | ".join(cols) + " |", "|" + "---|" * len(cols)]
    for _, r in df.iterrows():
        lines.append("| " + " | ".join(fmt(r[c]) for c in cols) + " |")
    return "\n".join(lines)


def main():
    d = Path(sys.argv[1] if len(sys.argv) > 1 else "results/benchmarks")
    out = ["# SPH benchmarks (issue 3)", "",
           "Produced by `snakemake --cores 2 sph_benchmarks` (rules in "
           "`workflow/rules/bench_sph.smk`); CSV copies beside this file. Timings are wall "
           "clock on a shared 2-core VM and noisy.", ""]
    p = d / "sph_poiseuille.csv"
    if p.exists():
        df = pd.read_csv(p)
        df["l2_error_%"] = 100 * df["l2_error"]
        df["startup_%"] = 100 * df["l2_error_startup"]
        df["Mpairs_per_s"] = df["pairs_per_s"] / 1e6
        out += ["## Poiseuille (Morris et al. 1997), t_end = 1 s, ours vs PySPH", "",
                table(df.sort_values(["resolution", "code", "kernel", "dt_factor", "threads"]),
                      ["code", "kernel", "h_over_dx", "dt_factor", "resolution", "particles",
                       "threads", "steps", "l2_error_%", "startup_%", "wall_s",
                       "us_per_particle_step", "Mpairs_per_s"]), ""]
        notes = df["note"].dropna().unique()
        if len(notes):
            out += ["Notes: " + "; ".join(map(str, notes)), ""]
    p = d / "sph_extremes.csv"
    if p.exists():
        df = pd.read_csv(p)
        out += ["## Stability at the extremes (20 across, L = 0.1 m, t_end = 2 L / U)", "",
                table(df, ["viscosity", "flow_speed", "c0_factor", "reynolds", "dt",
                           "limiting_criterion", "est_steps", "steps", "outcome", "reason",
                           "l2_error"]), ""]
    p = d / "sph_scaling.csv"
    if p.exists():
        df = pd.read_csv(p)
        df["Mpairs_per_s"] = df["pairs_per_s"] / 1e6
        out += ["## Scaling and pair throughput (periodic fluid box)", "",
                table(df, ["n_particles", "threads", "pairs", "pair_loop_s", "Mpairs_per_s",
                           "speedup_vs_1_thread", "step_s", "us_per_particle_step", "rss_mb",
                           "solver_mb"]), ""]
        s = d / "sph_scaling_summary.json"
        if s.exists():
            out += ["```json", json.dumps(json.loads(s.read_text()), indent=2), "```", ""]
    p = d / "sph_neighbour_strategy.csv"
    if p.exists():
        df = pd.read_csv(p)
        out += ["## Neighbour strategy (per force evaluation)", "",
                table(df, ["strategy", "n_particles", "passes", "eval_s", "us_per_particle",
                           "relative_to_best", "note"]), ""]
    print("\n".join(out))


if __name__ == "__main__":
    main()
