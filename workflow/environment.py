"""The environment every workflow job inherits, and the one spelling of the venv interpreter."""

from __future__ import annotations

import os
import sys
from pathlib import Path


def setup_environment(root: Path) -> None:
    """The repository on PYTHONPATH, a project numba cache, and passive OpenMP waiting
    (busy-waiting threads made 2-thread runs 3-5x slower on 2-core machines)."""
    env = os.environ
    env["PYTHONPATH"] = os.pathsep.join(p for p in (str(root), env.get("PYTHONPATH", "")) if p)
    env.setdefault("NUMBA_CACHE_DIR", str(Path(root) / ".numba_cache"))
    env["OMP_WAIT_POLICY"] = "PASSIVE"


def venv_python() -> str:
    """The interpreter that runs this workflow, as a name relative to nothing machine-specific
    where possible: ``python3.<minor>`` of the venv if ``sys.prefix`` is the venv on PATH (so a
    tracked shell command does not hold the checkout's absolute path), else ``sys.executable``.
    """
    name = f"python{sys.version_info[0]}.{sys.version_info[1]}"
    versioned = Path(sys.prefix) / "bin" / name
    if not versioned.exists():
        return sys.executable
    on_path = os.environ.get("PATH", "").split(os.pathsep)
    first = next((Path(d) / name for d in on_path if (Path(d) / name).exists()), None)
    if first is not None and first.resolve() == versioned.resolve():
        return name
    return str(versioned)
