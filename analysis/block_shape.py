"""The shape of a boudin block (Goscombe et al. 2004, thesis Fig 9-6): blocky, lensoidal or
irregular, from the block's discs (pure functions, model units).

Why these classes: the thesis names the symmetric block shapes its runs show as blocky (the
most common), lensoidal, and concave/convex faces (not systematic); they are told apart by two
numbers measured in the block's own frame (its principal axis, the stations across it along the
direction of its end faces: :func:`shape_numbers`):

- ``rectangularity`` = mean thickness / thickness, the thickness being the 90th percentile of
  the block's thickness along its length: the share of its bounding rectangle the block fills
  (1 for a rectangle, ~pi/4 for an ellipse, ~1/2 for a rhomb), the percentile so that a few
  discs standing out of a rough face do not set it;
- ``taper`` = mean thickness of the outer :data:`END_FRACTION` of its length at both ends /
  median thickness of its middle half (1 for square ends, ~0.3 for an ellipse, ~0.1 for a lens
  with pointed ends).

The area is the union of the discs rasterised on cells of :data:`CELL_PER_RADIUS` of the mean
radius and closed over one mean radius (so the pores of a dense packing count as block, the
gaps of a bay in its outline do not). Classes, with the thresholds a user may change:
``blocky`` (rectangularity >= :data:`BLOCKY_RECT` and taper >= :data:`BLOCKY_TAPER`),
``lensoidal`` (taper < :data:`LENS_TAPER`), ``irregular`` otherwise. Gash and shearband boudins
are kinds of boudin structure (fracture geometry), not block shapes: ``analysis.structure``
says which structures occur, and it has no gash or shearband class.
"""

from __future__ import annotations

import numpy as np
import pandas as pd
from scipy import ndimage

from analysis.geometry import principal_axis, unit

CELL_PER_RADIUS = 0.25
END_FRACTION = 0.1
BLOCKY_RECT = 0.80
BLOCKY_TAPER = 0.70
LENS_TAPER = 0.55
MIN_DISCS = 20  # fewer discs do not draw an outline
FACE_STEP_DEG = 5.0
FACE_MIN_DEG = 45.0  # end faces at 45-135 deg to the long axis (fractures at 36-90 deg seen)
SHAPE_COLUMNS = ["block", "n", "length", "thickness", "aspect", "rectangularity", "taper",
                 "face_angle_deg", "shape"]


def raster(pos: np.ndarray, radius: np.ndarray, angle_deg: float) -> tuple[np.ndarray, float]:
    """``(mask, cell)``: the closed union of the discs on a grid aligned with ``angle_deg``
    (axis 0 along it, axis 1 across), ``cell`` its cell size."""
    p = np.asarray(pos, float)[:, :2]
    r = np.asarray(radius, float)
    rm = float(r.mean())
    cell = CELL_PER_RADIUS * rm
    s, t = p @ unit(angle_deg), p @ unit(angle_deg + 90.0)
    pad = int(np.ceil(2.0 * rm / cell)) + 1
    s0, t0 = (s - r).min() - pad * cell, (t - r).min() - pad * cell
    ns = int(np.ceil(((s + r).max() - s0) / cell)) + pad + 1
    nt = int(np.ceil(((t + r).max() - t0) / cell)) + pad + 1
    cs = s0 + (np.arange(ns) + 0.5) * cell
    ct = t0 + (np.arange(nt) + 0.5) * cell
    mask = np.zeros((ns, nt), bool)
    for si, ti, ri in zip(s, t, r, strict=True):
        a0, a1 = np.searchsorted(cs, [si - ri, si + ri])
        b0, b1 = np.searchsorted(ct, [ti - ri, ti + ri])
        ds = cs[a0:a1, None] - si
        dt = ct[None, b0:b1] - ti
        mask[a0:a1, b0:b1] |= ds * ds + dt * dt <= ri * ri
    k = int(np.ceil(rm / cell))
    yy, xx = np.mgrid[-k:k + 1, -k:k + 1]
    disk = xx * xx + yy * yy <= k * k
    closed = ndimage.binary_closing(mask, structure=disk)
    return ndimage.binary_fill_holes(closed), cell


def _profile_numbers(ii: np.ndarray, jj: np.ndarray, cell: float, tan_shear: float) -> dict:
    """length, thickness, rectangularity, taper of the occupied cells ``(ii, jj)`` (along,
    across) with the stations sheared by ``tan_shear`` (station of a cell: i - j tan)."""
    col = np.round(ii - jj * tan_shear).astype(np.int64)
    prof = np.bincount(col - col.min()) * cell  # thickness at each station along the block
    n = len(prof)
    thickness = float(np.percentile(prof, 90))
    m = max(1, int(round(END_FRACTION * n)))
    mid = np.median(prof[n // 4: n - n // 4]) if n >= 4 else prof.max()
    taper = float(np.concatenate([prof[:m], prof[-m:]]).mean() / mid) if mid > 0 else np.nan
    return {"length": float(n * cell), "thickness": thickness,
            "rectangularity": float(prof.mean() / thickness), "taper": taper}


def shape_numbers(pos: np.ndarray, radius: np.ndarray) -> dict:
    """length, thickness (principal frame; module doc), aspect, rectangularity, taper and
    face_angle_deg of one block. The stations across the block are taken along the direction
    (``face_angle_deg`` from its long axis, :data:`FACE_MIN_DEG` to 180 - that in steps of
    :data:`FACE_STEP_DEG`) that gives it the squarest ends (largest taper): a block cut by
    fractures oblique to the layer (a parallelogram, the domino blocks of an oblique layer) is
    blocky along its faces, where an ellipse or a lens tapers in every direction."""
    w = np.asarray(radius, float) ** 2
    angle, _, _ = principal_axis(np.asarray(pos, float)[:, :2], w)
    mask, cell = raster(pos, radius, angle)
    ii, jj = np.nonzero(mask)
    best = None
    for face in np.arange(FACE_MIN_DEG, 180.0 - FACE_MIN_DEG + 1e-9, FACE_STEP_DEG):
        pn = _profile_numbers(ii, jj, cell, 1.0 / np.tan(np.radians(face)))
        if best is None or pn["taper"] > best["taper"] + 1e-12:
            best = {**pn, "face_angle_deg": float(face)}
    # length along the long axis (unsheared stations), thickness across it
    straight = _profile_numbers(ii, jj, cell, 0.0)
    best["length"] = straight["length"]
    best["aspect"] = best["length"] / best["thickness"]
    return best


def classify(rectangularity: float, taper: float) -> str:
    """blocky / lensoidal / irregular (module doc)."""
    if rectangularity >= BLOCKY_RECT and taper >= BLOCKY_TAPER:
        return "blocky"
    if taper < LENS_TAPER:
        return "lensoidal"
    return "irregular"


def block_shapes(pos: np.ndarray, radius: np.ndarray, labels: np.ndarray) -> pd.DataFrame:
    """One row per block (labels >= 0 from ``analysis.blocks.find_blocks``) with at least
    :data:`MIN_DISCS` discs: :data:`SHAPE_COLUMNS`."""
    rows = []
    lab = np.asarray(labels)
    for k in range(lab.max() + 1 if lab.size else 0):
        m = lab == k
        if m.sum() < MIN_DISCS:
            continue
        sn = shape_numbers(np.asarray(pos)[m], np.asarray(radius)[m])
        rows.append({"block": k, "n": int(m.sum()), **sn,
                     "shape": classify(sn["rectangularity"], sn["taper"])})
    return pd.DataFrame(rows, columns=SHAPE_COLUMNS)
