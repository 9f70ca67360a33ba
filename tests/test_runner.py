"""The YADE scene runner: run contract, determinism, resume after a kill, guards, no sockets."""

from __future__ import annotations

import json
import os
import signal
import time
from pathlib import Path

import numpy as np
import pandas as pd
import pytest
from conftest import run_scene, small_spec

pytestmark = pytest.mark.yade

STEPS = 6000


def final_snapshot(out: Path) -> dict:
    snaps = sorted((out / "snapshots").glob("snap_*.npz"))
    return dict(np.load(snaps[-1]))


@pytest.fixture(scope="module")
def reference(small_packing, tmp_path_factory):
    out = tmp_path_factory.mktemp("ref") / "run"
    spec = small_spec(steps=STEPS, checkpoint_every=1000, snapshot_every=2000, vtk_every=3000)
    r = run_scene(spec, small_packing, out)
    assert r.returncode == 0, r.stdout + r.stderr
    return spec, out


def test_run_contract(reference):
    spec, out = reference
    meta = json.loads((out / "meta.json").read_text())
    assert meta["status"] == "completed" and meta["steps"] == STEPS == meta["target_steps"]
    assert meta["spec"] == spec and meta["seed"] == spec["seed"]
    for k in ("yade", "numba", "numpy"):
        assert meta["versions"][k]
    assert meta["wall_s"] > 0 and meta["git_commit"]
    ts = pd.read_csv(out / "timeseries.csv")
    assert ts["step"].iloc[-1] == STEPS and ts["step"].is_monotonic_increasing
    assert {"top_pos", "top_force", "bottom_force", "kinetic_energy", "n_bonds"} <= set(ts)
    # the top wall follows its displacement ramp exactly (kinematic wall)
    ld = spec["loading"]
    v = ld["strain_rate"] * (ts["top_pos"].iloc[0] - ts["bottom_pos"].iloc[0])
    # (ramp: distance = v dt [(t1 - t0)/2 + (steps - t1)] after t1, for steps counted from 0)
    travel = ts["top_pos"].iloc[0] - ts["top_pos"].iloc[-1]
    dt = meta["dt"]
    expect = v * dt * (0.5 * (ld["t1"] - ld["t0"]) + (STEPS - ld["t1"]))
    assert travel == pytest.approx(expect, rel=2e-3)
    ev = pd.read_csv(out / "events.csv")
    assert set(ev["mode"]) <= {"tensile", "shear"}
    assert len(ev) == ts["n_broken"].iloc[-1]
    snap = final_snapshot(out)
    assert snap["pos"].shape == (len(snap["ids"]), 3) and np.all(snap["pos"][:, 2] == 0.0)
    assert snap["bonds"].shape[1] == 2
    assert list((out / "vtk").glob("scene-spheres.*.vtu"))
    assert not (out / "work" / "checkpoints").exists()  # cleaned after success


def test_completed_run_not_recomputed(reference, small_packing):
    spec, out = reference
    before = (out / "meta.json").stat().st_mtime_ns
    r = run_scene(spec, small_packing, out)
    assert r.returncode == 0 and "already completed" in r.stdout
    assert (out / "meta.json").stat().st_mtime_ns == before


def test_same_seed_same_outputs(reference, small_packing, tmp_path):
    spec, out = reference
    r = run_scene(spec, small_packing, tmp_path / "again")
    assert r.returncode == 0
    assert (tmp_path / "again" / "timeseries.csv").read_text() == (
        out / "timeseries.csv"
    ).read_text()
    assert (tmp_path / "again" / "events.csv").read_text() == (out / "events.csv").read_text()
    a, b = final_snapshot(out), final_snapshot(tmp_path / "again")
    assert np.array_equal(a["pos"], b["pos"]) and np.array_equal(a["bonds"], b["bonds"])


def test_killed_run_resumes_to_same_state(reference, small_packing, tmp_path):
    spec, out = reference
    run = tmp_path / "killed"
    proc = run_scene(spec, small_packing, run, wait=False)
    side = run / "work" / "checkpoints" / "ckpt_000003000.json"
    t0 = time.time()
    while not side.exists():
        assert proc.poll() is None, "run finished before it could be killed"
        assert time.time() - t0 < 120
        time.sleep(0.005)
    os.kill(proc.pid, signal.SIGKILL)
    proc.wait()
    assert not (run / "meta.json").exists()
    r = run_scene(spec, small_packing, run)
    assert r.returncode == 0, r.stdout
    assert "resuming from ckpt_" in r.stdout
    a, b = final_snapshot(out), final_snapshot(run)
    # same final state as the uninterrupted run (positions of every disc)
    np.testing.assert_allclose(b["pos"], a["pos"], rtol=0, atol=1e-9)
    ta, tb = pd.read_csv(out / "timeseries.csv"), pd.read_csv(run / "timeseries.csv")
    assert list(ta["step"]) == list(tb["step"])  # no duplicated or lost rows
    np.testing.assert_allclose(tb["top_force"], ta["top_force"], rtol=1e-6, atol=1e-12)


def test_divergence_stops_with_cause_and_keeps_partial_outputs(small_packing, tmp_path):
    spec = small_spec(steps=3000)
    spec["guards"]["max_speed"] = 1e-9  # any motion counts as a blow-up
    out = tmp_path / "div"
    r = run_scene(spec, small_packing, out)
    assert r.returncode == 3
    failed = json.loads((out / "FAILED.json").read_text())
    assert "kinetic blow-up" in failed["cause"] and "particle id" in failed["cause"]
    assert not (out / "meta.json").exists()
    assert len(pd.read_csv(out / "work" / "timeseries.csv")) >= 1


def test_kept_stop_is_the_runs_result(small_packing, tmp_path):
    """run.keep_stopped: the same blow-up is the run's result: exit 0, meta.json says where
    and why it stopped, the files up to the stop are in place (with a snapshot of the stop
    step), and a re-run does not recompute it."""
    spec = small_spec(steps=3000)
    spec["guards"]["max_speed"] = 1e-9
    spec["run"]["keep_stopped"] = True
    out = tmp_path / "kept"
    r = run_scene(spec, small_packing, out)
    assert r.returncode == 0, r.stdout[-2000:]
    meta = json.loads((out / "meta.json").read_text())
    assert meta["status"] == "stopped" and "kinetic blow-up" in meta["stop_cause"]
    assert 0 < meta["steps"] < meta["target_steps"] == 3000
    ts = pd.read_csv(out / "timeseries.csv")
    assert ts["step"].iloc[-1] <= meta["steps"]
    assert (out / "snapshots" / f"snap_{meta['steps']:09d}.npz").exists()
    assert not (out / "FAILED.json").exists()
    r = run_scene(spec, small_packing, out)
    assert r.returncode == 0 and "already stopped: not recomputed" in r.stdout


def _listening_inodes() -> set[str]:
    inodes = set()
    for f in ("/proc/net/tcp", "/proc/net/tcp6", "/proc/net/udp", "/proc/net/udp6"):
        if not os.path.exists(f):
            continue
        for line in Path(f).read_text().splitlines()[1:]:
            cols = line.split()
            # TCP state 0A = LISTEN; any bound UDP socket counts too
            if "tcp" in f and cols[3] != "0A":
                continue
            inodes.add(cols[9])
    return inodes


def test_no_listening_socket_while_running(small_packing, tmp_path):
    spec = small_spec(steps=200000, checkpoint_every=0, snapshot_every=0, vtk_every=0)
    proc = run_scene(spec, small_packing, tmp_path / "net", wait=False)
    try:
        log = tmp_path / "net" / "work" / "timeseries.csv"
        t0 = time.time()
        while not log.exists() or log.stat().st_size < 2000:  # the run is stepping
            assert proc.poll() is None and time.time() - t0 < 60
            time.sleep(0.05)
        socks = set()
        for fd in Path(f"/proc/{proc.pid}/fd").iterdir():
            try:
                target = os.readlink(fd)
            except OSError:
                continue
            if target.startswith("socket:["):
                socks.add(target[8:-1])
        assert not socks & _listening_inodes(), "the runner opened a listening socket"
        assert proc.poll() is None
    finally:
        proc.kill()
        proc.wait()


def test_cheap_guard_test_never_hides_a_failure():
    from test_dem_materials import run_case

    r = run_case("guards")
    ids = r["ids"]
    # (cheap test says clear, exact check's verdict)
    assert r["quiet"] == [True, "ok"]
    assert r["below"] == [True, "ok"]  # 0.99 of max_speed on the lightest disc: bound holds
    assert r["fast_light"][0] is False and f"particle id {ids[0]} speed" in r["fast_light"][1]
    # energy above the bound but every disc below max_speed: not clear, yet no failure
    assert r["heavy_slow"] == [False, "ok"]
    assert r["outside"][0] is False and f"particle id {ids[2]} left the domain" in r["outside"][1]
    # a fragment thrown off (outside, moving out below max_speed, touching nothing) is recorded
    # and the run goes on; moving back in, or too fast, it is still a failure
    assert f"particle id {ids[2]} left the domain" in r["outside_inwards"][1]
    assert "velocity [0.2, -0.5]" in r["outside_inwards"][1]
    assert "left the domain" in r["outside_fast"][1]
    assert "velocity [0.2, 1.01]" in r["outside_fast"][1]
    assert r["thrown_off"] == [False, "ok"] and r["ejected"] == {str(ids[2]): 7}
    assert r["thrown_off_again"] == [False, "ok"]
    assert r["nan"][0] is False and f"non-finite state at step 7, particle id {ids[3]}" \
        in r["nan"][1]


def test_watch_finds_every_break_of_a_failing_sample():
    """Recorder.watch against a scan of every bond through YADE's API after every step, on one
    biaxial sample taken past its peak: with the raw memory reader (the runner's default) the
    same breaks at the same steps; on the API path (triggers, shear-check budget, backstop
    every 25 steps) the same breaks, never early, at most one backstop late."""
    from test_dem_materials import run_case

    r = run_case("watch_vs_scan")
    raw = [tuple(e) for e in r["raw"]]
    ref_rows = [tuple(e) for e in r["ref"]]
    assert r["raw_reason"] == "raw", r["raw_reason"]  # the layout checks passed here
    assert r["api_reasons"] == ["disabled"] * 3
    assert r["raw_verified"] == r["steps"] // 1000  # cross-checked against the API, agreeing
    assert raw == ref_rows  # every event, its step and the file order
    watch = {(a, b): s for s, a, b in r["watch"]}
    ref = {(a, b): s for s, a, b in r["ref"]}
    assert len(ref) > 50  # the sample failed: tens of broken bonds
    assert set(watch) == set(ref)  # no break lost, none invented
    late = [watch[k] - ref[k] for k in ref]
    assert min(late) >= 0 and max(late) <= 25  # never early, at most one backstop late
    # run.event_triggers false: the same breaks, each at the first 25-step scan after it
    interval = {(a, b): s for s, a, b in r["interval"]}
    assert set(interval) == set(ref)
    assert all(interval[k] == -(-ref[k] // 25) * 25 for k in ref)


def test_wrong_raw_reads_fall_back_to_the_api_without_a_false_event():
    """A raw reader made wrong on purpose (cohesionBroken offset moved to a byte that is not 0)
    is caught at its first scan, before any event is written; the run goes on through the API
    and writes exactly the events of a recorder on the API path from the start."""
    from test_dem_materials import run_case

    r = run_case("raw_fallback")
    assert r["bound"] == "raw"
    assert r["reason"].startswith(f"step {r['first']}: raw reads call "), r["reason"]
    assert "intact bonds broken" in r["reason"]
    assert len(r["api"]) > 20  # the sample failed
    assert r["bad"] == r["api"]


def test_raw_reads_refused_or_crashing_fall_back_to_the_api():
    """Issue 11 item 6. The raw reader is refused, with a named reason in raw_reason
    (meta.json bond_scans.reader), for: a segfault of the first layout probe (run in a forked
    child: the run goes on through the API and writes exactly the events of a recorder on the
    API path from the start), a YADE version other than the validated 2023.02a, the spec's
    run.raw_bond_reads false, a wrapper that is not a Boost.Python instance. A normal bind then
    works, with the wrapper offsets probed and equal to YADE's repr addresses."""
    from test_dem_materials import run_case

    r = run_case("raw_refusals")
    assert r["crash_reason"] == "layout probe crashed in a child process (SIGSEGV)"
    assert r["iter"] == r["steps"] + 1  # the run went on (bonding step + steps)
    assert len(r["api"]) > 10 and r["crashed"] == r["api"]
    assert r["version_reason"] == "YADE 2023.02a: raw reads are validated on YADE 2099.01 only"
    assert r["switch_reason"] == "disabled (run.raw_bond_reads: false)"
    assert r["not_boost"].startswith("not Boost.Python instances: ['builtins.float'")
    assert r["ok_reason"] == "raw"
    assert r["layout"] == {"objects": 40, "holder_ptr": 16}  # CPython 3.11 + boost.python
    assert r["repr_match"]


def test_esys_thesis_sample_same_breaks_through_memory_and_api():
    """A failing smoke biaxial sample with material.bond_model esys_thesis, run twice from the
    same packing: with raw memory reads (ESyS's check in the memory walk, verified against the
    API) and on the API path (the same check through the API, every step). The runs stay
    identical (same events at the same steps, same final positions), and most breaks are the
    check's own (bending: YADE's law never breaks on it)."""
    from test_dem_materials import run_case

    r = run_case("esys_biaxial")
    assert r["raw_reason"] == "raw" and r["api_reason"] == "disabled"
    assert r["raw_esys"] and r["api_esys"]
    assert len(r["raw"]) > 50 and r["raw"] == r["api"]
    assert r["raw_final"] == r["api_final"]
    assert r["raw_esys_breaks"] == r["api_esys_breaks"] > len(r["raw"]) // 2
    assert r["raw_verified"] >= 1


def test_bond_remade_after_a_tensile_break_is_not_missed():
    """Two bonded discs pulled apart until the bond breaks in tension, then pushed back into
    contact before any scan: the same interaction is real again with a new, cohesionless phys.
    The raw reader reports the break as tensile; a scan through the API misses it (documented
    limitation of the API path with scans every events_every steps)."""
    from test_dem_materials import run_case

    r = run_case("remade_bond")
    assert r["retouched"] and r["same_pair"] and r["new_phys_cohesion_broken"] is True
    assert r["reasons"] == ["raw", "disabled"]
    assert r["found"] == [1, 0]
    (ev,) = r["raw"]
    assert ev[1:3] == ["0", "1"] and ev[7] == "tensile" and int(ev[0]) > r["broke_at"]
    assert r["api"] == []
