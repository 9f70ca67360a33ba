"""The quasi-viscous matrix stepped outside YADE (issue 15): the numba kernels against the
reference pair law, YADE's Box-Sphere geometry and YADE's leapfrog (no YADE); one pair, one
disc on two walls and a band crossing stepped both ways in YADE (tests/matrix_cases.py: the
YADE-side hook vs the numba stepper, forces and motion to 1e-12); a ch. 7 scene through the
runner both ways (time series, snapshot contract, checkpoint reload); the config key."""

from __future__ import annotations

import copy
import json
import math
import subprocess

import numpy as np
import pandas as pd
import pytest
from conftest import PY, ROOT, run_env

from dem_kernels import matrix_step as ms
from dem_kernels.viscous import MatrixForces, matrix_forces_reference, pair_force
from workflow import specs

TOL = 1e-12  # of each quantity's scale over the run


def _random_discs(n=300, seed=1, box=12.0):
    rng = np.random.default_rng(seed)
    return (rng.uniform(0, box, (n, 2)), rng.normal(0, 1, (n, 2)), rng.uniform(0.2, 1.0, n),
            rng.random(n) < 0.3)


def test_neighbour_list_forces_equal_the_reference_pair_law():
    pos, vel, rad, dbl = _random_discs()
    for cutoff, half, skin in ((1.0, False, 0.1), (1.3, True, 0.0), (0.7, False, 0.5)):
        ref = matrix_forces_reference(pos, vel, rad, 1.0, 0.1, cutoff, dbl, half)
        nl = ms.NeighbourList(len(rad), cells=4, per_disc=1)  # both arrays have to grow
        total = nl.build(pos, rad, cutoff, skin)
        assert total % 2 == 0 and total > 0  # every pair from both ends
        out = np.empty_like(pos)
        ms.pair_forces(pos, vel, rad, dbl, 1.0, 0.1, cutoff, half, nl.start, nl.nbr, out)
        scale = np.abs(ref).max()
        assert np.abs(out - ref).max() < 1e-13 * scale
        hook = np.empty_like(pos)  # the YADE-side hook's kernel: the same law
        MatrixForces(len(rad))(pos, vel, rad, 1.0, 0.1, cutoff, dbl, half, hook)
        assert np.abs(out - hook).max() < 1e-13 * scale
        assert np.abs(out.sum(axis=0)).max() < 1e-12 * np.abs(out).sum()


def test_pair_force_is_exactly_antisymmetric():
    """Newton's third law bit for bit: the force j computes on itself is exactly minus i's."""
    pos, vel, rad, dbl = _random_discs(400, seed=3, box=6.0)
    hits = 0
    for i in range(0, 400, 7):
        for j in range(1, 400, 5):
            a = pair_force(pos[i, 0] - pos[j, 0], pos[i, 1] - pos[j, 1], vel[i, 0] - vel[j, 0],
                           vel[i, 1] - vel[j, 1], rad[i] + rad[j], 1.0, 1.0, 0.1,
                           dbl[i] and dbl[j], False)
            b = pair_force(pos[j, 0] - pos[i, 0], pos[j, 1] - pos[i, 1], vel[j, 0] - vel[i, 0],
                           vel[j, 1] - vel[i, 1], rad[j] + rad[i], 1.0, 1.0, 0.1,
                           dbl[j] and dbl[i], False)
            assert a[2] == b[2] and a[0] == -b[0] and a[1] == -b[1]
            hits += a[2]
    assert hits > 50


def test_box_sphere_geometry():
    ext = np.array([1.0, 2.0, 4.0])
    axis = np.array([0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0])  # box at the origin, not turned
    inside, dist, pen, nx, ny, _ = ms.box_sphere(axis, ext, 1.4, 0.5, 0.0, 0.5)
    assert not inside and dist == pytest.approx(0.4) and pen == pytest.approx(0.1)
    assert (nx, ny) == (1.0, 0.0)
    # corner: the normal points from the corner to the centre
    inside, dist, pen, nx, ny, _ = ms.box_sphere(axis, ext, 1.3, 2.4, 0.0, 0.6)
    assert dist == pytest.approx(0.5) and pen == pytest.approx(0.1)
    assert (nx, ny) == pytest.approx((0.6, 0.8))
    # turned by 30 degrees: the face normal turns with it
    q = math.radians(30.0)
    turned = np.array([0.0, 0.0, 0.0, 0.0, 0.0, math.sin(q / 2), math.cos(q / 2)])
    c = 1.2 * np.array([math.cos(q), math.sin(q)])
    inside, dist, pen, nx, ny, _ = ms.box_sphere(turned, ext, c[0], c[1], 0.0, 0.5)
    assert dist == pytest.approx(0.2) and pen == pytest.approx(0.3)
    assert (nx, ny) == pytest.approx((math.cos(q), math.sin(q)))
    # centre inside: pushed out through the nearest face, depth = distance to it + r
    inside, dist, pen, nx, ny, _ = ms.box_sphere(axis, ext, 0.1, 1.8, 0.0, 0.3)
    assert inside and pen == pytest.approx(0.5) and (nx, ny) == (0.0, 1.0)


def test_leapfrog_is_yades_with_cundall_damping():
    """v += dt a, x += v dt with a = F/m damped by 1 - d sign(a (v + dt a / 2)) per axis."""
    rng = np.random.default_rng(5)
    n = 500
    pos, vel, force = rng.normal(size=(n, 2)), rng.normal(size=(n, 2)), rng.normal(size=(n, 2))
    vel[::3] = -0.5 * force[::3] * 0.1  # signs of v + dt a / 2 against a: both branches
    mass = rng.uniform(0.5, 2.0, n)
    dt, d = 0.1, 0.3
    a = force / mass[:, None]
    a = a * (1.0 - d * np.sign(a * (vel + 0.5 * dt * a)))
    v_ref = vel + dt * a
    x_ref = pos + v_ref * dt
    p, v = pos.copy(), vel.copy()
    disp = ms.leapfrog(p, v, force, mass, n, dt, d, pos.copy(), np.zeros(7))
    assert np.array_equal(v, v_ref) and np.array_equal(p, x_ref)
    assert disp == pytest.approx(np.sqrt(((x_ref - pos) ** 2).sum(axis=1)).max())


def _case(name: str, *args) -> dict:
    r = subprocess.run([PY, str(ROOT / "tests/matrix_cases.py"), name, *map(str, args)],
                       capture_output=True, text=True, env=run_env(), timeout=600)
    assert r.returncode == 0, r.stdout[-2000:] + r.stderr[-2000:]
    return json.loads([ln for ln in r.stdout.splitlines() if ln.startswith("RESULT ")][-1][7:])


def _same(res: dict) -> None:
    for key in ("f_own", "f_band", "f_wall", "state", "wall_state"):
        d = res[key]
        assert d["max_abs_diff"] <= TOL * d["scale"], (key, d)


@pytest.mark.yade
@pytest.mark.parametrize("damping", [0.0, 0.3])
def test_one_pair_same_forces_and_motion_as_the_yade_path(damping):
    res = _case("pair", damping)
    _same(res)
    assert res["f_own"]["scale"] > 0.05 and res["moved"] > 0.5  # the pair pushed apart
    assert res["meta"]["matrix_stepper"]["list_builds"] > 10  # lists rebuilt on the way


@pytest.mark.yade
@pytest.mark.parametrize("damping", [0.0, 0.3])
def test_one_disc_on_walls_same_as_the_yade_path(damping):
    """A turned fixed box and a force-controlled wall: the disc's contact forces and motion,
    each wall's force and the force wall's motion."""
    res = _case("wall", damping)
    _same(res)
    tilted, top = res["wall_contact_steps"]
    assert tilted > 20 and top > 100  # both walls touched for many steps
    assert res["wall_moved"][0] == 0.0 and res["wall_moved"][1] > 0.1


@pytest.mark.yade
@pytest.mark.parametrize("raw", [1, 0])
def test_band_crossing_same_forces_and_motion_as_the_yade_path(raw):
    """Matrix discs (numba) against bonded layer discs (YADE): forces on both sides of the band
    (handed back as kicks in memory, or by setPermF), doubled layer-layer pairs, YADE's bonds,
    every disc's motion."""
    res = _case("band", 0.0, raw)
    _same(res)
    assert res["f_band"]["scale"] > 0.01 and res["f_own"]["scale"] > 0.01
    assert res["bonds"][0] == res["bonds"][1] >= 1
    st = res["meta"]["matrix_stepper"]
    assert (st["exchange"], st["kicked_discs"]) == (("raw", 3) if raw else
                                                    ("disabled (matrix.raw_exchange: false)", 0))


@pytest.mark.yade
def test_velocity_dampings_in_memory_equal_the_bulk_api_and_the_exact_decay():
    """RotationalDamping and LinearDamping scale spins and velocities in the bodies' memory
    (yade_scripts.raw_state): the same doubles as the bulk-API path, to the last bit, and a
    free disc decays as exp(-gamma t) (20 applications of exp(-gamma dt 3), dt 1e-3)."""
    res = _case("damping")
    assert res["paths_raw"] == ["raw", "raw"] and all(p.startswith("api") for p in
                                                     res["paths_api"])
    assert res["max_abs_diff"] == 0.0 and res["scale"] > 1.0
    spin0, vx0, vy0 = res["free_start"][2], *res["free_start"][:2]
    assert res["free_spin"] == pytest.approx(spin0 * math.exp(-2.0 * 1e-3 * 60), rel=1e-12)
    assert res["free_vel"] == pytest.approx([vx0 * math.exp(-1e-3 * 60),
                                             vy0 * math.exp(-1e-3 * 60)], rel=1e-12)


def _smoke_spec(stepper: str, **run) -> dict:
    cfg = specs.load_config()
    sp = specs.resolve(cfg, "ch7_structure", "c0.15_f0.01", "smoke")
    sp["run"].update(steps=400, record_every=50, snapshot_every=200, **run)
    sp["matrix"] = {"stepper": stepper}
    return sp


def _run(spec, tmp_path, name, packing):
    out = tmp_path / name
    out.mkdir()
    (out / "spec.json").write_text(json.dumps(spec))
    r = subprocess.run([PY, str(ROOT / "scenes/run_scene.py"), "--spec", str(out / "spec.json"),
                        "--packing", str(packing), "--out", str(out)], cwd=ROOT,
                       env=run_env(), capture_output=True, text=True, timeout=600)
    assert r.returncode == 0, r.stdout[-3000:] + r.stderr[-3000:]
    return out, json.loads((out / "meta.json").read_text())


@pytest.mark.yade
def test_ch7_scene_numba_stepper_through_the_runner(tmp_path):
    """A ch. 7 smoke scene both ways through the one runner: the same time series (walls,
    kinetic energy, bonds) to round-off, every disc in every snapshot with the same state,
    and a checkpoint (the matrix discs back in YADE for O.save, taken again on reload) that
    changes nothing."""
    sp = _smoke_spec("yade_hook")
    p = sp["packing"]
    packing = tmp_path / "p.npz"
    subprocess.run([PY, str(ROOT / "packing/make_packing.py"), "--width", str(p["width"]),
                    "--height", str(p["height"]), "--r-min", str(p["r_min"]), "--r-max",
                    str(p["r_max"]), "--seed", str(sp["seed"]), "--out", str(packing)],
                   check=True, env=run_env(), capture_output=True, timeout=600)
    hook, _ = _run(sp, tmp_path, "hook", packing)
    numba, meta = _run(_smoke_spec("numba", checkpoint_every=150), tmp_path, "numba", packing)
    ms_meta = meta["matrix_stepper"]
    tags = np.load(sorted((hook / "snapshots").glob("*.npz"))[0])["tag"]
    assert ms_meta["matrix_discs"] == int((tags == 0).sum()) > 300
    assert ms_meta["band_discs"] == int((tags == 1).sum()) > 50 and ms_meta["walls"] == 4
    a, b = pd.read_csv(hook / "timeseries.csv"), pd.read_csv(numba / "timeseries.csv")
    assert list(a.columns) == list(b.columns) and len(a) == len(b) == 9
    for c in a.columns:
        scale = max(np.abs(a[c]).max(), 1e-300)
        assert np.abs(a[c] - b[c]).max() <= 1e-9 * scale, c
    assert a["kinetic_energy"].max() > 0 and (a["n_bonds"] == b["n_bonds"]).all()
    for sa, sb in zip(sorted((hook / "snapshots").glob("snap_*.npz")),
                      sorted((numba / "snapshots").glob("snap_*.npz")), strict=True):
        x, y = np.load(sa), np.load(sb)
        assert np.array_equal(x["ids"], y["ids"]) and np.array_equal(x["tag"], y["tag"])
        assert np.array_equal(x["radius"], y["radius"])
        assert np.abs(x["pos"] - y["pos"]).max() < 1e-9
        assert np.abs(x["vel"] - y["vel"]).max() < 1e-9
    assert meta["critical_dt"] == pytest.approx(
        json.loads((hook / "meta.json").read_text())["critical_dt"], rel=1e-12)


def test_matrix_stepper_key_checked_before_any_run():
    cfg = specs.load_config()
    # ch. 7 steps its matrix in numba (equivalence: docs/results/ch7/matrix_stepper.md); ch. 8
    # takes only ch. 7's material and keeps the YADE-side hook (the code's default)
    assert specs.resolve(cfg, "ch7_elastic", "c0.05.s1", "quick")["matrix"]["stepper"] == "numba"
    assert "matrix" not in specs.resolve(cfg, "ch8_layer", specs.preset_variants(
        cfg, "ch8_layer", "quick")[0], "quick")
    bad = copy.deepcopy(cfg)
    bad["scenes"]["ch7_structure"]["base"]["matrix"] = {"stepper": "gpu"}
    with pytest.raises(specs.ConfigError, match=r"ch7_structure\.base\.matrix\.stepper"):
        specs.validate_config(bad)
    ok = copy.deepcopy(cfg)
    ok["scenes"]["ch7_structure"]["base"]["matrix"] = {"stepper": "numba", "skin": 0.3}
    ok["scenes"]["ch8_layer"]["base"]["matrix"] = {"stepper": "numba"}
    specs.validate_config(ok)
