"""Snakemake script: the dashpot experiment (docs/calibration.md) -> macroscopic viscosity with
D = r1 + r2 (ESyS LinearDashpot source, our default), D = (r1 + r2) / 2 (the thesis's text) and
with the micro-viscosity x4, and with the disc density / 4 (inertial number / 2 at the same
rate), same packings, rates and seeds, at the experiment's sample width.
``alpha_effective`` = alpha x D / (r1 + r2): if the dashpot set the slope, slope / alpha_effective
would be the same in every row."""

import json
import sys

import pandas as pd

from analysis.viscous import calibration_rows, run_summary

sm = snakemake  # noqa: F821 - injected by Snakemake
sys.stderr = open(sm.log[0], "w")


def load(specs, metas, series):
    return pd.DataFrame([run_summary(json.loads(open(sp).read()), json.loads(open(me).read()),
                                     pd.read_csv(ts))
                         for sp, me, ts in zip(specs, metas, series, strict=True)])


ref = load(sm.input.ref_specs, sm.input.ref_metas, sm.input.ref_series)
half = load(sm.input.exp_specs, sm.input.exp_metas, sm.input.exp_series)
x4 = load(sm.input.x4_specs, sm.input.x4_metas, sm.input.x4_series)
rho = load(sm.input.rho_specs, sm.input.rho_metas, sm.input.rho_series)
ref = ref[ref["width"] == half["width"].iloc[0]]  # the reference runs of the same size
out = []
for label, runs in (("r1+r2", ref), ("(r1+r2)/2", half), ("r1+r2", x4), ("r1+r2", rho)):
    rows, _ = calibration_rows(runs)
    alpha = float(runs["viscosity_micro"].iloc[0])
    rows.insert(1, "density", float(runs["density"].iloc[0]))
    rows.insert(1, "dashpot_length", label)
    rows.insert(2, "alpha", alpha)
    rows.insert(3, "alpha_effective", alpha * (0.5 if label == "(r1+r2)/2" else 1.0))
    rows.insert(4, "width", float(runs["width"].iloc[0]))
    rows["wall_s_per_run_mean"] = float(runs["wall_s"].mean())
    out.append(rows)
pd.concat(out).to_csv(sm.output[0], index=False)
