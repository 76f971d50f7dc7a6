"""Orbits from altitude, inclination and LTAN: the node against the Sun's right ascension."""

from datetime import datetime

import numpy as np
import pytest

from cubesat_thermal import constants as k
from cubesat_thermal.orbit import CircularOrbit, ltan_of, mission_orbit, raan_from_ltan, sun_synchronous_inclination
from cubesat_thermal.seasons import beta_angle
from cubesat_thermal.sun import julian_date, sun_right_ascension_declination

EQUINOX = datetime(2026, 3, 20, 14, 46)          # March equinox 2026, about 14:46 UTC


@pytest.mark.parametrize("when", [datetime(2026, 1, 5), EQUINOX, datetime(2027, 8, 1, 6, 30)])
def test_ltan_noon_puts_the_node_at_the_suns_right_ascension(when):
    ra, _ = sun_right_ascension_declination(julian_date(when))
    assert raan_from_ltan("12:00", when) == pytest.approx(float(ra), abs=1e-12)
    assert raan_from_ltan(18.0, when) == pytest.approx(np.mod(float(ra) + np.pi / 2, 2 * np.pi), abs=1e-12)


def test_dawn_dusk_orbit_has_near_maximum_beta_at_the_equinox():
    orbit = mission_orbit(600e3, sun_synchronous=True, ltan="18:00", launch=EQUINOX)
    beta = float(beta_angle(0.0, orbit, EQUINOX))
    # sin β = cos δ sin i sin(Ω − Ω_s) + sin δ cos i with δ ≈ 0 and Ω − Ω_s = 90°: β = 180° − i.
    assert abs(np.degrees(beta)) == pytest.approx(180.0 - np.degrees(orbit.inclination), abs=0.05)
    assert abs(np.degrees(beta)) > 82.0
    noon = mission_orbit(600e3, sun_synchronous=True, ltan="12:00", launch=EQUINOX)
    assert abs(np.degrees(float(beta_angle(0.0, noon, EQUINOX)))) < 0.05


def test_sun_synchronous_orbit_keeps_its_local_time():
    orbit = mission_orbit(550e3, sun_synchronous=True, ltan=10.5, launch=EQUINOX)
    assert orbit.inclination == sun_synchronous_inclination(k.EARTH_RADIUS + 550e3)
    assert ltan_of(orbit, EQUINOX) == pytest.approx(10.5, abs=1e-9)
    # A year on, the node has turned with the mean Sun: the local time is back within the
    # equation of time (a quarter of an hour).
    later = CircularOrbit(orbit.radius, orbit.inclination, float(orbit.raan_at(365.25 * 86400.0)))
    assert ltan_of(later, datetime(2027, 3, 20, 20, 46)) == pytest.approx(10.5, abs=0.05)


def test_iss_like_orbit():
    orbit = mission_orbit(420e3, np.radians(51.6), raan=np.radians(40.0), launch=EQUINOX)
    assert orbit.altitude == pytest.approx(420e3) and orbit.raan == pytest.approx(np.radians(40.0))


@pytest.mark.parametrize("kwargs, words", [
    ({"ltan": 25.0}, "ltan must lie in [0, 24) hours"),
    ({"ltan": "10h30"}, "ltan must be hours in [0, 24) or a time 'HH:MM'"),
    ({"ltan": "10:75"}, "'HH:MM'"),
    ({"ltan": 10.0, "raan": 0.0}, "either raan or ltan"),
    ({"inclination": 1.0, "sun_synchronous": True}, "either inclination or sun_synchronous"),
    ({"inclination": None}, "give an inclination"),
    ({"altitude": -5.0}, "altitude must lie in (0, inf)"),
    ({"altitude": 8000e3, "inclination": None, "sun_synchronous": True}, "too high for a Sun-synchronous"),
])
def test_bad_orbits_name_the_parameter(kwargs, words):
    kwargs = {"altitude": 500e3, "inclination": 1.0, "launch": EQUINOX, **kwargs}
    with pytest.raises(ValueError) as error:
        mission_orbit(**kwargs)
    assert words in str(error.value)


@pytest.mark.parametrize("kwargs, message", [
    ({"altitude": -5.0}, "altitude must lie in (0, inf) m above Earth's radius, got -5.0"),
    ({"inclination": 4.0}, "inclination must lie in [0, 3.14159] rad, got 4.0"),
    ({"raan": np.nan}, "raan must be finite (no NaN or infinity), got nan"),
    ({"inclination": 1.0, "sun_synchronous": True}, "give either inclination or sun_synchronous=True, not both"),
    ({"inclination": None}, "give an inclination (rad in [0, pi]) or sun_synchronous=True"),
    ({"ltan": 10.0, "raan": 0.0}, "give either raan or ltan, not both"),
    ({"launch": "2026-03-20"}, "launch must be a datetime (UTC), got '2026-03-20'"),
    ({"altitude": 8000e3, "inclination": None, "sun_synchronous": True},
     "altitude 8e+06 m is too high for a Sun-synchronous orbit "
     "(J2 cannot turn the node with the Sun above about 5970 km)"),
])
def test_bad_orbit_messages_in_full(kwargs, message):
    kwargs = {"altitude": 500e3, "inclination": 1.0, "launch": EQUINOX, **kwargs}
    with pytest.raises(ValueError) as error:
        mission_orbit(**kwargs)
    assert str(error.value) == message


def test_no_node_given_means_raan_zero():
    assert mission_orbit(500e3, 1.0, launch=EQUINOX).raan == 0.0


@pytest.mark.parametrize("text, hours", [("10:30", 10.5), ("06:45", 6.75), ("23:59", 23 + 59 / 60)])
def test_ltan_text_is_hours_and_minutes(text, hours):
    # The same node as the hours given as a number: Ω = Ω_s + (LTAN − 12 h) 15°/h.
    ra, _ = sun_right_ascension_declination(julian_date(EQUINOX))
    expected = np.mod(float(ra) + np.radians(15.0) * (hours - 12.0), 2 * np.pi)
    assert raan_from_ltan(text, EQUINOX) == pytest.approx(expected, abs=1e-12)


@pytest.mark.parametrize("text", ["10:60", "10:-5", "24:00"])
def test_ltan_text_out_of_range(text):
    with pytest.raises(ValueError, match="ltan must"):
        raan_from_ltan(text, EQUINOX)
