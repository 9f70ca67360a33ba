"""Fracture traces from bond-break events (pure functions of ``events.csv``, model units).

Input: the run's events table (README "Run directory contract"): one row per broken bond with
``step, id1, id2, x, y`` (bond midpoint), ``nx, ny`` (unit centre-to-centre normal) and
``mode`` (``tensile``: the pair no longer touches when the break is found; ``shear``: still in
contact).

Method:
1. **Clustering** (:func:`cluster_events`): single linkage of the break midpoints. Two breaks are
   linked when their midpoints are closer than ``link_distance`` (default in
   :func:`fracture_traces`: 2.5 mean particle radii, i.e. roughly the spacing of neighbouring
   bonds, so a crack through one layer of bonds after another is one chain) and, optionally,
   when their steps differ by at most ``step_window``. A trace is a connected component of
   that graph.
2. **Orientation**: the principal axis (PCA) of the trace's midpoints, an axis angle in [0, 180)
   anticlockwise from +x. Relative angles are acute, in [0, 90]: ``angle_to_layer`` (90 = a
   fracture normal to the layer) and ``angle_to_sigma1`` (0 = parallel to sigma_1). The signed
   ``angle_to_layer_signed`` in (-90, 90] is anticlockwise from the layer to the trace.
3. **Length**: extent of the midpoints along the trace axis (max - min projection);
   ``width`` the extent across it; ``extent_across_layer`` the extent along the layer normal
   (compare with the layer thickness to see whether a trace crosses the layer).
4. **Crossing traces** (:func:`crossing_traces`, the orientation metric of the ch. 7 claims
   since the quick runs): only traces whose ``extent_across_layer`` is at least
   ``min_fraction`` (default 0.5) of the layer thickness. Why: in a layer only ~4 discs thick a
   crack through the layer is ~4 bond midpoints long, shorter than the spread of breaks along
   a layer edge, so the PCA axis of a short or edge-parallel cluster follows the layer (the
   smoke/quick runs gave a mean of 26-63 deg to the layer for visibly layer-normal cracks).
   A trace that spans at least half the thickness is a crack *through* the layer, and its
   axis is the crack's. This is a definition of what a fracture is, fixed before it was
   applied to the claim runs; the unfiltered mean stays in the claims table as its own row.
5. **Orientation from the bond normals** (``crack_normals_deg``, the ch. 7 claims' metric
   since the quick chapter run): a broken bond's centre-to-centre normal ``(nx, ny)`` crosses
   the crack, so the crack runs perpendicular to the axial mean of its bonds' normals
   (:func:`analysis.geometry.axial_mean`, doubled angles; ``normal_coherence`` = the mean
   resultant length R, 1 = all normals parallel). Unlike the PCA of the midpoints (item 2) it
   does not depend on how the breaks are spread along a thin layer: the PCA axis of a trace
   that runs through a 4-disc layer and then along its edge follows the edge, its bonds'
   normals still point across the crack. Exact for tensile (mode I) breaks; for shear
   breaks the normals are those of the sheared bonds (reported per trace with ``mode``).
   Why it was added: the crossing filter of item 4 left the quick ductile runs at 66 +/- 23
   deg to the layer, with the unfiltered 64 +/- 21, so the filter alone did not remove the
   artefact; both are kept in the claims table.
6. **Mode** from the fraction of the trace's events that are tensile: ``tensile`` if
   ``frac_tensile >= mode_split[1]`` (default 0.75), ``shear`` if ``<= mode_split[0]``
   (default 0.25), otherwise ``hybrid``.
"""

from __future__ import annotations

import numpy as np
import pandas as pd
from scipy.sparse import coo_matrix
from scipy.sparse.csgraph import connected_components
from scipy.spatial import cKDTree

from analysis.geometry import acute_angle, axial_diff, axial_mean, extent_along, principal_axis

TRACE_COLUMNS = [
    "trace", "n_events", "x", "y", "step_first", "step_last", "orientation_deg",
    "angle_to_layer_deg", "angle_to_layer_signed_deg", "angle_to_sigma1_deg", "length", "width",
    "extent_across_layer", "crack_normals_deg", "normal_coherence",
    "angle_to_layer_normals_deg", "angle_to_sigma1_normals_deg", "frac_tensile", "mode",
]


def cluster_events(
    events: pd.DataFrame, link_distance: float, step_window: int | None = None
) -> np.ndarray:
    """Single-linkage cluster label (0..k-1) of every event row (in row order).

    Labels are numbered by decreasing cluster size (ties: by first row)."""
    n = len(events)
    if n == 0:
        return np.zeros(0, dtype=int)
    xy = events[["x", "y"]].to_numpy(dtype=float)
    pairs = cKDTree(xy).query_pairs(r=link_distance, output_type="ndarray")
    if step_window is not None and len(pairs):
        st = events["step"].to_numpy()
        pairs = pairs[np.abs(st[pairs[:, 0]] - st[pairs[:, 1]]) <= step_window]
    g = coo_matrix((np.ones(len(pairs)), (pairs[:, 0], pairs[:, 1])), shape=(n, n))
    _, lab = connected_components(g, directed=False)
    # renumber by size (largest first), then by first appearance
    uniq, first, counts = np.unique(lab, return_index=True, return_counts=True)
    order = np.lexsort((first, -counts))
    remap = np.empty_like(uniq)
    remap[order] = np.arange(len(uniq))
    return remap[lab]


def classify_mode(frac_tensile: float, mode_split: tuple[float, float] = (0.25, 0.75)) -> str:
    """``tensile`` / ``shear`` / ``hybrid`` from the fraction of tensile breaks of a trace."""
    if frac_tensile >= mode_split[1]:
        return "tensile"
    if frac_tensile <= mode_split[0]:
        return "shear"
    return "hybrid"


def trace_table(
    events: pd.DataFrame,
    labels: np.ndarray,
    layer_angle_deg: float = 0.0,
    sigma1_angle_deg: float = 90.0,
    min_events: int = 3,
    mode_split: tuple[float, float] = (0.25, 0.75),
) -> pd.DataFrame:
    """One row per trace with at least ``min_events`` breaks (columns :data:`TRACE_COLUMNS`).

    ``layer_angle_deg``: the layer's direction (anticlockwise from +x; a layer dipping down to
    the right by 10 degrees is -10). ``sigma1_angle_deg``: direction of the largest compressive
    stress (90 = vertical, the thesis's chapter-7 pure shear with horizontal extension).
    """
    rows = []
    xy_all = events[["x", "y"]].to_numpy(dtype=float)
    tens_all = (events["mode"].astype(str).str.lower() == "tensile").to_numpy()
    steps_all = events["step"].to_numpy()
    normal_all = np.degrees(np.arctan2(events["ny"].to_numpy(dtype=float),
                                       events["nx"].to_numpy(dtype=float)))
    for lab in np.unique(labels):
        sel = labels == lab
        n = int(sel.sum())
        if n < min_events:
            continue
        xy = xy_all[sel]
        ang, _, _ = principal_axis(xy)
        lo, hi = extent_along(xy, ang) if n >= 2 else (0.0, 0.0)
        wlo, whi = extent_along(xy, ang + 90.0) if n >= 2 else (0.0, 0.0)
        nlo, nhi = extent_along(xy, layer_angle_deg + 90.0)
        ft = float(tens_all[sel].mean())
        n_axis, coh = axial_mean(normal_all[sel])
        crack = float(np.mod(n_axis + 90.0, 180.0))
        rows.append(
            {
                "trace": int(lab),
                "n_events": n,
                "x": float(xy[:, 0].mean()),
                "y": float(xy[:, 1].mean()),
                "step_first": int(steps_all[sel].min()),
                "step_last": int(steps_all[sel].max()),
                "orientation_deg": ang,
                "angle_to_layer_deg": float(acute_angle(ang, layer_angle_deg)),
                "angle_to_layer_signed_deg": float(axial_diff(ang, layer_angle_deg)),
                "angle_to_sigma1_deg": float(acute_angle(ang, sigma1_angle_deg)),
                "length": hi - lo,
                "width": whi - wlo,
                "extent_across_layer": nhi - nlo,
                "crack_normals_deg": crack,
                "normal_coherence": coh,
                "angle_to_layer_normals_deg": float(acute_angle(crack, layer_angle_deg)),
                "angle_to_sigma1_normals_deg": float(acute_angle(crack, sigma1_angle_deg)),
                "frac_tensile": ft,
                "mode": classify_mode(ft, mode_split),
            }
        )
    return pd.DataFrame(rows, columns=TRACE_COLUMNS)


def fracture_traces(
    events: pd.DataFrame,
    mean_radius: float,
    layer_angle_deg: float = 0.0,
    sigma1_angle_deg: float = 90.0,
    link_radii: float = 2.5,
    step_window: int | None = None,
    min_events: int = 3,
    mode_split: tuple[float, float] = (0.25, 0.75),
) -> tuple[np.ndarray, pd.DataFrame]:
    """Cluster (link distance ``link_radii * mean_radius``) and measure: ``(labels, table)``."""
    labels = cluster_events(events, link_radii * mean_radius, step_window)
    table = trace_table(
        events, labels, layer_angle_deg, sigma1_angle_deg, min_events, mode_split
    )
    return labels, table


def mean_angle(table: pd.DataFrame, column: str = "angle_to_layer_deg", weight: str = "n_events"):
    """Mean of an acute-angle column over traces, weighted by ``weight`` (None: unweighted);
    NaN for an empty table."""
    if len(table) == 0:
        return float("nan")
    w = None if weight is None else table[weight].to_numpy(dtype=float)
    return float(np.average(table[column].to_numpy(dtype=float), weights=w))


def crossing_traces(table: pd.DataFrame, thickness: float, min_fraction: float = 0.5):
    """Traces that cross at least ``min_fraction`` of a layer ``thickness`` (model units) along
    the layer normal (module doc, item 4)."""
    if len(table) == 0:
        return table
    return table[table["extent_across_layer"] >= min_fraction * float(thickness)]


def layer_events(events: pd.DataFrame, ids, tags, layer_tag: int = 1) -> pd.DataFrame:
    """Breaks of bonds whose two discs both carry ``layer_tag`` (an elastic matrix has bonds of
    its own; the layer's fractures are the layer-layer breaks). ``ids``/``tags`` per disc."""
    if len(events) == 0:
        return events
    lay = {int(i) for i, t in zip(ids, tags, strict=True) if int(t) == layer_tag}
    keep = events["id1"].map(lambda i: int(i) in lay) & events["id2"].map(lambda i: int(i) in lay)
    return events[keep.to_numpy(bool)].reset_index(drop=True)


def broken_count_at(steps, event_steps) -> np.ndarray:
    """Number of events with step <= each of ``steps`` (time-series sampling of a break count)."""
    ev = np.sort(np.asarray(event_steps, dtype=float))
    return np.searchsorted(ev, np.asarray(steps, dtype=float), side="right")
