"""SPH-DEM coupling bridge: the fluid in numpy/numba, the solids in YADE (thesis 6.2.3).

One :class:`CouplingBridge` owns the SPH particles (fluid and optional fixed SPH boundary
particles) and a set of *candidate* YADE body ids. Every ``band_every`` steps it selects the
*interface band*: the candidates within interaction range (plus a margin) of a fluid particle.
Only the band is exchanged with YADE. ``step()`` is one coupling interval of k = ``interval``
fluid steps dt and one YADE step k dt (k = 1: the same dt on both sides):

1. bulk read of the band's state, ``Subdomain().getStateValuesFromIds(ids)`` (pos, vel, ...),
   unpacked into a preallocated float64 buffer by ``struct.pack_into`` (2.3x cheaper than
   numpy's list conversion, measured);
2. k fluid sub-steps, each: the force evaluation of the stand-alone solver
   (``sph_plugin.stepper.evaluate``: neighbour update and SPH passes, on the fluid, boundary
   and band rows), then the fluid-solid forces added to it (accumulated), fluid leapfrog; with
   k > 1 the band bodies move kinematically between sub-steps (x += dt v, v held at the value
   read);
3. hand-back: ``O.forces.setPermF(id, F_mean)`` for every band body (cached bound method), the
   fluid-solid force averaged over the k sub-steps, so that NewtonIntegrator applies it in the
   next ``O.step()``;
4. YADE advances with ``O.step()`` (``O.dt`` = k dt, set by the bridge).

Coupling types:

* ``"sph"`` (SPH-type): band bodies are VIRTUAL SPH particles (volume ``virtual_volume``,
  viscosity ``virtual_mu``); they enter the density, pressure and viscous sums and receive the
  SPH pair forces. Their pressure/density follow ``SPHConfig.boundary_pressure`` and their
  viscous velocity ``SPHConfig.boundary_velocity``, exactly as for SPH boundary particles.
* ``"dem"`` (DEM-type): band bodies stay out of the SPH sums; each fluid particle is a DEM disc
  of radius ``sph_radius`` and a pair (fluid i, body b) with overlap
  ``delta = R_b + r_s - |x_i - x_b| > 0`` exchanges the normal force
  ``f = max(k_n delta - gamma_n (v_i - v_b).n, 0) n`` (``n`` from b to i; elastic repulsion +
  dashpot, its own stiffness ``dem_stiffness`` and damping coefficient ``dem_damping``), plus,
  with ``dem_drag`` gamma_t > 0, the tangential dashpot ``-gamma_t (v_i - v_b)_t`` (the
  thesis's dashpot, eq. 4-4, acts on the whole relative velocity: with it the fluid cannot
  slide freely along a solid; ch. 6.4/6.5 scenes). Its reaction acts at the body's centre
  (no torque: the DEM discs of those scenes carry no moments).

Time integration: YADE's NewtonIntegrator is a leapfrog, ``v_{n+1/2} = v_{n-1/2} + dt F_n/m``,
``x_{n+1} = x_n + dt v_{n+1/2}``; the fluid is advanced by the same scheme in the same step
(one force evaluation at x_n with velocities v_{n-1/2} on both sides; density
``rho_{n+1} = rho_n + dt drho_n``). This replaces the stand-alone solver's midpoint scheme
inside a coupled run so that the fluid and the solids see one consistent scheme and one force
per step. Every pair force is antisymmetric and applied once on each side, so the total
momentum of fluid + band changes only by external forces (tested to round-off).

Multi-rate (coupling interval k > 1, for scenes where the fluid needs the smaller step, as the
viscous-limited ch. 6.3 block): the fluid sub-cycles k leapfrog steps dt while the band bodies
move with the velocity read at the start of the interval (their YADE leapfrog velocity
v_{n-1/2}: first-order extrapolation, the path differs from YADE's by k^2 dt^2 |F|/m); the
force on body b is summed over the sub-steps, S_b = sum_j F_b,j, and handed back once as
F_b = S_b / k; YADE then advances one step of k dt. The impulse given to the solids,
k dt F_b = dt S_b, equals minus the impulse the fluid took from them, dt sum_j (-F_b,j), to
round-off (tested): Newton's third law holds over each interval. YADE's step k dt must be
stable for the DEM side (its contacts); the caller chooses k. The cost per fluid step of the
exchange, the hand-back and the YADE step falls as 1/k; the error is first order in k dt.

Units: in 2D the SPH masses and forces are per unit depth; ``depth`` [m] converts them for the
3D YADE bodies (F_yade = depth x F_sph). The SPH plane is YADE's x-y plane.

Nothing is allocated in numba or in the per-step Python path except the list YADE returns from
``getStateValuesFromIds`` and the list handed to ``setPermF`` (the YADE API needs Python
objects); band refreshes rebuild the id list.
"""

from __future__ import annotations

import math
import struct
import time
from collections import deque

import numba as nb
import numpy as np

from sph_plugin import equations as eq
from sph_plugin import kernels
from sph_plugin import stepper as sp
from sph_plugin.config import SPHConfig
from sph_plugin.integrator import make_params
from sph_plugin.neighbours import bin_particles, cell_coords, grid_and_list
from sph_plugin.state import FLUID, VIRTUAL, ParticleState
from sph_plugin.timestep import estimate_dt

COUPLING_TYPES = ("sph", "dem")
PHASES = ("band", "exchange", "sph", "handback", "yade")


# ---------------------------------------------------------------------------- numba kernels
@nb.njit(cache=True)
def _band_mask(xc, reach, xf, lo, inv_cell, ncell, periodic, box, cell_of, cell_start, order,
               mask):
    """mask[c] = 1 if candidate c lies within reach[c] [m] of a fluid particle (min image)."""
    nc, dim = xc.shape
    for c in range(nc):
        mask[c] = 0
        k0, k1, k2 = cell_coords(xc, c, lo, inv_cell, ncell, periodic)
        r2max = reach[c] * reach[c]
        span0 = 1 if ncell[0] >= 3 or not periodic[0] else 0
        span1 = (1 if ncell[1] >= 3 or not periodic[1] else 0) if dim > 1 else 0
        span2 = (1 if ncell[2] >= 3 or not periodic[2] else 0) if dim > 2 else 0
        found = False
        for o2 in range(-span2, span2 + 1):
            c2 = k2 + o2
            if c2 < 0 or c2 >= ncell[2]:
                if not periodic[2]:
                    continue
                c2 = c2 % ncell[2]
            for o1 in range(-span1, span1 + 1):
                c1 = k1 + o1
                if c1 < 0 or c1 >= ncell[1]:
                    if not periodic[1]:
                        continue
                    c1 = c1 % ncell[1]
                for o0 in range(-span0, span0 + 1):
                    c0 = k0 + o0
                    if c0 < 0 or c0 >= ncell[0]:
                        if not periodic[0]:
                            continue
                        c0 = c0 % ncell[0]
                    cc = (c2 * ncell[1] + c1) * ncell[0] + c0
                    for s in range(cell_start[cc], cell_start[cc + 1]):
                        j = order[s]
                        r2 = 0.0
                        for d in range(dim):
                            dd = xc[c, d] - xf[j, d]
                            if periodic[d]:
                                dd -= box[d] * np.rint(dd / box[d])
                            r2 += dd * dd
                        if r2 < r2max:
                            found = True
                            break
                    if found:
                        break
                if found:
                    break
            if found:
                break
        if found:
            mask[c] = 1


@nb.njit(cache=True)
def _load_band(vals, m_band, row0, lo, box, periodic, x, v):
    """Positions/velocities of m_band bodies (13 values per body, YADE layout) into rows
    row0.. of x, v; wrapped into the periodic SPH box."""
    dim = x.shape[1]
    for k in range(m_band):
        r = row0 + k
        for d in range(dim):
            xd = vals[13 * k + d]
            if periodic[d]:
                s = xd - lo[d]
                if s < 0.0 or s >= box[d]:
                    xd = lo[d] + s - box[d] * math.floor(s / box[d])
            x[r, d] = xd
            v[r, d] = vals[13 * k + 3 + d]


@nb.njit(cache=True)
def _sph_band_forces(m, acc, row0, m_band, depth, fout):
    """YADE force [N] on each band body: depth x (SPH force per unit depth m_i acc_i)."""
    dim = acc.shape[1]
    for k in range(m_band):
        r = row0 + k
        for d in range(3):
            fout[k, d] = depth * m[r] * acc[r, d] if d < dim else 0.0


@nb.njit(cache=True)
def _dem_contacts(kind, xf, vf, mf, rs, xb, vb, rb, m_band, kn, gn, gt, periodic, box, lo,
                  inv_cell, ncell, cell_of, cell_start, order, depth, acc, fout):
    """DEM-type contacts between band bodies and fluid particles (serial scatter).

    Force on fluid i from body b: f = max(kn delta - gn (v_i - v_b).n, 0) n
    - gt (v_i - v_b)_t [N per depth] (tangential part only if gt > 0);
    acc_i += f / m_i and fout_b -= depth f (so fluid + body forces cancel pair by pair)."""
    dim = xf.shape[1]
    n = xf.shape[0]
    bin_particles(xf, lo, inv_cell, ncell, periodic, cell_of, cell_start, order)
    for k in range(m_band):
        for d in range(3):
            fout[k, d] = 0.0
    for k in range(m_band):
        kk0, kk1, kk2 = cell_coords(xb, k, lo, inv_cell, ncell, periodic)
        span0 = 1 if ncell[0] >= 3 or not periodic[0] else 0
        span1 = (1 if ncell[1] >= 3 or not periodic[1] else 0) if dim > 1 else 0
        span2 = (1 if ncell[2] >= 3 or not periodic[2] else 0) if dim > 2 else 0
        for o2 in range(-span2, span2 + 1):
            c2 = kk2 + o2
            if c2 < 0 or c2 >= ncell[2]:
                if not periodic[2]:
                    continue
                c2 = c2 % ncell[2]
            for o1 in range(-span1, span1 + 1):
                c1 = kk1 + o1
                if c1 < 0 or c1 >= ncell[1]:
                    if not periodic[1]:
                        continue
                    c1 = c1 % ncell[1]
                for o0 in range(-span0, span0 + 1):
                    c0 = kk0 + o0
                    if c0 < 0 or c0 >= ncell[0]:
                        if not periodic[0]:
                            continue
                        c0 = c0 % ncell[0]
                    cc = (c2 * ncell[1] + c1) * ncell[0] + c0
                    for s in range(cell_start[cc], cell_start[cc + 1]):
                        i = order[s]
                        if i >= n or kind[i] != FLUID:
                            continue
                        r2 = 0.0
                        d0 = 0.0
                        d1 = 0.0
                        d2 = 0.0
                        for d in range(dim):
                            dd = xf[i, d] - xb[k, d]
                            if periodic[d]:
                                dd -= box[d] * np.rint(dd / box[d])
                            r2 += dd * dd
                            if d == 0:
                                d0 = dd
                            elif d == 1:
                                d1 = dd
                            else:
                                d2 = dd
                        rc = rb[k] + rs
                        if r2 >= rc * rc or r2 <= 0.0:
                            continue
                        r = math.sqrt(r2)
                        n0 = d0 / r
                        n1 = d1 / r
                        n2 = d2 / r
                        u0 = vf[i, 0] - vb[k, 0]
                        u1 = vf[i, 1] - vb[k, 1] if dim > 1 else 0.0
                        u2 = vf[i, 2] - vb[k, 2] if dim > 2 else 0.0
                        vn = u0 * n0 + u1 * n1 + u2 * n2
                        fn = kn * (rc - r) - gn * vn
                        if fn <= 0.0:
                            fn = 0.0
                            if gt <= 0.0:
                                continue
                        f0 = fn * n0
                        f1 = fn * n1
                        f2 = fn * n2
                        if gt > 0.0:  # tangential dashpot on the sliding velocity
                            f0 -= gt * (u0 - vn * n0)
                            f1 -= gt * (u1 - vn * n1)
                            f2 -= gt * (u2 - vn * n2)
                        acc[i, 0] += f0 / mf[i]
                        fout[k, 0] -= depth * f0
                        if dim > 1:
                            acc[i, 1] += f1 / mf[i]
                            fout[k, 1] -= depth * f1
                        if dim > 2:
                            acc[i, 2] += f2 / mf[i]
                            fout[k, 2] -= depth * f2


@nb.njit(cache=True)
def _kick_drift(kind, x, v, rho, acc, drho, xdot, dt, continuity, lo, box, periodic,
                drift_virtual=False, rho_min=-math.inf):
    """Leapfrog for fluid rows (v += dt a; x += dt (v + xsph); rho += dt drho, not below
    ``rho_min``); boundary rows move kinematically x += dt v; virtual rows are left (YADE
    moves them) unless ``drift_virtual`` (sub-steps of a coupling interval k > 1: x += dt v,
    v held)."""
    n, dim = x.shape
    for i in range(n):
        if kind[i] == FLUID:
            for d in range(dim):
                vold = v[i, d]
                v[i, d] = vold + dt * acc[i, d]
                x[i, d] += dt * (xdot[i, d] - vold + v[i, d])
            if continuity:
                rho[i] += dt * drho[i]
                if rho[i] < rho_min:
                    rho[i] = rho_min
        elif kind[i] != VIRTUAL or drift_virtual:
            for d in range(dim):
                x[i, d] += dt * v[i, d]
        for d in range(dim):
            if periodic[d]:
                s = x[i, d] - lo[d]
                if s < 0.0 or s >= box[d]:
                    x[i, d] = lo[d] + s - box[d] * math.floor(s / box[d])


@nb.njit(cache=True)
def _drift_rows(x, v, m_rows, dt, lo, box, periodic):
    """x += dt v for the first m_rows rows (DEM-type band bodies between sub-steps) [m]."""
    dim = x.shape[1]
    for k in range(m_rows):
        for d in range(dim):
            xd = x[k, d] + dt * v[k, d]
            if periodic[d]:
                s = xd - lo[d]
                if s < 0.0 or s >= box[d]:
                    xd = lo[d] + s - box[d] * math.floor(s / box[d])
            x[k, d] = xd


@nb.njit(cache=True)
def _accumulate(fsum, fout, m_band, first):
    """fsum = fout (first sub-step) or fsum += fout, over the first m_band rows [N]."""
    for k in range(m_band):
        for d in range(3):
            if first:
                fsum[k, d] = fout[k, d]
            else:
                fsum[k, d] += fout[k, d]


@nb.njit(cache=True)
def _scale_rows(src, m_rows, factor, dst):
    for k in range(m_rows):
        for d in range(3):
            dst[k, d] = src[k, d] * factor


@nb.njit(cache=True)
def _pair_force_sum(kind, m, acc, body, depth, out):
    """depth x sum_i m_i (acc_i - body_i) over all rows (body force only on fluid) [N]."""
    n, dim = acc.shape
    for d in range(3):
        out[d] = 0.0
    for i in range(n):
        for d in range(dim):
            a = acc[i, d]
            if kind[i] == FLUID:
                a -= body[d]
            out[d] += depth * m[i] * a


@nb.njit(cache=True)
def _gather_rows(x, idx, out):
    for k in range(idx.shape[0]):
        for d in range(x.shape[1]):
            out[k, d] = x[idx[k], d]


@nb.njit(cache=True)
def _abs_force_sum(fout, m_band):
    s = 0.0
    for k in range(m_band):
        s += math.sqrt(fout[k, 0] ** 2 + fout[k, 1] ** 2 + fout[k, 2] ** 2)
    return s


# ---------------------------------------------------------------------------- the bridge
def check_interval(interval) -> int:
    """The coupling interval k (fluid steps per YADE step) as an int; ValueError unless it is an
    integer >= 1."""
    if isinstance(interval, bool) or not isinstance(interval, (int, np.integer)) or interval < 1:
        raise ValueError(f"coupling interval must be an integer >= 1 (fluid sub-steps per YADE "
                         f"step), got {interval!r}")
    return int(interval)


class CouplingBridge:
    """Couple an SPH fluid (numba) to YADE bodies: k fluid steps dt per YADE step k dt.

    Args:
        yade_O: YADE's ``O`` (Omega) object of the scene (engines ForceResetter -> collider ->
            InteractionLoop -> NewtonIntegrator(damping=0); the bridge refuses damping != 0).
        state: the SPH particles: FLUID and optionally BOUNDARY (fixed SPH walls); no VIRTUAL.
        config: SPHConfig of the fluid (domain, kernel, EOS, viscosity, ...).
        candidate_ids: YADE body ids (spheres) that may couple; the band is chosen among them.
            They are checked here and must not be erased while the bridge runs.
        coupling: "sph" (SPH-type) or "dem" (DEM-type).
        dt: fluid step [s]; None = ``timestep.estimate_dt`` with ``flow_speed``.
        interval: coupling interval k (integer >= 1): fluid sub-steps per exchange; YADE's
            step is k dt (``O.dt`` is set here). 1 = the same dt on both sides.
        band_every: refresh the interface band every this many steps.
        band_margin: extra distance [m] a body may travel between refreshes (default: half
            the kernel support).
        depth: out-of-plane thickness [m] in 2D (YADE force = depth x SPH force per depth).
        virtual_volume: SPH volume [m^d] of a band body (SPH-type); default the mean fluid
            particle volume m/rho0.
        virtual_mu: viscosity [Pa s] of band bodies in the SPH sums; default the mean fluid mu.
        dem_stiffness: k_n [N/m per unit depth in 2D] of DEM-type contacts (required for "dem").
        dem_damping: gamma_n [N s/m per unit depth] of the DEM-type dashpot.
        dem_drag: gamma_t [N s/m per unit depth] of the DEM-type tangential dashpot (0: the
            fluid slides freely along solids).
        density_floor: the fluid's continuity density is not taken below this [kg/m^3]
            (None: no floor).
        sph_radius: contact radius [m] of an SPH particle (DEM-type); default half the spacing.
        flow_speed: expected flow speed [m/s] for the automatic dt.
    """

    def __init__(self, yade_O, state: ParticleState, config: SPHConfig, candidate_ids,
                 coupling: str = "sph", dt: float | None = None, band_every: int = 10,
                 band_margin: float | None = None, depth: float = 1.0,
                 virtual_volume: float | None = None, virtual_mu: float | None = None,
                 dem_stiffness: float | None = None, dem_damping: float = 0.0,
                 dem_drag: float = 0.0, density_floor: float | None = None,
                 sph_radius: float | None = None, flow_speed: float = 0.0,
                 interval: int = 1):
        from yade import Subdomain  # imported here: a DEM-only scene never loads this module

        self.interval = check_interval(interval)
        if coupling not in COUPLING_TYPES:
            raise ValueError(f"coupling must be one of {COUPLING_TYPES}")
        if np.any(state.kind == VIRTUAL):
            raise ValueError("state must hold FLUID/BOUNDARY particles only; the band is added")
        if coupling == "dem" and not (dem_stiffness and dem_stiffness > 0):
            raise ValueError("DEM-type coupling needs dem_stiffness > 0")
        self.O = yade_O
        self.cfg = cfg = config
        self.coupling = coupling
        self.depth = float(depth)
        self.band_every = int(band_every)
        self.dim = dim = state.dim
        self._check_newton()
        fluid = state.kind == FLUID
        if not fluid.any():
            raise ValueError("state has no fluid particle")
        # ---- YADE side: candidates, validated once (an erased id aborts the process)
        self.candidate_ids = [int(i) for i in candidate_ids]
        bodies = yade_O.bodies
        for i in self.candidate_ids:
            if i < 0 or i >= len(bodies) or bodies[i] is None:
                raise ValueError(f"candidate body id {i} does not exist")
        self.cand_radius = np.array([bodies[i].shape.radius for i in self.candidate_ids])
        self._sub = Subdomain()
        self._get = self._sub.getStateValuesFromIds
        self._set_perm_f = yade_O.forces.setPermF
        nc = len(self.candidate_ids)
        # ---- SPH side: own particles first, then capacity for every candidate (SPH-type)
        self.n_own = state.n
        cap = self.n_own + (nc if coupling == "sph" else 0)
        vol_f = float(np.mean(state.m[fluid] / state.rho[fluid]))
        self.virtual_volume = vol_f if virtual_volume is None else float(virtual_volume)
        self.virtual_mu = float(state.mu[fluid].mean()) if virtual_mu is None else virtual_mu
        pad = cap - self.n_own
        self.state = ParticleState(
            x=np.vstack([state.x, np.zeros((pad, dim))]),
            v=np.vstack([state.v, np.zeros((pad, dim))]),
            rho=np.concatenate([state.rho, np.full(pad, cfg.rho0)]),
            m=np.concatenate([state.m, np.full(pad, cfg.rho0 * self.virtual_volume)]),
            mu=np.concatenate([state.mu, np.full(pad, self.virtual_mu)]),
            kind=np.concatenate([state.kind, np.full(pad, VIRTUAL, dtype=np.int8)]),
        )
        dom = cfg.domain
        self.kid = kernels.kernel_id(cfg.kernel)
        self.support, skin, self.grid, self.nlist = grid_and_list(
            dom, self.kid, cfg.h, cfg.skin_fraction, cap)
        #: scalars of the force evaluation, the same as the stand-alone solver's
        self.params = make_params(cfg, dim, self.support, skin, vol_f ** (1.0 / dim))
        self.w0 = self.params.w0
        self.b = self.params.b
        self.visc_id = self.params.visc_id
        self.body = np.zeros(3)
        if cfg.body_force:
            self.body[:dim] = cfg.body_force
        self.lo = np.asarray(dom.lo, dtype=float)
        self.hi = np.asarray(dom.hi, dtype=float)
        self.box = self.hi - self.lo
        self.periodic = np.asarray(dom.periodic, dtype=np.int8)
        self._bounded = (1 - self.periodic).astype(np.int8)
        self._summation = cfg.density == "summation"
        s = self.state
        self.volume = s.m / np.where(s.kind == FLUID, s.rho, cfg.rho0)
        self.acc = np.zeros((cap, dim))
        self.xdot = np.zeros((cap, dim))
        self.drho = np.zeros(cap)
        self.vvisc = np.zeros((cap, dim))
        self.c = np.full(cap, cfg.c0)
        self.tau = np.zeros((cap if self.visc_id in (eq.VISC_STRAIN_RATE, eq.VISC_FULL) else 1,
                             dim, dim))
        self.wall_acc = np.zeros((cap, dim))
        # the step-start copies of the stand-alone midpoint scheme, unused by the leapfrog here
        self._no_rows2 = np.zeros((0, dim))
        self._no_rows1 = np.zeros(0)
        self._no_anchors = np.zeros(0, dtype=np.int8)  # only the stand-alone stepper anchors
        self.fout = np.zeros((max(nc, 1), 3))
        self.fsum = np.zeros((max(nc, 1), 3))  # sum of fout over the sub-steps [N]
        self.fmean = np.zeros((max(nc, 1), 3))  # force handed back: fsum / k [N]
        self.vals = np.zeros(13 * max(nc, 1))
        self._pack_band = struct.Struct("0d").pack_into
        self._pack_cand = struct.Struct(f"{13 * nc}d").pack_into
        self._fsum = np.zeros(3)
        # DEM-type arrays of the band bodies
        self.xb = np.zeros((max(nc, 1), dim))
        self.vb = np.zeros((max(nc, 1), dim))
        self.rb = np.zeros(max(nc, 1))
        self.kn = float(dem_stiffness or 0.0)
        self.gn = float(dem_damping)
        self.gt = float(dem_drag)
        #: continuity density of the fluid not below this [kg/m^3] (``density_floor``; -inf:
        #: none). With ``SPHConfig.pressure_floor`` at the rest pressure: a cavitating fluid
        #: (ch. 6.4/6.5), whose particles separate at rho0 instead of stretching.
        self.rho_min = -math.inf if density_floor is None else float(density_floor)
        #: ``extra_forces(bridge)``: called at the end of every force evaluation (``rates``),
        #: before the leapfrog kick: a scene adds its own forces on the fluid rows to
        #: ``bridge.acc`` there (e.g. fluid-wall contacts, ch. 6.4) or reads the evaluation
        #: (diagnostics of every sub-step). None: nothing.
        self.extra_forces = None
        spacing = vol_f ** (1.0 / dim)
        self.sph_radius = 0.5 * spacing if sph_radius is None else float(sph_radius)
        # band grid (cell >= largest reach)
        if band_margin is None:
            band_margin = 0.5 * self.support
        self.band_margin = float(band_margin)
        rmax = float(self.cand_radius.max()) if nc else 0.0
        if coupling == "sph":
            self._reach = np.full(max(nc, 1), self.support + self.band_margin)
        else:
            self._reach = np.zeros(max(nc, 1))
            self._reach[:nc] = self.cand_radius + self.sph_radius + self.band_margin
        cell = (self.support if coupling == "sph" else rmax + self.sph_radius) + self.band_margin
        self._bncell = np.ones(3, dtype=np.int64)
        for d in range(dim):
            self._bncell[d] = max(1, int(math.floor(self.box[d] / cell)))
        self._binv = np.ones(3)
        self._binv[:dim] = self._bncell[:dim] / self.box
        self._bcell_of = np.zeros(cap, dtype=np.int64)
        self._bcell_start = np.zeros(int(self._bncell.prod()) + 1, dtype=np.int64)
        self._border = np.zeros(cap, dtype=np.int64)
        self._cmask = np.zeros(max(nc, 1), dtype=np.int8)
        self._cvals = np.zeros(13 * max(nc, 1))
        self._xc = np.zeros((max(nc, 1), dim))
        self._fidx = np.flatnonzero(fluid).astype(np.int64)
        self._xf = np.zeros((self._fidx.size, dim))
        # time step, same on both sides
        if dt is None:
            nu = float((state.mu[fluid] / state.rho[fluid]).max())
            dt, _ = estimate_dt(cfg.h, cfg.c0, flow_speed, nu, self.body[:dim], cfg.timestep)
        self.dt = float(dt)
        self.dt_dem = self.dt * self.interval
        yade_O.dt = self.dt_dem
        self.band_ids: list[int] = []
        self.m_band = 0
        self.step_count = 0  # coupling intervals (= YADE steps)
        self.fluid_steps = 0
        self.time = 0.0
        self.timers = dict.fromkeys(PHASES, 0.0)
        self.timed_steps = 0
        self._set_views(0)

    # ------------------------------------------------------------------ helpers
    def _check_newton(self):
        for e in self.O.engines:
            if type(e).__name__ == "NewtonIntegrator":
                if e.damping != 0.0:
                    raise ValueError("NewtonIntegrator.damping must be 0 in a coupled scene "
                                     "(it would scale the coupling forces by 1 +- damping)")
                return
        raise ValueError("the scene has no NewtonIntegrator")

    def _set_views(self, m_band: int):
        n = self.n_own + (m_band if self.coupling == "sph" else 0)
        s = self.state
        self.n_active = n
        self._v = {k: getattr(s, k)[:n] for k in ("x", "v", "rho", "m", "mu", "kind", "p")}
        for k in ("acc", "xdot", "drho", "vvisc", "c", "wall_acc", "volume"):
            self._v[k] = getattr(self, k)[:n]
        self._v["tau"] = self.tau[:n] if self.tau.shape[0] > 1 else self.tau
        self._pack()

    def _pack(self):
        """(Re)build the array bundle of ``stepper.evaluate`` over the active rows (after the
        band changed or the neighbour rows grew)."""
        a, nl, g = self._v, self.nlist, self.grid
        self.arrays = sp.Arrays(
            x=a["x"], v=a["v"], rho=a["rho"], m=a["m"], mu=a["mu"], kind=a["kind"], p=a["p"],
            acc=a["acc"], xdot=a["xdot"], drho=a["drho"], vvisc=a["vvisc"], c=a["c"],
            tau=a["tau"], x0=self._no_rows2, v0=self._no_rows2, rho0=self._no_rows1,
            wall_acc=a["wall_acc"], volume=a["volume"], anchored=self._no_anchors,
            body=self.body, lo=self.lo, hi=self.hi, box=self.box, periodic=self.periodic,
            bounded=self._bounded, grid_lo=g.lo,
            inv_cell=g.inv_cell, ncell=g.ncell, cell_of=nl.cell_of, cell_start=nl.cell_start,
            order=nl.order, cand=nl.cand, ncand=nl.ncand, x_ref=nl.x_ref, nbr=nl.nbr,
            ndx=nl.ndx, nw=nl.nw, nf=nl.nf, nn=nl.nn[: self.n_active], counters=nl.counters,
        )

    # ------------------------------------------------------------------ band
    def refresh_band(self) -> None:
        """Select the candidates within interaction range + margin of a fluid particle; clear
        the permanent force of bodies that leave the band."""
        nc = len(self.candidate_ids)
        # the candidate ids are validated once, in the constructor: erasing a coupled body while
        # the bridge runs is not supported (the bulk read would abort YADE). A per-refresh check
        # of every id from Python cost ~0.15 ms (0.5 us per O.bodies[i], measured), as much as
        # the refresh itself, and could not protect the per-step band read anyway.
        if nc:
            self._pack_cand(self._cvals, 0, *self._get(self.candidate_ids))
            _load_band(self._cvals, nc, 0, self.lo, self.box, self.periodic, self._xc,
                       self.xb)  # xb used as scratch velocity here
        xf = self._xf
        _gather_rows(self.state.x, self._fidx, xf)
        bin_particles(xf, self.lo, self._binv, self._bncell, self.periodic,
                      self._bcell_of, self._bcell_start, self._border)
        _band_mask(self._xc[:nc], self._reach[:nc], xf, self.lo, self._binv, self._bncell,
                   self.periodic, self.box, self._bcell_of, self._bcell_start, self._border,
                   self._cmask)
        new = [self.candidate_ids[c] for c in np.flatnonzero(self._cmask[:nc])]
        if new != self.band_ids:
            self._apply_band(new)

    def set_band(self, ids) -> None:
        """Set the band to ``ids`` (candidate ids in candidate order), e.g. the band saved with a
        checkpoint, so that a resumed run continues with the same virtual rows in the same order
        as the uninterrupted one."""
        ids = [int(i) for i in ids]
        pos = {b: k for k, b in enumerate(self.candidate_ids)}
        if any(i not in pos for i in ids) or [pos[i] for i in ids] != sorted(pos[i] for i in ids):
            raise ValueError("band ids must be candidate ids in candidate order")
        if ids != self.band_ids:
            self._apply_band(ids)

    def _apply_band(self, new) -> None:
        """Make ``new`` the band: clear the permanent force of bodies that leave it, reset the
        virtual rows (SPH-type)."""
        keep = set(new)
        for i in self.band_ids:
            if i not in keep:
                self._set_perm_f(i, (0.0, 0.0, 0.0))
        self.band_ids = new
        self.m_band = len(new)
        self._pack_band = struct.Struct(f"{13 * self.m_band}d").pack_into
        pos = {b: k for k, b in enumerate(self.candidate_ids)}
        idx = np.array([pos[b] for b in new], dtype=np.int64)
        self.rb[: self.m_band] = self.cand_radius[idx]
        if self.coupling == "sph":
            r0 = self.n_own
            s = self.state
            s.rho[r0:r0 + self.m_band] = self.cfg.rho0
            s.m[r0:r0 + self.m_band] = self.cfg.rho0 * self.virtual_volume
            self.volume[r0:r0 + self.m_band] = self.virtual_volume
            self.nlist.invalidate()  # new rows: force a cell rebuild
        self._set_views(self.m_band)

    # ------------------------------------------------------------------ one coupled step
    def read_band(self) -> None:
        """State exchange: bulk read of the band from YADE into the SPH rows (SPH-type) or the
        band arrays xb, vb (DEM-type)."""
        t0 = time.perf_counter()
        mb = self.m_band
        if mb:
            self._pack_band(self.vals, 0, *self._get(self.band_ids))
        if self.coupling == "sph":
            a = self._v
            _load_band(self.vals, mb, self.n_own, self.lo, self.box, self.periodic, a["x"],
                       a["v"])
        else:
            _load_band(self.vals, mb, 0, self.lo, self.box, self.periodic, self.xb, self.vb)
        self.timers["exchange"] += time.perf_counter() - t0

    def evaluate(self) -> None:
        """Read the band from YADE and compute all SPH rates and the band forces (``fout``)."""
        self.read_band()
        self.rates()

    def rates(self) -> None:
        """SPH rates of the current arrays (band as last read or drifted) and the band forces
        ``fout`` [N]: the stand-alone solver's force evaluation (``stepper.evaluate``) over the
        active rows, then the fluid-solid coupling forces on top of it (SPH-type: the SPH force
        on the virtual rows is the force on the bodies; DEM-type: the contact forces are added
        to the fluid ``acc``)."""
        t1 = time.perf_counter()
        mb = self.m_band
        while True:
            status = sp.evaluate(self.arrays, self.params)
            if status == sp.OK:
                break
            self.nlist.grow(status)
            self._pack()
        a = self._v
        if self.coupling == "sph":
            _sph_band_forces(a["m"], a["acc"], self.n_own, mb, self.depth, self.fout)
        else:
            _dem_contacts(a["kind"], a["x"], a["v"], a["m"], self.sph_radius, self.xb, self.vb,
                          self.rb, mb, self.kn, self.gn, self.gt, self.periodic, self.box,
                          self.lo,
                          self._binv, self._bncell, self._bcell_of, self._bcell_start,
                          self._border, self.depth, a["acc"], self.fout)
        if self.extra_forces is not None:
            self.extra_forces(self)
        self.timers["sph"] += time.perf_counter() - t1

    def advance_fluid(self) -> None:
        """Read the band, then k fluid sub-steps (rates, force sum, leapfrog; band bodies
        drift between sub-steps when k > 1); leaves the force to hand back in ``fmean``."""
        self.read_band()
        k = self.interval
        mb = self.m_band
        sub = k > 1
        for j in range(k):
            self.rates()
            t1 = time.perf_counter()
            _accumulate(self.fsum, self.fout, mb, j == 0)
            a = self._v
            _kick_drift(a["kind"], a["x"], a["v"], a["rho"], a["acc"], a["drho"], a["xdot"],
                        self.dt, not self._summation, self.lo, self.box, self.periodic, sub,
                        self.rho_min)
            if sub and self.coupling == "dem":
                _drift_rows(self.xb, self.vb, mb, self.dt, self.lo, self.box, self.periodic)
            self.timers["sph"] += time.perf_counter() - t1
        _scale_rows(self.fsum, mb, 1.0 / k, self.fmean)
        self.fluid_steps += k

    def step(self) -> None:
        """One coupling interval: band refresh (every band_every intervals), read, k fluid
        sub-steps, hand-back of the mean force, ``O.step()`` of k dt."""
        tb = time.perf_counter()
        if self.step_count % self.band_every == 0:
            self.refresh_band()
        self.timers["band"] += time.perf_counter() - tb
        self.advance_fluid()
        t0 = time.perf_counter()
        if self.m_band:
            deque(map(self._set_perm_f, self.band_ids, self.fmean[: self.m_band].tolist()), 0)
        self.yade_step(t0)

    def yade_step(self, t_handback: float) -> None:
        """One YADE step (k dt) after a hand-back that began at ``t_handback``
        (``time.perf_counter()``); books the hand-back and YADE timers and the interval."""
        t2 = time.perf_counter()
        self.O.step()
        t3 = time.perf_counter()
        self.timers["handback"] += t2 - t_handback
        self.timers["yade"] += t3 - t2
        self.timed_steps += 1
        self.step_count += 1
        self.time += self.dt_dem

    def run(self, n_steps: int, callback=None, every: int = 1) -> None:
        """n_steps coupling intervals (k fluid steps each); ``callback(bridge)`` after every
        ``every`` intervals."""
        for k in range(n_steps):
            self.step()
            if callback is not None and (k + 1) % every == 0:
                callback(self)

    def stop(self) -> None:
        """Clear the permanent forces of the band (call when coupling ends)."""
        for i in self.band_ids:
            self._set_perm_f(i, (0.0, 0.0, 0.0))

    # ------------------------------------------------------------------ diagnostics
    def band_forces(self) -> np.ndarray:
        """Forces [N] handed to YADE in the last step (mean over its sub-steps), (M, 3), in the
        order of ``band_ids``."""
        return self.fmean[: self.m_band].copy()

    def coupling_residual(self) -> np.ndarray:
        """Sum of all pair forces of the last evaluation [N], length 3: fluid-fluid,
        fluid-boundary, fluid->solid and solid->fluid forces together; zero to round-off when
        Newton's third law holds (body forces excluded)."""
        a = self._v
        _pair_force_sum(a["kind"], a["m"], a["acc"], self.body, self.depth, self._fsum)
        out = self._fsum.copy()
        if self.coupling == "dem":
            out += self.fout[: self.m_band].sum(axis=0)
        return out

    def coupling_force_scale(self) -> float:
        """Sum of |F| over the band [N] (scale for the residual)."""
        return float(_abs_force_sum(self.fout, self.m_band))

    def fluid_momentum(self) -> np.ndarray:
        """depth x sum m v of the fluid [kg m/s], length 3."""
        s = self.state
        f = s.kind[: self.n_own] == FLUID
        p = np.zeros(3)
        p[: self.dim] = self.depth * (s.m[: self.n_own][f, None] * s.v[: self.n_own][f]).sum(0)
        return p

    def fluid_indices(self) -> np.ndarray:
        """Rows of the fluid particles in ``state``."""
        return np.flatnonzero(self.state.kind[: self.n_own] == FLUID)

    def cost_split(self) -> dict[str, float]:
        """Mean wall time per coupling interval [ms] of each phase (band, exchange, sph,
        handback, yade) since the last ``reset_timers()``; with k > 1 the interval holds k
        fluid steps."""
        n = max(self.timed_steps, 1)
        return {k: 1e3 * v / n for k, v in self.timers.items()}

    def reset_timers(self) -> None:
        self.timers = dict.fromkeys(PHASES, 0.0)
        self.timed_steps = 0
