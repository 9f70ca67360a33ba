"""The ch. 6.4/6.5 per-run summaries (analysis.hydrofrac.run_summary, tip_speed;
analysis.sph_boudinage.wall_strains, displacement_x) and claims (analysis.ch6_claims) on
synthetic inputs with known answers (no YADE)."""

from __future__ import annotations

import numpy as np
import pandas as pd
import pytest

from analysis import ch6_claims as cc
from analysis import hydrofrac as hf
from analysis import sph_boudinage as sb
from workflow import claims_ledger

TIP0, XC, WN, DX = 0.0425, 0.025, 0.004, 1e-3
GEOM = {"tip0": TIP0, "xc": XC, "notch_width": WN, "dx": DX}


def straight_crack(n, dy=1e-3, per=100, start=1000):
    return pd.DataFrame({"step": start + per * np.arange(n), "x": XC,
                         "y": TIP0 - dy * np.arange(n)}).assign(id1=0, id2=1, nx=1.0, ny=0.0,
                                                                mode="tensile")


def test_run_summary_of_a_straight_crack_to_the_bottom():
    # 43 breaks 1 mm apart, one every 100 steps from step 1000: the last at y = 0.5 mm
    ev = straight_crack(43)
    dt = 1e-5
    fluid = np.array([(XC + dxx, TIP0 - (k + 0.5) * DX) for dxx in (-1e-3, 0.0, 1e-3)
                      for k in range(20)])
    s, tips = hf.run_summary(ev, GEOM, 5e-4, 1e-3, dt, np.arange(0, 8001, 100), 1000, fluid,
                             6000)
    assert s["n_crack"] == 43 and s["depth_final"] == pytest.approx(0.042)
    # the tip moves 1 mm per 100 steps: 1 m/s at dt = 1e-5 s
    assert s["tip_speed"] == pytest.approx(1e-3 / (100 * dt))
    # within 2 r_max = 2 mm of the bottom: the break at y <= 2 mm, k = 41, step 5100
    assert s["arrival_time"] == pytest.approx(5100 * dt)
    # frames every 1000 steps all advance by 10 mm until the tip stops: one stage
    assert s["n_stages"] == 1
    # at step 6000 the crack is 42 mm long; the fluid 3 mm wide (2 mm + one diameter)
    assert s["crack_length"] == pytest.approx(0.042)
    assert s["crack_opening"] == pytest.approx(3e-3)
    assert s["crack_aspect_ratio"] == pytest.approx(0.042 / 3e-3)
    assert len(tips) == 81 and tips["depth"].is_monotonic_increasing


def test_tip_speed_ignores_the_pause_after_the_crack_stopped():
    tips = pd.DataFrame({"time": [0.0, 1.0, 2.0, 3.0, 4.0], "depth": [0, 0, 0.1, 0.3, 0.3],
                         "n_crack": [0, 1, 2, 3, 3]})
    # first break at t = 1, final depth 0.3 first reached at t = 3
    assert hf.tip_speed(tips) == pytest.approx(0.3 / 2.0)
    assert np.isnan(hf.tip_speed(tips.assign(n_crack=0)))


def test_stages_of_a_crack_that_stops_and_restarts():
    # 10 breaks, a pause of 3000 steps, 10 more: frames every 500 steps see two stages
    ev = pd.concat([straight_crack(10, per=50), straight_crack(10, per=50, start=4500)
                    .assign(y=lambda d: d["y"] - 0.010)])
    s, _ = hf.run_summary(ev, GEOM, 5e-4, 1e-3, 1e-5, np.arange(0, 8001, 100), 500,
                          np.zeros((0, 2)), 8000)
    assert s["n_stages"] == 2
    assert np.isnan(s["arrival_time"])  # the tip stops at 23.5 mm above the bottom


def test_wall_strains_and_displacement():
    ts = pd.DataFrame({"step": [0, 10], "time": [0.0, 1.0], "left_pos": [0.0, -0.1],
                       "right_pos": [1.0, 1.2], "bottom_pos": [0.0, 0.1], "top_pos": [0.5, 0.3]})
    e = sb.wall_strains(ts).iloc[-1]
    assert e["eps_xx"] == pytest.approx(0.3) and e["eps_yy"] == pytest.approx(0.6)
    first = {"ids": np.array([3, 1, 2]), "pos": np.array([[0.0, 0, 0], [1.0, 0, 0],
                                                          [2.0, 0, 0]])}
    snap = {"ids": np.array([2, 3, 1]), "pos": np.array([[2.5, 0, 0], [-1.0, 0, 0],
                                                         [1.0, 5, 0]])}
    assert sb.displacement_x(snap, first).tolist() == pytest.approx([0.5, -1.0, 0.0])


def boudinage_runs(n_blocks, seeds=(1, 2, 3), structure="pinch-and-swell"):
    """Runs with ``n_blocks[mu]`` +- 0.1 x (seed - 2) blocks; lengths 60 mm / n."""
    rows = []
    for mu, n in n_blocks.items():
        for s in seeds:
            nb = n + 0.1 * (s - 2)
            rows.append({"viscosity": mu, "seed": s, "n_blocks": nb,
                         "block_length_mean": 0.06 / nb, "n_gaps_open": 2,
                         "n_gaps_with_fluid": 2, "necked_fraction": 0.1 * n,
                         "structure": structure if mu == max(n_blocks) else "torn"})
    return pd.DataFrame(rows)


def by_id(rows):
    return {r["claim_id"]: r for r in rows}


def test_boudinage_claims_pass_on_a_resolved_trend():
    c = by_id(cc.boudinage_claims(boudinage_runs({0.5: 2, 1: 3, 2: 4, 5: 5, 10: 6})))
    assert set(c) == {"C6.4-cracks-filled", "C6.4-blocks-viscosity", "C6.4-length-viscosity",
                      "C6.4-necks-viscosity", "C6.4-pinch-swell-highest"}
    assert all(r["pass"] for r in c.values())
    assert "every step resolved" in c["C6.4-blocks-viscosity"]["measured"]


def test_claims_of_runs_that_stopped_cannot_pass_and_name_the_stop():
    """The same resolved trend as above, one run kept after a guard stopped it
    (run.keep_stopped): every claim of that family fails and names the run and the cause; the
    other family's claims are not touched."""
    runs = boudinage_runs({0.5: 2, 1: 3, 2: 4, 5: 5, 10: 6})
    runs["status"], runs["stop_cause"] = "completed", ""
    runs.loc[3, ["status", "stop_cause"]] = ["stopped", "CoupledDiverged: density 0.11"]
    t = cc.claims_table(runs, pd.DataFrame())
    assert len(t) == 5 and not t["pass"].any()
    mu, seed = runs.loc[3, "viscosity"], runs.loc[3, "seed"]
    assert t["measured"].str.startswith(
        f"not reproduced: 1 of 15 runs stopped before their end (mu={mu:g} s{seed}: "
        "CoupledDiverged: density 0.11)").all()
    runs["status"] = "completed"
    assert cc.claims_table(runs, pd.DataFrame())["pass"].all()


def test_boudinage_claims_fail_on_a_reversed_step_and_one_seed_is_not_resolved():
    c = by_id(cc.boudinage_claims(boudinage_runs({0.5: 2, 1: 4, 2: 3}, structure="drawn")))
    assert not c["C6.4-blocks-viscosity"]["pass"]
    assert "step 2->3: -1 reversed" in c["C6.4-blocks-viscosity"]["measured"]
    assert not c["C6.4-pinch-swell-highest"]["pass"]
    one = by_id(cc.boudinage_claims(boudinage_runs({0.5: 2, 1: 3, 2: 4}, seeds=(1,))))
    for cid in ("C6.4-blocks-viscosity", "C6.4-length-viscosity", "C6.4-necks-viscosity"):
        assert not one[cid]["pass"] and "not resolved" in one[cid]["measured"]
    closed = boudinage_runs({0.5: 2, 1: 3}).assign(n_gaps_open=0)
    assert not by_id(cc.boudinage_claims(closed))["C6.4-cracks-filled"]["pass"]


def test_hydrofrac_claims_never_arrived_counts_as_latest_and_one_seed_is_listed():
    rows = []
    for mu, t in ((0.001, 0.1), (0.01, 0.2), (0.1, 0.4), (1.0, np.nan), (5.0, 0.3)):
        for s in ((1, 2, 3) if mu < 5 else (1,)):
            rows.append({"viscosity": mu, "seed": s, "arrival_time": t + 0.001 * s,
                         "tip_speed": 1.0 / t if np.isfinite(t) else 0.5,
                         "crack_length": 0.04 - mu / 1000 + 0.01 * s,
                         "crack_opening": 0.004 - mu / 1000,
                         "crack_aspect_ratio": 10.0, "n_stages": 1 + int(mu >= 1)
                         + (s == 3)})
    c = by_id(cc.hydrofrac_claims(pd.DataFrame(rows)))
    # the 5 Pa s run (one seed) is reported, not judged; mu = 1 never arrived: latest
    assert c["C6.5-arrival-viscosity"]["pass"]
    assert "mu=5: 0.301" in c["C6.5-arrival-viscosity"]["measured"]
    assert c["C6.5-speed-viscosity"]["pass"]  # 10, 5, 2.5, 0.5 m/s, no seed scatter
    # length steps of 0.01-0.9 mm against a seed scatter of 10 mm: not resolved
    assert not c["C6.5-length-viscosity"]["pass"]
    assert "not resolved" in c["C6.5-length-viscosity"]["measured"]
    assert c["C6.5-opening-viscosity"]["pass"]
    assert c["C6.5-stages-viscosity"]["pass"]  # 1.33 -> 2.33 stages, SE 0.33 each


def test_claim_columns_are_the_ledgers():
    assert cc.CLAIM_COLUMNS == claims_ledger.CLAIM_COLUMNS
    t = cc.claims_table(boudinage_runs({0.5: 2, 1: 3}), pd.DataFrame())
    assert list(t.columns) == claims_ledger.CLAIM_COLUMNS and len(t) == 5
