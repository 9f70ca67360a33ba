"""Chapter 7 per-run summary: the existing analyses composed on one boudinage run (pure
functions of the run's arrays/tables, model units, degrees).

- fractures: :func:`analysis.fractures.fracture_traces` on the layer-layer broken-bond events
  (:func:`analysis.fractures.layer_events`; an elastic matrix's own breaks are counted apart as
  ``n_broken_matrix``; link 2.5 mean radii, at least 3 breaks per trace), angles to the layer
  (direction ``-dip``) and to sigma_1 (vertical: the confining walls; the side walls pull
  apart); ``*_crossing`` means over the traces crossing >= half the layer thickness
  (:func:`analysis.fractures.crossing_traces`); ``*_normals`` from each trace's bond normals
  (``analysis.fractures`` item 5, the claims' metric; the PCA means kept as their own rows);
- blocks: :func:`analysis.blocks.find_blocks` on the last snapshot (layer tag 1, min 5 discs),
  lengths along the initial layer direction, necks in the gaps;
- rotation: the final blocks followed back through every snapshot
  (:func:`analysis.rotation.fixed_set_rotation_series`, rigid least-squares rotation since the
  first snapshot, clockwise positive, thesis convention); sign consistency of the final
  rotations weighted by block size (blocks turning less than ``rot_tol`` deg not counted);
- structure type: :func:`analysis.structure.classify_structure`;
- first fracture: model extension (side walls) at the first record at which the number of
  broken layer-layer bonds reaches ``first_fracture_bonds`` (default 5 bonds: a small crack,
  not one stray bond);
- end blocks (Fig 7-22): ``end_rotation_excess`` = mean |final rotation| of the first and last
  block along the layer minus the size-weighted mean |final rotation| of the inner blocks
  (NaN with fewer than 3 blocks): how much more the layer's end blocks turn than the rest;
- stresses: mean sigma_xx, sigma_yy over the last ``tail`` fraction of the time series
  (:func:`analysis.mohr.stresses_from_timeseries`).
"""

from __future__ import annotations

import numpy as np
import pandas as pd

from analysis.blocks import find_blocks, first_fracture_strain, neck_thickness, thickness_profile
from analysis.fractures import (
    broken_count_at,
    crossing_traces,
    fracture_traces,
    layer_events,
    mean_angle,
)
from analysis.mohr import stresses_from_timeseries
from analysis.rotation import end_block_excess, final_block_rotations
from analysis.strain import wall_extension
from analysis.structure import classify_structure

LAYER_TAG = 1


def run_summary(spec: dict, ts: pd.DataFrame, events: pd.DataFrame, snapshots: list,
                min_size: int = 5, rot_tol: float = 0.5, first_fracture_bonds: int = 5,
                tail: float = 0.25) -> tuple[dict, pd.DataFrame, pd.DataFrame, pd.DataFrame]:
    """``(summary, traces, blocks, rotation)`` of one run (see module doc)."""
    g = spec["geometry"]
    angle = -float(g["dip"])
    last = snapshots[-1]
    rad = np.asarray(last["radius"])
    layer = np.asarray(last["tag"]) == LAYER_TAG
    n_events_all = len(events)
    events = layer_events(events, last["ids"], last["tag"], LAYER_TAG)
    # fractures
    if len(events):
        _, traces = fracture_traces(events, float(rad[layer].mean()), layer_angle_deg=angle,
                                    sigma1_angle_deg=90.0)
    else:
        traces = pd.DataFrame(columns=["n_events", "angle_to_layer_deg", "angle_to_sigma1_deg",
                                       "mode", "frac_tensile"])
    # blocks
    pos = np.asarray(last["pos"])[:, :2]
    _, blocks = find_blocks(last["ids"], pos, rad, last["tag"], last["bonds"], LAYER_TAG,
                            layer_angle_deg=angle, min_size=min_size)
    necks = (neck_thickness(blocks, pos, rad, layer, layer_angle_deg=angle)
             if len(blocks) > 1 else np.array([]))
    # rotation of the final blocks through time
    ids = np.asarray(last["ids"])
    lab, _ = find_blocks(last["ids"], pos, rad, last["tag"], last["bonds"], LAYER_TAG,
                         layer_angle_deg=angle, min_size=min_size)
    sets = [ids[lab == k] for k in range(len(blocks))]
    rot, r_final, sizes, cons = final_block_rotations(snapshots, sets, angle, rot_tol)
    # structure
    st, th = thickness_profile(pos[layer], rad[layer], angle, spacing=0.5,
                               margin=2.0 * float(rad.max()))
    thick0 = float(g["thickness"])
    struct = classify_structure(
        len(blocks), thick0, necks,
        traces["angle_to_layer_deg"].to_numpy(float) if len(traces) else (),
        traces["n_events"].to_numpy(float) if len(traces) else None,
        r_final if len(r_final) else None, sizes if len(sizes) else None,
        min_thickness=float(th.min()) if len(th) else None)
    # strain, first fracture, stresses
    ext = np.asarray(wall_extension(ts), float)
    n_layer_broken = broken_count_at(ts["step"], events["step"]) if len(events) else (
        np.zeros(len(ts)))
    ff = first_fracture_strain(ext, n_layer_broken, threshold=first_fracture_bonds)
    cross = crossing_traces(traces, thick0) if len(traces) else traces
    order = rot[rot["step"] == rot["step"].max()].sort_values("block") if len(r_final) else rot
    end_excess = (end_block_excess(order["rotation_deg"], order["n"]) if len(r_final)
                  else float("nan"))
    s = stresses_from_timeseries(ts)
    n_tail = max(1, int(tail * len(s)))
    lengths = blocks["length"].to_numpy(float) if len(blocks) else np.array([])
    m, ld = spec["material"], spec["loading"]
    summary = {
        "scene": spec["scene"], "variant": spec["variant"], "preset": spec["preset"],
        "seed": spec["seed"], "cohesion": m["cohesion"], "confining": ld["confining_stress"],
        "dip": g["dip"], "thickness": thick0, "ends": g["ends"],
        "matrix": m.get("matrix", "ductile"),
        "final_extension": float(ext[-1]),
        "n_bonds0": int((ts["n_bonds"] + ts["n_broken"]).max()),
        "n_broken": int(len(events)),
        "n_broken_matrix": int(n_events_all - len(events)),
        "n_traces": int(len(traces)),
        "mean_angle_to_layer": mean_angle(traces, "angle_to_layer_deg"),
        "mean_angle_to_sigma1": mean_angle(traces, "angle_to_sigma1_deg"),
        "n_traces_crossing": int(len(cross)),
        "mean_angle_to_layer_crossing": mean_angle(cross, "angle_to_layer_deg"),
        "mean_angle_to_sigma1_crossing": mean_angle(cross, "angle_to_sigma1_deg"),
        "mean_angle_to_layer_normals": mean_angle(traces, "angle_to_layer_normals_deg"),
        "mean_angle_to_sigma1_normals": mean_angle(traces, "angle_to_sigma1_normals_deg"),
        "end_rotation_excess": end_excess,
        "frac_tensile": (float(np.average(traces["frac_tensile"], weights=traces["n_events"]))
                         if len(traces) else np.nan),
        "n_blocks": int(len(blocks)),
        "block_length_mean": float(lengths.mean()) if len(lengths) else np.nan,
        "block_length_max": float(lengths.max()) if len(lengths) else np.nan,
        "block_length_min": float(lengths.min()) if len(lengths) else np.nan,
        "structure": struct["type"], "structure_rule": struct.get("rule"),
        "disaggregated": struct["disaggregated"],
        "necked_fraction": struct.get("necked_fraction"),
        "min_thickness_ratio": struct.get("min_thickness_ratio"),
        "first_fracture_strain": float(ff),
        "rotation_sign_fraction": float(cons["fraction"]),
        "rotation_mean_sign": float(cons["mean_sign"]),
        "rotation_n_blocks": int(cons["n"]),
        "mean_abs_rotation": (float(np.average(np.abs(r_final), weights=sizes))
                              if len(r_final) else np.nan),
        "sxx_tail": float(s["sxx"].iloc[-n_tail:].mean()),
        "syy_tail": float(s["syy"].iloc[-n_tail:].mean()),
        "s1_tail": float(s["s1"].iloc[-n_tail:].mean()),
        "s3_tail": float(s["s3"].iloc[-n_tail:].mean()),
        "s1_max": float(s["s1"].max()),
    }
    return summary, traces, blocks, rot


def envelope_for(materials: pd.DataFrame, micro_cohesion: float, prefix: str = "bonded"):
    """Mohr-Coulomb envelope of a layer with micro cohesion C from the calibration table
    (``results/calibration/materials.csv``): the calibrated bonded material's macro cohesion
    and tensile strength scaled by C / C_cal (the thesis's "macro = 0.28 x micro" is such a
    linear scaling; our table gives its own ratio), friction angle as calibrated."""
    from analysis.mohr import MohrCoulomb

    rows = materials[materials["material"].str.startswith(prefix)]
    name = rows["material"].iloc[0]
    c_cal = float(name.rsplit("C", 1)[1])
    val = {r["property"]: float(r["value"]) for _, r in rows[rows["material"] == name].iterrows()}
    k = micro_cohesion / c_cal
    return MohrCoulomb(cohesion=k * val["cohesion"], phi_deg=val["friction_angle_deg"],
                       tensile=k * val["tensile_strength"])
