"""SPH equations as numba passes over the neighbour list (thesis ch. 5, digest section 2).

Notation: ``x_ij = x_i - x_j``, ``v_ij = v_i - v_j``, ``F_ij = (1/r) dW/dr`` so that
``grad_i W_ij = x_ij F_ij``. All passes are gathers (row i writes only particle i) and run in
``prange``; none allocates. SI units throughout; in 2D masses are per unit depth.

Implemented:

* density: continuity (5-14) ``drho_i/dt = sum_j m_j v_ij . grad_i W_ij`` or summation (5-12)
  ``rho_i = sum_j m_j W_ij`` (self term included);
* Tait equation of state (5-26) ``p = B[(rho/rho0)^gamma - 1] + p_b``, ``B = c0^2 rho0/gamma``;
  sound speed ``c = c0 (rho/rho0)^((gamma-1)/2)``;
* momentum, pressure part (5-16): ``-sum_j m_j (p_i/rho_i^2 + p_j/rho_j^2) grad_i W_ij``;
* viscosity, selectable:
  ``MORRIS`` (Morris et al. 1997, eq. 8): ``sum_j m_j (mu_i+mu_j) x_ij.grad_i W_ij /
  (rho_i rho_j (r^2 + eta^2)) v_ij``;
  ``STRAIN_RATE`` (thesis 5-16/5-17): ``sum_j m_j (mu_i eps_i/rho_i^2 + mu_j eps_j/rho_j^2)
  . grad_i W_ij`` with the SPH strain-rate tensor ``eps^ab = sum_j m_j/rho_j (v_ji^b d_a W +
  v_ji^a d_b W) - 2/3 delta^ab sum_j m_j/rho_j v_ji . grad W`` (the 2/3 is the deviator of the
  plane-strain 3D tensor, as in the thesis);
  ``FULL`` (issue 5): Morris's term plus the two-loop term ``sum_j m_j (tau_i + tau_j) .
  grad_i W_ij`` with ``tau_i^ab = mu_i (d_a v_b)_i / rho_i^2`` (kernel-gradient corrected
  velocity gradient, ``transposed_gradient_over_rho2``); see "Why FULL" below;
* Monaghan artificial viscosity (5-19): ``Pi_ij = (-alpha c_ij phi_ij + beta phi_ij^2)/rho_ij``
  for ``v_ij . x_ij < 0``, ``phi_ij = h v_ij.x_ij/(r^2 + eta^2)``, ``eta^2 = 0.01 h^2``;
* XSPH (5-28): ``dx_i/dt = v_i + eps sum_j 2 m_j/(rho_i+rho_j) v_ji W_ij`` (fluid neighbours);
* particle shifting (optional, off by default; Sun et al. 2017, delta+ SPH, after Lind et al.
  2012): fluid particles are advected with ``v_i + dv_i``, ``dv_i = -D sum_j V_ij [1 + R
  (W_ij/W(dx))^4] grad_i W_ij``, ``V_ij = 2 m_j/(rho_i + rho_j)``, ``R = 0.2``, ``D = A U r_s``
  (A = ``shift_coefficient``, U = ``shift_speed``, r_s = kernel support): Fick's law down the
  gradient of the particle concentration, so crowded particles drift to sparse places by a
  fraction A of the distance the flow carries them. Velocity and density are not re-interpolated
  (linear momentum unchanged exactly; the shifting moves no mass centre between fluid pairs);
  where the kernel sum is below ``SHIFT_DEFICIENT_SUM`` only the tangential shift is kept;
* body force (5-24) on fluid particles;
* Lennard-Jones boundary repulsion (5-25), acceleration of a fluid particle from a non-fluid
  neighbour: ``D[(r0/r)^12 - (r0/r)^4] x_ij / r^2`` for r < r0; the reaction (same force, with
  the fluid particle's mass) acts on the boundary or virtual particle.

Boundary (and virtual) particles: their pressure is either extrapolated from the fluid
(Adami et al. 2012, ``p_w = (sum_f p_f W_wf + (g - a_w) . sum_f rho_f x_wf W_wf) / sum_f W_wf``,
density by the inverse EOS) or follows from their own continuity density (thesis: "same
properties as fluid particles"). For the viscous terms they carry either the wall velocity or the
no-slip ghost velocity ``2 v_w - sum_f v_f W_wf / sum_f W_wf`` (Adami et al. 2012).

Why FULL (derivation, 2D, issue 5). Continuum limits of the pair sums, with ``V_j = m_j/rho_j``,
``F = W'(r)/r``, ``e = x_ij/r`` and ``sum_j V_j F r^2 -> -d`` (integration by parts):
``sum_j V_j F v_ij -> (1/2) lap v`` and ``sum_j V_j F (v_ij.e) e -> (lap v + 2 grad div v) /
(2(d+2))``. The momentum flux through a plane (virial stress ``sigma^ab``, a = plane normal, b =
force component; traction ``t_b = n_a sigma^ab``) of a pair force ``K(r)[alpha v_ij + beta
(v_ij.e) e]`` on a linear field ``v = A x`` (``A_bc = d_c v_b``) is, in units where Morris
(alpha = 2, beta = 0) gives ``mu lap v``: ``mu[(alpha/2 + beta/8) A_ba + beta/8 (A_ab +
delta_ab tr A)]``. Hence, for pure shear (A traceless symmetric):

* Morris (2, 0): bulk ``mu lap v``, boundary traction ``mu A_nn``: half of ``2 mu A_nn``
  (measured 0.496, and 0.53 in the ch. 6.3 runs); in simple shear the two agree.
* Espanol & Revenga-type (1, 4), bulk ``mu (lap v + grad div v)``: traction ``1.5 mu A_nn``
  (measured 0.744 = mean of the Morris and central results below): the pair sum represents a
  non-symmetric stress with the right divergence, not ``2 mu D``.
* central (0, 8) = Monaghan's ``2(d+2)`` form, stress ``mu(A + A^T + delta tr A)``: traction
  ``2 mu A_nn`` on the triangular lattice (measured 0.992), but it needs an isotropic
  4th moment ``sum e e e e``: on the square lattice of the Poiseuille test the shear viscosity
  is off (relative L2 error 21 % at steady state against the 1 % tolerance). Rejected.
* FULL: Morris (stress ``mu A_ba``, only the 2nd moment, isotropic on any lattice) plus the
  two-loop term, whose stress is ``mu A_ab`` exactly for a linear field (corrected gradient):
  together ``mu (A + A^T) = 2 mu D`` at boundaries, ``mu (lap v + grad div v)`` =
  ``div(2 mu D)`` in the bulk. The Morris part damps the zero-energy (checkerboard) modes the
  two-loop term cannot see (the thesis's pure 5-17 form blew up at step ~2300-2850 in ch. 6.3).
  Measured: traction 0.996 / 0.980 of ``2 mu A_nn`` (top / side walls), Poiseuille errors as
  Morris (div v = 0), stable for the whole ch. 6.3 quick run.

Momentum is exchanged only in pairs with at least one fluid particle; each pair force is
antisymmetric, so the force on a non-fluid particle (``m_i a_i``) is exactly the reaction of the
forces it exerts on the fluid (needed by an SPH-DEM coupling).
"""

from __future__ import annotations

import math

import numba as nb

from .state import FLUID

VISC_NONE = 0
VISC_MORRIS = 1
VISC_STRAIN_RATE = 2
VISC_FULL = 3
VISCOSITY_IDS = {"none": VISC_NONE, "morris": VISC_MORRIS, "strain_rate": VISC_STRAIN_RATE,
                 "full": VISC_FULL}


#: particle shifting (``rates``): weight of the anti-pairing term R (W_ij / W(dx))^4 (Sun et
#: al. 2017, after Monaghan 2000's tensile correction: it pushes close pairs apart harder)
SHIFT_ANTI_PAIRING = 0.2
#: kernel sum C_i = sum_j V_j W_ij below which a particle's kernel counts as deficient (a hole
#: or a free surface): the shift then keeps only its component tangential to the deficiency
SHIFT_DEFICIENT_SUM = 0.9


def tait_b(c0: float, rho0: float, gamma: float) -> float:
    """Tait stiffness B = c0^2 rho0 / gamma [Pa] for reference sound speed c0 [m/s]."""
    return c0 * c0 * rho0 / gamma


@nb.njit(parallel=True, cache=True)
def summation_density(kind, m, nbr, nw, nn, w0, rho):
    """rho_i = m_i W(0) + sum_j m_j W_ij for fluid particles [kg/m^3] (eq. 5-12); W(0) = w0."""
    for i in nb.prange(kind.shape[0]):
        if kind[i] != FLUID:
            continue
        s = m[i] * w0
        for k in range(nn[i]):
            s += m[nbr[i, k]] * nw[i, k]
        rho[i] = s


@nb.njit(parallel=True, cache=True)
def tait_eos(kind, rho, rho0, b, gamma, c0, p_back, fluid_only, p, c, p_min=-math.inf):
    """Pressure p [Pa] and sound speed c [m/s] from density by the Tait EOS (eq. 5-26), not
    below ``p_min`` [Pa] (``SPHConfig.pressure_floor``; -inf: no floor)."""
    for i in nb.prange(rho.shape[0]):
        if fluid_only and kind[i] != FLUID:
            continue
        ratio = rho[i] / rho0
        rg = ratio**gamma
        p[i] = b * (rg - 1.0) + p_back
        if p[i] < p_min:
            p[i] = p_min
        c[i] = c0 * math.sqrt(rg / ratio)


@nb.njit(parallel=True, cache=True)
def boundary_fields(
    kind, v, wall_acc, rho, p, c, m, volume, nbr, ndx, nw, nn, body, extrapolate, noslip,
    rho0, b, gamma, c0, p_back, vvisc,
):
    """Pressure/density of non-fluid particles and the velocity they show to viscous terms.

    ``extrapolate``: Adami et al. (2012) pressure extrapolation from fluid neighbours, including
    the body force ``body`` [m/s^2] and the particle's own acceleration ``wall_acc`` [m/s^2];
    density then from the inverse Tait EOS, and the mass is set to ``rho * volume`` so the
    particle keeps its lattice volume ``volume`` [m^d] (with a fixed mass a compressed wall would
    show a smaller volume m/rho and push less, measured as +1.5 % pressure at the bottom of a
    hydrostatic column). Otherwise pressure from the particle's own density.
    ``noslip``: ghost velocity ``2 v_w - <v_f>`` (Shepard average over fluid neighbours), else the
    particle's own velocity. Fluid rows just copy v into ``vvisc`` [m/s].
    """
    n, dim = v.shape
    for i in nb.prange(n):
        if kind[i] == FLUID:
            for d in range(dim):
                vvisc[i, d] = v[i, d]
            continue
        sw = 0.0
        sp = 0.0
        sr0 = 0.0
        sr1 = 0.0
        sr2 = 0.0
        sv0 = 0.0
        sv1 = 0.0
        sv2 = 0.0
        for k in range(nn[i]):
            j = nbr[i, k]
            if kind[j] != FLUID:
                continue
            wk = nw[i, k]
            sw += wk
            sp += p[j] * wk
            rw = rho[j] * wk
            sr0 += rw * ndx[i, k, 0]
            sv0 += v[j, 0] * wk
            if dim > 1:
                sr1 += rw * ndx[i, k, 1]
                sv1 += v[j, 1] * wk
            if dim > 2:
                sr2 += rw * ndx[i, k, 2]
                sv2 += v[j, 2] * wk
        if extrapolate:
            if sw > 0.0:
                hyd = (body[0] - wall_acc[i, 0]) * sr0
                if dim > 1:
                    hyd += (body[1] - wall_acc[i, 1]) * sr1
                if dim > 2:
                    hyd += (body[2] - wall_acc[i, 2]) * sr2
                pi = (sp + hyd) / sw
                base = (pi - p_back) / b + 1.0
                if base < 1e-6:  # keep the inverse EOS defined under extreme suction
                    base = 1e-6
                rho[i] = rho0 * base ** (1.0 / gamma)
                p[i] = b * (base - 1.0) + p_back
            else:
                rho[i] = rho0
                p[i] = p_back
            m[i] = rho[i] * volume[i]
            ratio = rho[i] / rho0
            c[i] = c0 * math.sqrt(ratio ** (gamma - 1.0))
        for d in range(dim):
            vvisc[i, d] = v[i, d]
        if noslip and sw > 0.0:
            vvisc[i, 0] = 2.0 * v[i, 0] - sv0 / sw
            if dim > 1:
                vvisc[i, 1] = 2.0 * v[i, 1] - sv1 / sw
            if dim > 2:
                vvisc[i, 2] = 2.0 * v[i, 2] - sv2 / sw


@nb.njit(parallel=True, cache=True)
def viscous_stress_over_rho2(kind, vvisc, rho, m, mu, nbr, ndx, nf, nn, tau):
    """tau_i = mu_i eps_i / rho_i^2 [Pa / (kg/m^3)^2], the viscous part of eq. 5-16.

    The strain-rate tensor eps (5-17) [1/s] is built from the viscous velocities ``vvisc``;
    shape of ``tau`` is (N, d, d).
    """
    n, dim = vvisc.shape
    for i in nb.prange(n):
        e00 = 0.0
        e01 = 0.0
        e02 = 0.0
        e10 = 0.0
        e11 = 0.0
        e12 = 0.0
        e20 = 0.0
        e21 = 0.0
        e22 = 0.0
        for k in range(nn[i]):
            j = nbr[i, k]
            vol = m[j] / rho[j] * nf[i, k]
            g0 = ndx[i, k, 0] * vol
            u0 = vvisc[j, 0] - vvisc[i, 0]
            e00 += u0 * g0
            if dim > 1:
                g1 = ndx[i, k, 1] * vol
                u1 = vvisc[j, 1] - vvisc[i, 1]
                e01 += u1 * g0  # d v_y / d x
                e10 += u0 * g1  # d v_x / d y
                e11 += u1 * g1
                if dim > 2:
                    g2 = ndx[i, k, 2] * vol
                    u2 = vvisc[j, 2] - vvisc[i, 2]
                    e02 += u2 * g0
                    e20 += u0 * g2
                    e12 += u2 * g1
                    e21 += u1 * g2
                    e22 += u2 * g2
        # e_ab = d v_b / d x_a ; eps_ab = e_ab + e_ba - 2/3 delta_ab div v
        div = e00 + e11 + e22
        s = mu[i] / (rho[i] * rho[i])
        tau[i, 0, 0] = s * (2.0 * e00 - 2.0 / 3.0 * div)
        if dim > 1:
            tau[i, 0, 1] = s * (e01 + e10)
            tau[i, 1, 0] = tau[i, 0, 1]
            tau[i, 1, 1] = s * (2.0 * e11 - 2.0 / 3.0 * div)
            if dim > 2:
                tau[i, 0, 2] = s * (e02 + e20)
                tau[i, 2, 0] = tau[i, 0, 2]
                tau[i, 1, 2] = s * (e12 + e21)
                tau[i, 2, 1] = tau[i, 1, 2]
                tau[i, 2, 2] = s * (2.0 * e22 - 2.0 / 3.0 * div)


@nb.njit(parallel=True, cache=True)
def transposed_gradient_over_rho2(kind, vvisc, rho, m, mu, nbr, ndx, nf, nn, tau):
    """tau_i^ab = mu_i (d v_b / d x_a)_i / rho_i^2, the second half of ``FULL`` viscosity.

    Used in the symmetric two-loop form ``sum_j m_j (tau_i + tau_j) . grad_i W_ij``, which
    gives ``(1/rho) d_b (mu d_a v_b)`` = ``mu grad(div v) / rho``: added to the Morris term
    (``mu lap v``) it makes ``div(2 mu D)``, and at a traction boundary the virial stress of the
    pair sums is ``mu (grad v + grad v^T)`` instead of Morris's ``mu grad v`` alone.
    The gradient is kernel-gradient corrected (``e = M^-1 e_raw`` with ``M_ac = sum_j V_j
    x_ji^c d_a W_ij``), so it is exact for a linear field also for particles with truncated
    support (the outer boundary layers); rows with a near-singular M keep the raw gradient.
    """
    n, dim = vvisc.shape
    for i in nb.prange(n):
        # raw gradient g_ab ~ d v_b / d x_a and M_ac, as scalars (no allocation in the loop)
        g00 = g01 = g02 = g10 = g11 = g12 = g20 = g21 = g22 = 0.0
        m00 = m01 = m02 = m10 = m11 = m12 = m20 = m21 = m22 = 0.0
        for k in range(nn[i]):
            j = nbr[i, k]
            vol = m[j] / rho[j] * nf[i, k]
            x0 = ndx[i, k, 0]
            x1 = ndx[i, k, 1] if dim > 1 else 0.0
            x2 = ndx[i, k, 2] if dim > 2 else 0.0
            u0 = vvisc[j, 0] - vvisc[i, 0]
            u1 = vvisc[j, 1] - vvisc[i, 1] if dim > 1 else 0.0
            u2 = vvisc[j, 2] - vvisc[i, 2] if dim > 2 else 0.0
            q0 = x0 * vol
            q1 = x1 * vol
            q2 = x2 * vol
            g00 += u0 * q0
            g01 += u1 * q0
            g02 += u2 * q0
            g10 += u0 * q1
            g11 += u1 * q1
            g12 += u2 * q1
            g20 += u0 * q2
            g21 += u1 * q2
            g22 += u2 * q2
            m00 -= x0 * q0
            m01 -= x1 * q0
            m02 -= x2 * q0
            m10 -= x0 * q1
            m11 -= x1 * q1
            m12 -= x2 * q1
            m20 -= x0 * q2
            m21 -= x1 * q2
            m22 -= x2 * q2
        if dim < 3:
            m22 = 1.0
        if dim < 2:
            m11 = 1.0
        # inverse of M by cofactors (the unused diagonal set to 1)
        c00 = m11 * m22 - m12 * m21
        c01 = m12 * m20 - m10 * m22
        c02 = m10 * m21 - m11 * m20
        det = m00 * c00 + m01 * c01 + m02 * c02
        if abs(det) > 0.1:  # enough neighbours: correct; else keep the raw gradient
            r = 1.0 / det
            i00 = c00 * r
            i01 = (m02 * m21 - m01 * m22) * r
            i02 = (m01 * m12 - m02 * m11) * r
            i10 = c01 * r
            i11 = (m00 * m22 - m02 * m20) * r
            i12 = (m02 * m10 - m00 * m12) * r
            i20 = c02 * r
            i21 = (m01 * m20 - m00 * m21) * r
            i22 = (m00 * m11 - m01 * m10) * r
            e00 = i00 * g00 + i01 * g10 + i02 * g20
            e01 = i00 * g01 + i01 * g11 + i02 * g21
            e02 = i00 * g02 + i01 * g12 + i02 * g22
            e10 = i10 * g00 + i11 * g10 + i12 * g20
            e11 = i10 * g01 + i11 * g11 + i12 * g21
            e12 = i10 * g02 + i11 * g12 + i12 * g22
            e20 = i20 * g00 + i21 * g10 + i22 * g20
            e21 = i20 * g01 + i21 * g11 + i22 * g21
            e22 = i20 * g02 + i21 * g12 + i22 * g22
        else:
            e00, e01, e02, e10, e11, e12, e20, e21, e22 = g00, g01, g02, g10, g11, g12, g20, \
                g21, g22
        sc = mu[i] / (rho[i] * rho[i])
        tau[i, 0, 0] = sc * e00
        if dim > 1:
            tau[i, 0, 1] = sc * e01
            tau[i, 1, 0] = sc * e10
            tau[i, 1, 1] = sc * e11
        if dim > 2:
            tau[i, 0, 2] = sc * e02
            tau[i, 1, 2] = sc * e12
            tau[i, 2, 0] = sc * e20
            tau[i, 2, 1] = sc * e21
            tau[i, 2, 2] = sc * e22


@nb.njit(parallel=True, cache=True)
def rates(
    kind, v, vvisc, rho, p, c, m, mu, tau, nbr, ndx, nf, nw, nn,
    visc_model, av_alpha, av_beta, h, xsph_eps, lj_d, lj_r0, body, continuity_fluid,
    continuity_nonfluid, shift_d, w_dx, w0, acc, drho, xdot,
):
    """Accelerations [m/s^2], density rates [kg/m^3/s] and position rates [m/s] of all particles.

    For non-fluid particles ``acc`` holds the SPH interaction force per unit mass (no body
    force): their force is ``m_i acc_i`` [N, or N/m in 2D]. ``continuity_fluid`` /
    ``continuity_nonfluid`` select where eq. 5-14 is evaluated (else drho = 0).
    ``shift_d`` [m^2/s] > 0 adds the particle-shifting velocity to the fluid position rates
    (``w_dx`` = W at the particle spacing, ``w0`` = W(0), both [m^-d]; see ``SHIFT_*``).
    """
    n, dim = v.shape
    eta2 = 0.01 * h * h
    use_av = av_alpha > 0.0 or av_beta > 0.0
    r0sq = lj_r0 * lj_r0
    shifting = shift_d > 0.0
    inv_wdx = 1.0 / w_dx if shifting else 0.0
    for i in nb.prange(n):
        fi = kind[i] == FLUID
        a0 = 0.0
        a1 = 0.0
        a2 = 0.0
        x0 = 0.0
        x1 = 0.0
        x2 = 0.0
        dr = 0.0
        do_cont = continuity_fluid if fi else continuity_nonfluid
        rhoi = rho[i]
        pri = p[i] / (rhoi * rhoi)
        shift_i = shifting and fi
        # shifting sums: kernel sum C_i, plain and anti-pairing-weighted gradient of C
        csum = m[i] / rhoi * w0
        g0 = 0.0
        g1 = 0.0
        g2 = 0.0
        s0 = 0.0
        s1 = 0.0
        s2 = 0.0
        for k in range(nn[i]):
            j = nbr[i, k]
            fj = kind[j] == FLUID
            f = nf[i, k]
            d0 = ndx[i, k, 0]
            d1 = ndx[i, k, 1] if dim > 1 else 0.0
            d2 = ndx[i, k, 2] if dim > 2 else 0.0
            mj = m[j]
            if do_cont:
                vd = (v[i, 0] - v[j, 0]) * d0
                if dim > 1:
                    vd += (v[i, 1] - v[j, 1]) * d1
                if dim > 2:
                    vd += (v[i, 2] - v[j, 2]) * d2
                dr += mj * vd * f
            if shift_i:
                # all kinds count (walls and virtual/DEM particles fill the kernel);
                # symmetric volume 2 m_j/(rho_i + rho_j): sum_i m_i dv_i = 0 over fluid pairs
                vij = 2.0 * mj / (rhoi + rho[j])
                wk = nw[i, k]
                csum += vij * wk
                q = wk * inv_wdx
                q *= q
                gw = vij * f
                sw = gw * (1.0 + SHIFT_ANTI_PAIRING * q * q)
                g0 += gw * d0
                g1 += gw * d1
                g2 += gw * d2
                s0 += sw * d0
                s1 += sw * d1
                s2 += sw * d2
            if not (fi or fj):
                continue  # no momentum exchange between two non-fluid particles
            rhoj = rho[j]
            r2 = d0 * d0 + d1 * d1 + d2 * d2
            u0 = vvisc[i, 0] - vvisc[j, 0]
            u1 = vvisc[i, 1] - vvisc[j, 1] if dim > 1 else 0.0
            u2 = vvisc[i, 2] - vvisc[j, 2] if dim > 2 else 0.0
            # central (along x_ij) part: pressure + artificial viscosity
            coef = -(pri + p[j] / (rhoj * rhoj))
            if use_av:
                ur = u0 * d0 + u1 * d1 + u2 * d2
                if ur < 0.0:
                    phi = h * ur / (r2 + eta2)
                    coef -= (-av_alpha * 0.5 * (c[i] + c[j]) * phi + av_beta * phi * phi) / (
                        0.5 * (rhoi + rhoj)
                    )
            g = mj * coef * f
            a0 += g * d0
            a1 += g * d1
            a2 += g * d2
            if visc_model == VISC_MORRIS or visc_model == VISC_FULL:
                s = mj * (mu[i] + mu[j]) * r2 * f / (rhoi * rhoj * (r2 + eta2))
                a0 += s * u0
                a1 += s * u1
                a2 += s * u2
            if visc_model == VISC_STRAIN_RATE or visc_model == VISC_FULL:
                mf = mj * f
                if dim == 1:
                    a0 += mf * (tau[i, 0, 0] + tau[j, 0, 0]) * d0
                elif dim == 2:
                    a0 += mf * ((tau[i, 0, 0] + tau[j, 0, 0]) * d0
                                + (tau[i, 0, 1] + tau[j, 0, 1]) * d1)
                    a1 += mf * ((tau[i, 1, 0] + tau[j, 1, 0]) * d0
                                + (tau[i, 1, 1] + tau[j, 1, 1]) * d1)
                else:
                    for aa in range(3):
                        t = (tau[i, aa, 0] + tau[j, aa, 0]) * d0
                        t += (tau[i, aa, 1] + tau[j, aa, 1]) * d1
                        t += (tau[i, aa, 2] + tau[j, aa, 2]) * d2
                        if aa == 0:
                            a0 += mf * t
                        elif aa == 1:
                            a1 += mf * t
                        else:
                            a2 += mf * t
            if lj_d > 0.0 and fi != fj and r2 < r0sq and r2 > 0.0:
                # eq. 5-25 is an acceleration of the fluid particle; the reaction uses its mass
                q2 = r0sq / r2
                q4 = q2 * q2
                lj = lj_d * (q4 * q4 * q4 - q4) / r2
                if not fi:
                    lj *= mj / m[i]
                a0 += lj * d0
                a1 += lj * d1
                a2 += lj * d2
            if fi and fj and xsph_eps > 0.0:
                s = 2.0 * mj / (rhoi + rhoj) * nw[i, k]
                x0 -= s * (v[i, 0] - v[j, 0])
                if dim > 1:
                    x1 -= s * (v[i, 1] - v[j, 1])
                if dim > 2:
                    x2 -= s * (v[i, 2] - v[j, 2])
        if fi:
            a0 += body[0]
            if dim > 1:
                a1 += body[1]
            if dim > 2:
                a2 += body[2]
        acc[i, 0] = a0
        xdot[i, 0] = v[i, 0] + xsph_eps * x0
        if dim > 1:
            acc[i, 1] = a1
            xdot[i, 1] = v[i, 1] + xsph_eps * x1
        if dim > 2:
            acc[i, 2] = a2
            xdot[i, 2] = v[i, 2] + xsph_eps * x2
        drho[i] = dr
        if shift_i:
            t0 = -shift_d * s0
            t1 = -shift_d * s1
            t2 = -shift_d * s2
            gg = g0 * g0 + g1 * g1 + g2 * g2
            if csum < SHIFT_DEFICIENT_SUM and gg > 0.0:
                # kernel not filled (a hole, a free surface, a solid not made of particles): drop
                # the shift's component along the deficiency normal, so no particle is pushed
                # into the empty side (Sun et al. 2017's free-surface rule)
                tn = (t0 * g0 + t1 * g1 + t2 * g2) / gg
                t0 -= tn * g0
                t1 -= tn * g1
                t2 -= tn * g2
            xdot[i, 0] += t0
            if dim > 1:
                xdot[i, 1] += t1
            if dim > 2:
                xdot[i, 2] += t2
