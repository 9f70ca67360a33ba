"""ESyS-Particle's failure criterion of its rotational bonds (``CRotBondedInteraction::broken``,
the "direct Mohr-Coulomb" branch, ESyS-Particle 2.3.5), in numba, without YADE.

Per bond, with F_n the normal force (tension positive), F_s = |shear force|, M_b = |bending
moment| and M_t = |twisting moment| (zero in 2D: rotations about in-plane axes are blocked), and
the bond's strengths F_n,max, F_s,max, M_b,max, M_t,max::

    N = F_n / F_n,max + M_b / M_b,max        S = F_s / F_s,max + M_t / M_t,max
    broken  <=>  N > truncated  or  S > 1 - N          (truncated = 1, ESyS's default)

ESyS's ``beta1``/``beta2`` weights of the moment terms are 1 in the thesis's use (the default
of ``BrittleBeamPrms``). With S >= 0 and truncated = 1 the two conditions reduce to N + S > 1,
so the utilisation ``N + S`` (:func:`esys_utilisation`, >= 1 means broken at the next check
after it exceeds 1) is the one number the tests compare. Bending always weakens a bond: M_b
enters with its magnitude, also under compression (F_n < 0). A bond with a zero strength is
broken (ESyS divides by it; YADE's own law breaks a zero-adhesion bond at once as well).

Arrays in, indices out: :func:`esys_failing` (the API path of the recorder); the raw-memory
scan of :mod:`yade_scripts.raw_bonds` calls :func:`esys_breaks` per bond from its own kernel.
"""

from __future__ import annotations

import numpy as np
from numba import njit

TRUNCATED = 1.0


@njit(cache=True)
def esys_utilisation(fn_t, fs, mb, fn_max, fs_max, mb_max):
    """max(N / truncated, N + S) (twist zero): a bond breaks when this exceeds 1."""
    if not (fn_max > 0.0 and fs_max > 0.0 and mb_max > 0.0):
        return np.inf
    n = fn_t / fn_max + mb / mb_max
    s = fs / fs_max
    return max(n / TRUNCATED, n + s)


@njit(cache=True)
def esys_breaks(fn_t, fs, mb, fn_max, fs_max, mb_max):
    """ESyS's test, written as in its source: N > truncated or S > 1 - N (twist zero)."""
    if not (fn_max > 0.0 and fs_max > 0.0 and mb_max > 0.0):
        return True
    n = fn_t / fn_max + mb / mb_max
    s = fs / fs_max
    return n > TRUNCATED or s > 1.0 - n


@njit(cache=True)
def esys_failing(fn_t, fs, mb, fn_max, fs_max, mb_max, out):
    """Indices k where :func:`esys_breaks` holds, written to ``out[:m]``; returns m. NaN loads
    (a bond not read) never break."""
    m = 0
    for k in range(fn_t.shape[0]):
        if np.isnan(fn_t[k]) or np.isnan(fs[k]) or np.isnan(mb[k]):
            continue
        if esys_breaks(fn_t[k], fs[k], mb[k], fn_max[k], fs_max[k], mb_max[k]):
            out[m] = k
            m += 1
    return m


def utilisation(fn_t, fs, mb, fn_max, fs_max, mb_max) -> np.ndarray:
    """:func:`esys_utilisation` over arrays (NumPy; for tests and reports)."""
    fn_t, fs, mb, fn_max, fs_max, mb_max = np.broadcast_arrays(
        *(np.asarray(v, float) for v in (fn_t, fs, mb, fn_max, fs_max, mb_max)))
    with np.errstate(divide="ignore", invalid="ignore"):
        n = fn_t / fn_max + mb / mb_max
        u = np.maximum(n / TRUNCATED, n + fs / fs_max)
    strong = (fn_max > 0) & (fs_max > 0) & (mb_max > 0)
    return np.where(strong, u, np.inf)
