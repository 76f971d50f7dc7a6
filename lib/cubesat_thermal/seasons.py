"""The year of a mission: the β angle between the orbit plane and the Sun (Eqs 41-45).

>>> from datetime import datetime
>>> import numpy as np
>>> from cubesat_thermal import CircularOrbit
>>> from cubesat_thermal.seasons import beta_angle
>>> orbit = CircularOrbit(7110e3, inclination=np.radians(98), raan=np.radians(184))
>>> beta = beta_angle([0, 30, 60], orbit, launch=datetime(2019, 4, 19))
>>> np.round(np.degrees(beta), 1)
array([20.3, 18.6, 19.5])

Over a year the orbit normal l̂ turns with the node (J₂ nodal regression, Eqs 43-44:
about +0.948°/day, eastward, for i = 98°) while the Sun moves along the ecliptic
(Appendix A); β follows from their dot product.
"""

import datetime as _dt

import numpy as np

from . import constants as k
from ._validation import in_range
from .orbit import CircularOrbit
from .sun import JULIAN_DATE_MAX, JULIAN_DATE_MIN, julian_date, solar_vector


def beta_angle(days, orbit, launch):
    """β angle, rad in [−π/2, π/2], from sin β = ŝ · l̂ (Eq 41), at ``days`` after launch.

    ``days`` are days since ``launch`` (float, any shape, ≥ 0, and no later than the end
    of the validity range of the solar algorithm, 2051-01-01). ``orbit`` is a
    ``CircularOrbit`` whose ``raan`` is Ω₀ at ``launch``; ``launch`` a UTC ``datetime``
    (naive is taken as UTC). The orbit normal l̂ is Eq 42 with Ω(t) = Ω₀ − Ω̇ t (Eq 43)
    and Ω̇ from Eq 44; the solar vector ŝ is Eq 45 with the Sun's right ascension and
    declination from Appendix A at Julian date julian_date(launch) + days. The result
    has the shape of ``days``.
    """
    if not isinstance(orbit, CircularOrbit):
        raise ValueError(f"orbit must be a CircularOrbit, got {orbit!r}")
    if not isinstance(launch, _dt.datetime):
        raise ValueError(f"launch must be a datetime (UTC), got {launch!r}")
    launch_jd = julian_date(launch)
    if not JULIAN_DATE_MIN <= launch_jd <= JULIAN_DATE_MAX:
        raise ValueError(
            f"launch must lie between 1950-01-01 0 h and 2051-01-01 0 h UTC, where the solar "
            f"algorithm (Appendix A) holds, got {launch!r}"
        )
    days = in_range("days", days, 0.0, JULIAN_DATE_MAX - launch_jd,
                    unit="days after launch (the solar algorithm holds up to 2051-01-01)")
    sun = solar_vector(launch_jd + days)
    normal = orbit.normal(days * k.SECONDS_PER_DAY)
    sine = np.clip(np.sum(sun * normal, axis=-1), -1.0, 1.0)
    return np.arcsin(sine)
