"""Numba kernels for rigid boundary groups of coupled DEM particles (ch. 6.3 scene).

A group is a set of YADE bodies that moves with its wall along the wall normal (axis ``axis[g]``,
outward sign ``sign[g]``) while sliding freely along it under the fluid forces. The scene's
stepper (``scenes/ch6_3.PureShearStepper``) calls these once per coupling
interval instead of numpy fancy indexing (which cost ~0.1 ms per step in Python overhead at the
quick resolution, measured, comparable to the whole force hand-back).
"""

from __future__ import annotations

import numba as nb


@nb.njit(cache=True)
def group_normal_forces(fband, m_band, band_group, axis, sign, fn):
    """fn[g] = outward normal force [N] of the fluid on group g: sum over the band bodies of
    group g of sign[g] x fband[k, axis[g]]."""
    for g in range(fn.shape[0]):
        fn[g] = 0.0
    for k in range(m_band):
        g = band_group[k]
        fn[g] += sign[g] * fband[k, axis[g]]


@nb.njit(cache=True)
def assemble_group_forces(fband, m_band, band_rows, gid, axis, sign, mass, u, u_new, dt, F):
    """Forces [N] on all group bodies, F (N_bodies, 3): the fluid force of band body k in row
    band_rows[k] (tangential part kept), and normal to the wall the force that changes the
    body's outward velocity from u[g] to u_new[g] in one YADE step dt [s] (mass [kg]), so that
    each body moves with its wall."""
    n = F.shape[0]
    for r in range(n):
        for d in range(3):
            F[r, d] = 0.0
    for k in range(m_band):
        r = band_rows[k]
        for d in range(3):
            F[r, d] = fband[k, d]
    for r in range(n):
        g = gid[r]
        F[r, axis[g]] = sign[g] * mass * (u_new[g] - u[g]) / dt
