"""Run one scene variant headless inside YADE (module mode: no network servers).

Usage: python scenes/run_scene.py --spec SPEC.json --packing PACKING.npz --out RUN_DIR
       [--threads N] [--state FIRST_STAGE/snapshots/final_state.yade.gz]

Exit codes: 0 reached the target step (or was already complete); 2 bad input; 3 diverged (a
guard fired); 4 step or wall-time budget exceeded; 1 any other exception. On failure the partial
outputs stay in RUN_DIR/work/ and RUN_DIR/FAILED.json names the cause. With ``run.keep_stopped``
a guard's stop is the run's result instead (exit 0, meta.json ``status: stopped`` and
``stop_cause``, the files up to the stop and a snapshot of the stop step): for scenes whose
instability is itself what a study reports (a claim not reproduced because its runs stop).

Two stages: a spec with ``continue_from`` starts from the first stage's final state
(``--state RUN1/snapshots/final_state.yade.gz``, written by a run with ``run.save_state``):
``O.load`` of it, the family's ``continue_state`` for the new boundaries, then this spec's
controllers and hooks; steps and times of the run files count from the stage's start.

Resume: checkpoints are written every ``run.checkpoint_every`` steps to RUN_DIR/work/checkpoints;
a re-run loads the latest one instead of starting over. A run whose meta.json says ``completed``
(or ``stopped``) for the same spec is not recomputed.
"""

from __future__ import annotations

import argparse
import hashlib
import json
import math
import os
import shutil
import subprocess
import sys
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
if str(ROOT) not in sys.path:
    sys.path.insert(0, str(ROOT))

from scenes.runner import Refused, StepLoop  # noqa: E402


class Diverged(RuntimeError):
    """A guard fired: NaN, kinetic-energy blow-up or a particle outside the domain."""


class BudgetExceeded(RuntimeError):
    """The run would exceed its step or wall-time budget."""


def spec_hash(spec: dict) -> str:
    return hashlib.sha256(json.dumps(spec, sort_keys=True).encode()).hexdigest()[:16]


def git_commit() -> str:
    try:
        return subprocess.run(["git", "-C", str(ROOT), "rev-parse", "HEAD"], capture_output=True,
                              text=True, timeout=10).stdout.strip() or "unknown"
    except Exception:  # noqa: BLE001 - metadata only
        return "unknown"


def write_json(path: Path, obj) -> None:
    tmp = path.with_suffix(path.suffix + ".tmp")
    tmp.write_text(json.dumps(obj, indent=1, default=float))
    os.replace(tmp, path)  # atomic: a kill never leaves half a file


class Progress:
    """Prints step, percent, steps/s and ETA at most every ``period`` seconds."""

    def __init__(self, target: int, start: int, period: float):
        self.target, self.start, self.period = target, start, period
        self.t0 = self.last = time.time()

    def __call__(self, step: int, force: bool = False) -> None:
        now = time.time()
        if not force and now - self.last < self.period:
            return
        self.last = now
        rate = (step - self.start) / max(now - self.t0, 1e-9)
        eta = (self.target - step) / rate if rate > 0 else float("inf")
        print(f"[progress] step {step}/{self.target} ({100.0 * step / self.target:.1f} %) "
              f"{rate:.0f} steps/s ETA {eta:.0f} s", flush=True)


def guards_clear(rec, info, guards) -> bool:
    """Cheap sufficient test that no guard can fire, from two C++ reductions (~1.2 ms for 20k
    discs instead of ~10 ms for the bulk state read): the total kinetic energy is finite and
    below 1/2 m_min max_speed^2 (a particle faster than max_speed alone carries more), and the
    sphere centres' bounding box is finite and inside the domain. Non-finite velocities make
    the energy non-finite; positions only become non-finite through them."""
    from yade import utils

    ext = rec.external  # discs stepped outside YADE (their own reductions)
    if getattr(rec, "_guard_m_min", None) is None:
        O = rec.O
        rec._guard_m_min = min([O.bodies[i].state.mass for i in rec.yade_ids]
                               + ([float(ext.masses.min())] if ext is not None and
                                  len(ext.masses) else []))
    e = rec.kinetic_energy()
    if not (math.isfinite(e) and e < 0.5 * rec._guard_m_min * guards["max_speed"] ** 2):
        return False
    lo, hi = utils.aabbExtrema(0.0, True)
    x0, x1, y0, y1 = info["domain"]
    box = (lo[0], lo[1], hi[0], hi[1])
    eb = ext.bounds() if ext is not None else None
    if eb is not None:
        box = (min(box[0], eb[0]), min(box[1], eb[1]), max(box[2], eb[2]), max(box[3], eb[3]))
    return all(map(math.isfinite, box)) and x0 <= lo[0] and hi[0] <= x1 and y0 <= lo[1] \
        and hi[1] <= y1


def _no_gravity(O) -> bool:
    """True if no NewtonIntegrator of the scene applies gravity."""
    return all(sum(g * g for g in e.gravity) == 0.0 for e in O.engines
               if type(e).__name__ == "NewtonIntegrator")


def _partners(O, pid: int) -> set:
    """Ids of the bodies in real interactions with ``pid`` (walls included; none for a disc
    stepped outside YADE)."""
    if O.bodies[pid] is None:
        return set()
    return {i.id2 if i.id1 == pid else i.id1 for i in O.interactions.withBody(pid)}


def check_guards(rec, info, guards, step: int) -> None:
    """Raise Diverged naming the cause, the step and a particle id. The exact per-particle
    check runs only when :func:`guards_clear` cannot rule a failure out."""
    if guards_clear(rec, info, guards):
        return
    st = rec.state()
    pos, vel = st[:, 0:3], st[:, 3:6]
    bad = ~np.isfinite(st).all(axis=1)
    if bad.any():
        k = int(np.flatnonzero(bad)[0])
        raise Diverged(f"non-finite state at step {step}, particle id {rec.ids[k]}")
    x0, x1, y0, y1 = info["domain"]
    lo_x, hi_x, lo_y, hi_y = pos[:, 0] < x0, pos[:, 0] > x1, pos[:, 1] < y0, pos[:, 1] > y1
    out = lo_x | hi_x | lo_y | hi_y
    speed = np.sqrt((vel**2).sum(axis=1))
    if out.any():
        # a fragment thrown off a free surface (e.g. the sides of an unconfined sample) is
        # physics, not divergence: outside the domain, slower than max_speed, moving outwards
        # across every face it is beyond, touching nothing but other such particles, and no
        # gravity: it moves on a straight line away and never touches the sample again. It is
        # recorded (rec.ejected -> meta.json) and left alone; anything else there diverged.
        away = ((~lo_x | (vel[:, 0] < 0)) & (~hi_x | (vel[:, 0] > 0))
                & (~lo_y | (vel[:, 1] < 0)) & (~hi_y | (vel[:, 1] > 0)))
        leaving = out & away & (speed <= guards["max_speed"]) & _no_gravity(rec.O)
        gone = {rec.ids[k] for k in np.flatnonzero(leaving)}
        for k in np.flatnonzero(out):
            pid = rec.ids[k]
            if pid in rec.ejected:
                continue
            why = "" if pid in gone else f", velocity {vel[k, :2].tolist()}"
            if pid in gone and not _partners(rec.O, pid) <= gone:
                why = f", touching {sorted(_partners(rec.O, pid) - gone)[:3]}"
            if why:
                raise Diverged(f"particle id {pid} left the domain {info['domain']} at step "
                               f"{step} (position {pos[k, :2].tolist()}{why})")
            rec.ejected[pid] = step
            print(f"[run] step {step}: particle id {pid} thrown off the sample (position "
                  f"{pos[k, :2].tolist()}, speed {speed[k]:.3g}): recorded as ejected",
                  flush=True)
    k = int(np.argmax(speed))
    if speed[k] > guards["max_speed"]:
        raise Diverged(f"kinetic blow-up at step {step}: particle id {rec.ids[k]} speed "
                       f"{speed[k]:.3g} > guards.max_speed {guards['max_speed']}")


def latest_checkpoint(ckdir: Path):
    cks = sorted(ckdir.glob("ckpt_*.yade.gz"))
    for ck in reversed(cks):
        side = ck.with_name(ck.name.replace(".yade.gz", ".json"))
        if side.exists():  # the sidecar is written last: a checkpoint without it is incomplete
            return ck, json.loads(side.read_text())
    return None, None


def external_discs(stepper):
    """The stepper when it steps discs outside YADE (the recorder reads them from it)."""
    return stepper if stepper is not None and hasattr(stepper, "fill_state") else None


def in_yade(stepper):
    """Context in which every disc is a YADE body (for ``O.save``: checkpoints, final states)."""
    import contextlib

    ext = external_discs(stepper)
    return ext.in_yade() if ext is not None else contextlib.nullcontext()


STATE = "final_state"  # a first stage's final state: snapshots/final_state.yade.gz + .json


def load_state(O, state_path: Path, spec: dict) -> dict:
    """Load a first stage's final state (``O.load`` of ``final_state.yade.gz``: bodies, bonds
    with their current forces and moments, contacts with their shear history, wall states,
    engines, step, time) for the continued stage ``spec``; returns its sidecar. Refused when
    the two stages' material or time step differ (they cannot change on a loaded scene)."""
    from yade_scripts.timestep import scene_dt

    side_path = Path(str(state_path).replace(".yade.gz", ".json"))
    if not Path(state_path).exists() or not side_path.exists():
        raise Refused(f"continue_from: no complete final state at {state_path} (the first "
                      "stage needs run.save_state: true)")
    side = json.loads(side_path.read_text())
    first = side["spec"]
    if first["material"] != spec["material"]:
        raise Refused(f"continue_from: material differs from the first stage's "
                      f"({first['scene']}/{first['variant']}): it cannot change on a loaded "
                      "scene")
    O.load(str(state_path))
    dt = scene_dt(spec)
    if abs(O.dt - dt) > 1e-12 * dt:
        raise Refused(f"continue_from: dt {dt:g} differs from the first stage's {O.dt:g}")
    return side


def save_state(O, snap_dir: Path, spec: dict, info: dict, rec, step: int) -> None:
    """The final state of a first stage, into its snapshots: ``O.save`` and a sidecar (spec,
    info, the recorder's bond list with their states, ejected particles) written last."""
    O.save(str(snap_dir / f"{STATE}.yade.gz"))
    write_json(snap_dir / f"{STATE}.json", {
        "step": step, "iter": int(O.iter), "time": float(O.time), "spec": spec,
        "spec_hash": spec_hash(spec), "info": info, "bonds": rec.bonds.tolist(),
        "active": rec.active.tolist(), "ejected": rec.ejected})


def run(spec: dict, packing_path: Path, out: Path, threads: int,
        state_path: Path | None = None) -> dict:
    from yade_scripts.yade_env import import_yade

    # numba's OpenMP pool, once launched, sets libgomp's thread count to NUMBA_NUM_THREADS
    # (default: the cores) for the whole process; YADE's parallel loops then run with more
    # threads than its force container was made for (OMP_NUM_THREADS at import) and crashed
    # in ForceContainer::addForce (gdb, a coupled scene with DEM contacts, issue 14). Same
    # count on both sides, before numba is imported.
    os.environ.setdefault("NUMBA_NUM_THREADS", str(threads))
    yade = import_yade(threads=threads, pypi_vtk=False)
    import numba
    from yade import O

    from scenes.registry import family
    from yade_scripts.recorder import Recorder

    fam = family(spec["family"])
    r = spec["run"]
    target = int(r["steps"])
    work = out / "work"
    ckdir = work / "checkpoints"
    ckdir.mkdir(parents=True, exist_ok=True)
    t_start = time.time()

    ck, side = latest_checkpoint(ckdir)
    if ck is not None and side.get("spec_hash") != spec_hash(spec):
        print(f"[run] checkpoint {ck.name} is for another spec: starting over", flush=True)
        shutil.rmtree(ckdir)
        ckdir.mkdir()
        ck = side = None
    continued = None  # a second stage: the first stage's final-state sidecar
    if ck is not None:
        O.load(str(ck))
        info = side["info"]
        resume_step = O.iter - int(info.get("step0", 0))
        print(f"[run] resuming from {ck.name} at step {resume_step}", flush=True)
    else:
        if spec.get("continue_from"):
            if state_path is None:
                raise Refused("continue_from: the run needs --state (the first stage's "
                              f"snapshots/{STATE}.yade.gz)")
            if fam.continue_state is None:
                raise Refused(f"continue_from: family {fam.name} cannot continue a run")
            continued = load_state(O, state_path, spec)
            # the first stage's engines without its VTK writer (this stage adds its own)
            O.engines = [e for e in O.engines if type(e).__name__ != "VTKRecorder"]
            info = fam.continue_state(spec, O, continued["info"])
            # kept in the info (checkpoints): a resumed second stage still names its first
            info["continued_from"] = {
                "scene": continued["spec"]["scene"], "variant": continued["spec"]["variant"],
                "spec_hash": continued["spec_hash"], "step": continued["step"],
                "yade_step0": info["step0"], "time0": info["time0"]}
            print(f"[run] continuing {continued['spec']['scene']}/"
                  f"{continued['spec']['variant']} from its step {continued['step']} "
                  f"(YADE step {O.iter})", flush=True)
        else:
            packing = dict(np.load(packing_path)) if packing_path else {}
            info = fam.build(spec, O, packing)
        if r["vtk_every"]:
            from yade.wrapper import VTKRecorder

            (out / "vtk").mkdir(exist_ok=True)
            # YADE's own writer (Debian VTK): .vtu files that ParaView opens. Its "intr"
            # recorder segfaulted in vtkXMLWriter::WriteCellDataAppendedData (gdb, YADE
            # 2023.02a) depending on the environment: bonds go to the .npz snapshots instead.
            O.engines = O.engines + [VTKRecorder(fileName=str(out / "vtk" / "scene-"),
                                                 recorders=["spheres", "boxes"],
                                                 iterPeriod=int(r["vtk_every"]))]
        resume_step = None
    ctrls = fam.attach(spec, info)
    hooks = fam.hooks(spec, info, O) if fam.hooks else []
    stepper = fam.stepper(spec, info, O) if fam.stepper else None
    if stepper is not None and ck is not None:
        stepper.load(ck.with_name(ck.name.replace(".yade.gz", ".npz")), O)
    held = side or continued  # the bond list and its states: a checkpoint's or a first stage's
    rec = Recorder(O, out, {k: tuple(v) for k, v in info["walls"].items()}, info["particle_ids"],
                   np.array(info["tags"]),
                   np.array(held["bonds"]).reshape(-1, 2) if held else None,
                   rows=info.get("rows"), external=external_discs(stepper))
    rec.time0 = float(info.get("time0", 0.0))
    if held:
        rec.active[:] = np.array(held["active"], dtype=bool)
        rec.ejected = {int(k): int(v) for k, v in held.get("ejected", {}).items()}
        rec.rebind(O)
    rec.open(resume_step)
    if stepper is not None and hasattr(stepper, "attach_recorder"):
        # a stepper with its own records (the DEM-type coupled scenes: fluid.csv and fluid
        # snapshots next to the recorder's files)
        stepper.attach_recorder(rec, resume_step)
    # the step budget also bounds the wall time: refuse a run that cannot finish in time
    if target > r["max_steps"]:
        raise BudgetExceeded(f"run.steps = {target} exceeds run.max_steps = {r['max_steps']}")

    loop = StepLoop(O, spec, info, ctrls, hooks, stepper, rec, target, check_guards)
    prog = Progress(target, loop.stage_step, r["progress_seconds"])
    ck_every = r["checkpoint_every"]
    if continued is not None:
        loop.check_dt()  # the bonds exist: the time step is checked before the first step
    if loop.stage_step == 0:
        rec.record(0)
        rec.snapshot(0)
    stop_cause = None  # a guard's cause, when run.keep_stopped makes a stopped run a result
    try:
        while loop.stage_step < target:
            try:
                step = loop.step()
            except Exception as exc:
                if not (r.get("keep_stopped") and (isinstance(exc, Diverged)
                                                   or getattr(exc, "diverged", False))):
                    raise
                stop_cause = f"{type(exc).__name__}: {exc}"
                print(f"[run] STOPPED at step {loop.stage_step} ({stop_cause}); kept as the "
                      "run's result (run.keep_stopped)", flush=True)
                rec.snapshot(loop.stage_step)
                break
            if ck_every and step % ck_every == 0 and step < target:
                rec.flush()
                name = f"ckpt_{step:09d}"
                with in_yade(stepper):
                    O.save(str(ckdir / f"{name}.yade.gz"))
                if stepper is not None:
                    stepper.save(ckdir / f"{name}.npz")
                write_json(ckdir / f"{name}.json", {
                    "step": step, "spec_hash": spec_hash(spec), "info": info,
                    "bonds": rec.bonds.tolist(), "active": rec.active.tolist(),
                    "ejected": rec.ejected,
                })
                per_ck = 3 if stepper is not None else 2
                for old in sorted(ckdir.glob("ckpt_*"))[:-per_ck * r["keep_checkpoints"]]:
                    old.unlink()
                # continue from the file just written, exactly as a resumed run does: loading
                # rebuilds the collider and the interaction order, and without this reload a
                # resumed run drifted from an uninterrupted one by 1e-3 (bond breaks amplify
                # round-off). With it, both follow the same arithmetic.
                O.load(str(ckdir / f"{name}.yade.gz"))
                loop.rebind()
                if stepper is not None:
                    stepper.load(ckdir / f"{name}.npz", O)
            if time.time() - t_start > r["max_wall_s"]:
                raise BudgetExceeded(f"wall time {time.time() - t_start:.0f} s > run.max_wall_s "
                                     f"{r['max_wall_s']} at step {step}")
            prog(step)
    finally:
        rec.flush()
        rec.close()
    prog(loop.stage_step, force=True)
    if loop.stage_step != target and stop_cause is None:
        raise RuntimeError(f"stopped at step {loop.stage_step}, target {target}")
    if r.get("save_state") and stop_cause is None:
        with in_yade(stepper):
            save_state(O, work / "snapshots", spec, info, rec, target)
    wall = time.time() - t_start
    return {
        "status": "completed" if stop_cause is None else "stopped",
        # why and where a kept run stopped (run.keep_stopped); None for a completed run
        "stop_cause": stop_cause,
        "steps": int(loop.stage_step),
        "target_steps": target,
        "resumed_from": resume_step,
        "wall_s": wall,
        "particle_steps_per_s": (len(rec.ids) * (loop.stage_step - (resume_step or 0))
                                 / max(wall, 1e-9)),
        "n_particles": len(rec.ids),
        "dt": O.dt,
        "critical_dt": loop.critical_dt,
        "versions": {"yade": yade.version, "numba": numba.__version__,
                     "numpy": np.__version__, "python": sys.version.split()[0]},
        "threads": threads,
        "hook_seconds": {type(h).__name__: getattr(h, "seconds", None) for h in hooks},
        "bond_scans": {"scans": rec.n_scans, "triggered": rec.n_triggered,
                       "tensile_trigger": rec.n_trig_tensile, "shear_trigger": rec.n_trig_shear,
                       "shear_deferred": rec.n_deferred,
                       # "raw": exact per-step memory reads; else why the API path was used
                       "reader": rec.raw_reason, "raw_verified": rec.n_verified},
        # particles thrown off the sample (guards): id -> step it was found outside the domain
        "ejected": {str(k): v for k, v in sorted(rec.ejected.items())},
        **(stepper.meta() if stepper is not None else {}),
        **({"continued_from": info["continued_from"]} if info.get("continued_from") else {}),
    }


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--spec", required=True, type=Path)
    ap.add_argument("--packing", type=Path, default=None, help="omitted by packing-free scenes")
    ap.add_argument("--state", type=Path, default=None,
                    help="continue_from: the first stage's snapshots/final_state.yade.gz")
    ap.add_argument("--out", required=True, type=Path)
    ap.add_argument("--threads", type=int, default=1)
    ap.add_argument("--probe", action="store_true",
                    help="a stability probe: a failure is an outcome, not an error; always exit "
                         "0 after writing outcome.json and outcome_timeseries.csv")
    a = ap.parse_args(argv)
    if not a.probe:
        return execute(a)
    try:
        code = execute(a)
    except Exception:  # noqa: BLE001 - an error is one of the outcomes a probe records
        code = 1
    write_outcome(a.out, code)
    return 0


OUTCOMES = {0: "stable", 2: "refused", 3: "diverged", 4: "budget"}


def write_outcome(out: Path, code: int) -> None:
    """``outcome.json`` (exit code, outcome, cause, dt and critical step, bonds broken, largest
    kinetic energy, wall time) and ``outcome_timeseries.csv`` (the run's time series, partial
    if it failed, header only if it never started) of a probe run."""
    done = out / "timeseries.csv" if code == 0 else out / "work" / "timeseries.csv"
    rows = done.read_text() if done.exists() else ""
    (out / "outcome_timeseries.csv").write_text(rows)
    meta = json.loads((out / "meta.json").read_text()) if code == 0 else {}
    failed = out / "FAILED.json"
    cause = json.loads(failed.read_text())["cause"] if code and failed.exists() else ""
    n_broken = ke_max = None
    if rows.count("\n") > 1 and code != 2:  # a refused run never stepped: nothing to report
        import pandas as pd

        ts = pd.read_csv(done)
        n_broken, ke_max = int(ts["n_broken"].iloc[-1]), float(ts["kinetic_energy"].max())
    write_json(out / "outcome.json", {
        "exit_code": code, "outcome": OUTCOMES.get(code, "failed"), "cause": cause,
        "dt": meta.get("dt"), "critical_dt": meta.get("critical_dt"), "n_broken": n_broken,
        "kinetic_energy_max": ke_max, "wall_s": meta.get("wall_s"),
        "steps": meta.get("steps"), "meta": meta})


def execute(a) -> int:
    """One run (the runner's exit codes, see the module docstring)."""
    spec = json.loads(a.spec.read_text())
    out = a.out
    out.mkdir(parents=True, exist_ok=True)
    meta_path = out / "meta.json"
    if meta_path.exists():
        old = json.loads(meta_path.read_text())
        if (old.get("status") in ("completed", "stopped")
                and old.get("spec_hash") == spec_hash(spec)):
            print(f"[run] {out} already {old['status']}: not recomputed", flush=True)
            return 0
    base = {"spec": spec, "spec_hash": spec_hash(spec), "seed": spec.get("seed"),
            "git_commit": git_commit(), "started": time.strftime("%Y-%m-%dT%H:%M:%S%z")}
    (out / "FAILED.json").unlink(missing_ok=True)
    try:
        result = run(spec, a.packing, out, a.threads, getattr(a, "state", None))
    except Exception as exc:  # noqa: BLE001 - every failure is reported with its cause
        code = (3 if isinstance(exc, Diverged) or getattr(exc, "diverged", False)
                else 4 if isinstance(exc, BudgetExceeded)
                else 2 if isinstance(exc, Refused) or getattr(exc, "refused", False) else 1)
        cause = f"{type(exc).__name__}: {exc}"
        print(f"[run] FAILED ({cause}); partial outputs kept in {out / 'work'}", flush=True)
        write_json(out / "FAILED.json", {**base, "status": "failed", "exit_code": code,
                                         "cause": cause})
        if code == 1:
            raise
        return code
    work = out / "work"
    for name in ("timeseries.csv", "events.csv", "fluid.csv"):
        if name == "fluid.csv" and not (work / name).exists():
            continue  # only the coupled scenes with a stepper recorder write it
        os.replace(work / name, out / name)
    shutil.rmtree(out / "snapshots", ignore_errors=True)
    os.replace(work / "snapshots", out / "snapshots")
    if not math.isfinite(result["wall_s"]):
        return 1
    write_json(meta_path, {**base, **result, "exit_code": 0})
    shutil.rmtree(work / "checkpoints", ignore_errors=True)
    print(f"[run] {result['status']} {result['steps']} steps in {result['wall_s']:.1f} s",
          flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
