"""Chapter 8 scene family (issue 13): boudinage under simple and sub-simple shear, DEM only,
model units (thesis ch. 8.3 and its appendix script).

``boudinage_shear`` - one family for the chapter's three set-ups (``geometry.setup``):

* ``matrix``: the quasi-viscous matrix alone (verification, 8.4.1/8.4.2);
* ``block``: a rigid rectangular block of bonded discs in the matrix (8.4.3): short side
  ``geometry.block_width`` (thesis 20), long side ``aspect_ratio`` x that (R = 1 .. 20), long
  axis parallel to the shear (phi0 = 0), centred; "rigid" = bonds that never break
  (``material.cohesion`` large in the config);
* ``layer``: the brittle oblique layer through the model centre, as in ch. 7
  (``dip``, ``thickness``, ``ends``) with ``geometry.dip_direction``: ``left`` (default; the
  layer dips down to the *left*, i.e. rises to the right, direction +dip from +x: dextral shear
  is *against* the dip direction and stretches the layer, 8.5.1) or ``right`` (dips down to the
  right as in ch. 7, direction -dip: shear *in* the dip direction shortens it, 8.5.3).

Materials, discs, engines and hooks are the chapter-7 ones (``scenes.ch7.add_discs``,
``set_engines``, ``hooks_boudinage_pure_shear``): layer/block discs bonded ``CohFrictMat``
(BrittleBeam constants), quasi-viscous matrix in the numba hook acting on every pair (layer
pairs doubled), rotational damping 0.01, NewtonIntegrator damping 0.

Boundaries (thesis 8.3): four box walls. ``loading.mode``:

* ``simple`` - dextral simple shear (:func:`yade_scripts.controllers.simple_shear`): the top
  wall moves +x and the bottom wall -x, each at ``shear_rate x height0 / 2`` after the linear
  ramp t0..t1, so gamma = 2 shift / height0 grows at ``shear_rate``; the matrix discs whose
  centre lies within r_max of the top (bottom) edge are bonded to that wall (tag 8, move with
  it: :class:`~yade_scripts.controllers.BoundRow` ``bonded``); the side walls are fixed at their
  mid-points and turn clockwise to atan(2 shift / height0) (:class:`RotatingWall`), elastic
  (frictionless, repulsive) towards the discs;
* ``sub_simple`` - the above plus horizontal extension: the side walls also move apart at
  ``strain_rate x width0 / 2`` each (ramped), and the top and bottom walls are free along y,
  pushed inward with the constant force ``confining_force`` (thesis 0.001, ramped in over t0;
  :func:`~yade_scripts.controllers.sub_simple_shear`), plus ``confining_stress`` x the current
  side-wall distance if given (the reading of the thesis's 0.001 as per unit length);
* ``pure`` - chapter 7's pure shear (side walls apart at ``strain_rate``, top/bottom walls
  pushed with ``confining_stress`` x current length), no bonded rows: the first stage of the
  two-stage runs (8.5.5).

Rates: ``loading.shear_rate`` (engineering shear-strain rate, 1 / model time) or the thesis's
wall velocity ``shear_velocity`` (each wall's speed, length / time) with ``reference_height``
(the height of the thesis's model it refers to, default ``packing.height``; shear_rate =
2 v / reference_height); ``strain_rate`` the extension rate of the width (1 / time). The
thesis's "strain rates" are per time step of dt = 0.04 (its appendix script): 1.6e-6 per step
= 4e-5 per model time. Duration: ``final_shear_strain`` (simple, sub_simple), ``final_strain``
(pure) or ``duration`` (model time at speedup 1; the thesis's 450 000 steps x 0.04 = 18 000):
``run.steps`` follows (thesis nt formula, the ramp costs half its length).

Scaling of the reduced presets (docs/results/ch8.md): ``loading.speedup`` (F, default 1)
multiplies every rate and divides the duration; ``material.layer_scale`` (S, default 1)
multiplies the layer's (bonded discs') Young's modulus, micro cohesion and density (S = F keeps
the ratios of the matrix's viscous stress to the layer's strength and stiffness, and the
layer's elastic wave time, the thesis's; the walls' confinement is not scaled: the matrix's
elastic stiffness is not, and 20x the confinement would compact it by ~20 %: the confinement
is then S x weaker relative to the layer); ``material.layer_density`` the bonded discs'
density before S (default
``density``; mass scaling of the discs that limit the time step only). What a run applies is
written by :func:`derive` into ``loading.applied`` and ``material.applied`` (the configured
keys stay as they are: variant names and claims use the thesis's values).

Two-stage runs (``continue_from: {scene, variant}``, 8.5.5): the second stage continues the
first stage's run itself, not a copy of its state: the first stage (``run.save_state: true``)
saves its final state with ``O.save`` (``snapshots/final_state.yade.gz`` + ``.json``, a declared
output of its run); the runner loads it (``O.load``, scenes/run_scene.py), so the discs, the
bonds with their current elastic forces and moments, the broken pairs' and the matrix's
contacts with their shear history, the walls and YADE's step counter are the first stage's;
:func:`continue_boudinage_shear` then swaps the boundaries to this stage's loading and the
runner attaches this stage's controllers (their ramp from the stage's own step 0).
"""

from __future__ import annotations

import math

import numpy as np

from packing import regions
from scenes import ch7
from scenes.registry import BONDED_KEYS, PACKING_KEYS, RUN_KEYS, ConfigError, Family
from yade_scripts import controllers as ctl
from yade_scripts import engines as eng
from yade_scripts.timestep import scene_dt

SETUPS = ("matrix", "block", "layer")
MODES = ("simple", "sub_simple", "pure")
DUCTILE_TAG, LAYER_TAG = ch7.DUCTILE_TAG, ch7.LAYER_TAG
ROW_TAG = regions.TAGS["wall_row"]  # matrix discs bonded to the top / bottom walls


def layer_angle(spec) -> float:
    """Direction of the layer (or block), degrees anticlockwise from +x."""
    g = spec["geometry"]
    if g.get("setup", "layer") != "layer":
        return 0.0
    d = float(g["dip"])
    return d if g.get("dip_direction", "left") == "left" else -d


def special_mask(spec, pos) -> np.ndarray:
    """Layer or block discs (tag 1) of a fresh packing of [0, W] x [0, H]."""
    g = spec["geometry"]
    w, h = spec["packing"]["width"], spec["packing"]["height"]
    c = (0.5 * w, 0.5 * h)
    setup = g.get("setup", "layer")
    if setup == "matrix":
        return np.zeros(len(pos), bool)
    if setup == "block":
        bw = float(g["block_width"])
        r = float(g["aspect_ratio"])
        return regions.rectangle_block(pos, c, bw * r, r)
    return regions.oblique_layer(pos, c, layer_angle(spec), g["thickness"],
                                 g.get("length", np.inf), g.get("ends", "open"))


def _rows(spec, pos, special, box) -> tuple[np.ndarray, np.ndarray]:
    """Matrix discs whose centre lies within r_max of the bottom / top edge of ``box``."""
    rmax = spec["packing"]["r_max"]
    y = np.asarray(pos)[:, 1]
    matrix = ~special
    return matrix & (y < box[2] + rmax), matrix & (y > box[3] - rmax)


def _walls(O, wmat, box, rmax, dynamic_tb: bool, wall_mass: float) -> dict:
    """Four box walls touching ``box`` = (x0, x1, y0, y1) from outside: side walls twice the
    height long (they turn with the shear up to ~70 deg and must still span the model), top and
    bottom walls three widths long (they shift by gamma H / 2 each)."""
    x0, x1, y0, y1 = box
    w, h = x1 - x0, y1 - y0
    xc, yc, t = 0.5 * (x0 + x1), 0.5 * (y0 + y1), rmax
    out = {}
    for name, c, half, dyn, axis in (
        ("left", (x0 - t, yc, 0), (t, 2 * h, 4 * rmax), False, 0),
        ("right", (x1 + t, yc, 0), (t, 2 * h, 4 * rmax), False, 0),
        ("bottom", (xc, y0 - t, 0), (1.5 * w, t, 4 * rmax), dynamic_tb, 1),
        ("top", (xc, y1 + t, 0), (1.5 * w, t, 4 * rmax), dynamic_tb, 1),
    ):
        bid = ctl.make_wall(O, c, half, wmat, dynamic=dyn, axis=axis, mass=wall_mass)
        O.bodies[bid].groupMask = eng.WALL_MASK
        out[name] = bid
    return out


def build_boudinage_shear(spec, O, packing) -> dict:
    m, ld = spec["material"], spec["loading"]
    mode = ld.get("mode", "simple")
    pos = np.asarray(packing["pos"], float)[:, :2]
    rad = np.asarray(packing["radius"], float)
    special = special_mask(spec, pos)
    box = (0.0, spec["packing"]["width"], 0.0, spec["packing"]["height"])
    rows_b, rows_t = _rows(spec, pos, special, box) if mode != "pure" else (
        np.zeros(len(pos), bool),) * 2
    mat_tags = np.where(special, LAYER_TAG, DUCTILE_TAG)
    lm = applied_material(spec)
    # the layer's material with the applied (scaled) cohesion and Young's modulus; the matrix's
    # and the walls' materials keep the nominal young (their contacts' stiffness)
    spec_m = {**spec, "material": {**lm, "young": m["young"]}}
    pids, wmat = ch7.add_discs(spec_m, O, pos, rad, mat_tags, "ductile",
                               densities={LAYER_TAG: lm["layer_density"]},
                               layer_young=lm["young"])
    rmax = float(rad.max())
    walls = _walls(O, wmat, box, rmax, mode in ("sub_simple", "pure"),
                   ld.get("wall_mass", 10.0))
    ch7.set_engines(spec, O)
    tags = np.where(rows_b | rows_t, ROW_TAG, mat_tags)
    t = rmax
    force_walls = mode in ("sub_simple", "pure")
    x0, x1, y0, y1 = box
    w, h = x1 - x0, y1 - y0
    info = {
        "walls": {"left": [walls["left"], 0, t], "right": [walls["right"], 0, -t],
                  "bottom": [walls["bottom"], 1, t, force_walls],
                  "top": [walls["top"], 1, -t, force_walls],
                  # the shear walls' x positions and the contact forces along x (recorded as
                  # top_shear_pos / _force: gamma = (top - bottom) / height0)
                  "top_shear": [walls["top"], 0, 0.0], "bottom_shear": [walls["bottom"], 0, 0.0]},
        "wall_half": t,
        "particle_ids": pids,
        "tags": [int(v) for v in tags],
        "layer_angle_deg": layer_angle(spec),
        "width0": w,
        "height0": h,
        "x_rel0": 0.0,
        "box0": list(box),
        "bond_constants": (ch7.layer_bond_constants(m, lm["young"], lm["cohesion"])
                           if ch7.sets_bond_constants(m) else None),
        "domain": [x0 - 2 * w, x1 + 2 * w, y0 - h, y1 + h],
    }
    if mode != "pure":
        info["rows"] = {"bottom_row": [pids[i] for i in np.flatnonzero(rows_b)],
                        "top_row": [pids[i] for i in np.flatnonzero(rows_t)]}
    return info


def continue_boudinage_shear(spec, O, prev: dict) -> dict:
    """A second stage (``continue_from``, 8.5.5) on the first stage's final state, loaded by the
    runner (``O.load``: discs, bonds with their current elastic forces and moments, frictional
    contacts with their shear history, walls, step and time as the first stage left them).
    Only the boundaries change to this stage's ``loading.mode``: top/bottom walls kinematic
    (simple) or free along y (sub_simple, pure), every wall at rest (this stage's loading ramps
    from its own step 0, t0..t1, as a fresh run's does; the permanent forces of force walls
    cleared), the matrix discs whose centre lies within r_max of the top/bottom walls' inner
    faces bonded to them (simple, sub_simple: tag 8, at rest, no spin), reference width, height
    and shear offset taken at the walls' current places. Returns this stage's info
    (``step0``, ``time0``: YADE's step and time at the start)."""
    ld = spec["loading"]
    mode = ld.get("mode", "simple")
    wl = {k: int(prev["walls"][k][0]) for k in ("left", "right", "bottom", "top")}
    t = float(prev["wall_half"])
    pids = [int(i) for i in prev["particle_ids"]]
    force_walls = mode in ("sub_simple", "pure")
    mass = float(ld.get("wall_mass", 10.0))
    for name, bid in wl.items():
        b = O.bodies[bid]
        if name in ("bottom", "top"):
            O.forces.setPermF(bid, (0.0, 0.0, 0.0))
            if force_walls:  # as ctl.make_wall(dynamic=True, axis=1)
                b.dynamic = True
                b.state.mass, b.state.inertia = mass, (mass, mass, mass)
                b.state.blockedDOFs = "xzXYZ"
            else:
                b.dynamic = False
        b.state.vel = (0.0, 0.0, 0.0)
        b.state.angVel = (0.0, 0.0, 0.0)
    pos = np.array([[O.bodies[i].state.pos[0], O.bodies[i].state.pos[1]] for i in pids])
    old_tags = np.asarray(prev["tags"])
    special = old_tags == LAYER_TAG
    x0, x1 = O.bodies[wl["left"]].state.pos[0] + t, O.bodies[wl["right"]].state.pos[0] - t
    y0, y1 = O.bodies[wl["bottom"]].state.pos[1] + t, O.bodies[wl["top"]].state.pos[1] - t
    box = (float(x0), float(x1), float(y0), float(y1))
    if mode != "pure":
        rows_b, rows_t = _rows(spec, pos, special, box)
    else:
        rows_b = rows_t = np.zeros(len(pids), bool)
    rows = rows_b | rows_t
    for k in np.flatnonzero(rows):
        st = O.bodies[pids[k]].state
        st.vel, st.angVel = (0.0, 0.0, 0.0), (0.0, 0.0, 0.0)
    # a row of the first stage that is not one now moves freely again
    for k in np.flatnonzero((old_tags == ROW_TAG) & ~rows):
        O.bodies[pids[k]].state.blockedDOFs = "zXY"
    tags = np.where(rows, ROW_TAG, np.where(special, LAYER_TAG, DUCTILE_TAG))
    w, h = box[1] - box[0], box[3] - box[2]
    info = {
        **prev,
        "walls": {"left": [wl["left"], 0, t], "right": [wl["right"], 0, -t],
                  "bottom": [wl["bottom"], 1, t, force_walls],
                  "top": [wl["top"], 1, -t, force_walls],
                  "top_shear": [wl["top"], 0, 0.0], "bottom_shear": [wl["bottom"], 0, 0.0]},
        "tags": [int(v) for v in tags],
        "width0": w,
        "height0": h,
        "x_rel0": float(O.bodies[wl["top"]].state.pos[0] - O.bodies[wl["bottom"]].state.pos[0]),
        "box0": list(box),
        "bond_constants": None,  # the first stage's bonds keep theirs
        "domain": [box[0] - 2 * w, box[1] + 2 * w, box[2] - h, box[3] + h],
        "step0": int(O.iter),
        "time0": float(O.time),
        "continued": {"n_discs": len(pids), "first_stage_step": int(O.iter)},
    }
    info.pop("rows", None)
    if mode != "pure":
        info["rows"] = {"bottom_row": [pids[i] for i in np.flatnonzero(rows_b)],
                        "top_row": [pids[i] for i in np.flatnonzero(rows_t)]}
    return info


def applied_material(spec) -> dict:
    """The material block with the layer's applied values (``material.applied``: young,
    cohesion, layer_density) in place of the nominal ones (for the layer only: the matrix and
    the walls keep the nominal young, density and stiffness)."""
    m = spec["material"]
    a = m.get("applied") or applied_values(spec)[1]
    return {**m, **a}


def applied_loading(spec) -> dict:
    """The loading block with the applied rates (``loading.applied``) in place of the nominal
    ones: what the controllers read."""
    ld = spec["loading"]
    return {**ld, **ld.get("applied", {})}


def attach_boudinage_shear(spec, info) -> list:
    from yade import O

    ld = applied_loading(spec)
    mode = ld.get("mode", "simple")
    if mode == "pure":
        return ctl.pure_shear(info, ld)
    ctrls = (ctl.simple_shear if mode == "simple" else ctl.sub_simple_shear)(info, ld)
    wl = info["walls"]
    for c in ctrls:
        if isinstance(c, ctl.BoundRow):
            c.setup(O)
        if (mode == "sub_simple" and isinstance(c, ctl.ForceWall)
                and ld.get("confining_stress")):
            # the other reading of the thesis's "constant force 0.001": per unit length of
            # the model (ch. 7's f x current length), on top of confining_force
            c.force_per_length = ld["confining_stress"]
            c.length_ids = (wl["left"][0], wl["right"][0])
            c.length_axis, c.length_offset = 0, 2 * info["wall_half"]
    return ctrls


def hooks_boudinage_shear(spec, info, O) -> list:
    # the chapter-7 hooks: quasi-viscous matrix on every pair (layer pairs doubled), rotational
    # damping on every disc (the bonded rows' velocities are the walls')
    return ch7.hooks_boudinage_pure_shear(spec, info, O)


def applied_values(spec: dict) -> tuple[dict, dict]:
    """``(loading applied, material applied)``: rates x speedup (shear_rate from the wall
    velocity), the layer's young, cohesion and density x layer_scale."""
    ld, m = spec["loading"], spec["material"]
    f = float(ld.get("speedup", 1.0))
    s = float(m.get("layer_scale", 1.0))
    la = {}
    if "shear_rate" in ld:  # an explicit rate wins over an inherited wall velocity
        la["shear_rate"] = ld["shear_rate"] * f
    elif "shear_velocity" in ld:
        href = ld.get("reference_height", spec["packing"]["height"])
        la["shear_rate"] = 2.0 * ld["shear_velocity"] / href * f
    if "strain_rate" in ld:
        la["strain_rate"] = ld["strain_rate"] * f
    ma = {"young": m["young"] * s, "cohesion": m["cohesion"] * s,
          "layer_density": m.get("layer_density", m["density"]) * s}
    return la, ma


def derive(spec: dict) -> None:
    """``loading.applied``, ``material.applied`` (:func:`applied_values`) and ``run.steps``."""
    ld = spec["loading"]
    f = float(ld.get("speedup", 1.0))
    applied, spec["material"]["applied"] = applied_values(spec)
    ld["applied"] = applied
    dt = scene_dt(spec)
    ramp = 0.5 * (ld["t0"] + ld["t1"])
    mode = ld.get("mode", "simple")
    # the mode's own final strain wins over an inherited duration
    if mode == "pure" and "final_strain" in ld:
        steps = ramp + ld["final_strain"] / (applied["strain_rate"] * dt)
    elif mode != "pure" and "final_shear_strain" in ld:
        steps = ramp + ld["final_shear_strain"] / (applied["shear_rate"] * dt)
    elif "duration" in ld:
        steps = ld["duration"] / f / dt
    else:
        raise ConfigError("needs loading.final_shear_strain (simple, sub_simple), final_strain "
                          "(pure) or duration")
    spec["run"]["steps"] = int(math.ceil(steps))


def check(spec: dict, where: str) -> None:
    ch7.check_stepper(spec, where)
    g, ld = spec["geometry"], spec["loading"]
    setup = g.get("setup", "layer")
    mode = ld.get("mode", "simple")
    if setup not in SETUPS:
        raise ConfigError(f"{where}: geometry.setup = {setup!r}: allowed {list(SETUPS)}")
    if mode not in MODES:
        raise ConfigError(f"{where}: loading.mode = {mode!r}: allowed {list(MODES)}")
    need = {"block": ("block_width", "aspect_ratio"), "layer": ("dip", "thickness"),
            "matrix": ()}[setup]
    for k in need:
        if k not in g:
            raise ConfigError(f"{where}: geometry.setup = {setup} needs geometry.{k}")
    if setup == "block":
        p = spec["packing"]
        if g["block_width"] * g["aspect_ratio"] >= p["width"] or g["block_width"] >= p["height"]:
            raise ConfigError(f"{where}: the block ({g['block_width']} x "
                              f"{g['block_width'] * g['aspect_ratio']}) must fit in the "
                              f"model ({p['width']} x {p['height']})")
    rates = {"simple": ("shear",), "sub_simple": ("shear", "strain_rate"),
             "pure": ("strain_rate",)}[mode]
    if "shear" in rates and not ("shear_rate" in ld or "shear_velocity" in ld):
        raise ConfigError(f"{where}: loading.mode = {mode} needs loading.shear_rate or "
                          "loading.shear_velocity")
    if "strain_rate" in rates and "strain_rate" not in ld:
        raise ConfigError(f"{where}: loading.mode = {mode} needs loading.strain_rate")
    force = {"sub_simple": "confining_force", "pure": "confining_stress"}.get(mode)
    if force and force not in ld:
        raise ConfigError(f"{where}: loading.mode = {mode} needs loading.{force}")
    if not any(k in ld for k in ("duration", "final_shear_strain", "final_strain")):
        raise ConfigError(f"{where}: needs loading.duration, final_shear_strain or "
                          "final_strain (the step count follows)")
    cf = spec.get("continue_from")
    if cf is not None and not {"scene", "variant"} <= set(cf):
        raise ConfigError(f"{where}: continue_from needs scene and variant")


BOUDINAGE_SHEAR = Family(
    "boudinage_shear", build_boudinage_shear, attach_boudinage_shear,
    {"packing": PACKING_KEYS, "material": BONDED_KEYS + ("stiffness", "viscosity"),
     "loading": ("t0", "t1"), "run": RUN_KEYS, "guards": ("max_speed",),
     "geometry": ("setup",)},
    hooks=hooks_boudinage_shear, stepper=ch7.stepper_boudinage_pure_shear, derive=derive,
    check=check,
    continue_state=continue_boudinage_shear,
    doc="ch. 8: matrix / rigid block / oblique layer under simple, sub-simple or pure shear")
