"""Bonds of the brittle material: which pairs are bonded, and their constants (model units).

BrittleBeam constants (``bond_model: brittle_beam``): YADE scales bond stiffness and strength
with the radii; ESyS's 2D ``BrittleBeamPrms`` does not. :func:`set_brittle_beam_bonds` overwrites
every bond after creation with kn = kr = pi E, ks = ktw = pi G (G = E / 2(1 + nu)), tensile
strength pi C / tan(phi), shear strength pi C. Difference that stays: YADE 2023.02a's
CohesionMoment law breaks a bond only on tension or on Mohr-Coulomb shear (Fs > pi C + Fn tan
phi); bending and twist moments are carried elastically but never break it (ESyS adds them to
the utilisation). Contacts that form after bonding (or re-form after breaking) get YADE's radius
scaled stiffness of the same material (frictional, mu = tan(phi) = 0.6).
"""

from __future__ import annotations

import math


def set_brittle_beam_bonds(O, young: float, poisson: float, cohesion: float,
                           tan_phi: float) -> int:
    """Set ESyS 2D BrittleBeam constants on every unbroken cohesive interaction; returns the
    number of bonds set. Call once after the bonding step."""
    kn = math.pi * young
    ks = math.pi * young / (2.0 * (1.0 + poisson))
    fn_max = math.pi * cohesion / max(tan_phi, 1e-12)
    fs_max = math.pi * cohesion
    n = 0
    for i in O.interactions:
        ph = i.phys
        if ph is None or not i.isReal or not hasattr(ph, "normalAdhesion"):
            continue
        if ph.cohesionBroken:
            continue
        ph.kn, ph.kr, ph.ks, ph.ktw = kn, kn, ks, ks
        ph.normalAdhesion = fn_max
        ph.shearAdhesion = fs_max
        n += 1
    return n


def bond_pairs(pos, rad, detection_factor: float):
    """Pairs YADE bonds at the first step: centre distance < detection_factor (r1 + r2)."""
    import numpy as np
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
    ``bond_constants`` (young, poisson, cohesion, tan_phi) the bonds get ESyS BrittleBeam
    constants (:func:`set_brittle_beam_bonds`). Returns the number of bonds so set."""
    set_detection_factor(O, 1.0)
    if bond_constants:
        return set_brittle_beam_bonds(O, **bond_constants)
    return 0
