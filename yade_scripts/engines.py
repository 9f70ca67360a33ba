"""YADE engine lists of the scene families and the group masks that select who meets whom.

Quasi-viscous matrix (Abe & Urai 2012): no YADE 2023.02a law does it (ViscElMat's kn is per
material, its tangential dashpot makes torque, and it has no pair law with CohFrictMat), so
matrix-matrix pairs are computed by our numba hook (:class:`yade_scripts.hooks.ViscousMatrixHook`)
and YADE never sees them: matrix discs carry :data:`MATRIX_MASK` and the collider's
``avoidSelfInteractionMask`` is :data:`AVOID_MASK` (YADE skips a pair whose two bodies have the
same group mask sharing a bit with it). YADE computes matrix-wall contacts (frictionless,
repulsive).
"""

from __future__ import annotations

# group masks, one scheme for every scene. YADE pairs two bodies whose masks share a bit, except
# two bodies of the same mask that shares a bit with the collider's avoidSelfInteractionMask.
MATRIX_MASK = 0b010  # quasi-viscous matrix discs: matrix-matrix pairs are the numba hook's
LAYER_MASK = 0b100  # bonded (brittle) discs
WALL_MASK = 0b111  # walls (controllers.make_wall): meet matrix, layer and default-mask (1) discs
AVOID_MASK = MATRIX_MASK


def frictional_engines(extra=(), box_contacts: bool = True, avoid_mask: int | None = None):
    """Engine list of frictional (FrictMat, Cundall-Strack) discs, with Box bounds, driven by a
    Python loop around O.step(); damping 0 (hooks' permanent forces would be scaled by Cundall
    damping). ``box_contacts``: compute disc-Box contacts (False: the walls only bound the
    scene, ch. 6.3); ``avoid_mask``: the collider's avoidSelfInteractionMask."""
    from yade.wrapper import (
        Bo1_Box_Aabb,
        Bo1_Sphere_Aabb,
        ForceResetter,
        Ig2_Box_Sphere_ScGeom,
        Ig2_Sphere_Sphere_ScGeom,
        InsertionSortCollider,
        InteractionLoop,
        Ip2_FrictMat_FrictMat_FrictPhys,
        Law2_ScGeom_FrictPhys_CundallStrack,
        NewtonIntegrator,
    )

    collider = InsertionSortCollider([Bo1_Sphere_Aabb(), Bo1_Box_Aabb()])
    if avoid_mask is not None:
        collider.avoidSelfInteractionMask = avoid_mask
    geoms = [Ig2_Sphere_Sphere_ScGeom()] + ([Ig2_Box_Sphere_ScGeom()] if box_contacts else [])
    return [
        ForceResetter(),
        collider,
        InteractionLoop(geoms, [Ip2_FrictMat_FrictMat_FrictPhys()],
                        [Law2_ScGeom_FrictPhys_CundallStrack()]),
        *extra,
        NewtonIntegrator(damping=0.0, label="newton"),
    ]


def matrix_engines(extra=()):
    """Engine list of a matrix-only scene between Box walls: YADE computes only disc-wall
    contacts (frictionless FrictPhys); matrix-matrix pairs are the hook's."""
    return frictional_engines(extra, box_contacts=True, avoid_mask=AVOID_MASK)





# material.rolling_resistance -> Law2_ScGeom6D_CohFrictPhys_CohesionMoment.always_use_moment_law.
# YADE 2023.02a (attribute doc, and measured in tests/dem_cases.py case_rolling_resistance):
# False computes and applies bending/twisting moments only while a contact is cohesive
# (cohesionBroken false); a broken bond and every contact formed after the bonding step
# (setCohesionOnNewContacts=False, so cohesionBroken true) then carry no moment, like ESyS's
# RotFriction. True gives every contact the elastic moments (kr, ktw), with no limit at
# etaRoll = -1. Default all_contacts (the calibration in materials.csv and the ch. 7 scenes).
ROLLING_RESISTANCE = {"all_contacts": True, "bonds_only": False}


def moment_law_everywhere(rolling_resistance: str = "all_contacts") -> bool:
    """always_use_moment_law for a ``material.rolling_resistance`` value (ValueError naming the
    key and the allowed values otherwise)."""
    if rolling_resistance not in ROLLING_RESISTANCE:
        raise ValueError(f"material.rolling_resistance = {rolling_resistance!r}: allowed "
                         f"{sorted(ROLLING_RESISTANCE)}")
    return ROLLING_RESISTANCE[rolling_resistance]


def bonded_engines(detection_factor: float, damping: float, extra=(),
                   rolling_resistance: str = "all_contacts", incremental_moments: bool = False,
                   avoid_mask: int | None = None, frictional: bool = False):
    """Engine list for bonded discs between Box walls, driven by a Python loop around O.step().

    ``detection_factor`` > 1 bonds neighbours within that fraction of their radii at the first
    step; :func:`finish_bonding` resets it to 1 afterwards. ``rolling_resistance``: which
    contacts carry bending/twisting moments (:data:`ROLLING_RESISTANCE`). ``incremental_moments``:
    YADE's useIncrementalForm (moments from relative angular velocity increments; needed for a
    finite etaRoll, :func:`bonded_material`). ``avoid_mask``: the collider's
    avoidSelfInteractionMask (ch. 7: no matrix-matrix interactions in YADE, the numba hook
    computes them). ``frictional``: also Cundall-Strack contacts for FrictMat bodies (the ch. 7
    matrix discs against walls and layer).
    """
    from yade.wrapper import (
        Bo1_Box_Aabb,
        Bo1_Sphere_Aabb,
        ForceResetter,
        Ig2_Box_Sphere_ScGeom6D,
        Ig2_Sphere_Sphere_ScGeom6D,
        InsertionSortCollider,
        InteractionLoop,
        Ip2_CohFrictMat_CohFrictMat_CohFrictPhys,
        Ip2_FrictMat_FrictMat_FrictPhys,
        Law2_ScGeom6D_CohFrictPhys_CohesionMoment,
        Law2_ScGeom_FrictPhys_CundallStrack,
        NewtonIntegrator,
    )

    collider = InsertionSortCollider(
        [Bo1_Sphere_Aabb(aabbEnlargeFactor=detection_factor, label="bo1s"), Bo1_Box_Aabb()]
    )
    if avoid_mask is not None:
        collider.avoidSelfInteractionMask = avoid_mask
    ip2 = [Ip2_CohFrictMat_CohFrictMat_CohFrictPhys(setCohesionNow=True,
                                                    setCohesionOnNewContacts=False,
                                                    label="ip2coh")]
    law2 = [Law2_ScGeom6D_CohFrictPhys_CohesionMoment(
        always_use_moment_law=moment_law_everywhere(rolling_resistance),
        useIncrementalForm=bool(incremental_moments), label="law2coh")]
    if frictional:
        ip2.append(Ip2_FrictMat_FrictMat_FrictPhys())
        law2.append(Law2_ScGeom_FrictPhys_CundallStrack())
    return [
        ForceResetter(),
        collider,
        InteractionLoop(
            [Ig2_Sphere_Sphere_ScGeom6D(interactionDetectionFactor=detection_factor, label="ig2s"),
             Ig2_Box_Sphere_ScGeom6D()],
            ip2,
            law2,
        ),
        *extra,
        NewtonIntegrator(damping=damping, label="newton"),
    ]
