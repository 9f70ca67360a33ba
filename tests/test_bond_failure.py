"""ESyS's bond failure criterion (dem_kernels.bond_failure) and the esys_thesis bond constants
(yade_scripts.bonds), without YADE, against hand values (docs/esys_brittle_beam.md, section 7)."""

from __future__ import annotations

import math

import numpy as np
import pytest

from dem_kernels.bond_failure import esys_breaks, esys_failing, esys_utilisation, utilisation
from yade_scripts.bonds import esys_bending_strength, esys_thesis_constants

E, NU, C, TPHI = 1.0, 0.3, 0.01, 0.6


def test_thesis_order_constants_match_the_worked_table():
    """Section 7: r1 = r2 = 0.5 (d0 = 1) and r1 = 0.2, r2 = 1.0 (d0 = 1.2); YADE's kr is
    ESyS's kb / 2."""
    for d0, kr, ks, kb, fn, fs, mb in ((1.0, 0.785398, 0.302076, 0.0490874, 0.0130900,
                                        0.00785398, 0.00163625),
                                       (1.2, 0.942478, 0.362491, 0.0848230, 0.0188496,
                                        0.0113097, 0.00282743)):
        c = esys_thesis_constants(d0, E, NU, C, TPHI)
        got = (c["kn"], c["ks"], 2 * c["kr"], c["fn_max"], c["fs_max"], c["mb_max"])
        assert got == pytest.approx((kr, ks, kb, fn, fs, mb), rel=5e-6)  # 6 digits
        # the strengths a YADE bond keeps give back M_b,max (no d0 stored)
        assert esys_bending_strength(c["fn_max"], c["kn"], c["kr"]) == pytest.approx(
            c["mb_max"], rel=1e-12)
    # vectorised over bonds
    c = esys_thesis_constants(np.array([0.4, 1.0, 2.0]), E, NU, C, TPHI)
    assert c["kn"] == pytest.approx(math.pi * np.array([0.4, 1.0, 2.0]) / 4)


def test_criterion_pure_and_combined_loads():
    fn, fs, mb = 0.0130900, 0.00785398, 0.00163625
    for load, args in (("tension", (1, 0, 0)), ("shear", (0, 1, 0)), ("bending", (0, 0, 1))):
        lo = [0.999 * a for a in args]
        hi = [1.001 * a for a in args]
        assert not esys_breaks(lo[0] * fn, lo[1] * fs, lo[2] * mb, fn, fs, mb), load
        assert esys_breaks(hi[0] * fn, hi[1] * fs, hi[2] * mb, fn, fs, mb), load
    # N = 0.5 + 0.4 and S = 0.2 -> N + S = 1.1: broken (S > 1 - N), though N < 1
    assert esys_breaks(0.5 * fn, 0.2 * fs, 0.4 * mb, fn, fs, mb)
    assert esys_utilisation(0.5 * fn, 0.2 * fs, 0.4 * mb, fn, fs, mb) == pytest.approx(1.1)
    # compression strengthens shear (Fs_max (1 + 0.5)), bending weakens it again
    assert not esys_breaks(-0.5 * fn, 1.4 * fs, 0.0, fn, fs, mb)
    assert esys_breaks(-0.5 * fn, 1.4 * fs, 0.2 * mb, fn, fs, mb)
    # a pure moment breaks a compressed bond too, at Mb_max (1 + |Fn| / Fn_max)
    assert not esys_breaks(-0.5 * fn, 0.0, 1.49 * mb, fn, fs, mb)
    assert esys_breaks(-0.5 * fn, 0.0, 1.51 * mb, fn, fs, mb)
    # a bond without strength is broken
    assert esys_breaks(0.0, 0.0, 0.0, 0.0, fs, mb)


def test_failing_kernel_matches_the_scalar_test():
    rng = np.random.default_rng(3)
    n = 5000
    fn_max, fs_max, mb_max = (rng.uniform(0.5, 2.0, n) for _ in range(3))
    fn_t = rng.uniform(-1.5, 1.2, n) * fn_max
    fs, mb = rng.uniform(0, 1.2, n) * fs_max, rng.uniform(0, 1.2, n) * mb_max
    fn_t[:10] = np.nan  # a bond not read never breaks
    out = np.empty(n, np.int64)
    m = esys_failing(fn_t, fs, mb, fn_max, fs_max, mb_max, out)
    expect = [k for k in range(n) if not np.isnan(fn_t[k])
              and esys_breaks(fn_t[k], fs[k], mb[k], fn_max[k], fs_max[k], mb_max[k])]
    assert out[:m].tolist() == expect and 0 < m < n
    u = utilisation(fn_t, fs, mb, fn_max, fs_max, mb_max)
    assert np.array_equal(np.flatnonzero(u[10:] > 1) + 10, np.array(expect))
