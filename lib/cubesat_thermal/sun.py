"""The Sun seen from the Earth's centre: Julian date, the low-precision algorithm of
the paper's Appendix A (Fitzpatrick 2010), and the solar vector ŝ (Eq 45).

>>> from datetime import datetime
>>> import numpy as np
>>> from cubesat_thermal.sun import julian_date, sun_right_ascension_declination
>>> jd = julian_date(datetime(2019, 4, 19))          # the paper's launch, 0 h UTC
>>> jd
2458592.5
>>> right_ascension, declination = sun_right_ascension_declination(jd)
>>> round(float(np.degrees(right_ascension)), 2), round(float(np.degrees(declination)), 2)
(26.63, 11.0)

The right ascension Ω_s and declination δ_s come out in the paper's geocentric
equatorial coordinate system (GECS), whose û₁ points to the vernal equinox *of date*:
they agree with an ephemeris expressed on the true equator and equinox of date (astropy's
``TETE``) to about 0.01°, not with one on the J2000 axes (``GCRS``/ICRS), which differ by
the precession since 2000 (about 0.27° in right ascension in 2019).

Validity. The linear mean elements of Table A1 and the fixed obliquity E = 23.439° are
fits around the J2000 epoch; the Astronomical Almanac quotes its almost identical
low-precision formulas as good to 0.01° between 1950 and 2050. Against astropy (ERFA's
epv00 ephemeris, frame TETE) these formulas stay within 0.015° in right ascension and
0.010° in declination over 1950-2050, and within 0.0097° and 0.0047° over 2019-2020
(tests/test_against_astropy.py); most of what is left is the nutation (up to 0.005°)
and the fixed obliquity, neither of which the algorithm models. The functions here
accept Julian dates from 1950-01-01 0 h to 2051-01-01 0 h (``JULIAN_DATE_MIN`` to
``JULIAN_DATE_MAX``) and raise ``ValueError`` outside. Time t' is taken as UTC: the
≈ 70 s between UTC and the uniform time scale (TT) the elements really use moves the Sun
by 0.0008°, well inside the algorithm's accuracy.
"""

import datetime as _dt

import numpy as np

from ._validation import _shown, real_array, scalar
from .constants import SOLAR_CONSTANT, TWO_PI

__all__ = ["EARTH_ORBIT_ECCENTRICITY", "J2000", "JULIAN_DATE_MAX", "JULIAN_DATE_MIN", "MEAN_ANOMALY_AT_EPOCH",
           "MEAN_ANOMALY_RATE", "MEAN_LONGITUDE_AT_EPOCH", "MEAN_LONGITUDE_RATE", "OBLIQUITY", "check_julian_date",
           "earth_sun_distance", "ecliptic_to_equatorial", "environment_on", "equinoxes_and_solstices", "julian_date",
           "solar_irradiance", "solar_vector", "sun_ecliptic_longitude", "sun_mean_anomaly", "sun_mean_longitude",
           "sun_right_ascension_declination"]

# --- Appendix A, Table A1 (Fitzpatrick 2010), and Eq A1-A2 (Vallado 1997) ---------------

#: Reference epoch t'_ep of the mean elements: J2000.0, 2000-01-01 12:00, Julian date.
J2000 = 2451545.0

#: Sun's mean anomaly at J2000, M_ep, rad (Table A1: 357.588°).
MEAN_ANOMALY_AT_EPOCH = np.radians(357.588)

#: Rate Ṁ of the Sun's mean anomaly, rad per day (Table A1: 0.98560025°/day).
MEAN_ANOMALY_RATE = np.radians(0.98560025)

#: Sun's mean ecliptic longitude at J2000, L_ep, rad (Table A1: 280.458°).
MEAN_LONGITUDE_AT_EPOCH = np.radians(280.458)

#: Rate L̇ of the Sun's mean ecliptic longitude, rad per day (Table A1: 0.98564735°/day).
MEAN_LONGITUDE_RATE = np.radians(0.98564735)

#: Eccentricity e_E of the Earth's (the Sun's apparent) orbit (Table A1: 0.016711).
EARTH_ORBIT_ECCENTRICITY = 0.016711

#: Obliquity of the ecliptic E, rad (Appendix A: 23.439°, Vallado 1997).
OBLIQUITY = np.radians(23.439)

#: Validity range of Appendix A, Julian date: 1950-01-01 0 h UTC ...
JULIAN_DATE_MIN = 2433282.5
#: ... to 2051-01-01 0 h UTC (years 1950-2050 inclusive).
JULIAN_DATE_MAX = 2470172.5

_MICROSECONDS_PER_DAY = 86400 * 10**6


# --- Julian date -----------------------------------------------------------------------

def _as_datetime64(name, value):
    """One datetime (naive = UTC, aware converted to UTC) or numpy datetime64, as
    ``datetime64[us]``."""
    if isinstance(value, _dt.datetime):
        if value.tzinfo is not None and value.utcoffset() is not None:
            value = value.astimezone(_dt.timezone.utc).replace(tzinfo=None)
        else:
            value = value.replace(tzinfo=None)
        return np.datetime64(value, "us")
    if isinstance(value, np.datetime64) and not np.isnat(value):
        return value.astype("datetime64[us]")
    raise ValueError(
        f"{name} must be a datetime (UTC; naive is taken as UTC) or a sequence of them, "
        f"got {value!r}"
    )


def _datetime64_array(name, when):
    """``when`` as an array of ``datetime64[us]`` (UTC), any shape."""
    if isinstance(when, (_dt.datetime, np.datetime64)):
        return np.asarray(_as_datetime64(name, when))
    if isinstance(when, np.ndarray) and np.issubdtype(when.dtype, np.datetime64):
        if np.any(np.isnat(when)):
            raise ValueError(f"{name} must not contain NaT (not-a-time), got {_shown(when)}")
        return when.astype("datetime64[us]")
    if isinstance(when, (str, bytes)) or not np.iterable(when):
        raise ValueError(
            f"{name} must be a datetime (UTC; naive is taken as UTC) or a sequence of them, "
            f"got {when!r}"
        )
    objects = np.asarray(when, dtype=object)
    if objects.size == 0:
        raise ValueError(f"{name} must hold at least one datetime, got {when!r}")
    flat = [_as_datetime64(name, item) for item in objects.ravel()]
    return np.array(flat, dtype="datetime64[us]").reshape(objects.shape)


def julian_date(when):
    """Julian date t' (days) of a UTC instant: a float, or an array for a sequence.

    ``when`` is a ``datetime.datetime`` (naive is taken as UTC; timezone-aware is
    converted to UTC), a ``numpy.datetime64`` (taken as UTC), or a sequence or array of
    them (any shape). The Gregorian-calendar algorithm of Meeus (1998, ch. 7), the
    same as Vallado (1997, alg. 14) where both apply. Exact to the microsecond before the
    final float, whose spacing near 2.46e6 is 5e-10 days (40 µs). The Julian date
    of the paper's launch instant, 2019-04-19 0 h UTC, is 2458592.5; J2000.0 is 2451545.0.
    UTC leap seconds (23:59:60) cannot be represented by ``datetime``.
    """
    stamps = _datetime64_array("when", when)
    year = stamps.astype("datetime64[Y]").astype(np.int64) + 1970
    month_index = stamps.astype("datetime64[M]").astype(np.int64)
    month = month_index % 12 + 1
    day = (stamps.astype("datetime64[D]") - stamps.astype("datetime64[M]")).astype(np.int64) + 1
    microseconds = (stamps - stamps.astype("datetime64[D]")).astype(np.int64)

    # Meeus: January and February count as months 13 and 14 of the previous year.
    early = month <= 2
    year = np.where(early, year - 1, year)
    month = np.where(early, month + 12, month)
    century = year // 100
    gregorian = 2 - century + century // 4
    whole = (
        np.floor(365.25 * (year + 4716)).astype(np.int64)
        + np.floor(30.6001 * (month + 1)).astype(np.int64)
        + day + gregorian
    )
    # whole - 1524.5 is the Julian date of 0 h; add the fraction of the day separately so
    # that no precision is lost in the large integer part.
    jd = (whole - 1524) - 0.5 + microseconds / _MICROSECONDS_PER_DAY
    return float(jd) if jd.ndim == 0 else jd


# --- Appendix A ------------------------------------------------------------------------

def check_julian_date(jd, name="jd"):
    """Julian date(s) inside the validity range of Appendix A, as a float array."""
    value, jd = jd, real_array(name, jd)
    if np.any(jd < JULIAN_DATE_MIN) or np.any(jd > JULIAN_DATE_MAX):
        raise ValueError(
            f"{name} must lie in [{JULIAN_DATE_MIN}, {JULIAN_DATE_MAX}] days, the Julian dates of "
            f"1950-01-01 0 h and 2051-01-01 0 h UTC between which Appendix A holds, got {_shown(value)}"
        )
    return jd


def sun_mean_anomaly(jd):
    """Sun's mean anomaly M = M_ep + Ṁ (t' − t'_ep) (Appendix Eq A4), rad in [0, 2π).

    ``jd`` is the Julian date t' (days), any shape, within 1950-2050.
    """
    jd = check_julian_date(jd)
    return np.mod(MEAN_ANOMALY_AT_EPOCH + MEAN_ANOMALY_RATE * (jd - J2000), TWO_PI)


def sun_mean_longitude(jd):
    """Sun's mean ecliptic longitude L = L_ep + L̇ (t' − t'_ep) (Appendix Eq A7), rad in
    [0, 2π). ``jd`` is the Julian date (days), any shape, within 1950-2050."""
    jd = check_julian_date(jd)
    return np.mod(MEAN_LONGITUDE_AT_EPOCH + MEAN_LONGITUDE_RATE * (jd - J2000), TWO_PI)


def sun_ecliptic_longitude(jd):
    """Sun's ecliptic longitude λ_ecl = L + 2e_E sin M + (5/4) e_E² sin 2M (Appendix
    Eq A6, with Eqs A4 and A7), rad in [0, 2π).

    ``jd`` is the Julian date (days), any shape, within 1950-2050.
    """
    mean_anomaly = sun_mean_anomaly(jd)
    e = EARTH_ORBIT_ECCENTRICITY
    longitude = (
        sun_mean_longitude(jd)
        + 2.0 * e * np.sin(mean_anomaly)
        + 1.25 * e**2 * np.sin(2.0 * mean_anomaly)
    )
    return np.mod(longitude, TWO_PI)


def sun_right_ascension_declination(jd):
    """Sun's right ascension Ω_s and declination δ_s, rad (Appendix Eqs A1-A7).

    Ω_s = atan(cos E tan λ_ecl) in the quadrant of λ_ecl (Eq A1, computed with atan2),
    returned in [0, 2π); δ_s = asin(sin E sin λ_ecl) (Eq A2), in [−E, E]; λ_ecl from
    Eq A6. ``jd`` is the Julian date (days), any shape, within 1950-2050; both results
    have the shape of ``jd``. Accurate to about 0.01° against the true equator and
    equinox of date.
    """
    return ecliptic_to_equatorial(sun_ecliptic_longitude(jd))


def ecliptic_to_equatorial(ecliptic_longitude, obliquity=OBLIQUITY):
    """Right ascension Ω_s and declination δ_s, rad, of a point on the ecliptic at
    longitude λ_ecl (rad, any shape) for the obliquity E (rad, default Appendix A's
    23.439°): Ω_s = atan(cos E tan λ_ecl) in the quadrant of λ_ecl (Eq A1, by atan2),
    in [0, 2π); δ_s = asin(sin E sin λ_ecl) (Eq A2), in [−E, E].

    >>> import numpy as np
    >>> ra, dec = ecliptic_to_equatorial(np.radians(60.0))
    >>> round(float(np.degrees(ra)), 2), round(float(np.degrees(dec)), 2)
    (57.82, 20.15)
    """
    longitude = real_array("ecliptic_longitude", ecliptic_longitude)
    obliquity = float(real_array("obliquity", obliquity))
    if not -np.pi / 2 <= obliquity <= np.pi / 2:
        raise ValueError(f"obliquity must lie in [-pi/2, pi/2] rad, got {obliquity!r}")
    sin_longitude = np.sin(longitude)
    right_ascension = np.mod(np.arctan2(np.cos(obliquity) * sin_longitude, np.cos(longitude)), TWO_PI)
    declination = np.arcsin(np.sin(obliquity) * sin_longitude)
    return right_ascension, declination


def solar_vector(jd):
    """Unit solar vector ŝ = cos δ_s cos Ω_s û₁ + cos δ_s sin Ω_s û₂ + sin δ_s û₃ (Eq 45)
    in the geocentric equatorial frame, dimensionless, shape ``jd.shape + (3,)``.

    ``jd`` is the Julian date (days), any shape, within 1950-2050.
    """
    right_ascension, declination = sun_right_ascension_declination(jd)
    cos_declination = np.cos(declination)
    return np.stack(
        [cos_declination * np.cos(right_ascension),
         cos_declination * np.sin(right_ascension),
         np.sin(declination)],
        axis=-1,
    )


# --- The Earth–Sun distance and the solar irradiance (beyond the paper) -----------------

def earth_sun_distance(jd):
    """Earth–Sun distance r, au (in units of the semi-major axis a of the Earth's orbit),
    at Julian date ``jd`` (days, any shape, within 1950-2050).

    r/a = 1 − e cos E (E the eccentric anomaly) expanded in the eccentricity with
    Kepler's equation E = M + e sin M + (e²/2) sin 2M + …:
    r/a = 1 − e cos M − (e²/2)(cos 2M − 1) + O(e³), with e = e_E = 0.016711 and the mean
    anomaly M of Appendix Eq A4 (:func:`sun_mean_anomaly`, the same M the paper uses for
    the Sun's longitude). The dropped terms are below e³ ≈ 5e-6 au. The perihelion
    (M = 0, r = 1 − e = 0.98329 au) falls in early January, the aphelion (M = π,
    r = 1 + e) in early July. The Moon and the planets, which the mean elliptic orbit
    leaves out, move the true geocentric distance by up to about 1e-4 au (7e-5 au over
    2019-2020 against astropy's ephemeris, tests/test_real_sun.py) and the dates of
    perihelion and aphelion by a day or two.
    """
    mean_anomaly = sun_mean_anomaly(jd)
    e = EARTH_ORBIT_ECCENTRICITY
    return 1.0 - e * np.cos(mean_anomaly) - 0.5 * e**2 * (np.cos(2.0 * mean_anomaly) - 1.0)


def solar_irradiance(jd, mean_irradiance=SOLAR_CONSTANT):
    """Solar irradiance I_s(t) = I_s,0 (1 au / r)², W/m², at Julian date ``jd`` (days,
    any shape, within 1950-2050), r from :func:`earth_sun_distance`.

    ``mean_irradiance`` I_s,0 is the irradiance at 1 au (default 1367 W/m², Anderson et
    al. 2001, the value the paper holds fixed). The inverse-square law carries the
    ±1.7 % swing of r into the ±3.4 % swing of I_s (Anderson et al. 2001): from
    I_s,0/(1 − e)² = 1413.9 W/m² at perihelion in early January to
    I_s,0/(1 + e)² = 1322.4 W/m² at aphelion in early July. Over a year the mean of
    (a/r)² is 1/√(1 − e²) = 1.00014, so the mean irradiance is I_s,0 to 0.014 %.
    These are the perihelion and aphelion values of Gilmore (2002), 1414 and 1322 W/m²,
    that :meth:`~cubesat_thermal.environment.Environment.hot` and ``cold()`` use. For
    the yearly extremes under the real Sun pass :func:`environment_on` as the
    ``environment`` of :func:`~cubesat_thermal.seasons.yearly_extremes`.
    """
    mean_irradiance = scalar("mean_irradiance", mean_irradiance, 0.0, np.inf, low_open=True, unit="W/m²")
    return mean_irradiance / earth_sun_distance(jd) ** 2


def environment_on(jd, environment=None):
    """The :class:`~cubesat_thermal.environment.Environment` of the Julian date ``jd``
    (a single date, days): ``environment`` (default the paper's) with its solar
    irradiance, read as the value at 1 au, carried to the day's Earth–Sun distance by
    :func:`solar_irradiance`; albedo and Earth IR unchanged."""
    from .environment import PAPER, check_environment

    environment = PAPER if environment is None else check_environment(environment)
    jd = float(real_array("jd", jd)) if np.ndim(jd) == 0 else _single_date(jd)
    return environment.with_(solar_irradiance=float(solar_irradiance(jd, environment.solar_irradiance)))


def _single_date(jd):
    raise ValueError(f"jd must be a single Julian date, got an array of shape {np.shape(jd)}")


def equinoxes_and_solstices(days, launch):
    """The equinoxes and solstices within ``days`` (days after ``launch``, a UTC
    datetime; 1-D, increasing), found on the sampled declination δ_s (Eq A2): a list of
    (day, name) sorted by day, names "March equinox", "September equinox", "June
    solstice", "December solstice". An equinox is where δ_s changes sign (the day by
    linear interpolation between the samples); a solstice is the sample after which
    δ_s turns (to within one sampling step).

    >>> from datetime import datetime
    >>> import numpy as np
    >>> events = equinoxes_and_solstices(np.arange(0.0, 365.25, 0.25), datetime(2019, 4, 19))
    >>> [(round(day, 1), name) for day, name in events]
    [(63.8, 'June solstice'), (157.3, 'September equinox'), (247.2, 'December solstice'), (336.2, 'March equinox')]
    """
    days = real_array("days", days)
    if days.ndim != 1 or days.size < 3 or not np.all(np.diff(days) > 0):
        raise ValueError(f"days must be a 1-D increasing array of at least 3 days, got {_shown(days)}")
    _, dec = sun_right_ascension_declination(julian_date(launch) + days)
    dec_deg = np.degrees(dec)
    events = []
    for j in np.flatnonzero(np.sign(dec_deg[:-1]) != np.sign(dec_deg[1:])):
        day = days[j] - dec_deg[j] * (days[j + 1] - days[j]) / (dec_deg[j + 1] - dec_deg[j])
        events.append((float(day), "March equinox" if dec_deg[j + 1] > dec_deg[j] else "September equinox"))
    slope = np.diff(dec_deg)
    for j in np.flatnonzero(np.sign(slope[:-1]) != np.sign(slope[1:])):
        events.append((float(days[j + 1]), "June solstice" if dec_deg[j + 1] > 0 else "December solstice"))
    return sorted(events)
