"""Chapter 7 scene family (issue 6): oblique boudinage under pure shear, DEM only, model units.

``boudinage_pure_shear`` - the thesis's "ductile matrix" setup (ch. 7.2, appendix script):

* a packing of the rectangle [0, W] x [0, H]; the discs inside an oblique layer
  (``geometry``: ``dip`` in degrees, the layer dipping *down to the right*, i.e. its direction is
  ``-dip`` anticlockwise from +x; ``thickness``; ``length``; ``ends`` open / round_welded /
  square_welded, :func:`packing.regions.oblique_layer`) through the model centre are the
  brittle layer (tag 1), the others the matrix (tag 0);
* layer discs: bonded ``CohFrictMat``, ESyS's BrittleBeam as the thesis ran it with
  ``bond_model: esys_thesis`` (the config's default; size-scaled constants, ESyS's combined
  failure criterion with bending, ``rolling_resistance: bonds_only``; docs/bonds.md) or with
  ESyS's 2D-first constants with ``brittle_beam``; micro cohesion ``material.cohesion``, tan phi
  0.6; bonds only between layer discs (made at the first step); after breaking, frictional
  contacts (mu = 0.6);
* matrix: the quasi-viscous matrix (``NRotElastic`` k + ``LinearDashpot`` alpha, cutoff) in
  numba (:class:`yade_scripts.hooks.ViscousMatrixHook`). The hook acts on *every* pair of
  discs, layer included (thesis: ``elastic1``/``dashpot1`` with tag mask 0 act on all pairs, so
  the brittle layer is itself viscous, ../shared/docs/esys-to-yade.md); with
  ``material.layer_double`` (default true) layer-layer pairs get twice the elastic and dashpot
  force (the thesis's second group ``elastic2``/``dashpot2``). Deviation, stated: ESyS also
  doubles layer-matrix pairs; our kernel doubles only pairs whose both discs are flagged.
  YADE computes no matrix-matrix and no matrix-layer interaction (group masks below), only
  layer-layer bonds/contacts and disc-wall contacts;
* ``matrix.stepper`` (default ``yade_hook``: every disc a YADE body, the matrix forces written
  by the hook each step): ``numba`` steps the quasi-viscous matrix discs in numba outside YADE
  (:class:`coupling.matrix_band.MatrixStepper`): YADE keeps the layer, the walls and every
  disc a boundary controller drives; only the interface (the YADE discs the matrix law acts
  on, the walls) is exchanged each step; every disc still appears in snapshots, VTK and the
  time series (:func:`stepper_boudinage_pure_shear`, also the chapter-8 family's);
* rotational damping ``material.rot_damping`` (thesis 0.01) on all discs
  (:class:`yade_scripts.hooks.RotationalDamping`); NewtonIntegrator damping 0;
* walls (YADE boxes, frictionless, repulsive): left and right displacement-controlled, moving
  apart at ``0.5 x loading.strain_rate x W0`` each after the linear ramp t0..t1 (thesis: each
  wall at ``W eps_d`` with eps_d = 2e-5, so the engineering extension rate of the model is
  ``strain_rate = 2 eps_d = 4e-5``); top and bottom force-controlled, each pushed with
  ``loading.confining_stress`` (the thesis's confining force f) x the current distance of the
  side walls, ramped in over the first t0 steps (thesis ``f = sig_n * length``). Deviation,
  stated: the thesis's ductile setup has soft-bonded side walls in the script but "free elastic
  walls" in the text; we use free frictionless walls.

Matrix types (``material.matrix``, default ``ductile`` = the above):

* ``elastic`` (thesis "elastic matrix", Fig 7-3, appendix "ELASTIC SETUP"): every disc bonded.
  Matrix discs (tag 2) are a second bonded ``CohFrictMat`` with ``material.matrix_young`` (E1,
  default ``young``) and ``material.matrix_cohesion`` (C1); every bond, matrix-matrix *and*
  matrix-layer, gets the matrix's BrittleBeam constants (thesis: interface bonds = matrix
  bonds), then layer-layer bonds the layer's (E2 = ``young``, C2 = ``cohesion``;
  :class:`scenes.ch7_matrix.LayerBonds`). No quasi-viscous hook. Translational and
  rotational viscous damping ``material.damping`` / ``rot_damping`` (thesis 0.01 each,
  :class:`~yade_scripts.hooks.LinearDamping`). Side walls soft-bonded (thesis
  ``NRotSoftBondedWallPrms``): the matrix discs within r_max of a side edge move with their
  wall along x and slide freely along it (:class:`yade_scripts.controllers.BoundRow` ``soft``);
  their contact-force sums are recorded as ``left_row_fx`` / ``right_row_fx``. The thesis uses
  round welded layer ends here (config). dt 0.01 at density 1 (thesis 0.01).
* ``double`` (thesis "double matrix", Fig 7-4): the layer inside an open band of elastic bonded
  matrix (tag 2, ``geometry.band_thickness``, same dip, bonded to the side walls as above)
  inside the quasi-viscous matrix (tag 0). The viscous hook acts on every pair (thesis:
  ``elastic1``/``dashpot1`` with tag mask 0); band and layer discs are flagged for the doubled
  forces (thesis ``elastic2``/``dashpot2`` double pairs involving the band; ours, as above,
  only pairs whose both discs are flagged). YADE computes bonds/contacts among layer and band
  discs (band-layer bonds with the band's constants) and disc-wall contacts.

Time step: ``run.dt_factor x r_min sqrt(density / young)``
(``yade_scripts.timestep.scene_dt``), known
before the run so ``loading.final_strain`` gives the step count (thesis nt formula); the runner
refuses a dt above the critical estimate (bond rotation of the smallest discs is the limit:
~0.07 r_min sqrt(rho/E)). Mass scaling = ``material.density`` > 1 (dt grows as sqrt(density)).
"""

from __future__ import annotations

import numpy as np

from packing import regions
from scenes import ch7_matrix as mx
from scenes.registry import BONDED_KEYS, PACKING_KEYS, RUN_KEYS, ConfigError, Family
from yade_scripts import bonds
from yade_scripts import controllers as ctl
from yade_scripts import engines as eng
from yade_scripts import hooks as hk
from yade_scripts import materials as mat
from yade_scripts.timestep import scene_dt, steps_for_strain

# group masks (yade_scripts.engines): walls see everyone; layer and matrix never meet in YADE
# (the hook does those pairs); matrix-matrix pairs are skipped by the collider's
# avoidSelfInteractionMask


def layer_angle(spec) -> float:
    """Direction of the layer, degrees anticlockwise from +x (the layer dips down to the right)."""
    return -float(spec["geometry"]["dip"])


def layer_mask(spec, pos) -> np.ndarray:
    g = spec["geometry"]
    w, h = spec["packing"]["width"], spec["packing"]["height"]
    return regions.oblique_layer(pos, (0.5 * w, 0.5 * h), layer_angle(spec), g["thickness"],
                                 g.get("length", np.inf), g.get("ends", "open"))


MATRIX_TYPES = ("ductile", "elastic", "double")
DUCTILE_TAG, LAYER_TAG, ELASTIC_TAG = 0, 1, 2


def matrix_type(spec) -> str:
    kind = spec["material"].get("matrix", "ductile")
    if kind not in MATRIX_TYPES:
        raise ValueError(f"material.matrix must be one of {MATRIX_TYPES}, got {kind!r}")
    if kind == "double" and "band_thickness" not in spec["geometry"]:
        raise ValueError("material.matrix = double needs geometry.band_thickness (> thickness)")
    if kind == "double" and spec["geometry"]["band_thickness"] <= spec["geometry"]["thickness"]:
        raise ValueError(f"geometry.band_thickness = {spec['geometry']['band_thickness']} must "
                         f"exceed geometry.thickness = {spec['geometry']['thickness']}")
    if kind != "ductile" and "matrix_cohesion" not in spec["material"]:
        raise ValueError(f"material.matrix = {kind} needs material.matrix_cohesion (>= 0)")
    return kind


def disc_tags(spec, pos) -> np.ndarray:
    """0 quasi-viscous matrix, 1 layer, 2 elastic (bonded) matrix, per :func:`matrix_type`."""
    kind = matrix_type(spec)
    lay = layer_mask(spec, pos)
    if kind == "elastic":
        el = ~lay
    elif kind == "double":
        w, h = spec["packing"]["width"], spec["packing"]["height"]
        el = regions.oblique_layer(pos, (0.5 * w, 0.5 * h), layer_angle(spec),
                                   spec["geometry"]["band_thickness"]) & ~lay
    else:
        el = np.zeros(len(lay), bool)
    return np.where(lay, LAYER_TAG, np.where(el, ELASTIC_TAG, DUCTILE_TAG))


def add_discs(spec, O, pos, rad, tags, kind: str = "ductile", densities: dict | None = None,
              layer_young: float | None = None):
    """Materials (layer bonded, quasi-viscous matrix, [elastic matrix], walls, in this order)
    and one disc per packing entry, material and group mask by ``tags`` (DUCTILE_TAG,
    LAYER_TAG, ELASTIC_TAG), mass from ``material.density`` (or ``densities[tag]``), the layer
    material's Young's modulus ``material.young`` (or ``layer_young``). Returns
    ``(particle ids, wall material)``. Shared with the chapter-8 family (scenes/ch8.py)."""
    from yade import utils

    m = spec["material"]
    model = m.get("bond_model", "brittle_beam")
    esys = model == "esys_thesis"  # no bond may break in the bonding step on YADE's constants
    bmat = mat.bonded_material(O, m["young"] if layer_young is None else layer_young,
                               m["poisson"], m["density"], m["cohesion"], m["tan_phi"],
                               label="layer", unbreakable_bonding=esys)
    e_young = float(m.get("matrix_young", m["young"]))
    by_tag = {LAYER_TAG: bmat, DUCTILE_TAG: mat.matrix_material(O, m["young"])}
    if kind != "ductile":
        by_tag[ELASTIC_TAG] = mat.bonded_material(O, e_young, m["poisson"], m["density"],
                                                  m["matrix_cohesion"], m["tan_phi"],
                                                  label="elastic_matrix",
                                                  unbreakable_bonding=esys)
    wmat = mat.wall_material(O, m["young"])
    pids = []
    for (x, y), r, tg in zip(pos, rad, tags, strict=True):
        b = utils.sphere((float(x), float(y), 0.0), float(r), material=by_tag[int(tg)])
        b.state.blockedDOFs = "zXY"
        mat.set_disc_mass(b, (densities or {}).get(int(tg), m["density"]))
        b.groupMask = eng.MATRIX_MASK if tg == DUCTILE_TAG else eng.LAYER_MASK
        pids.append(O.bodies.append(b))
    return pids, wmat


def set_engines(spec, O) -> None:
    """Engines of the boudinage scenes (shared with scenes/ch8.py): bonds made at touch
    (detection 1.0), then widened to ``bond_detection_factor`` for the bonding step between
    layer discs (bonds.finish_bonding resets it to 1 after it); no matrix-matrix interactions
    in YADE; Cundall-Strack contacts for the FrictMat matrix discs; the run switches; the time
    step known before the run."""
    O.engines = eng.bonded_engines(
        1.0, 0.0, avoid_mask=eng.AVOID_MASK, frictional=True,
        rolling_resistance=spec["material"].get("rolling_resistance", "all_contacts"))
    bonds.set_detection_factor(O, spec["material"]["bond_detection_factor"])
    bonds.store_run_switches(O, spec)
    O.dt = scene_dt(spec)


def layer_bond_constants(m: dict, young=None, cohesion=None) -> dict:
    """The layer bonds' constants (young, poisson, cohesion, tan_phi[, model]) of a material
    block; ``young`` / ``cohesion`` replace the block's (scaled layers, scenes/ch8.py)."""
    model = m.get("bond_model", "brittle_beam")
    return {"young": m["young"] if young is None else young, "poisson": m["poisson"],
            "cohesion": m["cohesion"] if cohesion is None else cohesion,
            "tan_phi": m["tan_phi"], **({"model": model} if model == "esys_thesis" else {})}


def sets_bond_constants(m: dict) -> bool:
    """True if the bond model sets constants after the bonding step (brittle_beam,
    esys_thesis); False: YADE's own radius-scaled constants (yade_scaled)."""
    return m.get("bond_model", "brittle_beam") in ("brittle_beam", "esys_thesis")


def build_boudinage_pure_shear(spec, O, packing) -> dict:
    m, ld = spec["material"], spec["loading"]
    w, h = spec["packing"]["width"], spec["packing"]["height"]
    pos, rad = packing["pos"], packing["radius"]
    kind = matrix_type(spec)
    tags = disc_tags(spec, pos)
    e_young = float(m.get("matrix_young", m["young"]))
    pids, wmat = add_discs(spec, O, pos, rad, tags, kind)
    rmax = float(np.max(rad))
    # soft-bonded side walls (elastic / double): elastic matrix discs within r_max of an edge
    x = np.asarray(pos)[:, 0]
    el = tags == ELASTIC_TAG
    rows = ({"left_row": [pids[i] for i in np.flatnonzero(el & (x < rmax))],
             "right_row": [pids[i] for i in np.flatnonzero(el & (x > w - rmax))]}
            if kind != "ductile" else None)
    t = rmax
    wall_mass = ld.get("wall_mass", 10.0)
    walls = {}
    for name, c, half, dyn, axis in (
        ("left", (-t, 0.5 * h, 0), (t, h, 4 * rmax), False, 0),
        ("right", (w + t, 0.5 * h, 0), (t, h, 4 * rmax), False, 0),
        ("bottom", (0.5 * w, -t, 0), (1.5 * w, t, 4 * rmax), True, 1),
        ("top", (0.5 * w, h + t, 0), (1.5 * w, t, 4 * rmax), True, 1),
    ):
        bid = ctl.make_wall(O, c, half, wmat, dynamic=dyn, axis=axis, mass=wall_mass)
        O.bodies[bid].groupMask = eng.WALL_MASK
        walls[name] = bid
    set_engines(spec, O)
    beam = sets_bond_constants(m)  # constants set after the bonding step
    layer_consts = layer_bond_constants(m)
    # every bond first gets the elastic matrix's constants (interface = matrix bonds); the
    # LayerBonds hook then sets the layer-layer ones (scenes.ch7_matrix)
    consts = ((layer_consts if kind == "ductile" else
               {**layer_consts, "young": e_young, "cohesion": m["matrix_cohesion"]})
              if beam else None)
    extra = {"rows": rows, "layer_constants": layer_consts if beam else None} if rows else {}
    return {
        **extra,
        "walls": {"left": [walls["left"], 0, t], "right": [walls["right"], 0, -t],
                  "bottom": [walls["bottom"], 1, t, 1], "top": [walls["top"], 1, -t, 1]},
        "wall_half": t,
        "particle_ids": pids,
        "tags": [int(v) for v in tags],
        "layer_angle_deg": layer_angle(spec),
        "width0": w,
        "height0": h,
        "bond_constants": consts,
        "domain": [-2 * w, 3 * w, -h, 2 * h],
    }


def attach_boudinage_pure_shear(spec, info) -> list:
    ctrls = ctl.pure_shear(info, spec["loading"])
    rows = info.get("rows")
    if rows:  # after the side walls' own controllers (they set the walls' velocities)
        from yade import O

        wl = info["walls"]
        for name, wall in (("left_row", "left"), ("right_row", "right")):
            row = ctl.BoundRow(name, wl[wall][0], rows[name], 0, "soft")
            row.setup(O)
            ctrls.append(row)
    return ctrls


STEPPERS = ("yade_hook", "numba")


def matrix_stepper(spec) -> str:
    """``matrix.stepper``: ``yade_hook`` (default: every disc in YADE, the matrix forces by
    :class:`yade_scripts.hooks.ViscousMatrixHook`) or ``numba`` (the quasi-viscous matrix
    discs stepped outside YADE, :class:`coupling.matrix_band.MatrixStepper`)."""
    kind = spec.get("matrix", {}).get("stepper", "yade_hook")
    if kind not in STEPPERS:
        raise ValueError(f"matrix.stepper = {kind!r}: allowed {list(STEPPERS)}")
    return kind


def viscous_law(spec, info) -> tuple[list, np.ndarray]:
    """The discs the quasi-viscous law acts on (every disc, see module doc; none for the
    elastic matrix) and their doubling flags (``material.layer_double``)."""
    m = spec["material"]
    kind = matrix_type(spec)
    ids = [int(i) for i in info["particle_ids"]]
    tags = np.asarray(info["tags"])
    if kind == "elastic":
        return [], np.zeros(0, bool)
    double = ((tags != DUCTILE_TAG) if m.get("layer_double", True)
              else np.zeros(len(ids), bool))
    if kind == "ductile":
        double &= tags == LAYER_TAG
    return ids, double


def own_matrix_ids(spec, info) -> list:
    """With ``matrix.stepper: numba``: the discs stepped outside YADE, i.e. the quasi-viscous
    matrix discs that no boundary row ties to a wall (YADE keeps the layer, the walls and
    anything bonded or driven)."""
    if matrix_stepper(spec) != "numba" or matrix_type(spec) == "elastic":
        return []
    rows = {int(i) for r in (info.get("rows") or {}).values() for i in r}
    return [int(i) for i, t in zip(info["particle_ids"], info["tags"], strict=True)
            if t == DUCTILE_TAG and int(i) not in rows]


def stepper_boudinage_pure_shear(spec, info, O):
    """The numba matrix stepper (``matrix.stepper: numba``), else None (``O.step()``). Shared
    with the chapter-8 family."""
    own = own_matrix_ids(spec, info)
    if not own:
        return None
    from coupling.matrix_band import MatrixStepper

    m = spec["material"]
    ids, double = viscous_law(spec, info)
    flag = dict(zip(ids, double.tolist(), strict=True))
    mine = set(own)
    band = [i for i in ids if i not in mine]
    walls = [int(w[0]) for w in info["walls"].values()]
    mb = spec.get("matrix", {})
    skin = float(mb.get("skin", 1.5)) * spec["packing"]["r_min"]
    # boundary rows: their forces are read from O.forces (controllers, recorder)
    rows = [int(i) for r in (info.get("rows") or {}).values() for i in r]
    return MatrixStepper(O, own, band, walls, m["stiffness"], m["viscosity"],
                         m.get("cutoff", 1.0), double=[flag[i] for i in own + band],
                         dash_half=m.get("dash_half", False), skin=skin, api_ids=rows,
                         raw=mb.get("raw_exchange", True))


def hooks_boudinage_pure_shear(spec, info, O) -> list:
    m = spec["material"]
    kind = matrix_type(spec)
    ids = info["particle_ids"]
    tags = np.asarray(info["tags"])
    hooks = []
    own = set(own_matrix_ids(spec, info))  # stepped outside YADE (numba): not the hooks'
    if kind != "elastic" and not own:  # the quasi-viscous matrix acts on every pair
        vids, double = viscous_law(spec, info)
        hooks.append(hk.ViscousMatrixHook(O, vids, m["stiffness"], m["viscosity"],
                                           m.get("cutoff", 1.0), double=double,
                                           dash_half=m.get("dash_half", False)))
    if kind != "ductile" and info.get("layer_constants"):
        hooks.append(mx.LayerBonds([i for i, t in zip(ids, tags, strict=True)
                                    if t == LAYER_TAG], info["layer_constants"]))
    g = m.get("rot_damping", 0.0)
    if g > 0:  # the numba matrix discs carry no spin
        hooks.append(hk.RotationalDamping(O, [i for i in ids if int(i) not in own], g))
    gl = m.get("damping", 0.0)
    if kind == "elastic" and gl > 0:
        bound = {int(i) for r in (info.get("rows") or {}).values() for i in r}
        hooks.append(hk.LinearDamping(O, [i for i in ids if int(i) not in bound], gl))
    return hooks


def check_stepper(spec: dict, where: str) -> None:
    """``matrix.stepper`` one of :data:`STEPPERS`, ``matrix.skin`` > 0 (fraction of r_min)."""
    mb = spec.get("matrix", {})
    st = mb.get("stepper", "yade_hook")
    if st not in STEPPERS:
        raise ConfigError(f"{where}: matrix.stepper = {st!r}: allowed {list(STEPPERS)}")
    if not mb.get("skin", 1.5) > 0:
        raise ConfigError(f"{where}: matrix.skin = {mb.get('skin')!r}: allowed > 0 (neighbour-"
                          "list skin as a fraction of packing.r_min)")


def check_matrix(spec: dict, where: str) -> None:
    """Matrix types: elastic and double need the elastic matrix's bond cohesion; double needs a
    band thicker than the layer."""
    m, g = spec["material"], spec["geometry"]
    kind = m.get("matrix", "ductile")
    check_stepper(spec, where)
    if kind in ("elastic", "double") and "matrix_cohesion" not in m:
        raise ConfigError(f"{where}: material.matrix = {kind} needs material.matrix_cohesion "
                          "(>= 0, the elastic matrix's micro cohesion)")
    if kind == "double" and not g.get("band_thickness", 0) > g["thickness"]:
        raise ConfigError(f"{where}: material.matrix = double needs geometry.band_thickness "
                          f"> geometry.thickness = {g['thickness']} (got "
                          f"{g.get('band_thickness')})")


BOUDINAGE_PURE_SHEAR = Family(
    "boudinage_pure_shear", build_boudinage_pure_shear, attach_boudinage_pure_shear,
    {"packing": PACKING_KEYS, "material": BONDED_KEYS + ("stiffness", "viscosity"),
     "loading": ("strain_rate", "t0", "t1", "confining_stress", "final_strain"),
     "run": RUN_KEYS, "guards": ("max_speed",), "geometry": ("dip", "thickness", "ends")},
    hooks=hooks_boudinage_pure_shear, stepper=stepper_boudinage_pure_shear,
    derive=steps_for_strain, check=check_matrix)
