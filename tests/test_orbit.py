"""orbit.py against the paper's numbers: ξ ≈ 63.8° (Eq 4), P ≈ 99.4 min (Eq 10), the
eclipse arc and summary, the Sun-synchronous orbit, and bad input."""

import numpy as np
import pytest

import cubesat_thermal as ct
from cubesat_thermal import constants as k
from cubesat_thermal.orbit import (
    SUN_SYNCHRONOUS_RATE,
    CircularOrbit,
    check_betas,
    eclipse_arc,
    eclipse_half_arc,
    orbit_normal,
    orbit_summary,
    sun_synchronous_inclination,
)

ORBIT = CircularOrbit(k.ORBIT_RADIUS)


def test_paper_orbit():
    assert np.degrees(ORBIT.eclipse_half_angle) == pytest.approx(63.8, abs=0.05)     # ξ, Eq 4
    assert ORBIT.period / 60 == pytest.approx(99.4, abs=0.05)                        # P, Eq 10
    assert ORBIT.mean_motion == pytest.approx(np.sqrt(k.EARTH_MU / k.ORBIT_RADIUS**3))  # ω, Eq 9
    assert ORBIT.altitude == pytest.approx(732e3)


def test_eclipse_arc_is_pi_minus_and_plus_the_half_arc():
    entry, leave = eclipse_arc(k.ORBIT_RADIUS, 0.0)
    xi = ORBIT.eclipse_half_angle
    assert (entry, leave) == pytest.approx((np.pi - xi, np.pi + xi), abs=1e-12)
    w = eclipse_half_arc(k.ORBIT_RADIUS, 0.4)
    assert eclipse_arc(k.ORBIT_RADIUS, -0.4) == pytest.approx((np.pi - w, np.pi + w))
    assert eclipse_arc(k.ORBIT_RADIUS, xi + 1e-9) is None
    nu = np.linspace(entry + 1e-6, leave - 1e-6, 50)
    assert np.all(ct.in_eclipse(0.0, nu, k.ORBIT_RADIUS))


def test_orbit_summary_uses_the_eclipse_duration():
    s = orbit_summary(k.ORBIT_RADIUS)
    assert s["eclipse_duration"] == ORBIT.eclipse_duration(0.0)
    assert s["eclipse_duration"] / 60 == pytest.approx(35.2, abs=0.05)
    assert s["eclipse_fraction"] == pytest.approx(2 * s["xi"] / (2 * np.pi))
    assert s["period"] == ORBIT.period and s["omega"] == ORBIT.mean_motion


def test_sun_synchronous():
    assert np.degrees(sun_synchronous_inclination(k.ORBIT_RADIUS)) == pytest.approx(98.32, abs=0.005)
    assert np.degrees(SUN_SYNCHRONOUS_RATE) * 86400 == pytest.approx(-0.98564735, abs=1e-8)
    assert np.isnan(sun_synchronous_inclination(k.EARTH_RADIUS + 7000e3))


@pytest.mark.parametrize("call, name", [
    (lambda: CircularOrbit(6000e3), "radius"), (lambda: CircularOrbit(7e6, inclination=4.0), "inclination"),
    (lambda: eclipse_arc(7e6, 2.0), "beta"), (lambda: eclipse_arc(7e6, [0.0, 0.1]), "beta"),
    (lambda: orbit_summary(np.nan), "radius"), (lambda: sun_synchronous_inclination(1.0), "radius"),
])
def test_bad_input(call, name):
    with pytest.raises(ValueError, match=name):
        call()


def test_eclipse_arc_near_the_no_shadow_beta_is_the_closed_form():
    # cos w = cos ξ / cos β: at β = 60° the half arc is about 27.9°, less than a radian.
    beta = np.radians(60.0)
    cos_xi = np.sqrt(1.0 - (k.EARTH_RADIUS / k.ORBIT_RADIUS) ** 2)
    w = np.arccos(cos_xi / np.cos(beta))
    assert np.degrees(w) == pytest.approx(27.9, abs=0.05)
    assert eclipse_arc(k.ORBIT_RADIUS, beta) == pytest.approx((np.pi - w, np.pi + w), abs=1e-12)
    assert ORBIT.eclipse_duration(beta) == pytest.approx(2 * w / ORBIT.mean_motion, rel=1e-12)


def test_defaults_are_beta_zero_and_the_epoch():
    assert ORBIT.eclipse_duration() == pytest.approx(2 * ORBIT.eclipse_half_angle / ORBIT.mean_motion, rel=1e-12)
    tilted = CircularOrbit(k.ORBIT_RADIUS, 1.0, 0.3)       # Eq 42 at Ω = Ω₀
    expected = [np.sin(1.0) * np.sin(0.3), -np.sin(1.0) * np.cos(0.3), np.cos(1.0)]
    np.testing.assert_allclose(tilted.normal(), expected, atol=1e-15)


def test_orbit_normal_is_computed_in_double_precision():
    i, raan = np.float32(1.3), np.float32(0.7)
    i64, raan64 = float(i), float(raan)
    normal = orbit_normal(i, raan)
    assert normal.dtype == np.float64
    np.testing.assert_allclose(
        normal, [np.sin(i64) * np.sin(raan64), -np.sin(i64) * np.cos(raan64), np.cos(i64)], rtol=1e-14, atol=0)


def test_orbit_summary_radius_and_altitude():
    s = orbit_summary(k.ORBIT_RADIUS)
    assert s["radius"] == k.ORBIT_RADIUS
    assert s["altitude"] == pytest.approx(k.ORBIT_RADIUS - k.EARTH_RADIUS)


def test_too_high_for_sun_synchronous_gives_nan_without_a_warning():
    import warnings

    with warnings.catch_warnings():
        warnings.simplefilter("error")
        assert np.isnan(sun_synchronous_inclination(k.EARTH_RADIUS + 7000e3))
        assert np.isnan(sun_synchronous_inclination(k.EARTH_RADIUS + 50000e3))


def test_check_betas_accepts_the_closed_range_and_one_angle():
    np.testing.assert_array_equal(check_betas(0.3), [0.3])
    np.testing.assert_array_equal(check_betas([-np.pi / 2, -1.2, 0.0, np.pi / 2]), [-np.pi / 2, -1.2, 0.0, np.pi / 2])


@pytest.mark.parametrize("betas, message", [
    ([], "betas must hold at least one beta angle, rad in [-pi/2, pi/2], got an empty array"),
    ([[0.1, 0.2]], "betas must be a number or a 1-D array, got shape (1, 2)"),
    (2.0, "betas must lie in [-1.5708, 1.5708] rad, got array([2.])"),
    ([0.0, -2.0], "betas must lie in [-1.5708, 1.5708] rad, got array([ 0., -2.])"),
])
def test_check_betas_messages(betas, message):
    # The whole message: the parameter, the allowed range with its unit, the value.
    with pytest.raises(ValueError) as error:
        check_betas(betas)
    assert str(error.value) == message


@pytest.mark.parametrize("call, message", [
    (lambda: CircularOrbit(k.EARTH_RADIUS),
     "radius must lie in (6.378e+06, inf) m (Earth's radius is 6378 km), got 6378000.0"),
    (lambda: ct.eclipse_half_arc(7e6, -2.0), "beta must lie in [-1.5708, 1.5708] rad, got -2.0"),
    (lambda: CircularOrbit(7e6, -0.1), "inclination must lie in [0, 3.14159] rad, got -0.1"),
    (lambda: CircularOrbit(7e6, 1.0, np.inf), "raan must be finite (no NaN or infinity), got inf"),
    (lambda: ct.sun_direction_local(0.0, [[0.0]]), "true_anomaly must be a number or a 1-D array, got shape (1, 1)"),
    (lambda: ct.in_eclipse(0.0, [[0.0]], 7e6), "true_anomaly must be a number or a 1-D array, got shape (1, 1)"),
])
def test_bad_input_messages_in_full(call, message):
    # The radius must lie strictly above the Earth's surface: R = R_E is refused.
    with pytest.raises(ValueError) as error:
        call()
    assert str(error.value) == message


def test_eclipse_half_arc_vectorised_over_beta():
    # cos w = cos ξ / cos β below ξ, w = 0 from ξ on; a float for one β, an array for many.
    betas = np.radians([-90.0, -70.0, -30.0, 0.0, 20.0, 45.0, 63.0, 64.0, 90.0])
    cos_xi = np.sqrt(1.0 - (k.EARTH_RADIUS / k.ORBIT_RADIUS) ** 2)
    expected = np.arccos(np.minimum(cos_xi / np.cos(betas), 1.0))
    expected[np.cos(betas) <= cos_xi] = 0.0
    half = eclipse_half_arc(k.ORBIT_RADIUS, betas)
    assert isinstance(half, np.ndarray) and half.dtype == np.float64
    np.testing.assert_allclose(half, expected, atol=1e-12)
    assert isinstance(eclipse_half_arc(k.ORBIT_RADIUS, 0.2), float)
    assert eclipse_half_arc(k.ORBIT_RADIUS, 0.2) == pytest.approx(np.arccos(cos_xi / np.cos(0.2)), abs=1e-12)


def test_node_at_a_year_is_computed_in_double_precision():
    orbit = CircularOrbit(k.ORBIT_RADIUS, np.radians(98.3), 0.5)
    t = np.array([3.15576e7], dtype=np.float32)          # a year, exact in float32
    expected = 0.5 - orbit.nodal_regression_rate * 3.15576e7
    np.testing.assert_allclose(orbit.raan_at(t), [expected], rtol=1e-13)
