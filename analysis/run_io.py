"""Thin loaders for a run directory (README "Run directory contract"); the analyses themselves
take the arrays / DataFrames these return."""

from __future__ import annotations

import re
from pathlib import Path

import numpy as np
import pandas as pd

SNAP_KEYS = ("ids", "pos", "radius", "vel", "angvel", "ori", "tag", "bonds")


def load_events(run_dir) -> pd.DataFrame:
    """``events.csv`` (``work/events.csv`` for an unfinished run)."""
    d = Path(run_dir)
    p = d / "events.csv" if (d / "events.csv").exists() else d / "work" / "events.csv"
    return pd.read_csv(p)


def load_timeseries(run_dir) -> pd.DataFrame:
    """``timeseries.csv`` (``work/timeseries.csv`` for an unfinished run)."""
    d = Path(run_dir)
    p = d / "timeseries.csv" if (d / "timeseries.csv").exists() else d / "work" / "timeseries.csv"
    return pd.read_csv(p)


def load_snapshot(path) -> dict:
    """One ``snap_<step>.npz`` as a dict of arrays plus ``step`` (from the file name)."""
    path = Path(path)
    with np.load(path) as z:
        snap = {k: z[k] for k in z.files}
    snap["bonds"] = np.asarray(snap.get("bonds", np.zeros((0, 2), int))).reshape(-1, 2)
    snap["step"] = int(re.search(r"snap_(\d+)", path.name).group(1))
    return snap


def snapshot_paths(run_dir) -> list[Path]:
    """``snapshots/snap_<step>.npz`` sorted by step."""
    paths = Path(run_dir, "snapshots").glob("snap_*.npz")
    return sorted(paths, key=lambda p: int(re.search(r"snap_(\d+)", p.name).group(1)))


def load_snapshots(run_dir) -> list[dict]:
    return [load_snapshot(p) for p in snapshot_paths(run_dir)]


def fluid_snapshot_paths(run_dir) -> list[Path]:
    """``snapshots/fluid_<step>.npz`` (SPH scenes of ch. 6.4/6.5) sorted by step."""
    paths = Path(run_dir, "snapshots").glob("fluid_*.npz")
    return sorted(paths, key=lambda p: int(re.search(r"fluid_(\d+)", p.name).group(1)))


def load_fluid(path, kind: int | None = 0) -> dict:
    """One fluid snapshot: ``step, time, x, v, rho, p, kind``, only the particles of ``kind``
    (0 = fluid; None: all, the SPH borders included)."""
    with np.load(path) as z:
        d = {k: z[k] for k in z.files}
    if kind is not None:
        m = d["kind"] == kind
        for k in ("x", "v", "rho", "p", "kind"):
            d[k] = d[k][m]
    d["step"] = int(d["step"])
    return d
