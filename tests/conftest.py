"""Shared fixtures: the repository root, the venv interpreter, a small packing and spec, and the
smoke workflow run once per session (tests/test_workflow.py and tests/test_report.py read it)."""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
PY = sys.executable
sys.path.insert(0, str(ROOT))
sys.path.insert(0, str(ROOT / "workflow"))


def run_env() -> dict:
    env = dict(os.environ)
    env["OMP_NUM_THREADS"] = "1"
    env["OMP_WAIT_POLICY"] = "PASSIVE"
    env.setdefault("NUMBA_CACHE_DIR", str(ROOT / ".numba_cache"))
    return env


def snakemake(*args, cwd=None, timeout=900, snakefile=None):
    """``python -m snakemake -s <Snakefile> *args``, output captured."""
    return subprocess.run([PY, "-m", "snakemake", "-s", str(snakefile or ROOT / "Snakefile"),
                           *args], capture_output=True, text=True, timeout=timeout, cwd=cwd,
                          env=run_env())


@pytest.fixture(scope="session")
def smoke_run(tmp_path_factory):
    """The default workflow (`all`) at preset smoke in a fresh working directory, once per
    session: (directory, completed process)."""
    work = tmp_path_factory.mktemp("smoke_workflow")
    # all at smoke (ch. 8's smoke chain and the speed-accuracy levels included) took ~24 min in
    # stages on a 2-core machine at load 9-12, and the suite's whole CI run (then without them)
    # 12 min: the limit only catches a hang
    r = snakemake("--cores", "2", "--config", "preset=smoke", "--directory", str(work),
                  timeout=2400)
    return work, r


@pytest.fixture(scope="session")
def small_packing(tmp_path_factory) -> Path:
    """A 16 x 32 packing (~300 discs), generated once per session through the CLI."""
    out = tmp_path_factory.mktemp("packing") / "p.npz"
    subprocess.run([PY, str(ROOT / "packing/make_packing.py"), "--width", "16", "--height",
                    "32", "--r-min", "0.2", "--r-max", "1.0", "--seed", "7", "--out", str(out)],
                   check=True, env=run_env(), capture_output=True, timeout=300)
    return out


def small_spec(**run) -> dict:
    """A resolved bonded-compression spec from config.yaml's smoke preset, run keys overridden."""

    from workflow import specs

    cfg = specs.load_config()
    spec = specs.resolve(cfg, "bonded_compression", "c0.01", "smoke")
    spec["packing"].update({"width": 16.0, "height": 32.0})
    spec["run"].update(run)
    return spec


def run_scene(spec: dict, packing: Path, out: Path, wait: bool = True, **kw):
    sp = out.parent / f"{out.name}_spec.json"
    sp.write_text(json.dumps(spec))
    cmd = [PY, str(ROOT / "scenes/run_scene.py"), "--spec", str(sp), "--packing",
           str(packing), "--out", str(out), "--threads", "1"]
    if not wait:
        return subprocess.Popen(cmd, env=run_env(), stdout=subprocess.PIPE,
                                stderr=subprocess.STDOUT, text=True, **kw)
    return subprocess.run(cmd, env=run_env(), capture_output=True, text=True, timeout=600, **kw)
