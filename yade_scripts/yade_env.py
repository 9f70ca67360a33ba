"""Load Debian's YADE 2023.02a in *module mode*.

Module mode opens no network server (the `yade` launcher opens an unauthenticated XMLRPC server
and a cookie-guarded console on all interfaces). Rules that do not need YADE never import this.

Order matters: PyPI ``vtk`` must be imported before YADE's libraries (YADE links Debian's VTK 9.1
with RTLD_GLOBAL), so ``import_yade`` imports it first when it is installed.
"""

from __future__ import annotations

import os
import sys

YADE_PY = "/usr/lib/x86_64-linux-gnu/yade-double/py"


def import_yade(threads: int | None = None, pypi_vtk: bool = True):
    """Import and return the ``yade`` package; ``threads`` sets OpenMP threads (before import).

    ``pypi_vtk=False`` keeps PyPI vtk out of the process: needed when YADE's own VTKRecorder
    writes files (with both VTKs loaded, VTKRecorder segfaulted at its first write, measured).

    OMP_WAIT_POLICY=PASSIVE is set because busy-waiting OpenMP threads made 2-thread runs 3-5x
    slower on these shared 2-core machines (../shared/docs/esys-to-yade.md).
    """
    if "yade" in sys.modules:
        return sys.modules["yade"]
    if threads is not None:
        os.environ["OMP_NUM_THREADS"] = str(int(threads))
    os.environ.setdefault("OMP_WAIT_POLICY", "PASSIVE")
    if pypi_vtk:
        try:  # PyPI vtk before YADE's Debian VTK, or the process crashes later
            import vtk  # noqa: F401
        except ImportError:
            pass
    if not os.path.isdir(YADE_PY):
        raise ImportError(
            f"{YADE_PY} missing: install Debian's YADE with 'apt-get install -y yade'"
        )
    if YADE_PY not in sys.path:
        sys.path.insert(1, YADE_PY)
    import yade  # noqa: E402
    import yade.config  # noqa: F401

    yade.version = yade.config.version
    return yade
