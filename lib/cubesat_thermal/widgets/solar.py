"""The explorer of chapter 02: the direct solar heat Q_S(ν) (Eqs 5–7) as the surface
finish and the β angle change.

>>> import cubesat_thermal.widgets as w
>>> explorer = w.SolarExplorer(draw=False)
>>> round(explorer.state["mean"], 2), round(explorer.state["alpha_avg"], 3)
(11.36, 0.578)
>>> explorer.controls["alpha_u"].value = 0.0
>>> explorer.error
'alpha_u must lie in (0, 1], got 0.0'

Sliders: the bare-surface absorptivity α_u (all of the front, bottom and rear faces
and the part of the left, top and right faces the cells leave free), the cell coverage
f_c of the three cell faces in percent (their absorptivity follows Eq 7, α_avg =
f_c (α_c − η) + (1 − f_c) α_u, shown in the readout), β in degrees and the orbit
altitude (300 to 1500 km). The geometry (:func:`load_factors`) is computed once per
(β, altitude) and kept; moving an absorptivity slider
only multiplies it by the new α_i (:meth:`LoadFactors.loads`).
"""

import numpy as np

from .. import constants as k
from ..fluxes import load_factors
from ..orbit import CircularOrbit, eclipse_arc
from ..plots.solar import SolarLive
from ..spacecraft import libertad2
from ..units import altitude_km, minutes, radius_from_altitude_km
from .base import Explorer, slider

__all__ = ["SolarExplorer"]


class SolarExplorer(Explorer):
    """Q_S(ν) face by face for a chosen α_u, cell coverage f_c, β and altitude (starting
    at orbit radius ``radius``, m, the paper's 7110 km by default), sampled every
    ``step_deg`` degrees of ν. ``state`` holds, in SI: ``alpha_u``, ``cell_fraction``,
    ``alpha_avg``, ``beta`` (rad), ``radius`` (m), ``xi`` (rad), ``true_anomaly`` (rad),
    ``loads`` (HeatLoads), ``solar`` (W, (n, 6)),
    ``total`` (W, (n,)), ``mean`` (orbit mean of Q_S, W), ``max`` (W), ``nu_max`` (rad),
    ``eclipse`` ((start, stop) rad or None), ``eclipse_duration`` (s), ``period`` (s)."""

    title = "Direct solar heat Q_S(ν): surface finish and β"

    #: How many (β, altitude) geometries to keep (a slider position each).
    CACHE_SIZE = 32

    def __init__(self, radius=k.ORBIT_RADIUS, step_deg=0.5, draw=True):
        self.paper_radius = float(CircularOrbit(radius).radius)
        if not 0.0 < step_deg <= 5.0:
            raise ValueError(f"step_deg must lie in (0, 5] degrees, got {step_deg!r}")
        self.true_anomaly = np.radians(np.arange(0.0, 360.0 + 0.5 * step_deg, step_deg))
        self._shape = libertad2()            # areas and normals: all load_factors reads
        self._geometry = {}
        paper = libertad2()
        # The paper's case.
        self.reference = self.geometry(0.0, self.paper_radius).loads(paper).solar.sum(axis=1)
        controls = {
            "alpha_u": slider("bare-surface absorptivity α_u", k.BARE_ABSORPTIVITY, 0.0, 1.0, 0.01),
            "cell_fraction": slider("cell coverage f_c of left, top, right", 100 * k.CELL_FRACTION,
                                    0.0, 100.0, 0.01, "%"),
            "beta": slider("β", 0.0, -90.0, 90.0, 1.0, "°", readout_format=".0f"),
            "altitude": slider("orbit altitude", round(altitude_km(self.paper_radius)), 300.0, 1500.0, 1.0, "km",
                               ".0f"),
        }
        super().__init__(controls, draw=draw)

    def clear_cache(self):
        """Forget the geometries kept from earlier slider positions."""
        self._geometry.clear()

    def geometry(self, beta, radius=k.ORBIT_RADIUS):
        """The :class:`LoadFactors` at ``beta`` (rad) on an orbit of ``radius`` (m),
        computed once and kept."""
        key = (float(beta), float(radius))
        if key not in self._geometry:
            factors = load_factors(self._shape, key[1], key[0], self.true_anomaly)
            if len(self._geometry) >= self.CACHE_SIZE:
                self._geometry.pop(next(iter(self._geometry)))
            self._geometry[key] = factors
        return self._geometry[key]

    def compute(self, alpha_u, cell_fraction, beta, altitude=altitude_km(k.ORBIT_RADIUS)):
        beta = np.radians(beta)
        orbit = CircularOrbit(radius_from_altitude_km(altitude))
        spacecraft = libertad2(alpha_u=alpha_u, cell_fraction=cell_fraction / 100.0)
        loads = self.geometry(beta, orbit.radius).loads(spacecraft)
        total = loads.solar.sum(axis=1)
        peak = int(np.argmax(total))
        arc = eclipse_arc(orbit.radius, beta)
        period = orbit.period
        duration = orbit.eclipse_duration(beta)
        return {
            "alpha_u": float(alpha_u),
            "cell_fraction": float(cell_fraction) / 100.0,
            "alpha_avg": float(spacecraft.face("left").absorptivity),
            "beta": float(beta),
            "radius": float(orbit.radius),
            "xi": float(orbit.eclipse_half_angle),
            "true_anomaly": self.true_anomaly,
            "loads": loads,
            "solar": loads.solar,
            "total": total,
            # The grid runs 0..360° with both ends: drop the repeated end for the mean.
            "mean": float(total[:-1].mean()),
            "max": float(total[peak]),
            "nu_max": float(self.true_anomaly[peak]),
            "eclipse": arc,
            "eclipse_duration": float(duration),
            "period": float(period),
        }

    def readout(self, state):
        xi = np.degrees(state["xi"])
        if state["eclipse"] is None:
            shadow = f"no eclipse (|β| ≥ ξ = {xi:.1f}°)"
        else:
            # in seconds too, to the tenth: a 1 km step of the altitude moves P by 1.3 s
            shadow = (f"eclipse {minutes(state['eclipse_duration']):.1f} min "
                      f"({state['eclipse_duration']:.1f} s) of P = {minutes(state['period']):.1f} min "
                      f"({state['period']:.1f} s, {100 * state['eclipse_duration'] / state['period']:.0f} %)")
        return (f"α<sub>avg</sub> = {state['alpha_avg']:.3f} on the cell faces (Eq 7) &nbsp;|&nbsp; "
                f"orbit-mean Q<sub>S</sub> = <b>{state['mean']:.2f} W</b> &nbsp;|&nbsp; "
                f"max Q<sub>S</sub> = <b>{state['max']:.2f} W</b> at ν = {np.degrees(state['nu_max']):.1f}° "
                f"&nbsp;|&nbsp; {shadow}")

    def figure(self, state):
        return SolarLive((np.degrees(self.true_anomaly), self.reference,
                          "paper's case\n" + r"($\beta$ = 0°, $\alpha_u$ = 0.5, 732 km)"))

    def draw(self, state):
        self.live.update(state["loads"], state["radius"], state["beta"])
