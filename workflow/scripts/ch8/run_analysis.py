"""Snakemake script: chapter-8 analysis tables of one run, by set-up (params.kind):
``verification`` (homogeneous matrix: passive markers and the flow field,
analysis.shear_verification), ``block`` (rigid block rotation vs Jeffery, analysis.jeffery) or
``layer`` (blocks, rotation, structure and the strain analysis, analysis.shear_boudinage)."""

import json
import sys
from pathlib import Path

import numpy as np

from analysis.flow import wk_readings
from analysis.jeffery import compare
from analysis.run_io import load_events, load_snapshots, load_timeseries
from analysis.shear_boudinage import bulk_deformation, run_summary
from analysis.shear_verification import block_rotation, flow_series, linear_fit, marker_series
from scenes.ch8 import layer_angle

sm = snakemake  # noqa: F821 - injected by Snakemake
sys.stderr = open(sm.log[0], "w")
run = Path(sm.input.meta).parent
spec = json.loads(Path(sm.input.spec).read_text())
meta = json.loads(Path(sm.input.meta).read_text())
ts = load_timeseries(run)
snaps = load_snapshots(run)
bulk = bulk_deformation(ts)
ld = spec["loading"]
t_ramp = ld["t1"] * meta["dt"]  # the ramp's end (model time)
base = {"scene": spec["scene"], "variant": spec["variant"], "preset": spec["preset"],
        "seed": spec["seed"], "mode": ld.get("mode", "simple"),
        "n_particles": meta["n_particles"], "steps": meta["steps"], "dt": meta["dt"],
        "wall_s": meta["wall_s"], "particle_steps_per_s": meta["particle_steps_per_s"],
        "threads": meta["threads"], "final_gamma": float(bulk["gamma"].iloc[-1]),
        "final_extension": float(bulk["extension"].iloc[-1]),
        "shear_rate_applied": ld["applied"].get("shear_rate", np.nan),
        "strain_rate_applied": ld["applied"].get("strain_rate", np.nan)}
kind = sm.params.kind
if kind == "verification":
    w, h = spec["packing"]["width"], spec["packing"]["height"]
    box = (0.0, w, 0.0, h)
    ms, last = marker_series(snaps, bulk, box, spacing=h / 5.0, margin=0.5)
    fl = flow_series(snaps, ts, box, margin=0.5)
    ms.to_csv(sm.output.series, index=False)
    last.to_csv(sm.output.detail, index=False)
    fl.to_csv(sm.output.extra, index=False)
    wall_fit = linear_fit(bulk["time"], bulk["gamma"], t_from=t_ramp)
    mark_fit = linear_fit(ms["time"], ms["internal_gamma"], t_from=t_ramp)
    tail = fl[fl["step"] >= fl["step"].max() / 2] if len(fl) else fl
    rates = ld["applied"]
    readings = (wk_readings(rates["strain_rate"], rates["shear_rate"]).to_dict("records")
                if "strain_rate" in rates else [])
    fin = ms.iloc[-1]
    summary = {**base, "kind": kind,
               "expected_deg": fin["expected_deg"], "vertical_mean_deg": fin["vertical_mean_deg"],
               "vertical_std_deg": fin["vertical_std_deg"],
               "vertical_max_err_deg": fin["vertical_max_err_deg"],
               "vertical_n": int(fin["vertical_n"]), "internal_gamma": fin["internal_gamma"],
               "horizontal_max_abs_deg": fin["horizontal_max_abs_deg"],
               "horizontal_rms_max": fin["horizontal_rms_max"],
               "horizontal_rms0_max": fin["horizontal_rms0_max"],
               "wall_gamma_rate": wall_fit["slope"], "wall_gamma_r2": wall_fit["r2"],
               "marker_gamma_rate": mark_fit["slope"], "marker_gamma_r2": mark_fit["r2"],
               "marker_gamma_max_residual": mark_fit["max_residual"],
               "n_flow_snapshots": int(len(tail)),
               **{f"{k}_tail": float(tail[k].mean()) if len(tail) else np.nan
                  for k in ("p_L_xx", "p_L_xy", "p_L_yx", "p_L_yy", "p_vorticity", "p_wk",
                            "p_apophyses_angle_deg", "w_L_xx", "w_L_xy", "w_L_yy", "w_wk",
                            "w_apophyses_angle_deg")},
               "p_wk_tail_std": float(tail["p_wk"].std(ddof=1)) if len(tail) > 1 else np.nan,
               "wk_readings": readings}
elif kind == "block":
    rot = block_rotation(snaps, bulk)
    rot.to_csv(sm.output.series, index=False)
    R = float(spec["geometry"]["aspect_ratio"])
    cmp = compare(R, rot["gamma"], rot["rotation_deg"])
    cmp.to_csv(sm.output.detail, index=False)
    Path(sm.output.extra).write_text("")
    at = cmp.set_index("gamma")
    summary = {**base, "kind": kind, "aspect_ratio": R,
               "block_width": spec["geometry"]["block_width"],
               "rotation_final_deg": float(rot["rotation_deg"].iloc[-1]),
               **{f"{k}_at_0.5": float(at[k].get(0.5, np.nan)) if len(at) else np.nan
                  for k in ("measured_deg", "jeffery_deg", "rel_error")}}
else:
    ev = load_events(run)
    summary, blocks, rot, strain = run_summary(spec, ts, ev, snaps, layer_angle(spec))
    strain.to_csv(sm.output.series, index=False)
    blocks.to_csv(sm.output.detail, index=False)
    rot.to_csv(sm.output.extra, index=False)
    summary = {**base, **summary, "kind": kind, "final_gamma": base["final_gamma"],
               "continued": bool(spec.get("continue_from"))}
Path(sm.output.summary).write_text(json.dumps(summary, indent=1, default=float))
