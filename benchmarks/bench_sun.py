"""Speed of the Sun (Appendix A) and of β over a year (Eqs 41-45)."""

from datetime import datetime

import numpy as np

from cubesat_thermal import CircularOrbit
from cubesat_thermal.seasons import beta_angle
from cubesat_thermal.sun import julian_date, sun_right_ascension_declination

LAUNCH = datetime(2019, 4, 19)
ORBIT = CircularOrbit(7110e3, inclination=np.radians(98.0), raan=np.radians(184.0))
DAYS = np.arange(365.0)
JULIAN_DATES = julian_date(LAUNCH) + DAYS
DAYS_FINE = np.arange(0.0, 365.0, 0.01)


def cases():
    yield ("sun_right_ascension_declination, 365 dates",
           lambda: sun_right_ascension_declination(JULIAN_DATES),
           "budget 1 ms (a widget redraw is well under a second)")
    yield ("beta_angle, 365 days",
           lambda: beta_angle(DAYS, ORBIT, LAUNCH),
           "budget 1 ms; Fig 13 at one point a day")
    yield ("beta_angle, 36500 days (0.01-day steps)",
           lambda: beta_angle(DAYS_FINE, ORBIT, LAUNCH),
           "100x the 365-day case; should scale about linearly")
