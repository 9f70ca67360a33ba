"""Small YADE scenes for the DEM tests, run in a subprocess (YADE's O is a process singleton and
must not share a process with PyPI vtk): ``python tests/dem_cases.py CASE`` prints one JSON line.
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
from yade import O, utils  # noqa: E402

from yade_scripts import bonds  # noqa: E402
from yade_scripts import controllers as ctl  # noqa: E402
from yade_scripts import engines as eng  # noqa: E402
from yade_scripts import hooks as hk  # noqa: E402
from yade_scripts import materials as mat  # noqa: E402


def _disc(x, y, r, material, density=1.0, mask=None):
    b = utils.sphere((x, y, 0.0), r, material=material)
    b.state.blockedDOFs = "zXY"
    mat.set_disc_mass(b, density)
    if mask is not None:
        b.groupMask = mask
    return O.bodies.append(b)


def _state(ids):
    out = []
    for i in ids:
        st = O.bodies[i].state
        out.append([st.pos[0], st.pos[1], st.vel[0], st.vel[1]])
    return np.array(out)


def _xy(i):
    p = O.bodies[i].state.pos
    return np.array([p[0], p[1]])


def _bonded_pair(ra, rb, xb, constants, material_kw=None, **engine_kw):
    """A fresh scene with two bonded discs (radii ra at the origin, rb at x = xb; constants
    E, nu, C, tan phi), bonded by one step, then held (translations blocked, at rest)."""
    E, nu, C, tphi = constants
    O.reset()
    bm = mat.bonded_material(O, E, nu, 1.0, C, tphi, **(material_kw or {}))
    a = _disc(0.0, 0.0, ra, bm)
    b = _disc(xb, 0.0, rb, bm)
    O.engines = eng.bonded_engines(1.1, 0.0, **engine_kw)
    O.dt = 1e-3
    O.step()
    bonds.finish_bonding(O, {"young": E, "poisson": nu, "cohesion": C, "tan_phi": tphi})
    for i in (a, b):
        O.bodies[i].state.blockedDOFs = "xyzXYZ"
        O.bodies[i].state.vel = (0, 0, 0)
    return a, b


def case_dashpot_two():
    """Two overlapping matrix discs: hook force vs the formula, and the force YADE applies."""
    O.reset()
    m = mat.matrix_material(O, 1.0)
    a = _disc(0.0, 0.0, 0.5, m, mask=eng.MATRIX_MASK)
    b = _disc(0.6, 0.35, 0.3, m, mask=eng.MATRIX_MASK)
    O.bodies[a].state.vel = (0.1, 0.05, 0)
    O.bodies[b].state.vel = (-0.02, 0.03, 0)
    O.engines = eng.matrix_engines()
    O.dt = 1e-3
    k, alpha = 1.0, 0.1
    hook = hk.ViscousMatrixHook(O, [a, b], k, alpha, 1.0)
    st0 = _state([a, b])
    dvec = st0[0, :2] - st0[1, :2]
    d = float(np.linalg.norm(dvec))
    s = 0.8
    f_expect = k / s * (s - d) * dvec / d - alpha * s / d * (st0[0, 2:] - st0[1, 2:])
    f_hook = hook.forces()
    hook.apply(O, 0)
    O.step()
    st1 = _state([a, b])
    ma, mb = O.bodies[a].state.mass, O.bodies[b].state.mass
    f_applied = np.array([(st1[0, 2:] - st0[0, 2:]) * ma / O.dt,
                          (st1[1, 2:] - st0[1, 2:]) * mb / O.dt])
    n_yade = sum(1 for i in O.interactions if i.isReal)
    return {"f_expect": f_expect.tolist(), "f_hook": f_hook.tolist(),
            "f_applied": f_applied.tolist(), "n_yade_interactions": n_yade, "d": d}


def case_matrix_cluster():
    """A free cluster of matrix discs with random velocities: momentum conservation, energy
    dissipation, and the hook's cost per disc-step."""
    import time

    from packing.generate import generate

    O.reset()
    m = mat.matrix_material(O, 1.0)
    p = generate(30.0, 30.0, 0.2, 1.0, seed=2, log=lambda *_: None)
    # zero-overlap start: elastic energy 0, so a dissipative model must end with less KE
    ids = [_disc(x, y, r, m, mask=eng.MATRIX_MASK)
           for (x, y), r in zip(p["pos"], p["radius"], strict=True)]
    rng = np.random.default_rng(0)
    for i in ids:
        O.bodies[i].state.vel = (*rng.normal(0, 1e-2, 2), 0.0)
    O.engines = eng.matrix_engines()
    O.dt = 0.04
    hook = hk.ViscousMatrixHook(O, ids, 1.0, 0.1, 1.0)
    mass = np.array([O.bodies[i].state.mass for i in ids])

    def mom_ke():
        v = _state(ids)[:, 2:]
        return (mass[:, None] * v).sum(axis=0), 0.5 * float((mass[:, None] * v * v).sum())

    p0, ke0 = mom_ke()
    n0 = None
    t = time.perf_counter()
    steps = 200
    for k in range(steps):
        hook.apply(O, k)
        O.step()
        if k == 0:
            n0 = hook.n_pairs
    wall = time.perf_counter() - t
    p1, ke1 = mom_ke()
    return {"p0": p0.tolist(), "p1": p1.tolist(), "ke0": ke0, "ke1": ke1,
            "momentum_scale": float(np.sum(mass) * 1e-2), "n_pairs": n0, "n": len(ids),
            "us_per_disc_step_total": wall / steps / len(ids) * 1e6,
            "us_per_disc_step_hook": hook.seconds / steps / len(ids) * 1e6}


def case_brittle_beam():
    """Bond constants after creation, and the tensile strength of one bond pulled apart."""
    O.reset()
    E, nu, C, tphi = 1.0, 0.3, 0.01, 0.6
    bm = mat.bonded_material(O, E, nu, 1.0, C, tphi)
    a = _disc(0.0, 0.0, 0.5, bm)
    b = _disc(0.8, 0.0, 0.3, bm)
    c = _disc(0.0, 0.9, 0.4, bm)
    O.engines = eng.bonded_engines(1.1, 0.0)
    O.dt = 1e-3
    O.step()
    n_set = bonds.finish_bonding(O, {"young": E, "poisson": nu, "cohesion": C, "tan_phi": tphi})
    phys = [i.phys for i in O.interactions if i.isReal]
    consts = [[p.kn, p.ks, p.kr, p.ktw, p.normalAdhesion, p.shearAdhesion] for p in phys]
    # pull b away from a along x at constant slow speed; a fixed, c fixed
    for i in (a, c):
        O.bodies[i].state.blockedDOFs = "xyzXYZ"
        O.bodies[i].state.vel = (0, 0, 0)
    O.bodies[b].state.blockedDOFs = "xyzXYZ"
    O.bodies[b].state.vel = (1e-2, 0, 0)
    fmax = 0.0
    broke_at = None
    for k in range(4000):
        O.step()
        if not O.interactions.has(a, b) or not O.interactions[a, b].isReal or \
                O.interactions[a, b].phys.cohesionBroken:
            broke_at = k
            break
        fmax = max(fmax, -float(O.interactions[a, b].phys.normalForce.dot(
            O.interactions[a, b].geom.normal)))
    return {"n_set": n_set, "consts": consts, "fmax": fmax, "broke_at": broke_at,
            "expect": [math.pi * E, math.pi * E / (2 * (1 + nu)), math.pi * E,
                       math.pi * E / (2 * (1 + nu)), math.pi * C / tphi, math.pi * C],
            "dt": O.dt, "v": 1e-2}


def case_bond_watch():
    """Recorder.watch after every step (cheap triggers, backstop never reached) finds each bond
    break at the step a direct per-bond check finds it: tension (pulled apart) and shear (a disc
    moved sideways while pressed on)."""
    import tempfile
    from pathlib import Path as _P

    from yade_scripts.recorder import Recorder

    out = {}
    for mode, vel in (("tension", (1e-2, 0, 0)), ("shear", (0, 1e-2, 0))):
        O.reset()
        E, nu, C, tphi = 1.0, 0.3, 0.01, 0.6
        bm = mat.bonded_material(O, E, nu, 1.0, C, tphi)
        a = _disc(0.0, 0.0, 0.5, bm)
        b = _disc(0.78 if mode == "shear" else 0.8, 0.0, 0.3, bm)
        c = _disc(0.0, 0.9, 0.4, bm)
        O.engines = eng.bonded_engines(1.1, 0.0)
        O.dt = 1e-3
        tmp = tempfile.mkdtemp()
        rec = Recorder(O, _P(tmp), {}, [a, b, c], np.zeros(3))
        rec.open(None)
        O.step()
        bonds.finish_bonding(O, {"young": E, "poisson": nu, "cohesion": C, "tan_phi": tphi})
        rec.init_bonds()
        for i in (a, b, c):
            O.bodies[i].state.blockedDOFs = "xyzXYZ"
            O.bodies[i].state.vel = (0, 0, 0)
        O.bodies[b].state.vel = vel
        direct = None
        for _ in range(6000):
            O.step()
            rec.watch(O.iter, 10**9)
            ok = O.interactions.has(a, b) and O.interactions[a, b].isReal and \
                not O.interactions[a, b].phys.cohesionBroken
            if not ok and direct is None:
                direct = O.iter
            if direct is not None and O.iter > direct + 5:
                break
        rec.close()
        ev = (_P(tmp) / "work" / "events.csv").read_text().splitlines()[1:]
        out[mode] = {"direct": direct, "events": ev, "triggered": rec.n_triggered}
    return out


def case_guards():
    """run_scene.guards_clear (two C++ reductions) against the exact per-particle check: it
    may only say 'clear' when no guard can fire, and every failure is still named."""
    import tempfile
    from pathlib import Path as _P

    from scenes.run_scene import Diverged, check_guards, guards_clear
    from yade_scripts.recorder import Recorder

    O.reset()
    m = mat.bonded_material(O, 1.0, 0.3, 1.0, 0.01, 0.6)
    ids = [_disc(2.0 * k, 0.0, 0.2 + 0.2 * k, m) for k in range(5)]
    O.engines = eng.bonded_engines(1.0, 0.0)
    O.dt = 1e-3
    rec = Recorder(O, _P(tempfile.mkdtemp()), {}, ids, np.zeros(5))
    info = {"domain": (-1.0, 10.0, -1.0, 1.0)}
    guards = {"max_speed": 1.0}

    def verdict():
        try:
            check_guards(rec, info, guards, 7)
            return guards_clear(rec, info, guards), "ok"
        except Diverged as exc:
            return guards_clear(rec, info, guards), str(exc)

    out = {"quiet": verdict()}
    O.bodies[ids[0]].state.vel = (0.99, 0, 0)  # the lightest disc just below the limit
    out["below"] = verdict()
    O.bodies[ids[0]].state.vel = (1.01, 0, 0)
    out["fast_light"] = verdict()
    O.bodies[ids[0]].state.vel = (0, 0, 0)
    O.bodies[ids[4]].state.vel = (0.9, 0, 0)  # heavy and slow: energy above the bound
    out["heavy_slow"] = verdict()
    O.bodies[ids[4]].state.vel = (0, 0, 0)
    O.bodies[ids[2]].state.pos = (4.0, 1.5, 0)
    out["outside"] = verdict()  # outside and at rest: not a fragment flying off
    O.bodies[ids[2]].state.vel = (0.2, -0.5, 0)
    out["outside_inwards"] = verdict()  # beyond y1 but moving back in
    O.bodies[ids[2]].state.vel = (0.2, 1.01, 0)
    out["outside_fast"] = verdict()  # moving out, faster than max_speed
    O.bodies[ids[2]].state.vel = (-0.2, 0.5, 0)
    out["thrown_off"] = verdict()  # moving out, slow, touching nothing: ejected, run goes on
    out["ejected"] = {str(k): v for k, v in rec.ejected.items()}
    out["thrown_off_again"] = verdict()  # not reported twice
    O.bodies[ids[2]].state.pos = (4.0, 0.0, 0)
    O.bodies[ids[2]].state.vel = (0, 0, 0)
    rec.ejected.clear()
    O.bodies[ids[3]].state.vel = (float("nan"), 0, 0)
    out["nan"] = verdict()
    out["ids"] = ids
    return out


def case_rolling_resistance():
    """Contact moment of a bonded pair rolled on each other without slip (counter-rotation,
    equal surface speeds: no shear increment), first intact, then after the bond broke in shear
    (the discs still pressed together), for material.rolling_resistance all_contacts and
    bonds_only. The moment is the torque on disc a minus the lever arm of the contact force."""
    out = {}
    E, nu, C, tphi = 1.0, 0.3, 0.01, 0.6
    ra, rb, w, n = 0.5, 0.3, 0.01, 100

    def moment_on_a(a, b):
        i = O.interactions[a, b]
        f, t = O.forces.f(a), O.forces.t(a)
        arm = i.geom.contactPoint - O.bodies[a].state.pos
        return float(t[2] - (arm[0] * f[1] - arm[1] * f[0]))

    def roll(a, b):
        O.bodies[a].state.angVel = (0, 0, w)
        O.bodies[b].state.angVel = (0, 0, -w * ra / rb)
        for _ in range(n):
            O.step()
        m = moment_on_a(a, b)
        for i in (a, b):
            O.bodies[i].state.angVel = (0, 0, 0)
        return m

    for mode in ("all_contacts", "bonds_only"):
        a, b = _bonded_pair(ra, rb, 0.78, (E, nu, C, tphi), rolling_resistance=mode)
        m_intact = roll(a, b)
        O.bodies[b].state.vel = (0, 1e-2, 0)  # shear the bond until it breaks
        k = 0
        while not O.interactions[a, b].phys.cohesionBroken and k < 20000:
            O.step()
            k += 1
        O.bodies[b].state.vel = (0, 0, 0)
        O.step()
        m_broken = roll(a, b)
        ph = O.interactions[a, b].phys
        out[mode] = {"m_intact": m_intact, "m_broken": m_broken, "broken": bool(ph.cohesionBroken),
                     "real": bool(O.interactions[a, b].isReal), "shear_steps": k,
                     "fn_broken": float(ph.normalForce.norm()),
                     "always_use_moment_law": bool(O.engines[2].lawDispatcher.functors[0]
                                                   .always_use_moment_law)}
    theta = w * (1 + ra / rb) * n * O.dt  # relative rotation of one rolling phase
    out["kr_theta"] = math.pi * E * theta
    return out


def _failing_biaxial(use_raw: tuple, run: dict | None = None,
                     material: dict | None = None) -> tuple:
    """A smoke biaxial sample at 5x the smoke rate (past its peak, bonds breaking in tension and
    in shear, within 15k steps), bonded, with one recorder per entry of ``use_raw`` (raw memory
    reader on / off); ``run``/``material``: spec keys overridden. Returns (the runner's step
    loop, recorders)."""
    import tempfile
    from pathlib import Path as _P

    from packing.generate import generate
    from scenes.runner import start_in_memory
    from workflow import specs
    from yade_scripts.recorder import Recorder

    cfg = specs.load_config()
    spec = specs.resolve(cfg, "bonded_calibration_biaxial", "s0.01", "smoke")
    spec["loading"].update({"strain_rate": 1.0e-3, "t0": 0, "t1": 500})
    spec["run"].update(run or {})
    # the sample these cases were designed on: brittle_beam bonds (the calibration scene's
    # material is esys_thesis since issue 12; ``material`` selects it)
    spec["material"].update({"bond_model": "brittle_beam", "rolling_resistance": "all_contacts"})
    spec["material"].update(material or {})
    pk = generate(spec["packing"]["width"], spec["packing"]["height"], spec["packing"]["r_min"],
                  spec["packing"]["r_max"], spec["seed"])
    # the runner's scene and step protocol (scenes.runner); the recorders are the test's own
    loop = start_in_memory(spec, O, pk, tempfile.mkdtemp())
    loop.advance()  # the bonding step
    bonds.finish_bonding(O, loop.info.get("bond_constants"))
    info = loop.info
    walls = {k: tuple(v) for k, v in info["walls"].items()}
    recs = []
    for raw in use_raw:
        r = Recorder(O, _P(tempfile.mkdtemp()), walls, info["particle_ids"], np.array(info["tags"]))
        r.use_raw = raw
        r.open(None)
        r.init_bonds()
        recs.append(r)
    return loop, recs


def _events(rec) -> list:
    """(step, id1, id2) of every event the recorder wrote."""
    rec.close()
    rows = rec.ev_path.read_text().splitlines()[1:]
    return [[int(v) for v in row.split(",")[:3]] for row in rows]


def case_watch_vs_scan():
    """A smoke biaxial test to past its peak with four recorders on the same scene: one as the
    runner uses it (Recorder.watch after every step with the raw memory reader), one on the
    API path (triggers, shear-check budget, backstop every 25 steps), one with
    run.event_triggers false (a full scan every 25 steps) and one scanning every bond through
    the API after every step (the reference). Returns the four event lists (step, id1, id2),
    the API recorder's counters and the raw recorder's reader state."""
    loop, recs = _failing_biaxial((True, False, False, False))
    raw, watch, ref, interval = recs
    interval.triggers = False  # run.event_triggers: false
    steps = int(sys.argv[2]) if len(sys.argv) > 2 else 12000
    for _ in range(steps):
        loop.advance()
        raw.watch(O.iter, 25)
        watch.watch(O.iter, 25)
        interval.watch(O.iter, 25)
        ref.scan_bonds(O.iter)
    out = {"n_bonds": int(len(ref.bonds)), "deferred": watch.n_deferred,
           "triggered": watch.n_triggered, "scans": watch.n_scans, "steps": steps,
           "raw_reason": raw.raw_reason, "raw_verified": raw.n_verified,
           "api_reasons": [r.raw_reason for r in (watch, ref, interval)]}
    for name, r in (("raw", raw), ("watch", watch), ("ref", ref), ("interval", interval)):
        out[name] = _events(r)
    return out


def case_esys_biaxial():
    """The smoke biaxial sample of :func:`_failing_biaxial` with esys_thesis bonds, run twice
    from the same packing at 1 thread: with the raw reader (ESyS's check in the memory walk)
    and on the API path (the same check through the API). YADE is deterministic here, so the
    two runs stay identical only if every break (YADE's and ours) happens at the same step."""
    steps = int(sys.argv[2]) if len(sys.argv) > 2 else 1500
    out = {"steps": steps}
    for raw in (True, False):
        loop, (rec,) = _failing_biaxial((raw,), material={"bond_model": "esys_thesis"})
        for _ in range(steps):
            loop.advance()
            rec.watch(O.iter, 25)
        name = "raw" if raw else "api"
        out[f"{name}_reason"], out[f"{name}_esys"] = rec.raw_reason, rec.esys
        out[f"{name}_esys_breaks"], out[f"{name}_verified"] = rec.n_esys_breaks, rec.n_verified
        out[f"{name}_n_bonds"] = int(len(rec.bonds))
        out[name] = _events(rec)
        out[f"{name}_final"] = [list(O.bodies[i].state.pos)[:2] for i in rec.ids[:5]]
    return out


def case_raw_fallback():
    """The raw reader's safety net: a recorder whose cohesionBroken offset is made wrong after
    binding (it points at a byte that is not 0) must notice at its first scan, go on through
    the API and write the same events as a recorder on the API path from the start."""
    from yade_scripts import raw_bonds

    loop, recs = _failing_biaxial((True, False))
    bad, api = recs
    bound = bad.raw_reason
    og, op, oc = bad._raw.offsets
    phys0 = raw_bonds._read_into(raw_bonds.address(bad._phys[0]), raw_bonds._snapshots(1, 248)[0])
    wrong = int(next(k for k in range(8, 248) if phys0[k] != 0 and k != oc))
    bad._raw.offsets = (og, op, wrong)
    steps = int(sys.argv[2]) if len(sys.argv) > 2 else 8000
    first = O.iter + 1  # the first step watched
    for _ in range(steps):
        loop.advance()
        bad.watch(O.iter, 25)
        api.watch(O.iter, 25)
    out = {"bound": bound, "reason": bad.raw_reason, "steps": steps, "first": first}
    for name, r in (("bad", bad), ("api", api)):
        out[name] = _events(r)
    return out


def case_raw_refusals():
    """The raw reader refused or crashing, each time on a freshly built smoke biaxial sample:
    (1) the first layout probe of the process crashes (a segfault in the forked child that
    runs it): the recorder takes the API path, names the signal, and the run goes on, writing
    the events of a recorder on the API path from the start; (2) a YADE version other than the
    validated one; (3) ``run.raw_bond_reads: false`` in the spec (through the family's build);
    (4) a wrapper that is no Boost.Python instance; then (5) a normal bind, whose wrapper
    offsets the probe found and checked against YADE's repr addresses."""
    import ctypes

    from yade_scripts import raw_bonds

    out = {}
    probe, version = raw_bonds._child_probe, raw_bonds.VALIDATED_YADE

    def crash(*args):
        ctypes.string_at(8, 8)  # reads address 8: SIGSEGV (in the child only)

    raw_bonds._child_probe = crash
    loop, (crashed, api) = _failing_biaxial((True, False))
    raw_bonds._child_probe = probe
    out["crash_reason"] = crashed.raw_reason
    steps = int(sys.argv[2]) if len(sys.argv) > 2 else 6000
    for _ in range(steps):
        loop.advance()
        crashed.watch(O.iter, 25)
        api.watch(O.iter, 25)
    out["steps"], out["iter"] = steps, O.iter
    out["crashed"], out["api"] = _events(crashed), _events(api)
    raw_bonds.VALIDATED_YADE = "2099.01"
    out["version_reason"] = _failing_biaxial((True,))[1][0].raw_reason
    raw_bonds.VALIDATED_YADE = version
    out["switch_reason"] = _failing_biaxial((True,), run={"raw_bond_reads": False})[1][0].raw_reason
    out["not_boost"] = raw_bonds.refusal([1.5, O.interactions])
    rec = _failing_biaxial((True,))[1][0]
    out["ok_reason"] = rec.raw_reason
    out["layout"] = {k: raw_bonds._LAYOUT[k] for k in ("objects", "holder_ptr")}
    objs = [o for r, p in zip(rec._refs[:50], rec._phys[:50], strict=True) for o in (r, p)]
    out["repr_match"] = all(raw_bonds.address(o) == raw_bonds.known_address(o) for o in objs)
    return out


def _angle_z(i) -> float:
    """Rotation angle of body ``i`` about z (radians, signed)."""
    angle, axis = O.bodies[i].state.ori.toAngleAxis()
    return float(angle * (1.0 if axis[2] >= 0 else -1.0))


def _esys_pair_run(kind: str, raw: bool, consts=(1.0, 0.3, 0.01, 0.6), max_steps=30000):
    """Two bonded discs (r = 0.5, touching: d0 = 1) with ``esys_thesis`` bonds, driven
    kinematically (velocities prescribed, DOFs blocked) until the recorder reports the bond
    broken. ``kind``: tension (pull apart), shear (orbit disc 2 around disc 1 at the bond
    length), bending (counter-rotate the discs: no shear for equal radii), tension_bending
    (both, each alone half as fast as needed), compressed_shear_bending (pressed to
    Fn = -Fn_max / 2, then orbited and counter-rotated). Per step: the kinematics at the start
    of the step (what YADE's law sees), ESyS's loads for them by hand (docs/esys_brittle_beam.md
    section 6), YADE's loads after the step (API; NaN once the interaction is gone)."""
    import tempfile
    from pathlib import Path as _P

    from yade_scripts.recorder import Recorder

    E, nu, C, tphi = consts
    r, d0 = 0.5, 1.0
    O.reset()
    bm = mat.bonded_material(O, E, nu, 1.0, C, tphi, unbreakable_bonding=True)
    a = _disc(0.0, 0.0, r, bm)
    b = _disc(d0, 0.0, r, bm)
    O.engines = eng.bonded_engines(1.1, 0.0, rolling_resistance="bonds_only")
    O.dt = 1.0e-2
    O.step()
    n_set = bonds.finish_bonding(O, {"model": "esys_thesis", "young": E, "poisson": nu,
                                     "cohesion": C, "tan_phi": tphi})
    for i in (a, b):
        O.bodies[i].state.blockedDOFs = "xyzXYZ"
        O.bodies[i].state.vel = (0, 0, 0)
        O.bodies[i].state.angVel = (0, 0, 0)
    rec = Recorder(O, _P(tempfile.mkdtemp()), {}, [a, b], np.zeros(2, int))
    rec.use_raw, rec.triggers = raw, True
    rec.open(None)
    rec.init_bonds()
    rec.watch(O.iter, 100000)
    c = bonds.esys_thesis_constants(d0, E, nu, C, tphi)
    ph = O.interactions[a, b].phys
    out = {"n_set": n_set, "reason": rec.raw_reason, "esys": rec.esys,
           "phys": {k: float(getattr(ph, k)) for k in ("kn", "ks", "kr", "ktw", "normalAdhesion",
                                                       "shearAdhesion", "unp")},
           "hand": {k: float(v) for k, v in c.items()}}
    # rates: each failure mode alone in ~2000 steps of dt (not a whole number of steps: no
    # load lands on a strength to round-off)
    dt, n_fail = O.dt, 2000.37
    v_t = c["fn_max"] / c["kn"] / (n_fail * dt)  # tension speed
    w_b = c["mb_max"] / c["kr"] / (n_fail * dt)  # relative spin (Mb = kr theta)
    w_o = c["fs_max"] / (c["ks"] * d0) / (n_fail * dt)  # orbit rate
    press = 0
    if kind == "compressed_shear_bending":  # press to Fn = -Fn_max / 2 in 500 steps, hold
        v_p = -0.5 * c["fn_max"] / c["kn"] / (500 * dt)
        O.bodies[b].state.vel = (v_p, 0, 0)
        for _ in range(500):
            O.step()
            rec.watch(O.iter, 100000)
        O.bodies[b].state.vel = (0, 0, 0)
        press = 500
    rows = []
    for _ in range(max_steps):
        pa, pb = _xy(a), _xy(b)
        dx = pb - pa
        dist = float(np.hypot(*dx))
        alpha = float(np.arctan2(dx[1], dx[0]))
        ta, tb = _angle_z(a), _angle_z(b)
        va, vb, wa, wb = (0, 0), (0, 0), 0.0, 0.0
        if kind in ("tension", "tension_bending"):
            vb = (v_t * (0.5 if kind == "tension_bending" else 1.0), 0.0)
        if kind in ("shear", "compressed_shear_bending"):
            wo = w_o * (0.5 if kind == "compressed_shear_bending" else 1.0)
            vb = (-wo * dx[1], wo * dx[0])  # tangential: orbit about disc 1
        if kind in ("bending", "tension_bending", "compressed_shear_bending"):
            f = 0.5 if kind == "tension_bending" else (0.4 if kind != "bending" else 1.0)
            wa, wb = -0.5 * w_b * f, 0.5 * w_b * f
        O.bodies[a].state.vel, O.bodies[b].state.vel = (*va, 0.0), (*vb, 0.0)
        O.bodies[a].state.angVel, O.bodies[b].state.angVel = (0, 0, wa), (0, 0, wb)
        O.step()
        rec.watch(O.iter, 100000)
        pb1 = _xy(b) - _xy(a)
        alpha1 = float(np.arctan2(pb1[1], pb1[0]))  # after the step (YADE's shear: see below)
        I = O.interactions[a, b] if O.interactions.has(a, b) else None
        api = [np.nan] * 3
        if I is not None and I.isReal:
            p, g = I.phys, I.geom
            api = [-p.normalForce.dot(g.normal), p.shearForce.norm(), p.moment_bending.norm()]
        # ESyS by hand (section 6 of docs/esys_brittle_beam.md), kinematics at the step's start
        # (ESyS's and YADE's normal force and bending moment); YADE's shear force is
        # incremental and already holds the step's own displacement: the angles after it
        fn = c["kn"] * (dist - 2 * r)
        fs = c["ks"] * 2 * r * (alpha - 0.5 * (ta + tb))
        fs1 = c["ks"] * 2 * r * (alpha1 - 0.5 * (_angle_z(a) + _angle_z(b)))
        mb = c["kr"] * (tb - ta)  # = 0.5 kb (th2 - th1)
        rows.append([O.iter, dist, alpha, ta, tb, fn, abs(fs), abs(mb), *api,
                     bool(rec.active[0]), abs(fs1)])
        if not rec.active[0]:
            break
    rec.close()
    ev = rec.ev_path.read_text().splitlines()[1:]
    out.update({"rows": rows, "events": [e.split(",") for e in ev], "press": press,
                "esys_breaks": rec.n_esys_breaks, "rates": [v_t, w_b, w_o], "dt": dt})
    return out


def _phys_state(ph) -> dict:
    """Every attribute of a CohFrictPhys (vectors as lists)."""
    out = {}
    for k in dir(ph):
        if k.startswith("_") or k in ("dict", "dispHierarchy", "dispIndex", "updateAttrs"):
            continue
        v = getattr(ph, k)
        out[k] = [float(x) for x in v] if hasattr(v, "norm") else v
    return out


def case_esys_break_state():
    """What breaking a bond does: YADE's own shear break (a brittle_beam-like pair sheared by
    YADE's law) against :func:`bonds.set_breaking_state` on an intact bond (the changed
    attributes, forces aside: the law caps those itself in the breaking step); then, after our
    break, a compressed pair slides with Fs = tan(phi) Fn (Cundall-Strack, mu = 0.6) and a pair
    in tension is erased at the next step."""
    E, nu, C, tphi = 1.0, 0.3, 0.01, 0.6
    consts = {"model": "esys_thesis", "young": E, "poisson": nu, "cohesion": C,
              "tan_phi": tphi}
    forces = {"normalForce", "shearForce", "moment_bending", "moment_twist"}

    def pair(xb, model=consts):
        O.reset()
        bm = mat.bonded_material(O, E, nu, 1.0, C, tphi, unbreakable_bonding=True)
        a, b = _disc(0.0, 0.0, 0.5, bm), _disc(xb, 0.0, 0.5, bm)
        O.engines = eng.bonded_engines(1.1, 0.0, rolling_resistance="bonds_only")
        O.dt = 1e-2
        O.step()
        bonds.finish_bonding(O, model)
        for i in (a, b):
            O.bodies[i].state.blockedDOFs = "xyzXYZ"
            O.bodies[i].state.vel = (0, 0, 0)
        return a, b

    out = {}
    a, b = pair(1.0)  # YADE's own break: shear the bond (no moment) until the law breaks it
    O.bodies[b].state.angVel = (0, 0, 1e-3)  # a bending moment the break must leave alone
    for _ in range(50):
        O.step()
    O.bodies[b].state.angVel = (0, 0, 0)
    O.bodies[b].state.vel = (0, 1e-4, 0)
    before = _phys_state(O.interactions[a, b].phys)
    while not O.interactions[a, b].phys.cohesionBroken:
        before = _phys_state(O.interactions[a, b].phys)
        O.step()
    after = _phys_state(O.interactions[a, b].phys)
    out["yade_changed"] = sorted(k for k in before if before[k] != after[k] and k not in forces)
    out["yade_after"] = {k: after[k] for k in out["yade_changed"]}
    out["yade_moment_kept"] = before["moment_bending"] == after["moment_bending"]
    a, b = pair(1.0)
    O.bodies[b].state.angVel = (0, 0, 1e-3)
    for _ in range(50):
        O.step()
    O.bodies[b].state.angVel = (0, 0, 0)
    ph = O.interactions[a, b].phys
    before = _phys_state(ph)
    bonds.set_breaking_state(ph)
    after = _phys_state(ph)
    out["ours_changed"] = sorted(k for k in before if before[k] != after[k])
    out["ours_after"] = {k: after[k] for k in out["ours_changed"]}
    # compressed pair broken by us, then sheared: Cundall-Strack sliding at tan(phi) Fn
    a, b = pair(0.99)
    bonds.set_breaking_state(O.interactions[a, b].phys)
    O.bodies[b].state.vel = (0, 1e-2, 0)  # 0.04 of slip: ks 0.04 > 0.6 Fn
    ratios = []
    for _ in range(400):
        O.step()
        ph, g = O.interactions[a, b].phys, O.interactions[a, b].geom
        ratios.append(ph.shearForce.norm() / ph.normalForce.dot(g.normal))
    out["slide_ratio"] = ratios[-1]
    out["slide_real"] = bool(O.interactions[a, b].isReal)
    # pair in tension broken by us: erased at the next step
    a, b = pair(1.002)
    ph = O.interactions[a, b].phys
    out["tension_fn"] = -ph.normalForce.dot(O.interactions[a, b].geom.normal)
    bonds.set_breaking_state(ph)
    O.step()
    out["tension_real_after"] = bool(O.interactions[a, b].isReal)
    return out


def case_esys_pair():
    """:func:`_esys_pair_run` for every kind (argv[2], default all), raw reads and API path."""
    kinds = (sys.argv[2].split(",") if len(sys.argv) > 2 else
             ["tension", "shear", "bending", "tension_bending", "compressed_shear_bending"])
    return {f"{k}_{'raw' if raw else 'api'}": _esys_pair_run(k, raw)
            for k in kinds for raw in (True, False)}


def case_remade_bond():
    """A bond broken in tension whose pair touches again before the next scan (scans every
    100000 steps): the same Interaction is real again with a new, cohesionless phys. The raw
    reader must still call the bond broken (its phys was remade) and say tensile; a scan
    through the API sees a real interaction and an intact held phys, and misses it."""
    import tempfile
    from pathlib import Path as _P

    from yade_scripts.recorder import Recorder

    a, b = _bonded_pair(0.5, 0.5, 0.99, (1.0, 0.3, 0.01, 0.6))
    recs = []
    for use_raw in (True, False):
        r = Recorder(O, _P(tempfile.mkdtemp()), {}, [a, b], np.zeros(2, int))
        r.use_raw, r.triggers = use_raw, False
        r.open(None)
        r.init_bonds()
        recs.append(r)
    held = O.interactions[a, b]
    O.bodies[b].state.vel = (1e-2, 0, 0)  # pull until the bond breaks in tension
    k = 0
    while held.isReal and k < 100000:
        O.step()
        k += 1
    broke_at = O.iter
    O.bodies[b].state.vel = (-1e-2, 0, 0)  # push back until the pair touches again
    while not held.isReal and k < 200000:
        O.step()
        k += 1
    O.bodies[b].state.vel = (0, 0, 0)
    O.step()
    same = O.interactions.has(a, b) and O.interactions[a, b] is not None
    new_phys_broken = bool(O.interactions[a, b].phys.cohesionBroken) if held.isReal else None
    n = [r.watch(O.iter, 100000) + r.scan_bonds(O.iter) for r in recs]
    out = {"broke_at": broke_at, "retouched": bool(held.isReal), "same_pair": bool(same),
           "new_phys_cohesion_broken": new_phys_broken, "found": n,
           "reasons": [r.raw_reason for r in recs]}
    for name, r in zip(("raw", "api"), recs, strict=True):
        r.close()
        out[name] = [row.split(",") for row in r.ev_path.read_text().splitlines()[1:]]
    return out


def case_shear_walls():
    """controllers.simple_shear and sub_simple_shear on an empty box with one bonded row disc
    per shear wall: wall paths, side-wall angles, rows moving with their walls, and (sub-simple)
    force walls carrying the requested force plus their row's force."""
    out = {}
    for mode in ("simple", "sub_simple"):
        O.reset()
        wm = mat.wall_material(O, 1.0)
        dm = mat.matrix_material(O, 1.0)
        O.engines = eng.matrix_engines()
        O.dt = 0.01
        dyn = mode == "sub_simple"
        left = ctl.make_wall(O, (-1, 0, 0), (1, 10, 2), wm, dynamic=False, axis=0)
        right = ctl.make_wall(O, (21, 0, 0), (1, 10, 2), wm, dynamic=False, axis=0)
        bot = ctl.make_wall(O, (10, -11, 0), (30, 1, 2), wm, dynamic=dyn, axis=1, mass=2.0)
        top = ctl.make_wall(O, (10, 11, 0), (30, 1, 2), wm, dynamic=dyn, axis=1, mass=2.0)
        rt = _disc(10.0, 9.4, 0.5, dm)
        rb = _disc(10.0, -9.4, 0.5, dm)
        info = {"walls": {"left": [left, 0, 1.0], "right": [right, 0, -1.0],
                          "bottom": [bot, 1, 1.0], "top": [top, 1, -1.0]},
                "height0": 20.0, "width0": 20.0, "x_rel0": 0.0,
                "rows": {"top_row": [rt], "bottom_row": [rb]}}
        loading = {"shear_rate": 0.01, "strain_rate": 0.02, "confining_force": 0.05,
                   "t0": 10, "t1": 60}
        compose = ctl.sub_simple_shear if dyn else ctl.simple_shear
        ctrls = compose(info, loading)
        for c in ctrls:
            if isinstance(c, ctl.BoundRow):
                c.setup(O)
        if dyn:  # a force on the top row, as contacts would put there: the wall must carry it
            O.forces.setPermF(rt, (0.0, 0.02, 0.0))
        walls = {n: w[0] for n, w in info["walls"].items()}
        x0 = {n: O.bodies[i].state.pos[0] for n, i in walls.items()}
        r0 = {"top": _xy(rt), "bottom": _xy(rb)}
        w0 = {"top": _xy(top), "bottom": _xy(bot)}
        by = {c.name: c for c in ctrls}
        v_exp = {"top": 0.0, "bottom": 0.0}
        n = 150
        for k in range(n):
            for c in ctrls:
                c.apply(O, k)
            if dyn:
                for name in ("top", "bottom"):
                    fw = by[name]
                    v_exp[name] += (fw.normal_sign * fw.requested_force(O, k)
                                    + fw.last_row_force) / 2.0 * O.dt
            O.step()
        shift = O.bodies[top].state.pos[0] - O.bodies[bot].state.pos[0]
        res = {
            "top_x": O.bodies[top].state.pos[0] - x0["top"],
            "top_x_target": by["top_shear"].target_position(0.0, n, O.dt),
            "bottom_x": O.bodies[bot].state.pos[0] - x0["bottom"],
            "gamma": shift / 20.0,
            # gamma = 2 shift / height0 at shear_rate, through the thesis's ramp
            "gamma_expect": loading["shear_rate"] * O.dt * sum(ctl.ramp(k, 10, 60)
                                                               for k in range(n)),
            "angles": [by[s].current_angle(O) for s in ("left", "right")],
            "angle_expect": math.atan(shift / 20.0),
            "row_disp": {k: (_xy(r) - r0[k]).tolist() for k, r in (("top", rt), ("bottom", rb))},
            "wall_disp": {k: (_xy(w) - w0[k]).tolist() for k, w in (("top", top), ("bottom", bot))},
            "dt": O.dt,
        }
        if dyn:
            res.update({
                "side_x": [O.bodies[left].state.pos[0] - x0["left"],
                           O.bodies[right].state.pos[0] - x0["right"]],
                "side_x_target": by["right_extension"].target_position(0.0, n, O.dt),
                "wall_vy": {k: O.bodies[w].state.vel[1] for k, w in (("top", top),
                                                                      ("bottom", bot))},
                "wall_vy_expect": v_exp,
                "top_row_force": by["top"].last_row_force,
            })
        out[mode] = res
    return out


def case_eta_roll():
    """A pressed bonded pair rolled without slip with eta_roll = 0.1 (incremental moments): the
    bending moment grows elastically, then stays at the plastic limit; reported with |Fn|."""
    E, nu, C, tphi, eta = 1.0, 0.3, 0.01, 0.6, 0.1
    ra, rb, w = 0.5, 0.3, 0.01
    a, b = _bonded_pair(ra, rb, 0.78, (E, nu, C, tphi), {"eta_roll": eta},
                        incremental_moments=True)
    O.bodies[a].state.angVel = (0, 0, w)
    O.bodies[b].state.angVel = (0, 0, -w * ra / rb)
    moments = []
    for _ in range(300):
        O.step()
        ph = O.interactions[a, b].phys
        moments.append(float(ph.moment_bending.norm()))
    ph = O.interactions[a, b].phys
    return {"moments": moments, "fn": float(ph.normalForce.norm()), "eta": eta,
            "r_min": min(ra, rb), "kr": float(ph.kr), "max_roll_pl": float(ph.maxRollPl),
            "broken": bool(ph.cohesionBroken), "dtheta": w * (1 + ra / rb) * O.dt}


def case_walls():
    """DisplacementWall ramp, ForceWall acceleration and force * length, BoundRow bonded and
    soft, RotatingWall angle."""
    O.reset()
    wm = mat.wall_material(O, 1.0)
    dm = mat.matrix_material(O, 1.0)
    O.engines = eng.matrix_engines()
    O.dt = 0.01
    left = ctl.make_wall(O, (-1, 5, 0), (1, 10, 2), wm, dynamic=False, axis=0)
    right = ctl.make_wall(O, (21, 5, 0), (1, 10, 2), wm, dynamic=False, axis=0)
    fw = ctl.make_wall(O, (10, 30, 0), (5, 1, 2), wm, dynamic=True, axis=1, mass=2.0)
    top = ctl.make_wall(O, (10, 11, 0), (12, 1, 2), wm, dynamic=False, axis=1)
    bot = ctl.make_wall(O, (10, -11, 0), (12, 1, 2), wm, dynamic=False, axis=1)
    side = ctl.make_wall(O, (40, 0, 0), (1, 10, 2), wm, dynamic=False, axis=0)
    # rows tied to the top wall: one bonded, one soft (soft disc also slides along x)
    pb = _disc(5.0, 9.5, 0.5, dm)
    ps = _disc(15.0, 9.5, 0.5, dm)
    O.bodies[ps].state.vel = (0.2, 0, 0)
    dwall = ctl.DisplacementWall("right", right, 0, 0.3, 10, 60)
    fwall = ctl.ForceWall("f", fw, 1, -1.0, force=0.05, force_per_length=0.01, ramp_steps=20,
                          length_ids=(left, right), length_axis=0, length_offset=2.0)
    topw = ctl.DisplacementWall("top", top, 0, 0.5, 0, 30)
    rows = [ctl.BoundRow("b", top, [pb], 1, "bonded"), ctl.BoundRow("s", top, [ps], 1, "soft")]
    for r in rows:
        r.setup(O)
    rot = ctl.RotatingWall("side", side, top, bot, 22.0, x_rel0=0.0)
    ctrls = [dwall, fwall, topw, *rows, rot]
    x0_right = O.bodies[right].state.pos[0]
    pb0 = _xy(pb)
    top0 = _xy(top)
    ps0 = _xy(ps)
    v_f = 0.0
    requested = []
    n = 150
    for k in range(n):
        for c in ctrls:
            c.apply(O, k)
        f_req = fwall.requested_force(O, k)
        requested.append(f_req)
        v_f += -f_req / 2.0 * O.dt  # expected velocity of the free force wall (mass 2)
        O.step()
    length = O.bodies[right].state.pos[0] - O.bodies[left].state.pos[0] - 2.0
    return {
        "right_pos": O.bodies[right].state.pos[0],
        "right_target": dwall.target_position(x0_right, n, O.dt),
        "force_wall_vel": O.bodies[fw].state.vel[1], "force_wall_vel_expect": v_f,
        "requested_last": requested[-1], "requested_expect": 0.05 + 0.01 * length,
        "bonded_disp": (_xy(pb) - pb0).tolist(),
        "top_disp": (_xy(top) - top0).tolist(),
        "soft_disp": (_xy(ps) - ps0).tolist(),
        "soft_expect_x": 0.2 * n * O.dt,
        "rot_angle": rot.current_angle(O), "rot_expect": math.atan(
            (O.bodies[top].state.pos[0] - O.bodies[bot].state.pos[0]) / 22.0),
    }


if __name__ == "__main__":
    res = globals()[f"case_{sys.argv[1]}"]()
    print("RESULT " + json.dumps(res, default=float))
