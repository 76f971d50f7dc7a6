"""The explorer of chapter 09: β(t) over a year for any circular orbit and launch date.

>>> import datetime
>>> import numpy as np
>>> from cubesat_thermal.widgets import BetaYearExplorer
>>> explorer = BetaYearExplorer(draw=False)
>>> round(float(np.degrees(explorer.state["beta_min"])), 1), explorer.state["day_min"]
(18.5, 35.0)
>>> explorer.controls["altitude"].value = 0.0
>>> explorer.error
"radius must lie in (6.378e+06, inf) m (Earth's radius is 6378 km), got 6378000.0"

Controls: the launch date (a date picker, 0 h UTC of that day), the inclination i and
the RAAN Ω₀ at launch (degrees) and the altitude above R_E (km). Each change recomputes
β at ``step_days`` intervals over ``span_days`` after launch with
:func:`~cubesat_thermal.seasons.beta_angle` and reads off the extremes and the days with
no eclipse (|β| ≥ ξ for that altitude). The paper's orbit stays drawn, dashed, for
comparison. A launch outside 1950-2050 (where the solar algorithm holds), a year that
runs past 2050, or an altitude at or below 0 km shows the library's message.
"""

import datetime as _dt

import ipywidgets as widgets
import numpy as np

from .. import constants as k
from ..constants import LAUNCH_DATE
from ..orbit import CircularOrbit
from ..plots.beta_year import BetaYearLive
from ..seasons import beta_year_summary
from ..sun import MEAN_LONGITUDE_RATE
from ..units import altitude_km, radius_from_altitude_km
from .base import Explorer, slider

__all__ = ["BetaYearExplorer"]

#: The paper's launch instant, inclination and RAAN at launch (similar to Libertad 1's).
PAPER_LAUNCH = LAUNCH_DATE
PAPER_INCLINATION_DEG = 98.0
PAPER_RAAN_DEG = 184.0


def _launch_datetime(value):
    """The date picker's value as 0 h UTC of that day (a datetime passes through)."""
    if isinstance(value, _dt.datetime):
        return value
    if isinstance(value, _dt.date):
        return _dt.datetime(value.year, value.month, value.day)
    raise ValueError(f"launch must be a date (pick one between 1950-01-01 and 2050-12-31), got {value!r}")


class BetaYearExplorer(Explorer):
    """β(t) over ``span_days`` days (365 by default) after a launch, sampled every
    ``step_days`` (0.1 day). ``state`` holds, SI: ``launch`` (datetime), ``orbit``
    (CircularOrbit), ``days``, ``beta`` (rad), ``beta_min``, ``day_min``, ``beta_max``,
    ``day_max``, ``xi`` (rad), ``eclipse_free`` (list of (first, last) days with
    |β| ≥ ξ), ``eclipse_free_days`` (days), ``node_rate`` (dΩ/dt, rad/s, east positive)
    and ``node_sun_rate`` (dΩ/dt minus the Sun's mean motion, rad/s)."""

    title = "β over a year: launch date, inclination, RAAN and altitude"

    def __init__(self, span_days=365.0, step_days=0.1, draw=True):
        if not 1.0 <= span_days <= 3660.0:
            raise ValueError(f"span_days must lie in [1, 3660] days, got {span_days!r}")
        if not 0.0 < step_days <= 5.0:
            raise ValueError(f"step_days must lie in (0, 5] days, got {step_days!r}")
        self.days = np.arange(0.0, span_days + 0.5 * step_days, step_days)
        paper_orbit = CircularOrbit(k.ORBIT_RADIUS, np.radians(PAPER_INCLINATION_DEG), np.radians(PAPER_RAAN_DEG))
        self.reference = beta_year_summary(self.days, paper_orbit, PAPER_LAUNCH)
        controls = {
            "launch": widgets.DatePicker(value=PAPER_LAUNCH.date(), description="launch (0 h UTC)",
                                         style={"description_width": "initial"}),
            "inclination": slider("inclination i", PAPER_INCLINATION_DEG, 0.0, 180.0, 0.1, "°", readout_format=".1f"),
            "raan": slider("RAAN at launch Ω₀", PAPER_RAAN_DEG, 0.0, 360.0, 0.1, "°", readout_format=".1f"),
            "altitude": slider("altitude", altitude_km(k.ORBIT_RADIUS), -100.0, 2000.0, 1.0, "km",
                               readout_format=".0f"),
        }
        super().__init__(controls, draw=draw)

    def compute(self, launch, inclination, raan, altitude):
        """Slider values (a date, degrees, degrees, km) → β(t) and its numbers, SI. The
        orbit and β come from the library, which raises the ValueError shown for an
        altitude ≤ 0 km or a launch outside 1950-2050."""
        launch = _launch_datetime(launch)
        orbit = CircularOrbit(radius_from_altitude_km(altitude), np.radians(inclination), np.radians(raan))
        state = beta_year_summary(self.days, orbit, launch)
        state.update(launch=launch, orbit=orbit,
                     node_sun_rate=state["node_rate"] - MEAN_LONGITUDE_RATE / k.SECONDS_PER_DAY)
        return state

    def readout(self, state):
        per_day = np.degrees(k.SECONDS_PER_DAY)
        span = self.days[-1] - self.days[0]
        free = state["eclipse_free_days"]
        if not state["eclipse_free"]:
            shadow = f"an eclipse on every orbit (|β| < ξ all {span:.0f} days)"
        else:
            first, count = state["eclipse_free"][0], len(state["eclipse_free"])
            more = "" if count == 1 else f"; {count} stretches in all"
            shadow = (f"<b>no eclipse on {free:.1f} of {span:.0f} days</b> "
                      f"(days {first[0]:.1f}–{first[1]:.1f}{more})")
        direction = "east" if state["node_rate"] > 0 else "west"
        return (f"β from <b>{np.degrees(state['beta_min']):.1f}°</b> (day {state['day_min']:.1f}) to "
                f"<b>{np.degrees(state['beta_max']):.1f}°</b> (day {state['day_max']:.1f}) &nbsp;|&nbsp; "
                f"ξ = {np.degrees(state['xi']):.1f}° at {altitude_km(state['orbit'].radius):.0f} km: {shadow}"
                f"<br>node drifts {abs(state['node_rate']) * per_day:.3f}°/day {direction} (Eqs 43–44); "
                f"the Sun {np.degrees(MEAN_LONGITUDE_RATE):.4f}°/day; the node's angle from the Sun changes "
                f"{state['node_sun_rate'] * per_day:+.3f}°/day")

    def figure(self, state):
        reference = (self.reference["days"], self.reference["beta"], "the paper's orbit and launch")
        return BetaYearLive(state, state["launch"], reference=reference)

    def draw(self, state):
        self.live.update(state, state["launch"], state["orbit"])
