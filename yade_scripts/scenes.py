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

from yade_scripts import controllers as ctl
from yade_scripts import materials as mat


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
    O.engines = mat.bonded_engines(spec["material"]["bond_detection_factor"],
                                   spec["run"]["newton_damping"])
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


FAMILIES = {
    "bonded_compression": (build_bonded_compression, attach_bonded_compression),
}
