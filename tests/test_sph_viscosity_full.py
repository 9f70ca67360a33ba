"""The ``viscosity="full"`` form (Morris Laplacian + two-loop transposed gradient) on linear
velocity fields, in Poiseuille start-up and in coupled Couette flow (issue 5, ch. 6.3).

Linear fields: the ch. 6.3 block (triangular lattice, 30 x 35 fluid particles, three layers of
boundary particles on each side that carry the same linear field ``v = A x``, pressure zero).
The SPH force of the fluid on a wall group must equal the Newtonian traction ``-2 mu A_nn L``
(pure shear, ``A`` traceless symmetric) or ``-mu gamma L`` (simple shear). Measured (this
commit): full 0.996 (top) / 0.980 (right) of the pure-shear traction; Morris 0.496 / 0.488
(the factor 1/2 of issue 5's pure-shear runs); both 0.992 in simple shear.
"""

import numpy as np
import pytest

from scenes.ch6_3 import lattice_sites
from sph_plugin.cases import PoiseuilleCase
from sph_plugin.config import Domain, SPHConfig
from sph_plugin.integrator import evaluate_rates
from sph_plugin.state import FLUID, VIRTUAL, ParticleState, make_particles

GROUPS = ("bottom", "top", "left", "right")
MU = 1000.0
RATE = 0.01
TOL_TRACTION = 0.03  # "within a few %"


def _block(visc, A, mu=MU, nx=30, ny=35, bvel="wall", mu_field=None):
    dx = 0.1 / nx
    dy = dx * np.sqrt(3.0) / 2.0
    sites = lattice_sites({"dx": dx, "dy": dy}, nx, ny, 3, 3)
    rho, m = 1000.0, 1000.0 * dx * dy
    parts = [make_particles(sites["fluid"], FLUID, rho, m, mu, v=sites["fluid"] @ A.T)]
    for g in GROUPS:
        parts.append(make_particles(sites[g], VIRTUAL, rho, m, mu, v=sites[g] @ A.T))
    state = ParticleState.concatenate(parts)
    if mu_field is not None:
        state.mu[:] = mu_field(state.x)
    W, H = nx * dx, ny * dy
    cfg = SPHConfig(domain=Domain((-0.6 * W, -0.6 * H), (1.6 * W, 1.6 * H), (False, False)),
                    h=dx, c0=1.0, rho0=rho, viscosity=visc, boundary_velocity=bvel)
    r = evaluate_rates(state, cfg)
    forces, k = {}, len(sites["fluid"])
    for g in GROUPS:
        n = len(sites[g])
        forces[g] = r["force"][k:k + n].sum(axis=0)
        k += n
    return forces, r, W, H, len(sites["fluid"])


def _pure_shear_ratios(visc):
    A = np.array([[RATE, 0.0], [0.0, -RATE]])
    f, r, W, H, nf = _block(visc, A)
    assert np.abs(r["p"]).max() == 0.0  # only viscous forces act
    # force of the fluid on a wall = -(sigma . n_out) L with sigma = 2 mu A
    return {"top": f["top"][1] / (-2 * MU * A[1, 1] * W),
            "bottom": f["bottom"][1] / (2 * MU * A[1, 1] * W),
            "right": f["right"][0] / (-2 * MU * A[0, 0] * H),
            "left": f["left"][0] / (2 * MU * A[0, 0] * H)}, r["acc"][:nf]


def test_full_transmits_newtonian_normal_stress_in_pure_shear():
    ratios, acc = _pure_shear_ratios("full")
    for g, q in ratios.items():
        assert abs(q - 1.0) < TOL_TRACTION, (g, q)
    assert np.abs(acc).max() < 1e-9  # a linear field is force-free inside


def test_morris_transmits_half_the_normal_stress():
    """The diagnosis of issue 5: mu lap v carries mu A_nn, not 2 mu A_nn, at a boundary."""
    ratios, _ = _pure_shear_ratios("morris")
    for g, q in ratios.items():
        assert abs(q - 0.5) < 0.5 * TOL_TRACTION, (g, q)


@pytest.mark.parametrize("visc", ["morris", "full"])
def test_simple_shear_traction(visc):
    A = np.array([[0.0, RATE], [0.0, 0.0]])  # v_x = RATE y
    f, r, W, H, nf = _block(visc, A)
    assert f["top"][0] / (-MU * RATE * W) == pytest.approx(1.0, abs=TOL_TRACTION)
    assert abs(f["top"][1]) < 1e-9 * MU * RATE * W


def test_full_uses_per_particle_viscosity():
    """Viscosity per particle (power-law ready): doubling mu of every particle doubles the
    force; a viscosity varying along x changes the force on the top wall like its mean."""
    A = np.array([[RATE, 0.0], [0.0, -RATE]])
    f1, *_ = _block("full", A)
    f2, *_ = _block("full", A, mu_field=lambda x: np.full(len(x), 2 * MU))
    assert f2["top"][1] == pytest.approx(2 * f1["top"][1], rel=1e-12)
    f3, _, W, _, _ = _block("full", A, mu_field=lambda x: MU * (1.0 + x[:, 0] / 0.1))
    assert f3["top"][1] == pytest.approx(1.5 * f1["top"][1], rel=0.03)


def test_full_allocates_nothing_per_step():
    """The allocation check of tests/test_sph_allocation.py with viscosity='full'."""
    from test_sph_allocation import SCRIPT, run_allocation_script

    script = SCRIPT.replace("PoiseuilleCase(n_across=12)",
                            "PoiseuilleCase(n_across=12, viscosity='full')")
    assert script != SCRIPT
    res = run_allocation_script(script)
    assert res["many"] == res["few"], res


def test_poiseuille_full_within_1_percent():
    """Same case and tolerance as tests/test_sph_poiseuille.py (issue 3: 1 % relative L2).
    Measured: 0.47, 0.38, 0.45, 0.64, 0.85 % (div v = 0: the added term vanishes)."""
    case = PoiseuilleCase(n_across=30, viscosity="full")
    solver = case.make_solver()
    for t in [0.0225, 0.045, 0.1125, 0.225, 1.0]:
        solver.run(t)
        assert case.error(solver) < 0.01, (t, case.error(solver))


@pytest.mark.yade
def test_couette_full_linear_profile():
    """Coupled plane Couette (tests/test_coupling.py, same 2 % tolerance) with ``full``."""
    from test_coupling import run_case

    r = run_case("couette", viscosity="full")
    assert r["max_rel_error"] < 0.02, r
    assert r["max_abs_uy"] < 0.01
