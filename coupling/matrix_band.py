"""The quasi-viscous matrix stepped in numba outside YADE, coupled to YADE through the interface
band (issue 15; model units).

Who owns what:

* the **matrix discs** (``own_ids``: no rotation, no bonds) live here, in numba arrays: positions,
  velocities, masses; they are erased from YADE's body container (YADE neither integrates nor
  collides them, and no per-body loop of YADE visits them);
* **YADE** keeps the bonded layer, the walls and every body a boundary controller drives (bonded
  or soft-bonded rows): ``band_ids`` are the YADE discs the matrix law acts on (the thesis's
  viscous law acts on every pair: layer-layer pairs doubled, matrix-layer pairs across the
  interface), ``wall_ids`` the box walls the matrix discs touch.

One step (:meth:`MatrixStepper.step`, in place of ``O.step()``):

1. the band: one bulk read of the YADE discs' state and of the walls'
   (``Subdomain.getStateValuesFromIds``, :class:`yade_scripts.hooks.BulkState`);
2. numba: the pair law over matrix and band discs together (one neighbour list over both,
   rebuilt when a disc or wall moved more than half the skin), the matrix discs' wall contacts
   (YADE's Box-Sphere geometry and frictionless Cundall-Strack law, reproduced), then YADE's
   leapfrog for the matrix discs (with NewtonIntegrator's damping, if any);
3. the hand-back: every band disc's pair force, as a velocity kick v += dt F / m written in
   its State in memory by a ``PyRunner`` between the InteractionLoop and NewtonIntegrator
   (:mod:`yade_scripts.raw_state`: the same update as a permanent force, to round-off), or by
   ``O.forces.setPermF`` (as the YADE-side hook does) where the force must show in
   ``O.forces`` (discs of a boundary row, whose forces the controllers and the recorder read),
   where NewtonIntegrator damps forces, or where the memory path is refused; each wall's sum of
   the matrix discs' contact forces goes through a ``ForceEngine`` placed before
   NewtonIntegrator (so it appears in ``O.forces.f`` of the wall: the force-controlled walls
   move under it and the recorder reads it, with nothing changed in the controllers);
4. ``O.step()``.

Every pair force is evaluated from both of its discs and the two results are exact negatives
(:func:`dem_kernels.viscous.pair_force`): Newton's third law holds bit for bit across the band;
a disc-wall force and its opposite on the wall are the same double negated.

Outputs keep the run-directory contract: the recorder reads the matrix discs from here
(:meth:`fill_state`, :meth:`kinetic_energy`, :meth:`bounds`); for YADE's own writers (VTK) and
for ``O.save`` (checkpoints, a first stage's final state) the matrix discs are put back into
YADE with their current state (:meth:`in_yade`), so a saved scene is complete (the same as a
scene run with the YADE-side hook) and a resumed or continued run takes them from it.
"""

from __future__ import annotations

import contextlib
import os
import time
from collections import deque

import numpy as np

from dem_kernels import matrix_step as ms
from yade_scripts import engines as eng
from yade_scripts.hooks import BulkState

# group mask of a matrix disc put back into YADE only for a VTK write: NewtonIntegrator's mask
# (NEWTON_MASK) excludes it and it has no bound, so YADE neither moves nor collides it
PARKED_MASK = 0b1000
NEWTON_MASK = 0b0111
ENGINE = "matrix_band_"  # label prefix of the stepper's engines (walls' ForceEngines, kick)
WALL_ENGINE = ENGINE + "wall_"
KICK_ENGINE = ENGINE + "kick"
KICK_CALL = "_matrix_band_kick"  # name of the kick in __main__ (the PyRunner's namespace)
PHASES = ("exchange", "numba", "lists", "yade")
VERIFY_EVERY = 1000  # steps between checks of the memory reads against the API


def _fires(e, it: int) -> bool:
    """True if the periodic engine ``e`` (iteration period only) runs in the step that starts
    at iteration ``it``: YADE's ``PeriodicEngine::isActivated`` without touching its state."""
    if e.virtPeriod > 0 or e.realPeriod > 0:
        raise ValueError(f"matrix stepper: {type(e).__name__} with a time period: only "
                         "iterPeriod is supported")
    if e.firstIterRun > 0 and e.nDone == 0:
        return e.firstIterRun == it
    n_done = 0 if it < e.iterLast else e.nDone
    if (e.nDo < 0 or n_done < e.nDo) and e.iterPeriod > 0 and it - e.iterLast >= e.iterPeriod:
        return True
    return n_done == 0 and bool(e.initRun)


def _threads() -> int:
    import numba

    n = int(os.environ.get("OMP_NUM_THREADS", "1") or 1)
    return max(1, min(n, numba.config.NUMBA_NUM_THREADS))


class MatrixStepper:
    """Step the matrix discs ``own_ids`` in numba and YADE (``O``) with them.

    Args:
        O: YADE's Omega, the scene built with every disc as a YADE body (the matrix discs are
            taken out here).
        own_ids: body ids of the matrix discs stepped here (translation only).
        band_ids: body ids of the YADE discs the pair law also acts on.
        wall_ids: box walls the matrix discs may touch.
        k, alpha, cutoff, dash_half: the pair law (:func:`dem_kernels.viscous.pair_force`).
        double: per disc of ``own_ids + band_ids``: pairs of two flagged discs get twice the
            force.
        skin: neighbour-list skin (length): lists are rebuilt when a disc (or a wall) moved
            more than skin / 2 since the last build.
        api_ids: band discs whose force must show in ``O.forces`` (boundary rows): always by
            ``setPermF``.
        raw: the band's state read and its forces handed back in memory
            (:mod:`yade_scripts.raw_state`) where allowed; False: the API for everything.
    """

    def __init__(self, O, own_ids, band_ids, wall_ids, k: float, alpha: float,
                 cutoff: float = 1.0, double=None, dash_half: bool = False,
                 skin: float = 0.05, api_ids=(), raw: bool = True):
        import numba

        self.own_ids = [int(i) for i in own_ids]
        self.band_ids = [int(i) for i in band_ids]
        self.wall_ids = list(dict.fromkeys(int(i) for i in wall_ids))
        self.n_own, self.n_band = len(self.own_ids), len(self.band_ids)
        self.n = self.n_own + self.n_band
        self.k, self.alpha, self.cutoff = float(k), float(alpha), float(cutoff)
        self.dash_half = bool(dash_half)
        self.skin = float(skin)
        self.double = (np.zeros(self.n, bool) if double is None
                       else np.ascontiguousarray(double, bool))
        if self.double.shape != (self.n,):
            raise ValueError(f"double: one flag per disc of own_ids + band_ids ({self.n})")
        self.threads = _threads()
        numba.set_num_threads(self.threads)
        n, nw = self.n, len(self.wall_ids)
        self.pos = np.zeros((n, 2))
        self.vel = np.zeros((n, 2))
        self.force = np.zeros((n, 2))
        self.rad = np.zeros(n)
        self.mass = np.zeros(self.n_own)
        self.pos_ref = np.zeros((n, 2))
        self.walls = np.zeros((nw, 7))
        self.walls_ref = np.zeros((nw, 7))
        self.wall_ext = np.zeros((nw, 3))
        self.wall_reach = np.zeros(nw)
        self.wall_young = np.zeros(nw)
        self.wall_poisson = np.zeros(nw)
        self.wall_force = np.zeros((nw, 2))
        self.wc_disc = np.zeros(max(64, self.n_own // 8), np.int64)
        self.wc_wall = np.zeros_like(self.wc_disc)
        self.n_wc = 0
        self.chunk_max = np.zeros(64)
        self.nlist = ms.NeighbourList(n)
        self.timers = dict.fromkeys(PHASES, 0.0)
        self.steps = 0
        self.n_contacts = 0
        self.disp = float("inf")  # largest displacement since the last list build
        self._bodies = {}  # id -> the Python Body of an own disc (kept to put it back)
        self._own_state = np.zeros((self.n_own, 13))
        self.api_ids = {int(i) for i in api_ids}
        self.use_raw = bool(raw)
        self.raw = None
        self.raw_reason = "not bound"
        self.bind(O, take=True)
        self._permute(*self._spatial_order())

    # ------------------------------------------------------------------ binding to YADE
    def bind(self, O, take: bool = True) -> None:
        """Bind to ``O`` (a fresh scene, a loaded checkpoint or first-stage state, all with the
        matrix discs as YADE bodies): the matrix discs' state, radii and masses are read, the
        discs erased from YADE (``take``), the walls' ForceEngines put before NewtonIntegrator,
        NewtonIntegrator's mask set so that a disc put back for a VTK write is not moved."""
        self.O = O
        bodies = O.bodies
        for i in self.own_ids + self.band_ids + self.wall_ids:
            if i < 0 or i >= len(bodies) or bodies[i] is None:
                raise ValueError(f"body id {i} does not exist (matrix stepper)")
        own = BulkState(O, self.own_ids)
        st = own.read()
        self._own_state[:] = st
        self.pos[: self.n_own] = st[:, 0:2]
        self.vel[: self.n_own] = st[:, 3:5]
        b0 = bodies[self.own_ids[0]] if self.own_ids else None
        self.young = float(b0.material.young) if b0 is not None else 0.0
        self.poisson = float(b0.material.poisson) if b0 is not None else 0.0
        for r, i in enumerate(self.own_ids):
            b = bodies[i]
            self.rad[r] = b.shape.radius
            self.mass[r] = b.state.mass
            if (b.material.young, b.material.poisson) != (self.young, self.poisson):
                raise ValueError("matrix stepper: every matrix disc needs one material "
                                 f"(body {i} differs)")
        for r, i in enumerate(self.band_ids):
            self.rad[self.n_own + r] = bodies[i].shape.radius
        self.band_mass = np.array([bodies[i].state.mass for i in self.band_ids])
        self.band = BulkState(O, self.band_ids)
        self.wall_bulk = BulkState(O, self.wall_ids)
        for w, i in enumerate(self.wall_ids):
            b = bodies[i]
            if type(b.shape).__name__ != "Box":
                raise ValueError(f"matrix stepper: wall {i} is not a Box")
            self.wall_ext[w] = tuple(b.shape.extents)
            self.wall_reach[w] = float(np.linalg.norm(self.wall_ext[w]))
            self.wall_young[w] = b.material.young
            self.wall_poisson[w] = b.material.poisson
        self.setPermF = O.forces.setPermF
        self._engines(O)
        self._bind_raw(O)
        if take:
            self._bodies = {i: bodies[i] for i in self.own_ids}
            for i in self.own_ids:
                bodies.erase(i)
        self._read_band()
        self.disp = float("inf")  # lists are built afresh on every bind

    def _spatial_order(self) -> tuple[np.ndarray, np.ndarray]:
        """Permutations of the own and the band rows into columns of cells (x, then y): the
        pair loop then reads its neighbours from nearby memory (the packings' order is
        random)."""
        cs = 2.0 * float(self.rad.max()) if self.n else 1.0

        def order(p):
            return np.lexsort((p[:, 1], np.floor(p[:, 0] / cs))) if len(p) else \
                np.zeros(0, np.int64)

        return order(self.pos[: self.n_own]), order(self.pos[self.n_own:])

    def _permute(self, own_perm, band_perm) -> None:
        """Reorder the own rows by ``own_perm`` and the band rows by ``band_perm`` (the row
        order sets only the order of the sums: a resumed run takes the saved order,
        :meth:`load`); the lists are rebuilt at the next step."""
        own_perm = np.asarray(own_perm, np.int64)
        band_perm = np.asarray(band_perm, np.int64)
        rows = np.concatenate([own_perm, self.n_own + band_perm])
        self.own_ids = [self.own_ids[k] for k in own_perm]
        self.band_ids = [self.band_ids[k] for k in band_perm]
        for name in ("double", "pos", "vel", "rad"):
            setattr(self, name, np.ascontiguousarray(getattr(self, name)[rows]))
        self.mass = np.ascontiguousarray(self.mass[own_perm])
        self._own_state = np.ascontiguousarray(self._own_state[own_perm])
        self.band_mass = np.ascontiguousarray(self.band_mass[band_perm])
        self.band = BulkState(self.O, self.band_ids)
        self._bind_raw(self.O)
        self.disp = float("inf")

    def _bind_raw(self, O) -> None:
        """The memory path for the band (reads, and kicks for the discs it may kick), or the
        API with the reason in ``raw_reason``."""
        from yade_scripts import raw_state

        self.raw = None
        kick = [k for k, i in enumerate(self.band_ids) if i not in self.api_ids]
        if not self.use_raw:
            self.raw_reason = "disabled (matrix.raw_exchange: false)"
        elif self.damping != 0.0:
            self.raw_reason = "NewtonIntegrator damping != 0 (it damps forces, not kicks)"
        elif not self.band_ids:
            self.raw_reason = "no band"
        else:
            self.raw, why = raw_state.bind([O.bodies[i].state for i in self.band_ids])
            self.raw_reason = why or "raw"
        if self.raw is None:
            kick = []
        blocked = [O.bodies[self.band_ids[k]].state.blockedDOFs for k in kick]
        self._free = np.ones((self.n_band, 2), bool)
        for k, b in zip(kick, blocked, strict=True):
            self._free[k] = ("x" not in b, "y" not in b)
        self._kick_idx = np.array([k for k in kick if self._free[k].any()], np.int64)
        kicked = set(self._kick_idx.tolist())
        self._api_rows = np.array([k for k in range(self.n_band) if k not in kicked], np.int64)
        self._api_ids = [self.band_ids[k] for k in self._api_rows]
        self._api_out = np.zeros((len(self._api_rows), 3))
        for k in self._kick_idx:  # a permanent force left from an API hand-back would double
            self.setPermF(self.band_ids[int(k)], (0.0, 0.0, 0.0))
        import __main__

        setattr(__main__, KICK_CALL, self._kick)

    def rows_of(self, ids) -> np.ndarray:
        """Rows of the bodies ``ids`` (own or band) in the stepper's arrays."""
        at = {i: k for k, i in enumerate(self.own_ids + self.band_ids)}
        return np.array([at[int(i)] for i in ids], np.int64)

    def kicked_rows(self) -> np.ndarray:
        """Band rows (indices into ``band_ids``) whose pair force is handed back as a velocity
        kick (not in ``O.forces``)."""
        return self._kick_idx

    def _kick(self) -> None:
        """The PyRunner's call, inside the step: the band discs' kicks."""
        if self.raw is not None and len(self._kick_idx):
            self.raw.kick(self._free, self._kick_idx, self.force, self.n_own, self.band_mass,
                          self.O.dt)

    def _engines(self, O) -> None:
        engines = [e for e in O.engines if not str(getattr(e, "label", "")).startswith(
            ENGINE)]
        newton = [k for k, e in enumerate(engines) if type(e).__name__ == "NewtonIntegrator"]
        if len(newton) != 1:
            raise ValueError("matrix stepper: the scene needs exactly one NewtonIntegrator")
        from yade.wrapper import ForceEngine, PyRunner

        self.force_engines = [ForceEngine(ids=[i], force=(0.0, 0.0, 0.0),
                                          label=f"{WALL_ENGINE}{i}") for i in self.wall_ids]
        # the kick: after the InteractionLoop (it reads v_{n-1/2}), before NewtonIntegrator
        kick = PyRunner(command=f"{KICK_CALL}()", iterPeriod=1, initRun=True,
                        label=KICK_ENGINE)
        k = newton[0]
        self.newton = engines[k]
        self.newton.mask = NEWTON_MASK
        for b in O.bodies:
            if b is not None and not b.groupMask & NEWTON_MASK:
                raise ValueError(f"body {b.id} has group mask {b.groupMask}: NewtonIntegrator's "
                                 f"mask {NEWTON_MASK} would not move it")
        O.engines = engines[:k] + self.force_engines + [kick] + engines[k:]
        self.damping = float(self.newton.damping)
        self.gravity = tuple(self.newton.gravity)
        if any(self.gravity):
            raise ValueError("matrix stepper: gravity is not supported (the scenes have none)")
        self._vtk = [e for e in O.engines if type(e).__name__ == "VTKRecorder"]

    # ------------------------------------------------------------------ one step
    def _read_band(self) -> float:
        """Bulk read of the band discs and the walls; returns the band discs' largest
        displacement since the last list build."""
        d = 0.0
        if self.raw is not None:
            d = self.raw.read(self.n_own, self.pos, self.vel, self.pos_ref)
        elif self.n_band:
            d = ms.load_rows(self.band.read(), self.n_own, self.pos, self.vel, self.pos_ref)
        if self.wall_ids:
            ms.load_walls(self.wall_bulk.read(), self.walls)
        return d

    def _rebuild(self) -> None:
        t = time.perf_counter()
        self.nlist.build(self.pos, self.rad, self.cutoff, self.skin)
        while True:
            m = ms.wall_candidates(self.pos, self.rad, self.n_own, self.walls, self.wall_ext,
                                   self.skin, self.wc_disc, self.wc_wall)
            if m >= 0:
                break
            self.wc_disc = np.zeros(2 * -m, np.int64)
            self.wc_wall = np.zeros_like(self.wc_disc)
        self.n_wc = m
        self.pos_ref[:] = self.pos
        self.walls_ref[:] = self.walls
        self.disp = 0.0
        self.timers["lists"] += time.perf_counter() - t

    def forces(self) -> None:
        """Pair and wall forces of the current state (band as last read): ``force`` (own and
        band rows), ``wall_force``. Rebuilds the lists first when they may be stale."""
        moved = self.disp
        wall = ms.wall_motion(self.walls, self.walls_ref, self.wall_reach) if self.wall_ids \
            else 0.0
        if 2.0 * moved > self.skin or moved + wall > self.skin:
            self._rebuild()
        t = time.perf_counter()
        ms.pair_forces(self.pos, self.vel, self.rad, self.double, self.k, self.alpha,
                       self.cutoff, self.dash_half, self.nlist.start, self.nlist.nbr,
                       self.force)
        self.n_contacts = ms.wall_contacts(self.pos, self.rad, self.young, self.walls,
                                           self.wall_ext, self.wall_young, self.wc_disc,
                                           self.wc_wall, self.n_wc, self.force, self.wall_force)
        self.timers["numba"] += time.perf_counter() - t

    def step(self) -> None:
        """One step of the coupled scene (replaces ``O.step()``)."""
        O = self.O
        if self.raw is not None and self.steps % VERIFY_EVERY == 0:
            why = self.raw.verify()
            if why:
                print(f"[matrix] step {self.steps}: {why}; the band through the API from now "
                      "on", flush=True)
                self.use_raw = False
                self._bind_raw(O)
                self.raw_reason = f"step {self.steps}: {why}"
        t0 = time.perf_counter()
        self.disp = max(self.disp, self._read_band())
        t1 = time.perf_counter()
        self.forces()
        t2 = time.perf_counter()
        if len(self._api_rows):
            self._api_out[:, 0:2] = self.force[self.n_own + self._api_rows]
            it = iter(self._api_out.ravel().tolist())
            deque(map(self.setPermF, self._api_ids, zip(it, it, it, strict=True)), 0)
        for fe, (fx, fy) in zip(self.force_engines, self.wall_force.tolist(), strict=True):
            fe.force = (fx, fy, 0.0)
        t3 = time.perf_counter()
        d = ms.leapfrog(self.pos, self.vel, self.force, self.mass, self.n_own, O.dt,
                        self.damping, self.pos_ref, self.chunk_max)
        self.disp = max(self.disp, d)
        t4 = time.perf_counter()
        # YADE's VTK writer fires in this step: it must see the matrix discs
        if any(_fires(e, O.iter) for e in self._vtk):
            with self.in_yade(parked=True):
                O.step()
        else:
            O.step()
        t5 = time.perf_counter()
        self.timers["exchange"] += (t1 - t0) + (t3 - t2)
        self.timers["numba"] += t4 - t3
        self.timers["yade"] += t5 - t4
        self.steps += 1

    # ------------------------------------------------------------------ outputs
    def fill_state(self, out) -> None:
        """(n_own, 13) YADE-layout state rows of the matrix discs (pos, vel, angVel, ori):
        z and spin as when they left YADE (0 and at rest for discs in the x-y plane)."""
        out[:] = self._own_state
        out[:, 0:2] = self.pos[: self.n_own]
        out[:, 3:5] = self.vel[: self.n_own]

    def kinetic_energy(self) -> float:
        return float(ms.kinetic_energy(self.vel, self.mass, self.n_own))

    def bounds(self):
        """(xmin, ymin, xmax, ymax) of the matrix discs' centres."""
        p = self.pos[: self.n_own]
        return (*p.min(axis=0), *p.max(axis=0)) if self.n_own else None

    @property
    def radius(self) -> np.ndarray:
        return self.rad[: self.n_own]

    @property
    def masses(self) -> np.ndarray:
        return self.mass

    @contextlib.contextmanager
    def in_yade(self, parked: bool = False):
        """The matrix discs back in YADE (their current state) for the duration: for
        ``O.save`` (``parked`` False: as YADE-side discs, bounded, matrix mask) or a VTK write
        (``parked``: not moved, not collided); erased again afterwards."""
        O = self.O
        st = np.zeros((self.n_own, 13))
        self.fill_state(st)
        for i in self.own_ids:
            b = self._bodies[i]
            b.groupMask = PARKED_MASK if parked else eng.MATRIX_MASK
            b.bounded = not parked
            b.bound = None
            O.bodies.insertAtId(b, i)
        if self.n_own:
            BulkState(O, self.own_ids).write(st)
        engines = O.engines
        if not parked:  # a saved scene is a YADE-side one: without the walls' matrix forces
            O.engines = [e for e in engines
                         if not str(getattr(e, "label", "")).startswith(ENGINE)]
        try:
            yield
        finally:
            if not parked:
                O.engines = engines
            for i in self.own_ids:
                if O.bodies[i] is not None:
                    O.bodies.erase(i)

    # ------------------------------------------------------------------ the runner's protocol
    def critical_dt(self, O) -> float:
        """Critical step of the pair law over matrix and band discs and of the matrix discs'
        wall contacts (YADE's estimate for a disc-wall contact, sqrt(m / sum (kn + ks)))."""
        from dem_kernels.viscous import critical_dt

        self._read_band()
        mass = np.concatenate([self.mass, [O.bodies[i].state.mass for i in self.band_ids]])
        dt = critical_dt(self.pos, self.rad, mass, self.k, self.alpha, self.cutoff, self.double)
        self._rebuild()
        kt = np.zeros(self.n)
        ms.wall_stiffness(self.pos, self.rad, self.young, self.poisson, self.walls,
                          self.wall_ext, self.wall_young, self.wall_poisson, self.wc_disc,
                          self.wc_wall, self.n_wc, kt)
        ok = kt[: self.n_own] > 0
        if ok.any():
            dt = min(dt, float(np.sqrt(self.mass[ok] / kt[: self.n_own][ok]).min()))
        return dt

    def save(self, path) -> None:
        """The matrix discs' state (also in the YADE checkpoint, put back by :meth:`in_yade`)."""
        np.savez(path, ids=np.array(self.own_ids), band=np.array(self.band_ids),
                 pos=self.pos[: self.n_own], vel=self.vel[: self.n_own], steps=self.steps)

    def load(self, path, O) -> None:
        """After ``O.load`` of a checkpoint written with :meth:`in_yade`: bind to the new scene
        (the discs' state from it; a stepper made on the loaded scene has taken them already)
        and check it against the stepper's own file."""
        if self.own_ids and O.bodies[self.own_ids[0]] is not None:
            self.bind(O, take=True)
        elif O is not self.O:
            raise ValueError("matrix stepper: the matrix discs are not in the loaded scene")
        with np.load(path) as f:
            ids, band = [int(i) for i in f["ids"]], [int(i) for i in f["band"]]
            if sorted(ids) != sorted(self.own_ids) or sorted(band) != sorted(self.band_ids):
                raise ValueError(f"{path}: matrix disc ids differ from the scene's")
            if ids != self.own_ids or band != self.band_ids:  # the saved run's row order
                at = {i: k for k, i in enumerate(self.own_ids)}
                bt = {i: k for k, i in enumerate(self.band_ids)}
                self._permute([at[i] for i in ids], [bt[i] for i in band])
            if not (np.array_equal(f["pos"], self.pos[: self.n_own])
                    and np.array_equal(f["vel"], self.vel[: self.n_own])):
                raise ValueError(f"{path}: matrix state differs from the checkpoint's")
            self.steps = int(f["steps"])

    def rebind(self, O) -> None:
        self.bind(O, take=True)

    def meta(self) -> dict:
        n = max(self.steps, 1)
        return {"matrix_stepper": {
            "kind": "numba", "matrix_discs": self.n_own, "band_discs": self.n_band,
            "walls": len(self.wall_ids), "threads": self.threads, "skin": self.skin,
            "list_builds": self.nlist.builds, "steps": self.steps,
            "exchange": self.raw_reason, "kicked_discs": int(len(self._kick_idx)),
            "cost_ms_per_step": {k: 1e3 * v / n for k, v in self.timers.items()}}}
