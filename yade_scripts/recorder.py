"""The one recorder every scene uses: time series, bond-break events, snapshots (model units).

Files (see README "Run directory contract"):
- ``work/timeseries.csv``: step, time, ``<wall>_pos`` (inner face) and ``<wall>_force`` (normal
  component of the force the particles exert on the wall),
  kinetic energy, active and broken bond counts, every ``record_every`` steps;
- ``work/events.csv``: one row per broken bond: step (the scan that found it), ids, midpoint,
  unit normal (centre to centre), mode (``tensile`` if the pair no longer touches, else
  ``shear``), found by :meth:`Recorder.watch` after every step: an exact scan of every bond
  read from memory (:mod:`yade_scripts.raw_bonds`), or, where that cannot be trusted, YADE's
  API behind cheap C++ triggers (full scan when one fires and every ``events_every`` steps);
  with ``material.bond_model: esys_thesis`` the same scan also applies ESyS's combined bond
  failure criterion (bending included) to every intact bond and breaks the failing ones
  (docs/bonds.md);
- ``snapshots/snap_<step>.npz``: ids, pos, radius, vel, angvel, ori (x, y, z, w), tag, bonds.

On resume the CSVs are truncated to the checkpoint's step, so a resumed run's files equal an
uninterrupted run's.
"""

from __future__ import annotations

import csv
from pathlib import Path

import numpy as np

from dem_kernels.bond_failure import esys_breaks, esys_failing
from yade_scripts import bonds, raw_bonds

_IS_REAL, _COH_BROKEN = raw_bonds.IS_REAL, raw_bonds.COH_BROKEN
RAW_SWITCH, scene_switch = bonds.RAW_SWITCH, bonds.scene_switch
def _getter(obj, name: str, fallback):
    """The property's own getter of ``obj``'s class (boost.python function): mapping it over
    held references skips the attribute lookup, 10-15 % cheaper per bond than attrgetter
    (measured on 51k bonds: isReal 3.2 vs 3.8 ms, cohesionBroken 7.9 vs 8.3 ms)."""
    prop = getattr(type(obj), name, None)
    return getattr(prop, "fget", None) or fallback


class _Gone:
    """Stands for a bond whose interaction (or phys) no longer exists when the references are
    bound: not real, cohesion broken."""

    isReal = False
    cohesionBroken = True


_GONE = _Gone()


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
        external=None,
    ):
        """``walls``: name -> (body id, normal axis, centre-to-inner-face offset[, force wall]);
        the recorded ``<wall>_pos`` is the inner face, the surface the particles touch.
        ``external``: discs stepped outside YADE (``coupling.matrix_band.MatrixStepper``: its
        ``own_ids``, ``radius``, ``masses``, ``fill_state``, ``kinetic_energy``, ``bounds``);
        they are recorded with YADE's discs, in ``particle_ids`` order."""
        from yade.wrapper import Subdomain

        self.O = O
        self.out = Path(out)
        self.work = self.out / "work"
        self.work.mkdir(parents=True, exist_ok=True)
        # snapshots are written in work/ and moved into place with the CSVs when the run
        # completes: a declared output, so Snakemake must not delete an interrupted run's
        self.snap_dir = self.work / "snapshots"
        self.snap_dir.mkdir(exist_ok=True)
        self.walls = walls
        # False until this process has run a step (scenes.runner.StepLoop sets it): before
        # that YADE's ForceContainer holds no computed forces (its storage is not zeroed: a
        # step-0 wall force of 1.0 was read once), so record() writes 0 for the forces
        self.stepped = False
        self.ids = [int(i) for i in particle_ids]
        self.tags = np.asarray(tags)
        self.external = external
        ext = set(external.own_ids) if external is not None else set()
        self.yade_ids = [i for i in self.ids if i not in ext]
        # rows of the YADE and the external discs in particle_ids order
        self._yade_rows = np.array([k for k, i in enumerate(self.ids) if i not in ext], int)
        pos_of = {i: k for k, i in enumerate(self.ids)}
        self._ext_rows = (np.array([pos_of[i] for i in external.own_ids], int)
                          if external is not None else np.zeros(0, int))
        self.radius = np.zeros(len(self.ids))
        self.radius[self._yade_rows] = [O.bodies[i].shape.radius for i in self.yade_ids]
        if external is not None:
            self.radius[self._ext_rows] = external.radius
            self._ext_state = np.zeros((len(self._ext_rows), 13))
        self.sub = Subdomain()
        self.bonds = np.zeros((0, 2), dtype=np.int64) if bonds is None else np.asarray(bonds)
        self.active = np.ones(len(self.bonds), dtype=bool)
        self._idx = np.zeros(0, dtype=np.int64)  # active bonds' indices, aligned with _refs
        self._refs, self._phys, self._law, self._wall_ids = [], [], None, []
        self._last_total, self._last_real, self._last_dissip = -1, 0, 0.0
        self._is_real, self._coh_broken = _IS_REAL, _COH_BROKEN
        self.n_scans = self.n_triggered = self.n_trig_tensile = self.n_trig_shear = 0
        self.n_deferred, self._pending, self._tokens = 0, False, self.SHEAR_BURST
        self.triggers = True  # per-step break triggers (run.event_triggers)
        self.ejected: dict[int, int] = {}  # particle id -> step found thrown off (guards)
        # a continued stage (scenes/runner.py): model time at its start (recorded times count
        # from it, as steps do)
        self.time0 = 0.0
        # raw memory reads of the bond states (exact per-step scan); None -> the API path
        self.use_raw, self._raw, self.raw_reason, self.n_verified = True, None, "not bound", 0
        # ESyS failure check (bonds.esys_check_on): bonds it broke (YADE's own breaks aside)
        self.esys, self.n_esys_breaks = False, 0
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
        self.rebind(self.O)

    def rebind(self, O) -> None:
        """Hold references to each active bond's Interaction and phys objects (reading
        ``inter.phys`` makes a new Python wrapper: ~1.5 us, 7x an attribute of a held one) and
        arm the cheap per-step trigger (:meth:`watch`). Call after :meth:`init_bonds`, after a
        resume and after every ``O.load`` (references into the old scene are stale)."""
        self.O = O
        self._idx = np.flatnonzero(self.active)
        inter = O.interactions
        self._refs = [inter[int(i), int(j)] if inter.has(int(i), int(j)) else _GONE
                      for i, j in self.bonds[self._idx]]
        self._phys = [r.phys if r.isReal else _GONE for r in self._refs]
        # material.bond_model esys_thesis: ESyS's combined failure check after every step
        self.esys = bonds.esys_check_on(O)
        self._bind_raw()
        # direct getters only when every held object is of the first one's class (a _GONE
        # stand-in or another phys class falls back to attrgetter)
        real = [r for r in self._refs if r is not _GONE]
        self._is_real = (_getter(real[0], "isReal", _IS_REAL)
                         if real and len(real) == len(self._refs) else _IS_REAL)
        kinds = {type(p) for p in self._phys}
        self._coh_broken = (_getter(self._phys[0], "cohesionBroken", _COH_BROKEN)
                            if len(kinds) == 1 and _GONE not in self._phys else _COH_BROKEN)
        self._law = None
        for e in O.engines:
            if type(e).__name__ == "InteractionLoop":
                for f in e.lawDispatcher.functors:
                    if type(f).__name__ == "Law2_ScGeom6D_CohFrictPhys_CohesionMoment":
                        f.traceEnergy = True  # accumulate plasticDissipation (forces unchanged)
                        self._law = f
        self._wall_ids = [int(w[0]) for w in self.walls.values()]
        self.rearm()
        # the shear-check budget restarts at every rebind (a checkpoint reload), exactly as in
        # a run resumed from that checkpoint: resumed and uninterrupted runs then defer the
        # same checks and write the same events. The counters (meta.json) keep counting.
        self._pending, self._tokens = False, self.SHEAR_BURST

    def _bind_raw(self) -> None:
        """Bind the raw reader, or record why not (``raw_reason``, in meta.json), and order
        the held references by the Interaction's address (the raw scan then walks memory
        forwards: 0.40-0.49 vs 0.51-0.65 ms per step at 51k bonds). Off with ``use_raw``
        false or the scene's ``run.raw_bond_reads`` false (:func:`store_run_switches`)."""
        self._raw = None
        if not self.use_raw:
            self.raw_reason = "disabled"
            return
        if not scene_switch(self.O, RAW_SWITCH):
            self.raw_reason = "disabled (run.raw_bond_reads: false)"
            return
        if not self._refs:
            self.raw_reason = "no bonds"
            return
        self._raw, why = raw_bonds.bind(self._refs, self._phys, forces=self.esys,
                                        bend_factor=bonds.ESYS_BEND_FACTOR)
        self.raw_reason = why or "raw"
        if self._raw is None:
            return
        order = np.argsort(self._raw.inter_addr.astype(np.uint64), kind="stable")
        self._raw.reorder(order)
        self._idx = self._idx[order]
        self._refs = [self._refs[k] for k in order]
        self._phys = [self._phys[k] for k in order]

    # the raw reads are compared with the API's over every bond this often (steps; ~12 ms at
    # 51k bonds, 0.01 % of the steps' time); on a disagreement the run goes on with the API
    VERIFY_EVERY = 1000
    # ... and, with the ESyS check, the loads of this many bonds (a different sample each
    # time: ~40 us per bond through the API; every bond's at bind time)
    VERIFY_FIELDS = 256

    def _fall_back(self, step: int, why: str) -> None:
        """Leave the raw reads for the rest of the run (API path, triggers re-armed)."""
        self._compact()
        print(f"[recorder] step {step}: {why}; bond states read through the API from now on",
              flush=True)
        self._raw, self.raw_reason = None, f"step {step}: {why}"
        self.rearm()

    def rearm(self) -> None:
        """Take the current interaction count and plastic dissipation as the triggers'
        reference (after steps run without :meth:`watch`, e.g. a benchmark's bare rounds)."""
        self._last_total = -1  # forces the wall count at the next call
        self._last_real = self._count_real()
        self._last_dissip = self._law.plasticDissipation() if self._law is not None else 0.0

    def _count_real(self) -> int:
        """Real interactions not involving a wall (wall contacts open and close all the time
        at force-controlled walls; counting them made ~5 % of steps trigger a scan).
        ``countReal`` every call (~0.4-0.5 ms at 66k interactions); the walls' contacts
        (``withBody``, Python wrappers: ~0.05-0.12 ms for ~500 contacts) only when the total
        changed: with the total unchanged the particle count is taken as unchanged. A wall
        contact made in the same step as a bond breaks hides that break from the count, like
        a new particle contact does; the backstop scan catches both."""
        inter = self.O.interactions
        total = inter.countReal()
        if total != self._last_total:
            self._last_total = total
            self._walls_real = sum(len(inter.withBody(w)) for w in self._wall_ids)
        return total - self._walls_real

    # share of steps that may run a triggered shear check (token bucket, burst SHEAR_BURST): in
    # sliding phases the dissipation trigger fires at 45-70 % of steps (frictional contacts slide
    # too); above the share, the check is deferred to the next token or the backstop
    # 2 %: a shear check costs ~0.2 us per bond (10 ms for 51k bonds), so the budget is ~1.5 %
    # of a 20k-disc step at 2 threads (benchmarks/dem/overhead.py; 5 % cost ~3.6 %)
    SHEAR_SCAN_SHARE = 0.02
    SHEAR_BURST = 20.0

    def watch(self, step: int, every: int) -> int:
        """Called after every step; records the bonds broken in it. With the raw reader
        (:mod:`yade_scripts.raw_bonds`, the default where its layout checks pass) every bond
        is checked after every step: each event carries the step of its break. Else (the API
        path, ``raw_reason`` says why) two cheap C++ triggers:
        fewer real particle-particle interactions than after the last step (a bond broken in
        tension is erased; ``countReal`` ~0.01 us per interaction) -> the tensile check, always
        at once; more plastic shear dissipation in the CohesionMoment law (a bond broken in
        shear slides at once) -> the shear check, at once while it fires on at most
        ``SHEAR_SCAN_SHARE`` of the steps, else deferred (then the event's step is that of the
        check, at most ``every`` late). Every ``every`` steps a backstop: the tensile check in any
        case (a tensile break in the same step as a new contact leaves the count unchanged),
        the shear check if a shear trigger is pending (a shear break of a bond in tension
        dissipates nothing, but its pair is erased one step later: the count trigger).
        Counters (n_triggered, n_trig_tensile, n_trig_shear, n_deferred) go to meta.json.
        With ``esys_thesis`` bonds (:func:`yade_scripts.bonds.esys_check_on`) ESyS's combined
        failure criterion is checked on every intact bond after every step, and the failing
        ones broken (YADE's own breaking state) before the scan: in the raw scan's memory walk,
        or through the API on every bond followed by a full scan (the API path is exact then,
        and slow); ``n_esys_breaks`` counts them."""
        if not len(self._idx):
            return 0
        if self.esys and (self._raw is None or not self.triggers):
            # ESyS's check on its own (else it is part of the raw scan below), every step; on
            # the API path, where it reads every bond's loads anyway, a full scan follows
            # (exact like the raw path: the triggers' blind spot costs nothing to close here)
            self._esys_check(step)
            if self._raw is None and self.triggers:
                return self.scan_bonds(step)
        if not self.triggers:  # run.event_triggers false: a full scan every `every` steps only
            return self.scan_bonds(step) if step % every == 0 else 0
        if self._raw is not None:  # exact: every bond, every step, from memory
            return self.scan_bonds(step)
        n_real = self._count_real()
        dissip = self._law.plasticDissipation() if self._law is not None else 0.0
        tens, shear = n_real < self._last_real, dissip > self._last_dissip
        self._last_real, self._last_dissip = n_real, dissip
        self._tokens = min(self.SHEAR_BURST, self._tokens + self.SHEAR_SCAN_SHARE)
        if step % every == 0:
            # the shear part only if a shear trigger is pending or fired now: every shear break
            # dissipates (the trigger) or, of a bond in tension, erases the pair (the count)
            do_shear, self._pending = shear or self._pending, False
            return self.scan_bonds(step, tensile=True, shear=do_shear)
        self.n_trig_tensile += tens
        self.n_trig_shear += shear
        if shear or self._pending:
            if self._tokens >= 1.0:
                self._tokens -= 1.0
                self._pending, shear = False, True
            else:
                self.n_deferred += shear and not self._pending
                self._pending = True
                shear = False
        if tens or shear:
            self.n_triggered += 1
            return self.scan_bonds(step, tensile=tens, shear=shear)
        return 0

    def scan_bonds(self, step: int, tensile: bool = True, shear: bool = True) -> int:
        """Find bonds broken since the last scan; write one event each. Returns how many.
        Broken = the bond's interaction is no longer real, or its cohesion broke. With the raw
        reader both are read from memory for every bond (~0.01 us per bond; every
        ``VERIFY_EVERY`` steps also through the API, which wins on a disagreement); else
        through the API: the ``tensile`` check (~0.1 us per bond) and the ``shear`` check
        (~0.2 us per bond) read attributes of the held references with C-level ``map``."""
        self.n_scans += 1
        refs = self._refs
        if not refs:
            return 0
        if self._raw is not None and step % self.VERIFY_EVERY == 0:
            self._compact()
            refs = self._refs
            why = raw_bonds.verify(self._raw, refs, self._phys, self.VERIFY_FIELDS,
                                   self.n_verified)
            self.n_verified += 1
            if why is not None:
                self._fall_back(step, why)
                tensile = shear = True
        if self._raw is not None:  # both kinds at once, exact (and ESyS's check, same walk)
            if self.esys:
                gone, fail = self._raw.scan()
                if len(fail):
                    gone, fail = gone.copy(), fail.copy()
                    why = self._esys_confirm(fail)
                    if why:
                        self._fall_back(step, why)
                        self._esys_check(step)
                        return self.scan_bonds(step)
                    self._esys_break(fail)
                    gone = np.union1d(gone, fail)
            else:
                gone = self._raw.gone()
            if not len(gone):
                return 0
            # a break is written only if the API agrees (~0.5 us per broken bond): a wrong
            # raw read can never invent an event; a missed one shows at the next full check
            wrong = [int(k) for k in gone if not raw_bonds.api_broken(
                refs[k], self._phys[k], int(self._raw.phys_addr[k]))]
            if wrong:
                self._fall_back(step, f"raw reads call {len(wrong)} intact bonds broken "
                                      f"(bond indices {self._idx[wrong[:3]].tolist()})")
                return self.scan_bonds(step)
            keep = np.ones(len(refs), bool)
            keep[gone] = False
        else:
            keep = np.ones(len(refs), bool)
            if tensile:
                keep &= np.fromiter(map(self._is_real, refs), bool, len(refs))
            if shear:
                keep &= ~np.fromiter(map(self._coh_broken, self._phys), bool, len(refs))
            gone = np.flatnonzero(~keep)
            if not len(gone):
                return 0
        # one row per bond in bond order (the scan order is the bonds' memory order)
        gone = gone[np.argsort(self._idx[gone], kind="stable")]
        O = self.O
        for k in gone:
            b = self._idx[k]
            i, j = int(self.bonds[b, 0]), int(self.bonds[b, 1])
            self.active[b] = False
            pi_, pj = O.bodies[i].state.pos, O.bodies[j].state.pos
            d = np.array([pj[0] - pi_[0], pj[1] - pi_[1]])
            dist = float(np.hypot(*d))
            nrm = d / dist if dist > 0 else d
            touching = dist < O.bodies[i].shape.radius + O.bodies[j].shape.radius
            # a pair remade after a tensile break (raw reads only: new phys) broke in tension
            remade = (self._raw is not None and refs[k].isReal
                      and raw_bonds.address(refs[k].phys) != int(self._raw.phys_addr[k]))
            mode = "shear" if (refs[k].isReal and touching and not remade) else "tensile"
            self._evw.writerow(
                [step, i, j, 0.5 * (pi_[0] + pj[0]), 0.5 * (pi_[1] + pj[1]), nrm[0], nrm[1], mode]
            )
        n_gone = len(gone)
        if self._raw is not None:
            # not read again; the lists (O(bonds) to rebuild) are compacted only once a
            # sixteenth of them is retired
            self._raw.retire(gone)
            if self._raw.n_retired > max(256, len(refs) // 16):
                self._compact()
            return n_gone
        self._idx = self._idx[keep]
        self._refs = [r for r, k in zip(refs, keep, strict=True) if k]
        self._phys = [r for r, k in zip(self._phys, keep, strict=True) if k]
        return n_gone

    def _compact(self) -> None:
        """Drop the bonds the raw reader retired (recorded) from the held lists and from the
        reader (before anything reads the lists through the API)."""
        if self._raw is None or not self._raw.n_retired:
            return
        keep = self._raw.inter_addr != -1
        self._idx = self._idx[keep]
        self._raw.keep(keep)
        self._refs = [r for r, k in zip(self._refs, keep, strict=True) if k]
        self._phys = [r for r, k in zip(self._phys, keep, strict=True) if k]

    # -- ESyS failure check (material.bond_model: esys_thesis) --------------------------------
    def _esys_loads(self, idx) -> tuple[np.ndarray, ...]:
        """(fn_t, fs, mb, fn_max, fs_max, mb_max) of the held bonds ``idx``, through the API
        (NaN where not real)."""
        fn_t, fs, mb, fn_max, fs_max, kn, kr = raw_bonds.loads(
            raw_bonds.api_fields(self._refs, self._phys, idx))
        return fn_t, fs, mb, fn_max, fs_max, bonds.esys_bending_strength(fn_max, kn, kr)

    def _esys_confirm(self, fail) -> str | None:
        """None if the API agrees that every bond in ``fail`` (raw scan) fails the criterion:
        a wrong raw read can never break a bond."""
        loads = self._esys_loads(fail)
        wrong = [int(k) for j, k in enumerate(fail)
                 if not esys_breaks(*(float(v[j]) for v in loads))]
        if wrong:
            return (f"raw reads call {len(wrong)} bonds failing that the API does not "
                    f"(bond indices {self._idx[wrong[:3]].tolist()})")
        return None

    def _esys_break(self, ks) -> None:
        """YADE's own breaking state on the held bonds ``ks`` (:func:`bonds.set_breaking_state`);
        the scan that follows records them (mode from the geometry, as every break)."""
        for k in ks:
            bonds.set_breaking_state(self._phys[int(k)])
        self.n_esys_breaks += len(ks)

    def _esys_check(self, step: int) -> int:
        """ESyS's criterion on every intact bond, with the loads YADE computed in the step just
        done; breaks the failing ones. From memory (confirmed by the API) or, on the API path,
        through the API (every bond's loads: slow, ~us per bond). Returns how many broke."""
        if self._raw is not None:
            _, fail = self._raw.scan()
            fail = fail.copy()
            why = self._esys_confirm(fail) if len(fail) else None
            if why is None:
                self._esys_break(fail)
                return len(fail)
            self._fall_back(step, why)
        n = len(self._refs)
        coh = np.fromiter(map(_COH_BROKEN, self._phys), bool, n)
        fn_t, fs, mb, fn_max, fs_max, mb_max = self._esys_loads(None)
        out = np.empty(n, np.int64)
        m = esys_failing(fn_t, fs, mb, fn_max, fs_max, mb_max, out)
        fail = [int(k) for k in out[:m] if not coh[k]]  # YADE broke the others itself
        self._esys_break(fail)
        return len(fail)

    # -- time series -----------------------------------------------------------------------
    def record(self, step: int) -> dict:
        O = self.O
        row = {"step": step, "time": O.time - self.time0}
        for name, (bid, axis, face, *flags) in self.walls.items():
            row[f"{name}_pos"] = O.bodies[bid].state.pos[axis] + face
            if not self.stepped:
                row[f"{name}_force"] = 0.0
                continue
            f = O.forces.f(bid)[axis]
            if flags and flags[0]:
                # a force wall (4th entry true): O.forces.f includes the wall's own permanent
                # force; record the contact force only. (permF of a body that never had one
                # segfaults in YADE 2023.02a, so only force walls are asked.)
                f -= O.forces.permF(bid)[axis]
            row[f"{name}_force"] = f
        for name, ids in self.rows.items():  # boundary rows: sum of their contact forces
            fx = fy = 0.0
            for i in ids if self.stepped else ():
                f = O.forces.f(i)
                fx += f[0]
                fy += f[1]
            row[f"{name}_fx"], row[f"{name}_fy"] = fx, fy
        row["kinetic_energy"] = self.kinetic_energy()
        row["n_bonds"] = int(self.active.sum())
        row["n_broken"] = int(len(self.active) - self.active.sum())
        self._tsw.writerow([row[c] for c in self.ts_cols])
        return row

    def kinetic_energy(self) -> float:
        """YADE's kinetic energy of its bodies plus the external discs'."""
        from yade import utils

        e = utils.kineticEnergy()
        return e + self.external.kinetic_energy() if self.external is not None else e

    def state(self) -> np.ndarray:
        """(M, 13) pos, vel, angVel, ori(x, y, z, w) of the particles (one bulk read of the
        YADE discs, the external ones from their stepper), in particle_ids order."""
        m = len(self.ids)
        if self.external is None:
            return np.fromiter(self.sub.getStateValuesFromIds(self.ids), float,
                               13 * m).reshape(m, 13)
        out = np.empty((m, 13))
        my = len(self.yade_ids)
        if my:
            out[self._yade_rows] = np.fromiter(self.sub.getStateValuesFromIds(self.yade_ids),
                                               float, 13 * my).reshape(my, 13)
        self.external.fill_state(self._ext_state)
        out[self._ext_rows] = self._ext_state
        return out

    def snapshot(self, step: int) -> Path:
        st = self.state()
        path = self.snap_dir / f"snap_{step:09d}.npz"
        np.savez_compressed(
            path,
            step=step,
            time=self.O.time - self.time0,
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
