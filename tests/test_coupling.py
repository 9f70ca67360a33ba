"""SPH-YADE coupling bridge (sph_plugin/coupling.py): Newton's third law, momentum exchange,
piston pressure against the Tait EOS, Couette profile. Each case runs in its own process
(``python -m sph_plugin.coupling_cases``) so YADE's global scene stays out of pytest."""

from __future__ import annotations

import json
import subprocess

import pytest
from conftest import PY, ROOT, run_env

pytestmark = pytest.mark.yade


def run_case(name: str, **kw) -> dict:
    args = [PY, "-m", "sph_plugin.coupling_cases", name] + [f"{k}={v}" for k, v in kw.items()]
    r = subprocess.run(args, cwd=ROOT, env=run_env(), capture_output=True, text=True,
                       timeout=300)
    assert r.returncode == 0, r.stdout[-2000:] + r.stderr[-2000:]
    line = [s for s in r.stdout.splitlines() if s.startswith("RESULT ")][-1]
    return json.loads(line[7:])


@pytest.mark.parametrize("coupling", ["sph", "dem"])
@pytest.mark.parametrize("gravity", [0.0, 1.0])
def test_momentum_exchange_equal_and_opposite(coupling, gravity):
    r = run_case("momentum", coupling=coupling, gravity=gravity, steps=200)
    assert r["band"] == 4 and r["max_coupling_force"] > 0.0
    # sum of all pair forces (fluid->solid + solid->fluid + fluid-fluid) vs sum of |forces|
    assert r["max_rel_residual"] < 1e-13
    # fluid + DEM momentum changes only by the external (gravity) impulse
    assert r["rel_momentum_error"] < 1e-12


def test_piston_pressure_matches_tait():
    r = run_case("piston")
    assert r["rel_error"] < 0.02, r
    assert r["p_piston_spread"] < 0.01


def test_couette_linear_profile():
    r = run_case("couette")
    assert r["max_rel_error"] < 0.02, r
    assert r["max_abs_uy"] < 0.01
