"""Chapter 6.4 scene family (issue 14): three-layer SPH-DEM boudinage, SI.

``sph_boudinage`` (thesis 6.4, Figs 6-9 .. 6-11), 2D per unit depth (scenes/ch6_dem.py):

* three layers between four YADE walls: a viscous SPH layer ``geometry.matrix_thickness``
  thick at the bottom and at the top (square lattice of spacing ``fluid.dx``, thesis: "a
  regular arrangement"), and in the middle the brittle DEM layer: a random polydisperse
  packing ``packing.width`` x ``packing.height`` (the layer's length and thickness), thesis
  LSM central bonds (``material.bond_model: lsm_central``), tag 1;
* DEM-type coupling between fluid and layer discs (the fluid acts as discs of radius dx/2);
* the walls interact elastically with both particle kinds (thesis 6-8): YADE computes the
  disc-wall contacts, the stepper the fluid-wall ones (:func:`coupling.dem_type.
  plane_wall_contacts`, stiffness ``coupling.wall_stiffness``, frictionless like the YADE
  walls) and hands their reaction to the walls;
* top and bottom walls move towards each other at constant speed ``loading.strain_rate x
  H0 / 2`` each (after a linear ramp over ``loading.ramp_time``; the engineering vertical
  shortening eps_yy = 1 - H/H0 grows at ``strain_rate``), left and right walls are
  force-controlled: pushed inwards with ``loading.confining_stress`` x the current height
  (ramped in over the same time), moved by YADE under that force, the layer's contacts and
  the fluid's reaction (mass ``loading.wall_mass``);
* the run stops at eps_yy = ``loading.final_strain`` (thesis: snapshots compared at
  eps_yy = 0.43, eps_xx = 0.65).

Records (fluid.csv, on top of the common columns): the walls' inner faces, eps_xx =
W/W0 - 1 and eps_yy = 1 - H/H0 (engineering), and the fluid's force on each wall [N/m, mean
over the record interval].
"""

from __future__ import annotations

import math

import numpy as np

from scenes import ch6_dem as cd
from scenes.ch6_5 import COUPLING_KEYS, FLUID_KEYS, MATERIAL_KEYS, RUN_KEYS_COUPLED
from scenes.registry import ConfigError, Family

WALLS = ("bottom", "top", "left", "right")
W_AXIS = (1, 1, 0, 0)
W_SIGN = (1.0, -1.0, 1.0, -1.0)  # the fluid's side of each wall (+1: coordinates above it)


def geometry(spec: dict) -> dict:
    """Layer and model size [m]: width W0, layer thickness, matrix thickness, height H0, the
    layer's bottom y, the wall speed V [m/s]."""
    pk, g, ld = spec["packing"], spec["geometry"], spec["loading"]
    tl, tf = float(pk["height"]), float(g["matrix_thickness"])
    h0 = tl + 2.0 * tf
    return {"width": float(pk["width"]), "layer": tl, "matrix": tf, "height": h0,
            "layer_y0": tf, "wall_speed": 0.5 * float(ld["strain_rate"]) * h0,
            "dx": float(spec["fluid"]["dx"])}


def boudinage_plan(spec: dict) -> dict:
    """:func:`scenes.ch6_dem.time_plan` of the run: flow speed = the extension speed at the
    side walls (V W0 / H0, at least V); duration ramp/2 + final_strain H0 / (2 V)."""
    g = geometry(spec)
    ld = spec["loading"]
    v = g["wall_speed"]
    t_end = 0.5 * float(ld["ramp_time"]) + float(ld["final_strain"]) * g["height"] / (2 * v)
    plan = cd.time_plan(spec, v * max(1.0, g["width"] / g["height"]), t_end)
    plan["geometry"] = g
    return plan


def check_boudinage(spec: dict, where: str) -> None:
    cd.check_common(spec, where)
    g = geometry(spec)
    for key, val in (("geometry.matrix_thickness", g["matrix"]),
                     ("packing.width", g["width"])):
        if abs(val / g["dx"] - round(val / g["dx"])) > 1e-6 or round(val / g["dx"]) < 3:
            raise ConfigError(f"{where}: {key} = {val}: must be a multiple (>= 3) of "
                              f"fluid.dx = {g['dx']}")
    if not 0 < spec["loading"]["final_strain"] < 0.9:
        raise ConfigError(f"{where}: loading.final_strain = {spec['loading']['final_strain']}:"
                          " allowed (0, 0.9) (engineering vertical shortening)")


def _derive(spec: dict) -> None:
    spec["run"]["steps"] = boudinage_plan(spec)["steps"]


def fluid_sites(g: dict) -> np.ndarray:
    """The two matrix layers on a square lattice of spacing dx [m], (N, 2)."""
    from sph_plugin.boundaries import lattice

    w, tf, y1 = g["width"], g["matrix"], g["layer_y0"] + g["layer"]
    return np.vstack([lattice((0.0, 0.0), (w, tf), g["dx"]),
                      lattice((0.0, y1), (w, y1 + tf), g["dx"])])


def build_sph_boudinage(spec, O, packing) -> dict:
    """YADE side: the layer's discs and the four walls; the fluid lives in the stepper."""
    from yade_scripts import controllers as ctl

    plan = boudinage_plan(spec)
    cd.refuse_over_budget(plan, spec)
    g = plan["geometry"]
    pos = np.asarray(packing["pos"], float) + (0.0, g["layer_y0"])
    rad = np.asarray(packing["radius"], float)
    bmat, wmat = cd.lsm_materials(O, spec, float(rad.mean()))
    pids = cd.add_discs(O, pos, rad, bmat, float(spec["material"]["density"]))
    w, h = g["width"], g["height"]
    t = float(rad.max())
    wall_mass = float(spec["loading"]["wall_mass"])
    walls = {}
    for name, c, half, dyn, axis in (
        ("bottom", (0.5 * w, -t, 0), (2.0 * w, t, 4 * t), False, 1),
        ("top", (0.5 * w, h + t, 0), (2.0 * w, t, 4 * t), False, 1),
        ("left", (-t, 0.5 * h, 0), (t, h, 4 * t), True, 0),
        ("right", (w + t, 0.5 * h, 0), (t, h, 4 * t), True, 0),
    ):
        walls[name] = ctl.make_wall(O, c, half, wmat, dynamic=dyn, axis=axis, mass=wall_mass)
    for name in ("left", "right"):  # a permanent force from the start (the recorder asks it)
        O.forces.setPermF(walls[name], (0.0, 0.0, 0.0))
    cd.lsm_engines(O, spec, plan["dt_yade"])
    return {
        "walls": {"bottom": [walls["bottom"], 1, t], "top": [walls["top"], 1, -t],
                  "left": [walls["left"], 0, t, 1], "right": [walls["right"], 0, -t, 1]},
        "wall_half": t,
        "particle_ids": pids,
        "tags": [1] * len(pids),
        "bond_constants": cd.lsm_bond_constants(spec),
        "geometry": g,
        "domain": [-2 * w, 4 * w, -h, 2 * h],
    }


def attach_sph_boudinage(spec, info) -> list:
    """Top and bottom walls at constant speed after the ramp (the sides: the stepper)."""
    from yade_scripts import controllers as ctl

    g, wl = info["geometry"], info["walls"]
    plan = boudinage_plan(spec)
    ramp = int(math.ceil(float(spec["loading"]["ramp_time"]) / plan["dt_yade"]))
    v = g["wall_speed"]
    return [ctl.DisplacementWall("bottom", wl["bottom"][0], 1, v, 0, ramp),
            ctl.DisplacementWall("top", wl["top"][0], 1, -v, 0, ramp)]


def hooks_sph_boudinage(spec, info, O) -> list:
    from yade_scripts import hooks as hk

    g = float(spec["material"].get("damping", 0.0))
    return [hk.LinearDamping(O, info["particle_ids"], g)] if g > 0 else []


class BoudinageStepper(cd.DemTypeStepper):
    """Fluid-wall contacts and the side walls' force control (see module doc)."""

    extra_columns = ("bottom_y", "top_y", "left_x", "right_x", "eps_xx", "eps_yy",
                     "fluid_bottom", "fluid_top", "fluid_left", "fluid_right")

    def __init__(self, spec, info, O):
        from sph_plugin.state import FLUID, make_particles

        plan = boudinage_plan(spec)
        g = plan["geometry"]
        self.g = g
        x = fluid_sites(g)
        state = make_particles(x, FLUID, plan["rho"], plan["rho"] * g["dx"] ** 2, plan["mu"])
        w, h = g["width"], g["height"]
        cfg = cd.sph_config(spec, plan, (-1.5 * w, -0.5 * h), (2.5 * w, 1.5 * h))
        super().__init__(spec, info, O, state, cfg, plan)
        ld, c = spec["loading"], spec["coupling"]
        self.sigma_c = float(ld["confining_stress"])
        self.ramp = float(ld["ramp_time"])
        self.kw = float(c.get("wall_stiffness", c["stiffness"]))
        self.gw = float(c["damping_ratio"]) * 2.0 * math.sqrt(self.kw * plan["m_f"])
        wl = info["walls"]
        self.wall_ids = [int(wl[n][0]) for n in WALLS]
        self.faces = np.array([float(wl[n][2]) for n in WALLS])
        self.axis = np.array(W_AXIS, dtype=np.int64)
        self.sign = np.array(W_SIGN)
        self.wpos = np.zeros(4)
        self.wvel = np.zeros(4)
        self.fwall = np.zeros(4)  # this evaluation's fluid force on each wall [N/m]
        self.fw_sum = np.zeros(4)  # ... summed over the interval's sub-steps
        self.fw_rec = np.zeros(4)  # ... summed since the last record
        self.n_rec = 0
        self.I_walls_handed = np.zeros(2)
        self._walls = [O.bodies[i] for i in self.wall_ids]
        self._read_walls()
        self.h0, self.w0 = self.wpos[1] - self.wpos[0], self.wpos[3] - self.wpos[2]

    def _read_walls(self) -> None:
        for k, b in enumerate(self._walls):
            st = b.state
            self.wpos[k] = st.pos[W_AXIS[k]] + self.faces[k]
            self.wvel[k] = st.vel[W_AXIS[k]]

    def before_fluid(self, t: float) -> None:
        self._read_walls()
        self.fw_sum[:] = 0.0

    def extra(self, br) -> None:
        from coupling.dem_type import plane_wall_contacts

        s = br.state
        plane_wall_contacts(s.kind, s.x, s.v, s.m, self.n_own, br.sph_radius, self.wpos,
                            self.wvel, self.axis, self.sign, self.kw, self.gw, br.acc,
                            self.fwall)
        self._wall_force[0] = self.fwall[2] + self.fwall[3]
        self._wall_force[1] = self.fwall[0] + self.fwall[1]
        self.fw_sum += self.fwall
        self.fw_rec += self.fwall
        self.n_rec += 1
        self.wpos += br.dt * self.wvel  # the walls move on during the interval's sub-steps

    def after_fluid(self) -> None:
        """The side walls' permanent force: confinement x height (inwards, ramped) plus the
        fluid's mean force over the interval; YADE adds the layer's contacts."""
        O = self.O
        k = self.br.interval
        height = self.wpos[1] - self.wpos[0]
        ramp = min(1.0, O.time / self.ramp) if self.ramp > 0 else 1.0
        push = self.sigma_c * height * cd.DEPTH * ramp
        fw = self.fw_sum / k  # mean fluid force on each wall over the interval [N/m]
        for j, sgn in ((2, 1.0), (3, -1.0)):
            self._set_perm_f(self.wall_ids[j], (sgn * push + cd.DEPTH * fw[j], 0.0, 0.0))
        # kinematic top and bottom: the force does not move them, but YADE's force on them
        # (the recorder's <wall>_force) is then the DEM contacts plus the fluid
        for j in (0, 1):
            self._set_perm_f(self.wall_ids[j], (0.0, cd.DEPTH * fw[j], 0.0))
        # the impulse handed to the walls (fluid side: DemTypeStepper.I row "walls")
        dur = k * self.br.dt
        self.I_walls_handed[0] += dur * (fw[2] + fw[3])
        self.I_walls_handed[1] += dur * (fw[0] + fw[1])

    def record_extra(self, row: dict) -> None:
        self._read_walls()
        mean = self.fw_rec / self.n_rec if self.n_rec else self.fwall
        row.update({"bottom_y": self.wpos[0], "top_y": self.wpos[1], "left_x": self.wpos[2],
                    "right_x": self.wpos[3],
                    "eps_xx": (self.wpos[3] - self.wpos[2]) / self.w0 - 1.0,
                    "eps_yy": 1.0 - (self.wpos[1] - self.wpos[0]) / self.h0,
                    "fluid_bottom": mean[0], "fluid_top": mean[1], "fluid_left": mean[2],
                    "fluid_right": mean[3]})
        self.fw_rec[:] = 0.0
        self.n_rec = 0


    def meta(self) -> dict:
        out = super().meta()
        out["walls_handed_minus_fluid"] = (self.I_walls_handed - self.I[2]).tolist()
        return out


def stepper_sph_boudinage(spec, info, O) -> BoudinageStepper:
    return BoudinageStepper(spec, info, O)


SPH_BOUDINAGE = Family(
    "sph_boudinage", build_sph_boudinage, attach_sph_boudinage,
    {"packing": ("width", "height", "r_min", "r_max"), "geometry": ("matrix_thickness",),
     "fluid": FLUID_KEYS, "coupling": COUPLING_KEYS, "material": MATERIAL_KEYS,
     "loading": ("strain_rate", "final_strain", "ramp_time", "confining_stress",
                 "wall_mass"),
     "run": RUN_KEYS_COUPLED, "guards": ("max_speed",)},
    hooks=hooks_sph_boudinage, stepper=stepper_sph_boudinage, derive=_derive,
    check=check_boudinage, checks_own_steps=True)
