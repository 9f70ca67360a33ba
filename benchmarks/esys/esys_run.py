"""ESyS-Particle runs of benchmarks/esys/esys_ductile.py as our run directories, and the
comparison of broken-bond counts along strain (issue 12 item 3(c)). Pure numpy / pandas: no
ESyS, no YADE (tests/test_esys_run.py).

:func:`to_run_dir` writes what analysis/ reads from one of our runs (README "Run directory
contract"): ``timeseries.csv`` (the ESyS wall columns plus ``n_bonds``, ``n_broken``),
``events.csv`` (one row per broken bond: ``step, id1, id2, x, y, nx, ny, mode``) and
``snapshots/snap_<step>.npz`` (``ids, pos, radius, tag, bonds``), from ESyS's outputs:

- ``bonds.dat.<k>.dat``: the intact bonds at save k (step k x record_every), ESyS's field saver
  RAW_WITH_POS_ID (``id1 id2 x1 y1 z1 x2 y2 z2 xi yi zi value``);
- ``snap_<step>.json``: id, x, y, radius, tag, mass of every disc.

A bond intact at save k-1 and missing at save k broke in between: its event gets step
k x record_every (ours: the step of the break; resolution record_every) and the positions of
save k-1 (midpoint, unit normal id1 -> id2; ``mode`` tensile if the centres were then farther
apart than r1 + r2, else shear, as our recorder's "no longer touching"). A snapshot's bonds are
those of the last save at or before its step.
"""

from __future__ import annotations

import json
import re
from pathlib import Path

import numpy as np
import pandas as pd

EVENT_COLUMNS = ["step", "id1", "id2", "x", "y", "nx", "ny", "mode"]


def read_bond_dump(path) -> np.ndarray:
    """(m, 6) id1, id2, x1, y1, x2, y2 of one RAW_WITH_POS_ID save (id1 < id2)."""
    txt = Path(path).read_text().split()
    if not txt:
        return np.zeros((0, 6))
    a = np.asarray(txt, float).reshape(-1, 12)
    out = a[:, [0, 1, 2, 3, 5, 6]]
    swap = out[:, 0] > out[:, 1]
    out[swap] = out[swap][:, [1, 0, 4, 5, 2, 3]]
    return out


def bond_dumps(esys_dir) -> dict[int, np.ndarray]:
    """Save index -> :func:`read_bond_dump` of every ``bonds.dat.<k>.dat``."""
    out = {}
    for p in Path(esys_dir).glob("bonds.dat.*.dat"):
        out[int(re.search(r"bonds\.dat\.(\d+)\.dat$", p.name).group(1))] = read_bond_dump(p)
    return dict(sorted(out.items()))


def break_events(dumps: dict[int, np.ndarray], every: int, radius: np.ndarray) -> pd.DataFrame:
    """Events (:data:`EVENT_COLUMNS`) from consecutive bond saves (see module doc);
    ``radius`` indexed by particle id."""
    rows = []
    keys = sorted(dumps)
    for k0, k1 in zip(keys[:-1], keys[1:], strict=True):
        prev, cur = dumps[k0], dumps[k1]
        have = {(int(a), int(b)) for a, b in cur[:, :2]}
        for r in prev:
            i, j = int(r[0]), int(r[1])
            if (i, j) in have:
                continue
            d = r[4:6] - r[2:4]
            dist = float(np.hypot(*d))
            n = d / dist if dist > 0 else np.zeros(2)
            mid = 0.5 * (r[2:4] + r[4:6])
            rows.append([k1 * every, i, j, mid[0], mid[1], n[0], n[1],
                         "tensile" if dist > radius[i] + radius[j] else "shear"])
    return pd.DataFrame(rows, columns=EVENT_COLUMNS)


def read_snapshot(path) -> dict:
    """A ``snap_<step>.json`` as arrays sorted by id: ids, pos (n, 3), radius, tag, mass."""
    d = json.loads(Path(path).read_text())
    p = np.asarray(d["particles"], float).reshape(-1, 6)
    p = p[np.argsort(p[:, 0])]
    pos = np.zeros((len(p), 3))
    pos[:, :2] = p[:, 1:3]
    return {"step": int(d["step"]), "ids": p[:, 0].astype(np.int64), "pos": pos,
            "radius": p[:, 3], "tag": p[:, 4].astype(np.int64), "mass": p[:, 5]}


def to_run_dir(esys_dir, run_dir, every: int) -> dict:
    """Write ``run_dir`` (timeseries.csv, events.csv, snapshots/) from an ESyS output
    directory of esys_ductile.py recorded every ``every`` steps; returns a few counts."""
    esys_dir, run_dir = Path(esys_dir), Path(run_dir)
    (run_dir / "snapshots").mkdir(parents=True, exist_ok=True)
    snaps = sorted((read_snapshot(p) for p in esys_dir.glob("snap_*.json")),
                   key=lambda s: s["step"])
    if not snaps:
        raise FileNotFoundError(f"{esys_dir}: no snap_<step>.json")
    radius = np.zeros(int(snaps[0]["ids"].max()) + 1)
    radius[snaps[0]["ids"]] = snaps[0]["radius"]
    dumps = bond_dumps(esys_dir)
    ts = pd.read_csv(esys_dir / "timeseries.csv")
    if dumps:
        keys = np.array(sorted(dumps))
        counts = np.array([len(dumps[k]) for k in keys])
        k_at = np.searchsorted(keys * every, ts["step"].to_numpy(), side="right") - 1
        n_bonds = counts[np.clip(k_at, 0, None)]
        ts["n_bonds"] = n_bonds
        ts["n_broken"] = int(counts[0]) - n_bonds
        ev = break_events(dumps, every, radius)
    else:
        keys = np.zeros(0, int)
        ts["n_bonds"] = 0
        ts["n_broken"] = 0
        ev = pd.DataFrame(columns=EVENT_COLUMNS)
    ts.to_csv(run_dir / "timeseries.csv", index=False)
    ev.to_csv(run_dir / "events.csv", index=False)
    for s in snaps:
        k = keys[keys * every <= s["step"]]
        b = (dumps[int(k[-1])][:, :2].astype(np.int64) if len(k)
             else np.zeros((0, 2), np.int64))
        np.savez(run_dir / "snapshots" / f"snap_{s['step']:09d}.npz", ids=s["ids"],
                 pos=s["pos"], radius=s["radius"], tag=s["tag"], bonds=b)
    return {"n_snapshots": len(snaps), "n_saves": len(keys), "n_events": len(ev),
            "n_bonds0": int(len(dumps[int(keys[0])])) if len(keys) else 0}


def counts_at_strains(strain, counts, grid) -> np.ndarray:
    """The count of the last record whose strain is <= each grid strain (records in order of
    increasing strain; NaN before the first record)."""
    e = np.asarray(strain, float)
    c = np.asarray(counts, float)
    k = np.searchsorted(e, np.asarray(grid, float), side="right") - 1
    return np.where(k >= 0, c[np.clip(k, 0, None)], np.nan)


def broken_vs_strain(strain_a, counts_a, strain_b, counts_b, first_fracture: float,
                     spacing: float = 0.01, tol: float = 0.20) -> pd.DataFrame:
    """Broken-bond counts of two runs at every multiple of ``spacing`` of strain from the first
    one at or after ``first_fracture`` (the earlier of the two runs' first fractures) up to the
    smaller of the two final strains: columns ``strain, a, b, rel_dev = |a - b| / b, pass``
    (rel_dev <= tol; b is the reference). Empty when no fracture (NaN first_fracture)."""
    return pooled_broken_vs_strain([(strain_a, counts_a)], [(strain_b, counts_b)],
                                   first_fracture, spacing, tol)


def pooled_broken_vs_strain(runs_a, runs_b, first_fracture: float, spacing: float = 0.01,
                            tol: float = 0.20) -> pd.DataFrame:
    """:func:`broken_vs_strain` of the sums over paired runs (e.g. seeds): ``runs_a``,
    ``runs_b`` lists of (strain, counts); the grid ends at the smallest final strain of all."""
    cols = ["strain", "a", "b", "rel_dev", "pass"]
    if not np.isfinite(first_fracture):
        return pd.DataFrame(columns=cols)
    end = min(float(np.max(e)) for e, _ in list(runs_a) + list(runs_b))
    k0 = int(np.ceil(first_fracture / spacing - 1e-9))
    grid = spacing * np.arange(max(k0, 1), int(np.floor(end / spacing + 1e-9)) + 1)
    a = sum(counts_at_strains(e, c, grid) for e, c in runs_a)
    b = sum(counts_at_strains(e, c, grid) for e, c in runs_b)
    with np.errstate(divide="ignore", invalid="ignore"):
        rel = np.where(b > 0, np.abs(a - b) / b, np.where(a == b, 0.0, np.inf))
    return pd.DataFrame({"strain": np.round(grid, 10), "a": a, "b": b, "rel_dev": rel,
                         "pass": rel <= tol})
