"""Chapter 6.5 scene family (issue 14): hydraulic fracturing by a viscous fluid, SPH-DEM, SI.

``sph_hydrofrac`` (thesis 6.5, Figs 6-12 .. 6-17), 2D per unit depth (scenes/ch6_dem.py):

* a bonded DEM block ``packing.width`` x ``packing.height`` (random polydisperse packing,
  thesis LSM central bonds, ``material.bond_model: lsm_central``) between four YADE walls:
  top and bottom fixed, left and right force-controlled with ``loading.confining_stress`` x
  the block height (ramped in over ``loading.t0`` steps; thesis: "side walls force
  controlled");
* a notch at the top centre, ``pump.notch_width`` wide and ``pump.notch_depth`` deep (the
  discs overlapping it removed); its bottom ``tip0 = height - notch_depth`` is the initial
  crack tip (thesis: y = 4.25 in a block we read as 5 cm tall: 42.5 mm);
* the notch and a column above it (``pump.column_height``, the pump) filled with fluid
  particles on a square lattice of spacing ``fluid.dx`` anchored at the notch bottom; the
  column's side borders are fixed SPH boundary particles (``layers_needed`` layers, starting
  at the first lattice row at or above the block top), its top border (the piston: as many
  layers) moves down at ``pump.piston_speed`` after a linear ramp over ``pump.ramp_time``;
  the kinds of boundary particle do not interact with each other (SPH boundaries never do);
* DEM-type coupling between fluid and discs; the walls do not act on the fluid (none touches
  it: the top wall lies under the column, and the fluid only meets rock, column borders and
  piston).

The run lasts ``pump.ramp_time / 2 + pump.travel / pump.piston_speed`` [s]. Records: the
piston's position and the fluid's force on it (per depth; its pressure = force / notch width)
and on the whole pump (piston + column borders: ``pump_pressure``, the pump's push),
the mean fluid pressure in the notch (fluid below the block top), the fluid volume against the
swept volume, the fluid particles that left the notch through the rock (``n_outside``: centre
more than one particle radius beyond the original notch walls or bottom) or through the pump
(``n_escaped``: above the piston or in the column's borders), on top of the
common fluid records (scenes/ch6_dem.py).
"""

from __future__ import annotations

import math

import numpy as np

from scenes import ch6_dem as cd
from scenes.registry import ConfigError, Family

GEOM_KEYS = ("notch_width", "notch_depth", "column_height", "piston_speed", "ramp_time",
             "travel")


def geometry(spec: dict) -> dict:
    """Notch, column and lattice of a spec (SI): ``x0`` (notch left edge), ``xc``, ``tip0``,
    ``top`` (block top), ``rows`` (fluid rows), ``cols`` (fluid columns), ``y_fluid_top``,
    ``layers`` (boundary layers), ``side_y0`` (lowest side-border row's lower edge)."""
    p, pk, f = spec["pump"], spec["packing"], spec["fluid"]
    dx = float(f["dx"])
    w, hgt = float(pk["width"]), float(pk["height"])
    wn, dn = float(p["notch_width"]), float(p["notch_depth"])
    cols = int(round(wn / dx))
    tip0 = hgt - dn
    rows = int(round((dn + float(p["column_height"])) / dx))
    layers = cd.boundary_layers(float(f["h_over_dx"]) * dx, dx)
    j0 = int(math.ceil((hgt - tip0) / dx - 0.5 - 1e-9))  # first row centre >= block top
    return {"dx": dx, "width": w, "height": hgt, "x0": 0.5 * (w - wn), "xc": 0.5 * w,
            "notch_width": wn, "tip0": tip0, "top": hgt, "rows": rows, "cols": cols,
            "y_fluid_top": tip0 + rows * dx, "layers": layers, "side_y0": tip0 + j0 * dx}


def hydrofrac_plan(spec: dict) -> dict:
    """:func:`scenes.ch6_dem.time_plan` of the run: flow speed = the piston speed x the
    notch width in spacings (the column's flux through a crack one particle wide), duration
    ramp/2 + travel / piston speed."""
    p = spec["pump"]
    g = geometry(spec)
    v = float(p["piston_speed"])
    t_end = 0.5 * float(p["ramp_time"]) + float(p["travel"]) / v
    plan = cd.time_plan(spec, v * g["cols"], t_end)
    plan["geometry"] = g
    return plan


def fluid_sites(g: dict, pos=None, rad=None) -> dict:
    """(N, 2) positions [m] of the fluid, the column's side borders and the piston.

    Fluid: the lattice in the notch rectangle and the column; with the discs (``pos``,
    ``rad``: those left after :func:`notch_discs`) also the lattice sites of the void around
    the rectangle that the discs leave (the notch walls are rough: the removed discs leave
    pockets up to a disc diameter deep), found by a flood fill from the rectangle's sites over
    lattice neighbours whose fluid disc (radius dx/2) overlaps no rock disc, inside the block
    top and within 2 r_max of the rectangle. Without that fill the fluid started with gaps of
    up to a disc diameter to the rock, expanded into them as a free surface and tore (smoke
    runs, issue 14)."""
    from collections import deque

    from scipy.spatial import cKDTree

    from sph_plugin.boundaries import lattice

    dx, x0, wn, n = g["dx"], g["x0"], g["notch_width"], g["layers"]
    top = g["y_fluid_top"]
    fluid = lattice((x0, g["tip0"]), (x0 + wn, top), dx)
    if pos is not None and len(pos):
        # sites whose fluid disc overlaps a rock disc are left out
        tree0 = cKDTree(pos)
        rs0 = 0.5 * dx
        clear = np.array([all(np.hypot(*(pos[k] - p)) >= rad[k] + rs0 for k in
                              tree0.query_ball_point(p, float(np.max(rad)) + rs0))
                          for p in fluid])
        fluid = fluid[clear]
        rm = 2.0 * float(np.max(rad))
        ni = int(math.ceil(rm / dx))
        ii = np.arange(-ni, g["cols"] + ni)
        jj = np.arange(-ni, int(round((g["top"] - g["tip0"]) / dx)))
        cx = x0 + (ii + 0.5) * dx
        cy = g["tip0"] + (jj + 0.5) * dx
        tree = cKDTree(pos)
        rs = 0.5 * dx
        ok = np.zeros((len(ii), len(jj)), bool)
        for a, x in enumerate(cx):
            for b, y in enumerate(cy):
                if y > g["top"]:
                    continue
                near = tree.query_ball_point((x, y), float(np.max(rad)) + rs)
                ok[a, b] = all(np.hypot(*(pos[k] - (x, y))) >= rad[k] + rs for k in near)
        inside = (ii >= 0) & (ii < g["cols"])
        seen = np.zeros_like(ok)
        queue = deque((a, b) for a in np.flatnonzero(inside) for b in np.flatnonzero(jj >= 0)
                      if ok[a, b])
        for a, b in queue:
            seen[a, b] = True
        while queue:
            a, b = queue.popleft()
            for da, db in ((1, 0), (-1, 0), (0, 1), (0, -1)):
                c, d = a + da, b + db
                if 0 <= c < len(ii) and 0 <= d < len(jj) and ok[c, d] and not seen[c, d]:
                    seen[c, d] = True
                    queue.append((c, d))
        extra = [(cx[a], cy[b]) for a, b in zip(*np.nonzero(seen), strict=True)
                 if not (inside[a] and jj[b] >= 0)]
        if extra:
            fluid = np.vstack([fluid, np.array(extra)])
    side_hi = top + 2 * n * dx  # above the piston's start, through its whole travel
    left = lattice((x0 - n * dx, g["side_y0"]), (x0, side_hi), dx)
    right = lattice((x0 + wn, g["side_y0"]), (x0 + wn + n * dx, side_hi), dx)
    piston = lattice((x0, top), (x0 + wn, top + n * dx), dx)
    return {"fluid": fluid, "sides": np.vstack([left, right]), "piston": piston}


def notch_discs(pos, rad, g: dict) -> np.ndarray:
    """Mask of the discs that stay: those whose centre lies outside the notch rectangle.
    Discs overlapping its edges stay (they form the notch's rough walls; the fluid sites
    overlapping them are left out, :func:`fluid_sites`): removing every disc that overlaps the
    rectangle left pockets up to a disc diameter wide beyond it, a void the pump had to fill
    before any pressure built (smoke runs: the notch 40 % wider than its fluid)."""
    x, y = pos[:, 0], pos[:, 1]
    inside = (np.abs(x - g["xc"]) < 0.5 * g["notch_width"]) & (y > g["tip0"])
    return ~inside


def check_hydrofrac(spec: dict, where: str) -> None:
    cd.check_common(spec, where)
    g = geometry(spec)
    p = spec["pump"]
    for key, val in (("notch_width", p["notch_width"]), ("notch_depth", p["notch_depth"])):
        if abs(val / g["dx"] - round(val / g["dx"])) > 1e-6 or round(val / g["dx"]) < 2:
            raise ConfigError(f"{where}: pump.{key} = {val}: must be a multiple (>= 2) of "
                              f"fluid.dx = {g['dx']}")
    if p["notch_depth"] >= spec["packing"]["height"]:
        raise ConfigError(f"{where}: pump.notch_depth = {p['notch_depth']} must be < "
                          f"packing.height = {spec['packing']['height']}")
    if p["travel"] >= p["column_height"]:
        raise ConfigError(f"{where}: pump.travel = {p['travel']} must be < pump.column_height"
                          f" = {p['column_height']} (the piston would enter the notch)")


def _derive(spec: dict) -> None:
    spec["run"]["steps"] = hydrofrac_plan(spec)["steps"]


def build_sph_hydrofrac(spec, O, packing) -> dict:
    """YADE side: the notched block, its walls; the fluid lives in the stepper."""
    from yade_scripts import controllers as ctl

    plan = hydrofrac_plan(spec)
    cd.refuse_over_budget(plan, spec)
    g = plan["geometry"]
    pos, rad = np.asarray(packing["pos"]), np.asarray(packing["radius"])
    keep = notch_discs(pos, rad, g)
    pos, rad = pos[keep], rad[keep]
    bmat, wmat = cd.lsm_materials(O, spec, float(rad.mean()))
    pids = cd.add_discs(O, pos, rad, bmat, float(spec["material"]["density"]))
    w, h = g["width"], g["height"]
    t = float(rad.max())
    wall_mass = float(spec["loading"]["wall_mass"])
    walls = {}
    for name, c, half, dyn, axis in (
        ("left", (-t, 0.5 * h, 0), (t, h, 4 * t), True, 0),
        ("right", (w + t, 0.5 * h, 0), (t, h, 4 * t), True, 0),
        ("bottom", (0.5 * w, -t, 0), (1.5 * w, t, 4 * t), False, 1),
        ("top", (0.5 * w, h + t, 0), (1.5 * w, t, 4 * t), False, 1),
    ):
        walls[name] = ctl.make_wall(O, c, half, wmat, dynamic=dyn, axis=axis, mass=wall_mass)
    cd.lsm_engines(O, spec, plan["dt_yade"])
    sites = fluid_sites(g, pos, rad)
    return {
        "fluid_sites": {k: v.tolist() for k, v in sites.items()},
        "walls": {"left": [walls["left"], 0, t, 1], "right": [walls["right"], 0, -t, 1],
                  "bottom": [walls["bottom"], 1, t], "top": [walls["top"], 1, -t]},
        "wall_half": t,
        "particle_ids": pids,
        "tags": [1] * len(pids),
        "bond_constants": cd.lsm_bond_constants(spec),
        "geometry": g,
        "domain": [-w, 2 * w, -h, 2 * h + 0.1],
    }


def attach_sph_hydrofrac(spec, info) -> list:
    """Side walls pushed inwards with confining_stress x the height (fixed top/bottom)."""
    from yade_scripts import controllers as ctl

    wl = info["walls"]
    ld = spec["loading"]
    t = info["wall_half"]
    lids = (wl["bottom"][0], wl["top"][0])
    return [ctl.ForceWall(name, wl[name][0], 0, sign, 0.0, float(ld["confining_stress"]),
                          int(ld["t0"]), lids, 1, 2 * t)
            for name, sign in (("left", 1.0), ("right", -1.0))]


def hooks_sph_hydrofrac(spec, info, O) -> list:
    from yade_scripts import hooks as hk

    g = float(spec["material"].get("damping", 0.0))
    return [hk.LinearDamping(O, info["particle_ids"], g)] if g > 0 else []


class HydrofracStepper(cd.DemTypeStepper):
    """The pump: piston motion and its records (see module doc)."""

    extra_columns = ("piston_y", "piston_force", "piston_pressure", "pump_force",
                     "pump_pressure", "notch_pressure", "n_notch", "swept_volume", "n_outside",
                     "n_escaped")

    def __init__(self, spec, info, O):
        from sph_plugin.state import BOUNDARY, FLUID, ParticleState, make_particles

        plan = hydrofrac_plan(spec)
        g = plan["geometry"]
        self.g = g
        sites = {k: np.asarray(v, float).reshape(-1, 2) for k, v in info["fluid_sites"].items()}
        rho, mu, dx = plan["rho"], plan["mu"], plan["dx"]
        m = rho * dx * dx
        parts = [make_particles(sites["fluid"], FLUID, rho, m, mu),
                 make_particles(sites["sides"], BOUNDARY, rho, m, mu),
                 make_particles(sites["piston"], BOUNDARY, rho, m, mu)]
        state = ParticleState.concatenate(parts)
        n_f, n_s = len(sites["fluid"]), len(sites["sides"])
        self.piston_rows = np.arange(n_f + n_s, n_f + n_s + len(sites["piston"]),
                                     dtype=np.int64)
        # the whole pump: piston and column borders. The fluid at the piston's corners pushes
        # up on the borders beside the piston too (the kernel reaches 3 dx): with a column 3-4
        # particles wide the piston rows alone carried ~70 % of p x width (smoke runs)
        self.pump_rows = np.arange(n_f, n_f + n_s + len(sites["piston"]), dtype=np.int64)
        w, h = g["width"], g["height"]
        cfg = cd.sph_config(spec, plan, (-0.5 * w, -0.5 * h),
                            (1.5 * w, g["y_fluid_top"] + 4 * g["layers"] * dx))
        super().__init__(spec, info, O, state, cfg, plan)
        p = spec["pump"]
        self.v_p = float(p["piston_speed"])
        self.ramp = float(p["ramp_time"])
        self.y_p0 = float(self.br.state.x[self.piston_rows, 1].min())
        self._pf = np.zeros(2)
        self._pf_sum = np.zeros(2)
        self._uf = np.zeros(2)
        self._uf_sum = np.zeros(2)
        self._pf_n = 0

    def piston_speed(self, t: float) -> float:
        """Downward piston speed [m/s] at time t [s] (linear ramp over ramp_time)."""
        return self.v_p * (min(1.0, t / self.ramp) if self.ramp > 0 else 1.0)

    def before_fluid(self, t: float) -> None:
        # the speed at the middle of the interval the fluid is about to take
        tm = t + 0.5 * self.br.interval * self.br.dt
        self.br.state.v[self.piston_rows, 1] = -self.piston_speed(tm)

    def extra(self, br) -> None:
        from coupling.dem_type import row_force

        row_force(br.state.m, br.acc, self.piston_rows, self._pf)
        row_force(br.state.m, br.acc, self.pump_rows, self._uf)
        self._pf_sum += self._pf
        self._uf_sum += self._uf
        self._pf_n += 1

    def record_extra(self, row: dict) -> None:
        g, s, n = self.g, self.br.state, self.n_own
        fl = s.kind[:n] == 0
        x = s.x[:n][fl]
        notch = x[:, 1] < g["top"]
        y_p = float(s.x[self.piston_rows, 1].min())
        fy = self._pf_sum[1] / self._pf_n if self._pf_n else float(self._pf[1])
        uy = self._uf_sum[1] / self._pf_n if self._pf_n else float(self._uf[1])
        self._pf_sum[:] = 0.0
        self._uf_sum[:] = 0.0
        self._pf_n = 0
        r_s = 0.5 * g["dx"]
        outside = ((x[:, 1] < g["tip0"] - r_s)
                   | ((x[:, 1] < g["top"])
                      & (np.abs(x[:, 0] - g["xc"]) > 0.5 * g["notch_width"] + r_s)))
        # fluid above the piston's lowest row or inside the column's borders: through the pump
        xc, half = g["xc"], 0.5 * g["notch_width"]
        escaped = (x[:, 1] > y_p) | ((x[:, 1] > g["top"]) & (np.abs(x[:, 0] - xc) > half))
        row.update({
            "piston_y": y_p,
            # fluid force on the piston per depth [N/m] (mean over the record interval) and
            # the pressure it implies [Pa]
            "piston_force": float(fy), "piston_pressure": float(fy / g["notch_width"]),
            "pump_force": float(uy), "pump_pressure": float(uy / g["notch_width"]),
            "notch_pressure": float(s.p[:n][fl][notch].mean()) if notch.any() else np.nan,
            "n_notch": int(notch.sum()),
            "swept_volume": float(cd.DEPTH * (self.y_p0 - y_p) * g["notch_width"]),
            "n_outside": int(outside.sum()), "n_escaped": int(escaped.sum())})


def stepper_sph_hydrofrac(spec, info, O) -> HydrofracStepper:
    return HydrofracStepper(spec, info, O)


RUN_KEYS_COUPLED = ("steps", "record_every", "events_every", "snapshot_every", "vtk_every",
                    "checkpoint_every", "keep_checkpoints", "progress_seconds", "max_steps",
                    "max_wall_s")
FLUID_KEYS = ("viscosity", "density", "tait_b", "dx", "h_over_dx", "dt_factor",
              "density_band")
COUPLING_KEYS = ("stiffness", "damping_ratio", "drag_factor")
MATERIAL_KEYS = ("bond_model", "stiffness", "break_strain", "density", "damping",
                 "bond_detection_factor", "dt_factor")

SPH_HYDROFRAC = Family(
    "sph_hydrofrac", build_sph_hydrofrac, attach_sph_hydrofrac,
    {"packing": ("width", "height", "r_min", "r_max"), "pump": GEOM_KEYS,
     "fluid": FLUID_KEYS, "coupling": COUPLING_KEYS, "material": MATERIAL_KEYS,
     "loading": ("confining_stress", "wall_mass", "t0", "t1"), "run": RUN_KEYS_COUPLED,
     "guards": ("max_speed",)},
    hooks=hooks_sph_hydrofrac, stepper=stepper_sph_hydrofrac, derive=_derive,
    check=check_hydrofrac, checks_own_steps=True)
