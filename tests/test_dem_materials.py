"""Materials: the quasi-viscous matrix kernel (no YADE) and in YADE (dashpot force, applied force,
momentum, dissipation, cost), and ESyS BrittleBeam bond constants and tensile strength."""

from __future__ import annotations

import json
import math
import subprocess

import numpy as np
import pytest
from conftest import PY, ROOT, run_env

from dem_kernels.viscous import matrix_forces, matrix_forces_reference


def run_case(name: str) -> dict:
    r = subprocess.run([PY, str(ROOT / "tests/dem_cases.py"), name], capture_output=True,
                       text=True, env=run_env(), timeout=300)
    assert r.returncode == 0, r.stdout[-2000:] + r.stderr[-2000:]
    line = [ln for ln in r.stdout.splitlines() if ln.startswith("RESULT ")][-1]
    return json.loads(line[7:])


def test_kernel_matches_reference_and_formula():
    rng = np.random.default_rng(1)
    n = 200
    pos = rng.uniform(0, 8, (n, 2))
    rad = rng.uniform(0.2, 1.0, n)
    vel = rng.normal(0, 1, (n, 2))
    dbl = rng.random(n) < 0.3
    for cutoff, half in ((1.0, False), (1.3, True)):
        out = np.empty((n, 2))
        npairs = matrix_forces(pos, vel, rad, 1.0, 0.1, cutoff, dbl, half, out)
        ref = matrix_forces_reference(pos, vel, rad, 1.0, 0.1, cutoff, dbl, half)
        assert npairs > 0
        assert np.allclose(out, ref, rtol=1e-12, atol=1e-12)
        assert np.allclose(out.sum(axis=0), 0.0, atol=1e-10)  # action = reaction


def test_kernel_two_particles_formula():
    pos = np.array([[0.0, 0.0], [0.9, 0.0]])
    vel = np.array([[0.0, 1.0], [0.0, 0.0]])
    rad = np.array([0.5, 0.5])
    out = np.empty((2, 2))
    matrix_forces(pos, vel, rad, 2.0, 0.1, 1.0, np.zeros(2, bool), False, out)
    # elastic 2/1 * 0.1 pushes 0 to -x; dashpot -0.1 * 1 / 0.9 * (0, 1)
    assert out[0] == pytest.approx([-0.2, -0.1 / 0.9], rel=1e-12)
    # beyond the cutoff nothing; inside cutoff 1.2 only the dashpot
    pos[1, 0] = 1.1
    matrix_forces(pos, vel, rad, 2.0, 0.1, 1.0, np.zeros(2, bool), False, out)
    assert np.all(out == 0)
    matrix_forces(pos, vel, rad, 2.0, 0.1, 1.2, np.zeros(2, bool), False, out)
    assert out[0] == pytest.approx([0.0, -0.1 / 1.1], rel=1e-12)


@pytest.mark.yade
def test_dashpot_force_in_yade():
    r = run_case("dashpot_two")
    assert r["n_yade_interactions"] == 0  # avoidSelfInteractionMask keeps YADE out
    fe = np.array(r["f_expect"])
    assert np.allclose(r["f_hook"][0], fe, rtol=1e-12)
    # the force YADE applied (m dv / dt) equals the requested one
    assert np.allclose(r["f_applied"][0], fe, rtol=1e-9)
    assert np.allclose(r["f_applied"][1], -fe, rtol=1e-9)


@pytest.mark.yade
def test_matrix_cluster_momentum_energy_cost():
    r = run_case("matrix_cluster")
    dp = np.abs(np.array(r["p1"]) - np.array(r["p0"])).max()
    assert dp < 1e-9 * r["momentum_scale"]
    assert r["ke1"] < r["ke0"]  # dissipative: starts without elastic energy
    assert r["n_pairs"] > 0
    print(f"viscous matrix: {r['us_per_disc_step_total']:.2f} us/disc-step "
          f"(hook {r['us_per_disc_step_hook']:.2f}) for {r['n']} discs")


@pytest.mark.yade
def test_brittle_beam_constants_and_tensile_strength():
    r = run_case("brittle_beam")
    assert r["n_set"] == 2
    for c in r["consts"]:
        assert np.allclose(c, r["expect"], rtol=1e-12)
    fn_max = r["expect"][4]  # pi C / tan(phi)
    # the bond breaks within one step of reaching the tensile strength
    step_force = r["expect"][0] * r["v"] * r["dt"]
    assert r["broke_at"] is not None
    assert abs(r["fmax"] - fn_max) <= step_force + 1e-12
    assert math.isclose(r["fmax"], fn_max, rel_tol=2e-3)



@pytest.mark.yade
def test_rolling_resistance_bonds_only_drops_moments_after_break():
    """material.rolling_resistance: rolling without slip gives the elastic bending moment
    kr theta (kr = pi E, theta the relative rotation; the law uses the rotation at the start of
    the last step, so (n-1)/n of it) on an intact bond in both modes; after a shear break with
    the discs still pressed together, all_contacts keeps the moment of the whole rotation since
    the contact formed, bonds_only (ESyS RotFriction-like) none at all."""
    from yade_scripts.engines import moment_law_everywhere

    r = run_case("rolling_resistance")
    n = 100
    one = r["kr_theta"] * (n - 1) / n
    two = r["kr_theta"] * (2 * n - 1) / n
    for mode in ("all_contacts", "bonds_only"):
        d = r[mode]
        assert d["always_use_moment_law"] is (mode == "all_contacts")
        assert math.isclose(abs(d["m_intact"]), one, rel_tol=1e-6), (mode, d)
        assert d["broken"] and d["real"] and d["fn_broken"] > 0, (mode, d)
    assert math.isclose(abs(r["all_contacts"]["m_broken"]), two, rel_tol=1e-6)
    assert abs(r["bonds_only"]["m_broken"]) < 1e-12 * one
    with pytest.raises(ValueError, match="material.rolling_resistance"):
        moment_law_everywhere("some_contacts")


@pytest.mark.yade
def test_eta_roll_limits_the_bond_moment():
    """material.eta_roll: rolling without slip, the bending moment grows by kr d(theta) per step
    and then stays at YADE's plastic limit eta_roll min(r1, r2) |Fn| (the bond stays intact)."""
    r = run_case("eta_roll")
    m = np.array(r["moments"])
    step = r["kr"] * r["dtheta"]
    assert m[0] == pytest.approx(step, rel=1e-6)
    assert m[1] == pytest.approx(2 * step, rel=1e-6)
    limit = r["eta"] * r["r_min"] * r["fn"]
    assert m[-1] == pytest.approx(limit, rel=1e-6)
    assert m.max() <= limit * (1 + 1e-9)
    assert not r["broken"]

@pytest.mark.yade
def test_time_step_above_critical_is_refused(small_packing, tmp_path):
    from conftest import run_scene, small_spec

    spec = small_spec(steps=50, dt_factor=1.0)  # 1.0 x P-wave step ~ 1.9 x the estimate
    r = run_scene(spec, small_packing, tmp_path / "run")
    assert r.returncode == 2, r.stdout[-2000:]
    failed = json.loads((tmp_path / "run" / "FAILED.json").read_text())
    assert "exceeds the critical step" in failed["cause"]
    assert not (tmp_path / "run" / "meta.json").exists()


def test_bond_watch_records_each_break_at_its_step():
    """Recorder.watch (C++ triggers after every step, no backstop scan) writes the break of a
    pulled bond and of a sheared bond at the very step a direct check sees it, with its mode."""
    r = run_case("bond_watch")
    for mode, expect in (("tension", "tensile"), ("shear", "shear")):
        d = r[mode]
        assert d["direct"] is not None, mode
        assert len(d["events"]) == 1, (mode, d)
        step, *_rest, m = d["events"][0].split(",")
        assert int(step) == d["direct"], (mode, d)
        assert m == expect, (mode, d)
