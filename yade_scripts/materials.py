"""Material and interaction choices, in one place, for every scene (model units).

Bonded brittle material: YADE ``CohFrictMat`` + ``Ip2_CohFrictMat_CohFrictMat_CohFrictPhys`` +
``Law2_ScGeom6D_CohFrictPhys_CohesionMoment`` (rotational bonds carrying normal, shear, bending
and twist; fragile; Mohr-Coulomb shear strength ``shearAdhesion + Fn tan(phi)``; after breaking an
elastic-frictional contact with the same tan(phi)). Chosen over JCFpm because the thesis's
``BrittleBeamPrms`` bonds carry moments and JCFpm has none (../shared/docs/esys-to-yade.md).

Discs: YADE makes spheres; 2D discs of unit thickness get mass pi r^2 rho and inertia m r^2 / 2
(ESyS ``force2dComputations(True)``), set explicitly in :func:`set_disc_mass`.
"""

from __future__ import annotations

import math


def bonded_material(O, young: float, poisson: float, density: float, cohesion: float,
                    tan_phi: float, label: str = "bonded"):
    """Append a cohesive CohFrictMat; ``cohesion`` is the micro cohesion C (stress units).

    Normal (tensile) strength C / tan(phi), as ESyS's BrittleBeam in 2D (F_n,max = pi C/tan phi).
    Returns the material id.
    """
    from yade.wrapper import CohFrictMat

    return O.materials.append(
        CohFrictMat(
            young=young, poisson=poisson, density=density,
            frictionAngle=math.atan(tan_phi), isCohesive=True,
            normalCohesion=cohesion / max(tan_phi, 1e-12), shearCohesion=cohesion,
            momentRotationLaw=True, fragile=True, alphaKr=1.0, alphaKtw=1.0, label=label,
        )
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


def bonded_engines(detection_factor: float, damping: float, extra=()):
    """Engine list for bonded discs between Box walls, driven by a Python loop around O.step().

    ``detection_factor`` > 1 bonds neighbours within that fraction of their radii at the first
    step; :func:`finish_bonding` resets it to 1 afterwards.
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
        Law2_ScGeom6D_CohFrictPhys_CohesionMoment,
        NewtonIntegrator,
    )

    return [
        ForceResetter(),
        InsertionSortCollider(
            [Bo1_Sphere_Aabb(aabbEnlargeFactor=detection_factor, label="bo1s"), Bo1_Box_Aabb()]
        ),
        InteractionLoop(
            [Ig2_Sphere_Sphere_ScGeom6D(interactionDetectionFactor=detection_factor, label="ig2s"),
             Ig2_Box_Sphere_ScGeom6D()],
            [Ip2_CohFrictMat_CohFrictMat_CohFrictPhys(setCohesionNow=True,
                                                      setCohesionOnNewContacts=False,
                                                      label="ip2coh")],
            [Law2_ScGeom6D_CohFrictPhys_CohesionMoment(always_use_moment_law=True,
                                                       label="law2coh")],
        ),
        *extra,
        NewtonIntegrator(damping=damping, label="newton"),
    ]


def finish_bonding(O) -> None:
    """After the first step: back to contact detection at touch, no new bonds."""
    for e in O.engines:
        name = type(e).__name__
        if name == "InsertionSortCollider":
            for f in e.boundDispatcher.functors:
                if type(f).__name__ == "Bo1_Sphere_Aabb":
                    f.aabbEnlargeFactor = 1.0
        if name == "InteractionLoop":
            for f in e.geomDispatcher.functors:
                if type(f).__name__ == "Ig2_Sphere_Sphere_ScGeom6D":
                    f.interactionDetectionFactor = 1.0
