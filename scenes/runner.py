"""The one step loop of every scene: what happens in one time step, in which order.

:class:`StepLoop` is the runner's per-step protocol (scenes/run_scene.py drives it with
checkpoints, wall-time budget and progress); the DEM overhead benchmark and the tests step the
same object, so what they time and test is the runner itself. One step:

1. controllers (``apply(O, step)``: wall velocities and forces for this step);
2. hooks (``apply(O, step)``: the quasi-viscous matrix forces, damping, bond constants);
3. ``O.step()``, or the family's stepper (coupled scenes);
4. after the first step (the bonding step): detection back to touch, the bond constants of the
   family, the recorder's bond list, and the time-step check against the critical estimate;
5. the recorder's bond watch (every bond checked after every step);
6. every ``run.record_every`` steps (and at the target): time series and the guards;
7. every ``run.snapshot_every`` steps (and at the target): a snapshot.

A continued stage (``continue_from``, :func:`scenes.run_scene.run`) starts from a first stage's
final state loaded with ``O.load``: YADE's step counter goes on from the first stage's last step
``info["step0"]``; everything here (controllers, hooks, recorder, snapshots, the target) sees
the stage's own step ``O.iter - step0``, so the new loading ramps from its own step 0 and the
run files count from 0 as a fresh run's do. The bonding step (1) is the first stage's: no
bonding work is repeated.
"""

from __future__ import annotations

import time

import numpy as np


class Refused(ValueError):
    """The scene is refused before it runs (e.g. a time step above the critical one)."""


class StepLoop:
    """One scene in memory, stepped by :meth:`step` (model units; ``O`` is YADE's Omega).

    ``target``: the last step (the record and snapshot at it are forced). ``check_guards``: a
    callable ``(rec, info, guards, step)`` that raises on divergence (scenes/run_scene.py's)."""

    def __init__(self, O, spec: dict, info: dict, ctrls, hooks, stepper, rec, target: int,
                 check_guards):
        r = spec["run"]
        self.O, self.spec, self.info = O, spec, info
        self.ctrls, self.hooks, self.stepper, self.rec = list(ctrls), list(hooks), stepper, rec
        self.target = int(target)
        self.rec_every, self.ev_every = int(r["record_every"]), int(r["events_every"])
        self.snap_every = int(r["snapshot_every"])
        self.check_guards = check_guards
        self.in_step = 0.0  # seconds inside O.step() / the stepper (the rest is ours)
        self.critical_dt = None  # the critical step estimate, known after the bonding step
        self.step0 = int(info.get("step0", 0))  # a continued stage: the first stage's last step
        rec.triggers = bool(r.get("event_triggers", True))

    @property
    def stage_step(self) -> int:
        """Steps of this run so far (``O.iter`` minus a continued stage's ``step0``)."""
        return self.O.iter - self.step0

    def advance(self) -> int:
        """Items 1-3 of the protocol (controllers, hooks, the step itself); returns the new
        step number. :meth:`step` is this plus the work after the step."""
        O = self.O
        step = O.iter - self.step0
        for c in self.ctrls:
            c.apply(O, step)
        for h in self.hooks:
            h.apply(O, step)
        t = time.perf_counter()
        self.stepper.step() if self.stepper is not None else O.step()
        self.in_step += time.perf_counter() - t
        self.rec.stepped = True
        return O.iter - self.step0

    def step(self) -> int:
        """Advance one step through the whole protocol; returns the new step number."""
        rec = self.rec
        step = self.advance()
        if step == 1 and not self.step0:
            self.after_bonding()
        rec.watch(step, self.ev_every)
        if step % self.rec_every == 0 or step == self.target:
            rec.record(step)
            self.check_guards(rec, self.info, self.spec["guards"], step)
        if self.snap_every and (step % self.snap_every == 0 or step == self.target):
            rec.snapshot(step)
        return step

    def after_bonding(self) -> float:
        """After the bonding step: bonds get their constants, the recorder its bond list, and the
        time step is checked (bonds exist only now). Returns the critical step estimate."""
        from yade_scripts import bonds

        O = self.O
        bonds.finish_bonding(O, self.info.get("bond_constants"))
        self.rec.init_bonds()
        return self.check_dt()

    def check_dt(self) -> float:
        """The time step against the critical estimate of the scene as it is (bonds made):
        :class:`Refused` above it. Returns the estimate (also ``critical_dt``)."""
        from yade_scripts import timestep as tstep

        O = self.O
        try:
            crit = tstep.check_time_step(O, self.hooks + ([self.stepper] if self.stepper
                                                          is not None else []))
        except ValueError as exc:
            raise Refused(str(exc)) from None
        print(f"[run] dt = {O.dt:.4g}, critical estimate {crit:.4g} ({O.dt / crit:.2f} of it)",
              flush=True)
        self.critical_dt = crit
        return crit

    def rebind(self) -> None:
        """After ``O.load``: cached Subdomain / O.forces methods of hooks and recorder are
        stale."""
        for h in self.hooks:
            h.rebind(self.O)
        self.rec.rebind(self.O)


def start_in_memory(spec: dict, O, packing: dict, out, target: int | None = None):
    """Build ``spec``'s scene from ``packing`` in ``O`` (fresh), with its controllers, hooks,
    stepper and a recorder writing to ``out``; returns the :class:`StepLoop` (not yet stepped).
    What scenes/run_scene.py does on a fresh start, without checkpoints or run files beyond
    the recorder's: for benchmarks and tests."""
    from pathlib import Path

    from scenes.registry import family
    from scenes.run_scene import check_guards, external_discs
    from yade_scripts.recorder import Recorder

    fam = family(spec["family"])
    O.reset()
    info = fam.build(spec, O, packing)
    ctrls = fam.attach(spec, info)
    hooks = fam.hooks(spec, info, O) if fam.hooks else []
    stepper = fam.stepper(spec, info, O) if fam.stepper else None
    rec = Recorder(O, Path(out), {k: tuple(v) for k, v in info["walls"].items()},
                   info["particle_ids"], np.array(info["tags"]), rows=info.get("rows"),
                   external=external_discs(stepper))
    rec.open(None)
    return StepLoop(O, spec, info, ctrls, hooks, stepper, rec,
                    spec["run"]["steps"] if target is None else target, check_guards)
