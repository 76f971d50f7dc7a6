"""EarthIRExplorer (chapter 03): the numbers it shows move the way Eqs 12, 16, 17 and 18
say, equal the library's, and a rejected value shows the library's message."""

import matplotlib
import numpy as np
import pytest

matplotlib.use("Agg")

import cubesat_thermal as ct  # noqa: E402
from cubesat_thermal import constants as k  # noqa: E402
from cubesat_thermal.widgets import EarthIRExplorer  # noqa: E402

PAPER_EQ12 = [0.0243, 0.2571, 0.8119, 0.0, 0.8119, 0.0243]     # Table 2, Eq 12 column
BARE = [0, 1, 5]                                               # front, bottom, rear: no cells
CELLS = [2, 4]                                                 # left, right (top sees no Earth)


@pytest.fixture
def explorer():
    return EarthIRExplorer(draw=False)


def test_starts_at_the_paper_case(explorer):
    state = explorer.state
    assert explorer.error is None
    assert state["radius"] == pytest.approx(k.ORBIT_RADIUS)
    assert state["F_2E"] == pytest.approx((k.EARTH_RADIUS / k.ORBIT_RADIUS) ** 2, rel=1e-12)   # Eq 16
    assert round(state["F_2E"], 2) == 0.80
    assert round(state["F_side"], 2) == 0.23                                                   # Eq 17
    assert round(state["eps_avg"], 3) == 0.557                                                 # Eq 18
    np.testing.assert_allclose(state["q_e"], PAPER_EQ12, atol=5e-5)
    assert state["total"] == pytest.approx(1.9294, abs=1e-4)


def test_higher_orbit_lowers_F2E_as_one_over_h_squared_and_lowers_Q_E(explorer):
    low = explorer.state
    explorer.controls["altitude_km"].value = 1500.0
    high = explorer.state
    radius = k.EARTH_RADIUS + 1500e3
    assert high["radius"] == pytest.approx(radius)
    assert high["F_2E"] == pytest.approx((k.EARTH_RADIUS / radius) ** 2, rel=1e-12)
    assert high["F_2E"] / low["F_2E"] == pytest.approx((k.ORBIT_RADIUS / radius) ** 2, rel=1e-12)
    assert high["F_side"] < low["F_side"]
    assert np.all(high["q_e"][[0, 1, 2, 4, 5]] < low["q_e"][[0, 1, 2, 4, 5]])
    assert high["total"] < low["total"]
    # The bottom face's load follows 1/h² exactly (Eq 12 with Eq 16).
    assert high["q_e"][1] / low["q_e"][1] == pytest.approx((k.ORBIT_RADIUS / radius) ** 2, rel=1e-12)


def test_side_factor_matches_eq17_at_any_altitude(explorer):
    for altitude in (300.0, 900.0, 2000.0):
        explorer.controls["altitude_km"].value = altitude
        h = (k.EARTH_RADIUS + altitude * 1e3) / k.EARTH_RADIUS
        root = np.sqrt(h * h - 1)
        eq17 = -root / (np.pi * h * h) + np.arctan(1 / root) / np.pi
        assert explorer.state["F_side"] == pytest.approx(eq17, rel=1e-12)


def test_larger_eps_u_raises_bare_faces_proportionally(explorer):
    before = explorer.state
    explorer.controls["eps_u"].value = 0.2
    after = explorer.state
    np.testing.assert_allclose(after["q_e"][BARE] / before["q_e"][BARE], 0.2 / 0.05, rtol=1e-12)
    # Cell faces rise as ε_avg (Eq 18) does, by less than the bare ratio.
    eps_ratio = ct.average_emissivity(k.CELL_FRACTION, 0.2) / ct.average_emissivity(k.CELL_FRACTION, 0.05)
    np.testing.assert_allclose(after["q_e"][CELLS] / before["q_e"][CELLS], eps_ratio, rtol=1e-12)
    assert 1 < eps_ratio < 4
    assert after["q_e"][3] == 0.0                       # the top face never sees the Earth
    assert after["total"] > before["total"]


def test_Q_E_is_linear_in_eps_u(explorer):
    totals = []
    for eps in (0.1, 0.4, 0.7):
        explorer.controls["eps_u"].value = eps
        totals.append(explorer.state["total"])
    assert totals[2] - totals[1] == pytest.approx(totals[1] - totals[0], rel=1e-10)


def test_values_equal_the_library(explorer):
    explorer.controls["altitude_km"].value = 1100.0
    explorer.controls["eps_u"].value = 0.35
    radius = k.EARTH_RADIUS + 1100e3
    spacecraft = ct.libertad2(eps_u=0.35)
    expected = ct.heat_loads(spacecraft, radius, 0.0, [0.0]).earth_ir[0]
    state = explorer.state
    np.testing.assert_array_equal(state["q_e"], expected)
    assert state["total"] == pytest.approx(expected.sum(), rel=1e-15)
    assert state["F_2E"] == ct.earth_ir_view_factor(0.0, radius)
    assert state["F_side"] == ct.earth_ir_view_factor(np.pi / 2, radius)
    assert state["eps_avg"] == pytest.approx(ct.average_emissivity(k.CELL_FRACTION, 0.35), rel=1e-15)
    # Eq 12 by hand: Q_E,i = ε_i A_i I_E F_iE.
    np.testing.assert_allclose(state["q_e"], spacecraft.emissivity * spacecraft.areas * k.EARTH_IR
                               * state["view_factors"], rtol=1e-12)


def _library_message(function):
    with pytest.raises(ValueError) as info:
        function()
    return str(info.value)


def test_eps_u_zero_shows_the_library_message(explorer):
    explorer.controls["eps_u"].value = 0.0
    assert explorer.state is None
    assert explorer.error == _library_message(lambda: ct.libertad2(eps_u=0.0))
    assert "eps_u" in explorer.error
    assert "eps_u" in explorer.message.value
    explorer.controls["eps_u"].value = 0.05              # recovers
    assert explorer.error is None and explorer.state["total"] == pytest.approx(1.9295, abs=1e-4)


def test_altitude_zero_shows_the_library_message(explorer):
    explorer.controls["altitude_km"].value = 0.0
    assert explorer.state is None
    assert explorer.error == _library_message(lambda: ct.earth_ir_view_factor(0.0, k.EARTH_RADIUS))
    assert "radius" in explorer.error
    assert "Not a valid choice" in explorer.message.value


def test_readout_shows_the_numbers(explorer):
    text = explorer.message.value
    assert "0.8047" in text and "0.2281" in text and "1.9295" in text and "0.557" in text


def test_draws():
    explorer = EarthIRExplorer(draw=True)
    fig = explorer.live.figure
    assert len(fig.axes) == 2
    assert fig.axes[0].get_ylabel() == r"$Q_{E,i}$ (W)"
    explorer.controls["altitude_km"].value = 1500.0     # redraw at a new altitude runs
    matplotlib.pyplot.close("all")


def test_a_regime_label_shows_only_where_its_band_holds_it():
    from cubesat_thermal.widgets import EarthIRExplorer

    e = EarthIRExplorer()
    shown = [t.get_visible() for t in e.live.band_texts]
    assert shown == [True, True, True]                      # 732 km: 26°, 128°, 26° wide
    e.controls["altitude_km"].value = 300.0                 # 17°, 146°, 17°
    assert [bool(t.get_visible()) for t in e.live.band_texts] == [False, True, False]
