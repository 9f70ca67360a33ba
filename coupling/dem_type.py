"""Numba kernels of the DEM-type coupled scenes (thesis 6.4, 6.5; SI, 2D per unit depth).

Called by the scenes' steppers (``scenes/ch6_dem.py``) on the bridge's arrays
(``coupling.bridge.CouplingBridge``): own rows first (fluid and SPH boundary particles), the
band bodies' positions, velocities and radii in ``xb, vb, rb``.

* :func:`plane_wall_contacts` - fluid particles against infinite planar walls (thesis 6-8,
  ``F = k_w overlap n_w``, plus a normal dashpot): the walls of the boudinage scene interact
  elastically with both particle kinds; YADE computes the disc-wall contacts, this the
  fluid-wall ones, and the reaction goes to the wall.
* :func:`momentum_terms` - the sums a Newton's-third-law check needs: fluid momentum, the SPH
  force of the fluid on the SPH boundary particles, and the total force on the fluid.
* :func:`row_force` - the force on a set of rows (the piston of the pump).
* :func:`disc_census` - fluid particles whose centre lies inside a disc (must never happen)
  and the largest fluid-disc overlap.
"""

from __future__ import annotations

import math

import numba as nb

FLUID = 0
BOUNDARY = 1


@nb.njit(cache=True)
def plane_wall_contacts(kind, x, v, m, n_rows, rs, wall_pos, wall_vel, wall_axis, wall_sign,
                        kw, gw, acc, fwall):
    """Contacts of the fluid rows (``kind == FLUID``, rows < n_rows) with planar walls.

    Wall w lies at coordinate ``wall_pos[w]`` [m] along ``wall_axis[w]`` and moves along it at
    ``wall_vel[w]`` [m/s]; the fluid is on its ``wall_sign[w]`` side (+1: coordinates above
    the wall). Overlap ``delta = rs - wall_sign (x_i - wall_pos)`` > 0 gives the repulsive
    force per depth ``f = max(kw delta - gw vn, 0)`` [N/m] along ``wall_sign`` on the fluid
    (vn: normal approach speed, positive when separating), ``acc_i += f / m_i`` and
    ``fwall[w] -= wall_sign f`` (force of the fluid on the wall along its axis, per depth)."""
    nw = wall_pos.shape[0]
    for w in range(nw):
        fwall[w] = 0.0
    for i in range(n_rows):
        if kind[i] != FLUID:
            continue
        for w in range(nw):
            ax = wall_axis[w]
            s = wall_sign[w]
            gap = s * (x[i, ax] - wall_pos[w])
            delta = rs - gap
            if delta <= 0.0:
                continue
            vn = s * (v[i, ax] - wall_vel[w])
            f = kw * delta - gw * vn
            if f <= 0.0:
                continue
            acc[i, ax] += s * f / m[i]
            fwall[w] -= s * f


@nb.njit(cache=True)
def momentum_terms(kind, m, v, acc, n_rows, out):
    """out[0:2] = sum over fluid of m v [kg m/s per depth]; out[2:4] = sum over SPH boundary
    rows of m acc (the SPH force of the fluid on them) [N/m]; out[4:6] = sum over fluid of
    m acc (every force on the fluid) [N/m]. Rows < n_rows, 2D."""
    for k in range(6):
        out[k] = 0.0
    for i in range(n_rows):
        if kind[i] == FLUID:
            out[0] += m[i] * v[i, 0]
            out[1] += m[i] * v[i, 1]
            out[4] += m[i] * acc[i, 0]
            out[5] += m[i] * acc[i, 1]
        elif kind[i] == BOUNDARY:
            out[2] += m[i] * acc[i, 0]
            out[3] += m[i] * acc[i, 1]


@nb.njit(cache=True)
def row_force(m, acc, rows, out):
    """out[0:2] = sum over ``rows`` of m acc [N/m per depth] (SPH force on those rows)."""
    out[0] = 0.0
    out[1] = 0.0
    for k in range(rows.shape[0]):
        i = rows[k]
        out[0] += m[i] * acc[i, 0]
        out[1] += m[i] * acc[i, 1]


@nb.njit(cache=True)
def disc_census(kind, x, n_rows, xb, rb, m_band, rs):
    """(number of fluid rows whose centre lies inside a band disc, largest overlap
    (R_b + rs - d) / rs over fluid-disc pairs (<= 0: none touching)); brute force over
    fluid x band (called at record steps only)."""
    inside = 0
    worst = -1.0e300
    for i in range(n_rows):
        if kind[i] != FLUID:
            continue
        hit = False
        for k in range(m_band):
            d0 = x[i, 0] - xb[k, 0]
            d1 = x[i, 1] - xb[k, 1]
            d = math.sqrt(d0 * d0 + d1 * d1)
            ov = (rb[k] + rs - d) / rs
            if ov > worst:
                worst = ov
            if d < rb[k]:
                hit = True
        if hit:
            inside += 1
    return inside, worst


@nb.njit(cache=True)
def accumulate_impulses(kind, m, acc, n_rows, fout, m_band, wall_force, dt, depth, imp,
                        imp_abs):
    """Impulses of one fluid sub-step dt [s] (2D, per depth [N s/m]) added to ``imp`` (4, 2):
    row 0 every force on the fluid (sum m acc: the kick applies exactly this), row 1 the SPH
    force of the fluid on the SPH boundary rows, row 2 the fluid's force on the walls
    ``wall_force`` (x, y), row 3 the force on the band bodies ``fout`` / depth (what YADE is
    handed). Newton's third law: the four rows sum to zero. ``imp_abs[0]`` += dt x the sum
    of the absolute values (the round-off scale)."""
    f0 = 0.0
    f1 = 0.0
    b0 = 0.0
    b1 = 0.0
    for i in range(n_rows):
        if kind[i] == FLUID:
            f0 += m[i] * acc[i, 0]
            f1 += m[i] * acc[i, 1]
        elif kind[i] == BOUNDARY:
            b0 += m[i] * acc[i, 0]
            b1 += m[i] * acc[i, 1]
    s0 = 0.0
    s1 = 0.0
    sa = 0.0
    for k in range(m_band):
        s0 += fout[k, 0] / depth
        s1 += fout[k, 1] / depth
        sa += (abs(fout[k, 0]) + abs(fout[k, 1])) / depth
    imp[0, 0] += dt * f0
    imp[0, 1] += dt * f1
    imp[1, 0] += dt * b0
    imp[1, 1] += dt * b1
    imp[2, 0] += dt * wall_force[0]
    imp[2, 1] += dt * wall_force[1]
    imp[3, 0] += dt * s0
    imp[3, 1] += dt * s1
    imp_abs[0] += dt * (abs(f0) + abs(f1) + abs(b0) + abs(b1) + abs(wall_force[0])
                        + abs(wall_force[1]) + sa)


@nb.njit(cache=True)
def add_band_impulse(fmean, m_band, duration, depth, out):
    """out[0:2] += duration x sum of the forces handed to the band bodies / depth [N s/m]
    (the impulse YADE applies: the permanent force held over the interval)."""
    for k in range(m_band):
        out[0] += duration * fmean[k, 0] / depth
        out[1] += duration * fmean[k, 1] / depth
