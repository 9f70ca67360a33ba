"""Dense 2D polydisperse disc packings (model units).

Method: the geometric tangent-insertion generator of :mod:`packing.insert_gen` (the method of
ESyS gengeo's InsertGenerator2D, which the thesis used): every disc touches three objects (discs
or box sides) and no two discs overlap (to ~1e-10 r_min, round-off). It runs in numba, without
YADE: a 20k-disc packing takes well under a second after compilation. The earlier interim YADE
compaction (solid fraction ~0.80, coordination ~3.1, overlaps 10-40 %, ~100 s) is gone.

No YADE relaxation is applied by default: the packing is already free of overlaps and in contact
(coordination ~5), which is what bonded scenes need (bonds are made at touch). Radii lie in
[r_min, r_max], but their distribution is set by the gaps (skewed to small discs: median ~0.45
for 0.2..1.0); the quality dict reports its percentiles.
"""

from __future__ import annotations

import time

import numpy as np


def _quality(pos: np.ndarray, rad: np.ndarray, width: float, height: float) -> dict:
    """Solid fraction, mean coordination number and largest overlap of a cut rectangle.

    Coordination is counted on discs at least 2 r_max from the cut edges (edge discs lose
    neighbours by the cut). Overlap is (r_i + r_j - d) / min(r_i, r_j).
    """
    from scipy.spatial import cKDTree

    tree = cKDTree(pos)
    pairs = tree.query_pairs(2.0 * rad.max() + 1e-12, output_type="ndarray")
    d = np.linalg.norm(pos[pairs[:, 0]] - pos[pairs[:, 1]], axis=1)
    gap = d - rad[pairs[:, 0]] - rad[pairs[:, 1]]
    touch = gap < 1e-6 * rad.mean()
    tp = pairs[touch]
    z = np.bincount(tp.ravel(), minlength=len(rad))
    m = 2.0 * rad.max()
    inner = (
        (pos[:, 0] > m) & (pos[:, 0] < width - m) & (pos[:, 1] > m) & (pos[:, 1] < height - m)
    )
    overl = -gap[touch] / np.minimum(rad[tp[:, 0]], rad[tp[:, 1]])
    return {
        "n_particles": int(len(rad)),
        "solid_fraction": float(np.pi * np.sum(rad**2) / (width * height)),
        "mean_coordination": float(z[inner].mean()) if inner.any() else float("nan"),
        "max_overlap_rel": float(overl.max()) if len(overl) else 0.0,
        "mean_overlap_rel": float(overl.mean()) if len(overl) else 0.0,
    }


def generate(
    width: float,
    height: float,
    r_min: float = 0.2,
    r_max: float = 1.0,
    seed: int = 1,
    log=print,
    **_ignored,
) -> dict:
    """Generate a dense packing of the rectangle [0, width] x [0, height] (model units).

    Returns a dict of numpy arrays ``pos`` (N, 2), ``radius`` (N,) and a ``quality`` dict.
    Deterministic for a seed. Ids are ordered bottom-to-top, left-to-right.
    """
    from packing.insert_gen import insert_packing

    t0 = time.time()
    pos, rad, trials = insert_packing(width, height, r_min, r_max, seed)
    order = np.lexsort((pos[:, 0], pos[:, 1]))
    pos, rad = np.ascontiguousarray(pos[order]), np.ascontiguousarray(rad[order])
    q = _quality(pos, rad, width, height)
    p5, p50, p95 = np.percentile(rad, [5, 50, 95])
    q.update({"method": "tangent_insertion", "trials": trials, "radius_p5": float(p5),
              "radius_median": float(p50), "radius_p95": float(p95),
              "wall_s": time.time() - t0})
    log(
        f"packing: {q['n_particles']} discs, solid fraction {q['solid_fraction']:.3f}, "
        f"coordination {q['mean_coordination']:.2f}, max overlap {q['max_overlap_rel']:.2e}, "
        f"{q['wall_s']:.2f} s"
    )
    return {"pos": pos, "radius": rad, "quality": q}


def triangular_lattice(width: float, height: float, spacing: float) -> np.ndarray:
    """Regular triangular lattice (rows along x, row distance spacing * sqrt(3)/2) filling
    [0, width] x [0, height], points at least spacing/2 from the edges (for SPH regions)."""
    dy = spacing * np.sqrt(3.0) / 2.0
    pts = []
    for j, y in enumerate(np.arange(0.5 * spacing, height - 0.5 * spacing + 1e-12, dy)):
        x0 = 0.5 * spacing + (0.5 * spacing if j % 2 else 0.0)
        xs = np.arange(x0, width - 0.5 * spacing + 1e-12, spacing)
        pts.append(np.column_stack([xs, np.full_like(xs, y)]))
    return np.concatenate(pts) if pts else np.zeros((0, 2))
