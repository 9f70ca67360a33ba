"""The one recorder every scene uses: time series, bond-break events, snapshots (model units).

Files (see README "Run directory contract"):
- ``work/timeseries.csv``: step, time, ``<wall>_pos`` (inner face) and ``<wall>_force`` (normal
  component of the force the particles exert on the wall),
  kinetic energy, active and broken bond counts, every ``record_every`` steps;
- ``work/events.csv``: one row per broken bond: step (the scan that found it), ids, midpoint,
  unit normal (centre to centre), mode (``tensile`` if the pair no longer touches, else
  ``shear``), every ``events_every`` steps;
- ``snapshots/snap_<step>.npz``: ids, pos, radius, vel, angvel, ori (x, y, z, w), tag, bonds.

On resume the CSVs are truncated to the checkpoint's step, so a resumed run's files equal an
uninterrupted run's.
"""

from __future__ import annotations

import csv
from pathlib import Path

import numpy as np


def truncate_csv(path: Path, last_step: int) -> None:
    """Keep the header and the rows whose first column (step) is <= last_step."""
    if not path.exists():
        return
    lines = path.read_text().splitlines(keepends=True)
    if not lines:
        return
    keep = [lines[0]] + [
        ln for ln in lines[1:] if ln.strip() and int(ln.split(",", 1)[0]) <= last_step
    ]
    path.write_text("".join(keep))


class Recorder:
    def __init__(
        self,
        O,
        out: Path,
        walls: dict[str, tuple[int, int, float]],
        particle_ids: list[int],
        tags: np.ndarray,
        bonds: np.ndarray | None = None,
        rows: dict | None = None,
    ):
        """``walls``: name -> (body id, normal axis, centre-to-inner-face offset[, force wall]);
        the recorded ``<wall>_pos`` is the inner face, the surface the particles touch."""
        from yade.wrapper import Subdomain

        self.O = O
        self.out = Path(out)
        self.work = self.out / "work"
        self.work.mkdir(parents=True, exist_ok=True)
        (self.out / "snapshots").mkdir(exist_ok=True)
        self.walls = walls
        self.ids = [int(i) for i in particle_ids]
        self.tags = np.asarray(tags)
        self.radius = np.array([O.bodies[i].shape.radius for i in self.ids])
        self.sub = Subdomain()
        self.bonds = np.zeros((0, 2), dtype=np.int64) if bonds is None else np.asarray(bonds)
        self.active = np.ones(len(self.bonds), dtype=bool)
        self.ts_path = self.work / "timeseries.csv"
        self.ev_path = self.work / "events.csv"
        self.ts_cols = ["step", "time"]
        for name in walls:
            self.ts_cols += [f"{name}_pos", f"{name}_force"]
        self.rows = {k: [int(i) for i in v] for k, v in (rows or {}).items()}
        for name in self.rows:
            self.ts_cols += [f"{name}_fx", f"{name}_fy"]
        self.ts_cols += ["kinetic_energy", "n_bonds", "n_broken"]
        self.ev_cols = ["step", "id1", "id2", "x", "y", "nx", "ny", "mode"]

    # -- files -----------------------------------------------------------------------------
    def open(self, resume_step: int | None) -> None:
        if resume_step is None:
            for p, cols in ((self.ts_path, self.ts_cols), (self.ev_path, self.ev_cols)):
                p.write_text(",".join(cols) + "\n")
        else:
            truncate_csv(self.ts_path, resume_step)
            truncate_csv(self.ev_path, resume_step)
        self._ts = open(self.ts_path, "a", newline="")
        self._ev = open(self.ev_path, "a", newline="")
        self._tsw = csv.writer(self._ts)
        self._evw = csv.writer(self._ev)

    def flush(self) -> None:
        self._ts.flush()
        self._ev.flush()

    def close(self) -> None:
        self._ts.close()
        self._ev.close()

    # -- bonds -----------------------------------------------------------------------------
    def init_bonds(self) -> None:
        """Collect the cohesive interactions made at the first step (the bond list)."""
        pairs = []
        for inter in self.O.interactions:
            ph = inter.phys
            if getattr(ph, "cohesionBroken", True) is False:
                pairs.append((min(inter.id1, inter.id2), max(inter.id1, inter.id2)))
        self.bonds = np.array(sorted(pairs), dtype=np.int64).reshape(-1, 2)
        self.active = np.ones(len(self.bonds), dtype=bool)

    def scan_bonds(self, step: int) -> int:
        """Find bonds broken since the last scan; write one event each. Returns how many."""
        O = self.O
        n = 0
        for k in np.flatnonzero(self.active):
            i, j = int(self.bonds[k, 0]), int(self.bonds[k, 1])
            inter = O.interactions[i, j] if O.interactions.has(i, j) else None
            if inter is not None and inter.isReal and not inter.phys.cohesionBroken:
                continue
            self.active[k] = False
            pi_, pj = O.bodies[i].state.pos, O.bodies[j].state.pos
            d = np.array([pj[0] - pi_[0], pj[1] - pi_[1]])
            dist = float(np.hypot(*d))
            nrm = d / dist if dist > 0 else d
            touching = dist < O.bodies[i].shape.radius + O.bodies[j].shape.radius
            mode = "shear" if (inter is not None and inter.isReal and touching) else "tensile"
            self._evw.writerow(
                [step, i, j, 0.5 * (pi_[0] + pj[0]), 0.5 * (pi_[1] + pj[1]), nrm[0], nrm[1], mode]
            )
            n += 1
        return n

    # -- time series -----------------------------------------------------------------------
    def record(self, step: int) -> dict:
        from yade import utils

        O = self.O
        row = {"step": step, "time": O.time}
        for name, (bid, axis, face, *flags) in self.walls.items():
            row[f"{name}_pos"] = O.bodies[bid].state.pos[axis] + face
            f = O.forces.f(bid)[axis]
            if flags and flags[0]:
                # a force wall (4th entry true): O.forces.f includes the wall's own permanent
                # force; record the contact force only. (permF of a body that never had one
                # segfaults in YADE 2023.02a, so only force walls are asked.)
                f -= O.forces.permF(bid)[axis]
            row[f"{name}_force"] = f
        for name, ids in self.rows.items():  # boundary rows: sum of their contact forces
            fx = fy = 0.0
            for i in ids:
                f = O.forces.f(i)
                fx += f[0]
                fy += f[1]
            row[f"{name}_fx"], row[f"{name}_fy"] = fx, fy
        row["kinetic_energy"] = utils.kineticEnergy()
        row["n_bonds"] = int(self.active.sum())
        row["n_broken"] = int(len(self.active) - self.active.sum())
        self._tsw.writerow([row[c] for c in self.ts_cols])
        return row

    def state(self) -> np.ndarray:
        """(M, 13) pos, vel, angVel, ori(x, y, z, w) of the particles, one bulk read."""
        m = len(self.ids)
        return np.fromiter(self.sub.getStateValuesFromIds(self.ids), float, 13 * m).reshape(m, 13)

    def snapshot(self, step: int) -> Path:
        st = self.state()
        path = self.out / "snapshots" / f"snap_{step:09d}.npz"
        np.savez_compressed(
            path,
            step=step,
            time=self.O.time,
            ids=np.array(self.ids),
            pos=st[:, 0:3],
            radius=self.radius,
            vel=st[:, 3:6],
            angvel=st[:, 6:9],
            ori=st[:, 9:13],
            tag=self.tags,
            bonds=self.bonds[self.active],
        )
        return path
