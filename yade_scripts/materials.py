"""Material and interaction choices, in one place, for every scene (model units).

Bonded brittle material: YADE ``CohFrictMat`` + ``Ip2_CohFrictMat_CohFrictMat_CohFrictPhys`` +
``Law2_ScGeom6D_CohFrictPhys_CohesionMoment`` (rotational bonds carrying normal, shear, bending
and twist; fragile; Mohr-Coulomb shear strength ``shearAdhesion + Fn tan(phi)``; after breaking an
elastic-frictional contact with the same tan(phi)). Chosen over JCFpm because the thesis's
``BrittleBeamPrms`` bonds carry moments and JCFpm has none (../shared/docs/esys-to-yade.md).

Discs: YADE makes spheres; 2D discs of unit thickness get mass pi r^2 rho and inertia m r^2 / 2
(ESyS ``force2dComputations(True)``), set explicitly in :func:`set_disc_mass`.

BrittleBeam constants (``bond_model: brittle_beam``): YADE scales bond stiffness and strength
with the radii; ESyS's 2D ``BrittleBeamPrms`` does not. :func:`set_brittle_beam_bonds` overwrites
every bond after creation with kn = kr = pi E, ks = ktw = pi G (G = E / 2(1 + nu)), tensile
strength pi C / tan(phi), shear strength pi C. Difference that stays: YADE 2023.02a's
CohesionMoment law breaks a bond only on tension or on Mohr-Coulomb shear (Fs > pi C + Fn tan
phi); bending and twist moments are carried elastically but never break it (ESyS adds them to
the utilisation). Contacts that form after bonding (or re-form after breaking) get YADE's radius
scaled stiffness of the same material (frictional, mu = tan(phi) = 0.6).

Quasi-viscous matrix (Abe & Urai 2012): no YADE 2023.02a law does it (ViscElMat's kn is per
material, its tangential dashpot makes torque, and it has no pair law with CohFrictMat), so
matrix-matrix pairs are computed by :class:`ViscousMatrixHook` in numba
(:mod:`yade_scripts.viscous_kernel`): one bulk state read (``Subdomain.getStateValuesFromIds``)
and one bulk ``O.forces.setPermF`` write per step, the path the SPH coupling uses. YADE never
sees matrix-matrix pairs (collider ``avoidSelfInteractionMask``); it computes matrix-wall
contacts (frictionless, repulsive). Matrix discs receive no torque.

Rotational damping 0.01 (thesis): YADE's NewtonIntegrator damping is Cundall's non-viscous
damping of forces and torques together, not this; :class:`RotationalDamping` scales angular
velocities by exp(-gamma dt every) with one bulk read/write every ``every`` steps (default: the
interval that removes at most 1 % per application; exact in total).
"""

from __future__ import annotations

import math


def bonded_material(O, young: float, poisson: float, density: float, cohesion: float,
                    tan_phi: float, label: str = "bonded", eta_roll: float | None = None):
    """Append a cohesive CohFrictMat; ``cohesion`` is the micro cohesion C (stress units).

    Normal (tensile) strength C / tan(phi), as ESyS's BrittleBeam in 2D (F_n,max = pi C/tan phi).
    ``eta_roll`` (dimensionless, optional; YADE's etaRoll = etaTwist): bending and twisting
    moments of every contact, bonds included, limited plastically to eta_roll min(r1, r2) |Fn|
    (YADE applies it correctly only with the incremental moment form: :func:`bonded_engines`
    ``incremental_moments``); None keeps YADE's default -1 (elastic, unlimited).
    Returns the material id.
    """
    from yade.wrapper import CohFrictMat

    extra = {} if eta_roll is None else {"etaRoll": float(eta_roll), "etaTwist": float(eta_roll)}
    return O.materials.append(
        CohFrictMat(
            young=young, poisson=poisson, density=density,
            frictionAngle=math.atan(tan_phi), isCohesive=True,
            normalCohesion=cohesion / max(tan_phi, 1e-12), shearCohesion=cohesion,
            momentRotationLaw=True, fragile=True, alphaKr=1.0, alphaKtw=1.0, label=label,
            **extra,
        )
    )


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


def matrix_material(O, young: float, label: str = "matrix"):
    """YADE material of quasi-viscous matrix discs: frictionless and non-cohesive, so that
    YADE's contacts of matrix discs with walls (and bonded discs) are purely repulsive."""
    from yade.wrapper import FrictMat

    return O.materials.append(
        FrictMat(young=young, poisson=0.3, density=1.0, frictionAngle=0.0, label=label)
    )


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
    return frictional_engines(extra, box_contacts=True, avoid_mask=MATRIX_BIT)


# group masks: bit 0 interacts with everything, bit 1 marks matrix discs; the collider's
# avoidSelfInteractionMask = MATRIX_BIT keeps YADE from making matrix-matrix interactions
MATRIX_MASK = 0b11
MATRIX_BIT = 0b10


def critical_dt(O, ids=None) -> float:
    """Critical time step estimate from YADE's current interactions (conservative).

    Per disc: translation sqrt(m / sum(kn + ks)) and rotation about z sqrt(I / sum(kr + ks r^2))
    over its contacts/bonds; the minimum over discs. For symplectic Euler one spring is stable
    for dt < 2 sqrt(m / k) and a disc on many springs (Gershgorin bound) for
    dt < sqrt(2 m / sum k), so this estimate keeps a margin of at least sqrt(2).
    Note: ESyS-like un-scaled bending stiffness (kr = pi E) makes small discs' rotation the
    limiting mode (~0.02 model time for r = 0.2, E = 1)."""
    kt, kr = {}, {}
    for i in O.interactions:
        ph = i.phys
        if ph is None or not i.isReal or not hasattr(ph, "kn"):
            continue
        ks = getattr(ph, "ks", 0.0)
        krr = getattr(ph, "kr", 0.0) if getattr(ph, "momentRotationLaw", False) else 0.0
        for b in (i.id1, i.id2):
            kt[b] = kt.get(b, 0.0) + ph.kn + ks
            sh = O.bodies[b].shape
            r = sh.radius if hasattr(sh, "radius") else 0.0
            kr[b] = kr.get(b, 0.0) + krr + ks * r * r
    ids = list(kt) if ids is None else ids
    dt = float("inf")
    for b in ids:
        st = O.bodies[b].state
        if st.mass <= 0 or not O.bodies[b].dynamic:
            continue
        if kt.get(b, 0.0) > 0:
            dt = min(dt, math.sqrt(st.mass / kt[b]))
        if kr.get(b, 0.0) > 0 and st.inertia[2] > 0:
            dt = min(dt, math.sqrt(st.inertia[2] / kr[b]))
    return dt


def bond_pairs(pos, rad, detection_factor: float):
    """Pairs YADE bonds at the first step: centre distance < detection_factor (r1 + r2)."""
    import numpy as np
    from scipy.spatial import cKDTree

    pairs = cKDTree(pos).query_pairs(detection_factor * 2.0 * rad.max(), output_type="ndarray")
    d = np.linalg.norm(pos[pairs[:, 0]] - pos[pairs[:, 1]], axis=1)
    return pairs[d < detection_factor * (rad[pairs[:, 0]] + rad[pairs[:, 1]])]


def brittle_beam_critical_dt(pos, rad, density: float, young: float, poisson: float,
                             detection_factor: float) -> float:
    """:func:`critical_dt` predicted from the packing before the run, for BrittleBeam bonds
    (kn = kr = pi E, ks = pi G) on the pairs :func:`bond_pairs` finds."""
    import numpy as np

    pairs = bond_pairs(pos, rad, detection_factor)
    z = np.bincount(pairs.ravel(), minlength=len(rad)).astype(float)
    kn, ks = math.pi * young, math.pi * young / (2.0 * (1.0 + poisson))
    m = math.pi * rad**2 * density
    inertia = 0.5 * m * rad**2
    ok = z > 0
    dt_t = np.sqrt(m[ok] / (z[ok] * (kn + ks)))
    dt_r = np.sqrt(inertia[ok] / (z[ok] * (kn + ks * rad[ok] ** 2)))
    return float(min(dt_t.min(), dt_r.min())) if ok.any() else float("inf")


def check_time_step(O, hooks=()) -> float:
    """Refuse (ValueError) a time step above the critical estimate of YADE's interactions and
    of the hooks' own pair forces; returns the critical estimate."""
    crit = critical_dt(O)
    for h in hooks:
        if hasattr(h, "critical_dt"):
            crit = min(crit, h.critical_dt(O))
    if O.dt > crit:
        raise ValueError(f"time step {O.dt:.4g} exceeds the critical step estimate {crit:.4g} "
                         f"(ratio {O.dt / crit:.2f}): lower run.dt_factor")
    return crit


class _BulkState:
    """Cached bulk access to the state of a list of bodies (../shared/docs/yade-exchange.md)."""

    def __init__(self, O, ids):
        import struct

        import numpy as np

        self.np = np
        self.ids = [int(i) for i in ids]
        self.m = len(self.ids)
        # one buffer, filled in place by struct.pack_into from YADE's list of floats: ~0.05 us
        # per body cheaper than np.fromiter, and no allocation per read (measured, 1.8k discs)
        self.buf = np.zeros((self.m, 13))
        self._pack = struct.Struct(f"{13 * self.m}d").pack_into
        self.rebind(O)

    def rebind(self, O) -> None:
        """(Re)validate the ids and make a new Subdomain (after O.load / O.reset)."""
        from yade.wrapper import Subdomain

        n_bodies = len(O.bodies)
        for i in self.ids:  # getStateValuesFromIds aborts the process on an erased id
            if i < 0 or i >= n_bodies or O.bodies[i] is None:
                raise ValueError(f"body id {i} does not exist")
        self.sub = Subdomain()

    def read(self):
        """(M, 13) pos, vel, angVel, ori (x, y, z, w): the shared buffer, overwritten by the
        next read."""
        if self.m:
            self._pack(self.buf, 0, *self.sub.getStateValuesFromIds(self.ids))
        return self.buf

    def write(self, st):
        self.sub.setStateValuesFromIds(self.ids, st.ravel().tolist())


class ViscousMatrixHook:
    """Per-step force hook of the quasi-viscous matrix (called before every ``O.step()``).

    Forces are computed from the state at the start of the step and applied in that step with
    ``setPermF`` (same-step application, measured), so the update is YADE's own symplectic Euler.
    Use NewtonIntegrator(damping=0): Cundall damping would scale these forces too.
    """

    def __init__(self, O, ids, k: float, alpha: float, cutoff: float = 1.0,
                 double=None, dash_half: bool = False):
        import numpy as np

        from yade_scripts.viscous_kernel import MatrixForces

        self.bulk = _BulkState(O, ids)
        self.ids = self.bulk.ids
        self.rad = np.array([O.bodies[i].shape.radius for i in self.ids])
        self.k, self.alpha, self.cutoff = float(k), float(alpha), float(cutoff)
        self.double = (np.zeros(len(self.ids), bool) if double is None
                       else np.asarray(double, bool))
        self.dash_half = bool(dash_half)
        self.out = np.zeros((len(self.ids), 3))
        self.f2 = np.zeros((len(self.ids), 2))
        self.kernel = MatrixForces(len(self.ids))
        self.setPermF = O.forces.setPermF
        self.n_pairs = 0
        self.forces()  # compiles / loads the numba kernel now, so `seconds` is the step cost
        self.seconds = 0.0
        self.calls = 0

    def rebind(self, O) -> None:
        self.bulk.rebind(O)
        self.setPermF = O.forces.setPermF

    def critical_dt(self, O) -> float:
        """sqrt(m / sum k/(r1+r2)) and the dashpot limit m / sum alpha (r1+r2)/d over pairs
        within 1.05 x cutoff (r1+r2) of the current state (conservative, as
        :func:`critical_dt`)."""
        import numpy as np
        from scipy.spatial import cKDTree

        st = self.bulk.read()
        pos = st[:, 0:2]
        mass = np.array([O.bodies[i].state.mass for i in self.ids])
        reach = 1.05 * self.cutoff * 2.0 * self.rad.max()
        pairs = cKDTree(pos).query_pairs(reach, output_type="ndarray")
        if len(pairs) == 0:
            return float("inf")
        s = self.rad[pairs[:, 0]] + self.rad[pairs[:, 1]]
        d = np.linalg.norm(pos[pairs[:, 0]] - pos[pairs[:, 1]], axis=1)
        near = d < 1.05 * self.cutoff * s
        pairs, s, d = pairs[near], s[near], d[near]
        f = np.where(self.double[pairs[:, 0]] & self.double[pairs[:, 1]], 2.0, 1.0)
        k = np.zeros(len(self.ids))
        c = np.zeros(len(self.ids))
        for col in (0, 1):
            np.add.at(k, pairs[:, col], f * self.k / s)
            np.add.at(c, pairs[:, col], f * self.alpha * s / np.maximum(d, 1e-12))
        ok = k > 0
        dt_el = float(np.min(np.sqrt(mass[ok] / k[ok]))) if ok.any() else float("inf")
        dt_visc = float(np.min(mass[ok] / c[ok])) if ok.any() else float("inf")
        return min(dt_el, dt_visc)

    def forces(self):
        """Matrix forces (M, 2) from the current state (no write): the hook's own buffer,
        overwritten by the next call."""
        st = self.bulk.read()
        # strided views of the read buffer go to numba as they are (no copies per step)
        self.n_pairs = self.kernel(st[:, 0:2], st[:, 3:5], self.rad, self.k, self.alpha,
                                   self.cutoff, self.double, self.dash_half, self.f2)
        return self.f2

    def apply(self, O, step: int) -> None:
        import time
        from collections import deque

        t = time.perf_counter()
        self.out[:, 0:2] = self.forces()
        # one flat list, regrouped in threes by zip: cheaper than a nested tolist (measured)
        it = iter(self.out.ravel().tolist())
        deque(map(self.setPermF, self.ids, zip(it, it, it, strict=True)), 0)
        self.seconds += time.perf_counter() - t
        self.calls += 1


class VelocityDamping:
    """Velocity components ``columns`` of the bodies' state rows (3:5 translational x, y; 6:9
    angular) scaled by exp(-gamma dt every) every ``every`` steps: F = -gamma m v (T = -gamma I
    w) integrated exactly over the interval and applied at its end, with one bulk read and
    write of the state. By default ``every`` is the largest interval whose factor removes at
    most ``max_decay`` (1 %): max(1, floor(max_decay / (gamma dt))), e.g. 100 steps for
    gamma = 0.01, dt = 0.01 (the damping time 1/gamma is ~10^4 steps). Measured cost at 20k
    discs: ~2 us per disc per application (yade_scripts/bench_overhead.py)."""

    columns = (6, 9)

    def __init__(self, O, ids, gamma: float, every: int | None = None, max_decay: float = 0.01):
        self.bulk = _BulkState(O, ids)
        self.gamma = float(gamma)
        if every is None:
            every = max(1, int(max_decay / max(self.gamma * O.dt, 1e-300))) if O.dt > 0 else 1
        self.every = int(every)
        self.seconds = 0.0

    def rebind(self, O) -> None:
        self.bulk.rebind(O)

    def apply(self, O, step: int) -> None:
        import time

        if self.gamma <= 0 or step % self.every or not self.bulk.m:
            return
        t = time.perf_counter()
        st = self.bulk.read()
        a, b = self.columns
        st[:, a:b] *= math.exp(-self.gamma * O.dt * self.every)
        self.bulk.write(st)
        self.seconds += time.perf_counter() - t


class RotationalDamping(VelocityDamping):
    """The thesis's rotational damping (0.01 on all particles): angular velocities."""

    columns = (6, 9)


class LinearDamping(VelocityDamping):
    """Translational viscous damping of the in-plane velocity (x, y)."""

    columns = (3, 5)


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
