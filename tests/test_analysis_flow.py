"""analysis.flow: vorticity, Wk and flow apophyses of known velocity gradients, the particle
fit over an interior region, the walls' gradient and the readings of stated rates."""

import numpy as np
import pandas as pd
import pytest

from analysis.flow import (
    apophyses,
    boundary_gradient,
    flow_quantities,
    interior_mask,
    particle_gradient,
    vorticity,
    wk_of_rates,
    wk_readings,
)


def test_end_members():
    pure = flow_quantities([[1e-5, 0.0], [0.0, -1e-5]])
    assert pure["wk"] == pytest.approx(0.0) and pure["apophyses_angle_deg"] == pytest.approx(90)
    simple = [[0.0, 2e-5], [0.0, 0.0]]  # dextral: v_x = g y
    assert vorticity(simple) == pytest.approx(-2e-5)
    q = flow_quantities(simple)
    assert q["wk"] == pytest.approx(1.0)
    assert q["apophyses_angle_deg"] == pytest.approx(0.0, abs=1e-6)  # both horizontal
    # rigid rotation: no apophyses
    assert np.isnan(apophyses([[0.0, 1.0], [-1.0, 0.0]])[2])


@pytest.mark.parametrize("wk", [0.3, 0.5, 0.8])
def test_subsimple_apophyses_angle_is_acos_wk(wk):
    e = 1e-5
    g = 2 * e * wk / np.sqrt(1 - wk * wk)  # Wk = g / sqrt(4 e^2 + g^2)
    assert wk_of_rates(e, g) == pytest.approx(wk)
    a1, a2, ang = apophyses([[e, g], [0.0, -e]])
    assert ang == pytest.approx(np.degrees(np.arccos(wk)))
    # the stretching apophysis of dextral sub-simple shear is the shear direction; the other
    # one is inclined back against the shear (in (90, 180) from +x)
    assert a1 == pytest.approx(0.0, abs=1e-9) or a1 == pytest.approx(180.0, abs=1e-9)
    assert 90.0 < a2 < 180.0
    assert flow_quantities([[e, g], [0.0, -e]])["wk_from_apophyses"] == pytest.approx(wk)


def test_wk_half_is_apophyses_at_60():
    e = 1.0
    g = 2.0 / np.sqrt(3.0)
    assert flow_quantities([[e, g], [0, -e]])["apophyses_angle_deg"] == pytest.approx(60.0)


def test_particle_gradient_over_the_interior_ignores_the_boundary_layer():
    rng = np.random.default_rng(4)
    pos = np.column_stack([rng.uniform(0, 60, 3000), rng.uniform(0, 25, 3000)])
    L = np.array([[2e-4, 8e-4], [0.0, -2e-4]])
    vel = pos @ L.T
    box = (0.0, 60.0, 0.0, 25.0)
    inner = interior_mask(pos, box, 10.0, 2.0)
    vel[~inner] += rng.normal(0, 1e-2, (int((~inner).sum()), 2))  # disturbed near the walls
    assert particle_gradient(pos, vel, inner) == pytest.approx(L, abs=1e-12)
    assert not np.allclose(particle_gradient(pos, vel), L, atol=1e-5)


def test_boundary_gradient_of_moving_walls():
    t = np.linspace(0.0, 100.0, 11)
    e, g = 1e-3, 4e-3
    w = 60.0 * np.exp(e * t)
    h = 25.0 * np.exp(-e * t)
    d = np.cumsum(np.r_[0.0, g * 0.5 * (h[1:] + h[:-1]) * np.diff(t)])  # v_top - v_bot = g H
    ts = pd.DataFrame({"step": np.arange(11), "time": t, "left_pos": -0.5 * w + 30,
                       "right_pos": 0.5 * w + 30, "bottom_pos": 12.5 - 0.5 * h,
                       "top_pos": 12.5 + 0.5 * h, "top_shear_pos": 0.5 * d,
                       "bottom_shear_pos": -0.5 * d})
    b = boundary_gradient(ts).iloc[2:-2]
    assert b["L_xx"].to_numpy() == pytest.approx(e, rel=2e-3)
    assert b["L_yy"].to_numpy() == pytest.approx(-e, rel=2e-3)
    assert b["L_xy"].to_numpy() == pytest.approx(g, rel=2e-2)


def test_readings_of_the_thesis_rates():
    """1.6e-6 / 1.07e-6 (8.4.2): the principal-rate reading gives 0.32, none gives 0.5."""
    r = wk_readings(1.6e-6, 1.07e-6).set_index("reading")["wk"]
    assert r.iloc[0] == pytest.approx(0.317, abs=1e-3)
    assert r.iloc[1] == pytest.approx(0.556, abs=1e-3)
    assert r.iloc[2] == pytest.approx(0.599, abs=1e-3)
    assert r.iloc[3] == pytest.approx(0.831, abs=1e-3)
    assert not np.any(np.isclose(r.to_numpy(), 0.5, atol=0.04))
