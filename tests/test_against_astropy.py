"""The Sun of Appendix A, the Julian date and β checked against astropy.

astropy runs offline here: its ``builtin`` solar-system ephemeris is ERFA's ``epv00``
(VSOP87-based, shipped inside pyerfa, nothing to download), the IERS and leap-second
tables are the ones bundled with astropy (``astropy-iers-data``), and automatic
downloads are switched off for the duration of each test.

The paper's û₁ points to the vernal equinox *of date*, so the frame to compare with is
``TETE`` (true equator, true equinox of date). ``GCRS`` keeps the J2000 axes: in 2019
it is rotated from the frame of date by the precession since 2000, about 0.27° in right
ascension, so comparing with it would look like a 0.3° error in Appendix A.
"""

from datetime import datetime, timedelta, timezone

import numpy as np
import pytest
from astropy import units as u
from astropy.coordinates import TETE, get_body, solar_system_ephemeris
from astropy.time import Time
from astropy.utils import iers

from cubesat_thermal import CircularOrbit
from cubesat_thermal import constants as k
from cubesat_thermal.seasons import beta_angle
from cubesat_thermal.sun import julian_date, solar_vector, sun_right_ascension_declination

LAUNCH = datetime(2019, 4, 19)
LAUNCH_JD = 2458592.5

#: 2019-01-01 to 2020-12-31 every 5 days: 147 dates, both years, all seasons.
DATES_2019_2020 = 2458484.5 + np.arange(0.0, 731.0, 5.0)


@pytest.fixture(autouse=True)
def offline_astropy():
    """No downloads: bundled IERS tables, builtin (ERFA epv00) ephemeris."""
    with iers.conf.set_temp("auto_download", False), \
            iers.conf.set_temp("auto_max_age", None), \
            solar_system_ephemeris.set("builtin"):
        yield


def astropy_sun(jd, frame="tete"):
    """The Sun from the Earth's centre at UTC Julian dates ``jd``: (ra, dec) in degrees
    and the unit vector, in TETE (of date) or GCRS (J2000 axes)."""
    time = Time(jd, format="jd", scale="utc")
    sun = get_body("sun", time)                       # a GCRS coordinate
    if frame == "tete":
        sun = sun.transform_to(TETE(obstime=time))
    xyz = sun.cartesian.xyz.to_value(u.au).T
    return sun.ra.deg, sun.dec.deg, xyz / np.linalg.norm(xyz, axis=-1, keepdims=True)


def angle_difference_deg(a, b):
    """a − b wrapped into (−180°, 180°]."""
    return (np.asarray(a) - np.asarray(b) + 180.0) % 360.0 - 180.0


# --- Julian date ------------------------------------------------------------------------

@pytest.mark.parametrize("when", [
    datetime(2000, 1, 1, 12),
    datetime(2019, 4, 19),
    datetime(2019, 4, 19, 13, 47, 31, 123456),
    datetime(1950, 1, 1),
    datetime(2050, 12, 31, 23, 59, 59),
    datetime(2020, 2, 29, 6),
    datetime(1999, 12, 31, 23, 59, 59, 999999),
    datetime(2019, 4, 19, 5, 30, tzinfo=timezone(timedelta(hours=5, minutes=30))),
    datetime(2019, 3, 31, 20, 15, tzinfo=timezone(timedelta(hours=-7))),
    datetime(2021, 7, 4, 1, 2, 3, tzinfo=timezone.utc),
])
# ERFA calls UTC years before 1960 and beyond its leap-second table "dubious"; the
# calendar-to-Julian-date conversion it does for them is exact all the same.
@pytest.mark.filterwarnings("ignore:ERFA function:erfa.ErfaWarning")
def test_julian_date_matches_astropy(when):
    as_utc = when.astimezone(timezone.utc).replace(tzinfo=None) if when.tzinfo else when
    expected = Time(as_utc, scale="utc").jd
    assert abs(julian_date(when) - expected) < 1e-8


def test_julian_date_array_matches_astropy():
    start = datetime(2019, 4, 19)
    moments = [start + timedelta(days=37.25 * n, seconds=17 * n) for n in range(40)]
    got = julian_date(moments)
    expected = Time(moments, scale="utc").jd
    assert got.shape == (40,)
    assert np.max(np.abs(got - expected)) < 1e-8


# --- Sun position -----------------------------------------------------------------------

def test_appendix_a_agrees_with_tete_to_a_hundredth_of_a_degree():
    right_ascension, declination = sun_right_ascension_declination(DATES_2019_2020)
    ra_ref, dec_ref, _ = astropy_sun(DATES_2019_2020, "tete")
    ra_error = np.abs(angle_difference_deg(np.degrees(right_ascension), ra_ref))
    dec_error = np.abs(np.degrees(declination) - dec_ref)
    # measured: 0.0097° in right ascension, 0.0047° in declination
    assert ra_error.max() < 0.01, f"max RA difference {ra_error.max():.4f}°"
    assert dec_error.max() < 0.01, f"max declination difference {dec_error.max():.4f}°"
    # and not trivially: the errors are not all zero (a real comparison took place)
    assert ra_error.max() > 1e-4


def test_solar_vector_agrees_with_tete():
    _, _, reference = astropy_sun(DATES_2019_2020, "tete")
    cosine = np.sum(solar_vector(DATES_2019_2020) * reference, axis=-1)
    angle = np.degrees(np.arccos(np.clip(cosine, -1.0, 1.0)))
    # measured: 0.0101°; the angle combines both coordinate errors, each below 0.01°
    assert angle.max() < 0.012, f"max angle between solar vectors {angle.max():.4f}°"


def test_gcrs_is_the_wrong_reference_frame():
    """GCRS keeps the J2000 equinox: in 2019-2020 its right ascension of the Sun lags
    the of-date value by the precession since 2000 (≈ 50″/yr in longitude)."""
    right_ascension, _ = sun_right_ascension_declination(DATES_2019_2020)
    ra_gcrs, _, _ = astropy_sun(DATES_2019_2020, "gcrs")
    ra_tete, _, _ = astropy_sun(DATES_2019_2020, "tete")
    gcrs_error = angle_difference_deg(np.degrees(right_ascension), ra_gcrs)
    tete_error = angle_difference_deg(np.degrees(right_ascension), ra_tete)
    # measured: 0.24° to 0.32°, always positive (the equinox of date is ahead of J2000's)
    assert gcrs_error.min() > 0.2, f"min GCRS RA difference {gcrs_error.min():.3f}°"
    assert gcrs_error.max() < 0.4, f"max GCRS RA difference {gcrs_error.max():.3f}°"
    assert np.abs(tete_error).max() < 0.01


# --- β over the paper's year --------------------------------------------------------------

def paper_orbit():
    return CircularOrbit(7110e3, inclination=np.radians(98.0), raan=np.radians(184.0))


def reference_beta_deg(days, inclination_deg, raan0_deg, radius):
    """β from astropy's Sun (TETE) and Eqs 42-44 written out here, degrees."""
    mean_motion = np.sqrt(k.EARTH_MU / radius**3)
    rate = 1.5 * k.EARTH_J2 * (k.EARTH_RADIUS / radius) ** 2 * mean_motion * np.cos(np.radians(inclination_deg))
    raan = np.radians(raan0_deg) - rate * days * 86400.0           # Eq 43
    i = np.radians(inclination_deg)
    normal = np.stack([np.sin(i) * np.sin(raan), -np.sin(i) * np.cos(raan),
                       np.full_like(raan, np.cos(i))], axis=-1)   # Eq 42
    _, _, sun = astropy_sun(LAUNCH_JD + days, "tete")
    return np.degrees(np.arcsin(np.sum(sun * normal, axis=-1)))


def test_beta_over_the_paper_year_agrees_with_astropy():
    days = np.arange(0.0, 365.0, 0.5)
    beta = np.degrees(beta_angle(days, paper_orbit(), LAUNCH))
    reference = reference_beta_deg(days, 98.0, 184.0, 7110e3)
    error = np.abs(beta - reference)
    assert error.max() < 0.02, f"max β difference {error.max():.4f}°"


def test_beta_extremes_over_the_paper_year(record_property):
    """Where β is least and greatest in the year after launch, against astropy."""
    days = np.arange(0.0, 365.0 + 1e-9, 0.01)
    beta = np.degrees(beta_angle(days, paper_orbit(), LAUNCH))
    low, high = np.argmin(beta), np.argmax(beta)

    coarse = np.arange(0.0, 365.0 + 1e-9, 0.25)
    reference = reference_beta_deg(coarse, 98.0, 184.0, 7110e3)
    assert abs(beta[low] - reference.min()) < 0.02
    assert abs(beta[high] - reference.max()) < 0.02
    # β is flat at its extremes, so their days are known to a day or so only
    assert abs(days[low] - coarse[np.argmin(reference)]) < 2.0
    assert abs(days[high] - coarse[np.argmax(reference)]) < 2.0

    # measured: min 18.52° on day 35.0, max 38.49° on day 308.0
    assert 18.0 < beta[low] < 19.0 and 30.0 < days[low] < 40.0
    assert 38.0 < beta[high] < 39.0 and 300.0 < days[high] < 315.0
    for key, value in [("beta_min_deg", beta[low]), ("beta_min_day", days[low]),
                       ("beta_max_deg", beta[high]), ("beta_max_day", days[high])]:
        record_property(key, round(float(value), 3))
    print(f"\nβ over the year after 2019-04-19: min {beta[low]:.2f}° on day {days[low]:.2f}, "
          f"max {beta[high]:.2f}° on day {days[high]:.2f}")
