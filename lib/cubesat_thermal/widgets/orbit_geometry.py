"""Explorers of chapter 01: how the orbit's altitude sets the eclipse and the period.

>>> from cubesat_thermal.widgets import OrbitExplorer
>>> explorer = OrbitExplorer(draw=False)
>>> round(explorer.state["period"] / 60, 1)
99.4
>>> explorer.controls["altitude"].value = -50.0
>>> explorer.state is None
True
"""

import numpy as np

from .. import constants as k
from ..orbit import orbit_summary
from ..plots.orbit_geometry import EclipseLive
from ..units import altitude_km, minutes, radius_from_altitude_km
from .base import Explorer, slider

__all__ = ["OrbitExplorer"]


class OrbitExplorer(Explorer):
    """One slider, the orbit altitude (km above R_E), from −100 km so that the orbits the
    model rejects (R ≤ R_E) can be reached. Shows ξ (Eq 4), ω (Eq 9), P (Eq 10), the
    fraction of the orbit in eclipse and the eclipse duration at β = 0, and redraws the
    paper's Fig 3 to scale."""

    title = "Orbit altitude → eclipse half-angle ξ, angular velocity ω, period P"

    def __init__(self, altitude=altitude_km(k.ORBIT_RADIUS), draw=True):
        controls = {"altitude": slider("orbit altitude", altitude, -100.0, 2000.0, 1.0, "km",
                                       readout_format=".0f")}
        super().__init__(controls, draw=draw)

    def compute(self, altitude):
        """Altitude (km) → the orbit's numbers (SI), from CircularOrbit; a radius at or
        below Earth's raises the library's ValueError."""
        return orbit_summary(radius_from_altitude_km(altitude))

    def readout(self, state):
        return (f"R = {state['radius'] / 1e3:.0f} km: "
                f"ξ = {np.degrees(state['xi']):.2f}°, "
                f"ω = {state['omega']:.4e} rad/s ({np.degrees(state['omega']) * 60:.3f}°/min), "
                f"P = {minutes(state['period']):.2f} min; "
                f"at β = 0 the eclipse covers {100 * state['eclipse_fraction']:.1f} % of the orbit, "
                f"{minutes(state['eclipse_duration']):.2f} min")

    def figure(self, state):
        return EclipseLive()

    def draw(self, state):
        self.live.update(state["radius"])
