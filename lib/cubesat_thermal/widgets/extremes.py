"""The main explorer of the book (chapter 10): choose the surface finish (ε_u, α_u),
what becomes of the harvested electric power (removed, as the paper does; dissipated
inside as its orbit mean; or dissipated as it is made), the environment (the paper's
ERBE means, with or without the β albedo correction, or the two sides of this book's
sensitivity envelope, which is not a design case) and the orbit (altitude, inclination, RAAN
Ω₀, launch date), and see T_max(β), T_min(β) (Fig 16), the yearly T_max(t), T_min(t)
(Fig 17) and the verdict against Table 1's 0 °C to 60 °C.

>>> import cubesat_thermal.widgets as w
>>> explorer = w.ExtremesExplorer(draw=False)
>>> round(explorer.state["t_min_worst"] - 273.15, 1), round(explorer.state["t_max_worst"] - 273.15, 1)
(-8.9, 43.6)
>>> calls = explorer.sweep_calls
>>> explorer.controls["raan"].value = 120.0          # orbit only: the β sweep is reused
>>> explorer.sweep_calls == calls
True
>>> explorer.controls["power"].value = "harvested_mean"    # a new sweep, warmer
>>> explorer.sweep_calls == calls + 1, explorer.state["t_min_worst"] > 273.15
(True, True)

The work splits in two. The β sweep T_min(β), T_max(β) (:func:`extremes_vs_beta`)
depends only on the optics, the altitude, the internal power and the environment; it is
kept, keyed by all five.
It runs on :func:`preview_beta_grid`: every 4°, with ξ and seven points packed below it
(and two above), about 34 β instead of the book's 182 (:func:`beta_grid`, every 0.5°),
so a new sweep costs about a fifth. Below ξ the eclipse shortens as √(ξ − β), and T_min
and T_max bend most sharply there; packed points follow that bend better than a uniform
0.5° grid does. Measured against a 0.1° grid (ε_u, α_u from 0.01 to 1, altitudes 300,
732 and 1500 km), linear interpolation on the preview grid is off by at most 0.8 K (at
the paper's finish 0.6 K), the book's 0.5° grid by up to 1.6 K (at the paper's 0.7 K).
β(t) over the mission (:func:`beta_angle`, ~1 ms) and
its composition with the sweep, T_min(t) = T_min(|β(t)|) by linear interpolation on
the grid — the composition :func:`yearly_extremes` makes — are redone on every change.
So moving the inclination, the RAAN or the launch date costs milliseconds. A new sweep
whose first half takes 0.3 s or more (a slow machine) shows a progress bar for its second
half.
"""

import datetime as _dt
import time
from collections import OrderedDict

import ipywidgets as widgets
import numpy as np

from .. import constants as k
from ..constants import LAUNCH_DATE
from ..environment import Environment
from ..orbit import CircularOrbit
from ..plots.extremes import ExtremesLive
from ..power import HARVESTED, HARVESTED_MEAN, orbit_mean_harvested_power
from ..seasons import YearlyExtremes, beta_angle, beta_grid, days_where, sweep_at_beta, verdict_rows
from ..spacecraft import libertad2, operating_range
from ..thermal import TemperatureExtremes, extremes_vs_beta
from ..units import altitude_km, celsius, radius_from_altitude_km
from .base import CUSTOM_FINISH, Explorer, finish_controls, slider

__all__ = ["ExtremesExplorer", "preview_beta_grid", "POWER_OPTIONS", "ENVIRONMENTS"]

#: Day 0 of the launch slider.
EPOCH = _dt.datetime(2019, 1, 1)

#: The paper's launch, 2019-04-19 0 h UTC, as days after EPOCH.
PAPER_LAUNCH_DAY = (LAUNCH_DATE - EPOCH).days


#: Offsets of the packed points below and above ξ, degrees.
_BELOW_XI = np.radians([0.05, 0.15, 0.3, 0.6, 1.0, 1.5, 2.2])
_ABOVE_XI = np.radians([0.5, 1.2])


PREVIEW_STEP = np.radians(4.0)

#: The internal-power choices: label → ``internal_power`` of the library (W or a name).
POWER_OPTIONS = {
    "none": ("removed (the paper's model)", 0.0),
    HARVESTED_MEAN: ("dissipated, orbit mean (battery)", HARVESTED_MEAN),
    HARVESTED: ("dissipated as made (upper bound)", HARVESTED),
}

#: How the figure's title names each internal-power choice.
CASE_TITLES = {"none": "harvest removed", HARVESTED_MEAN: "harvest dissipated, orbit mean",
               HARVESTED: "harvest dissipated as made"}

#: The environments: name → Environment (the paper's ERBE means, the same with the β albedo
#: correction, and the hot and cold sides of this book's sensitivity envelope).
ENVIRONMENTS = {"paper": Environment.paper(), "paper-corrected": Environment.paper_beta_corrected(),
                "hot": Environment.hot(), "cold": Environment.cold()}

#: Inclinations (deg) below which, or above 180° minus which, the ERBE means the
#: environments rest on (tabulated for i > 60°) are carried outside their range.
ERBE_INCLINATION = 60.0


def preview_beta_grid(radius, step=PREVIEW_STEP):
    """β in [0, π/2], rad, for the explorer's sweep on an orbit of ``radius`` m:
    :func:`~cubesat_thermal.seasons.beta_grid` every ``step`` (with ξ and π/2), plus
    points packed just below ξ (0.05° to 2.2°) and two above, where the extremes bend
    most sharply (see the module docstring for the error)."""
    xi = CircularOrbit(radius).eclipse_half_angle
    packed = np.concatenate([xi - _BELOW_XI, xi + _ABOVE_XI])
    return np.unique(np.concatenate([beta_grid(radius, step), packed[(packed > 0.0) & (packed < np.pi / 2)]]))


class ExtremesExplorer(Explorer):
    """Controls: ε_u and α_u of the bare surfaces, by hand or from the finish menu
    (``finish``, a row of :mod:`cubesat_thermal.finishes`; ``end_of_life``); ``power``, the harvested electric
    power removed from the balance (``"none"``, the paper's model), dissipated inside as
    its orbit mean at each β (``"harvested_mean"``) or as it is made (``"harvested"``);
    ``environment``, ``"paper"``, ``"paper-corrected"``, ``"hot"`` or ``"cold"`` (:data:`ENVIRONMENTS`);
    altitude (km), inclination i (deg), RAAN Ω₀ at launch (deg), launch (days after
    2019-01-01). The environment's albedo and Earth IR are the ERBE means for
    inclinations above 60° at every inclination the slider allows. Readout: the worst T_min and
    T_max of the mission and the days they fall on, the days outside the acceptable band
    (``band``, K; Table 1's 0 °C to 60 °C by default), the range of |β|. Figure: Fig 16
    for the current optics and altitude, with the |β| range the mission visits shaded,
    and Fig 17 for the current orbit; the paper's case (ε_u = 0.05, α_u = 0.5, 732 km,
    i = 98°, Ω₀ = 184°, launch 2019-04-19) dotted for reference.

    The mission lasts ``mission_days`` days, sampled every ``day_step`` days. ``state``
    (SI, temperatures K, angles rad): ``spacecraft``, ``orbit``, ``launch`` (datetime),
    ``sweep`` (TemperatureExtremes), ``sweep_reused``, ``year`` (YearlyExtremes),
    ``environment`` (Environment), ``internal_power`` (the library's value),
    ``harvest_min``, ``harvest_max`` (the orbit-mean harvested power over the |β| of the
    mission, W),
    ``t_min_worst``, ``t_min_day``, ``t_max_worst``, ``t_max_day``, ``days_below``,
    ``days_above``, ``days_outside``, ``days_eclipse_free`` (days), ``beta_abs_min``,
    ``beta_abs_max``, ``band``. ``sweep_calls`` counts the β sweeps computed.
    """

    title = "Temperature extremes over the mission: surface finish and orbit"

    #: The β sweep is computed in this many pieces, one step of the progress bar each.
    #: Few: each piece evaluates its view factors and loads on its own, so a sweep in six
    #: pieces took a third longer than one in two (74 against 57 ms for a new altitude).
    SWEEP_CHUNKS = 2

    #: The progress bar shows only if the pieces before the next one have taken this
    #: long, s (with two pieces: the first half of the sweep). A quick sweep (a new
    #: altitude's takes about 60 ms here) would flash it and make the page lay itself out
    #: twice more in that step.
    PROGRESS_AFTER = 0.3

    #: How many β sweeps (optics and altitude) to keep.
    CACHE_SIZE = 12

    def __init__(self, eps_u=k.BARE_EMISSIVITY, alpha_u=k.BARE_ABSORPTIVITY, power="none", environment="paper",
                 altitude=None, inclination=98.0, raan=184.0, launch_day=PAPER_LAUNCH_DAY, mission_days=365.0,
                 day_step=0.25, heat_capacity=k.HEAT_CAPACITY, band=None, draw=True, finish=CUSTOM_FINISH,
                 end_of_life=False):
        if power not in POWER_OPTIONS:
            raise ValueError(f"power must be one of {list(POWER_OPTIONS)}, got {power!r}")
        if environment not in ENVIRONMENTS:
            raise ValueError(f"environment must be one of {list(ENVIRONMENTS)}, got {environment!r}")
        if not 1.0 <= mission_days <= 3650.0:
            raise ValueError(f"mission_days must lie in [1, 3650] days, got {mission_days!r}")
        if not 0.0 < day_step <= 5.0:
            raise ValueError(f"day_step must lie in (0, 5] days, got {day_step!r}")
        altitude = altitude_km(k.ORBIT_RADIUS) if altitude is None else altitude
        self.days = np.linspace(0.0, mission_days, int(round(mission_days / day_step)) + 1)
        self.heat_capacity = heat_capacity
        self.band = operating_range() if band is None else tuple(band)
        self.sweep_calls = 0
        self._sweeps = OrderedDict()
        self._spacecraft = OrderedDict()
        self._harvests = OrderedDict()
        self.progress = widgets.IntProgress(value=0, min=0, max=self.SWEEP_CHUNKS, description="β sweep",
                                            bar_style="info", layout=widgets.Layout(display="none", width="420px"))
        # The paper's case, kept for reference in the figures (its sweep is cached, so the
        # first compute at the paper's values reuses it).
        paper_orbit = CircularOrbit(k.ORBIT_RADIUS, np.radians(98.0), np.radians(184.0))
        paper_sweep, _ = self.sweep(k.BARE_EMISSIVITY, k.BARE_ABSORPTIVITY, k.ORBIT_RADIUS, "none", "paper")
        self.reference = self.year(paper_sweep, paper_orbit, EPOCH + _dt.timedelta(days=PAPER_LAUNCH_DAY))
        last_launch = (_dt.datetime(2051, 1, 1) - EPOCH).days - int(np.ceil(mission_days))
        controls = {
            "eps_u": slider("bare-surface emissivity ε_u", eps_u, 0.0, 1.0, 0.01),
            "alpha_u": slider("bare-surface absorptivity α_u", alpha_u, 0.0, 1.0, 0.01),
            **finish_controls(finish, end_of_life),
            "power": widgets.Dropdown(options=[(label, name) for name, (label, _) in POWER_OPTIONS.items()],
                                      value=power, description="harvested electric power",
                                      style={"description_width": "initial"}, layout=widgets.Layout(width="420px")),
            "environment": widgets.Dropdown(options=[("the paper's (ERBE means)", "paper"),
                                                     ("the paper's, albedo corrected for β", "paper-corrected"),
                                                     ("sensitivity envelope, hot side", "hot"),
                                                     ("sensitivity envelope, cold side", "cold")],
                                            value=environment, description="environment",
                                            style={"description_width": "initial"},
                                            layout=widgets.Layout(width="420px")),
            "altitude": slider("altitude", altitude, 0.0, 2000.0, 1.0, "km", ".0f"),
            "inclination": slider("inclination i", inclination, 0.0, 180.0, 0.1, "°", ".1f"),
            "raan": slider("RAAN Ω₀ at launch", raan, 0.0, 360.0, 1.0, "°", ".0f"),
            "launch_day": widgets.IntSlider(value=int(launch_day), min=0, max=min(730, last_launch), step=1,
                                            description="launch (days after 2019-01-01)",
                                            continuous_update=False, style={"description_width": "initial"},
                                            layout=widgets.Layout(width="420px")),
        }
        super().__init__(controls, draw=draw)
        children = list(self.widget.children)
        children.insert(len(children) - 1, self.progress)        # between the readout and the figure
        self.widget.children = tuple(children)

    def clear_cache(self):
        """Forget the results kept from earlier slider positions (the next change computes
        afresh, as on a first visit)."""
        self._sweeps.clear()
        self._spacecraft.clear()
        self._harvests.clear()

    # The two halves of the work --------------------------------------------------
    def sweep(self, eps_u, alpha_u, radius, power="none", environment="paper"):
        """T_min(β), T_max(β) (K) of Libertad 2 with bare-surface ``eps_u``, ``alpha_u``
        on an orbit of ``radius`` m, with the internal ``power`` and the ``environment``
        named as the controls name them (:data:`POWER_OPTIONS`, :data:`ENVIRONMENTS`),
        over :func:`preview_beta_grid` (ξ included), computed once and kept. Returns
        ``(sweep, reused)``; the sweep carries ``harvest``, the orbit-mean harvested
        power at each β of its grid (W). If the pieces of the grid computed so far have
        taken :data:`PROGRESS_AFTER` seconds or more, the progress bar shows, at the
        pieces done, for the rest of the sweep (one step per piece), and hides afterwards."""
        radius = float(CircularOrbit(radius).radius)
        internal_power, env = POWER_OPTIONS[power][1], ENVIRONMENTS[environment]
        key = (float(eps_u), float(alpha_u), radius, power, environment)
        if key in self._sweeps:
            self._sweeps.move_to_end(key)
            return self._sweeps[key][0], True
        spacecraft = self.spacecraft(eps_u, alpha_u)
        grid = preview_beta_grid(radius)
        pieces = np.array_split(grid, self.SWEEP_CHUNKS)
        t_min, t_max = [], []
        started, shown = time.perf_counter(), False
        try:
            for i, piece in enumerate(pieces):
                if not shown and time.perf_counter() - started >= self.PROGRESS_AFTER:
                    self.progress.value = i
                    self.progress.layout.display = None
                    shown = True
                part = extremes_vs_beta(spacecraft, radius, piece, self.heat_capacity, environment=env,
                                        internal_power=internal_power)
                t_min.append(part.t_min)
                t_max.append(part.t_max)
                if shown:
                    self.progress.value = i + 1
        finally:
            if shown:
                self.progress.layout.display = "none"
        self.sweep_calls += 1
        result = TemperatureExtremes(beta=grid, t_min=np.concatenate(t_min), t_max=np.concatenate(t_max))
        # the harvest depends on the cells alone (their faces and electric fractions), not
        # on the bare surfaces' ε_u, α_u or the internal power: kept for those
        cells = (spacecraft.areas.tobytes(), spacecraft.normals.tobytes(), spacecraft.electric_fraction.tobytes(),
                 radius, environment)
        harvest = self._harvests.get(cells)
        if harvest is None:
            harvest = self._harvests[cells] = orbit_mean_harvested_power(spacecraft, radius, grid, env)
            if len(self._harvests) > self.CACHE_SIZE:
                self._harvests.popitem(last=False)
        else:
            self._harvests.move_to_end(cells)
        self._sweeps[key] = result, harvest
        if len(self._sweeps) > self.CACHE_SIZE:
            self._sweeps.popitem(last=False)
        return result, False

    def spacecraft(self, eps_u, alpha_u):
        """Libertad 2 with bare-surface ``eps_u``, ``alpha_u``
        (:func:`~cubesat_thermal.spacecraft.libertad2`), built once for each pair and
        kept (a move of the orbit, the power or the environment builds none)."""
        key = (float(eps_u), float(alpha_u))
        kept = self._spacecraft.get(key)
        if kept is None:
            kept = self._spacecraft[key] = libertad2(eps_u=eps_u, alpha_u=alpha_u)
            if len(self._spacecraft) > self.CACHE_SIZE:
                self._spacecraft.popitem(last=False)
        else:
            self._spacecraft.move_to_end(key)
        return kept

    def harvest(self, eps_u, alpha_u, radius, power="none", environment="paper"):
        """The orbit-mean harvested power (W) at each β of the kept sweep's grid for these
        values (computing the sweep if needed)."""
        self.sweep(eps_u, alpha_u, radius, power, environment)
        key = (float(eps_u), float(alpha_u), float(CircularOrbit(radius).radius), power, environment)
        return self._sweeps[key][1]

    def year(self, sweep, orbit, launch):
        """T_min(t) = T_min(|β(t)|) and T_max(t) over the mission days (K) for ``orbit``
        launched at ``launch``, read from ``sweep`` by linear interpolation on its grid:
        the composition :func:`~cubesat_thermal.seasons.yearly_extremes` makes, here
        with the sweep reused."""
        beta = beta_angle(self.days, orbit, launch)
        return YearlyExtremes(days=self.days, beta=beta, t_min=sweep_at_beta(sweep.beta, sweep.t_min, beta),
                              t_max=sweep_at_beta(sweep.beta, sweep.t_max, beta), sweep=sweep)

    # Explorer interface ----------------------------------------------------------
    def compute(self, eps_u, alpha_u, power, environment, altitude, inclination, raan, launch_day):
        spacecraft = self.spacecraft(eps_u, alpha_u)
        orbit = CircularOrbit(radius_from_altitude_km(altitude), np.radians(inclination), np.radians(raan))
        launch = EPOCH + _dt.timedelta(days=int(launch_day))
        sweep, reused = self.sweep(eps_u, alpha_u, orbit.radius, power, environment)
        harvest = self._sweeps[(float(eps_u), float(alpha_u), float(orbit.radius), power, environment)][1]
        year = self.year(sweep, orbit, launch)
        mission_harvest = np.interp(np.abs(year.beta), sweep.beta, harvest)
        verdict = verdict_rows(year, [eps_u], self.band)[0]
        at = np.abs(year.beta)
        return {
            "spacecraft": spacecraft, "orbit": orbit, "launch": launch,
            "sweep": sweep, "sweep_reused": reused, "year": year,
            "t_min_worst": verdict["t_min"], "t_min_day": verdict["t_min_day"],
            "t_max_worst": verdict["t_max"], "t_max_day": verdict["t_max_day"],
            "days_below": verdict["days_below"], "days_above": verdict["days_above"],
            "days_outside": verdict["days_outside"],
            "days_eclipse_free": days_where(self.days, at >= orbit.eclipse_half_angle),
            "beta_abs_min": float(at.min()), "beta_abs_max": float(at.max()),
            "band": self.band, "power": power, "internal_power": POWER_OPTIONS[power][1],
            "environment": ENVIRONMENTS[environment], "environment_name": environment,
            "harvest_min": float(mission_harvest.min()), "harvest_max": float(mission_harvest.max()),
        }

    def _date(self, state, day):
        return (state["launch"] + _dt.timedelta(days=float(day))).strftime("%Y-%m-%d")

    def readout(self, state):
        low, high = celsius(self.band[0]), celsius(self.band[1])
        total = self.days[-1] - self.days[0]
        outside = state["days_outside"]
        if outside == 0.0:
            verdict = f'<b style="color:#2e7d32">inside {low:.0f} °C to {high:.0f} °C all mission</b>'
        else:
            verdict = (f'<b style="color:#b00020">outside {low:.0f} °C to {high:.0f} °C on {outside:.1f} of '
                       f"{total:.0f} days</b> (below: {state['days_below']:.1f} d, above: "
                       f"{state['days_above']:.1f} d)")
        sc, orbit, env = state["spacecraft"], state["orbit"], state["environment"]
        drift = -np.degrees(orbit.nodal_regression_rate) * k.SECONDS_PER_DAY
        harvest = f"{state['harvest_min']:.2f} to {state['harvest_max']:.2f} W"
        power = {"none": f"removed from the balance (orbit mean {harvest})",
                 HARVESTED_MEAN: f"dissipated inside as its orbit mean, {harvest}",
                 HARVESTED: f"dissipated inside as it is made (orbit mean {harvest})"}[state["power"]]
        tilt = np.degrees(orbit.inclination)
        erbe = ("" if min(tilt, 180.0 - tilt) >= ERBE_INCLINATION else
                f" <i>(the albedo and Earth IR are the ERBE means for i &gt; {ERBE_INCLINATION:.0f}°, "
                f"kept at this inclination)</i>")
        return (f"Launch {state['launch']:%Y-%m-%d}: {verdict}.<br>"
                f"worst T<sub>min</sub> = <b>{celsius(state['t_min_worst']):.2f} °C</b> on day "
                f"{state['t_min_day']:.1f} ({self._date(state, state['t_min_day'])}), worst T<sub>max</sub> = "
                f"<b>{celsius(state['t_max_worst']):.2f} °C</b> on day {state['t_max_day']:.1f} "
                f"({self._date(state, state['t_max_day'])}).<br>"
                f"|β| from {np.degrees(state['beta_abs_min']):.1f}° to {np.degrees(state['beta_abs_max']):.1f}°, "
                f"no eclipse on {state['days_eclipse_free']:.1f} days (|β| ≥ ξ = "
                f"{np.degrees(orbit.eclipse_half_angle):.1f}°); node drift dΩ/dt = {drift:+.3f}°/day. "
                f"Cell faces: α<sub>avg</sub> = {sc.face('top').absorptivity:.3f}, "
                f"ε<sub>avg</sub> = {sc.face('top').emissivity:.3f}.<br>"
                f"Harvested power: {power}. Environment ({state['environment_name']}): "
                f"I<sub>s</sub> = {env.solar_irradiance:.0f} W/m², γ = {env.albedo_at(0.0):.3f}"
                + (f" to {env.albedo_at(np.pi / 2):.3f} (|β| 0° to 90°)" if env.albedo_correction else "") + ", "
                + f"I<sub>E</sub> = {env.earth_ir:.1f} W/m²{erbe}."
                + ("" if not state["sweep_reused"] else " <i>(β sweep reused)</i>"))

    def figure(self, state):
        return ExtremesLive(self.band, self.reference)

    def draw(self, state):
        year, days = state["year"], self.days
        worst = []
        for key, branch in (("t_min", "t_min_day"), ("t_max", "t_max_day")):
            day = state[branch]
            worst.append((day, abs(year.beta[np.searchsorted(days, day)]), state[f"{key}_worst"]))
        front = state["spacecraft"].face("front")
        self.live.update(state["sweep"], year, state["orbit"].radius, worst,
                         (state["beta_abs_min"], state["beta_abs_max"]), state["launch"],
                         rf"$\varepsilon_u$ = {front.emissivity:g}, $\alpha_u$ = {front.absorptivity:g}",
                         CASE_TITLES[state["power"]] + f", {state['environment_name']} sky")
