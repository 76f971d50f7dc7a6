"""linear.py: the exact periodic solution of Eq 31 against a closed form, the mode sum
of Eqs 35-39 and a tight solve_ivp, and compare_linear against the paper's case."""

import numpy as np
import pytest
from scipy.integrate import solve_ivp

import cubesat_thermal as ct
from cubesat_thermal import constants as k
from cubesat_thermal.linear import compare_linear, linear_periodic_temperature, load_modes

R = k.ORBIT_RADIUS
SC = ct.libertad2()


@pytest.fixture(scope="module")
def paper():
    return compare_linear(SC, R)


def test_one_cosine_mode_matches_eq_37():
    omega, tau, c, a = 1e-3, 900.0, 921.6, 7.0
    t = np.linspace(0.0, 2 * np.pi / omega, 97)
    exact = linear_periodic_temperature(lambda nu: 20.0 + a * np.cos(nu), t0=270.0, time_constant=tau,
                                        mean_motion=omega, heat_capacity=c, time=t)
    psi = np.arctan(omega * tau)
    by_hand = 270.0 + a * tau / (c * np.sqrt(1 + (omega * tau) ** 2)) * np.cos(omega * t - psi)   # Eqs 37-39
    np.testing.assert_allclose(exact, by_hand, atol=1e-12)


def test_agrees_with_solve_ivp_of_eq_31(paper):
    load = ct.orbit_heat_load(SC, R, 0.0)
    period, tau, c = paper.periodic.period, paper.time_constant, k.HEAT_CAPACITY
    omega, edges, q0 = 2 * np.pi / period, load.breakpoints * period / (2 * np.pi), load.mean
    y, pieces = 0.0, []
    for n in range(20):                                      # 20 periods: e^(-20 P/τ) ~ 1e-13
        for j in range(len(edges) - 1):
            sol = solve_ivp(lambda t, T, j=j: -T / tau + (load(omega * t, piece=j) - q0) / c,
                            (n * period + edges[j], n * period + edges[j + 1]), [y], rtol=1e-12, atol=1e-12,
                            dense_output=(n == 19))
            y = sol.y[0, -1]
            if n == 19:
                pieces.append(sol.sol)
    which = np.clip(np.searchsorted(edges, paper.time, side="right") - 1, 0, len(edges) - 2)
    direct = paper.t0 + np.array([pieces[j](19 * period + s)[0] for j, s in zip(which, paper.time)])
    assert np.abs(paper.linear - direct).max() < 1e-8


def test_mode_sums_converge_to_it_as_one_over_n(paper):
    errors = []
    for n in (64, 128, 256, 512):
        summed = compare_linear(SC, R, modes=load_modes(SC, R, 0.0, n))
        assert summed.n_modes == n
        errors.append(np.abs(summed.linear - paper.linear).max())
    np.testing.assert_allclose(errors, [0.0767, 0.0388, 0.0194, 0.0097], atol=2e-4)
    assert np.all(np.diff(np.log2(errors)) == pytest.approx(-1.0, abs=0.05))


def test_paper_case_numbers(paper):
    assert paper.n_modes is None
    assert paper.time_constant / 60 == pytest.approx(65.198, abs=1e-3)          # Eq 32
    assert paper.swing_nonlinear == pytest.approx(35.2396, abs=1e-4)
    assert paper.swing_linear == pytest.approx(35.3232, abs=1e-4)
    assert paper.max_difference == pytest.approx(0.9422, abs=1e-4)
    assert paper.mean_linear == pytest.approx(paper.t0, abs=1e-6)               # Q* has zero mean


def test_tiny_heat_capacity_stays_finite():
    small = compare_linear(SC, R, heat_capacity=1.6)                             # P/τ ≈ 880
    assert np.all(np.isfinite(small.linear))
    assert small.max_difference < 60.0


@pytest.mark.parametrize("kwargs, name", [
    ({"t0": 0.0}, "t0"), ({"time_constant": -1.0}, "time_constant"), ({"mean_motion": np.nan}, "mean_motion"),
    ({"heat_capacity": 0.0}, "heat_capacity"),
])
def test_bad_input_names_the_parameter(kwargs, name):
    args = {"t0": 270.0, "time_constant": 3900.0, "mean_motion": 1e-3, "heat_capacity": 921.6} | kwargs
    with pytest.raises(ValueError, match=name):
        linear_periodic_temperature(lambda nu: np.cos(nu), **args)


def test_bad_load_and_modes():
    with pytest.raises(ValueError, match="load"):
        linear_periodic_temperature(3.0, t0=270.0, time_constant=1.0, mean_motion=1e-3)
    with pytest.raises(ValueError, match="modes"):
        compare_linear(SC, R, modes="all")


@pytest.mark.parametrize("t0, c", [(0.5, 921.6), (270.0, 0.5)])
def test_small_but_positive_t0_and_heat_capacity_follow_eq_37(t0, c):
    # The checks allow any T0 > 0 and C > 0; the closed form holds there too.
    omega, tau, a = 1e-3, 900.0, 7.0
    t = np.linspace(0.0, 2 * np.pi / omega, 13)
    exact = linear_periodic_temperature(lambda nu: a * np.cos(nu), t0=t0, time_constant=tau, mean_motion=omega,
                                        heat_capacity=c, time=t)
    psi = np.arctan(omega * tau)
    by_hand = t0 + a * tau / (c * np.sqrt(1 + (omega * tau) ** 2)) * np.cos(omega * t - psi)
    np.testing.assert_allclose(exact, by_hand, rtol=1e-12, atol=1e-12 * a * tau / c)


@pytest.mark.parametrize("kwargs, message", [
    ({"t0": 0.0}, "t0 must lie in (0, inf) K, got 0.0"),
    ({"time_constant": 0.0}, "time_constant must lie in (0, inf) s, got 0.0"),
    ({"mean_motion": 0.0}, "mean_motion must lie in (0, inf) rad/s, got 0.0"),
    ({"heat_capacity": 0.0}, "heat_capacity must lie in (0, inf) J/K, got 0.0"),
    ({"breakpoints": [np.nan]}, "breakpoints must be finite (no NaN or infinity), got [nan]"),
    ({"time": [np.inf]}, "time must be finite (no NaN or infinity), got [inf]"),
    ({"load": 3.0}, "load must be a callable Q_tot(true_anomaly) in W, got float"),
    ({"load": lambda nu: np.cos(nu)[:1]}, "load must return one value per true anomaly, got shape (1, 16) for"),
])
def test_bad_input_messages_in_full(kwargs, message):
    args = {"load": lambda nu: np.cos(nu), "t0": 270.0, "time_constant": 3900.0, "mean_motion": 1e-3,
            "heat_capacity": 921.6} | kwargs
    with pytest.raises(ValueError) as error:
        linear_periodic_temperature(**args)
    assert str(error.value).startswith(message)


@pytest.mark.parametrize("kwargs, message", [
    ({"samples": 1}, "samples must be an integer >= 2, got 1"),
    ({"samples": 2.5}, "samples must be an integer >= 2, got 2.5"),
    ({"modes": "all"}, "modes must be a FourierSeries (see load_modes) or None, got str"),
])
def test_bad_compare_linear_messages_in_full(kwargs, message):
    with pytest.raises(ValueError) as error:
        compare_linear(SC, R, **kwargs)
    assert str(error.value) == message


def _square_wave_periodic(nu_on, nu_off, power, tau, c, omega, t):
    """The periodic solution of C dT*/dt = −C T*/τ + Q*(t) for Q = ``power`` while
    ν = ωt ∈ [ν_on, ν_off) and 0 otherwise, piece by piece from the exponentials."""
    period = 2 * np.pi / omega
    t_on, t_off = nu_on / omega, nu_off / omega
    q0 = power * (t_off - t_on) / period
    g_on, g_off = (power - q0) / c, -q0 / c            # dT*/dt = −T*/τ + g on each piece

    def march(y, g, dt):                                # exact over a constant-g stretch
        return g * tau + (y - g * tau) * np.exp(-dt / tau)

    # T*(0) from periodicity: 0 → t_on (off), t_on → t_off (on), t_off → P (off).
    a = np.exp(-period / tau)
    y_p0 = march(march(march(0.0, g_off, t_on), g_on, t_off - t_on), g_off, period - t_off)
    y0 = y_p0 / (1 - a)
    y_on = march(y0, g_off, t_on)
    y_off = march(y_on, g_on, t_off - t_on)
    t = np.mod(t, period)
    return np.where(t < t_on, march(y0, g_off, t),
                    np.where(t < t_off, march(y_on, g_on, t - t_on), march(y_off, g_off, t - t_off)))


class _SquareWave:
    """A load that jumps at ν = 1 and ν = 2.5 rad, with those breakpoints as an attribute."""
    breakpoints = np.array([1.0, 2.5])

    def __call__(self, nu):
        nu = np.mod(nu, 2 * np.pi)
        return np.where((nu >= 1.0) & (nu < 2.5), 30.0, 0.0)


def test_a_load_that_jumps_uses_its_breakpoints():
    omega, tau, c = 1e-3, 900.0, 921.6
    t = np.linspace(100.0, 2 * np.pi / omega - 100.0, 37)       # neither 0 nor P among them
    by_hand = 270.0 + _square_wave_periodic(1.0, 2.5, 30.0, tau, c, omega, t)
    own = linear_periodic_temperature(_SquareWave(), t0=270.0, time_constant=tau, mean_motion=omega,
                                      heat_capacity=c, time=t)
    np.testing.assert_allclose(own, by_hand, rtol=0, atol=1e-10)
    given = linear_periodic_temperature(lambda nu: _SquareWave()(nu), t0=270.0, time_constant=tau, mean_motion=omega,
                                        heat_capacity=c, time=t, breakpoints=[1.0, 2.5 + 2 * np.pi])
    np.testing.assert_allclose(given, by_hand, rtol=0, atol=1e-10)


def test_default_times_are_361_over_one_period():
    omega, tau, c, a = 1e-3, 900.0, 921.6, 7.0
    exact = linear_periodic_temperature(lambda nu: a * np.cos(nu), t0=270.0, time_constant=tau, mean_motion=omega,
                                        heat_capacity=c)
    t = np.linspace(0.0, 2 * np.pi / omega, 361)
    psi = np.arctan(omega * tau)
    np.testing.assert_allclose(exact, 270.0 + a * tau / (c * np.sqrt(1 + (omega * tau) ** 2)) * np.cos(omega * t - psi),
                               rtol=0, atol=1e-12)


@pytest.mark.parametrize("periods_per_tau", [1000.0, 5000.0])
def test_many_time_constants_per_orbit_follow_eq_37(periods_per_tau):
    # P/τ above 600 splits the scan into several blocks; P/τ = 5000 needs 2500 panels.
    omega, c, a = 1e-3, 921.6, 7.0
    tau = 2 * np.pi / omega / periods_per_tau
    t = np.linspace(0.0, 2 * np.pi / omega, 41)
    exact = linear_periodic_temperature(lambda nu: a * np.cos(nu), t0=270.0, time_constant=tau, mean_motion=omega,
                                        heat_capacity=c, time=t)
    psi = np.arctan(omega * tau)
    amplitude = a * tau / (c * np.sqrt(1 + (omega * tau) ** 2))
    np.testing.assert_allclose(exact - 270.0, amplitude * np.cos(omega * t - psi), rtol=0, atol=1e-9 * amplitude)


def test_a_load_returning_nan_is_named():
    with pytest.raises(ValueError) as error:
        linear_periodic_temperature(lambda nu: nu * np.nan, t0=270.0, time_constant=900.0, mean_motion=1e-3)
    assert str(error.value).startswith("load(true_anomaly) must be finite (no NaN or infinity), got array of shape")


def test_load_modes_defaults_are_beta_zero_and_256_modes():
    modes = load_modes(SC)
    assert modes.n_modes == 256
    assert modes.q0 == pytest.approx(ct.orbit_heat_load(SC, R, 0.0).mean, rel=1e-12)


def test_compare_linear_grid(paper):
    period = paper.periodic.period
    load = ct.orbit_heat_load(SC, R, 0.0)
    assert paper.time[0] == 0.0 and paper.time[-1] == pytest.approx(period, rel=1e-15)
    assert np.all(np.isclose(np.linspace(0.0, period, 721)[:, None], paper.time[None, :], rtol=0, atol=1e-9).any(1))
    assert np.all(np.isclose((load.breakpoints * period / (2 * np.pi))[:, None], paper.time[None, :],
                             rtol=0, atol=1e-9).any(1))
    np.testing.assert_allclose(paper.true_anomaly, 2 * np.pi * paper.time / period, rtol=1e-15)
    assert paper.heat_capacity == k.HEAT_CAPACITY
    two = compare_linear(SC, R, samples=2)
    assert two.time[0] == 0.0 and two.time[-1] == pytest.approx(period, rel=1e-15)


def test_mode_sum_uses_the_heat_capacity_given():
    # Half the paper's C: the 256-mode sum stays within its truncation error of the exact solution.
    exact = compare_linear(SC, R, heat_capacity=460.8)
    summed = compare_linear(SC, R, heat_capacity=460.8, modes=load_modes(SC, R, 0.0, 256))
    assert summed.heat_capacity == 460.8
    assert np.abs(summed.linear - exact.linear).max() < 0.05
