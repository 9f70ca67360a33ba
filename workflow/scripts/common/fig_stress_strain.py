"""Snakemake script: stress-strain curves of all variants of a scene (thin plotting)."""

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import pandas as pd  # noqa: E402

sm = snakemake  # noqa: F821 - injected by Snakemake
fig, ax = plt.subplots(figsize=(6, 4))
for table, summary in zip(sm.input.tables, sm.input.summaries, strict=True):
    s = pd.read_csv(summary).iloc[0]
    ss = pd.read_csv(table)
    ax.plot(ss["strain"] * 100, ss["stress"],
            label=f"{s['variant']}: E = {s['young_modulus']:.3g}, peak {s['peak_stress']:.3g}")
ax.set_xlabel("axial strain (%)")
ax.set_ylabel("axial stress (model units)")
ax.set_title(f"{sm.params.scene}: bonded sample, uniaxial compression ({sm.params.preset})",
             fontsize=9)
ax.legend(fontsize=7)
fig.tight_layout()
fig.savefig(sm.output[0], dpi=120)
