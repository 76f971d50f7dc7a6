"""Explorer of chapter 12: your own CubeSat over a year (box size, finish, orbit
altitude, LTAN or inclination, attitude) → the paper's Figs 16 and 17 for it and the
verdict against one component range."""

import collections
import datetime as _dt
import html

import ipywidgets as widgets
import numpy as np

from ..orbit import mission_orbit
from ..plots.report import ReportLive
from ..report import thermal_report
from ..spacecraft import FACE_NAMES, cubesat
from ..units import celsius
from .base import CUSTOM_FINISH, Explorer, enable_when, finish_controls, slider

__all__ = ["HEAT_CAPACITY_PER_U", "OwnCubeSatExplorer", "REPORTS_KEPT", "box"]

SIZES = {"1U": (1, 1, 1), "2U": (1, 1, 2), "3U": (1, 1, 3), "6U": (1, 2, 3), "12U": (2, 2, 3)}
LAUNCH = _dt.datetime(2026, 3, 1)
#: Heat capacity per unit of the box, J/K: the ISS 1U's file (about 1.1 kg of aluminium
#: and FR4 in one unit), so that a larger box is heavier in proportion.
HEAT_CAPACITY_PER_U = 1000.0
#: How many reports the explorer keeps by their inputs (the most recently used).
REPORTS_KEPT = 64


def box(size, alpha_u, eps_u):
    """The explorer's satellite: a box of ``size`` (a key of :data:`SIZES`) with bare
    absorptivity ``alpha_u`` and emissivity ``eps_u`` and cells on 60 % of every face but
    the nadir one, and its heat capacity, J/K (:data:`HEAT_CAPACITY_PER_U` per unit)."""
    cells = {name: 0.6 for name in FACE_NAMES if name != "bottom"}
    sat = cubesat(SIZES[size], absorptivity=alpha_u, emissivity=eps_u, cells=cells)
    return sat, HEAT_CAPACITY_PER_U * int(np.prod(SIZES[size]))


class OwnCubeSatExplorer(Explorer):
    """Box size, bare finish (a row of :mod:`cubesat_thermal.finishes` from the finish
    menu, ``finish``, or α_u and ε_u by hand; cells on every face but nadir, 60 % covered), orbit
    (altitude; Sun-synchronous at an LTAN, or an inclination with the node at 0° at
    launch, 1 March 2026), attitude → the year's extremes against 0 °C to 45 °C (a
    battery), in the design envelope with the harvested power dissipated inside. The
    heat capacity is :data:`HEAT_CAPACITY_PER_U` times the number of units. A coarse
    year (every 5 days, β every 3°) keeps a change fast, and the last
    :data:`REPORTS_KEPT` reports are kept by their inputs, so a choice made before (a
    dropdown cycled, a slider moved back) is a look-up and a redraw."""

    title = "Your own CubeSat: a year in orbit"

    def __init__(self, draw=True, size="1U", alpha_u=0.5, eps_u=0.3, altitude_km=420.0, orbit="inclined",
                 ltan=10.5, inclination_deg=51.6, attitude="nadir", finish=CUSTOM_FINISH, end_of_life=False):
        controls = {
            "size": widgets.Dropdown(options=list(SIZES), value=size, description="size"),
            "alpha_u": slider("bare absorptivity α_u", alpha_u, 0.01, 1.0, 0.01),
            "eps_u": slider("bare emissivity ε_u", eps_u, 0.01, 1.0, 0.01),
            **finish_controls(finish, end_of_life),
            "altitude_km": slider("altitude", altitude_km, 300.0, 900.0, 10.0, "km", ".0f"),
            "orbit": widgets.Dropdown(options=["inclined", "Sun-synchronous"], value=orbit, description="orbit"),
            "ltan": slider("LTAN (Sun-synchronous)", ltan, 0.0, 23.5, 0.5, "h", ".1f"),
            "inclination_deg": slider("inclination (inclined)", inclination_deg, 0.0, 180.0, 0.1, "°", ".1f"),
            "attitude": widgets.Dropdown(options=["nadir", "sun", "tumbling"], value=attitude,
                                         description="attitude"),
        }
        self._reports = collections.OrderedDict()
        # only the slider the orbit reads can be moved
        enable_when(controls, "ltan", "orbit", lambda orbit: orbit == "Sun-synchronous")
        enable_when(controls, "inclination_deg", "orbit", lambda orbit: orbit != "Sun-synchronous")
        super().__init__(controls, draw=draw)

    def compute(self, size, alpha_u, eps_u, altitude_km, orbit, ltan, inclination_deg, attitude):
        # an inclined orbit ignores the LTAN and a Sun-synchronous one the inclination
        sso = orbit == "Sun-synchronous"
        key = (size, round(float(alpha_u), 9), round(float(eps_u), 9), round(float(altitude_km), 9), orbit,
               round(float(ltan), 9) if sso else None, None if sso else round(float(inclination_deg), 9), attitude)
        if key in self._reports:
            self._reports.move_to_end(key)
            return dict(self._reports[key])
        state = self._compute(size, alpha_u, eps_u, altitude_km, orbit, ltan, inclination_deg, attitude)
        self._reports[key] = state
        while len(self._reports) > REPORTS_KEPT:
            self._reports.popitem(last=False)
        return dict(state)

    def _compute(self, size, alpha_u, eps_u, altitude_km, orbit, ltan, inclination_deg, attitude):
        sat, heat_capacity = box(size, alpha_u, eps_u)
        if orbit == "Sun-synchronous":
            path = mission_orbit(altitude_km * 1e3, sun_synchronous=True, ltan=ltan, launch=LAUNCH)
        else:
            path = mission_orbit(altitude_km * 1e3, np.radians(inclination_deg), raan=0.0, launch=LAUNCH)
        report = thermal_report(sat, path, LAUNCH, days=365.0, step_days=5.0, components={"battery": (0, 45)},
                                attitude=attitude, beta_step=np.radians(3.0), name=size, heat_capacity=heat_capacity)
        return {"report": report, "heat_capacity": heat_capacity}

    def readout(self, state):
        r = state["report"]
        battery = r.components[0]
        colour = "#2e7d32" if battery.days_outside == 0 else "#b00020"
        return (f'<span style="color:{colour}">coldest {celsius(r.coldest["temperature"]):.1f} °C, hottest '
                f'{celsius(r.hottest["temperature"]):.1f} °C; outside 0–45 °C on {battery.days_outside:.0f} '
                f"days ({html.escape(r.attitude.label)}; C = {state['heat_capacity']:.0f} J/K; "
                f"β from {np.degrees(r.beta.min()):.1f}° to {np.degrees(r.beta.max()):.1f}° over the year)</span>")

    def figure(self, state):
        return ReportLive(state["report"])

    def draw(self, state):
        self.live.update(state["report"])
