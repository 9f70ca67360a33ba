"""ESyS-Particle 2.3.5 geometry files (``LSMGeometry 1.2``, what ``LsmMpi.readGeometry`` reads)
from our packings, with our bond pair list as the file's connection list.

Format (the one gengeo writes and ESyS 2.3.5 reads; checked with ``esysparticle`` on this
machine by ``benchmarks/esys/esys_bonded.py --check-geo``)::

    LSMGeometry 1.2
    BoundingBox xmin ymin zmin xmax ymax zmax
    PeriodicBoundaries 0 0 0
    Dimension 2D
    BeginParticles
    Simple
    <n>
    x y z radius id tag          (one line per particle)
    EndParticles
    BeginConnect
    <m>
    id1 id2 tag                  (one line per bond; BrittleBeamPrms(..., tag) bonds this tag)
    EndConnect

``Dimension 2D`` makes ESyS give each particle the disc mass pi r^2 (density 1). Ids are our
particle indices (0..n-1), so ESyS particle id == index in the packing npz. Pure Python + numpy:
no ESyS needed (tests/test_esys_geo.py).
"""

from __future__ import annotations

from pathlib import Path

import numpy as np


def bond_pairs(pos, rad, detection_factor: float) -> np.ndarray:
    """Our bond pairs (``yade_scripts.bonds.bond_pairs``: centre distance < factor (r1 + r2)),
    sorted (i < j, lexicographic) so that both codes get one canonical list."""
    from yade_scripts.bonds import bond_pairs as ours  # pure numpy/scipy, no YADE import

    p = np.sort(np.asarray(ours(np.asarray(pos, float), np.asarray(rad, float),
                                detection_factor), dtype=np.int64), axis=1)
    return p[np.lexsort((p[:, 1], p[:, 0]))] if len(p) else p.reshape(0, 2)


def write_geo(path, pos, rad, bonds, tags=None, bond_tag: int = 0, box=None) -> None:
    """Write an LSMGeometry 1.2 file: particles at ``pos`` (n, 2) with radii ``rad``, ids
    0..n-1, particle ``tags`` (default 0), and ``bonds`` (m, 2) as connections of ``bond_tag``.
    ``box``: (xmin, ymin, xmax, ymax) of the BoundingBox line (default: the discs' extent).
    Numbers are written with repr (round-trip exact)."""
    pos = np.asarray(pos, float)
    rad = np.asarray(rad, float)
    n = len(rad)
    tags = np.zeros(n, int) if tags is None else np.asarray(tags, int)
    if box is None:
        box = (float((pos[:, 0] - rad).min()), float((pos[:, 1] - rad).min()),
               float((pos[:, 0] + rad).max()), float((pos[:, 1] + rad).max()))
    lines = ["LSMGeometry 1.2",
             f"BoundingBox {box[0]!r} {box[1]!r} 0.0 {box[2]!r} {box[3]!r} 0.0",
             "PeriodicBoundaries 0 0 0", "Dimension 2D", "BeginParticles", "Simple", str(n)]
    lines += [f"{float(x)!r} {float(y)!r} 0.0 {float(r)!r} {i} {int(t)}"
              for i, ((x, y), r, t) in enumerate(zip(pos, rad, tags, strict=True))]
    lines += ["EndParticles", "BeginConnect", str(len(bonds))]
    lines += [f"{int(a)} {int(b)} {int(bond_tag)}" for a, b in np.asarray(bonds, int)]
    lines += ["EndConnect", ""]
    Path(path).write_text("\n".join(lines))


def read_geo(path) -> dict:
    """Parse a file written by :func:`write_geo` (or gengeo's 2D ``Simple`` format): pos (n, 2),
    radius, id, tag, bonds (m, 2), bond_tag (m,), box."""
    tok = Path(path).read_text().split("\n")
    it = iter([t.strip() for t in tok if t.strip()])
    head = next(it)
    if not head.startswith("LSMGeometry"):
        raise ValueError(f"{path}: not an LSMGeometry file ({head!r})")
    out = {}
    for line in it:
        if line.startswith("BoundingBox"):
            v = [float(x) for x in line.split()[1:]]
            out["box"] = (v[0], v[1], v[3], v[4])
        elif line == "BeginParticles":
            kind = next(it)
            if kind != "Simple":
                raise ValueError(f"{path}: particle block {kind!r} not supported")
            n = int(next(it))
            rows = np.array([next(it).split() for _ in range(n)], dtype=float).reshape(n, 6)
            out["pos"], out["radius"] = rows[:, :2], rows[:, 3]
            out["id"], out["tag"] = rows[:, 4].astype(int), rows[:, 5].astype(int)
            if next(it) != "EndParticles":
                raise ValueError(f"{path}: particle count does not match")
        elif line == "BeginConnect":
            m = int(next(it))
            rows = np.array([next(it).split() for _ in range(m)], dtype=int).reshape(m, 3)
            out["bonds"], out["bond_tag"] = rows[:, :2], rows[:, 2]
            if next(it) != "EndConnect":
                raise ValueError(f"{path}: connection count does not match")
    return out


def row_tags(pos, height: float, r_max: float) -> np.ndarray:
    """Tags of our tension scene's boundary rows (scenes/calibration.py build_bonded_tension):
    1 for centres below r_max (bonded to the bottom wall), 2 above height - r_max (top), else 0."""
    y = np.asarray(pos, float)[:, 1]
    t = np.zeros(len(y), int)
    t[y < r_max] = 1
    t[y > height - r_max] = 2
    return t
