"""Shared pieces of the DEM-type coupled scene families of chapter 6.4 and 6.5 (SI units).

2D per unit depth: every YADE disc is a disc of unit thickness (``DEPTH`` = 1 m, mass
pi r^2 rho), every SPH mass and force is per metre of depth, so a force in YADE [N] is the
per-depth force [N/m] x 1 m. The thesis gives no depth; any other depth would only rescale
masses and forces together.

* **DEM** (thesis 6.2.2): the initial Lattice Solid Model, central bonds ``F = k (r - r0)``
  breaking in tension at ``r - r0 > break_strain (r1 + r2)``, frictionless repulsive contacts
  after breaking (``material.bond_model: lsm_central``, :mod:`yade_scripts.bonds`), linear
  velocity damping ``material.damping`` [1/s] on every disc (thesis: "all touching particles
  interact by a linear damping force"; here on all discs, :class:`yade_scripts.hooks.
  LinearDamping`). Contacts that form after bonding get YADE's own CohFrictMat stiffness
  ``2 E r1 r2 / (r1 + r2)`` with ``E = material.stiffness / mean radius``, i.e. the bonds'
  stiffness for equal discs of mean size.
* **DEM-type coupling** (thesis 6.2.3; :class:`coupling.bridge.CouplingBridge`
  ``coupling="dem"``): every fluid particle is a disc of radius dx/2 towards the DEM discs:
  normal stiffness ``coupling.stiffness`` [N/m per m depth], normal dashpot
  ``coupling.damping_ratio`` x the critical damping 2 sqrt(k_c m_f) of a fluid particle on
  one contact, tangential dashpot ``coupling.drag_factor`` x mu (thesis eq. 4-4 acts on the
  whole relative velocity; a fluid particle sliding at speed u along a no-slip wall half a
  spacing away carries a viscous shear force ~ 2 mu u per depth: drag_factor 2).
* **Time steps** (:func:`time_plan`): the fluid's stable step (CFL with the Tait B, viscous,
  the fluid-disc contact and its dashpots) and the DEM's critical step (bonds, predicted from
  r_min before the run) are compared: if the DEM step is the larger, the fluid sub-cycles
  (``fluid.coupling_interval`` k fluid steps per YADE step, at most what the DEM allows); if
  it is the smaller, YADE sub-cycles (n YADE steps per fluid step, the fluid force held
  constant across them, so the solids receive the fluid's impulse exactly). The runner's step
  is always the YADE step.
* **Stepper** (:class:`DemTypeStepper`): one YADE step; every n-th (or every step) the fluid
  interval first. Fluid records (``fluid.csv``: volume, density range, pressures, the
  fluid-solid impulse balance, fluid inside discs; scene columns) every ``run.record_every``
  steps and fluid snapshots (``snapshots/fluid_<step>.npz``) with the DEM ones; guards: non
  finite, density outside ``fluid.density_band``, a fluid particle outside the SPH domain.

A regularisation option of the fluid (issue 14 item 6, another branch) plugs in through
``fluid.sph_options``: a mapping passed as keyword arguments to ``SPHConfig``.
"""

from __future__ import annotations

import csv
import math
import time
from collections import deque
from pathlib import Path

import numpy as np

from scenes.ch6_3 import CoupledDiverged, CoupledRefused
from scenes.registry import ConfigError

DEPTH = 1.0  # m, see module doc
GAMMA = 7.0  # Tait exponent (thesis 5-26)
Z_MAX = 6  # bonds of the most connected small disc assumed by the a-priori DEM step
Z_FLUID = 4  # fluid contacts of a disc at the fluid's surface assumed by it
FLUID_COLUMNS = ["step", "time", "fluid_volume", "rho_min_rel", "rho_max_rel", "p_mean",
                 "p_max", "n_inside_discs", "max_overlap", "impulse_residual",
                 "impulse_scale", "fluid_momentum_x", "fluid_momentum_y", "band"]
TIMERS = ("band", "exchange", "sph", "handback", "yade", "steps")
# impulse rows of DemTypeStepper.I (coupling.dem_type.accumulate_impulses)
IMPULSE_ROWS = ("fluid", "boundary", "walls", "solids")


# support radius / h of the quintic kernel (sph_plugin.kernels.SUPPORT, checked by
# tests/test_ch6_hydrofrac.py): kept here so that resolving a spec does not import numba
QUINTIC_SUPPORT = 3.0


def boundary_layers(h: float, dx: float) -> int:
    """Layers of SPH boundary particles of spacing dx [m] that fill the quintic kernel's
    support (sph_plugin.boundaries.layers_needed)."""
    return int(math.ceil(QUINTIC_SUPPORT * h / dx - 1e-9))


def fluid_basics(spec: dict) -> dict:
    """dx, h [m], rho [kg/m^3], B [Pa], c0 [m/s], mu [Pa s], particle mass m_f [kg/m]."""
    f = spec["fluid"]
    dx = float(f["dx"])
    rho = float(f["density"])
    b = float(f["tait_b"])
    return {"dx": dx, "h": float(f["h_over_dx"]) * dx, "rho": rho, "tait_b": b,
            "c0": math.sqrt(GAMMA * b / rho), "mu": float(f["viscosity"]),
            "m_f": rho * dx * dx}


def time_plan(spec: dict, flow_speed: float, t_end: float) -> dict:
    """Time steps [s], who sub-cycles and the step counts of a DEM-type coupled run.

    Fluid: ``fluid.dt_factor`` x the smallest of CFL 0.25 h / (c0 + flow_speed), viscous
    0.125 h^2 rho / mu (Morris et al. 1997, as sph_plugin.timestep), the fluid-disc contact
    0.5 / omega with omega = sqrt(3 k_c / m_f) (a fluid particle on three contacts; leapfrog
    is stable below 2 / omega) and the dashpots m_f / (3 (gamma_n + gamma_t)). DEM:
    ``material.dt_factor`` x the smaller of sqrt(m_min / (Z_MAX k + Z_FLUID k_c)) and
    m_min / (Z_FLUID (gamma_n + gamma_t)) for the smallest disc (r_min) on Z_MAX bonds and
    Z_FLUID fluid contacts (YADE integrates the coupling forces with its own step; the runner
    checks YADE's own estimate of the bonds after the bonding step). Steps: YADE steps to
    ``t_end`` [s] (``steps``) and fluid steps (``fluid_steps``)."""
    fb = fluid_basics(spec)
    f, c, m = spec["fluid"], spec["coupling"], spec["material"]
    h, mf = fb["h"], fb["m_f"]
    kc = float(c["stiffness"])
    gn = float(c["damping_ratio"]) * 2.0 * math.sqrt(kc * mf)
    gt = float(c["drag_factor"]) * fb["mu"]
    lim = {"cfl": 0.25 * h / (fb["c0"] + flow_speed),
           "viscous": 0.125 * h * h * fb["rho"] / fb["mu"],
           "contact": 0.5 / math.sqrt(3.0 * kc / mf),
           "dashpot": mf / (3.0 * (gn + gt)) if gn + gt > 0 else math.inf}
    crit = min(lim, key=lim.get)
    dt_f = float(f["dt_factor"]) * lim[crit]
    r_min = float(spec["packing"]["r_min"])
    m_min = math.pi * r_min * r_min * float(m["density"]) * DEPTH
    # the smallest disc on Z_MAX bonds and Z_FLUID fluid contacts (their springs and, YADE
    # integrating them explicitly with its own step, their dashpots)
    dem_lim = {"bonds": math.sqrt(m_min / (Z_MAX * float(m["stiffness"]) + Z_FLUID * kc)),
               "dashpots": m_min / (Z_FLUID * (gn + gt)) if gn + gt > 0 else math.inf}
    dem_crit = min(dem_lim, key=dem_lim.get)
    dt_dem_crit = dem_lim[dem_crit]
    dt_dem = float(m["dt_factor"]) * dt_dem_crit
    k_req = f.get("coupling_interval", 1)
    if isinstance(k_req, bool) or not isinstance(k_req, int) or k_req < 1:
        raise ConfigError(f"fluid.coupling_interval = {k_req!r}: must be an integer >= 1")
    if dt_dem >= dt_f:
        interval = max(1, min(k_req, int(dt_dem / dt_f * (1 + 1e-12))))
        substeps = 1
        dt_yade = interval * dt_f
        side = "fluid" if interval > 1 else "none"
    else:
        interval = 1
        substeps = int(math.ceil(dt_f / dt_dem * (1 - 1e-12)))
        dt_yade = dt_f / substeps
        side = "dem"
    steps = int(math.ceil(t_end / dt_yade))
    return {**fb, "k_c": kc, "gamma_n": gn, "gamma_t": gt, "dt_limits": lim,
            "dt_criterion": crit, "dt_fluid": dt_f, "dt_dem_critical": dt_dem_crit,
            "dt_dem_limits": dem_lim, "dt_dem_criterion": dem_crit,
            "dt_dem": dt_dem, "interval": interval, "substeps": substeps, "dt_yade": dt_yade,
            "subcycling": side, "flow_speed": flow_speed, "t_end": t_end, "steps": steps,
            "fluid_steps": steps * interval // substeps,
            "contact_overlap": None}


def refuse_over_budget(plan: dict, spec: dict) -> None:
    """CoupledRefused (exit 2, before any step) when the plan needs more YADE steps than
    ``run.max_steps``, with the numbers."""
    if plan["steps"] > spec["run"]["max_steps"]:
        raise CoupledRefused(
            f"refused: the plan needs {plan['steps']} YADE steps ({plan['fluid_steps']} fluid "
            f"steps; fluid dt {plan['dt_fluid']:.3g} s limited by {plan['dt_criterion']}, "
            f"DEM dt {plan['dt_dem']:.3g} s, t_end {plan['t_end']:.3g} s, rho "
            f"{plan['rho']:.4g} kg/m^3) > run.max_steps = {spec['run']['max_steps']}")


def check_common(spec: dict, where: str) -> None:
    """Keys every DEM-type coupled family checks (ConfigError naming key and range)."""
    f, m = spec["fluid"], spec["material"]
    if m.get("bond_model") != "lsm_central":
        raise ConfigError(f"{where}: material.bond_model = {m.get('bond_model')!r}: the "
                          "ch. 6.4/6.5 families use lsm_central (the thesis's ch. 6 DEM)")
    if spec["run"].get("checkpoint_every", 0):
        raise ConfigError(f"{where}: run.checkpoint_every = {spec['run']['checkpoint_every']}: "
                          "must be 0 (the DEM-type coupled steppers do not checkpoint; their "
                          "runs take minutes)")
    if not 0 < f["density_band"] < 0.5:
        raise ConfigError(f"{where}: fluid.density_band = {f['density_band']}: allowed (0, 0.5)")
    opts = f.get("sph_options", {})
    if opts:
        import dataclasses

        from sph_plugin.config import SPHConfig

        names = {fl.name for fl in dataclasses.fields(SPHConfig)}
        bad = sorted(set(opts) - names)
        if bad:
            raise ConfigError(f"{where}: fluid.sph_options {bad}: not SPHConfig fields "
                              f"(allowed {sorted(names)})")


def sph_config(spec: dict, plan: dict, lo, hi, background_pressure: float = 0.0):
    """SPHConfig of the scene's fluid (no periodic direction), ``fluid.sph_options`` on top."""
    from sph_plugin.config import Domain, SPHConfig
    from sph_plugin.timestep import TimestepControl

    f = spec["fluid"]
    kw = {"domain": Domain(tuple(lo), tuple(hi), (False, False)), "h": plan["h"],
          "c0": plan["c0"], "rho0": plan["rho"], "gamma": GAMMA,
          "background_pressure": background_pressure,
          "pressure_floor": float(f.get("pressure_floor", -math.inf)),
          "viscosity": f.get("viscosity_model", "morris"),
          "timestep": TimestepControl(factor=f["dt_factor"]),
          "boundary_velocity": f.get("boundary_velocity", "noslip"),
          "av_alpha": f.get("av_alpha", 0.0), "xsph_eps": f.get("xsph_eps", 0.0),
          # thesis 5-25: the virtual particles also repel (Lennard-Jones). r0 = 3/4 of the
          # spacing (thesis: ~ the spacing): with r0 = dx it acted in every compressed state
          # (2.5 % closer at +5 % density) and its forces reached a quarter of the pressure's
          # at the piston; at 3/4 it acts only against a particle squeezing through a border
          "lj_d": float(f.get("lj_d", 0.0)),
          "lj_r0": float(f.get("lj_r0_over_dx", 0.75)) * plan["dx"]}
    kw.update(f.get("sph_options", {}))
    return SPHConfig(**kw)


def lsm_materials(O, spec: dict, r_mean: float):
    """(bonded disc material, wall material) ids: CohFrictMat, frictionless (thesis LSM:
    repulsive elastic contacts), bonds unbreakable in the bonding step (their constants and
    strength are set after it, ``lsm_central``)."""
    from yade_scripts import materials as mat

    m = spec["material"]
    young = float(m["stiffness"]) / r_mean
    bmat = mat.bonded_material(O, young, 0.3, float(m["density"]), 1.0, 0.0, label="rock",
                               unbreakable_bonding=True)
    wmat = mat.wall_material(O, young * float(m.get("wall_young_factor", 1.0)))
    return bmat, wmat


def add_discs(O, pos, rad, material, density: float, group_mask: int = 1) -> list[int]:
    """One disc (YADE sphere, unit thickness: m = pi r^2 rho, in-plane motion) per entry."""
    from yade import utils

    from yade_scripts import materials as mat

    ids = []
    for (x, y), r in zip(pos, rad, strict=True):
        b = utils.sphere((float(x), float(y), 0.0), float(r), material=material)
        b.state.blockedDOFs = "zXY"
        mat.set_disc_mass(b, density)
        b.groupMask = group_mask
        ids.append(O.bodies.append(b))
    return ids


def lsm_engines(O, spec: dict, dt: float) -> None:
    """Bonded engines (bonds made at the first step within ``bond_detection_factor``), no
    Newton damping (the coupling forces must not be scaled), the recorder's switches."""
    from yade_scripts import bonds
    from yade_scripts import engines as eng

    O.engines = eng.bonded_engines(1.0, 0.0, rolling_resistance="bonds_only")
    bonds.set_detection_factor(O, spec["material"]["bond_detection_factor"])
    bonds.store_run_switches(O, spec)
    O.dt = dt


def lsm_bond_constants(spec: dict) -> dict:
    m = spec["material"]
    return {"model": "lsm_central", "stiffness": float(m["stiffness"]),
            "break_strain": float(m["break_strain"])}


class FluidRecorder:
    """``fluid.csv`` (columns FLUID_COLUMNS + the scene's) and ``snapshots/fluid_<step>.npz``
    (x, v, rho, p, kind of the own rows) in the run's work directory."""

    def __init__(self, rec, extra_columns, resume_step):
        self.path = Path(rec.work) / "fluid.csv"
        self.snap_dir = Path(rec.snap_dir)
        self.columns = FLUID_COLUMNS + list(extra_columns)
        if resume_step is not None:
            raise RuntimeError("DEM-type coupled runs do not resume (no checkpoints)")
        self.path.write_text(",".join(self.columns) + "\n")
        self._f = open(self.path, "a", newline="")
        self._w = csv.writer(self._f)

    def write(self, row: dict) -> None:
        self._w.writerow([row[c] for c in self.columns])
        self._f.flush()

    def snapshot(self, step: int, state, n: int, t: float) -> None:
        np.savez_compressed(self.snap_dir / f"fluid_{step:09d}.npz", step=step, time=t,
                            x=state.x[:n], v=state.v[:n], rho=state.rho[:n], p=state.p[:n],
                            kind=state.kind[:n])

    def close(self) -> None:
        self._f.close()


class DemTypeStepper:
    """One YADE step of a DEM-type coupled scene (replaces ``O.step()`` in the runner).

    Subclasses give the fluid (``fluid_state``), may add forces on the fluid (``extra``,
    called at every force evaluation before the kick), set boundary motion before each fluid
    interval (``before_fluid``) and add record columns (``record_extra``). See module doc."""

    extra_columns: tuple = ()

    def __init__(self, spec, info, O, state, cfg, plan):
        import numba

        from coupling.bridge import CouplingBridge

        # numba's OpenMP pool sets libgomp's thread count to NUMBA_NUM_THREADS when it starts:
        # above YADE's own count, YADE's next parallel contact loop crashed (segfault in
        # ForceContainer::addForce). scenes/run_scene.py sets it to the run's threads.
        if numba.config.NUMBA_NUM_THREADS > O.numThreads:
            raise RuntimeError(
                f"NUMBA_NUM_THREADS = {numba.config.NUMBA_NUM_THREADS} > YADE's threads "
                f"{O.numThreads}: set NUMBA_NUM_THREADS before numba is imported "
                "(scenes/run_scene.py does)")
        numba.set_num_threads(1)
        self.spec, self.info, self.O, self.plan = spec, info, O, plan
        r = spec["run"]
        self.rec_every, self.snap_every = int(r["record_every"]), int(r["snapshot_every"])
        self.target = int(r["steps"])
        self.n_sub = int(plan["substeps"])
        self.band_ratio = float(spec["fluid"]["density_band"])
        self.br = CouplingBridge(
            O, state, cfg, info["particle_ids"], coupling="dem", dt=plan["dt_fluid"],
            interval=plan["interval"], band_every=int(spec["fluid"].get("band_every", 5)),
            depth=DEPTH, dem_stiffness=plan["k_c"], dem_damping=plan["gamma_n"],
            dem_drag=plan["gamma_t"], sph_radius=0.5 * plan["dx"],
            density_floor=plan["rho"] if spec["fluid"].get("cavitation", False) else None)
        O.dt = plan["dt_yade"]  # the bridge set k dt_fluid; YADE sub-cycles: dt_fluid / n
        self.br.extra_forces = self._on_rates
        self.n_own = self.br.n_own
        self._terms = np.zeros(6)
        # Newton's third law over the run: impulses [N s per depth] of every force on the
        # fluid (I_f), of the fluid on the SPH boundary (I_b), of the fluid on the walls
        # (I_w), handed to the solids (I_s); I_f + I_b + I_w + I_s = 0 to round-off
        self.I = np.zeros((4, 2))  # rows: IMPULSE_ROWS
        self.I_abs = np.zeros(1)
        self.I_handed = np.zeros(2)  # impulse YADE was handed (permanent force x its time)
        self.p0 = self.fluid_momentum()
        self.fluid_steps = 0
        self.yade_steps = 0
        self._wall_force = np.zeros(2)  # this evaluation's fluid force on the walls (x, y)
        self.timers = dict.fromkeys(TIMERS, 0.0)
        self._set_perm_f = O.forces.setPermF
        self.rec = None
        self.census_worst = (0, -1.0)

    # ------------------------------------------------------------------ hooks for scenes
    def extra(self, br) -> None:
        """Forces of the scene on the fluid rows (added to ``br.acc``); none by default."""

    def before_fluid(self, t: float) -> None:
        """Boundary motion at time t [s] before a fluid interval; none by default."""

    def after_fluid(self) -> None:
        """After a fluid interval's hand-back, before YADE steps: the scene's own hand-back
        (e.g. the fluid's force on walls); none by default."""

    def record_extra(self, row: dict) -> None:
        """Scene columns of a fluid record (``extra_columns``)."""

    # ------------------------------------------------------------------ bookkeeping
    def fluid_momentum(self) -> np.ndarray:
        from coupling.dem_type import momentum_terms

        s = self.br.state
        momentum_terms(s.kind, s.m, s.v, self.br.acc, self.n_own, self._terms)
        return self._terms[0:2].copy()

    def _on_rates(self, br) -> None:
        """After each force evaluation: the scene's forces, then the impulse bookkeeping of
        this fluid sub-step (the kick that follows applies exactly these accelerations)."""
        from coupling.dem_type import accumulate_impulses

        self.extra(br)
        s = br.state
        accumulate_impulses(s.kind, s.m, br.acc, self.n_own, br.fout, br.m_band,
                            self._wall_force, br.dt, DEPTH, self.I, self.I_abs)

    def attach_recorder(self, rec, resume_step) -> None:
        """The runner's recorder (its work and snapshot directories); writes the step-0
        fluid record and snapshot."""
        self.rec = rec
        self.frec = FluidRecorder(rec, self.extra_columns, resume_step)
        self.record(0)
        self.frec.snapshot(0, self.br.state, self.n_own, 0.0)

    # ------------------------------------------------------------------ one step
    def step(self) -> None:
        from coupling.dem_type import add_band_impulse

        br, O = self.br, self.O
        if self.yade_steps % self.n_sub == 0:
            tb = time.perf_counter()
            if br.step_count % br.band_every == 0:
                br.refresh_band()
            br.timers["band"] += time.perf_counter() - tb
            self.before_fluid(O.time)
            br.advance_fluid()
            t0 = time.perf_counter()
            if br.m_band:
                deque(map(self._set_perm_f, br.band_ids, br.fmean[: br.m_band].tolist()), 0)
            add_band_impulse(br.fmean, br.m_band, br.interval * br.dt, DEPTH, self.I_handed)
            self.after_fluid()
            br.timers["handback"] += time.perf_counter() - t0
            br.step_count += 1
            self.fluid_steps += br.interval
        t2 = time.perf_counter()
        O.step()
        br.timers["yade"] += time.perf_counter() - t2
        br.timed_steps += 1
        self.yade_steps += 1
        step = O.iter
        if self.rec is None:
            return
        if step % self.rec_every == 0 or step == self.target:
            self.record(step)
        if self.snap_every and (step % self.snap_every == 0 or step == self.target):
            self.frec.snapshot(step, br.state, self.n_own, O.time)
        if step == self.target:
            self.frec.close()

    # ------------------------------------------------------------------ records and guards
    def record(self, step: int) -> dict:
        from coupling.dem_type import disc_census

        br = self.br
        n = self.n_own
        s = br.state
        fl = s.kind[:n] == 0
        rho = s.rho[:n][fl]
        x = s.x[:n][fl]
        if not (np.isfinite(x).all() and np.isfinite(rho).all()
                and np.isfinite(s.v[:n][fl]).all()):
            raise CoupledDiverged(f"non-finite fluid state at step {step}")
        rel = rho / self.plan["rho"] - 1.0
        i = int(np.argmax(np.abs(rel)))
        if abs(rel[i]) > self.band_ratio:
            raise CoupledDiverged(
                f"fluid density deviates by {rel[i]:+.3f} from rho0 at step {step} (> "
                f"fluid.density_band {self.band_ratio}): fluid particle {i} at x = "
                f"({x[i, 0]:.4g}, {x[i, 1]:.4g}) m")
        lo, hi = br.lo, br.lo + br.box
        if (x < lo).any() or (x > hi).any():
            raise CoupledDiverged(f"a fluid particle left the SPH domain at step {step}")
        inside, worst = disc_census(s.kind, s.x, n, br.xb, br.rb, br.m_band, br.sph_radius)
        if inside > self.census_worst[0] or worst > self.census_worst[1]:
            self.census_worst = (max(inside, self.census_worst[0]),
                                 max(worst, self.census_worst[1]))
        res = self.I.sum(axis=0)
        p = self.fluid_momentum()
        row = {"step": step, "time": float(self.O.time),
               "fluid_volume": float(DEPTH * (s.m[:n][fl] / rho).sum()),
               "rho_min_rel": float(rel.min()), "rho_max_rel": float(rel.max()),
               "p_mean": float(s.p[:n][fl].mean()), "p_max": float(s.p[:n][fl].max()),
               "n_inside_discs": int(inside), "max_overlap": float(worst),
               "impulse_residual": float(np.abs(res).max()), "impulse_scale": float(self.I_abs[0]),
               "fluid_momentum_x": float(p[0]), "fluid_momentum_y": float(p[1]),
               "band": int(br.m_band)}
        self.record_extra(row)
        if self.rec is not None:
            self.frec.write(row)
        return row

    # ------------------------------------------------------------------ reporting
    def rebind(self, O) -> None:
        self.O = O

    def save(self, path) -> None:  # pragma: no cover - refused by check_common
        raise RuntimeError("DEM-type coupled runs do not checkpoint")

    def load(self, path, O) -> None:  # pragma: no cover - refused by check_common
        raise RuntimeError("DEM-type coupled runs do not resume")

    def meta(self) -> dict:
        br = self.br
        n = max(br.timed_steps, 1)
        cost = {k: 1e3 * v / n for k, v in br.timers.items()}
        s = br.state
        fl = s.kind[: self.n_own] == 0
        rho = s.rho[: self.n_own][fl]
        plan = {k: v for k, v in self.plan.items() if k not in ("dt_limits", "dt_dem_limits")}
        plan["dt_limits"] = dict(self.plan["dt_limits"])
        plan["dt_dem_limits"] = dict(self.plan["dt_dem_limits"])
        res = self.I.sum(axis=0)
        return {"sph_plan": plan, "cost_ms_per_yade_step": cost,
                "particles_sph": int(fl.sum()), "particles_sph_boundary": int((~fl).sum()),
                "particles_dem": len(self.info["particle_ids"]),
                "coupled_bodies": int(br.m_band), "fluid_steps": int(self.fluid_steps),
                "fluid_rho_rel_range": [float(rho.min() / self.plan["rho"] - 1.0),
                                        float(rho.max() / self.plan["rho"] - 1.0)],
                "impulse_balance": dict(zip(IMPULSE_ROWS, self.I.tolist(), strict=True)),
                "impulse_residual_rel": float(np.abs(res).max() / max(self.I_abs[0], 1e-300)),
                "fluid_momentum_change": (self.fluid_momentum() - self.p0).tolist(),
                # what YADE was handed minus what the fluid gave: the hand-back's own error
                "handed_minus_solids": (self.I_handed - self.I[3]).tolist(),
                "max_inside_discs": int(self.census_worst[0]),
                "max_overlap_rel": float(self.census_worst[1])}
