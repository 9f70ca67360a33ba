"""Check that YADE (module mode), numba, pandas and pyvista load together in this interpreter.

Exits non-zero with a message that says what to run.
"""

import sys

if sys.version_info[:2] != (3, 11) or sys.base_prefix != "/usr":
    sys.exit(
        f"check_env: this is {sys.executable} (Python {sys.version.split()[0]}, base "
        f"{sys.base_prefix}); YADE needs a venv built from Debian's /usr/bin/python3.11: "
        "run 'rm -rf .venv && make test'"
    )

try:
    import numba
    import pandas  # noqa: F401
    import pyvista  # noqa: F401
    import vtk  # noqa: F401  (PyPI vtk must be loaded before YADE's Debian VTK)
except ImportError as exc:
    sys.exit(f"check_env: {exc}; run 'make test' (or scripts/setup.sh) to install the venv")

sys.path.insert(0, str(__import__("pathlib").Path(__file__).resolve().parents[1]))
try:
    from yade_scripts.yade_env import import_yade

    yade = import_yade()
except Exception as exc:  # noqa: BLE001 - report any failure to load YADE
    sys.exit(f"check_env: cannot import YADE in module mode ({exc}); run 'apt-get install -y yade'")


@numba.njit(cache=False)
def _probe(n):
    s = 0.0
    for i in range(n):
        s += i
    return s


if _probe(10) != 45.0:
    sys.exit("check_env: numba gave a wrong answer inside the YADE process")
py = sys.version.split()[0]
print(f"check_env: ok (YADE {yade.version}, numba {numba.__version__}, python {py})")
