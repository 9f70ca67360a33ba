"""Small YADE scenes run both ways, for tests/test_matrix_stepper.py: every disc in YADE with
the matrix forces from the YADE-side hook (``yade_scripts.hooks.ViscousMatrixHook``, the path
of ``matrix.stepper: yade_hook``), and the matrix discs stepped outside YADE
(``coupling.matrix_band.MatrixStepper``, ``matrix.stepper: numba``). Each case steps the same
scene from the same start both ways and returns the largest differences of the forces and of
the motion, relative to their scales.

``python tests/matrix_cases.py CASE [damping]`` prints one JSON line (YADE's O is a process
singleton: one case per process).
"""

from __future__ import annotations

import json
import math
import sys
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from yade_scripts.yade_env import import_yade  # noqa: E402

import_yade(threads=1, pypi_vtk=False)
from yade import O, Quaternion, utils  # noqa: E402

from coupling.matrix_band import MatrixStepper  # noqa: E402
from yade_scripts import controllers as ctl  # noqa: E402
from yade_scripts import engines as eng  # noqa: E402
from yade_scripts import hooks as hk  # noqa: E402
from yade_scripts import materials as mat  # noqa: E402

K, ALPHA = 1.0, 0.1


def _disc(x, y, r, material, mask, vel=(0.0, 0.0), density=1.0):
    b = utils.sphere((x, y, 0.0), r, material=material)
    b.state.blockedDOFs = "zXY"
    mat.set_disc_mass(b, density)
    b.groupMask = mask
    b.state.vel = (vel[0], vel[1], 0.0)
    return O.bodies.append(b)


def _forces(ids):
    return np.array([[O.forces.f(i)[0], O.forces.f(i)[1]] for i in ids]).reshape(-1, 2)


def _states(ids):
    out = []
    for i in ids:
        st = O.bodies[i].state
        out.append([st.pos[0], st.pos[1], st.vel[0], st.vel[1]])
    return np.array(out).reshape(-1, 4)


def _run(build, steps: int, damping: float, double=None, raw: bool = True):
    """Build the scene twice and step it both ways. ``build()`` returns (own, band, walls,
    controllers); returns per path the forces on own discs, band discs and walls and the
    states of every disc and wall, one row per step."""
    out = {}
    for path in ("hook", "numba"):
        O.reset()
        own, band, walls, ctrls = build()
        for e in O.engines:
            if type(e).__name__ == "NewtonIntegrator":
                e.damping = damping
        ids = own + band
        dbl = np.zeros(len(ids), bool) if double is None else np.asarray(double, bool)
        hook = stepper = None
        if path == "hook":
            hook = hk.ViscousMatrixHook(O, ids, K, ALPHA, 1.0, double=dbl)
        else:
            stepper = MatrixStepper(O, own, band, walls, K, ALPHA, 1.0, double=dbl,
                                    skin=0.02, raw=raw)
        f_own, f_band, f_wall, st, st_w = [], [], [], [], []
        for k in range(steps):
            for c in ctrls:
                c.apply(O, k)
            if hook is not None:
                hook.apply(O, k)
                O.step()
                f_own.append(_forces(own))
                st.append(_states(ids))
            else:
                stepper.step()
                rows = stepper.rows_of(own)  # the stepper keeps its rows in its own order
                f_own.append(stepper.force[rows].copy())
                mine = np.hstack([stepper.pos, stepper.vel])[rows]
                st.append(np.vstack([mine, _states(band)]) if band else mine)
            fb = _forces(band)
            if stepper is not None and len(stepper.kicked_rows()):
                # kicked discs get their pair force as a velocity kick, not in O.forces
                kicked = [stepper.band_ids[k] for k in stepper.kicked_rows()]
                where = [band.index(i) for i in kicked]
                fb[where] += stepper.force[stepper.rows_of(kicked)]
            f_band.append(fb)
            f_wall.append(_forces(walls))
            st_w.append(_states(walls))
        out[path] = {"f_own": np.array(f_own), "f_band": np.array(f_band),
                     "f_wall": np.array(f_wall), "state": np.array(st),
                     "wall_state": np.array(st_w),
                     "stepper": stepper.meta() if stepper is not None else None,
                     "yade_interactions": sum(1 for i in O.interactions if i.isReal),
                     "bonds": sum(1 for i in O.interactions if i.isReal and not getattr(
                         i.phys, "cohesionBroken", True))}
    return out


def _compare(out) -> dict:
    h, n = out["hook"], out["numba"]
    res = {}
    for key in ("f_own", "f_band", "f_wall", "state", "wall_state"):
        a, b = h[key], n[key]
        scale = float(np.abs(a).max()) if a.size else 0.0
        res[key] = {"max_abs_diff": float(np.abs(a - b).max()) if a.size else 0.0,
                    "scale": scale}
    res["meta"] = n["stepper"]
    res["bonds"] = [h["bonds"], n["bonds"]]
    res["moved"] = float(np.abs(h["state"][-1, :, 0:2] - h["state"][0, :, 0:2]).max())
    # steps in which each wall carried a contact force, and how far each wall moved
    res["wall_contact_steps"] = (np.abs(h["f_wall"]).max(axis=2) > 0).sum(axis=0).tolist()
    res["wall_moved"] = (np.abs(h["wall_state"][-1, :, 0:2] - h["wall_state"][0, :, 0:2])
                         .max(axis=1).tolist() if h["wall_state"].size else [])
    return res


def case_pair(damping: float = 0.0):
    """Two overlapping matrix discs with relative velocity (elastic + dashpot), no walls:
    forces and motion both ways (``damping``: NewtonIntegrator's, applied to the total force
    of the matrix discs)."""

    def build():
        m = mat.matrix_material(O, 1.0)
        a = _disc(0.0, 0.0, 0.5, m, eng.MATRIX_MASK, (0.1, 0.05))
        b = _disc(0.6, 0.35, 0.3, m, eng.MATRIX_MASK, (-0.02, 0.03))
        O.engines = eng.matrix_engines()
        O.dt = 0.02
        return [a, b], [], [], []

    return _compare(_run(build, 400, damping))


def case_wall(damping: float = 0.0):
    """One matrix disc between a fixed box turned by 20 degrees and a force-controlled wall
    (free along y, pushed down by a permanent force like ``ForceWall``) that it hits: the
    disc's contact forces, its motion, the walls' forces and the force wall's motion."""

    def build():
        m = mat.matrix_material(O, 1.0)
        wm = mat.wall_material(O, 1.0)
        a = _disc(0.0, 0.0, 0.5, m, eng.MATRIX_MASK, (0.05, 0.02))
        tilted = ctl.make_wall(O, (1.0, -0.3, 0.0), (0.5, 2.0, 2.0), wm, dynamic=False, axis=0)
        O.bodies[tilted].state.ori = Quaternion((0.0, 0.0, 1.0), math.radians(20.0))
        top = ctl.make_wall(O, (0.0, 1.0, 0.0), (3.0, 0.5, 2.0), wm, dynamic=True, axis=1,
                            mass=2.0)
        O.engines = eng.matrix_engines()
        O.dt = 0.02
        push = ctl.ForceWall("top", top, 1, -1.0, 0.02)
        return [a], [], [tilted, top], [push]

    return _compare(_run(build, 600, damping))


def case_band(damping: float = 0.0, raw: float = 1.0):
    """The interface: two matrix discs (stepped outside YADE) and three bonded layer discs (in
    YADE: bonds, their own integration) with matrix-layer pairs across the band and
    layer-layer pairs doubled, all with relative velocities: the forces on both sides of the
    band and the motion of every disc."""

    def build():
        m = mat.matrix_material(O, 1.0)
        lm = mat.bonded_material(O, 1.0, 0.3, 1.0, 0.05, 0.6, label="layer")
        lay = [_disc(0.0, 0.0, 0.5, lm, eng.LAYER_MASK, (0.02, 0.0)),
               _disc(0.98, 0.05, 0.5, lm, eng.LAYER_MASK, (-0.01, 0.01)),
               _disc(0.5, -0.85, 0.5, lm, eng.LAYER_MASK, (0.0, -0.02))]
        own = [_disc(0.45, 0.75, 0.4, m, eng.MATRIX_MASK, (0.01, -0.06)),
               _disc(1.5, -0.7, 0.45, m, eng.MATRIX_MASK, (-0.05, 0.02))]
        O.engines = eng.bonded_engines(1.05, 0.0, avoid_mask=eng.AVOID_MASK, frictional=True)
        O.dt = 0.02
        return own, lay, [], []

    return _compare(_run(build, 400, damping, double=[False, False, True, True, True],
                         raw=bool(raw)))


def case_damping():
    """Three spinning, moving discs (two in contact, one free) under RotationalDamping and
    LinearDamping every 3 steps, stepped twice from the same start: the velocities scaled in
    the bodies' memory (``raw``) and through the bulk API. Returns each path's name, the
    largest difference of every state, and the decay of the free disc's spin and velocity."""
    out = {}
    for raw in (True, False):
        O.reset()
        O.engines = eng.frictional_engines()
        m = mat.matrix_material(O, 1.0e3)
        ids = [_disc(0.0, 0.0, 0.5, m, 0b010, vel=(0.1, 0.0)),
               _disc(0.95, 0.0, 0.5, m, 0b010, vel=(-0.1, 0.05)),
               _disc(5.0, 0.0, 0.5, m, 0b010, vel=(0.2, -0.3))]
        for k, i in enumerate(ids):
            O.bodies[i].state.angVel = (0.0, 0.0, 0.5 + k)
        O.dt = 1.0e-3
        hooks = [hk.RotationalDamping(O, ids, 2.0, every=3, raw=raw),
                 hk.LinearDamping(O, ids, 1.0, every=3, raw=raw)]
        rows = []
        for k in range(60):
            for h in hooks:
                h.apply(O, k)
            O.step()
            rows.append([[*O.bodies[i].state.pos, *O.bodies[i].state.vel,
                          *O.bodies[i].state.angVel] for i in ids])
        out[raw] = {"paths": [h.path for h in hooks], "states": np.array(rows)}
    a, b = out[True]["states"], out[False]["states"]
    free0 = np.array([0.2, -0.3, 2.5])
    return {"paths_raw": out[True]["paths"], "paths_api": out[False]["paths"],
            "max_abs_diff": float(np.abs(a - b).max()), "scale": float(np.abs(a).max()),
            # the free disc after 60 steps (20 applications of exp(-gamma dt 3)): spin, vel
            "free_spin": float(a[-1, 2, 8]), "free_vel": [float(a[-1, 2, 3]), float(a[-1, 2, 4])],
            "free_start": free0.tolist()}


if __name__ == "__main__":
    args = [float(a) for a in sys.argv[2:]]
    res = globals()[f"case_{sys.argv[1]}"](*args)
    print("RESULT " + json.dumps(res, default=float))
