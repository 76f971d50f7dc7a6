"""Explorers of chapter 08: the J₂ drift of the orbit's node against the yearly motion of
the Sun.

>>> import numpy as np
>>> from cubesat_thermal.widgets import OrbitSunExplorer
>>> explorer = OrbitSunExplorer(draw=False)
>>> round(float(np.degrees(explorer.state["rate"]) * 86400), 3)      # paper's sign, °/day
-0.948
>>> explorer.controls["altitude"].value = 0.0
>>> explorer.state is None
True
"""

import datetime as _dt

import numpy as np

from .. import constants as k
from ..constants import LAUNCH_DATE as LAUNCH
from ..orbit import SUN_SYNCHRONOUS_RATE, CircularOrbit, sun_synchronous_inclination
from ..plots.orbit_sun import OrbitSunLive
from ..seasons import beta_angle
from ..sun import julian_date, sun_right_ascension_declination
from ..units import altitude_km, radius_from_altitude_km, wrap_degrees
from .base import Explorer, slider

__all__ = ["OrbitSunExplorer"]

#: How close Ω̇ must come to the Sun-synchronous −L̇ for the explorer to call the orbit
#: Sun-synchronous: 1 %, a drift against the mean Sun below 3.6° a year.
SUN_SYNCHRONOUS_TOLERANCE = 0.01


class OrbitSunExplorer(Explorer):
    """Three sliders: the inclination i (°), the altitude (km above R_E, from −100 km so
    that the orbits the model rejects can be reached) and a date, in days after the
    launch (2019-04-19 0 h UTC by default). Shows the nodal regression rate Ω̇ (Eq 44, in
    the paper's sign, °/day), whether the orbit is Sun-synchronous (Ω̇ = −L̇ to 1 %) and the
    inclination that would make it so, the Sun's Ω_s and δ_s on the date (Appendix A),
    the node Ω and β on that date (Eqs 41-43); redraws Ω(t) and Ω_s(t) over a year and
    their difference. The RAAN at launch Ω₀ (rad) is fixed, the paper's 184° by default.
    The Sun over the year does not depend on a slider and is computed once."""

    title = "Inclination, altitude and date → nodal regression Ω̇, the Sun's Ω_s and δ_s"

    def __init__(self, inclination=98.0, altitude=altitude_km(k.ORBIT_RADIUS), day=0.0, raan=np.radians(184.0),
                 launch=LAUNCH, year_days=None, draw=True):
        if not isinstance(launch, _dt.datetime):
            raise ValueError(f"launch must be a datetime (UTC), got {launch!r}")
        year_days = np.arange(0.0, 366.0) if year_days is None else year_days
        self.raan0 = float(raan)
        self.launch = launch
        self.launch_jd = julian_date(launch)
        self.year_days = np.asarray(year_days, dtype=float)
        self.year_sun_ra, self.year_sun_dec = sun_right_ascension_declination(self.launch_jd + self.year_days)
        controls = {
            "inclination": slider("inclination i", inclination, 0.0, 180.0, 0.1, "°", readout_format=".1f"),
            "altitude": slider("orbit altitude", altitude, -100.0, 2000.0, 1.0, "km", readout_format=".0f"),
            "day": slider(f"date, days after {launch:%Y-%m-%d}", day, 0.0, float(self.year_days[-1]), 1.0, "days",
                          readout_format=".0f"),
        }
        super().__init__(controls, draw=draw)

    def compute(self, inclination, altitude, day):
        """Sliders (°, km, days) → the numbers (SI: rad, rad/s, m). A radius at or below
        Earth's raises the library's ValueError."""
        orbit = CircularOrbit(radius_from_altitude_km(altitude), np.radians(inclination), self.raan0)
        rate = orbit.nodal_regression_rate
        sun_ra, sun_dec = sun_right_ascension_declination(self.launch_jd + float(day))
        raan_year = orbit.raan_at(self.year_days * k.SECONDS_PER_DAY)
        return {
            "radius": orbit.radius,
            "inclination": orbit.inclination,
            "rate": rate,
            "sun_synchronous": bool(abs(rate - SUN_SYNCHRONOUS_RATE) <= SUN_SYNCHRONOUS_TOLERANCE
                                    * abs(SUN_SYNCHRONOUS_RATE)),
            "sun_synchronous_inclination": sun_synchronous_inclination(orbit.radius),
            "drift": SUN_SYNCHRONOUS_RATE - rate,      # d(Ω − mean Sun)/dt, rad/s
            "day": float(day),
            "date": self.launch + _dt.timedelta(days=float(day)),
            "sun_ra": float(sun_ra),
            "sun_dec": float(sun_dec),
            "raan": float(orbit.raan_at(float(day) * k.SECONDS_PER_DAY)) % (2.0 * np.pi),
            "beta": float(beta_angle(float(day), orbit, self.launch)),
            "days": self.year_days,
            "raan_year": raan_year,
            "sun_ra_year": self.year_sun_ra,
        }

    def readout(self, state):
        per_day = np.degrees(1.0) * k.SECONDS_PER_DAY
        rate = state["rate"] * per_day
        if abs(rate) < 5e-5:                            # below the digits shown (cos i = 0 up to rounding)
            rate = 0.0
        motion = (f"moves {'east' if rate < 0 else 'west'} {abs(rate):.4f}°/day" if rate != 0.0
                  else "does not move")
        i_sso = state["sun_synchronous_inclination"]
        if state["sun_synchronous"]:
            verdict = "<b>Sun-synchronous</b>: the node keeps pace with the mean Sun"
        else:
            needs = (f"it would need i = {np.degrees(i_sso):.2f}° at this altitude" if np.isfinite(i_sso)
                     else "no inclination makes it so at this altitude")
            verdict = (f"not Sun-synchronous ({needs}); the node drifts "
                       f"{np.degrees(state['drift']) * 86400 * 365.25:+.1f}°/year relative to the mean Sun")
        difference = wrap_degrees(np.degrees(state["raan"] - state["sun_ra"]))
        return (f"R = {state['radius'] / 1e3:.0f} km, i = {np.degrees(state['inclination']):.1f}°: "
                f"Ω̇ = {rate:.4f}°/day (paper's sign, Ω = Ω₀ − Ω̇t: the node {motion}); "
                f"Sun-synchronous needs Ω̇ = {SUN_SYNCHRONOUS_RATE * per_day:.4f}°/day; "
                f"{verdict}.<br>"
                f"Day {state['day']:.0f} ({state['date']:%Y-%m-%d}): "
                f"the Sun at Ω_s = {np.degrees(state['sun_ra']):.2f}°, "
                f"δ_s = {np.degrees(state['sun_dec']):+.2f}°; the node at Ω = {np.degrees(state['raan']):.2f}° "
                f"(Ω − Ω_s = {difference:+.2f}°); β = {np.degrees(state['beta']):+.2f}°")

    def figure(self, state):
        return OrbitSunLive(state["days"], state["raan_year"], state["sun_ra_year"], state["day"],
                            self._title(state), self.launch)

    def _title(self, state):
        return (rf"$i$ = {np.degrees(state['inclination']):.1f}°, $R$ = {state['radius'] / 1e3:.0f} km, "
                rf"$\Omega_0$ = {np.degrees(self.raan0):.0f}°: "
                rf"$\dot\Omega$ = {np.degrees(state['rate']) * 86400:.3f}°/day")

    def draw(self, state):
        self.live.update(state["days"], state["raan_year"], state["day"], self._title(state))
