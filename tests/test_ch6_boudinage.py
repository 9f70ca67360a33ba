"""The ch. 6.4 three-layer boudinage scene (scenes/ch6_4.py) at smoke size through the one
runner (issue 14 item 5 for 6.4): Newton's third law between fluid, layer and walls over the
whole run, no fluid particle inside a disc, the fluid's mass conserved and its density in the
guard band, and the walls' strain reaching the planned eps_yy, at both ends of the smoke
viscosity series (mu = 1 and 10 Pa s)."""

from __future__ import annotations

import json

import numpy as np
import pandas as pd
import pytest
from test_ch6_hydrofrac import packing, run

from scenes import ch6_4 as bd
from workflow import specs

VARIANTS = ("mu1.s1", "mu10.s1")


def smoke_spec(variant) -> dict:
    spec = specs.resolve(specs.load_config(), "ch6_boudinage", variant, "smoke")
    assert spec["run"]["steps"] == bd.boudinage_plan(spec)["steps"]
    return spec


@pytest.fixture(scope="module")
def runs(tmp_path_factory):
    d = tmp_path_factory.mktemp("boudinage")
    out = {}
    pk = packing(smoke_spec(VARIANTS[0]), d / "p.npz")
    for v in VARIANTS:
        spec = smoke_spec(v)
        r = run(spec, pk, d / v)
        assert r.returncode == 0, r.stdout[-3000:] + r.stderr[-3000:]
        fl = pd.read_csv(d / v / "fluid.csv")
        meta = json.loads((d / v / "meta.json").read_text())
        out[v] = (spec, d / v, fl, meta)
    return out


def test_newtons_third_law_fluid_layer_walls(runs):
    for v, (_, _, fl, meta) in runs.items():
        # impulses on fluid, layer and walls over the run against their magnitudes
        assert meta["impulse_residual_rel"] < 1e-12, v
        scale = float(fl["impulse_scale"].iloc[-1])
        # what YADE was handed = what the fluid gave the layer and the walls
        assert np.abs(meta["handed_minus_solids"]).max() < 1e-12 * scale, v
        assert np.abs(meta["walls_handed_minus_fluid"]).max() < 1e-12 * scale, v
        assert meta["coupled_bodies"] > 0


def test_no_fluid_inside_a_disc(runs):
    for v, (_, _, fl, meta) in runs.items():
        assert (fl["n_inside_discs"] == 0).all() and meta["max_inside_discs"] == 0, v
        assert meta["max_overlap_rel"] < 0.1, v


def test_fluid_mass_conserved_and_density_in_band(runs):
    for v, (spec, d, fl, meta) in runs.items():
        snaps = sorted((d / "snapshots").glob("fluid_*.npz"))
        f0, f1 = np.load(snaps[0]), np.load(snaps[-1])
        # every particle carries its start mass rho0 dx^2: the count is the mass
        assert (f0["kind"] == 0).sum() == (f1["kind"] == 0).sum() == meta["particles_sph"], v
        assert np.isfinite(f1["x"]).all()
        assert fl["rho_max_rel"].max() < spec["fluid"]["density_band"], v
        assert fl["rho_min_rel"].min() >= 0.0, v


def test_walls_reach_the_planned_strain(runs):
    for v, (spec, _, fl, meta) in runs.items():
        plan = meta["sph_plan"]
        g = plan["geometry"]
        last = fl.iloc[-1]
        # top and bottom close at V each after a ramp of half its time: eps_yy = final_strain
        # to within one YADE step of both walls' motion (2 V dt / H0)
        tol = 2.0 * g["wall_speed"] * plan["dt_yade"] / g["height"]
        assert last["eps_yy"] == pytest.approx(spec["loading"]["final_strain"], abs=tol), v
        # the side walls follow the extension: the box's area stays within 2 % (measured
        # -0.7 % at mu = 1, -0.45 % at mu = 10, while the fluid's density rose by < 0.02 %:
        # the difference is fluid settling into the layer's rough surface and the corners)
        area = (1.0 + last["eps_xx"]) * (1.0 - last["eps_yy"])
        assert abs(area - 1.0) < 0.02, (v, area)
