"""SPH-YADE coupling bridge (coupling/bridge.py): Newton's third law, momentum exchange,
piston pressure against the Tait EOS, Couette profile. Each case runs in its own process
(``python -m coupling.cases``) so YADE's global scene stays out of pytest."""

from __future__ import annotations

import json
import subprocess

import pytest
from conftest import PY, ROOT, run_env

pytestmark = pytest.mark.yade


def run_case(name: str, **kw) -> dict:
    args = [PY, "-m", "coupling.cases", name] + [f"{k}={v}" for k, v in kw.items()]
    r = subprocess.run(args, cwd=ROOT, env=run_env(), capture_output=True, text=True,
                       timeout=300)
    assert r.returncode == 0, r.stdout[-2000:] + r.stderr[-2000:]
    line = [s for s in r.stdout.splitlines() if s.startswith("RESULT ")][-1]
    return json.loads(line[7:])


@pytest.mark.parametrize(("coupling", "gravity", "interval", "drag"), [
    ("sph", 0.0, 1, 0.0), ("sph", 1.0, 1, 0.0), ("dem", 0.0, 1, 0.0), ("dem", 1.0, 1, 0.0),
    ("sph", 1.0, 3, 0.0), ("dem", 1.0, 3, 0.0),  # multi-rate: 3 fluid sub-steps per YADE step
    ("dem", 1.0, 1, 0.05),  # DEM-type tangential dashpot (ch. 6.4/6.5 scenes)
])
def test_momentum_exchange_equal_and_opposite(coupling, gravity, interval, drag):
    r = run_case("momentum", coupling=coupling, gravity=gravity, steps=200, interval=interval,
                 drag=drag)
    assert r["band"] == 4 and r["max_coupling_force"] > 0.0 and r["interval"] == interval
    # sum of all pair forces (fluid->solid + solid->fluid + fluid-fluid) vs sum of |forces|,
    # every sub-step
    assert r["max_rel_residual"] < 1e-13
    # per coupling interval: impulse to the solids (k dt x mean force) = minus the impulse the
    # fluid took from them (measured <= 1e-15 relative)
    assert r["max_rel_impulse_imbalance"] < 1e-13
    # fluid + DEM momentum changes only by the external (gravity) impulse
    assert r["rel_momentum_error"] < 1e-12


@pytest.mark.parametrize("bad", [0, -1, 2.5, True, "2"])
def test_coupling_interval_validated(bad):
    from coupling.bridge import check_interval

    with pytest.raises(ValueError, match="coupling interval must be an integer >= 1"):
        check_interval(bad)
    assert check_interval(4) == 4


def test_piston_pressure_matches_tait():
    r = run_case("piston")
    assert r["rel_error"] < 0.02, r
    assert r["p_piston_spread"] < 0.01


@pytest.mark.parametrize("interval", [1, 4])
def test_couette_linear_profile(interval):
    r = run_case("couette", interval=interval)
    assert r["interval"] == interval
    assert r["max_rel_error"] < 0.02, r
    assert r["max_abs_uy"] < 0.01
