"""Boudinage structure type from measured block, neck and fracture quantities (a heuristic).

Types (thesis ch. 7, Figs 7-5 .. 7-10; ch. 8, Fig 8-19): ``pinch-and-swell`` (the layer thins
and swells but stays in one piece), ``drawn`` (separated blocks still linked by thinned necks of
layer material), ``torn`` (blocks separated by clean gaps), ``domino`` (blocks cut by oblique
fractures and rotated, sliding past each other). ``intact`` is returned when the layer has
neither fractured through nor necked.

Decision rules, applied in order (thresholds are arguments, defaults below):

0. ``n_blocks == 0``: no bonded block is left (every layer bond broken, or only fragments below
   the block size): the layer is a band of unbonded grains, still viscous through the
   matrix's pair forces. Its shape decides as in rule 1 (``intact`` / ``pinch-and-swell`` by
   the thinnest station), with ``disaggregated`` True and the rule saying so.
1. ``n_blocks <= 1``: no fracture has cut the layer. ``intact`` if the thinnest station of the
   layer is still >= ``intact_ratio`` (0.9) of the initial thickness (less than 10 % thinning is
   within the packing's roughness), else ``pinch-and-swell``. If no thickness ratio is given,
   ``pinch-and-swell``.
2. ``domino`` if the fractures are oblique, i.e. the (event-weighted) mean acute angle between
   the traces and the layer is below ``oblique_deg`` (60: tensile fractures normal to the layer
   are at ~90, hybrid/shear ones of a Coulomb material at 90 - (45 - phi/2) ~ 57 or less, phi ~
   24), *and* the blocks have rotated: size-weighted mean |rotation| >= ``rotation_deg`` (3
   degrees, above the +/-1-2 degree noise of the principal axis of a rough block). Without
   rotation data the angle alone decides.
3. Otherwise the gaps decide: a gap has a *neck* if its minimum layer thickness is at least
   ``neck_ratio`` (0.1) of the initial layer thickness (about one small grain in a layer ~10
   grains thick: a continuous chain of layer material bridges the gap). ``drawn`` if at least
   half of the gaps have necks, else ``torn``. Gaps with no positive separation (overlapping
   projections, NaN neck) count as not necked.
"""

from __future__ import annotations

import numpy as np

STRUCTURE_TYPES = ("intact", "pinch-and-swell", "drawn", "torn", "domino")


def classify_structure(
    n_blocks: int,
    layer_thickness: float,
    neck_thicknesses=(),
    fracture_angles_deg=(),
    fracture_weights=None,
    rotations_deg=None,
    block_sizes=None,
    min_thickness: float | None = None,
    oblique_deg: float = 60.0,
    rotation_deg: float = 3.0,
    neck_ratio: float = 0.1,
    intact_ratio: float = 0.9,
) -> dict:
    """Structure type and the quantities that decided it (see module doc for the rules).

    ``layer_thickness``: initial layer thickness; ``neck_thicknesses``: per gap between
    neighbouring blocks (``analysis.blocks.neck_thickness``); ``fracture_angles_deg``: acute
    angles of the traces to the layer (``analysis.fractures``), optionally weighted;
    ``rotations_deg``/``block_sizes``: per-block rotation and size; ``min_thickness``: the
    thinnest station of the unbroken layer (rule 1). Returns a dict with ``type`` and the
    measured values (``mean_fracture_angle``, ``mean_abs_rotation``, ``necked_fraction``,
    ``min_thickness_ratio``, ``rule``)."""
    ang = np.asarray(fracture_angles_deg, dtype=float)
    mean_ang = (
        float(np.average(ang, weights=fracture_weights)) if len(ang) else float("nan")
    )
    if rotations_deg is not None and len(rotations_deg):
        rot = np.abs(np.asarray(rotations_deg, dtype=float))
        mean_rot = float(np.average(rot, weights=block_sizes))
    else:
        mean_rot = float("nan")
    necks = np.asarray(neck_thicknesses, dtype=float)
    necked = np.nan_to_num(necks, nan=0.0) >= neck_ratio * layer_thickness
    necked_frac = float(necked.mean()) if len(necks) else float("nan")
    tr = float(min_thickness / layer_thickness) if min_thickness is not None else float("nan")
    out = {
        "mean_fracture_angle": mean_ang,
        "mean_abs_rotation": mean_rot,
        "necked_fraction": necked_frac,
        "min_thickness_ratio": tr,
        "n_blocks": int(n_blocks),
        "disaggregated": bool(n_blocks == 0),
    }
    if n_blocks == 0:
        kind = "intact" if np.isfinite(tr) and tr >= intact_ratio else "pinch-and-swell"
        return {**out, "type": kind,
                "rule": "0: no bonded block left (unbonded band), by its thinning"}
    if n_blocks <= 1:
        if np.isfinite(tr) and tr >= intact_ratio:
            return {**out, "type": "intact", "rule": "1: one block, no necking"}
        return {**out, "type": "pinch-and-swell", "rule": "1: one block"}
    oblique = np.isfinite(mean_ang) and mean_ang < oblique_deg
    rotated = (not np.isfinite(mean_rot)) or mean_rot >= rotation_deg
    if oblique and rotated:
        return {**out, "type": "domino", "rule": "2: oblique fractures, rotated blocks"}
    if len(necks) and necked_frac >= 0.5:
        return {**out, "type": "drawn", "rule": "3: most gaps necked"}
    return {**out, "type": "torn", "rule": "3: clean gaps"}
