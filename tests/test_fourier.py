"""Fourier modes of Q_tot and the linear response (Eqs 33–40): exact on synthetic
signals, against a direct solve of the linear Eq 31, and against the nonlinear periodic
temperature of Eq 1 (Fig 9b, Jensen's δ < 0)."""

import dataclasses

import numpy as np
import pytest
from scipy.integrate import solve_ivp

import cubesat_thermal as ct
from cubesat_thermal.fourier import FourierSeries, fourier_coefficients, jensen_gap, linear_response
from cubesat_thermal.orbit_load import orbit_heat_load
from cubesat_thermal.thermal import periodic_temperature

R = 7110e3
A_TRUE = np.array([3.0, -1.5, 0.0, 0.25, 0.7])
B_TRUE = np.array([0.5, 2.0, -0.3, 0.0, 0.1])


def _synthetic(nu):
    n = np.arange(1, 6)
    return 10.0 + np.cos(np.multiply.outer(nu, n)) @ A_TRUE + np.sin(np.multiply.outer(nu, n)) @ B_TRUE


def _lopsided():
    """Libertad 2 with a dark front and a bright rear: Q(ν) is no longer even in ν."""
    faces = [dataclasses.replace(f, absorptivity={"front": 0.9, "rear": 0.1}.get(f.name, f.absorptivity))
             for f in ct.libertad2().faces]
    return ct.Spacecraft(tuple(faces))


def _linear_eq31_direct(load, t0, tau, heat_capacity, times):
    """The periodic solution of Eq 31, dT*/dt = −T*/τ + Q*(t)/C, by DOP853 split at the
    breakpoints: one period from T* = 0, then the periodic start x0 = T*(P)/(1 − e^{−P/τ})."""
    omega, q0 = load.mean_motion, load.mean
    edges = load.breakpoints / omega

    def march(x):
        out = []
        for j, (a, b) in enumerate(zip(edges[:-1], edges[1:])):
            sol = solve_ivp(lambda t, y, j=j: -y / tau + (load(omega * t, piece=j) - q0) / heat_capacity, (a, b), [x],
                            method="DOP853", rtol=1e-11, atol=1e-11, dense_output=True)
            pick = (times >= a) & ((times < b) | (j == len(edges) - 2))
            out.append(sol.sol(times[pick])[0])
            x = sol.y[0, -1]
        return x, np.concatenate(out)

    end, _ = march(0.0)
    return march(end / (1.0 - np.exp(-load.period / tau)))[1]


@pytest.fixture(scope="module")
def paper_case():
    sc = ct.libertad2()
    load = orbit_heat_load(sc, R, 0.0)
    periodic = periodic_temperature(sc, R, 0.0)
    return load, periodic


def test_uniform_samples_recover_a_trigonometric_signal_exactly():
    nu = np.arange(32) * 2 * np.pi / 32
    series = fourier_coefficients(_synthetic(nu), 7)
    assert series.q0 == pytest.approx(10.0, abs=1e-12)
    np.testing.assert_allclose(series.cosine, np.append(A_TRUE, [0, 0]), atol=1e-12)
    np.testing.assert_allclose(series.sine, np.append(B_TRUE, [0, 0]), atol=1e-12)
    np.testing.assert_allclose(series.evaluate(np.linspace(0, 7, 50)), _synthetic(np.linspace(0, 7, 50)), atol=1e-12)


def test_a_callable_is_integrated_exactly_too():
    series = fourier_coefficients(_synthetic, 5, breakpoints=[1.0, 2.5])
    assert series.q0 == pytest.approx(10.0, abs=1e-12)
    np.testing.assert_allclose(series.cosine, A_TRUE, atol=1e-12)
    np.testing.assert_allclose(series.sine, B_TRUE, atol=1e-12)


def test_orbit_load_coefficients_are_exact_despite_the_eclipse_jumps(paper_case):
    load, _ = paper_case
    series = fourier_coefficients(load, 3)
    assert series.q0 == pytest.approx(load.mean, abs=1e-9)           # Eq 29 = the closed form
    assert np.abs(series.sine).max() < 1e-9                          # β = 0: Q* is even (Eq 33)
    # a_1 by hand-independent brute force: 200 000 midpoint samples (error O(1e-5 W))
    nu = (np.arange(200_000) + 0.5) * 2 * np.pi / 200_000
    a1 = 2 * np.mean(load(nu) * np.cos(nu))
    assert series.cosine[0] == pytest.approx(a1, abs=1e-4)
    # whereas 360 uniform samples carry the O(1/M) error of the jumps
    coarse = fourier_coefficients(load(np.arange(360) * 2 * np.pi / 360), 3)
    assert abs(coarse.q0 - series.q0) > 0.02


def test_three_mode_swing_is_the_nonlinear_swing(paper_case):
    # Fig 9b: T_2 (modes 0, 1, 2) captures the amplitude of the oscillation.
    load, periodic = paper_case
    series = fourier_coefficients(load, 2)
    response = linear_response(series, t0=periodic.t0, time_constant=periodic.time_constant,
                               mean_motion=load.mean_motion, time=periodic.time)
    swing_linear = np.ptp(response.partial_sum(2))
    swing_nonlinear = periodic.t_max - periodic.t_min
    assert swing_linear == pytest.approx(swing_nonlinear, abs=0.3)
    assert response.cosine_amplitudes[0] == pytest.approx(series.cosine[0] * periodic.time_constant / (
        ct.HEAT_CAPACITY * np.hypot(1, load.mean_motion * periodic.time_constant)), rel=1e-12)   # Eq 38
    np.testing.assert_allclose(response.phases, np.arctan(np.array([1, 2]) * load.mean_motion * periodic.time_constant))
    assert np.degrees(response.phases[0]) == pytest.approx(76.4, abs=0.1)
    assert response.partial_sums.shape == (3, len(periodic.time))
    np.testing.assert_allclose(response.partial_sum(0), periodic.t0)


def test_the_orbit_mean_lies_below_t0(paper_case):
    # Eq 40 and Jensen: δ = T̄ − T0 < 0, whereas the linear modes average to T0 exactly.
    load, periodic = paper_case
    delta = periodic.jensen_gap
    assert delta < 0
    assert delta == pytest.approx(jensen_gap(periodic.time, periodic.temperature, periodic.t0), abs=1e-3)
    # Second order: T0⁴ = mean (T0 + T*)⁴ gives δ ≈ −(3/2) mean(T*²) / T0.
    times = np.linspace(0, periodic.period, 4001)
    star = periodic.temperature_at(times) - periodic.time_average
    estimate = -1.5 * np.trapezoid(star**2, times) / periodic.period / periodic.t0
    assert delta == pytest.approx(estimate, rel=0.05)
    assert -1.0 < delta < -0.7
    response = linear_response(fourier_coefficients(load, 20), t0=periodic.t0,
                               time_constant=periodic.time_constant, mean_motion=load.mean_motion,
                               time=np.linspace(0, load.period, 1001))
    assert jensen_gap(response.time, response.partial_sum(20), periodic.t0) == pytest.approx(0.0, abs=1e-3)


@pytest.mark.parametrize("spacecraft, beta, even", [(ct.libertad2(), 0.0, True), (_lopsided(), 0.5, False)],
                         ids=["paper", "lopsided"])
def test_linear_modes_converge_to_the_direct_solution_of_eq_31(spacecraft, beta, even):
    load = orbit_heat_load(spacecraft, R, beta)
    periodic = periodic_temperature(spacecraft, R, beta)
    times = np.linspace(0, load.period, 721)
    direct = _linear_eq31_direct(load, periodic.t0, periodic.time_constant, ct.HEAT_CAPACITY, times)
    series = fourier_coefficients(load, 50)
    # Libertad 2's loads are even in ν at every β (front and rear alike); the lopsided
    # one's are not, and its sine terms matter.
    assert (np.abs(series.sine).max() < 1e-9) if even else (np.abs(series.sine).max() > 0.1)
    response = linear_response(series, t0=periodic.t0, time_constant=periodic.time_constant,
                               mean_motion=load.mean_motion, time=times)
    errors = [np.abs(response.partial_sum(m) - periodic.t0 - direct).max() for m in (2, 5, 10, 20, 50)]
    assert all(later < earlier for earlier, later in zip(errors, errors[1:]))
    assert errors[-1] < 0.15 and errors[-1] < errors[0] / 10
    rms = np.sqrt(np.mean((response.partial_sum(50) - periodic.t0 - direct) ** 2))
    assert rms < 0.03


def test_linear_and_nonlinear_solutions_are_close_but_not_equal(paper_case):
    load, periodic = paper_case
    response = linear_response(fourier_coefficients(load, 50), t0=periodic.t0, time_constant=periodic.time_constant,
                               mean_motion=load.mean_motion, time=periodic.time)
    gap = response.partial_sum(50) - periodic.temperature
    assert 0.3 < np.abs(gap).max() < 3.0                 # the T⁴ nonlinearity at ±18 K
    assert np.mean(gap) > 0                               # T_2 "slightly above" T (Fig 9b)


# ---------------------------------------------------------------------- bad input

@pytest.mark.parametrize("bad", [0, -3, 2.5, float("nan"), True, "3"])
def test_bad_mode_count_is_rejected(bad):
    with pytest.raises(ValueError, match="n_modes"):
        fourier_coefficients(np.ones(16), bad)


def test_bad_samples_and_parameters_are_rejected():
    with pytest.raises(ValueError, match="more than"):
        fourier_coefficients(np.ones(6), 3)
    with pytest.raises(ValueError, match="total_load"):
        fourier_coefficients(np.array([1.0, np.nan, 2.0, 3.0, 4.0]), 1)
    with pytest.raises(ValueError, match="1-D"):
        fourier_coefficients(np.ones((4, 4)), 1)
    series = FourierSeries(1.0, np.array([1.0]), np.array([0.0]))
    for name, kwargs in [("time_constant", dict(time_constant=-1.0)), ("t0", dict(t0=0.0)),
                         ("mean_motion", dict(mean_motion=float("nan"))), ("heat_capacity", dict(heat_capacity=0.0))]:
        args = dict(t0=270.0, time_constant=3900.0, mean_motion=1e-3) | kwargs
        with pytest.raises(ValueError, match=name):
            linear_response(series, **args)
    with pytest.raises(ValueError, match="FourierSeries"):
        linear_response([1.0, 2.0], t0=270.0, time_constant=3900.0, mean_motion=1e-3)
    with pytest.raises(ValueError, match="t0"):
        jensen_gap([0.0, 1.0], [270.0, 271.0], -1.0)


def _series():
    return fourier_coefficients(_synthetic(np.linspace(0.0, 2 * np.pi, 16, endpoint=False)), 3)


_BASE = {"t0": 270.0, "time_constant": 3900.0, "mean_motion": 1e-3, "heat_capacity": 921.6}


@pytest.mark.parametrize("call, message", [
    (lambda: fourier_coefficients([1.0] * 16, 0), "n_modes must be an integer >= 1, got 0"),
    (lambda: fourier_coefficients([1.0] * 16, True), "n_modes must be an integer >= 1, got True"),
    (lambda: fourier_coefficients([[1.0] * 16], 2),
     "total_load must be a 1-D array of samples or a callable, got shape (1, 16)"),
    (lambda: fourier_coefficients([1.0] * 6, 3),
     "total_load must have more than 2 n_modes = 6 samples for n_modes = 3, got 6"),
    (lambda: fourier_coefficients([np.nan] * 16, 2),
     "total_load must be finite (no NaN or infinity), got array of shape (16,)"),
    (lambda: fourier_coefficients(lambda nu: nu[:3], 2),
     "total_load must return one value per true anomaly, got shape (3,)"),
    (lambda: fourier_coefficients(lambda nu: nu * np.nan, 2),
     "total_load(true_anomaly) must be finite (no NaN or infinity), got array of shape (1536,)"),
    (lambda: fourier_coefficients(np.cos, 2, breakpoints=[np.inf]),
     "breakpoints must be finite (no NaN or infinity), got [inf]"),
    (lambda: _series().evaluate([np.nan]), "true_anomaly must be finite (no NaN or infinity), got [nan]"),
    (lambda: _series().evaluate(0.0, 0), "n_modes must be an integer >= 1, got 0"),
    (lambda: linear_response(_series(), **_BASE).partial_sum(4), "n_modes must be an integer in [0, 3], got 4"),
    (lambda: linear_response(_series(), **_BASE).partial_sum(-1), "n_modes must be an integer in [0, 3], got -1"),
    (lambda: linear_response(_series(), **_BASE).partial_sum(True),
     "n_modes must be an integer in [0, 3], got True"),
    (lambda: linear_response("x", **_BASE), "coefficients must be a FourierSeries (see fourier_coefficients), got str"),
    (lambda: linear_response(_series(), **(_BASE | {"t0": 0.0})), "t0 must lie in (0, inf) K, got 0.0"),
    (lambda: linear_response(_series(), **(_BASE | {"time_constant": 0.0})),
     "time_constant must lie in (0, inf) s, got 0.0"),
    (lambda: linear_response(_series(), **(_BASE | {"mean_motion": 0.0})),
     "mean_motion must lie in (0, inf) rad/s, got 0.0"),
    (lambda: linear_response(_series(), **(_BASE | {"heat_capacity": 0.0})),
     "heat_capacity must lie in (0, inf) J/K, got 0.0"),
    (lambda: linear_response(_series(), time=[[0.0]], **_BASE),
     "time must be a 1-D array of times in s, got shape (1, 1)"),
    (lambda: linear_response(_series(), time=[np.nan], **_BASE), "time must be finite (no NaN or infinity), got [nan]"),
    (lambda: jensen_gap([0, 1.0], [1.0], 270.0), "time must be a 1-D increasing array spanning one period and "
     "temperature the same shape, got shapes (2,) and (1,)"),
    (lambda: jensen_gap([1.0, 0.0], [1.0, 2.0], 10.0), "time must be a 1-D increasing array spanning one period and "
     "temperature the same shape, got shapes (2,) and (2,)"),
    (lambda: jensen_gap([0, 1.0], [1.0, 2.0], 0.0), "t0 must lie in (0, inf) K, got 0.0"),
    (lambda: jensen_gap([0, 1.0], [np.nan, 2.0], 10.0),
     "temperature must be finite (no NaN or infinity), got [nan, 2.0]"),
    (lambda: jensen_gap([np.nan, 1.0], [1.0, 2.0], 10.0), "time must be finite (no NaN or infinity), got [nan, 1.0]"),
])
def test_bad_input_messages_in_full(call, message):
    with pytest.raises(ValueError) as error:
        call()
    assert str(error.value) == message


def test_linear_response_defaults_to_361_times_over_one_period():
    load = orbit_heat_load(ct.libertad2(), ct.ORBIT_RADIUS, 0.0)
    coefficients = fourier_coefficients(load, 5)
    omega = ct.CircularOrbit(ct.ORBIT_RADIUS).mean_motion
    r = linear_response(coefficients, t0=270.0, time_constant=3900.0, mean_motion=omega)
    np.testing.assert_allclose(r.time, np.linspace(0.0, 2 * np.pi / omega, 361), rtol=1e-15, atol=0)


def test_jensen_gap_refuses_a_repeated_time():
    with pytest.raises(ValueError, match="time"):
        jensen_gap(np.array([0.0, 1.0, 1.0, 2.0]), np.array([270.0, 271.0, 271.0, 272.0]), 270.0)


def test_many_modes_against_an_adaptive_quadrature():
    # 60 modes need more than the default 96 panels (4 per mode): the highest
    # coefficient against scipy's quad, piece by piece between the breakpoints.
    from scipy.integrate import quad

    load = orbit_heat_load(ct.libertad2(), ct.ORBIT_RADIUS, 0.0)
    series = fourier_coefficients(load, 60)
    n, pieces = 60, load.breakpoints
    a_n = sum(quad(lambda nu: float(load(nu)) * np.cos(n * nu), a, b, limit=400, epsabs=1e-11)[0]
              for a, b in zip(pieces[:-1], pieces[1:])) / np.pi
    assert series.cosine[-1] == pytest.approx(a_n, abs=1e-8)


def test_jensen_gap_of_two_samples():
    # the trapezoid over [0, P] of a straight line: its mean minus T0
    assert jensen_gap(np.array([0.0, 10.0]), np.array([270.0, 272.0]), 270.5) == pytest.approx(0.5, abs=1e-12)
