"""Dense 2D polydisperse disc packings generated in YADE.

Method (why: a packing cut from the interior of a periodic assembly has no wall-ordering effects):
1. a random gas of discs (radii uniform in [r_min, r_max], model units) in a periodic cell larger
   than the target rectangle (``SpherePack.makeCloud``, deterministic for a seed);
2. frictionless isotropic compaction of the periodic cell (``Cell.velGrad``) until a small 2D
   pressure ``p_target = pressure_ratio * E`` is reached, then ``relax_steps`` of damped
   relaxation at fixed cell size;
3. the target rectangle [0, width] x [0, height] is cut from the periodic assembly (discs whose
   centre lies inside).

Discs are YADE spheres confined to the plane z = 0 (blockedDOFs 'zXY'). Runs on one thread so
that a seed gives the same packing bit for bit.
"""

from __future__ import annotations

import math
import time

import numpy as np

# solid fraction reached by makeCloud's random sequential addition in 2D (measured: 0.38)
CLOUD_FRACTION = 0.38
# solid fraction of a dense frictionless random 2D polydisperse packing (~0.84)
DENSE_FRACTION = 0.84


def _quality(pos: np.ndarray, rad: np.ndarray, width: float, height: float) -> dict:
    """Solid fraction, mean coordination number and largest overlap of a cut rectangle.

    Coordination is counted on discs at least 2 r_max from the cut edges (edge discs lose
    neighbours by the cut). Overlap is (r_i + r_j - d) / min(r_i, r_j).
    """
    from scipy.spatial import cKDTree

    tree = cKDTree(pos)
    pairs = tree.query_pairs(2.0 * rad.max() + 1e-12, output_type="ndarray")
    d = np.linalg.norm(pos[pairs[:, 0]] - pos[pairs[:, 1]], axis=1)
    gap = d - rad[pairs[:, 0]] - rad[pairs[:, 1]]
    touch = gap < 1e-6 * rad.mean()
    tp = pairs[touch]
    z = np.bincount(tp.ravel(), minlength=len(rad))
    m = 2.0 * rad.max()
    inner = (
        (pos[:, 0] > m) & (pos[:, 0] < width - m) & (pos[:, 1] > m) & (pos[:, 1] < height - m)
    )
    overl = -gap[touch] / np.minimum(rad[tp[:, 0]], rad[tp[:, 1]])
    return {
        "n_particles": int(len(rad)),
        "solid_fraction": float(np.pi * np.sum(rad**2) / (width * height)),
        "mean_coordination": float(z[inner].mean()) if inner.any() else float("nan"),
        "max_overlap_rel": float(overl.max()) if len(overl) else 0.0,
        "mean_overlap_rel": float(overl.mean()) if len(overl) else 0.0,
    }


def generate(
    width: float,
    height: float,
    r_min: float = 0.2,
    r_max: float = 1.0,
    seed: int = 1,
    pressure_ratio: float = 2e-4,
    strain_per_step: float = 1e-4,
    relax_steps: int = 500,
    hold_steps: int = 200,
    max_steps: int = 20000,
    log=print,
) -> dict:
    """Generate a dense packing of the rectangle [0, width] x [0, height] (model units).

    Returns a dict of numpy arrays ``pos`` (N, 2), ``radius`` (N,) and a ``quality`` dict.
    Raises RuntimeError if compaction does not converge within ``max_steps``.
    """
    from yade_scripts.yade_env import import_yade

    import_yade(threads=1)
    from yade import O, pack, utils
    from yade.wrapper import (
        Bo1_Sphere_Aabb,
        ForceResetter,
        FrictMat,
        Ig2_Sphere_Sphere_ScGeom,
        InsertionSortCollider,
        InteractionLoop,
        Ip2_FrictMat_FrictMat_FrictPhys,
        Law2_ScGeom_FrictPhys_CundallStrack,
        NewtonIntegrator,
        Subdomain,
    )
    from yade.minieigenHP import Matrix3, Vector3

    if not (0 < r_min <= r_max):
        raise ValueError(f"packing radii: need 0 < r_min <= r_max, got {r_min}, {r_max}")
    t0 = time.time()
    young = 1.0e4  # geometry only: the stiffness sets the overlap scale through pressure_ratio
    # the gas is made with radii shrunk by `grow`, in a fixed periodic cell a little larger than
    # the target rectangle; the radii then grow until the assembly jams (radius growth deforms
    # homogeneously by construction, unlike shrinking the cell, which jammed at 0.80 here)
    grow = math.sqrt(DENSE_FRACTION / CLOUD_FRACTION)
    margin = 1.06
    wc, hc = width * margin, height * margin
    zsize = 10.0 * r_max
    O.reset()
    O.periodic = True
    O.cell.hSize = Matrix3(wc, 0, 0, 0, hc, 0, 0, 0, zsize)
    sp = pack.SpherePack()
    r_mean = 0.5 * (r_min + r_max) / grow
    sp.makeCloud(
        minCorner=Vector3(0, 0, 0),
        maxCorner=Vector3(wc, hc, 0),
        rMean=r_mean,
        rRelFuzz=(r_max - r_min) / (r_max + r_min),
        num=-1,
        periodic=True,
        porosity=0.5,
        seed=int(seed),
    )
    mat = O.materials.append(FrictMat(young=young, poisson=0.3, frictionAngle=0.0, density=1.0))
    for c, r in sp:
        b = utils.sphere(Vector3(c[0], c[1], 0.0), r, material=mat)
        b.state.blockedDOFs = "zXY"
        O.bodies.append(b)
    n_cloud = len(O.bodies)
    O.engines = [
        ForceResetter(),
        InsertionSortCollider([Bo1_Sphere_Aabb()], verletDist=0.1 * r_min),
        InteractionLoop(
            [Ig2_Sphere_Sphere_ScGeom()],
            [Ip2_FrictMat_FrictMat_FrictPhys()],
            [Law2_ScGeom_FrictPhys_CundallStrack()],
        ),
        NewtonIntegrator(damping=0.7),
    ]
    O.dt = 0.5 * utils.PWaveTimeStep()
    area0 = float(np.pi * sum(r * r for _, r in sp))
    sub = Subdomain()
    ids = list(range(n_cloud))

    def quench():
        # zero all velocities (one bulk read + write): growth-driven collisions otherwise keep
        # a dilute gas 'hot', and its collisional pressure stops the growth at ~0.75-0.80
        st = np.fromiter(sub.getStateValuesFromIds(ids), float, 13 * n_cloud).reshape(-1, 13)
        st[:, 3:9] = 0.0
        sub.setStateValuesFromIds(ids, st.ravel().tolist())

    p_target = pressure_ratio * young * (0.5 * (r_min + r_max))
    # grow fast while dilute, slowly near jamming (~0.84); stop when the contact pressure
    # reaches p_target. Growing every step by a small factor keeps collisional pressure low.
    scale = 1.0
    steps = 0
    p2d = 0.0
    while True:
        phi = area0 * scale**2 / (wc * hc)
        if phi > 0.80:  # below this a measured pressure is collisional, not jammed
            s = utils.getStress()
            # 2D pressure: force per unit length = 3D stress times the cell's z size
            p2d = -0.5 * (s[0, 0] + s[1, 1]) * zsize
            if p2d >= p_target:
                break
        if steps >= max_steps:
            raise RuntimeError(
                f"packing did not reach p_target in {max_steps} steps (solid fraction {phi:.3f}, "
                f"p2d/p_target = {p2d / p_target:.3f})"
            )
        eps = strain_per_step * (10.0 if phi < 0.70 else 1.0 if phi < 0.78 else 0.05)
        m = 1.0 + eps
        for _ in range(20):
            utils.growParticles(m, updateMass=False)
            scale *= m
            O.step()
        steps += 20
        quench()
    # quenched relaxation (velocities zeroed every 20 steps): a free relaxation of the jammed
    # state converts overlap energy into motion and unjams it (coordination fell to ~1.2)
    for k in range(relax_steps):
        O.step()
        if k % 20 == 19:
            quench()
    steps += relax_steps
    s = utils.getStress()
    p2d = -0.5 * (s[0, 0] + s[1, 1]) * zsize
    cw, ch = O.cell.hSize[0, 0], O.cell.hSize[1, 1]
    p2d /= (scale / grow)  # pressure in the rescaled units (force/length scales with length)
    if cw < width or ch < height:
        raise RuntimeError(f"compacted cell {cw:.2f} x {ch:.2f} smaller than {width} x {height}")
    pos = np.array([[b.state.pos[0], b.state.pos[1]] for b in O.bodies])
    rad = np.array([b.shape.radius for b in O.bodies])
    pos[:, 0] %= cw
    pos[:, 1] %= ch
    # uniform rescaling of all lengths brings the radii back to [r_min, r_max] exactly in
    # distribution (the growth overshoots or undershoots `grow` a little); structure is unchanged
    k = 1.0 / (scale / grow)
    pos *= k
    rad *= k
    cw, ch = cw * k, ch * k
    # centre the window in the cell, then cut
    pos[:, 0] -= 0.5 * (cw - width)
    pos[:, 1] -= 0.5 * (ch - height)
    keep = (pos[:, 0] >= 0) & (pos[:, 0] <= width) & (pos[:, 1] >= 0) & (pos[:, 1] <= height)
    pos, rad = pos[keep], rad[keep]
    order = np.lexsort((pos[:, 0], pos[:, 1]))  # ids ordered bottom-to-top, left-to-right
    pos, rad = np.ascontiguousarray(pos[order]), np.ascontiguousarray(rad[order])
    q = _quality(pos, rad, width, height)
    q.update(
        {
            "n_cloud": n_cloud,
            "compaction_steps": steps,
            "final_pressure_ratio": float(p2d / young),
            "wall_s": time.time() - t0,
        }
    )
    log(
        f"packing: {q['n_particles']} discs, solid fraction {q['solid_fraction']:.3f}, "
        f"coordination {q['mean_coordination']:.2f}, max overlap {q['max_overlap_rel']:.2e}, "
        f"{steps} steps, {q['wall_s']:.1f} s"
    )
    O.reset()
    return {"pos": pos, "radius": rad, "quality": q}
