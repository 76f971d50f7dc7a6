"""The explorer of chapter 06: the linearised temperature equation (Eqs 30–32) against
the nonlinear Eq 1, as the bare-surface emissivity ε_u and the heat capacity C change.

>>> import cubesat_thermal.widgets as w
>>> explorer = w.LinearisationExplorer(draw=False)
>>> round(explorer.state["time_constant"] / 60, 1), round(explorer.state["t0"], 2)
(65.2, 270.24)
>>> explorer.controls["heat_capacity"].value = 0.0
>>> explorer.error
'heat_capacity must lie in (0, inf) J/K, got 0.0'

Sliders: ε_u (the bare surfaces and, through Eq 18, the cell faces), C in J/K, β
(−90° to 90°) and the orbit altitude (300 to 1500 km). Each
change solves the periodic Eq 1 (:func:`~cubesat_thermal.thermal.periodic_temperature`)
and the periodic Eq 31 exactly (:func:`~cubesat_thermal.linear.compare_linear`), or, with
``n_modes``, as the mode sum over that many Fourier modes of Q_tot
(:func:`~cubesat_thermal.fourier.linear_response`). The modes are then computed once per
orbit (β, altitude): ε_u enters Q_tot only through the constant Earth-IR load (Eq 12)
and C not at all, so the a_n, b_n (n ≥ 1) are the same for every position of those two
sliders; T0 and τ come from each new solution.
"""

import numpy as np

from .. import constants as k
from ..linear import compare_linear, load_modes
from ..plots.linearisation import LinearisationLive
from ..spacecraft import libertad2
from ..units import altitude_km, celsius, minutes, radius_from_altitude_km
from .base import Explorer, slider

__all__ = ["LinearisationExplorer"]


class LinearisationExplorer(Explorer):
    """The periodic temperature of the nonlinear Eq 1 and of the linear Eq 31 for a
    chosen ε_u, C, β and altitude (``radius`` m and ``beta`` rad: where those sliders
    start, the paper's orbit by default), the linear one exact, or
    with ``n_modes`` summed over that many Fourier modes (truncation error about
    0.02 K × (921.6 J/K)/C with 256 modes, at the eclipse kinks; see
    :mod:`cubesat_thermal.linear`).
    ``state`` holds, in SI: ``eps_u``, ``heat_capacity`` (J/K), ``beta`` (rad), ``radius`` (m), ``comparison``
    (:class:`~cubesat_thermal.linear.LinearComparison`), ``t0`` (K),
    ``time_constant`` (s), ``period`` (s), ``swing_nonlinear``, ``swing_linear``,
    ``max_difference``, ``jensen_gap`` δ (all K), ``relative_deviation`` max |T*|/T0 of
    the nonlinear solution."""

    title = "Linear Eq 31 against nonlinear Eq 1: emissivity and heat capacity"

    def __init__(self, radius=k.ORBIT_RADIUS, n_modes=None, draw=True, beta=0.0):
        self.n_modes = n_modes
        self._modes = {}
        controls = {
            "eps_u": slider("bare-surface emissivity ε_u", k.BARE_EMISSIVITY, 0.0, 1.0, 0.01),
            "heat_capacity": slider("heat capacity C", k.HEAT_CAPACITY, 0.0, 5000.0, 1.6, "J/K",
                                    readout_format=".1f"),
            "beta": slider("β", float(np.degrees(beta)), -90.0, 90.0, 1.0, "°", ".0f"),
            "altitude": slider("orbit altitude", round(altitude_km(radius)), 300.0, 1500.0, 1.0, "km", ".0f"),
        }
        super().__init__(controls, draw=draw)

    def modes(self, radius, beta):
        """The Fourier modes of Q_tot on the orbit (``radius`` m, ``beta`` rad), kept;
        None without ``n_modes`` (the linear solution exact)."""
        if self.n_modes is None:
            return None
        key = (float(radius), float(beta))
        if key not in self._modes:
            self._modes[key] = load_modes(libertad2(), radius, beta, self.n_modes)
        return self._modes[key]

    def compute(self, eps_u, heat_capacity, beta=0.0, altitude=altitude_km(k.ORBIT_RADIUS)):
        spacecraft = libertad2(eps_u=eps_u)
        radius, beta = radius_from_altitude_km(altitude), float(np.radians(beta))
        comparison = compare_linear(spacecraft, radius, beta, heat_capacity, modes=self.modes(radius, beta))
        periodic = comparison.periodic
        deviation = max(periodic.t_max - periodic.t0, periodic.t0 - periodic.t_min) / periodic.t0
        return {
            "eps_u": float(eps_u),
            "heat_capacity": float(heat_capacity),
            "beta": beta,
            "radius": float(radius),
            "comparison": comparison,
            "t0": float(periodic.t0),
            "time_constant": float(periodic.time_constant),
            "period": float(periodic.period),
            "swing_nonlinear": comparison.swing_nonlinear,
            "swing_linear": comparison.swing_linear,
            "max_difference": comparison.max_difference,
            "jensen_gap": float(periodic.jensen_gap),
            "relative_deviation": float(deviation),
        }

    def readout(self, state):
        return (f"τ = C/(4A<sub>eff</sub>σT<sub>0</sub>³) = <b>{minutes(state['time_constant']):.1f} min</b> "
                f"(τ/P = {state['time_constant'] / state['period']:.2f}) &nbsp;|&nbsp; "
                f"T<sub>0</sub> = <b>{state['t0']:.2f} K</b> ({celsius(state['t0']):.1f} °C)<br>"
                f"swing T<sub>max</sub> − T<sub>min</sub>: nonlinear <b>{state['swing_nonlinear']:.2f} K</b>, "
                f"linear <b>{state['swing_linear']:.2f} K</b> &nbsp;|&nbsp; "
                f"max |T<sub>lin</sub> − T<sub>nl</sub>| = <b>{state['max_difference']:.2f} K</b> "
                f"(δ = {state['jensen_gap']:.3f} K) &nbsp;|&nbsp; "
                f"max |T*|/T<sub>0</sub> = {state['relative_deviation']:.3f}")

    def figure(self, state):
        return LinearisationLive()

    def draw(self, state):
        self.live.update(state["comparison"], state["radius"], state["beta"])
