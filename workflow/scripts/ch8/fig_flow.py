"""Snakemake script: Figs 8-8 / 8-11: particle velocities of the last snapshot (arrows,
every few discs) and the flow apophyses of the interior's fitted velocity gradient."""

import sys
import textwrap

import numpy as np
import pandas as pd

from workflow.scripts.ch8.common import caption, plt, snapshot, spec_of

sm = snakemake  # noqa: F821 - injected by Snakemake
sys.stderr = open(sm.log[0], "w")
metas = list(sm.input.metas)
fig, axes = plt.subplots(len(metas), 1, figsize=(7, 2.6 * len(metas) + 0.6), squeeze=False)
for ax, p, fp in zip(axes[:, 0], metas, sm.input.flow, strict=True):
    spec = spec_of(p)
    s = snapshot(p, 1.0)
    pos, vel = s["pos"][:, :2], s["vel"][:, :2]
    k = np.arange(0, len(pos), max(1, len(pos) // 600))
    ax.quiver(pos[k, 0], pos[k, 1], vel[k, 0], vel[k, 1], np.hypot(*vel[k].T), width=0.002)
    fl = pd.read_csv(fp)
    txt = "no interior fit"
    if len(fl):
        r = fl.iloc[-1]
        c = pos.mean(axis=0)
        L = max(np.ptp(pos[:, 0]), np.ptp(pos[:, 1])) / 2
        for a in (r["p_apophysis_1_deg"], r["p_apophysis_2_deg"]):
            if np.isfinite(a):
                u = np.array([np.cos(np.radians(a)), np.sin(np.radians(a))])
                ax.plot(*np.c_[c - L * u, c + L * u], "r-", lw=1)
        txt = (f"Wk {r['p_wk']:.3f} (walls {r['w_wk']:.3f}), apophyses "
               f"{r['p_apophyses_angle_deg']:.1f} deg")
    ax.set_aspect("equal")
    ax.set_title(f"{spec['scene']}/{spec['variant']}, step {s['step']}: {txt}", fontsize=8)
fig.suptitle(f"{sm.params.title}\n" + textwrap.fill(caption(spec_of(metas[0])), 110),
             fontsize=8)
fig.tight_layout()
fig.savefig(sm.output[0], dpi=150)
