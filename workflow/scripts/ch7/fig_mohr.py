"""Snakemake script: Figs 7-11 / 7-13, Mohr circles of the cohesion (confining-force) series
(``params.by``) with the failure envelope from results/calibration/materials.csv (bonded
material: macro cohesion and tensile strength per unit micro cohesion, friction angle),
sigma_1 measured (tail mean), sigma_3 from the envelope (thesis construction) and the
measured sigma_3 dashed."""

import sys

import numpy as np
import pandas as pd

from analysis.boudinage import envelope_for
from analysis.mohr import circle_points, mohr_circle, sigma3_at_failure
from workflow.scripts.ch7.common import plt, spec_of

sm = snakemake  # noqa: F821 - injected by Snakemake
sys.stderr = open(sm.log[0], "w")
runs = pd.read_csv(sm.input.runs)
mats = pd.read_csv(sm.input.materials)
sel = runs[(runs["scene"] == sm.params.scene) & (runs["seed"] == runs["seed"].min())]
fig, axes = plt.subplots(1, len(sel), figsize=(3.2 * len(sel), 3.2), squeeze=False)
# the envelope of the runs' own bond model (materials.csv holds every calibrated model)
model = spec_of(sm.input.example)["material"].get("bond_model", "brittle_beam")
for ax, (_, r) in zip(axes[0], sel.sort_values(sm.params.by).iterrows(), strict=True):
    env = envelope_for(mats, r["cohesion"], prefix=f"bonded_{model}_")
    s1 = r["s1_tail"]
    s3e, mode = sigma3_at_failure(s1, env)
    sig = np.linspace(-env.tensile, max(s1, env.tensile) * 1.2, 200)
    ax.plot(sig, env.cohesion + sig * np.tan(np.radians(env.phi_deg)), "k")
    ax.plot([-env.tensile, -env.tensile], [0, env.cohesion - env.tensile
                                            * np.tan(np.radians(env.phi_deg))], "k")
    c, rr = mohr_circle(s1, s3e)
    ax.plot(*circle_points(c, rr), "b", label=f"s3 envelope ({mode})")
    c, rr = mohr_circle(s1, r["s3_tail"])
    ax.plot(*circle_points(c, rr), "g--", label="s3 measured")
    ax.set_title(f"c = {r['cohesion']:g}, f = {r['confining']:g}: s1 = {s1:.3g}", fontsize=8)
    ax.set_xlabel("sigma_n")
    ax.set_ylabel("tau")
    ax.set_aspect("equal", adjustable="datalim")
    ax.legend(fontsize=6)
spec = spec_of(sm.input.example)
fig.suptitle(f"{sm.params.title} (envelope: calibration {sm.params.preset_note}, phi "
             f"{env.phi_deg:.1f}; {spec['preset']}, seed {spec['seed']})", fontsize=8)
fig.tight_layout()
fig.savefig(sm.output[0], dpi=150)
