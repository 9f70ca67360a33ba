"""Critical time-step estimates of YADE's interactions and the refusal of an unstable step."""

from __future__ import annotations

import math

from yade_scripts.bonds import bond_pairs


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


def esys_thesis_critical_dt(pos, rad, density: float, young: float, poisson: float,
                            detection_factor: float) -> float:
    """:func:`critical_dt` predicted from the packing for ``esys_thesis`` bonds (per pair
    kn = pi E d0 / 4, ks = pi G d0 / 4, kr = pi E d0^3 / 128: :func:`bonds.esys_thesis_constants`)
    on the pairs :func:`bond_pairs` finds."""
    import numpy as np

    from yade_scripts.bonds import esys_thesis_constants

    pairs = bond_pairs(pos, rad, detection_factor)
    if not len(pairs):
        return float("inf")
    d0 = np.linalg.norm(pos[pairs[:, 0]] - pos[pairs[:, 1]], axis=1)
    c = esys_thesis_constants(d0, young, poisson, 0.0, 1.0)
    n = len(rad)
    kt = np.zeros(n)
    kr = np.zeros(n)
    for col in (0, 1):
        b = pairs[:, col]
        kt += np.bincount(b, c["kn"] + c["ks"], n)
        kr += np.bincount(b, c["kr"] + c["ks"] * rad[b] ** 2, n)
    m = math.pi * rad**2 * density
    inertia = 0.5 * m * rad**2
    ok = kt > 0
    return float(min(np.sqrt(m[ok] / kt[ok]).min(), np.sqrt(inertia[ok] / kr[ok]).min()))


def lsm_central_critical_dt(pos, rad, masses, stiffness: float,
                            detection_factor: float) -> float:
    """:func:`critical_dt` predicted from the packing for ``lsm_central`` bonds (a constant
    normal stiffness [N/m] per bond, no shear or bending stiffness: translation only) on the
    pairs :func:`bond_pairs` finds; ``masses`` [kg] per disc. inf for a disc without bonds."""
    import numpy as np

    pairs = bond_pairs(pos, rad, detection_factor)
    z = np.bincount(pairs.ravel(), minlength=len(rad)).astype(float)
    ok = z > 0
    return float(np.sqrt(np.asarray(masses)[ok] / (z[ok] * stiffness)).min()) if ok.any() \
        else float("inf")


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


def scene_dt(spec: dict) -> float:
    """Time step of the matrix scenes: dt_factor x r_min sqrt(density / stiffness) (the
    P-wave step of the smallest disc), known before the run so steps can follow from strain."""
    m = spec["material"]
    k = m.get("stiffness", m["young"])
    return spec["run"]["dt_factor"] * spec["packing"]["r_min"] * math.sqrt(m["density"] / k)


def steps_for_strain(spec: dict) -> None:
    """With ``loading.final_strain``: run.steps = (t0 + t1)/2 + final_strain / (rate dt), the
    thesis's nt formula (the ramp costs half its length)."""
    ld = spec["loading"]
    if "final_strain" in ld:
        spec["run"]["steps"] = int(math.ceil(0.5 * (ld["t0"] + ld["t1"]) + ld["final_strain"]
                                             / (ld["strain_rate"] * scene_dt(spec))))
