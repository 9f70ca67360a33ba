"""Scene families: each builds bodies and engines from a resolved spec, and attaches controllers.

A family is two functions:
- ``build(spec, O, packing) -> info``: create materials, bodies and engines; return a JSON-able
  dict (body ids of walls and particles, tags, domain box) saved with every checkpoint;
- ``attach(spec, info) -> list of controllers``: rebuild the Python-side controllers, both on a
  fresh start and after loading a checkpoint.

Scenes are data: a new study is a new entry in config.yaml, not a new script.
"""

from __future__ import annotations

import numpy as np

from scenes.registry import BONDED_KEYS, PACKING_KEYS, RUN_KEYS, Family
from yade_scripts import bonds
from yade_scripts import controllers as ctl
from yade_scripts import engines as eng
from yade_scripts import hooks as hk
from yade_scripts import materials as mat
from yade_scripts import timestep as tstep
from yade_scripts.timestep import scene_dt, steps_for_strain


def _particles(O, packing, material, density, z=0.0):
    from yade import utils

    ids = []
    for (x, y), r in zip(packing["pos"], packing["radius"], strict=True):
        b = utils.sphere((float(x), float(y), z), float(r), material=material)
        b.state.blockedDOFs = "zXY"  # 2D: in-plane translation, rotation about z
        mat.set_disc_mass(b, density)
        ids.append(O.bodies.append(b))
    return ids


def build_bonded_compression(spec, O, packing) -> dict:
    """A bonded rectangular sample between a fixed bottom wall and a top wall moving down."""
    from yade import utils

    m = spec["material"]
    w, h = spec["packing"]["width"], spec["packing"]["height"]
    bmat = mat.bonded_material(O, m["young"], m["poisson"], m["density"], m["cohesion"],
                               m["tan_phi"])
    wmat = mat.wall_material(O, m["young"])
    pids = _particles(O, packing, bmat, m["density"])
    rmax = float(np.max(packing["radius"]))
    ymin = float(np.min(packing["pos"][:, 1] - packing["radius"]))
    ymax = float(np.max(packing["pos"][:, 1] + packing["radius"]))
    t = rmax  # wall half thickness
    half = (w, t, 4 * rmax)
    bottom = ctl.make_wall(O, (0.5 * w, ymin - t, 0), half, wmat, dynamic=False, axis=1)
    top = ctl.make_wall(O, (0.5 * w, ymax + t, 0), half, wmat, dynamic=False, axis=1)
    O.engines = eng.bonded_engines(spec["material"]["bond_detection_factor"],
                                   spec["run"]["newton_damping"])
    bonds.store_run_switches(O, spec)
    O.dt = spec["run"]["dt_factor"] * utils.PWaveTimeStep()
    return {
        # [body id, normal axis, offset from the box centre to its inner face]
        "walls": {"bottom": [bottom, 1, t], "top": [top, 1, -t]},
        "particle_ids": pids,
        "tags": [0] * len(pids),
        "height0": ymax - ymin,
        "width": w,
        "domain": [-w, 2 * w, ymin - h, ymax + h],
    }


def attach_bonded_compression(spec, info) -> list:
    ld = spec["loading"]
    v = -ld["strain_rate"] * info["height0"]  # top wall moves down: engineering strain rate
    return [ctl.DisplacementWall("top", info["walls"]["top"][0], 1, v, ld["t0"], ld["t1"])]


def _matrix_particles(O, packing, material, density):
    ids = _particles(O, packing, material, density)
    for i in ids:
        O.bodies[i].groupMask = eng.MATRIX_MASK
    return ids


def build_viscous_pure_shear(spec, O, packing) -> dict:
    """Quasi-viscous matrix in a box of four walls (thesis ch. 7 loading): left and right walls
    displacement-controlled, moving apart (each at strain_rate * W0 / 2 after the t0..t1 ramp);
    top and bottom walls force-controlled with confining_stress * current width, ramped in over
    the first t0 steps."""
    m, ld = spec["material"], spec["loading"]
    w = spec["packing"]["width"]
    h = spec["packing"]["height"]
    wmat = mat.matrix_material(O, m["young"])
    pids = _matrix_particles(O, packing, wmat, m["density"])
    rmax = float(np.max(packing["radius"]))
    t = rmax
    wall_mass = ld.get("wall_mass", 10.0)
    # walls touch the packing's bounding rectangle [0, w] x [0, h]; long enough for 2x strain
    left = ctl.make_wall(O, (-t, 0.5 * h, 0), (t, h, 4 * rmax), wmat, dynamic=False, axis=0)
    right = ctl.make_wall(O, (w + t, 0.5 * h, 0), (t, h, 4 * rmax), wmat, dynamic=False, axis=0)
    bottom = ctl.make_wall(O, (0.5 * w, -t, 0), (1.5 * w, t, 4 * rmax), wmat, dynamic=True,
                           axis=1, mass=wall_mass)
    top = ctl.make_wall(O, (0.5 * w, h + t, 0), (1.5 * w, t, 4 * rmax), wmat, dynamic=True,
                        axis=1, mass=wall_mass)
    O.engines = eng.matrix_engines()
    O.dt = scene_dt(spec)
    return {
        "walls": {"left": [left, 0, t], "right": [right, 0, -t], "bottom": [bottom, 1, t, 1],
                  "top": [top, 1, -t, 1]},
        "wall_half": t,
        "particle_ids": pids,
        "tags": [0] * len(pids),
        "width0": w,
        "height0": h,
        "domain": [-2 * w, 3 * w, -h, 2 * h],
    }


def attach_viscous_pure_shear(spec, info) -> list:
    return ctl.pure_shear(info, spec["loading"])


def hooks_viscous_pure_shear(spec, info, O) -> list:
    m = spec["material"]
    return [hk.ViscousMatrixHook(O, info["particle_ids"], m["stiffness"], m["viscosity"],
                                  m.get("cutoff", 1.0), dash_half=m.get("dash_half", False))]


def _bonded_setup(spec, O, packing):
    """Bonded discs, the wall material and the time step, by ``material.bond_model``:
    yade_scaled (YADE's constants; dt_factor x YADE's P-wave step), brittle_beam (ESyS 2D
    constants) or esys_thesis (ESyS's thesis-order constants and failure check,
    :mod:`yade_scripts.bonds`); the last two: dt_factor x the critical estimate predicted
    from the packing. Returns (particle ids, wall material, bond constants for
    :func:`yade_scripts.bonds.finish_bonding` or None)."""
    from yade import utils

    m = spec["material"]
    model = m.get("bond_model", "yade_scaled")
    eta = m.get("eta_roll")  # None: unlimited moments (YADE default)
    # esys_thesis: the bonding step must not break a bond on YADE's own constants (ESyS's
    # are set right after it, and ESyS's first check follows with them)
    bmat = mat.bonded_material(O, m["young"], m["poisson"], m["density"], m["cohesion"],
                               m["tan_phi"], eta_roll=eta,
                               unbreakable_bonding=model == "esys_thesis")
    wmat = mat.wall_material(O, m["young"] * m.get("wall_young_factor", 1.0))
    pids = _particles(O, packing, bmat, m["density"])
    O.engines = eng.bonded_engines(m["bond_detection_factor"], spec["run"]["newton_damping"],
                                   rolling_resistance=m.get("rolling_resistance",
                                                            "all_contacts"),
                                   incremental_moments=eta is not None)
    bonds.store_run_switches(O, spec)
    if model in ("brittle_beam", "esys_thesis"):
        crit = (tstep.brittle_beam_critical_dt if model == "brittle_beam"
                else tstep.esys_thesis_critical_dt)(
            packing["pos"], packing["radius"], m["density"], m["young"], m["poisson"],
            m["bond_detection_factor"])
        O.dt = spec["run"]["dt_factor"] * crit
        consts = {"young": m["young"], "poisson": m["poisson"], "cohesion": m["cohesion"],
                  "tan_phi": m["tan_phi"]}
        if model == "esys_thesis":
            consts["model"] = model
    else:
        O.dt = spec["run"]["dt_factor"] * utils.PWaveTimeStep()
        consts = None
    return pids, wmat, consts


def build_bonded_biaxial(spec, O, packing) -> dict:
    """Bonded sample: bottom wall fixed, top wall displacement-controlled (shortening at
    strain_rate after the t0..t1 ramp), left/right walls force-controlled with
    confining_stress x current height (ramped over the first t0 steps). confining_stress = 0
    is uniaxial compression."""
    w, h = spec["packing"]["width"], spec["packing"]["height"]
    pids, wmat, consts = _bonded_setup(spec, O, packing)
    rmax = float(np.max(packing["radius"]))
    t = rmax
    wm = spec["loading"].get("wall_mass", 10.0)
    bottom = ctl.make_wall(O, (0.5 * w, -t, 0), (1.5 * w, t, 4 * rmax), wmat, False, 1)
    top = ctl.make_wall(O, (0.5 * w, h + t, 0), (1.5 * w, t, 4 * rmax), wmat, False, 1)
    left = ctl.make_wall(O, (-t, 0.5 * h, 0), (t, h, 4 * rmax), wmat, True, 0, mass=wm)
    right = ctl.make_wall(O, (w + t, 0.5 * h, 0), (t, h, 4 * rmax), wmat, True, 0, mass=wm)
    return {
        "walls": {"bottom": [bottom, 1, t], "top": [top, 1, -t], "left": [left, 0, t, 1],
                  "right": [right, 0, -t, 1]},
        "wall_half": t, "particle_ids": pids, "tags": [0] * len(pids), "height0": h,
        # wide in x: at zero confinement the force-free side walls drift off after failure and
        # debris follows them (a w14 unconfined run left [-w, 2w] at 86 % of its steps)
        "width": w, "bond_constants": consts, "domain": [-3 * w, 4 * w, -h, 2 * h],
    }


def attach_bonded_biaxial(spec, info) -> list:
    ld = spec["loading"]
    wl = info["walls"]
    v = -ld["strain_rate"] * info["height0"]
    lids = (wl["bottom"][0], wl["top"][0])
    t = info["wall_half"]
    ctrls = [ctl.DisplacementWall("top", wl["top"][0], 1, v, ld["t0"], ld["t1"])]
    for name, sign in (("left", 1.0), ("right", -1.0)):
        ctrls.append(ctl.ForceWall(name, wl[name][0], 0, sign, 0.0, ld["confining_stress"],
                                   ld["t0"], lids, 1, 2 * t))
    return ctrls


def build_bonded_tension(spec, O, packing) -> dict:
    """Bonded sample whose bottom and top rows (centres within r_max of the edge) are bonded to
    the bottom (fixed) and top (moving up at strain_rate x H0) walls: uniaxial tension. The
    rows' reactions are recorded as ``<row>_fx/_fy``."""
    w, h = spec["packing"]["width"], spec["packing"]["height"]
    pids, wmat, consts = _bonded_setup(spec, O, packing)
    rmax = float(np.max(packing["radius"]))
    t = rmax
    bottom = ctl.make_wall(O, (0.5 * w, -t, 0), (1.5 * w, t, 4 * rmax), wmat, False, 1)
    top = ctl.make_wall(O, (0.5 * w, h + t, 0), (1.5 * w, t, 4 * rmax), wmat, False, 1)
    y = packing["pos"][:, 1]
    rows = {"bottom_row": [pids[i] for i in np.flatnonzero(y < rmax)],
            "top_row": [pids[i] for i in np.flatnonzero(y > h - rmax)]}
    return {
        "walls": {"bottom": [bottom, 1, t], "top": [top, 1, -t]}, "rows": rows,
        "particle_ids": pids, "tags": [0] * len(pids), "height0": h, "width": w,
        "bond_constants": consts, "domain": [-w, 2 * w, -h, 3 * h],
    }


def attach_bonded_tension(spec, info) -> list:
    from yade import O

    ld = spec["loading"]
    wl, rows = info["walls"], info["rows"]
    v = ld["strain_rate"] * info["height0"]
    ctrls = [ctl.DisplacementWall("top", wl["top"][0], 1, v, ld["t0"], ld["t1"]),
             ctl.BoundRow("top_row", wl["top"][0], rows["top_row"], 1, "bonded"),
             ctl.BoundRow("bottom_row", wl["bottom"][0], rows["bottom_row"], 1, "bonded")]
    for c in ctrls[1:]:
        c.setup(O)
    return ctrls


def hooks_bonded(spec, info, O) -> list:
    g = spec["material"].get("rot_damping", 0.0)
    return [hk.RotationalDamping(O, info["particle_ids"], g)] if g > 0 else []


_BONDED_REQUIRED = {"packing": PACKING_KEYS, "material": BONDED_KEYS,
                    "loading": ("strain_rate", "t0", "t1"), "run": RUN_KEYS,
                    "guards": ("max_speed",)}

BONDED_COMPRESSION = Family("bonded_compression", build_bonded_compression,
                            attach_bonded_compression, _BONDED_REQUIRED)
BONDED_BIAXIAL = Family("bonded_biaxial", build_bonded_biaxial, attach_bonded_biaxial,
                        {**_BONDED_REQUIRED,
                         "loading": ("strain_rate", "t0", "t1", "confining_stress")},
                        hooks=hooks_bonded)
BONDED_TENSION = Family("bonded_tension", build_bonded_tension, attach_bonded_tension,
                        _BONDED_REQUIRED, hooks=hooks_bonded)
VISCOUS_PURE_SHEAR = Family(
    "viscous_pure_shear", build_viscous_pure_shear, attach_viscous_pure_shear,
    {"packing": PACKING_KEYS, "material": ("young", "density", "stiffness", "viscosity"),
     "loading": ("strain_rate", "t0", "t1", "confining_stress"), "run": RUN_KEYS,
     "guards": ("max_speed",)},
    hooks=hooks_viscous_pure_shear, derive=steps_for_strain)
