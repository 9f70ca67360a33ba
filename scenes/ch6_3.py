"""Coupled SPH-DEM scene families (issue 5).

This module imports nothing of ``sph_plugin`` at import time: a DEM-only scene never loads the
SPH code (the imports are inside the functions that build the coupled scene).

``sph_pure_shear`` - thesis 6.3 (Figs 6-4 .. 6-7), SI units, 2D (YADE x-y plane, depth dx):

* an nx x ny block of equal SPH particles on a regular triangular lattice (spacing dx, rows
  dy = dx sqrt(3)/2), surrounded on each side by ``block.layers`` layers of DEM particles (YADE
  spheres, radius dx/2, the same lattice continued): four boundary groups (bottom, top, left,
  right). The top and bottom rows extend past the corners (``block.extension`` sites beyond the
  side layers); where groups overlap at the corners they do not interact (thesis: the DEM
  particles of different boundaries do not interact).
* SPH-type coupling (``coupling.bridge.CouplingBridge``): every boundary particle near the
  fluid is a virtual SPH particle (density, pressure and viscous sums) and receives the SPH
  force, which YADE's NewtonIntegrator applies (``setPermF``). Coupling interval k =
  ``fluid.coupling_interval`` (default 1: the same dt on both sides): the fluid sub-cycles k
  steps dt per YADE step k dt, the group bodies drift with their velocity between sub-steps,
  the mean fluid force of the interval is handed back once and drives the wall control.
* Boundary particles slide freely along their wall (tangential motion by the SPH forces, in
  YADE). Normal to the wall they move with their wall (each group is a rigid "soft-bonded
  wall" row: the normal force handed to YADE is m_i x the group's normal acceleration). This
  replaces the thesis's elastic particle-wall contact by its stiff limit (deviation, stated).
* Top and bottom walls are displacement-controlled: they move towards each other at
  ``rate_factor x sigma_diff/(4 mu) x H0/2`` each, after a linear velocity ramp over
  ``ramp_strain``. Left and right walls are force-controlled: the force the fluid exerts on the
  top and bottom groups is recorded each step, sigma_yy = mean of the two / current width
  (low-pass over ``filter_steps`` fluid steps), and the side walls push with
  ``(sigma_yy - sigma_diff) x current height``, so that sigma_yy - sigma_xx = sigma_diff; the
  side group (mass x ``wall_mass_factor``) moves by Newton's law under that force and the SPH
  force on it.
* Walls are YADE boxes that carry no contacts: they move with their group, and their permanent
  force is the force of the fluid on the group (what the recorder writes as ``<wall>_force``);
  ``<wall>_pos`` is the fluid surface (half a spacing outside the last fluid row).
* Strain (analysis): natural strains from the wall positions, eps_xx = ln(Lx/Lx0),
  eps_yy = ln(Ly/Ly0); the thesis's eps = eps_xx - eps_yy; for an incompressible Newtonian
  fluid in plane-strain pure shear sigma_diff = 2 mu d(eps_xx - eps_yy)/dt = 4 mu |d eps_yy/dt|.

Scaling: :func:`sph_pure_shear_plan` (density scaling to a block Reynolds number,
sound speed from a bulk modulus of ``bulk_over_stress x max(sigma_diff, mean_stress +
sigma_diff/2)``); a plan needing more than
``run.max_steps`` is refused before anything runs (exit code 2) with the estimated steps.
"""

from __future__ import annotations

import math
import time
from collections import deque

import numpy as np

from scenes.registry import RUN_KEYS, ConfigError, Family

GROUPS = ("bottom", "top", "left", "right")
AXIS = (1, 1, 0, 0)  # wall normal axis of each group
SIGN = (-1.0, 1.0, -1.0, 1.0)  # outward normal of each group along its axis


class CoupledRefused(ValueError):
    """The runner maps ``refused = True`` to exit code 2 (refused before running)."""

    refused = True


class CoupledDiverged(RuntimeError):
    """The runner maps ``diverged = True`` to exit code 3 (a guard fired)."""

    diverged = True


# largest YADE step of the ch. 6.3 boundary particles, in units of rho h^2 / mu: YADE integrates
# their viscous coupling to the fluid explicitly with k dt (multi-rate). Measured on the quick
# block (dt = 0.125 rho h^2/mu): k dt = 0.25 and 0.5 ran, 0.75 and 1.0 diverged within 100 steps.
DT_DEM_MAX_VISCOUS = 0.5


def sph_pure_shear_plan(spec: dict) -> dict:
    """Physical parameters, time step and step count of a chapter-6.3 pure-shear run (SI).

    Block: nx x ny fluid particles on a triangular lattice (spacing dx = width / nx, row
    distance dy = dx sqrt(3)/2), height ny dy. Expected rates (incompressible plane strain,
    sigma_diff = 4 mu |d eps_yy/dt| = 2 mu d(eps_xx - eps_yy)/dt): rate_yy = sigma_diff/(4 mu).
    Density: ``fluid.density`` [kg/m^3] if given (1000 = the thesis, no scaling), else the
    density ``fluid.reynolds_reference`` (a viscosity and differential stress) would get, else
    density
    (mass) scaling to the block Reynolds number ``fluid.reynolds`` = rho rate_yy W H / mu.
    Sound speed from the bulk modulus K = rho c0^2 = bulk_over_stress x the largest stress in
    the block, max(sigma_diff, mean_stress + sigma_diff/2) (density varies by
    ~1/bulk_over_stress). The absolute pressure counts, not only the differential stress: the
    mean stress is carried as background pressure, and a particle whose kernel is not filled
    (the corners, where two boundary groups meet) feels a net force ~ p/rho that its density
    change p/K must balance. With K = 100 sigma_diff, mean stress 25 sigma_diff (quick case
    mu1000_s40) gave p/K = 0.25 and the bottom-left corner particle lost 20 % of its density
    (the guard stopped the run at eps = 0.098); with this K, 0.9 %.
    dt = dt_factor x min(CFL 0.25 h/(c0 + u), viscous 0.125 h^2 rho/mu): the limits of
    sph_plugin.timestep (Morris 1997), checked against it by the family. Steps: the ramp
    costs half its length, then final_strain of eps_xx - eps_yy at 2 rate_yy.
    Coupling interval k = ``fluid.coupling_interval`` (default 1; integer >= 1, ConfigError
    otherwise): k fluid steps dt per YADE step k dt. ``steps`` counts YADE steps (= the
    runner's run.steps, coupling intervals), ``fluid_steps`` = k x steps the fluid steps.
    """
    b, f, ld = spec["block"], spec["fluid"], spec["loading"]
    width = float(b["width"])
    dx = width / b["nx"]
    dy = dx * math.sqrt(3.0) / 2.0
    height = b["ny"] * dy
    h = b["h_over_dx"] * dx
    mu = float(f["viscosity"])
    sd = float(ld["differential_stress"])
    rate_yy = sd / (4.0 * mu)
    if "density" in f:
        rho = float(f["density"])
        scaling = "none" if rho == 1000.0 else "fixed"
    elif "reynolds_reference" in f:  # the density the reference case gets (fixed across cases)
        ref = f["reynolds_reference"]
        mu_r = float(ref["viscosity"])
        rate_r = float(ref["differential_stress"]) / (4.0 * mu_r)
        rho = f["reynolds"] * mu_r / (rate_r * width * height)
        scaling = "fixed"
    else:
        rho = f["reynolds"] * mu / (rate_yy * width * height)
        scaling = "reynolds"
    bulk = f["bulk_over_stress"] * max(sd, float(ld["mean_stress"]) + 0.5 * sd)
    c0 = math.sqrt(bulk / rho)
    u = rate_yy * max(width, height)
    lim = {"cfl": 0.25 * h / (c0 + u), "viscous": 0.125 * h * h * rho / mu}
    crit = min(lim, key=lim.get)
    dt = f["dt_factor"] * lim[crit]
    t_end = (ld["final_strain"] + 0.5 * ld["ramp_strain"]) / (2.0 * rate_yy)
    k = f.get("coupling_interval", 1)
    if isinstance(k, bool) or not isinstance(k, int) or k < 1:
        raise ConfigError(f"fluid.coupling_interval = {k!r}: must be an integer >= 1 (fluid "
                          "sub-steps per YADE step)")
    steps = int(math.ceil(t_end / (k * dt)))
    return {
        "dx": dx, "dy": dy, "width": width, "height": height, "h": h, "rho": rho,
        "scaling": scaling, "reynolds": rho * rate_yy * width * height / mu, "c0": c0,
        "bulk_modulus": bulk, "rate_yy": rate_yy, "flow_speed": u, "dt": dt,
        "dt_criterion": crit, "dt_limits": lim, "t_end": t_end,
        "interval": k, "dt_dem": k * dt, "dt_dem_max": DT_DEM_MAX_VISCOUS * h * h * rho / mu,
        "steps": steps, "fluid_steps": k * steps,
        "ramp_steps": int(math.ceil(ld["ramp_strain"] / (2.0 * rate_yy) / dt)),
    }


def _offset(j: int, dx: float) -> float:
    return 0.5 * dx if j % 2 == 0 else dx


def lattice_sites(plan: dict, nx: int, ny: int, layers: int, ext: int) -> dict:
    """Fluid and boundary-group positions (N, 2) [m] of the triangular lattice."""
    dx, dy = plan["dx"], plan["dy"]
    fluid = [(_offset(j, dx) + i * dx, (j + 0.5) * dy) for j in range(ny) for i in range(nx)]
    left = [(_offset(j, dx) - k * dx, (j + 0.5) * dy) for j in range(ny)
            for k in range(1, layers + 1)]
    right = [(_offset(j, dx) + (nx - 1 + k) * dx, (j + 0.5) * dy) for j in range(ny)
             for k in range(1, layers + 1)]
    span = layers + ext
    bottom = [(_offset(j, dx) + i * dx, (j + 0.5) * dy) for j in range(-layers, 0)
              for i in range(-span, nx + span)]
    top = [(_offset(j, dx) + i * dx, (j + 0.5) * dy) for j in range(ny, ny + layers)
           for i in range(-span, nx + span)]
    return {"fluid": np.array(fluid), "bottom": np.array(bottom), "top": np.array(top),
            "left": np.array(left), "right": np.array(right)}


def build_sph_pure_shear(spec, O, packing) -> dict:
    """YADE side of the ch. 6.3 scene: boundary groups and walls (the fluid lives in the
    stepper). Refuses (CoupledRefused) a plan beyond run.max_steps or with c0 < 10 x flow."""
    from yade import utils
    from yade.wrapper import FrictMat

    from yade_scripts import engines as eng

    plan = sph_pure_shear_plan(spec)
    b = spec["block"]
    if plan["fluid_steps"] > spec["run"]["max_steps"]:
        raise CoupledRefused(
            f"refused: the plan needs {plan['fluid_steps']} fluid steps (dt = {plan['dt']:.3g} s "
            "limited by "
            f"the {plan['dt_criterion']} criterion, t_end = {plan['t_end']:.3g} s, rho = "
            f"{plan['rho']:.3g} kg/m^3, Re = {plan['reynolds']:.2g}) > run.max_steps = "
            f"{spec['run']['max_steps']}; use density scaling (fluid.reynolds)")
    if plan["dt_dem"] > plan["dt_dem_max"] * (1.0 + 1e-9):
        k_max = int(plan["dt_dem_max"] / plan["dt"] * (1.0 + 1e-9))
        raise CoupledRefused(
            f"refused: fluid.coupling_interval = {plan['interval']}: the YADE step k dt = "
            f"{plan['dt_dem']:.3g} s exceeds {plan['dt_dem_max']:.3g} s = 0.5 rho h^2/mu, the "
            "explicit limit of the boundary particles' viscous coupling to the fluid (measured: "
            "0.75 and 1.0 rho h^2/mu diverged); use coupling_interval <= "
            f"{max(k_max, 1)}")
    if plan["c0"] < 10.0 * plan["flow_speed"]:
        raise CoupledRefused(
            f"refused: c0 = {plan['c0']:.3g} m/s < 10 x flow speed {plan['flow_speed']:.3g} m/s "
            "(weak compressibility violated): raise fluid.bulk_over_stress")
    sites = lattice_sites(plan, b["nx"], b["ny"], b["layers"], b.get("extension", 3))
    dx, dy = plan["dx"], plan["dy"]
    depth = dx
    mass = depth * plan["rho"] * dx * dy  # a boundary particle weighs as much as a fluid one
    # the boundary groups interact with the fluid only: no disc-wall contacts in YADE
    O.engines = eng.frictional_engines(box_contacts=False)
    mat = O.materials.append(FrictMat(density=plan["rho"], young=1e6, poisson=0.3,
                                      frictionAngle=0.0))
    groups, ids, tags = {}, [], []
    for g, name in enumerate(GROUPS):
        gid = []
        for x, y in sites[name]:
            body = utils.sphere((float(x), float(y), 0.0), 0.5 * dx, material=mat)
            body.state.mass = mass
            body.state.blockedDOFs = "zXYZ"
            body.groupMask = 0  # no DEM contact: groups do not interact (nor within a group)
            gid.append(O.bodies.append(body))
        groups[name] = gid
        ids += gid
        tags += [g] * len(gid)
    W, H = plan["width"], plan["height"]
    faces = {"bottom": 0.0, "top": H, "left": 0.25 * dx, "right": W + 0.25 * dx}
    walls = {}
    for name, axis in zip(GROUPS, AXIS, strict=True):
        c = [0.5 * W, 0.5 * H, 0.0]
        c[axis] = faces[name]
        half = [0.5 * W + 6 * dx, 0.5 * H + 6 * dx, 2 * dx]
        half[axis] = 0.01 * dx
        wall = utils.box(center=tuple(c), extents=tuple(half), fixed=True, material=mat)
        wall.groupMask = 0
        walls[name] = [O.bodies.append(wall), axis, 0.0, False]
    O.dt = plan["dt"] * plan["interval"]
    return {
        "walls": walls,
        "particle_ids": ids,
        "tags": tags,
        "groups": groups,
        "faces0": faces,
        "fluid_n": int(len(sites["fluid"])),
        "depth": depth,
        "boundary_mass": mass,
        "plan": plan,
        "domain": [-W, 2 * W, -H, 2 * H],
    }


def attach_sph_pure_shear(spec, info) -> list:
    return []  # the walls are driven by the stepper (they need the SPH forces of each step)


class PureShearStepper:
    """One coupled step of the ch. 6.3 scene: replaces ``O.step()`` in the runner.

    ``step()``; ``save(path)`` / ``load(path, O)`` (numpy state in an .npz next to the YADE
    checkpoint; ``load`` rebuilds the bridge, as the runner reloads after every checkpoint);
    ``meta()`` (time step, plan, cost split) for meta.json."""

    def __init__(self, spec, info, O):
        import numba

        # numba's OpenMP layer on 2 threads next to YADE segfaulted in O.step() (measured,
        # coupling/cases.py): one numba thread in coupled runs
        numba.set_num_threads(1)
        self.spec, self.info, self.O = spec, info, O
        self.plan = plan = info["plan"]
        ld = spec["loading"]
        self.interval = int(plan["interval"])
        self.dt = plan["dt"] * self.interval  # YADE step = one coupling interval [s]
        self.sd = float(ld["differential_stress"])
        self.depth = float(info["depth"])
        self.v_wall = ld["rate_factor"] * plan["rate_yy"] * plan["height"] / 2.0
        self.ramp_t = ld["ramp_strain"] / (2.0 * plan["rate_yy"])
        # low-pass of the measured sigma_yy over filter_steps fluid steps (the same time constant
        # for every coupling interval k; the filter is updated once per YADE step k dt)
        self.alpha = min(1.0, self.interval / ld["filter_steps"])
        self.mass = float(info["boundary_mass"])
        self.bids = [int(i) for g in GROUPS for i in info["groups"][g]]
        self.gid = np.concatenate([np.full(len(info["groups"][g]), k, dtype=np.int64)
                                   for k, g in enumerate(GROUPS)])
        self._axis = np.array(AXIS, dtype=np.int64)
        self._sign = np.array(SIGN)
        self.gmass = np.array([self.mass * len(info["groups"][g]) for g in GROUPS])
        self.gmass[2:] *= ld.get("wall_mass_factor", 1.0)
        self.row_of = {b: k for k, b in enumerate(self.bids)}
        self.F = np.zeros((len(self.bids), 3))
        self.wall_ids = [info["walls"][g][0] for g in GROUPS]
        self.faces0 = np.array([info["faces0"][g] for g in GROUPS])
        self.u = np.zeros(4)  # outward normal velocity of each group (v_{n-1/2})
        self.disp = np.zeros(4)  # outward displacement of each group
        self.sigma_yy = float(ld["mean_stress"])  # filtered measured sigma_yy [Pa]
        self.fn = np.zeros(4)
        self.step_count = 0
        self.acc_timers = {}
        self.check_every = int(spec["run"]["record_every"])
        x = lattice_sites(plan, spec["block"]["nx"], spec["block"]["ny"],
                          spec["block"]["layers"], spec["block"].get("extension", 3))["fluid"]
        self._make_bridge(x, np.zeros_like(x), np.full(len(x), plan["rho"]))

    # ------------------------------------------------------------------ set-up
    def _config(self):
        from sph_plugin.config import Domain, SPHConfig
        from sph_plugin.timestep import TimestepControl, estimate_dt

        p, f = self.plan, self.spec["fluid"]
        W, H = p["width"], p["height"]
        ctl = TimestepControl(factor=f["dt_factor"])
        cfg = SPHConfig(domain=Domain((-0.6 * W, -0.6 * H), (1.6 * W, 1.6 * H), (False, False)),
                        h=p["h"], c0=p["c0"], rho0=p["rho"],
                        background_pressure=float(self.spec["loading"]["mean_stress"]),
                        viscosity=f["viscosity_model"], timestep=ctl,
                        boundary_velocity=f.get("boundary_velocity", "noslip"),
                        av_alpha=f.get("av_alpha", 0.0), xsph_eps=f.get("xsph_eps", 0.0))
        # the step of the plan (known before the run) is the one sph_plugin's controller picks
        dt, crit = estimate_dt(p["h"], p["c0"], p["flow_speed"], f["viscosity"] / p["rho"], (),
                               ctl)
        if abs(dt - p["dt"]) > 1e-9 * dt or crit != p["dt_criterion"]:
            raise CoupledRefused(f"plan dt {p['dt']:.6g} ({p['dt_criterion']}) differs from "
                                 f"sph_plugin.timestep {dt:.6g} ({crit})")
        return cfg

    def _make_bridge(self, x, v, rho):
        from coupling.bridge import CouplingBridge
        from sph_plugin.state import FLUID, make_particles

        p = self.plan
        fluid = make_particles(x, FLUID, p["rho"], p["rho"] * p["dx"] * p["dy"],
                               float(self.spec["fluid"]["viscosity"]), v=v)
        fluid.rho[:] = rho
        self.br = CouplingBridge(self.O, fluid, self._config(), self.bids, coupling="sph",
                                 dt=p["dt"], band_every=self.spec["fluid"].get("band_every", 10),
                                 depth=self.depth, interval=self.interval,
                                 # the lattice volume, not the bridge's default (the mean m/rho
                                 # of the fluid it is given): rebuilt from a checkpoint, that
                                 # mean differs (rho != rho0) and so did every virtual mass
                                 virtual_volume=p["dx"] * p["dy"])
        self.br.step_count = self.step_count
        self._band_ref = None
        self._set_perm_f = self.O.forces.setPermF
        self._walls = [self.O.bodies[i] for i in self.wall_ids]

    def rebind(self, O) -> None:
        self.O = O

    # ------------------------------------------------------------------ state
    def lengths(self) -> tuple[float, float]:
        f = self.faces0 + np.array(SIGN) * self.disp
        return f[3] - f[2], f[1] - f[0]

    def save(self, path) -> None:
        br = self.br
        n = br.n_own
        self._add_timers()
        np.savez(path, x=br.state.x[:n], v=br.state.v[:n], rho=br.state.rho[:n], u=self.u,
                 disp=self.disp, sigma_yy=self.sigma_yy, step_count=self.step_count,
                 band_ids=np.array(br.band_ids, dtype=np.int64),
                 timers=np.array([self.acc_timers.get(k, 0.0) for k in _TIMER_KEYS]))

    def load(self, path, O) -> None:
        d = np.load(path)
        self.O = O
        self.u, self.disp = d["u"].copy(), d["disp"].copy()
        self.sigma_yy = float(d["sigma_yy"])
        self.step_count = int(d["step_count"])
        self.acc_timers = dict(zip(_TIMER_KEYS, d["timers"].tolist(), strict=True))
        self._make_bridge(d["x"], d["v"], d["rho"])
        # the band of the saved step (not a fresh selection): same virtual rows in the same order
        # as the uninterrupted run; with the neighbour rows sorted by index (sph_plugin.
        # neighbours) the resumed run then adds in the same order (measured: bit-identical)
        if "band_ids" in d:
            self.br.set_band(d["band_ids"].tolist())
        else:
            self.br.refresh_band()

    def _add_timers(self):
        br = self.br
        for k, val in br.timers.items():
            self.acc_timers[k] = self.acc_timers.get(k, 0.0) + val
        self.acc_timers["steps"] = self.acc_timers.get("steps", 0.0) + br.timed_steps
        br.reset_timers()

    # ------------------------------------------------------------------ one step
    def _band_rows(self):
        br = self.br
        rows = np.array([self.row_of[b] for b in br.band_ids], dtype=np.int64)
        self._band_rows_all = rows
        self._band_group = self.gid[rows]
        self._band_ref = br.band_ids

    def step(self) -> None:
        """One coupling interval: k fluid sub-steps (``CouplingBridge.advance_fluid``), then the
        wall control from the interval's mean fluid force, hand-back, one YADE step k dt."""
        from sph_plugin.groups import assemble_group_forces, group_normal_forces

        br, dt = self.br, self.dt
        tb = time.perf_counter()
        if br.step_count % br.band_every == 0:
            br.refresh_band()
        if br.band_ids is not self._band_ref:
            self._band_rows()
        br.timers["band"] += time.perf_counter() - tb
        br.advance_fluid()
        t0 = time.perf_counter()
        fband = br.fmean
        # outward normal force of the fluid on each group [N]
        group_normal_forces(fband, br.m_band, self._band_group, self._axis, self._sign, self.fn)
        fn = self.fn.tolist()
        Lx, Ly = self.lengths()
        s_yy = (fn[0] + fn[1]) / (2.0 * Lx * self.depth)
        self.sigma_yy += self.alpha * (s_yy - self.sigma_yy)
        t_half = (self.step_count + 0.5) * dt
        ramp = min(1.0, t_half / self.ramp_t) if self.ramp_t > 0 else 1.0
        u_old = self.u
        u = u_old.tolist()
        f_side = (self.sigma_yy - self.sd) * Ly * self.depth  # inward push of each side wall
        g2, g3 = float(self.gmass[2]), float(self.gmass[3])
        # top and bottom move inwards; the sides by Newton's law under fluid force and push
        u_new = np.array([-self.v_wall * ramp, -self.v_wall * ramp,
                          u[2] + dt * (fn[2] - f_side) / g2, u[3] + dt * (fn[3] - f_side) / g3])
        # tangential: the fluid force; normal: the particles move with their wall
        assemble_group_forces(fband, br.m_band, self._band_rows_all, self.gid, self._axis,
                              self._sign, self.mass, u_old, u_new, dt, self.F)
        deque(map(self._set_perm_f, self.bids, self.F.tolist()), 0)
        un = u_new.tolist()
        for k in range(4):
            fw = [0.0, 0.0, 0.0]
            fw[AXIS[k]] = SIGN[k] * fn[k]
            self._set_perm_f(self.wall_ids[k], tuple(fw))
            vw = [0.0, 0.0, 0.0]
            vw[AXIS[k]] = SIGN[k] * un[k]
            self._walls[k].state.vel = tuple(vw)
        self.u = u_new
        self.disp += dt * u_new
        br.yade_step(t0)  # the bridge's YADE is this scene's O
        self.step_count += 1
        if self.step_count % self.check_every == 0:
            self.check()

    def check(self) -> None:
        """Fluid guards: finite state, density within 20 % of rho0, inside the SPH domain."""
        br = self.br
        n = br.n_own
        x, v, rho = br.state.x[:n], br.state.v[:n], br.state.rho[:n]
        if not (np.isfinite(x).all() and np.isfinite(v).all() and np.isfinite(rho).all()):
            raise CoupledDiverged(f"non-finite fluid state at step {self.step_count}")
        rel = np.abs(rho / self.plan["rho"] - 1.0)
        i = int(np.argmax(rel))
        if rel[i] > 0.2:
            raise CoupledDiverged(f"fluid density deviates by {rel[i]:.2f} from rho0 at step "
                                  f"{self.step_count}: fluid particle {i} at x = "
                                  f"({x[i, 0]:.4g}, {x[i, 1]:.4g}) m")
        lo, hi = br.lo, br.lo + br.box
        if (x < lo).any() or (x > hi).any():
            raise CoupledDiverged(f"a fluid particle left the SPH domain at step "
                                  f"{self.step_count}")

    # ------------------------------------------------------------------ reporting
    def meta(self) -> dict:
        self._add_timers()
        n = max(self.acc_timers.get("steps", 0.0), 1.0)
        cost = {k: 1e3 * self.acc_timers.get(k, 0.0) / n for k in _TIMER_KEYS[:-1]}
        br = self.br
        rho = br.state.rho[: br.n_own]
        return {"sph_plan": self.plan, "cost_ms": cost, "particles_sph": int(br.n_own),
                "particles_dem": len(self.bids), "coupled_bodies": int(br.m_band),
                "fluid_rho_rel_range": [float(rho.min() / self.plan["rho"] - 1.0),
                                        float(rho.max() / self.plan["rho"] - 1.0)]}


_TIMER_KEYS = ("band", "exchange", "sph", "handback", "yade", "steps")


def stepper_sph_pure_shear(spec, info, O) -> PureShearStepper:
    return PureShearStepper(spec, info, O)


def _derive_steps(spec: dict) -> None:
    """run.steps from the plan; with ``run.min_records``, record_every lowered so that a short
    run (large dt) still writes that many records (a steady-rate fit needs them)."""
    r = spec["run"]
    r["steps"] = steps = sph_pure_shear_plan(spec)["steps"]
    if "min_records" in r:
        r["record_every"] = max(1, min(int(r["record_every"]), steps // int(r["min_records"])))


# no packing (the SPH lattice is built by the family); steps follow from the SPH time step
SPH_PURE_SHEAR = Family(
    "sph_pure_shear", build_sph_pure_shear, attach_sph_pure_shear,
    {"block": ("width", "nx", "ny", "layers", "h_over_dx"),
     "fluid": ("viscosity", "bulk_over_stress", "viscosity_model", "dt_factor"),
     "loading": ("differential_stress", "mean_stress", "rate_factor", "ramp_strain",
                 "final_strain", "filter_steps"),
     "run": tuple(k for k in RUN_KEYS if k not in ("dt_factor", "newton_damping")),
     "guards": ("max_speed",)},
    stepper=stepper_sph_pure_shear, derive=_derive_steps, uses_packing=False,
    checks_own_steps=True)
