"""Small coupled SPH-YADE scenes that verify the bridge (run in a fresh process each).

``python -m coupling.cases CASE [key=value ...]`` prints one JSON line of results;
``tests/test_coupling.py`` asserts them. Cases (2D, SI, dx = 1 mm, h = dx, quintic kernel,
mu = 10 Pa s, c0 = 1 m/s):

* ``momentum`` - periodic fluid box with free DEM spheres moving through it (SPH- or DEM-type,
  optional gravity on both, coupling interval k = ``interval``, DEM-type tangential dashpot
  ``drag``): per-evaluation residual of all
  pair forces; per coupling interval the impulse handed to the solids (k dt x mean force) plus
  the impulse the fluid took from them (momentum change of the fluid minus its body-force
  impulse); and the change of the total momentum fluid + DEM against the external impulse.
* ``piston`` - fluid column, periodic in x, between a fixed bottom and a DEM piston of three
  rows (SPH-type) moved down at constant velocity by 1 % of the height and then held: the
  pressure on the piston (force / width) against the Tait pressure of the measured density.
* ``couette`` - plane Couette flow between a fixed and a moving (velocity U) triple row of DEM
  particles, SPH-type: the steady velocity profile against u = U y / H.
"""

from __future__ import annotations

import json
import sys
import time

import numpy as np

from coupling.bridge import CouplingBridge
from sph_plugin.boundaries import lattice
from sph_plugin.config import Domain, SPHConfig
from sph_plugin.state import FLUID, make_particles

DX = 1e-3
RHO0 = 1000.0
MU = 10.0
C0 = 1.0


def _yade():
    import numba

    from yade_scripts.yade_env import import_yade

    # numba's OpenMP layer with 2 threads next to YADE's libgomp segfaulted in O.step() after
    # the first parallel neighbour build (measured); one numba thread (or the workqueue layer)
    # runs clean, so the coupled cases use one thread on each side.
    numba.set_num_threads(1)

    import_yade(threads=1, pypi_vtk=False)
    import yade
    from yade import O, utils

    return yade, O, utils


def _scene(O, yade, gravity=(0.0, 0.0, 0.0)):
    from yade.wrapper import (
        Bo1_Sphere_Aabb,
        ForceResetter,
        Ig2_Sphere_Sphere_ScGeom,
        InsertionSortCollider,
        InteractionLoop,
        Ip2_FrictMat_FrictMat_FrictPhys,
        Law2_ScGeom_FrictPhys_CundallStrack,
        NewtonIntegrator,
    )

    O.reset()
    O.engines = [
        ForceResetter(),
        InsertionSortCollider([Bo1_Sphere_Aabb()]),
        InteractionLoop([Ig2_Sphere_Sphere_ScGeom()], [Ip2_FrictMat_FrictMat_FrictPhys()],
                        [Law2_ScGeom_FrictPhys_CundallStrack()]),
        NewtonIntegrator(damping=0.0, gravity=gravity),
    ]


def _config(lo, hi, periodic, body=(), viscosity="morris"):
    return SPHConfig(domain=Domain(tuple(lo), tuple(hi), tuple(periodic)), h=DX, c0=C0,
                     rho0=RHO0, viscosity=viscosity, body_force=tuple(body))


def _rows(O, utils, nx, ys, vel=(0.0, 0.0, 0.0)):
    """Fixed DEM spheres (radius dx/2) on rows y in ys, nx per row; returns ids."""
    ids = []
    for y in ys:
        for i in range(nx):
            b = utils.sphere(((i + 0.5) * DX, y, 0.0), 0.5 * DX, fixed=True)
            b.state.vel = vel
            ids.append(O.bodies.append(b))
    return ids


def momentum(coupling="sph", gravity=0.0, steps=200, interval=1, drag=0.0):
    yade, O, utils = _yade()
    from yade.wrapper import FrictMat

    g = float(gravity)
    _scene(O, yade, gravity=(0.0, -g, 0.0))
    n = 12
    L = n * DX
    x = lattice((0.0, 0.0), (L, L), DX)
    rng = np.random.default_rng(3)
    sites = [(2, 3), (8, 4), (4, 9), (9, 9)]
    centres = [((i + 0.5) * DX, (j + 0.5) * DX) for i, j in sites]
    keep = np.ones(len(x), bool)
    for cx, cy in centres:
        keep &= np.hypot(x[:, 0] - cx, x[:, 1] - cy) > 0.1 * DX
    fluid = make_particles(x[keep], FLUID, RHO0, RHO0 * DX * DX, MU)
    fluid.v[:] = rng.normal(0.0, 2e-3, fluid.v.shape)
    cfg = _config((0.0, 0.0), (L, L), (True, True), body=(0.0, -g))
    mat = O.materials.append(FrictMat(density=2000.0, young=1e5, poisson=0.3))
    radius = 0.5 * DX if coupling == "sph" else 0.8 * DX
    ids = []
    for cx, cy in centres:
        b = utils.sphere((cx, cy, 0.0), radius, material=mat)
        b.state.blockedDOFs = "zXYZ"
        b.state.vel = (rng.normal(0, 1e-2), rng.normal(0, 1e-2), 0.0)
        ids.append(O.bodies.append(b))
    kw = ({"dem_stiffness": 1e3, "dem_damping": 0.2, "dem_drag": float(drag)}
          if coupling == "dem" else {})
    br = CouplingBridge(O, fluid, cfg, ids, coupling=coupling, depth=DX, band_every=5,
                        flow_speed=0.05, interval=int(interval), **kw)
    masses = np.array([O.bodies[i].state.mass for i in ids])

    def total_p():
        p = br.fluid_momentum()
        for i, m in zip(ids, masses, strict=True):
            p += m * np.array(O.bodies[i].state.vel)
        return p

    p0 = total_p()
    m_fluid = br.depth * br.state.m[br.fluid_indices()].sum()
    worst_res = 0.0
    coupling_f = 0.0
    worst_imp = 0.0
    rates = br.rates

    def checked_rates():  # residual of every sub-step's evaluation
        nonlocal worst_res, coupling_f
        rates()
        res = np.abs(br.coupling_residual()).max()
        a = br._v
        scale = br.depth * float(np.abs(a["m"][:, None] * a["acc"]).sum()) + \
            br.coupling_force_scale()
        worst_res = max(worst_res, res / scale)
        coupling_f = max(coupling_f, br.coupling_force_scale())

    br.rates = checked_rates
    body_imp = np.zeros(3)
    body_imp[1] = -g * m_fluid * br.dt_dem  # gravity impulse on the fluid per interval
    for _ in range(steps):
        pf0 = br.fluid_momentum()
        br.step()
        to_solids = br.dt_dem * br.fmean[: br.m_band].sum(axis=0)
        from_solids = br.fluid_momentum() - pf0 - body_imp
        # round-off scale: the impulses compared plus the fluid momentum the difference is
        # taken from (sum of |m v| over the fluid)
        fl = br.fluid_indices()
        scale = br.dt_dem * float(np.abs(br.fmean[: br.m_band]).sum()) + br.depth * float(
            np.abs(br.state.m[fl, None] * br.state.v[fl]).sum())
        worst_imp = max(worst_imp, float(np.abs(to_solids + from_solids).max()) / scale)
    p1 = total_p()
    t = steps * br.dt_dem
    impulse = np.array([0.0, -g * (masses.sum() + m_fluid) * t, 0.0])
    p_scale = float(np.abs(masses[:, None] * np.array(
        [O.bodies[i].state.vel for i in ids])).sum()) + float(np.abs(br.fluid_momentum()).sum())
    return {
        "coupling": coupling, "gravity": g, "steps": steps, "interval": br.interval,
        "band": br.m_band, "max_rel_residual": worst_res, "max_coupling_force": coupling_f,
        "max_rel_impulse_imbalance": worst_imp,
        "dp_minus_impulse": (p1 - p0 - impulse).tolist(), "impulse": impulse.tolist(),
        "momentum_scale": p_scale,
        "rel_momentum_error": float(np.abs(p1 - p0 - impulse).max() / p_scale),
    }


def _channel(O, utils, nx, ny, top_vel, viscosity="morris"):
    """Fluid nx x ny between a fixed bottom triple row and a top triple row of DEM spheres."""
    H = ny * DX
    L = nx * DX
    x = lattice((0.0, 0.0), (L, H), DX)
    fluid = make_particles(x, FLUID, RHO0, RHO0 * DX * DX, MU)
    bottom = _rows(O, utils, nx, [-(k + 0.5) * DX for k in range(3)])
    top = _rows(O, utils, nx, [H + (k + 0.5) * DX for k in range(3)], vel=top_vel)
    cfg = _config((0.0, -5 * DX), (L, H + 5 * DX), (True, False), viscosity=viscosity)
    return fluid, cfg, bottom, top, H, L


def couette(nx=12, ny=16, u_top=0.01, t_over_tvisc=1.0, viscosity="morris", interval=1):
    yade, O, utils = _yade()
    _scene(O, yade)
    fluid, cfg, bottom, top, H, L = _channel(O, utils, nx, ny, (u_top, 0.0, 0.0), viscosity)
    br = CouplingBridge(O, fluid, cfg, bottom + top, coupling="sph", depth=DX, band_every=20,
                        flow_speed=u_top, interval=int(interval))
    nu = MU / RHO0
    steps = int(np.ceil(t_over_tvisc * H * H / nu / br.dt_dem))
    t0 = time.perf_counter()
    br.run(steps)
    wall = time.perf_counter() - t0
    f = br.fluid_indices()
    y = br.state.x[f, 1]
    u = br.state.v[f, 0]
    rows = np.clip(np.floor(y / DX).astype(int), 0, ny - 1)
    err = []
    for r in range(ny):
        sel = rows == r
        u_ref = u_top * y[sel].mean() / H
        err.append(abs(u[sel].mean() - u_ref) / u_top)
    return {
        "steps": steps, "interval": br.interval, "dt": br.dt, "wall_s": wall, "band": br.m_band,
        "particles_sph": int(f.size), "max_rel_error": float(max(err)),
        "row_errors": [float(e) for e in err], "cost_ms": br.cost_split(),
        "max_abs_uy": float(np.abs(br.state.v[f, 1]).max() / u_top),
    }


def piston(nx=12, ny=16, strain=0.01, v_piston=0.02, hold_factor=6.0):
    yade, O, utils = _yade()
    _scene(O, yade)
    fluid, cfg, bottom, top, H, L = _channel(O, utils, nx, ny, (0.0, -v_piston, 0.0))
    br = CouplingBridge(O, fluid, cfg, bottom + top, coupling="sph", depth=DX, band_every=20,
                        flow_speed=v_piston)
    n_move = int(round(strain * H / v_piston / br.dt))
    br.run(n_move)
    for i in top:
        O.bodies[i].state.vel = (0.0, 0.0, 0.0)
    n_hold = int(hold_factor * n_move)
    top_set = set(top)
    k_top = None
    p_mech, p_tait, rho_m = [], [], []
    f = br.fluid_indices()
    b_tait = cfg.tait_b
    for _ in range(n_hold):
        br.step()
        if k_top is None:
            k_top = np.array([k for k, b in enumerate(br.band_ids) if b in top_set])
        fy = br.fmean[k_top, 1].sum() / br.depth  # force on the piston per unit depth [N/m]
        rho = float(br.state.rho[f].mean())
        p_mech.append(fy / L)
        rho_m.append(rho)
        p_tait.append(b_tait * ((rho / RHO0) ** cfg.gamma - 1.0))
    tail = slice(int(0.8 * n_hold), None)
    pm = float(np.mean(p_mech[tail]))
    pt = float(np.mean(p_tait[tail]))
    piston_surface = O.bodies[top[0]].state.pos[1] - 0.5 * DX
    rho_geo = float(br.state.m[f].sum() / (L * piston_surface))
    p_geo = b_tait * ((rho_geo / RHO0) ** cfg.gamma - 1.0)
    return {
        "steps": n_move + n_hold, "dt": br.dt, "p_piston": pm, "p_tait_mean_rho": pt,
        "rel_error": abs(pm - pt) / pt, "rho_mean": float(np.mean(rho_m[tail])),
        "rho_geometric": rho_geo, "p_tait_geometric": p_geo,
        "rel_error_geometric": abs(pm - p_geo) / p_geo,
        "p_piston_spread": float(np.std(p_mech[tail]) / pm), "cost_ms": br.cost_split(),
    }


CASES = {"momentum": momentum, "couette": couette, "piston": piston}


def main(argv=None) -> None:
    argv = sys.argv[1:] if argv is None else argv
    kwargs = {}
    for a in argv[1:]:
        k, v = a.split("=", 1)
        try:
            kwargs[k] = float(v) if "." in v or "e" in v else int(v)
        except ValueError:
            kwargs[k] = v
    out = CASES[argv[0]](**kwargs)
    print("RESULT " + json.dumps(out))


if __name__ == "__main__":
    main()
