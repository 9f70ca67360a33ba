"""Region tagging of a packing by geometry (pure numpy; model units; no YADE).

Every function takes disc centres ``pos`` (N, 2) (and radii where the edge matters) and returns
a boolean mask, so scenes combine them into integer tags (``TAGS``) and assign materials:

- :func:`oblique_layer`: a competent layer of given dip (degrees, anticlockwise from +x),
  thickness and length through a centre point, with the thesis's three end shapes (ch. 7.2):
  ``open`` (the layer runs over the full model: length ignored), ``round_welded`` (shorter than
  the model, surrounded by matrix, semicircular ends), ``square_welded`` (same, square ends);
- :func:`rectangle_block`: a rigid block of given width and aspect ratio, optionally rotated;
- :func:`layer_stack`: a three-layer stack (bottom, middle, top) between given y bounds;
- :func:`notch_and_column`: a block with a rectangular notch in its top face and the column
  above the notch (hydrofracturing; the notch and column are SPH regions);
- :func:`boundary_rows`: discs within ``depth`` of a box side (rows bonded to a wall);
- :func:`marker_lines`: discs crossed by passive marker lines at a spacing.
"""

from __future__ import annotations

import numpy as np

TAGS = {"matrix": 0, "layer": 1, "block": 2, "bottom": 3, "middle": 4, "top": 5, "notch": 6,
        "column": 7, "wall_row": 8}


def _frame(pos, center, angle_deg):
    """Coordinates along (u) and across (v) a direction at ``angle_deg`` through ``center``."""
    a = np.radians(angle_deg)
    d = np.asarray(pos, float) - np.asarray(center, float)
    u = d[:, 0] * np.cos(a) + d[:, 1] * np.sin(a)
    v = -d[:, 0] * np.sin(a) + d[:, 1] * np.cos(a)
    return u, v


def oblique_layer(pos, center, dip_deg: float, thickness: float, length: float = np.inf,
                  ends: str = "open") -> np.ndarray:
    u, v = _frame(pos, center, dip_deg)
    half_t = 0.5 * thickness
    band = np.abs(v) <= half_t
    if ends == "open":
        return band
    half_l = 0.5 * length
    if ends == "square_welded":
        return band & (np.abs(u) <= half_l)
    if ends == "round_welded":
        # straight part shortened by the cap radius so that the total length is `length`
        core = max(half_l - half_t, 0.0)
        uu = np.clip(np.abs(u) - core, 0.0, None)
        return band & (uu * uu + v * v <= half_t * half_t)
    raise ValueError(f"layer ends must be open, round_welded or square_welded, got {ends!r}")


def rectangle_block(pos, center, width: float, aspect: float, angle_deg: float = 0.0):
    """Block of ``width`` x ``width / aspect`` (aspect = width / height)."""
    u, v = _frame(pos, center, angle_deg)
    return (np.abs(u) <= 0.5 * width) & (np.abs(v) <= 0.5 * width / aspect)


def layer_stack(pos, y_bounds) -> np.ndarray:
    """Integer tags TAGS bottom/middle/top for y in [y0, y1), [y1, y2), [y2, y3]; -1 outside."""
    y0, y1, y2, y3 = y_bounds
    y = np.asarray(pos, float)[:, 1]
    tag = np.full(len(y), -1, dtype=int)
    tag[(y >= y0) & (y < y1)] = TAGS["bottom"]
    tag[(y >= y1) & (y < y2)] = TAGS["middle"]
    tag[(y >= y2) & (y <= y3)] = TAGS["top"]
    return tag


def notch_and_column(pos, block_top: float, notch_center_x: float, notch_width: float,
                     notch_depth: float, column_width: float, column_height: float) -> dict:
    """Masks ``notch`` (inside the block, below its top face), ``column`` (above the block,
    centred on the notch) and ``block`` (below the top face, outside the notch)."""
    p = np.asarray(pos, float)
    dx = np.abs(p[:, 0] - notch_center_x)
    below = p[:, 1] <= block_top
    notch = below & (dx <= 0.5 * notch_width) & (p[:, 1] >= block_top - notch_depth)
    column = (~below) & (dx <= 0.5 * column_width) & (p[:, 1] <= block_top + column_height)
    return {"notch": notch, "column": column, "block": below & ~notch}


def boundary_rows(pos, rad, box, side: str, depth: float | None = None) -> np.ndarray:
    """Discs whose edge is within ``depth`` (default: their own diameter) of ``side``
    (left/right/bottom/top) of ``box`` = (x0, x1, y0, y1)."""
    p = np.asarray(pos, float)
    r = np.asarray(rad, float)
    x0, x1, y0, y1 = box
    gap = {"left": p[:, 0] - r - x0, "right": x1 - p[:, 0] - r,
           "bottom": p[:, 1] - r - y0, "top": y1 - p[:, 1] - r}[side]
    return gap <= (2 * r if depth is None else depth)


def marker_lines(pos, rad, spacing: float, direction: str = "vertical", origin: float = 0.0):
    """Discs crossed by lines x = origin + k spacing (vertical) or y = ... (horizontal)."""
    p = np.asarray(pos, float)
    c = p[:, 0] if direction == "vertical" else p[:, 1]
    d = np.abs((c - origin + 0.5 * spacing) % spacing - 0.5 * spacing)
    return d <= np.asarray(rad, float)
