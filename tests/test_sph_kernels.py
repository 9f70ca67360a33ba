"""Kernel normalisation (to 1e-6), gradient antisymmetry and consistency of the numba paths."""

import math

import numpy as np
import pytest
from scipy import integrate

from sph_plugin import kernels

KERNELS = ["quintic", "cubic", "wendland_c2"]


def _radial_integral(kernel, dim, h):
    support = kernels.support_radius(kernel, h)
    jac = {1: lambda r: 2.0, 2: lambda r: 2.0 * math.pi * r, 3: lambda r: 4.0 * math.pi * r * r}
    total = 0.0
    edges = np.arange(0.0, support + 1e-12, h)
    for a, b in zip(edges[:-1], edges[1:], strict=True):
        val, _ = integrate.quad(
            lambda r: float(kernels.w(kernel, r, h, dim)) * jac[dim](r), a, b,
            epsabs=1e-14, epsrel=1e-13,
        )
        total += val
    return total


@pytest.mark.parametrize("kernel", KERNELS)
@pytest.mark.parametrize("dim", [1, 2, 3])
@pytest.mark.parametrize("h", [1.0, 2.5e-5])
def test_kernel_normalised_to_1e6(kernel, dim, h):
    assert abs(_radial_integral(kernel, dim, h) - 1.0) < 1e-6


def test_quintic_matches_thesis_formula():
    # digest section 2 / thesis eq. 6-1: W = 7/(478 pi h^2) [(3-R)^5 - 6(2-R)^5 + 15(1-R)^5]
    h = 0.3
    for r_over_h in [0.0, 0.4, 1.0, 1.7, 2.2, 2.99, 3.0, 3.5]:
        big_r = r_over_h
        expect = (
            max(3 - big_r, 0) ** 5 - 6 * max(2 - big_r, 0) ** 5 + 15 * max(1 - big_r, 0) ** 5
        ) * 7 / (478 * math.pi * h**2)
        assert float(kernels.w("quintic", big_r * h, h, 2)) == pytest.approx(expect, rel=1e-12,
                                                                             abs=1e-14)


@pytest.mark.parametrize("kernel", KERNELS)
@pytest.mark.parametrize("dim", [1, 2, 3])
def test_gradient_antisymmetric_and_equal_to_finite_difference(kernel, dim):
    rng = np.random.default_rng(1)
    h = 0.7
    support = kernels.support_radius(kernel, h)
    dx = rng.uniform(-support, support, size=(200, dim))
    g = kernels.grad_w(kernel, dx, h)
    g_minus = kernels.grad_w(kernel, -dx, h)
    assert np.array_equal(g, -g_minus)  # exactly antisymmetric
    # finite differences of W along each axis
    eps = 1e-6 * h
    for d in range(dim):
        e = np.zeros(dim)
        e[d] = eps
        wp = kernels.w(kernel, np.linalg.norm(dx + e, axis=1), h, dim)
        wm = kernels.w(kernel, np.linalg.norm(dx - e, axis=1), h, dim)
        fd = (wp - wm) / (2 * eps)
        scale = np.abs(kernels.dwdr(kernel, np.linspace(0, support, 500), h, dim)).max()
        assert np.abs(g[:, d] - fd).max() < 1e-6 * scale


@pytest.mark.parametrize("kernel", KERNELS)
def test_gradient_finite_at_origin_and_zero_beyond_support(kernel):
    h = 1.0
    assert np.all(kernels.grad_w(kernel, np.zeros((1, 2)), h) == 0.0)
    support = kernels.support_radius(kernel, h)
    assert float(kernels.w(kernel, support, h, 2)) == 0.0
    assert float(kernels.w(kernel, 1.01 * support, h, 2)) == 0.0
    assert np.all(kernels.grad_w(kernel, np.array([[support, 0.0]]), h) == 0.0)


@pytest.mark.parametrize("kernel", KERNELS)
def test_lattice_sum_close_to_one(kernel):
    # discrete normalisation on the lattices the solver uses (h = dx quintic, 1.5 dx others);
    # measured: quintic 1 + 4e-5, cubic and Wendland C2 1 + 5e-3 (a property of the kernels)
    h_factor = 1.0 if kernel == "quintic" else 1.5
    dx = 1.0
    n = np.arange(-6, 7)
    pts = np.array([(a, b) for a in n for b in n], dtype=float) * dx
    total = float(np.sum(kernels.w(kernel, np.linalg.norm(pts, axis=1), h_factor * dx, 2)))
    assert abs(total * dx * dx - 1.0) < (1e-4 if kernel == "quintic" else 1e-2)
