"""SPH smoothing kernels W(r, h) with exact normalisation, in 1, 2 or 3 dimensions.

Every kernel is written as ``W(r, h) = sigma_d / h**d * w(q)`` with ``q = r / h``; ``w`` is the
dimensionless shape and ``sigma_d`` the exact normalisation constant so that the integral of W
over space is 1. The gradient is returned as the scalar ``F = (1/r) dW/dr`` [m^-(d+2)], so that
``grad_i W_ij = (x_i - x_j) * F`` without a square root or a division by r in the pair loops.

Kernels (identified by an integer so the numba loops branch instead of being recompiled):

* ``QUINTIC`` - quintic spline of Morris et al. (1997), the thesis kernel (digest 2, eq. 6-1),
  support 3h: ``w = (3-q)^5 - 6(2-q)^5 + 15(1-q)^5`` (each bracket only where positive),
  ``sigma = 1/120, 7/(478 pi), 1/(120 pi)`` in 1D/2D/3D. The thesis (and the digest) quote
  ``3/(359 pi)`` in 3D, which integrates to 1.0028, not 1; the exact value 1/(120 pi) is used
  (checked by quadrature in ``tests/test_sph_kernels.py``).
* ``CUBIC`` - cubic B-spline (Monaghan & Lattanzio 1985), support 2h:
  ``w = 1 - 1.5 q^2 + 0.75 q^3`` (q<1), ``0.25 (2-q)^3`` (1<=q<2),
  ``sigma = 2/3, 10/(7 pi), 1/pi``.
* ``WENDLAND_C2`` - Wendland (1995) C2, support 2h: ``w = (1-q/2)^4 (2q+1)`` in 2D/3D with
  ``sigma = 7/(4 pi), 21/(16 pi)``; in 1D ``w = (1-q/2)^3 (1.5q+1)``, ``sigma = 5/8``.
"""

from __future__ import annotations

import math

import numba as nb
import numpy as np

QUINTIC = 0
CUBIC = 1
WENDLAND_C2 = 2

KERNEL_IDS = {"quintic": QUINTIC, "cubic": CUBIC, "wendland_c2": WENDLAND_C2}

#: support radius in units of h (W = 0 for r >= SUPPORT * h)
SUPPORT = {QUINTIC: 3.0, CUBIC: 2.0, WENDLAND_C2: 2.0}

_SIGMA = {
    QUINTIC: (1.0 / 120.0, 7.0 / (478.0 * math.pi), 1.0 / (120.0 * math.pi)),
    CUBIC: (2.0 / 3.0, 10.0 / (7.0 * math.pi), 1.0 / math.pi),
    WENDLAND_C2: (5.0 / 8.0, 7.0 / (4.0 * math.pi), 21.0 / (16.0 * math.pi)),
}


def kernel_id(name: str | int) -> int:
    """Integer id of a kernel given its name ('quintic', 'cubic', 'wendland_c2') or id."""
    if isinstance(name, int | np.integer):
        if int(name) not in SUPPORT:
            raise ValueError(f"unknown kernel id {name}")
        return int(name)
    try:
        return KERNEL_IDS[name.lower()]
    except KeyError as exc:
        raise ValueError(f"unknown kernel {name!r}; choose one of {sorted(KERNEL_IDS)}") from exc


def support_radius(kernel: str | int, h: float) -> float:
    """Radius [m] beyond which the kernel is zero, for smoothing length h [m]."""
    return SUPPORT[kernel_id(kernel)] * h


def sigma(kernel: str | int, dim: int) -> float:
    """Exact dimensionless normalisation constant sigma_d of the kernel in ``dim`` dimensions."""
    if dim not in (1, 2, 3):
        raise ValueError("dim must be 1, 2 or 3")
    return _SIGMA[kernel_id(kernel)][dim - 1]


@nb.njit(cache=True, inline="always")
def support_q(kid: int) -> float:
    """Support radius in units of h (numba-callable twin of ``SUPPORT``)."""
    if kid == QUINTIC:
        return 3.0
    return 2.0


@nb.njit(cache=True, inline="always")
def shape(kid: int, dim: int, q: float) -> float:
    """Dimensionless kernel shape w(q); multiply by sigma_d / h^d to get W [m^-d]."""
    if kid == QUINTIC:
        if q >= 3.0:
            return 0.0
        a = 3.0 - q
        w = a * a * a * a * a
        if q < 2.0:
            b = 2.0 - q
            w -= 6.0 * b * b * b * b * b
            if q < 1.0:
                c = 1.0 - q
                w += 15.0 * c * c * c * c * c
        return w
    elif kid == CUBIC:
        if q >= 2.0:
            return 0.0
        if q < 1.0:
            return 1.0 - 1.5 * q * q + 0.75 * q * q * q
        b = 2.0 - q
        return 0.25 * b * b * b
    else:  # Wendland C2
        if q >= 2.0:
            return 0.0
        b = 1.0 - 0.5 * q
        if dim == 1:
            return b * b * b * (1.5 * q + 1.0)
        return b * b * b * b * (2.0 * q + 1.0)


@nb.njit(cache=True, inline="always")
def shape_derivative(kid: int, dim: int, q: float) -> float:
    """dw/dq of the dimensionless shape; multiply by sigma_d / h^(d+1) to get dW/dr [m^-(d+1)]."""
    if kid == QUINTIC:
        if q >= 3.0:
            return 0.0
        a = 3.0 - q
        d = a * a * a * a
        if q < 2.0:
            b = 2.0 - q
            d -= 6.0 * b * b * b * b
            if q < 1.0:
                c = 1.0 - q
                d += 15.0 * c * c * c * c
        return -5.0 * d
    elif kid == CUBIC:
        if q >= 2.0:
            return 0.0
        if q < 1.0:
            return -3.0 * q + 2.25 * q * q
        b = 2.0 - q
        return -0.75 * b * b
    else:
        if q >= 2.0:
            return 0.0
        b = 1.0 - 0.5 * q
        if dim == 1:
            return -3.0 * q * b * b
        return -5.0 * q * b * b * b


@nb.njit(cache=True, inline="always")
def shape_derivative_over_q(kid: int, dim: int, q: float) -> float:
    """(1/q) dw/dq, finite at q = 0 for every kernel (used for F = (1/r) dW/dr)."""
    if q < 1e-12:
        # limit q -> 0 is the second derivative w''(0) (dw/dq(0) = 0 for all kernels)
        if kid == QUINTIC:
            # d/dq of -5[(3-q)^4 - 6(2-q)^4 + 15(1-q)^4] at 0 = -5[-108 + 192 - 60] = -120
            return -120.0
        elif kid == CUBIC:
            return -3.0
        else:
            return -3.0 if dim == 1 else -5.0
    return shape_derivative(kid, dim, q) / q


@nb.njit(cache=True, inline="always")
def shape_and_derivative_over_q(kid: int, dim: int, q: float):
    """(w(q), (1/q) dw/dq) together, sharing the powers (the neighbour refresh needs both)."""
    if kid == QUINTIC:
        if q >= 3.0:
            return 0.0, 0.0
        a = 3.0 - q
        a4 = a * a * a * a
        w = a4 * a
        d = a4
        if q < 2.0:
            b = 2.0 - q
            b4 = b * b * b * b
            w -= 6.0 * b4 * b
            d -= 6.0 * b4
            if q < 1.0:
                c = 1.0 - q
                c4 = c * c * c * c
                w += 15.0 * c4 * c
                d += 15.0 * c4
        if q < 1e-12:
            return w, -120.0
        return w, -5.0 * d / q
    return shape(kid, dim, q), shape_derivative_over_q(kid, dim, q)


def w(kernel: str | int, r, h: float, dim: int = 2):
    """Kernel value W(r, h) [m^-dim] for distances r [m] (scalar or array), smoothing length h."""
    kid = kernel_id(kernel)
    q = np.asarray(r, dtype=float) / h
    vals = np.vectorize(lambda qq: shape(kid, dim, float(qq)), otypes=[float])(q)
    return sigma(kid, dim) / h**dim * vals


def dwdr(kernel: str | int, r, h: float, dim: int = 2):
    """Radial derivative dW/dr [m^-(dim+1)] for distances r [m] (scalar or array)."""
    kid = kernel_id(kernel)
    q = np.asarray(r, dtype=float) / h
    vals = np.vectorize(lambda qq: shape_derivative(kid, dim, float(qq)), otypes=[float])(q)
    return sigma(kid, dim) / h ** (dim + 1) * vals


def grad_w(kernel: str | int, dx, h: float):
    """Gradient of W with respect to x_i, for separation vectors dx = x_i - x_j [m], shape (..., d).

    Returns an array of the same shape [m^-(d+1)]; ``grad_w(dx) == -grad_w(-dx)`` exactly.
    """
    dx = np.asarray(dx, dtype=float)
    dim = dx.shape[-1]
    kid = kernel_id(kernel)
    r = np.sqrt(np.sum(dx * dx, axis=-1))
    q = r / h
    f = np.vectorize(lambda qq: shape_derivative_over_q(kid, dim, float(qq)), otypes=[float])(q)
    scale = sigma(kid, dim) / h ** (dim + 2)
    return dx * (scale * f)[..., None]
