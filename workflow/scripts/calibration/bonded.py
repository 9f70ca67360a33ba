"""Snakemake script: bonded tension + biaxial runs -> per-run peaks, calibration rows, figure."""

import json
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pandas as pd  # noqa: E402

from analysis.bonded import (  # noqa: E402
    bonded_rows,
    mohr_coulomb_fit,
    resolution_rows,
    run_row,
)

sm = snakemake  # noqa: F821 - injected by Snakemake
sys.stderr = open(sm.log[0], "w")


def load(specs, metas, series, kind):
    out, curves = [], []
    for sp, me, ts in zip(specs, metas, series, strict=True):
        row, c = run_row(json.loads(open(sp).read()), json.loads(open(me).read()),
                         pd.read_csv(ts), kind)
        out.append(row)
        curves.append((row, c))
    return pd.DataFrame(out), curves


tension, tcurves = load(sm.input.t_specs, sm.input.t_metas, sm.input.t_series, "tension")
biaxial, bcurves = load(sm.input.b_specs, sm.input.b_metas, sm.input.b_series, "biaxial")
pd.concat([tension, biaxial]).to_csv(sm.output.runs, index=False)
# materials.csv: the preset's own (largest) size, all its seeds; the other sizes -> resolution
w_cal = biaxial["width"].max()
rows = bonded_rows(tension[tension["width"] == w_cal], biaxial[biaxial["width"] == w_cal])
rows.to_csv(sm.output.rows, index=False)
resolution_rows(tension, biaxial).to_csv(sm.output.resolution, index=False)
# the figure: the preset's size, its first seed
s_t, s_b = tension["seed"].min(), biaxial["seed"].min()
tcurves = [(r, c) for r, c in tcurves if r["width"] == w_cal and r["seed"] == s_t]
bcurves = [(r, c) for r, c in bcurves if r["width"] == w_cal and r["seed"] == s_b]
tension = tension[(tension["width"] == w_cal) & (tension["seed"] == s_t)]
biaxial = biaxial[(biaxial["width"] == w_cal) & (biaxial["seed"] == s_b)]

fig, (a1, a2) = plt.subplots(1, 2, figsize=(9, 3.8))
for r, c in tcurves:
    a1.plot(c["strain"], -c["stress"], lw=0.8, label=f"tension, seed {r['seed']}")
for r, c in bcurves:
    a1.plot(c["strain"], c["stress"], lw=0.8, label=f"sigma_3 = {r['confining_stress']:g}")
a1.set_xlabel("axial strain (compression +)")
a1.set_ylabel("axial stress sigma_1 (compression +)")
a1.legend(fontsize=6)
ok = biaxial[biaxial["peak_reached"]]
nan = float("nan")
f = (mohr_coulomb_fit(ok["sigma_3_at_peak"], ok["peak_stress"]) if len(ok) >= 2
     else {"phi_deg": nan, "cohesion": nan, "ucs": nan, "N": nan})
a2.plot(ok["sigma_3_at_peak"], ok["peak_stress"], "o", label="biaxial peaks")
no = biaxial[~biaxial["peak_reached"]]
a2.plot(no["sigma_3_at_peak"], no["peak_stress"], "x", label="no peak (last value, excluded)")
a2.plot(0 * tension["peak_stress"] - tension["peak_stress"], 0 * tension["peak_stress"], "s",
        label="tension (sigma_3 = -T)")
xs = np.linspace(0, biaxial["sigma_3_at_peak"].max() * 1.1, 10)
a2.plot(xs, f["ucs"] + f["N"] * xs, lw=0.8,
        label=f"MC: phi {f['phi_deg']:.1f} deg, c {f['cohesion']:.3g}")
a2.set_xlabel("sigma_3 at peak")
a2.set_ylabel("peak sigma_1")
a2.legend(fontsize=6)
fig.suptitle(f"bonded BrittleBeam analogue, micro C = {biaxial['cohesion_micro'].iloc[0]:g} "
             f"({biaxial['preset'].iloc[0]} preset)", fontsize=9)
fig.tight_layout()
fig.savefig(sm.output.figure, dpi=150)
