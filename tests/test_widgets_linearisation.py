"""LinearisationExplorer (chapter 06): τ, T0, the swings and the linearisation error move
the way Eqs 28, 31 and 32 say, equal the library's and the hand formulas, and a rejected
value shows the library's message."""

import matplotlib
import numpy as np
import pytest

matplotlib.use("Agg")

import cubesat_thermal as ct  # noqa: E402
from cubesat_thermal import constants as k  # noqa: E402
from cubesat_thermal.fourier import fourier_coefficients, linear_response  # noqa: E402
from cubesat_thermal.widgets import LinearisationExplorer  # noqa: E402

R = k.ORBIT_RADIUS


@pytest.fixture(scope="module")
def shared():
    return LinearisationExplorer(n_modes=128, draw=False)


@pytest.fixture
def explorer(shared):
    shared.controls["eps_u"].value = k.BARE_EMISSIVITY
    shared.controls["heat_capacity"].value = k.HEAT_CAPACITY
    assert shared.error is None
    return shared


def _library_message(function):
    with pytest.raises(ValueError) as info:
        function()
    return str(info.value)


def test_starts_at_the_paper_case(explorer):
    s = explorer.state
    assert s["t0"] == pytest.approx(270.2365, abs=1e-4)                  # Eq 28 (paper 270.210 K)
    assert s["time_constant"] / 60 == pytest.approx(65.198, abs=1e-3)    # Eq 32 (paper 65.2 min)
    assert s["time_constant"] / s["period"] == pytest.approx(0.6557, abs=1e-4)
    assert s["swing_nonlinear"] == pytest.approx(287.6525 - 252.4128, abs=1e-3)
    assert s["jensen_gap"] == pytest.approx(-0.838, abs=1e-3)
    # The linear solution sits above the nonlinear one by about |δ| everywhere.
    assert 0.85 < s["max_difference"] < 1.05
    assert np.all(s["comparison"].difference > 0.6)
    assert s["relative_deviation"] == pytest.approx((270.2365 - 252.4128) / 270.2365, abs=1e-4)


def test_tau_equals_the_library_and_the_hand_formula(explorer):
    for eps, c in ((0.05, 921.6), (0.3, 1843.2), (0.8, 400.0)):
        explorer.controls["eps_u"].value = eps
        explorer.controls["heat_capacity"].value = c
        s = explorer.state
        craft = ct.libertad2(eps_u=eps)
        assert s["time_constant"] == pytest.approx(ct.time_constant(craft, R, 0.0, heat_capacity=c), rel=1e-12)
        t0 = ct.mean_temperature(craft, R, 0.0)
        assert s["t0"] == pytest.approx(t0, rel=1e-12)
        by_hand = c / (4.0 * craft.a_eff * k.STEFAN_BOLTZMANN * t0**3)               # Eq 32
        assert s["time_constant"] == pytest.approx(by_hand, rel=1e-12)


def test_tau_is_proportional_to_C_and_T0_does_not_depend_on_C(explorer):
    base = explorer.state
    explorer.controls["heat_capacity"].value = 2 * k.HEAT_CAPACITY       # two kilograms of aluminium
    doubled = explorer.state
    assert doubled["time_constant"] / base["time_constant"] == pytest.approx(2.0, rel=1e-12)
    assert doubled["time_constant"] / 60 == pytest.approx(130.40, abs=0.01)
    assert doubled["t0"] == pytest.approx(base["t0"], rel=1e-14)
    explorer.controls["heat_capacity"].value = 300.0
    assert explorer.state["time_constant"] / base["time_constant"] == pytest.approx(300.0 / k.HEAT_CAPACITY,
                                                                                  rel=1e-12)


def test_larger_C_gives_smaller_swing_and_smaller_linearisation_error(explorer):
    rows = []
    for c in (200.0, 500.0, 921.6, 2000.0, 5000.0):
        explorer.controls["heat_capacity"].value = c
        s = explorer.state
        rows.append((s["swing_nonlinear"], s["swing_linear"], s["max_difference"], -s["jensen_gap"]))
    rows = np.array(rows)
    assert np.all(np.diff(rows, axis=0) < 0), rows
    # Thermal inertia: at 5000 J/K the swing is a fifth of the paper's, the error 1/30.
    assert rows[-1, 0] == pytest.approx(6.68, abs=0.01)
    assert rows[-1, 2] < 0.05 < 0.5 < rows[0, 2]


def test_larger_eps_u_lowers_T0_and_tau(explorer):
    before = explorer.state
    explorer.controls["eps_u"].value = 0.5
    after = explorer.state
    assert after["t0"] < before["t0"] and after["time_constant"] < before["time_constant"]
    assert after["t0"] == pytest.approx(246.81, abs=0.01)


def test_linear_solution_is_the_library_linear_response(explorer):
    """The explorer reuses one set of modes for every ε_u: check against the modes of
    the new spacecraft's own load, and that the linear solution averages to T0."""
    explorer.controls["eps_u"].value = 0.7
    explorer.controls["heat_capacity"].value = 1500.0
    s = explorer.state
    comparison = s["comparison"]
    craft = ct.libertad2(eps_u=0.7)
    series = fourier_coefficients(ct.orbit_heat_load(craft, R, 0.0), 128)
    fresh = linear_response(series, t0=s["t0"], time_constant=s["time_constant"],
                            mean_motion=2 * np.pi / s["period"], heat_capacity=1500.0, time=comparison.time)
    np.testing.assert_allclose(comparison.linear, fresh.partial_sums[-1], rtol=0, atol=1e-10)
    assert comparison.mean_linear == pytest.approx(s["t0"], abs=1e-6)
    periodic = ct.periodic_temperature(craft, R, 0.0, heat_capacity=1500.0)
    np.testing.assert_allclose(comparison.nonlinear, periodic.temperature_at(comparison.time), atol=1e-12)
    assert s["swing_nonlinear"] == pytest.approx(periodic.t_max - periodic.t_min, rel=1e-12)


def test_zero_heat_capacity_shows_the_library_message(explorer):
    explorer.controls["heat_capacity"].value = 0.0
    assert explorer.state is None
    assert explorer.error == _library_message(
        lambda: ct.periodic_temperature(ct.libertad2(), R, 0.0, heat_capacity=0.0))
    assert "heat_capacity" in explorer.error
    assert "Not a valid choice" in explorer.message.value
    explorer.controls["heat_capacity"].value = k.HEAT_CAPACITY      # recovers
    assert explorer.error is None and explorer.state["time_constant"] / 60 == pytest.approx(65.198, abs=1e-3)


def test_zero_emissivity_shows_the_library_message(explorer):
    explorer.controls["eps_u"].value = 0.0
    assert explorer.state is None
    assert explorer.error == _library_message(lambda: ct.libertad2(eps_u=0.0))
    assert "eps_u" in explorer.message.value


def test_readout_shows_the_numbers(explorer):
    text = explorer.message.value
    for number in ("65.2 min", "270.24 K", "35.24 K", "0.66"):
        assert number in text, (number, text)


def test_draws():
    explorer = LinearisationExplorer(n_modes=32, draw=True)
    fig = explorer.live.figure
    assert len(fig.axes) == 2
    assert fig.axes[0].get_ylabel() == "$T$ (K)"
    assert fig.axes[1].get_ylabel() == "difference (K)"
    explorer.controls["heat_capacity"].value = 300.0                 # a redraw runs
    matplotlib.pyplot.close("all")


def test_a_steady_orbit_gets_a_readable_axis():
    # At β = 90° the temperature is constant: a 1 K window without an offset, and a
    # mean difference of zero written without a sign.
    e = LinearisationExplorer()
    e.controls["beta"].value = 90.0
    top, bottom = e.live.axes
    low, high = top.get_ylim()
    assert high - low >= 1.0 and low < e.state["comparison"].t0 < high
    e.live.png()
    assert top.yaxis.get_offset_text().get_text() == ""
    assert e.live.panels.mean_text.get_text() == "orbit mean 0.000 K"
