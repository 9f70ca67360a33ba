"""Snakemake script: the moment experiments (docs/calibration.md) -> the bonded calibration
(tension + biaxial, Mohr-Coulomb fit per seed, mean +/- std over seeds) with the default
(unlimited moments on all contacts) next to a variant (moments on intact bonds only, or moments
limited by eta_roll), same packings, confinements and seeds, at the variant's sample width;
table and a figure of both envelopes."""

import json
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pandas as pd  # noqa: E402

from analysis.bonded import bonded_rows, mohr_coulomb_fit, run_row  # noqa: E402

sm = snakemake  # noqa: F821 - injected by Snakemake
sys.stderr = open(sm.log[0], "w")


def load(specs, metas, series, kind):
    return pd.DataFrame([run_row(json.loads(open(sp).read()), json.loads(open(me).read()),
                                 pd.read_csv(ts), kind)[0]
                         for sp, me, ts in zip(specs, metas, series, strict=True)])


inp = sm.input
sets = {"ref": (load(inp.ref_t_specs, inp.ref_t_metas, inp.ref_t_series, "tension"),
                load(inp.ref_b_specs, inp.ref_b_metas, inp.ref_b_series, "biaxial")),
        "exp": (load(inp.exp_t_specs, inp.exp_t_metas, inp.exp_t_series, "tension"),
                load(inp.exp_b_specs, inp.exp_b_metas, inp.exp_b_series, "biaxial"))}
w = float(sets["exp"][1]["width"].iloc[0])
out, peaks = [], []
for t, b in sets.values():
    t, b = t[t["width"] == w], b[b["width"] == w]  # the reference runs of the same size
    rows = bonded_rows(t, b)
    rows.insert(1, "rolling_resistance", b["rolling_resistance"].iloc[0])
    rows.insert(2, "eta_roll", float(b["eta_roll"].iloc[0]))
    rows.insert(3, "width", w)
    rows["wall_s_per_run_mean"] = float(pd.concat([t, b])["wall_s"].mean())
    out.append(rows)
    peaks.append(b)
pd.concat(out).to_csv(sm.output.table, index=False)
pd.concat(peaks).to_csv(sm.output.runs, index=False)

fig, ax = plt.subplots(figsize=(5.5, 4))
for b in peaks:
    ok = b[b["peak_reached"].astype(bool)]
    eta = float(b["eta_roll"].iloc[0])
    label = b["rolling_resistance"].iloc[0] + ("" if np.isnan(eta) else f", eta_roll {eta:g}")
    pts = ax.plot(ok["sigma_3_at_peak"], ok["peak_stress"], "o", ms=4, label=f"{label} peaks")
    f = mohr_coulomb_fit(ok["sigma_3_at_peak"], ok["peak_stress"])
    xs = np.linspace(0, ok["sigma_3_at_peak"].max() * 1.1, 10)
    ax.plot(xs, f["ucs"] + f["N"] * xs, lw=0.8, color=pts[0].get_color(),
            label=f"{label}: pooled MC phi {f['phi_deg']:.1f} deg, c {f['cohesion']:.3g}")
ax.set_xlabel("sigma_3 at peak")
ax.set_ylabel("peak sigma_1")
ax.set_title(f"bonded material: contact-moment variants (width {w:g})", fontsize=8)
ax.legend(fontsize=6)
fig.tight_layout()
fig.savefig(sm.output.figure, dpi=150)
