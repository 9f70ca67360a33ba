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


ESYS_KINDS = ("tension", "shear", "bending", "tension_bending", "compressed_shear_bending")


@pytest.fixture(scope="module")
def esys_pair():
    return run_case("esys_pair")


def _esys_rows(o):
    """Columns of case_esys_pair's rows, as arrays."""
    rows = np.array([[float(x) for x in row] for row in o["rows"]])
    names = ("step", "d", "alpha", "ta", "tb", "fn", "fs_start", "mb", "api_fn", "api_fs",
             "api_mb", "intact", "fs")
    return {n: rows[:, j] for j, n in enumerate(names)}


@pytest.mark.yade
@pytest.mark.parametrize("kind", ESYS_KINDS)
@pytest.mark.parametrize("path", ("raw", "api"))
def test_esys_thesis_bond_breaks_where_the_criterion_says(esys_pair, kind, path):
    """Two bonded discs (r = 0.5, d0 = 1, E = 1, nu = 0.3, C = 0.01, tan phi = 0.6) with
    material.bond_model esys_thesis, driven kinematically to failure, through the recorder as
    the runner uses it, with raw memory reads (raw) and on the API path (api).
    - the bond's constants are ESyS's thesis-order ones by hand: kn = pi E d0 / 4 = 0.785398,
      ks = pi G d0 / 4, kr = kb / 2 = pi E d0^3 / 128, Fn_max = pi C d0^2 / (4 tan phi),
      Fs_max = pi C d0^2 / 4, rest length r1 + r2 (unp = 0);
    - YADE's loads on every intact step equal ESyS's formulas for the same kinematics (normal
      force and bending moment from the step's start, rel. 1e-9; YADE's incremental shear force
      holds the step's own displacement: compared with the angles after the step, rel. 1e-3);
    - utilisation u = Fn/Fn_max + Mb/Mb_max + Fs/Fs_max (ESyS's criterion, Mb_max =
      pi C d0^3 / (32 tan phi)): the last intact step has u < 1, the breaking step u >= 1, and
      the bond breaks at the first step with u >= 1 (never earlier, never later);
    - the load at break is the hand strength to within one step's load increment: pure
      tension at Fn_max, pure shear at Fs_max, pure bending at Mb_max (ours: YADE never breaks
      on a moment), tension + bending at N = Fn/Fn_max + Mb/Mb_max = 1 with each half,
      compressed (Fn = -Fn_max / 2) + sheared + bent where S = 1 - N, below the shear strength
      Fs_max (1 - Fn/Fn_max) it would have without bending (bending weakens under compression
      too);
    - one event at the break step; tension and shear breaks are YADE's own (the same
      criterion without the moment), those with bending the recorder's check."""
    o = esys_pair[f"{kind}_{path}"]
    h = o["hand"]
    assert o["reason"] == ("raw" if path == "raw" else "disabled")
    assert o["esys"] and o["n_set"] == 1
    e, nu, c, tphi, d0 = 1.0, 0.3, 0.01, 0.6, 1.0
    g = e / (2 * (1 + nu))
    by_hand = {"kn": math.pi * e * d0 / 4, "ks": math.pi * g * d0 / 4,
               "kr": math.pi * e * d0**3 / 128, "ktw": math.pi * g * d0**3 / 32,
               "normalAdhesion": math.pi * c * d0**2 / (4 * tphi),
               "shearAdhesion": math.pi * c * d0**2 / 4, "unp": 0.0}
    assert o["phys"] == pytest.approx(by_hand, rel=1e-12)
    assert o["phys"]["kn"] == pytest.approx(0.785398, abs=1e-6)  # ESyS measured 0.7856
    fn_max, fs_max = by_hand["normalAdhesion"], by_hand["shearAdhesion"]
    mb_max = math.pi * c * d0**3 / (32 * tphi)
    assert h["mb_max"] == pytest.approx(mb_max, rel=1e-12)
    r = _esys_rows(o)
    intact = r["intact"] == 1
    k = int(np.flatnonzero(~intact)[0])  # the breaking step's row
    assert intact[:k].all() and k == len(intact) - 1
    ok = intact
    for hand, api in (("fn", "api_fn"), ("mb", "api_mb")):
        assert np.allclose(r[api][ok], r[hand][ok], rtol=1e-9, atol=1e-15), hand
    assert np.allclose(r["api_fs"][ok], r["fs"][ok], rtol=1e-3, atol=1e-12)
    u = r["fn"] / fn_max + r["mb"] / mb_max + r["fs"] / fs_max
    assert u[k - 1] < 1.0 <= u[k]
    assert int(np.flatnonzero(u >= 1.0)[0]) == k  # exactly where the criterion says
    (ev,) = o["events"]
    assert int(ev[0]) == int(r["step"][k])
    v_t, w_b, w_o = o["rates"]
    dt = o["dt"]
    if kind == "tension":
        assert fn_max <= r["fn"][k] < fn_max + h["kn"] * v_t * dt
        assert ev[7] == "tensile" and o["esys_breaks"] == 0
    elif kind == "shear":
        assert fs_max <= r["fs"][k] < fs_max + h["ks"] * d0 * w_o * dt * 1.001
        assert abs(r["fn"][k]) / fn_max < 1e-4 and o["esys_breaks"] == 0
    elif kind == "bending":
        assert mb_max <= r["mb"][k] < mb_max + h["kr"] * w_b * dt
        assert r["fs"][k] / fs_max < 1e-12 and o["esys_breaks"] == 1
    elif kind == "tension_bending":
        n = r["fn"][k] / fn_max + r["mb"][k] / mb_max
        assert 1.0 <= n < 1.0 + 1e-3 and 0.45 < r["fn"][k] / fn_max < 0.55
        assert r["fn"][k] < fn_max and r["mb"][k] < mb_max and o["esys_breaks"] == 1
    else:
        n = r["fn"][k] / fn_max + r["mb"][k] / mb_max
        s = r["fs"][k] / fs_max
        # held compressed (the orbit's chords let d creep out by ~1e-8)
        assert r["fn"][k] == pytest.approx(-0.5 * fn_max, rel=1e-4)
        assert s >= 1 - n and r["fs"][k - 1] / fs_max < 1 - (
            r["fn"][k - 1] / fn_max + r["mb"][k - 1] / mb_max)  # the S > 1 - N branch
        assert r["mb"][k] / mb_max > 0.5  # with the bending moment a large share
        assert r["fs"][k] < fs_max * (1 - r["fn"][k] / fn_max)  # weaker than without bending
        assert ev[7] == "shear" and o["esys_breaks"] == 1


@pytest.mark.yade
def test_esys_thesis_raw_and_api_paths_agree(esys_pair):
    """Both reading paths break every two-disc bond at the same step."""
    for kind in ESYS_KINDS:
        raw, api = esys_pair[f"{kind}_raw"], esys_pair[f"{kind}_api"]
        assert raw["events"] == api["events"], kind


@pytest.mark.yade
def test_esys_break_is_yades_own_breaking_state():
    """Breaking a bond (bonds.set_breaking_state) changes what YADE 2023.02a's own shear break
    changes, and nothing else: cohesionBroken true, normal and shear adhesion zero (unp,
    stiffnesses and the bending moment stay; the forces the law caps itself in its breaking
    step). After it a compressed pair is a Cundall-Strack contact sliding at Fs = 0.6 Fn and a
    pair in tension is erased at the next step."""
    r = run_case("esys_break_state")
    assert r["yade_changed"] == ["cohesionBroken", "normalAdhesion", "shearAdhesion"]
    assert r["ours_changed"] == r["yade_changed"] and r["ours_after"] == r["yade_after"]
    assert r["yade_after"] == {"cohesionBroken": True, "normalAdhesion": 0.0,
                               "shearAdhesion": 0.0}
    assert r["yade_moment_kept"]
    assert r["slide_real"] and r["slide_ratio"] == pytest.approx(0.6, rel=1e-9)
    assert r["tension_fn"] > 0 and not r["tension_real_after"]
