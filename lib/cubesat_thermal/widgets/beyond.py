"""Explorers of chapter 11, beyond the paper: the ray count of a Monte Carlo view factor
(:class:`RayTracingExplorer`), the insulation between a shell and the components inside
(:class:`InsulationExplorer`), and the yearly extremes under the real Sun
(:class:`RealSunExplorer`).

>>> from cubesat_thermal.widgets import RayTracingExplorer
>>> explorer = RayTracingExplorer(draw=False)
>>> explorer.controls["true_anomaly"].disabled          # the infrared view factor has no Sun
True
>>> explorer.controls["quantity"].value = "albedo"
>>> explorer.controls["true_anomaly"].disabled
False
>>> explorer.controls["seed"].value = -1
>>> explorer.error
'seed must be a non-negative integer, a numpy Generator or None, got -1'
"""

import dataclasses
import datetime as _dt
import functools
import html
import numbers

import ipywidgets as widgets
import numpy as np

from .. import constants as k
from .._validation import unit_vectors
from ..attitude import face_normals_local, face_tilts
from ..constants import LAUNCH_DATE
from ..orbit import CircularOrbit, eclipse_half_arc, sun_direction_local
from ..orbit_load import orbit_heat_load
from ..plots.beyond import InsulationLive, RayTracingLive, RealSunLive
from ..power import HARVESTED_MEAN, orbit_mean_harvested_power
from ..raytrace import MonteCarloEstimate, running_estimate
from ..raytrace import _dot as _ray_dot
from ..raytrace import _landings as _ray_landings
from ..raytrace import _prepare as _ray_prepare
from ..raytrace_checks import log_counts
from ..seasons import yearly_extremes
from ..spacecraft import libertad2
from ..sun import environment_on
from ..thermal import periodic_temperature
from ..two_node import two_node_year, warm_periodic
from ..units import celsius
from ..viewfactors import albedo_view_factor, earth_ir_view_factor
from .base import Explorer, enable_when, slider

__all__ = ["RayTracingExplorer", "InsulationExplorer", "RealSunExplorer", "log_slider"]

#: The paper's orbit and mission (Table 3 rounded; launch 2019-04-19 0 h UTC).
PAPER_ORBIT = CircularOrbit(k.ORBIT_RADIUS, inclination=np.radians(98.0), raan=np.radians(184.0))
PAPER_LAUNCH = LAUNCH_DATE
MISSION_DAYS = np.arange(0.0, 366.0)


def log_slider(description, value, low_exponent, high_exponent, step, unit="", readout_format=".3g"):
    """A FloatLogSlider (base 10, ``low_exponent`` … ``high_exponent``) in the style of
    :func:`~cubesat_thermal.widgets.base.slider`, updating on release."""
    label = f"{description} ({unit})" if unit else description
    return widgets.FloatLogSlider(value=value, base=10, min=low_exponent, max=high_exponent, step=step,
                                  description=label, continuous_update=False, readout_format=readout_format,
                                  style={"description_width": "initial"}, layout=widgets.Layout(width="420px"))


# ------------------------------------------------------------------ ray tracing

class RayTracingExplorer(Explorer):
    """Controls: the ray count N (log slider, 10² to 10⁶), the face, the quantity
    (infrared F_iE or albedo F̃_iE at β = 0), the true anomaly ν (deg; albedo only: the
    slider is disabled for the infrared view factor, which does not depend on the Sun)
    and the seed. Readout: the face, the ray count and the seed, ν for the albedo, the
    estimate ± its standard error beside the library's quadrature, the departure in
    standard errors. Figure: the run converging, on log-log axes
    (error, standard error, 1/√N), and the running estimate with its ±2σ band.

    ``state`` (SI): ``n_rays``, ``face``, ``quantity``, ``true_anomaly`` rad,
    ``estimate``, ``standard_error``, ``exact``, ``hits`` (rays that hit the Earth, lit
    or not), ``lit_hits`` (rays that score: in albedo, those landing on sunlit ground),
    ``counts`` and ``running_estimate``, ``running_error`` over the run. A negative
    seed shows the library's message.

    The rays of a (face, seed) are traced once and kept (where each lands, at most
    :attr:`KEPT_RAYS` rays in all): a new true anomaly or the other quantity scores the
    same landings against another Sun, fewer rays are the first of those kept, and more
    rays continue the same random stream, as one run of that many rays would draw them
    (:func:`~cubesat_thermal.raytrace.ray_scores`, the same scores to the last bit).
    """

    #: The most rays kept over all (face, seed) pairs (about 25 bytes a ray), the
    #: newest pair always.
    KEPT_RAYS = 4_000_000

    title = "Monte Carlo ray tracing: rays against the quadrature"

    def __init__(self, n_rays=10_000, face="bottom", quantity="infrared", true_anomaly=60.0, seed=2018,
                 radius=k.ORBIT_RADIUS, spacecraft=None, draw=True):
        self.spacecraft = spacecraft or libertad2()
        self.radius = float(radius)
        self.normals = dict(zip(self.spacecraft.face_names, face_normals_local(self.spacecraft)))
        self.tilts = dict(zip(self.spacecraft.face_names, face_tilts(self.spacecraft)))
        controls = {
            "n_rays": log_slider("rays N", n_rays, 2, 6, 0.25, readout_format=".3g"),
            "face": widgets.Dropdown(options=list(self.spacecraft.face_names), value=face, description="face"),
            "quantity": widgets.ToggleButtons(options=[("infrared F_iE", "infrared"), ("albedo F̃_iE", "albedo")],
                                              value=quantity, description="view factor"),
            "true_anomaly": slider("true anomaly ν (albedo, β = 0)", true_anomaly, 0.0, 360.0, 5.0, "deg", ".0f"),
            "seed": widgets.IntText(value=seed, description="seed"),
        }
        self._rays = {}
        self._exact = {}
        # the true anomaly matters to the albedo alone
        enable_when(controls, "true_anomaly", "quantity", lambda quantity: quantity == "albedo")
        super().__init__(controls, draw=draw)

    def clear_cache(self):
        """Forget the rays and quadratures kept (the next change traces afresh)."""
        self._rays.clear()
        self._exact.clear()

    def _landed(self, face, n, seed):
        """The first ``n`` rays of ``face`` from ``seed``: the hit mask (n,) and the ground
        normals n̂_E of the rays that hit, (hits, 3), in the order drawn, as
        :func:`~cubesat_thermal.raytrace.ray_scores` traces them (checked as it checks
        them). Kept per (face, seed) for an integer seed."""
        normal, h, n, rng = _ray_prepare(self.normals[face], self.radius, n, seed)
        if not (isinstance(seed, numbers.Integral) and not isinstance(seed, bool)):
            parts = list(_ray_landings(normal, h, n, rng))         # a Generator or None: nothing to keep
            return np.concatenate([p[0] for p in parts]), np.concatenate([p[1] for p in parts])
        key = (face, int(seed))
        kept = self._rays.pop(key, None) or {"n": 0, "rng": rng, "hit": np.zeros(0, bool),
                                              "ground": np.zeros((0, 3))}
        if n > kept["n"]:                                          # the stream goes on where it stopped
            parts = list(_ray_landings(normal, h, n - kept["n"], kept["rng"]))
            kept["hit"] = np.concatenate([kept["hit"]] + [p[0] for p in parts])
            kept["ground"] = np.concatenate([kept["ground"]] + [p[1] for p in parts])
            kept["n"] = n
        self._rays[key] = kept                                     # the newest last
        while len(self._rays) > 1 and sum(r["n"] for r in self._rays.values()) > self.KEPT_RAYS:
            del self._rays[next(iter(self._rays))]
        hit = kept["hit"][:n]
        return hit, kept["ground"][:int(np.count_nonzero(hit))]

    def _quadrature(self, face, quantity, nu):
        """The library's F_iE (infrared) or F̃_iE at ν rad (albedo, β = 0), kept."""
        key = (face, quantity, nu if quantity == "albedo" else None)
        if key not in self._exact:
            if len(self._exact) >= 4096:
                self._exact.clear()
            if quantity == "albedo":
                sun = sun_direction_local(0.0, [nu])[0]
                self._exact[key] = float(albedo_view_factor(self.normals[face], sun, self.radius))
            else:
                self._exact[key] = float(earth_ir_view_factor(self.tilts[face], self.radius))
        return self._exact[key]

    def compute(self, n_rays, face, quantity, true_anomaly, seed):
        n = int(round(n_rays))
        nu = float(np.radians(true_anomaly))
        hit, ground = self._landed(face, n, seed)
        scores = hit.astype(float)                                 # infrared: 1 for a hit, 0 for a miss
        if quantity == "albedo":
            # Albedo: each landing scores the lit-patch cosine max(0, n̂_E·ŝ), 0 on unlit
            # ground as for a miss (as ray_scores scores it).
            sun = unit_vectors("sun", sun_direction_local(0.0, [nu])[0])
            scores[hit] = np.clip(_ray_dot(ground, sun[None, :])[:, 0], 0.0, None)
        exact = self._quadrature(face, quantity, nu)
        hits = len(ground)
        counts = np.unique(np.append(log_counts(n, per_decade=10, n_min=10), n)) if n >= 10 else np.arange(1, n + 1)
        run = running_estimate(scores, counts)
        return {
            "n_rays": n, "face": face, "quantity": quantity, "true_anomaly": nu, "seed": seed, "exact": exact,
            "estimate": float(run.estimate[-1]), "standard_error": float(run.standard_error[-1]),
            "hits": hits, "lit_hits": int(np.count_nonzero(scores)), "counts": counts, "running_estimate": run.estimate,
            "running_error": run.standard_error,
        }

    def readout(self, state):
        name = "F̃<sub>iE</sub>" if state["quantity"] == "albedo" else "F<sub>iE</sub>"
        error = state["standard_error"]
        z = (state["estimate"] - state["exact"]) / error if error > 0 else 0.0
        hits = f"{state['hits']:,} hit the Earth"
        sun = ""
        if state["quantity"] == "albedo":
            hits += f" ({state['lit_hits']:,} on sunlit ground)"
            sun = f" at ν = {np.degrees(state['true_anomaly']):.0f}°"
        return (f"{html.escape(state['face'])} face{sun}, N = {state['n_rays']:,} rays "
                f"(seed {html.escape(str(state['seed']))}), {hits}: "
                f"{name} = <b>{state['estimate']:.5f} ± {error:.5f}</b> (Monte Carlo) against "
                f"<b>{state['exact']:.5f}</b> (quadrature): off by {z:+.2f} standard errors.")

    @staticmethod
    def _run(state):
        return MonteCarloEstimate(state["running_estimate"], state["running_error"], state["n_rays"])

    def figure(self, state):
        return RayTracingLive(state["counts"], self._run(state), state["exact"])

    def draw(self, state):
        self.live.update(state["counts"], self._run(state), state["exact"], state["hits"])



# ------------------------------------------------------------------ two nodes

class InsulationExplorer(Explorer):
    """Controls: the conductance G between shell and components (W/K, log slider), the
    radiative coupling A_r ε_r (m², log slider), the components' heat capacity C_c
    (J/K) and the power the components dissipate: none (the paper's model) or the
    orbit-mean harvested electric power at each β (``internal_power="harvested_mean"``,
    :mod:`~cubesat_thermal.power`); the shell's C_s is fixed (default half the paper's
    921.6 J/K). Readout: the swing and extremes of both nodes over the orbit at
    ``beta``, and the components' coldest and warmest day of the paper's mission year.
    Figure: both temperatures over one orbit beside the single node (dissipating the
    same power), and the components' yearly extremes.

    The heat loads (one orbit, and the β grid of the year) do not depend on the
    insulation: they are computed once (the year once per power option, on first use),
    and each change of the couplings costs the collocation alone, started from the
    periodic state of the last change, or, for a slider stepped again, from the line
    through the last two (a warm start: the same state to the solver's tolerance, in two
    Newton iterations instead of four). The single node, over the orbit and over the
    year, has the two nodes' total heat capacity C_s + C_c (``single_heat_capacity``
    J/K; a new C_c collocates its year again on the kept loads,
    :meth:`~cubesat_thermal.two_node.TwoNodeYear.single_node_extremes`). ``state`` (SI):
    ``orbit`` (a TwoNodeTemperature), ``year`` (TwoNodeYearlyExtremes),
    ``internal_power`` (the option), ``power`` W (the orbit-mean dissipation at
    ``beta``), ``component_swing`` K, ``component_t_min_year`` and
    ``component_t_max_year`` K. A component heat capacity of 0 shows the library's
    message.
    """

    #: The internal-power options: label -> the library's ``internal_power``.
    POWER_OPTIONS = (("none (the paper's model)", 0.0), ("orbit-mean harvest", HARVESTED_MEAN))

    title = "Insulation: a shell and the components inside (two nodes)"

    def __init__(self, conductance=0.02, radiative_coupling=0.003, component_heat_capacity=460.8,
                 shell_heat_capacity=460.8, eps_u=k.BARE_EMISSIVITY, beta=0.0, internal_power=0.0, draw=True):
        self.spacecraft = libertad2(eps_u=eps_u)
        self.beta = float(beta)
        self.shell_heat_capacity = float(shell_heat_capacity)
        self.load = orbit_heat_load(self.spacecraft, k.ORBIT_RADIUS, self.beta)
        self.orbit_power = {0.0: 0.0,
                            HARVESTED_MEAN: orbit_mean_harvested_power(self.spacecraft, k.ORBIT_RADIUS, self.beta)}
        self._years, self._single_years, self._singles, self._states = {}, {}, {}, {}
        self._history = {}                 # per power option: the last two solves (warm starts)
        self.half_eclipse = np.degrees(eclipse_half_arc(k.ORBIT_RADIUS, self.beta))
        values = [value for _, value in self.POWER_OPTIONS]
        if internal_power not in values:
            raise ValueError(f"internal_power must be one of {values!r}, got {internal_power!r}")
        controls = {
            "conductance": log_slider("conductance G", conductance, -3, 2, 0.1, "W/K"),
            "radiative_coupling": log_slider("radiative coupling A_r ε_r", radiative_coupling, -4, -1, 0.1, "m²"),
            "component_heat_capacity": slider("components' heat capacity C_c", component_heat_capacity, 0.0,
                                              2000.0, 10.0, "J/K", ".0f"),
            "internal_power": widgets.ToggleButtons(options=list(self.POWER_OPTIONS), value=internal_power,
                                                    description="dissipated inside",
                                                    style={"description_width": "initial"}),
        }
        super().__init__(controls, draw=draw)

    def _mission(self, internal_power, heat_capacity):
        """The two-node year for one power option, prepared once, and the single node's
        year of ``heat_capacity`` J/K (C_s + C_c, the single node of the orbit panels),
        kept per pair."""
        if internal_power not in self._years:
            self._years[internal_power] = two_node_year(self.spacecraft, PAPER_ORBIT, PAPER_LAUNCH, MISSION_DAYS,
                                                        internal_power=internal_power)
        key = (internal_power, float(heat_capacity))
        if key not in self._single_years:
            if len(self._single_years) >= 256:
                self._single_years.clear()
            self._single_years[key] = self._years[internal_power].single_node_extremes(heat_capacity)
        return self._years[internal_power], self._single_years[key]

    def _single(self, heat_capacity, power):
        """The single node of ``heat_capacity`` J/K dissipating ``power`` W over the orbit,
        kept per pair (a change of the couplings alone does not solve it again)."""
        key = (float(heat_capacity), float(power))
        if key not in self._singles:
            if len(self._singles) >= 256:
                self._singles.clear()
            self._singles[key] = periodic_temperature(self.spacecraft, k.ORBIT_RADIUS, self.beta, heat_capacity,
                                                      internal_power=power)
        return self._singles[key]

    def _current(self):
        """The current power option and single-node heat capacity C_s + C_c, J/K."""
        return (self.controls["internal_power"].value,
                self.shell_heat_capacity + float(self.controls["component_heat_capacity"].value))

    @property
    def year(self):
        """The :class:`~cubesat_thermal.two_node.TwoNodeYear` of the current power option."""
        return self._mission(*self._current())[0]

    @property
    def single_year(self):
        """The single node's yearly extremes for the current power option, of the total
        heat capacity C_s + C_c."""
        return self._mission(*self._current())[1]

    def compute(self, conductance, radiative_coupling, component_heat_capacity, internal_power=0.0):
        """The state for these controls, kept per value (the power option toggled back, a
        slider returned to a place it held, cost nothing new)."""
        key = (float(conductance), float(radiative_coupling), float(component_heat_capacity), internal_power)
        if key not in self._states:
            if len(self._states) >= 256:
                self._states.clear()
            self._states[key] = self._compute(conductance, radiative_coupling, component_heat_capacity,
                                              internal_power)
        return dict(self._states[key])

    def _compute(self, conductance, radiative_coupling, component_heat_capacity, internal_power):
        args = (self.shell_heat_capacity, component_heat_capacity, conductance, radiative_coupling)
        power = self.orbit_power[internal_power]
        history = self._history.setdefault(internal_power, [])
        point = (float(conductance), float(radiative_coupling), float(component_heat_capacity))
        start_orbit, start_year = self._warm_start(history, point)
        orbit = warm_periodic(self.spacecraft, k.ORBIT_RADIUS, self.beta, *args, heat_load=self.load,
                              internal_power=power, initial=start_orbit)
        # One single node everywhere, of the two nodes' total heat capacity.
        single_heat_capacity = self.shell_heat_capacity + float(component_heat_capacity)
        two_node_year_, single_year = self._mission(internal_power, single_heat_capacity)
        year = two_node_year_.extremes(*args, initial=start_year)
        history[:] = (history + [(point, orbit.coefficients, year.coefficients)])[-2:]
        # The states kept per value need not carry the year's cubics (a third of a MB each).
        year = dataclasses.replace(year, sweep=dataclasses.replace(year.sweep, coefficients=None))
        single = self._single(single_heat_capacity, power)
        return {
            "internal_power": internal_power, "power": float(power), "single_year": single_year,
            "single_heat_capacity": single_heat_capacity, "orbit": orbit, "year": year, "single": single,
            "component_swing": orbit.component_swing, "shell_swing": orbit.shell_swing,
            "component_t_min_year": float(year.component_t_min.min()),
            "component_t_max_year": float(year.component_t_max.max()),
            "single_t_min_year": float(single_year.t_min.min()),
            "single_t_max_year": float(single_year.t_max.max()),
        }

    @staticmethod
    def _warm_start(history, point):
        """Where Newton's method starts for the couplings ``point`` (G, A_r ε_r, C_c): the
        cubics of the orbit and of the year's sweep of the last solve, or, when the same
        one control moved in the last two solves and moves again (a slider stepped), the
        line through their last two solutions at ``point``; (None, None) before any."""
        if not history:
            return None, None
        point_1, orbit_1, year_1 = history[-1]
        if len(history) == 2:
            point_0, orbit_0, year_0 = history[0]
            moved = [i for i in range(3) if point_1[i] != point_0[i]]
            now = [i for i in range(3) if point[i] != point_1[i]]
            if (len(moved) == 1 and now == moved and orbit_0.shape == orbit_1.shape
                    and year_0.shape == year_1.shape):
                i = moved[0]
                s = (point[i] - point_1[i]) / (point_1[i] - point_0[i])
                if abs(s) <= 2.0:
                    return orbit_1 + s * (orbit_1 - orbit_0), year_1 + s * (year_1 - year_0)
        return orbit_1, year_1

    def readout(self, state):
        o = state["orbit"]
        def c(t):
            return f"{celsius(t):.1f} °C"

        dissipated = (f"components dissipating {state['power']:.2f} W (orbit-mean harvest at this β, "
                      "more over the year)" if state["internal_power"] else "nothing dissipated inside")
        return (f"{dissipated}. Orbit at β = {np.degrees(self.beta):.0f}°: "
                f"shell {c(o.shell_t_min)} to {c(o.shell_t_max)} "
                f"(swing {o.shell_swing:.1f} K), components <b>{c(o.component_t_min)} to {c(o.component_t_max)}</b> "
                f"(swing {o.component_swing:.2f} K; single node {c(state['single'].t_min)} to "
                f"{c(state['single'].t_max)}).<br>Mission year: components "
                f"<b>{c(state['component_t_min_year'])} to {c(state['component_t_max_year'])}</b> "
                f"(single node {c(state['single_t_min_year'])} to {c(state['single_t_max_year'])}; Table 1 asks for "
                "0 °C to 60 °C).")

    def figure(self, state):
        half = self.half_eclipse
        return InsulationLive(MISSION_DAYS, (180.0 - half, 180.0 + half) if half > 0 else None)

    def draw(self, state):
        self.live.update(state["orbit"], state["single"], state["year"], state["single_year"])



# ------------------------------------------------------------------ the real Sun

@functools.lru_cache(maxsize=4096)
def _mission_environment(jd):
    """:func:`~cubesat_thermal.sun.environment_on` kept per Julian date: the days of the
    mission do not change with the sliders, nor their environments."""
    return environment_on(jd)


class RealSunExplorer(Explorer):
    """Controls: a checkbox for the Earth–Sun distance (I_s(t) = 1367 W/m² (1 au / r)²,
    :func:`~cubesat_thermal.sun.solar_irradiance`) and the bare-surface emissivity ε_u.
    Readout: the year's coldest and warmest T_min, T_max with and without. Figure:
    Fig 17 for that ε_u with the constant I_s of the paper (grey) and, when checked,
    under the real Sun (coloured).

    The explorer sweeps β on a 1° grid (the book's figures use 0.5°; the extremes move
    by less than 0.01 K) and keeps the year of each ε_u it has seen, with and without
    the distance, and the day's environments of the mission, so a new ε_u costs the
    sweeps alone and the checkbox nothing new. ``state`` (SI): ``constant`` and ``real``
    (YearlyExtremes, ``real`` None when unchecked), ``t_min``, ``t_max`` K of the
    chosen model, ``t_min_day``, ``t_max_day``. ε_u = 0 shows the library's message.
    """

    title = "The real Sun: I_s follows the Earth–Sun distance"

    BETA_STEP = np.radians(1.0)

    def __init__(self, distance=True, eps_u=k.BARE_EMISSIVITY, draw=True):
        self._constant, self._real = {}, {}
        controls = {
            "distance": widgets.Checkbox(value=distance, description="Earth–Sun distance (I_s ∝ 1/r²)",
                                         indent=False),
            "eps_u": slider("bare-surface emissivity ε_u", eps_u, 0.0, 1.0, 0.01),
        }
        super().__init__(controls, draw=draw)

    def clear_cache(self):
        """Forget the results kept from earlier slider positions (the next change computes
        afresh, as on a first visit)."""
        self._constant.clear()
        self._real.clear()
        _mission_environment.cache_clear()

    def _year(self, eps_u, distance):
        kept = self._real if distance else self._constant
        key = float(eps_u)
        if key not in kept:
            if len(kept) >= 128:
                kept.clear()
            spacecraft = libertad2(eps_u=eps_u)
            if distance:
                kept[key] = yearly_extremes(spacecraft, PAPER_ORBIT, PAPER_LAUNCH, MISSION_DAYS,
                                            beta_step=self.BETA_STEP, environment=_mission_environment)
            else:
                kept[key] = yearly_extremes(spacecraft, PAPER_ORBIT, PAPER_LAUNCH, MISSION_DAYS,
                                            beta_step=self.BETA_STEP)
        return kept[key]

    def compute(self, distance, eps_u):
        constant = self._year(eps_u, False)
        real = self._year(eps_u, True) if distance else None
        chosen = real if distance else constant
        return {
            "distance": bool(distance), "eps_u": float(eps_u), "constant": constant, "real": real,
            "t_min": float(chosen.t_min.min()), "t_max": float(chosen.t_max.max()),
            "t_min_day": float(chosen.days[np.argmin(chosen.t_min)]),
            "t_max_day": float(chosen.days[np.argmax(chosen.t_max)]),
            "constant_t_min": float(constant.t_min.min()), "constant_t_max": float(constant.t_max.max()),
        }

    def readout(self, state):
        def date(day):
            return f"{PAPER_LAUNCH + _dt.timedelta(days=day):%d %b %Y}"

        model = "I<sub>s</sub>(t), the real Sun" if state["distance"] else "I<sub>s</sub> = 1367 W/m², the paper"
        return (f"ε<sub>u</sub> = {state['eps_u']:.2f}, {model}: coldest T<sub>min</sub> "
                f"<b>{celsius(state['t_min']):.2f} °C</b> (day {state['t_min_day']:.0f}, {date(state['t_min_day'])}), "
                f"warmest T<sub>max</sub> <b>{celsius(state['t_max']):.2f} °C</b> (day {state['t_max_day']:.0f}, "
                f"{date(state['t_max_day'])}); with I<sub>s</sub> fixed: {celsius(state['constant_t_min']):.2f} °C "
                f"and {celsius(state['constant_t_max']):.2f} °C.")

    def figure(self, state):
        return RealSunLive(MISSION_DAYS)

    def draw(self, state):
        self.live.update(state["constant"], state["real"], state["eps_u"])
