"""Julian date, the Sun of Appendix A (Eqs A1-A7, 45) and β (Eqs 41-44): known values,
geometry and input checks. The comparisons with an ephemeris are in
test_against_astropy.py."""

import datetime as dt
from datetime import date, datetime, timedelta, timezone

import numpy as np
import pytest
from scipy import optimize

from cubesat_thermal import CircularOrbit, sun
from cubesat_thermal import constants as k
from cubesat_thermal.environment import Environment
from cubesat_thermal.seasons import beta_angle
from cubesat_thermal.sun import (
    JULIAN_DATE_MAX,
    JULIAN_DATE_MIN,
    OBLIQUITY,
    julian_date,
    solar_vector,
    sun_ecliptic_longitude,
    sun_mean_anomaly,
    sun_right_ascension_declination,
)

LAUNCH = datetime(2019, 4, 19)
JD0 = julian_date(LAUNCH)
E = sun.EARTH_ORBIT_ECCENTRICITY
DEG = np.pi / 180.0


# --- Julian date ------------------------------------------------------------------------

@pytest.mark.parametrize("when, expected", [
    (datetime(2000, 1, 1, 12), 2451545.0),                 # J2000.0
    (datetime(2019, 4, 19), 2458592.5),                    # the paper's launch
    (datetime(1957, 10, 4, 19, 26, 24), 2436116.31),       # Meeus (1998) ex. 7.a
    (datetime(1987, 6, 19, 12), 2446966.0),                # Meeus, table 7.a
    (datetime(1988, 1, 27), 2447187.5),                    # Meeus, table 7.a
    (datetime(1600, 1, 1), 2305447.5),                     # Meeus, table 7.a
    (datetime(1582, 10, 15), 2299160.5),                   # first Gregorian day
    (datetime(1996, 10, 26, 14, 20), 2450383.09722222),    # Vallado (1997) ex. 1-5
])
def test_julian_date_known_values(when, expected):
    assert julian_date(when) == pytest.approx(expected, abs=1e-8)


def test_julian_date_returns_a_float_for_one_datetime():
    assert isinstance(julian_date(LAUNCH), float)


def test_julian_date_converts_timezones_to_utc():
    bogota = timezone(timedelta(hours=-5))
    assert julian_date(datetime(2019, 4, 18, 19, tzinfo=bogota)) == 2458592.5
    assert julian_date(datetime(2019, 4, 19, tzinfo=timezone.utc)) == 2458592.5


def test_julian_date_of_sequences_keeps_their_shape():
    grid = [[LAUNCH + timedelta(days=d + 0.25 * h) for h in range(4)] for d in range(3)]
    jd = julian_date(grid)
    assert jd.shape == (3, 4)
    np.testing.assert_allclose(jd, 2458592.5 + np.arange(3)[:, None] + 0.25 * np.arange(4), atol=1e-9)
    stamps = np.array(["2019-04-19T00:00", "2000-01-01T12:00"], dtype="datetime64[s]")
    np.testing.assert_array_equal(julian_date(stamps), [2458592.5, 2451545.0])


def test_julian_date_keeps_fractions_of_a_second():
    step = julian_date(LAUNCH + timedelta(milliseconds=1500)) - julian_date(LAUNCH)
    assert step == pytest.approx(1.5 / 86400.0, abs=1e-9)    # float spacing: 4.7e-10 days


@pytest.mark.parametrize("bad", [
    "2019-04-19", 2458592.5, None, date(2019, 4, 19), [], [LAUNCH, "tomorrow"],
    np.datetime64("NaT"), np.array(["2019-04-19", "NaT"], dtype="datetime64[D]"),
])
def test_julian_date_rejects_what_is_not_a_datetime(bad):
    with pytest.raises(ValueError, match="when"):
        julian_date(bad)


# --- Appendix A -------------------------------------------------------------------------

def test_mean_anomaly_is_table_a1_at_j2000_and_advances_at_its_rate():
    assert float(sun_mean_anomaly(2451545.0)) == pytest.approx(357.588 * DEG, abs=1e-12)
    assert float(sun_mean_anomaly(2451555.0)) == pytest.approx((357.588 + 9.8560025 - 360) * DEG, abs=1e-12)
    anomaly = sun_mean_anomaly(np.linspace(JULIAN_DATE_MIN, JULIAN_DATE_MAX, 1001))
    assert np.all((anomaly >= 0.0) & (anomaly < 2 * np.pi))


def test_solar_vector_is_a_unit_vector_with_the_shape_of_jd():
    jd = 2458592.5 + np.arange(24.0).reshape(2, 3, 4) * 15.2
    vector = solar_vector(jd)
    assert vector.shape == (2, 3, 4, 3)
    np.testing.assert_allclose(np.linalg.norm(vector, axis=-1), 1.0, atol=1e-14)
    assert solar_vector(2458592.5).shape == (3,)


def test_solar_vector_is_eq_45():
    jd = 2458592.5 + np.arange(0.0, 365.0, 7.0)
    right_ascension, declination = sun_right_ascension_declination(jd)
    vector = solar_vector(jd)
    np.testing.assert_allclose(vector[:, 2], np.sin(declination), atol=1e-15)
    np.testing.assert_allclose(np.arctan2(vector[:, 1], vector[:, 0]) % (2 * np.pi), right_ascension, atol=1e-12)


def test_right_ascension_is_in_the_quadrant_of_the_ecliptic_longitude():
    jd = 2458592.5 + np.arange(0.0, 366.0, 0.5)
    right_ascension, _ = sun_right_ascension_declination(jd)
    longitude = sun_ecliptic_longitude(jd)
    assert np.all((right_ascension >= 0.0) & (right_ascension < 2 * np.pi))
    np.testing.assert_array_equal(np.floor(right_ascension / (np.pi / 2)), np.floor(longitude / (np.pi / 2)))
    # and Eq A1 itself: tan Ω_s = cos E tan λ_ecl
    np.testing.assert_allclose(np.tan(right_ascension), np.cos(OBLIQUITY) * np.tan(longitude), rtol=1e-9, atol=1e-9)


@pytest.mark.parametrize("instant, right_ascension_deg, declination_deg", [
    (datetime(2019, 3, 20, 21, 58), 0.0, 0.0),             # March equinox (USNO)
    (datetime(2019, 6, 21, 15, 54), 90.0, 23.439),         # June solstice
    (datetime(2019, 9, 23, 7, 50), 180.0, 0.0),            # September equinox
    (datetime(2019, 12, 22, 4, 19), 270.0, -23.439),       # December solstice
])
def test_sun_at_the_equinoxes_and_solstices_of_2019(instant, right_ascension_deg, declination_deg):
    right_ascension, declination = sun_right_ascension_declination(julian_date(instant))
    ra_error = (np.degrees(right_ascension) - right_ascension_deg + 180.0) % 360.0 - 180.0
    assert abs(ra_error) < 0.02
    assert abs(np.degrees(declination) - declination_deg) < 0.01


def test_declination_on_the_dates_of_the_solstice_and_equinox():
    _, june = sun_right_ascension_declination(julian_date(datetime(2019, 6, 21)))
    assert np.degrees(june) == pytest.approx(23.44, abs=0.01)
    _, march = sun_right_ascension_declination(julian_date(datetime(2019, 3, 20)))
    # 22 h before the equinox the Sun is still south of the equator, by ≈ 0.4°/day × 22 h
    assert -0.5 < np.degrees(march) < -0.25


@pytest.mark.parametrize("bad", [
    np.nan, np.inf, -np.inf, [2458592.5, np.nan],
    JULIAN_DATE_MIN - 1.0, JULIAN_DATE_MAX + 1.0, 0.0,
    "2458592.5x", None,
])
def test_sun_rejects_bad_julian_dates(bad):
    for function in (sun_right_ascension_declination, solar_vector, sun_mean_anomaly):
        with pytest.raises(ValueError, match="jd"):
            function(bad)


def test_out_of_range_message_names_the_range():
    pattern = r"jd must lie in \[2433282\.5, 2470172\.5\].*1950-01-01.*2051-01-01.*got 2400000\.0"
    with pytest.raises(ValueError, match=pattern):
        sun_right_ascension_declination(2.4e6)


# --- β (Eqs 41-44) ------------------------------------------------------------------------

def paper_orbit(**changes):
    parameters = dict(radius=7110e3, inclination=98.0 * DEG, raan=184.0 * DEG) | changes
    return CircularOrbit(**parameters)


def test_beta_has_the_shape_of_days_and_is_an_angle():
    days = np.arange(0.0, 365.0, 0.25).reshape(4, -1)
    beta = beta_angle(days, paper_orbit(), LAUNCH)
    assert beta.shape == days.shape
    assert np.all(np.abs(beta) <= np.pi / 2)
    assert beta_angle(0.0, paper_orbit(), LAUNCH).shape == ()


def test_beta_never_leaves_plus_minus_90_degrees():
    rng = np.random.default_rng(1)
    days = np.linspace(0.0, 3650.0, 400)
    for inclination, raan in rng.uniform([0.0, 0.0], [np.pi, 2 * np.pi], size=(50, 2)):
        beta = beta_angle(days, paper_orbit(inclination=inclination, raan=raan), LAUNCH)
        assert np.all(np.isfinite(beta)) and np.all(np.abs(beta) <= np.pi / 2)


def test_polar_orbit_with_the_sun_in_its_plane_has_zero_beta():
    right_ascension, _ = sun_right_ascension_declination(julian_date(LAUNCH))
    orbit = paper_orbit(inclination=np.pi / 2, raan=float(right_ascension))
    assert abs(float(beta_angle(0.0, orbit, LAUNCH))) < 1e-12
    # the node opposite puts the Sun in the plane too
    opposite = paper_orbit(inclination=np.pi / 2, raan=float(right_ascension) + np.pi)
    assert abs(float(beta_angle(0.0, opposite, LAUNCH))) < 1e-12


@pytest.mark.parametrize("raan_deg", [0.0, 30.0, 60.0, 90.0])
def test_polar_orbit_at_the_march_equinox_has_beta_equal_to_raan(raan_deg):
    """Fig 14: for i = 90° and ŝ = û₁, β = Ω."""
    equinox = datetime(2019, 3, 20, 21, 58)
    beta = beta_angle(0.0, paper_orbit(inclination=np.pi / 2, raan=raan_deg * DEG), equinox)
    assert np.degrees(beta) == pytest.approx(raan_deg, abs=0.02)


def test_polar_orbit_beta_is_asin_cos_declination_sin_of_the_node_offset():
    days = np.arange(0.0, 365.0, 3.0)
    orbit = paper_orbit(inclination=np.pi / 2, raan=40.0 * DEG)
    right_ascension, declination = sun_right_ascension_declination(julian_date(LAUNCH) + days)
    expected = np.arcsin(np.cos(declination) * np.sin(orbit.raan - right_ascension))
    np.testing.assert_allclose(beta_angle(days, orbit, LAUNCH), expected, atol=1e-12)


def test_nodal_regression_rate_of_the_paper_orbit():
    assert np.degrees(paper_orbit().nodal_regression_rate) * 86400.0 == pytest.approx(-0.948, abs=5e-4)


def beta_with_node_rate_deg(days, node_rate_deg_per_day):
    """β with the node written as Ω₀ + rate·t, straight from Eqs 41 and 42."""
    raan = (184.0 + node_rate_deg_per_day * days) * DEG
    i = 98.0 * DEG
    normal = np.stack([np.sin(i) * np.sin(raan), -np.sin(i) * np.cos(raan), np.full_like(raan, np.cos(i))], axis=-1)
    sun = solar_vector(julian_date(LAUNCH) + days)
    return np.degrees(np.arcsin(np.sum(sun * normal, axis=-1)))


def test_the_node_moves_east_by_0948_degrees_a_day():
    days = np.arange(0.0, 365.0, 1.0)
    beta = np.degrees(beta_angle(days, paper_orbit(), LAUNCH))
    eastward = beta_with_node_rate_deg(days, +0.948)
    westward = beta_with_node_rate_deg(days, -0.948)
    frozen = beta_with_node_rate_deg(days, 0.0)
    # 0.948 is Ω̇ rounded: the nodes part by < 0.0001°/day × 365 days
    assert np.max(np.abs(beta - eastward)) < 0.05
    assert np.max(np.abs(beta - westward)) > 10.0
    assert np.max(np.abs(beta - frozen)) > 10.0


@pytest.mark.parametrize("days, match", [
    (-1.0, "days"), (np.nan, "days"), ([0.0, np.inf], "days"), ("one", "days"),
    (12000.0, r"days must lie in \[0, 1[0-9.e+]*\]"),
])
def test_beta_rejects_bad_days(days, match):
    with pytest.raises(ValueError, match=match):
        beta_angle(days, paper_orbit(), LAUNCH)


@pytest.mark.parametrize("orbit, launch, match", [
    ("polar", LAUNCH, "orbit"),
    (None, LAUNCH, "orbit"),
    (CircularOrbit(7110e3), "2019-04-19", "launch"),
    (CircularOrbit(7110e3), date(2019, 4, 19), "launch"),
    (CircularOrbit(7110e3), [LAUNCH, LAUNCH], "launch"),
    (CircularOrbit(7110e3), datetime(1949, 12, 31), "launch"),
    (CircularOrbit(7110e3), datetime(2051, 1, 2), "launch"),
])
def test_beta_rejects_bad_orbit_and_launch(orbit, launch, match):
    with pytest.raises(ValueError, match=match):
        beta_angle([0.0, 1.0], orbit, launch)


def test_ecliptic_to_equatorial_is_eqs_a1_a2():
    from cubesat_thermal.sun import OBLIQUITY, ecliptic_to_equatorial
    lam = np.radians([0.0, 60.0, 90.0, 200.0])
    ra, dec = ecliptic_to_equatorial(lam)
    np.testing.assert_allclose(np.cos(ra) * np.sin(lam) * np.cos(OBLIQUITY), np.sin(ra) * np.cos(lam),
                               atol=1e-15)                                                  # Eq A1
    assert np.all(np.cos(ra - lam) > 0)                                                     # λ's quadrant
    np.testing.assert_allclose(np.sin(dec), np.sin(OBLIQUITY) * np.sin(lam), atol=1e-15)     # Eq A2
    assert np.degrees(dec[2]) == pytest.approx(23.439)
    with pytest.raises(ValueError, match="obliquity"):
        ecliptic_to_equatorial(0.0, 3.0)


def test_equinoxes_and_solstices_of_the_mission_year():
    from cubesat_thermal.constants import LAUNCH_DATE
    from cubesat_thermal.sun import equinoxes_and_solstices
    events = equinoxes_and_solstices(np.arange(0.0, 365.25, 0.25), LAUNCH_DATE)
    names = [name for _, name in events]
    assert names == ["June solstice", "September equinox", "December solstice", "March equinox"]
    dates = [LAUNCH_DATE + timedelta(days=day) for day, _ in events]
    assert [(d.month, d.day) for d in dates[1::2]] == [(9, 23), (3, 20)]           # 2019-09-23, 2020-03-20
    with pytest.raises(ValueError, match="days"):
        equinoxes_and_solstices([0.0, 1.0], LAUNCH_DATE)


# the Earth–Sun distance and the solar irradiance

def test_distance_series_against_keplers_equation():
    jd = JD0 + np.linspace(0.0, 365.0, 2001)
    mean_anomaly = sun.sun_mean_anomaly(jd)
    eccentric = np.array([optimize.brentq(lambda x, m=m: x - E * np.sin(x) - m, m - 0.1, m + 0.1)
                          for m in mean_anomaly])
    exact = 1.0 - E * np.cos(eccentric)                            # r/a = 1 − e cos E
    np.testing.assert_allclose(sun.earth_sun_distance(jd), exact, atol=4e-6)     # below e³
    assert sun.earth_sun_distance(jd).min() == pytest.approx(1 - E, abs=1e-6)
    assert sun.earth_sun_distance(jd).max() == pytest.approx(1 + E, abs=1e-6)


def test_irradiance_swings_by_three_point_four_percent():
    jd = JD0 + np.arange(0.0, 366.0, 0.1)
    irradiance = sun.solar_irradiance(jd)
    assert irradiance.max() / k.SOLAR_CONSTANT - 1 == pytest.approx(0.0343, abs=2e-4)    # Anderson et al. 2001: +3.4 %
    assert irradiance.min() / k.SOLAR_CONSTANT - 1 == pytest.approx(-0.0326, abs=2e-4)   # and −3.3 %
    assert irradiance.max() == pytest.approx(k.SOLAR_CONSTANT / (1 - E) ** 2, rel=1e-6)
    # The year's mean of (a/r)² is 1/√(1 − e²).
    year = JD0 + np.linspace(0.0, 365.2596, 20001)[:-1]                 # one anomalistic year
    assert sun.solar_irradiance(year).mean() / k.SOLAR_CONSTANT == pytest.approx(1 / np.sqrt(1 - E * E), abs=2e-6)
    assert sun.solar_irradiance(JD0, mean_irradiance=1361.0) == pytest.approx(1361.0 / sun.earth_sun_distance(JD0)**2)


def test_perihelion_in_early_january_and_aphelion_in_early_july():
    days = np.arange(0.0, 366.0, 0.05)
    r = sun.earth_sun_distance(JD0 + days)
    perihelion = LAUNCH + dt.timedelta(days=float(days[np.argmin(r)]))
    aphelion = LAUNCH + dt.timedelta(days=float(days[np.argmax(r)]))
    # The true dates (Moon included): 2020-01-05 07:48 UTC and 2019-07-04 22:11 UTC.
    assert abs((perihelion - dt.datetime(2020, 1, 5, 7, 48)).total_seconds()) < 2 * 86400
    assert abs((aphelion - dt.datetime(2019, 7, 4, 22, 11)).total_seconds()) < 2 * 86400


def test_distance_against_astropy():
    astropy = pytest.importorskip("astropy")
    from astropy.coordinates import get_body, solar_system_ephemeris
    from astropy.time import Time
    from astropy.utils import iers

    jd = 2458484.5 + np.arange(0.0, 731.0, 3.0)                         # 2019 and 2020
    with iers.conf.set_temp("auto_download", False), iers.conf.set_temp("auto_max_age", None), \
            solar_system_ephemeris.set("builtin"):
        distance = get_body("sun", Time(jd, format="jd", scale="utc")).distance.to_value("au")
    assert astropy.__version__
    np.testing.assert_allclose(sun.earth_sun_distance(jd), distance, atol=1e-4)


def test_bad_dates_and_irradiance_scale_are_rejected():
    with pytest.raises(ValueError, match="jd"):
        sun.earth_sun_distance(2400000.5)
    with pytest.raises(ValueError, match="mean_irradiance"):
        sun.solar_irradiance(JD0, mean_irradiance=0.0)
    with pytest.raises(ValueError, match="mean_irradiance"):
        sun.solar_irradiance(JD0, mean_irradiance=float("nan"))
    with pytest.raises(ValueError, match="single Julian date"):
        sun.environment_on(JD0 + np.arange(3.0))
    day = sun.environment_on(JD0 + 260.0, Environment.cold())
    assert day.albedo == Environment.cold().albedo
    assert day.solar_irradiance == pytest.approx(float(sun.solar_irradiance(JD0 + 260.0, 1322.0)), rel=1e-15)


_APPENDIX_A_RANGE = ("must lie in [2433282.5, 2470172.5] days, the Julian dates of 1950-01-01 0 h and 2051-01-01 0 h "
                     "UTC between which Appendix A holds, got ")
_NOT_A_DATETIME = "when must be a datetime (UTC; naive is taken as UTC) or a sequence of them, got "


@pytest.mark.parametrize("call, message", [
    (lambda: sun.julian_date("2020-01-01"), _NOT_A_DATETIME + "'2020-01-01'"),
    (lambda: sun.julian_date(5), _NOT_A_DATETIME + "5"),
    (lambda: sun.julian_date([datetime(2020, 1, 1), 3]), _NOT_A_DATETIME + "3"),
    (lambda: sun.julian_date(np.datetime64("NaT")), _NOT_A_DATETIME + "np.datetime64('NaT','generic')"),
    (lambda: sun.julian_date(np.array(["NaT"], dtype="datetime64[s]")),
     "when must not contain NaT (not-a-time), got array(['NaT'], dtype='datetime64[s]')"),
    (lambda: sun.julian_date([]), "when must hold at least one datetime, got []"),
    (lambda: sun.check_julian_date(2433282.0), "jd " + _APPENDIX_A_RANGE + "2433282.0"),
    (lambda: sun.check_julian_date(2470173.0, "when"), "when " + _APPENDIX_A_RANGE + "2470173.0"),
    (lambda: sun.ecliptic_to_equatorial(0.1, 2.0), "obliquity must lie in [-pi/2, pi/2] rad, got 2.0"),
    (lambda: sun.ecliptic_to_equatorial(0.1, -2.0), "obliquity must lie in [-pi/2, pi/2] rad, got -2.0"),
    (lambda: sun.ecliptic_to_equatorial(np.nan), "ecliptic_longitude must be finite (no NaN or infinity), got nan"),
    (lambda: sun.solar_irradiance(2458592.5, 0.0), "mean_irradiance must lie in (0, inf) W/m², got 0.0"),
    (lambda: sun.environment_on([2458592.5]), "jd must be a single Julian date, got an array of shape (1,)"),
    (lambda: sun.environment_on(np.nan), "jd must be finite (no NaN or infinity), got nan"),
    (lambda: sun.equinoxes_and_solstices([0.0, 1.0], datetime(2020, 1, 1)),
     "days must be a 1-D increasing array of at least 3 days, got array([0., 1.])"),
    (lambda: sun.equinoxes_and_solstices([0.0, 2.0, 1.0], datetime(2020, 1, 1)),
     "days must be a 1-D increasing array of at least 3 days, got array([0., 2., 1.])"),
])
def test_bad_input_messages_in_full(call, message):
    with pytest.raises(ValueError) as error:
        call()
    assert str(error.value) == message


def test_the_ends_of_appendix_a_are_allowed():
    np.testing.assert_array_equal(sun.check_julian_date([sun.JULIAN_DATE_MIN, sun.JULIAN_DATE_MAX]),
                                  [2433282.5, 2470172.5])
    # An obliquity of ±90° is the largest allowed: the ecliptic through the poles, δ = ±λ.
    ra, dec = sun.ecliptic_to_equatorial(0.3, np.pi / 2)
    assert float(dec) == pytest.approx(0.3, abs=1e-15)


def test_an_aware_date_is_read_in_utc_whatever_the_local_zone(monkeypatch):
    import time

    noon_utc = datetime(2019, 4, 19, 12, 0, tzinfo=timezone.utc)
    in_tokyo = noon_utc.astimezone(timezone(timedelta(hours=9)))
    try:
        monkeypatch.setenv("TZ", "EST+5")                  # a machine whose clock is not on UTC
        time.tzset()
        assert sun.julian_date(in_tokyo) == sun.julian_date(datetime(2019, 4, 19, 12, 0))
        assert sun.julian_date(in_tokyo) == pytest.approx(2458593.0, abs=1e-9)
    finally:
        monkeypatch.undo()
        time.tzset()


def test_a_bad_obliquity_is_named():
    with pytest.raises(ValueError) as error:
        sun.ecliptic_to_equatorial(1.0, np.nan)
    assert str(error.value) == "obliquity must be finite (no NaN or infinity), got nan"


def test_julian_date_across_a_century_that_is_not_a_leap_year():
    # 2100 is not a leap year: the Gregorian correction (Meeus, ch. 7) changes there.
    assert sun.julian_date(datetime(2100, 3, 1)) == 2488128.5
    assert sun.julian_date(datetime(2100, 2, 28)) == 2488127.5
    assert isinstance(sun.julian_date(datetime(2000, 1, 1, 12)), float)


def test_an_obliquity_of_minus_ninety_degrees_is_allowed():
    ra, dec = sun.ecliptic_to_equatorial(1.0, -np.pi / 2)
    assert np.isfinite(ra) and float(dec) == pytest.approx(-1.0, abs=1e-12)      # sin δ = sin ε sin λ


def test_the_solstices_of_the_mission_year_within_a_sample():
    # 2019-06-21 15:54 UTC and 2019-12-22 04:19 UTC; samples every 6 h find them to within 4 h.
    from cubesat_thermal.constants import LAUNCH_DATE
    from cubesat_thermal.sun import equinoxes_and_solstices

    events = dict((name, day) for day, name in equinoxes_and_solstices(np.arange(0.0, 365.25, 0.25), LAUNCH_DATE))
    for name, instant in (("June solstice", datetime(2019, 6, 21, 15, 54)),
                          ("December solstice", datetime(2019, 12, 22, 4, 19))):
        found = LAUNCH_DATE + timedelta(days=events[name])
        assert abs((found - instant).total_seconds()) < 4 * 3600
