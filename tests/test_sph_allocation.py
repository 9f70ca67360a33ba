"""No allocation inside the time-step loop.

The loop runs in numba (``stepper.run_steps``). Numba's runtime counts every allocation when
NUMBA_NRT_STATS=1 (set in a subprocess, it must be set before numba starts): the count for a
call that takes 300 steps must equal the count for one that takes 3 (only the per-call wrapping
of the argument arrays is allocated). Python-side, tracemalloc sees no array-sized allocation.
"""

import json
import os
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]

SCRIPT = r"""
import json, tracemalloc
from numba.core.runtime import rtsys
from sph_plugin.cases import PoiseuilleCase
case = PoiseuilleCase(n_across=12)
s = case.make_solver()
s.run(10 * 2.3e-4)  # warm-up: compile, size the neighbour rows
def allocs_for(n_steps):
    a0 = rtsys.get_allocation_stats().alloc
    s.run(s.time + n_steps * s.last_dt * 0.999999, chunk=10**9)
    return rtsys.get_allocation_stats().alloc - a0
few, many = allocs_for(3), allocs_for(300)
tracemalloc.start()
c0, _ = tracemalloc.get_traced_memory()
s.run(s.time + 300 * s.last_dt, chunk=10**9)
c1, peak = tracemalloc.get_traced_memory()
print(json.dumps(dict(few=few, many=many, py_peak=peak - c0, state_bytes=s.nbytes())))
"""


def run_allocation_script(script: str = SCRIPT) -> dict:
    """Run an allocation-counting script in a fresh process (NUMBA_NRT_STATS on); its JSON."""
    env = dict(os.environ, NUMBA_NRT_STATS="1", PYTHONPATH=str(ROOT))
    env.setdefault("NUMBA_CACHE_DIR", str(ROOT / ".numba_cache"))
    out = subprocess.run([sys.executable, "-c", script], env=env, capture_output=True,
                         text=True, timeout=600, check=True)
    return json.loads(out.stdout.strip().splitlines()[-1])


def test_step_loop_allocates_nothing():
    res = run_allocation_script()
    assert res["many"] == res["few"], res
    assert res["py_peak"] < 16_384 < res["state_bytes"], res
