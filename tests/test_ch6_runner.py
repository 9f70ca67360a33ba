"""The ch. 6.3 coupled pure-shear scene through the one runner (scenes/run_scene.py) at
smoke size: run directory contract, stepper checkpoints (npz next to the YADE checkpoint),
refusal up front, the measured viscosity, and that DEM-only scenes load no SPH code."""

from __future__ import annotations

import json
import subprocess
import sys
import time

import pandas as pd
import pytest
from conftest import PY, ROOT, run_env

from analysis.pure_shear import run_summary
from scenes.ch6_3 import sph_pure_shear_plan
from workflow import specs

pytestmark = pytest.mark.yade


def smoke_spec(variant="mu1000_s100", **over) -> dict:
    config = specs.load_config()
    spec = specs.resolve(config, "ch6_pure_shear", variant, "smoke")
    for k, v in over.items():
        blk, key = k.split(".")
        spec[blk][key] = v
    spec["run"]["steps"] = sph_pure_shear_plan(spec)["steps"]
    return spec


def run(spec, out):
    out.mkdir(parents=True, exist_ok=True)
    (out / "spec.json").write_text(json.dumps(spec))
    return subprocess.run([PY, str(ROOT / "scenes/run_scene.py"), "--spec",
                           str(out / "spec.json"), "--out", str(out)], cwd=ROOT, env=run_env(),
                          capture_output=True, text=True, timeout=300)


def measured_viscosity(spec, out):
    """mu = (measured sigma_yy - sigma_xx at the walls) / (2 d(eps_xx - eps_yy)/dt), Pa s."""
    ts = pd.read_csv(out / "timeseries.csv")
    s = run_summary(ts, spec["block"]["width"] / spec["block"]["nx"])
    assert s["rate_r2"] > 0.99  # steady, linear strain after the compaction phase
    return s["sigma_diff_measured"] / (2.0 * s["rate"]), s


def test_coupled_scene_runs_and_measures_viscosity(tmp_path):
    spec = smoke_spec()
    assert spec["fluid"]["viscosity_model"] == "full"
    r = run(spec, tmp_path / "a")
    assert r.returncode == 0, r.stdout[-2000:] + r.stderr[-2000:]
    meta = json.loads((tmp_path / "a" / "meta.json").read_text())
    assert meta["status"] == "completed" and meta["steps"] == spec["run"]["steps"]
    assert meta["dt"] == pytest.approx(meta["sph_plan"]["dt"])
    assert meta["sph_plan"]["dt_criterion"] == "viscous"
    assert meta["particles_sph"] == 8 * 9 and meta["coupled_bodies"] > 0
    assert set(meta["cost_ms"]) == {"band", "exchange", "sph", "handback", "yade"}
    mu_full, s = measured_viscosity(spec, tmp_path / "a")
    # the side walls hold the requested differential stress (measured 99.9 of 100 Pa)
    assert s["sigma_diff_measured"] == pytest.approx(spec["loading"]["differential_stress"],
                                                     rel=0.03)
    # 8 x 9 particles at the smoke preset's block Reynolds number 0.04 (quick: 0.01) is a
    # coarse, partly inertial measurement: 1.14 measured here; the convergence benchmark at
    # Re 0.01 (docs/results/coupling.csv) gives 5.9 / 2.0 / 1.2 % at 10 / 20 / 30 across. The
    # 5 % target itself is checked on the quick grid (1.017..1.020, docs/results/).
    assert abs(mu_full / spec["fluid"]["viscosity"] - 1.0) < 0.2, mu_full

    # Morris's Laplacian form transmits mu dv_n/dn at a traction boundary, half the Newtonian
    # 2 mu D_nn (derivation in sph_plugin/equations.py): the same scene measures half the
    # viscosity (0.465 measured at this size; exactly 0.5 for a linear field)
    morris = smoke_spec(**{"fluid.viscosity_model": "morris"})
    r = run(morris, tmp_path / "m")
    assert r.returncode == 0, r.stdout[-2000:] + r.stderr[-2000:]
    mu_morris, _ = measured_viscosity(morris, tmp_path / "m")
    assert mu_morris / mu_full == pytest.approx(0.5, abs=0.1)


def test_stepper_checkpoints_and_resume(tmp_path):
    """A run killed after a checkpoint (YADE file + sidecar + the stepper's npz) resumes to the
    same time series as the uninterrupted run, with or without checkpoints (bit-identical)."""
    spec = smoke_spec(**{"run.checkpoint_every": 100})
    r = run(spec, tmp_path / "c")
    assert r.returncode == 0, r.stdout[-2000:] + r.stderr[-2000:]
    a = pd.read_csv(tmp_path / "c" / "timeseries.csv")
    plain = run(smoke_spec(), tmp_path / "p")
    assert plain.returncode == 0
    b = pd.read_csv(tmp_path / "p" / "timeseries.csv")
    # the reload at each checkpoint does not change the arithmetic: the stepper restores the
    # band, the virtual particles keep the lattice volume, and the neighbour rows are sorted by
    # index, so sums run in the same order (before: wall forces 1.2 % off from the virtual
    # volume taken from the reloaded fluid density; without the sorted rows: 5e-15)
    pd.testing.assert_frame_equal(a, b, check_exact=True)
    out = tmp_path / "k"
    out.mkdir()
    (out / "spec.json").write_text(json.dumps(spec))
    proc = subprocess.Popen([PY, str(ROOT / "scenes/run_scene.py"), "--spec",
                             str(out / "spec.json"), "--out", str(out)], cwd=ROOT, env=run_env(),
                            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    side = out / "work" / "checkpoints" / "ckpt_000000200.json"
    t0 = time.time()
    while not side.exists() and proc.poll() is None and time.time() - t0 < 120:
        time.sleep(0.005)
    proc.kill()
    proc.wait()
    killed = not (out / "meta.json").exists()
    r = run(spec, out)
    assert r.returncode == 0
    if killed:
        assert "resuming from" in r.stdout
    pd.testing.assert_frame_equal(pd.read_csv(out / "timeseries.csv"), a, check_exact=True)


def test_refused_up_front_with_estimated_steps(tmp_path):
    spec = smoke_spec()
    spec["fluid"].pop("reynolds")
    spec["fluid"]["density"] = 1000.0  # the thesis's density: no scaling
    spec["run"]["max_steps"] = 20000
    spec["run"]["steps"] = sph_pure_shear_plan(spec)["steps"]
    r = run(spec, tmp_path / "r")
    assert r.returncode == 2, r.stdout[-2000:]
    cause = json.loads((tmp_path / "r" / "FAILED.json").read_text())["cause"]
    assert "refused" in cause and "steps" in cause and "viscous" in cause


def test_dem_only_scene_loads_no_sph_code():
    code = (f"import sys; sys.path.insert(0, {str(ROOT)!r}); from scenes.registry import families; "
            "assert 'sph_pure_shear' in families(); "
            "bad = [m for m in sys.modules if m.startswith('sph_plugin')]; "
            "assert not bad, bad; print('ok')")
    r = subprocess.run([sys.executable, "-c", code], cwd=ROOT, env=run_env(),
                       capture_output=True, text=True, timeout=120)
    assert r.returncode == 0 and "ok" in r.stdout, r.stderr[-2000:]
