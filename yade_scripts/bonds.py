"""Bonds of the brittle material: which pairs are bonded, and their constants (model units).

Four bond models (``material.bond_model``; docs/bonds.md):

- ``yade_scaled`` (calibration scenes' default): YADE's own radius-scaled CohFrictPhys constants.
- ``brittle_beam`` (ch. 7 default): ESyS's ``BrittleBeamPrms`` with 2D mode set *before* the
  bonds are made, i.e. no size scaling. :func:`set_brittle_beam_bonds` overwrites every bond
  after creation with kn = kr = pi E, ks = ktw = pi G (G = E / 2(1 + nu)), tensile strength
  pi C / tan(phi), shear strength pi C. YADE 2023.02a's CohesionMoment law breaks such a bond
  only on tension or on Mohr-Coulomb shear (Fs > pi C + Fn tan phi); moments never break it.
- ``esys_thesis``: ESyS-Particle 2.3.5's ``BrittleBeamPrms`` as the thesis scripts use it:
  the bonds are made before ``force2dComputations(True)``, so each one carries the size-scaled
  (3D) constants ESyS fixes at creation from its initial centre distance d0
  (``CRotBondedInteraction``'s constructor, mean-radius scaling: R = d0 / 2, A = R^2,
  I = R^4 / 4, J = R^4 / 2, L = d0, times the parameter set's pi): :func:`esys_thesis_constants`.
  The bending moment ESyS computes is 0.5 kb theta, so YADE's kr is kb / 2. The rest length is
  r1 + r2 (ESyS's ``r_0Norm``; YADE's Fn = kn (r1 + r2 - d - unp) with unp = 0 is the same).
  Failure is ESyS's combined criterion (:mod:`dem_kernels.bond_failure`), checked after every
  step by the recorder (:meth:`yade_scripts.recorder.Recorder.watch`), on top of YADE's own
  tension and shear breaking (the same criterion without the moment term, since
  Fs_max / Fn_max = tan phi). :func:`set_esys_thesis_bonds` marks the scene
  (``O.tags["bond_model"]``) so the recorder knows.

- ``lsm_central`` (chapter 6.4/6.5 coupled scenes, SI per unit depth): the thesis's ch. 6 DEM
  (6.2.2, the initial Lattice Solid Model of Mora & Place 1994): central bonds
  ``F = k (r - r0)`` with a constant ``k`` (``material.stiffness`` [N/m per m depth]) and the
  rest length r0 = the distance the bond was made at (stress-free start), no shear stiffness,
  no moments; a bond breaks in tension when ``r - r0 > break_strain (r1 + r2)``
  (YADE's own fragile tension break on ``normalAdhesion = k break_strain (r1 + r2)``).
  :func:`set_lsm_central_bonds`. Why not the BrittleBeam models here: the thesis's ch. 6 used
  this simpler DEM (it names rotational bonds as a possible extension), and ESyS's 2D
  BrittleBeam constants (pi E for both kn and the bending kr) are model-unit constants whose
  bending stiffness in SI with sub-millimetre discs would make the rotation step ~1e4 times
  smaller than the translation step.

After breaking, every model leaves an elastic-frictional contact (Cundall-Strack, mu = tan(phi) =
0.6), as :func:`set_breaking_state` (YADE's ``SetBreakingState``) leaves it. Contacts that form
after bonding get YADE's radius-scaled stiffness of the same material.
"""

from __future__ import annotations

import math

import numpy as np

MODELS = ("yade_scaled", "brittle_beam", "esys_thesis")
MODEL_TAG = "bond_model"  # O.tags key naming the model whose failure check the recorder runs
# M_b,max = ESYS_BEND_FACTOR sqrt(kr / kn) F_n,max for esys_thesis bonds (esys_bending_strength)
ESYS_BEND_FACTOR = math.sqrt(0.5)


def esys_thesis_constants(d0, young: float, poisson: float, cohesion: float,
                          tan_phi: float) -> dict:
    """ESyS's per-bond constants of ``BrittleBeamPrms`` (E, nu, C, tan phi) for a bond made at
    centre distance ``d0`` before 2D mode was on, as YADE CohFrictPhys values (arrays in,
    arrays out). ESyS: kr = pi E A / L, ks = pi G A / L, kb = pi E I / L, kt = pi G J / L,
    Fn_max = pi (C / tan phi) A, Fs_max = pi C A, Mb_max = pi (C / tan phi) I / R,
    Mt_max = pi C J / R with R = d0 / 2, A = R^2, I = R^4 / 4, J = R^4 / 2, L = d0; YADE's
    kr (bending) is kb / 2, since ESyS's moment is 0.5 kb theta."""
    d0 = np.asarray(d0, float)
    g = young / (2.0 * (1.0 + poisson))
    r = 0.5 * d0
    a, i, j = r * r, r**4 / 4.0, r**4 / 2.0
    c_n = cohesion / max(tan_phi, 1e-12)
    return {
        "kn": math.pi * young * a / d0,
        "ks": math.pi * g * a / d0,
        "kr": 0.5 * math.pi * young * i / d0,
        "ktw": math.pi * g * j / d0,
        "fn_max": math.pi * c_n * a,
        "fs_max": math.pi * cohesion * a,
        "mb_max": math.pi * c_n * i / r,
        "mt_max": math.pi * cohesion * j / r,
    }


def esys_bending_strength(fn_max, kn, kr):
    """M_b,max of an esys_thesis bond from what YADE keeps of it: ESyS's d0 is not stored, but
    kr / kn = d0^2 / 32 and M_b,max / F_n,max = R / 4 = d0 / 8, so
    M_b,max = sqrt(kr / (2 kn)) F_n,max (0 where kn <= 0)."""
    fn_max, kn, kr = (np.asarray(v, float) for v in (fn_max, kn, kr))
    with np.errstate(divide="ignore", invalid="ignore"):
        out = ESYS_BEND_FACTOR * np.sqrt(kr / kn) * fn_max
    return np.where(kn > 0, out, 0.0)


def _bonds(O):
    """The unbroken cohesive interactions of ``O`` (or of an object with ``interactions``)."""
    for i in O.interactions:
        ph = i.phys
        if ph is None or not i.isReal or not hasattr(ph, "normalAdhesion"):
            continue
        if ph.cohesionBroken:
            continue
        yield i, ph


def set_brittle_beam_bonds(O, young: float, poisson: float, cohesion: float,
                           tan_phi: float) -> int:
    """Set ESyS 2D BrittleBeam constants on every unbroken cohesive interaction; returns the
    number of bonds set. Call once after the bonding step."""
    kn = math.pi * young
    ks = math.pi * young / (2.0 * (1.0 + poisson))
    fn_max = math.pi * cohesion / max(tan_phi, 1e-12)
    fs_max = math.pi * cohesion
    n = 0
    for _, ph in _bonds(O):
        ph.kn, ph.kr, ph.ks, ph.ktw = kn, kn, ks, ks
        ph.normalAdhesion = fn_max
        ph.shearAdhesion = fs_max
        n += 1
    return n


def set_esys_thesis_bonds(O, young: float, poisson: float, cohesion: float,
                          tan_phi: float) -> int:
    """Give every unbroken cohesive interaction ESyS's thesis-order constants
    (:func:`esys_thesis_constants`) from its initial centre distance d0 (r1 + r2 minus the
    penetration depth of the bonding step: the distance the bond was made at), set the rest
    length r1 + r2 (unp = 0) and mark the scene for the recorder's failure check. The loads of
    the bonding step are re-expressed with the new stiffnesses (normal force kn (r1 + r2 - d0),
    shear force and bending moment scaled by the stiffness ratio: YADE carries the shear force,
    and an incremental moment, over to the next step), so the first check after it is ESyS's
    first check. Returns the number of bonds set. Call once right after the bonding step."""
    n = 0
    for i, ph in _bonds(O):
        g = i.geom
        d0 = g.refR1 + g.refR2 - g.penetrationDepth
        c = esys_thesis_constants(d0, young, poisson, cohesion, tan_phi)
        ks0, kr0 = ph.ks, ph.kr
        ph.kn, ph.ks, ph.kr, ph.ktw = (float(c[k]) for k in ("kn", "ks", "kr", "ktw"))
        ph.normalForce = g.normal * (ph.kn * g.penetrationDepth)
        ph.shearForce = ph.shearForce * (ph.ks / ks0 if ks0 > 0 else 0.0)
        ph.moment_bending = ph.moment_bending * (ph.kr / kr0 if kr0 > 0 else 0.0)
        ph.normalAdhesion = float(c["fn_max"])
        ph.shearAdhesion = float(c["fs_max"])
        ph.unp = 0.0
        n += 1
    if hasattr(O, "tags"):
        O.tags[MODEL_TAG] = "esys_thesis"
    return n


def set_lsm_central_bonds(O, stiffness: float, break_strain: float) -> int:
    """Give every unbroken cohesive interaction the thesis's ch. 6 central bond: normal
    stiffness ``stiffness`` [N/m], rest length = its current centre distance (``unp`` = the
    penetration depth of the bonding step, so the start is stress free), no shear, bending or
    twist stiffness, tensile strength ``stiffness x break_strain x (r1 + r2)`` [N], no shear
    failure (the bond carries no shear force); every disc is put at rest (the bonding step's
    motion came from the old rest length). Returns the number of bonds set. Call once right
    after the bonding step."""
    n = 0
    for i, ph in _bonds(O):
        g = i.geom
        ph.kn, ph.ks, ph.kr, ph.ktw = float(stiffness), 0.0, 0.0, 0.0
        ph.unp = g.penetrationDepth
        ph.normalForce = g.normal * 0.0
        ph.shearForce = g.normal * 0.0
        ph.normalAdhesion = float(stiffness * break_strain * (g.refR1 + g.refR2))
        ph.shearAdhesion = 1.0e100  # never reached: no shear force
        n += 1
    # the bonding step itself ran YADE's own constants with the rest length r1 + r2: pairs
    # bonded across a gap (detection factor > 1) pulled their discs together in that step
    # (0.15 m/s after it in the ch. 6.5 smoke block, breaking bonds at once); with the rest
    # length now the current distance, that motion is an artefact: the discs start at rest
    for b in O.bodies:
        if b.dynamic and hasattr(b.shape, "radius"):
            b.state.vel = (0.0, 0.0, 0.0)
            b.state.angVel = (0.0, 0.0, 0.0)
    return n


SETTERS = {"brittle_beam": set_brittle_beam_bonds, "esys_thesis": set_esys_thesis_bonds,
           "lsm_central": set_lsm_central_bonds}


def set_bonds(O, model: str = "brittle_beam", **constants) -> int:
    """The constants of bond model ``model`` (a key of :data:`SETTERS`) on every bond."""
    if model not in SETTERS:
        raise ValueError(f"material.bond_model = {model!r}: constants are set for "
                         f"{sorted(SETTERS)} only")
    return SETTERS[model](O, **constants)


def esys_check_on(O) -> bool:
    """The scene's bonds fail by ESyS's combined criterion (``esys_thesis``)."""
    return MODEL_TAG in O.tags.keys() and O.tags[MODEL_TAG] == "esys_thesis"


def set_breaking_state(phys) -> None:
    """Break a bond as YADE 2023.02a's own ``CohFrictPhys::SetBreakingState()`` does
    (cohesionBroken, both adhesions zero; checked in tests/dem_cases.py case_esys_break_state:
    unp, stiffnesses and moments are left as they are). At the next step the law erases a
    pair in tension (fragile, zero normal adhesion) and makes a compressed one frictional
    (shear limited to Fn tan phi), as after a break of its own."""
    phys.cohesionBroken = True
    phys.normalAdhesion = 0.0
    phys.shearAdhesion = 0.0


RAW_SWITCH = "raw_bond_reads"  # O.tags key of run.raw_bond_reads (store_run_switches)


def store_run_switches(O, spec: dict) -> None:
    """Keep the spec's recorder switches in the scene (``O.tags``, saved with every checkpoint,
    so a resumed run has them too): ``run.raw_bond_reads`` (default true; false: bond states
    always through YADE's API). Called by the families' ``build``; the recorder reads them at
    every (re)bind."""
    O.tags[RAW_SWITCH] = "1" if spec.get("run", {}).get("raw_bond_reads", True) else "0"


def scene_switch(O, key: str, default: bool = True) -> bool:
    """A boolean switch kept in ``O.tags`` ("1"/"0"), ``default`` if absent."""
    return O.tags[key] != "0" if key in O.tags.keys() else default


def bond_pairs(pos, rad, detection_factor: float):
    """Pairs YADE bonds at the first step: centre distance < detection_factor (r1 + r2)."""
    from scipy.spatial import cKDTree

    pairs = cKDTree(pos).query_pairs(detection_factor * 2.0 * rad.max(), output_type="ndarray")
    d = np.linalg.norm(pos[pairs[:, 0]] - pos[pairs[:, 1]], axis=1)
    return pairs[d < detection_factor * (rad[pairs[:, 0]] + rad[pairs[:, 1]])]


def set_detection_factor(O, factor: float) -> None:
    """Bond-detection reach of the sphere bounds and geometry functors (1 = contact at touch)."""
    for e in O.engines:
        name = type(e).__name__
        if name == "InsertionSortCollider":
            for f in e.boundDispatcher.functors:
                if type(f).__name__ == "Bo1_Sphere_Aabb":
                    f.aabbEnlargeFactor = factor
        if name == "InteractionLoop":
            for f in e.geomDispatcher.functors:
                if type(f).__name__ == "Ig2_Sphere_Sphere_ScGeom6D":
                    f.interactionDetectionFactor = factor


def finish_bonding(O, bond_constants: dict | None = None) -> int:
    """After the first step: back to contact detection at touch, no new bonds. With
    ``bond_constants`` (young, poisson, cohesion, tan_phi, and ``model``: brittle_beam if
    absent, or esys_thesis) the bonds get that model's constants (:func:`set_bonds`). Returns
    the number of bonds so set."""
    set_detection_factor(O, 1.0)
    if bond_constants:
        consts = dict(bond_constants)
        return set_bonds(O, consts.pop("model", "brittle_beam"), **consts)
    return 0
