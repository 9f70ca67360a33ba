"""The environment recipe: YADE, numba, pandas, pyvista in one process; YADE's own tests pass."""

from __future__ import annotations

import glob
import os
import subprocess

import pytest
from conftest import PY, ROOT, run_env

pytestmark = pytest.mark.yade


def test_check_env_loads_everything_together():
    r = subprocess.run(
        [PY, str(ROOT / "scripts/check_env.py")],
        capture_output=True,
        text=True,
        timeout=120,
        env=run_env(),
    )
    assert r.returncode == 0, r.stdout + r.stderr
    assert "check_env: ok (YADE 2023.02a" in r.stdout


def test_wrong_interpreter_is_refused_with_what_to_run():
    # any Python that is not Debian's python3.11 (e.g. the pyenv one first on PATH here)
    others = [
        p
        for p in glob.glob("/root/.pyenv/versions/*/bin/python3") + ["/usr/local/bin/python3"]
        if os.path.exists(p)
    ]
    if not others:
        pytest.skip("no non-Debian python on this machine")
    r = subprocess.run(
        [others[0], str(ROOT / "scripts/check_env.py")], capture_output=True, text=True, timeout=60
    )
    assert r.returncode != 0
    assert "/usr/bin/python3.11" in r.stderr and "make test" in r.stderr


def test_yade_own_test_suite_passes_in_the_venv(tmp_path):
    r = subprocess.run(
        [PY, "/usr/bin/yade", "-n", "-x", "-j1", "--test"],
        capture_output=True,
        text=True,
        timeout=300,
        cwd=tmp_path,
        env=run_env(),
    )
    out = r.stdout + r.stderr
    assert r.returncode == 0, out[-3000:]
    assert "ALL TESTS PASSED" in out
