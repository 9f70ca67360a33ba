"""YADE materials and disc bodies of every scene (model units).

Bonded brittle material: YADE ``CohFrictMat`` + ``Ip2_CohFrictMat_CohFrictMat_CohFrictPhys`` +
``Law2_ScGeom6D_CohFrictPhys_CohesionMoment`` (rotational bonds carrying normal, shear, bending
and twist; fragile; Mohr-Coulomb shear strength ``shearAdhesion + Fn tan(phi)``; after breaking an
elastic-frictional contact with the same tan(phi)). Chosen over JCFpm because the thesis's
``BrittleBeamPrms`` bonds carry moments and JCFpm has none (../shared/docs/esys-to-yade.md).
Bond constants and bonding: :mod:`yade_scripts.bonds`; engine lists: :mod:`yade_scripts.engines`.

Discs: YADE makes spheres; 2D discs of unit thickness get mass pi r^2 rho and inertia m r^2 / 2
(ESyS ``force2dComputations(True)``), set explicitly in :func:`set_disc_mass`.
"""

from __future__ import annotations

import math

# cohesion (stress units) of the material while bonds are made with unbreakable_bonding
BONDING_COHESION = 1.0e100


def bonded_material(O, young: float, poisson: float, density: float, cohesion: float,
                    tan_phi: float, label: str = "bonded", eta_roll: float | None = None,
                    unbreakable_bonding: bool = False):
    """Append a cohesive CohFrictMat; ``cohesion`` is the micro cohesion C (stress units).

    Normal (tensile) strength C / tan(phi), as ESyS's BrittleBeam in 2D (F_n,max = pi C/tan phi).
    ``eta_roll`` (dimensionless, optional; YADE's etaRoll = etaTwist): bending and twisting
    moments of every contact, bonds included, limited plastically to eta_roll min(r1, r2) |Fn|
    (YADE applies it correctly only with the incremental moment form: :func:`bonded_engines`
    ``incremental_moments``); None keeps YADE's default -1 (elastic, unlimited).
    ``unbreakable_bonding``: the material's cohesion is :data:`BONDING_COHESION` instead, so
    that no bond breaks in the bonding step on YADE's own constants (the bond model then sets
    every bond's strengths itself: ``esys_thesis``); ``cohesion`` is then unused here.
    Returns the material id.
    """
    from yade.wrapper import CohFrictMat

    extra = {} if eta_roll is None else {"etaRoll": float(eta_roll), "etaTwist": float(eta_roll)}
    if unbreakable_bonding:
        cohesion, tan_phi_coh = BONDING_COHESION, 1.0
    else:
        tan_phi_coh = tan_phi
    return O.materials.append(
        CohFrictMat(
            young=young, poisson=poisson, density=density,
            frictionAngle=math.atan(tan_phi), isCohesive=True,
            normalCohesion=cohesion / max(tan_phi_coh, 1e-12), shearCohesion=cohesion,
            momentRotationLaw=True, fragile=True, alphaKr=1.0, alphaKtw=1.0, label=label,
            **extra,
        )
    )


def matrix_material(O, young: float, label: str = "matrix"):
    """YADE material of quasi-viscous matrix discs: frictionless and non-cohesive, so that
    YADE's contacts of matrix discs with walls (and bonded discs) are purely repulsive."""
    from yade.wrapper import FrictMat

    return O.materials.append(
        FrictMat(young=young, poisson=0.3, density=1.0, frictionAngle=0.0, label=label)
    )


def wall_material(O, young: float, tan_phi: float = 0.0, label: str = "wall"):
    """Non-cohesive material for boundary walls (frictionless by default)."""
    from yade.wrapper import CohFrictMat

    return O.materials.append(
        CohFrictMat(young=young, poisson=0.3, density=1.0, frictionAngle=math.atan(tan_phi),
                    isCohesive=False, momentRotationLaw=False, label=label)
    )


def set_disc_mass(body, density: float) -> None:
    """Disc of unit thickness: m = pi r^2 rho, I = m r^2 / 2 (all three axes, rotation about z)."""
    r = body.shape.radius
    m = math.pi * r * r * density
    body.state.mass = m
    i = 0.5 * m * r * r
    body.state.inertia = (i, i, i)
