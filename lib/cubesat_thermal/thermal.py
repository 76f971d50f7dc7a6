"""The satellite temperature of the single-node model (Eq 1): the paper's split-interval
transient solve, the asymptotic periodic solution found directly, the mean temperature
T0 (Eqs 27–29), the time constant τ (Eq 32), and the extremes against β (Fig 16).

>>> from cubesat_thermal import libertad2
>>> from cubesat_thermal.thermal import periodic_temperature
>>> periodic = periodic_temperature(libertad2(), 7110e3, beta=0.0)
>>> round(periodic.t0, 3), round(periodic.time_constant / 60, 1)       # Eqs 28, 32
(270.237, 65.2)
>>> round(periodic.t_min - 273.15, 2), round(periodic.t_max - 273.15, 2)   # °C
(-20.74, 14.5)

Everything is SI: s, K, W, rad. The true anomaly ν is measured from the orbit point
nearest the Sun and advances as ν(t) = ω t (Eq 8 with ν0 = 0), so a time t and the
anomaly ω t are used interchangeably; one period is P = 2π/ω (Eq 10). The heat load
Q_tot(ν) (Eq 3) is an :class:`~cubesat_thermal.orbit_load.OrbitHeatLoad`, cut at its
breakpoints (:mod:`~cubesat_thermal.orbit_load`).

Two solvers integrate Eq 1, C dT/dt = −σ A_eff T⁴ + Q_tot(t):

* :func:`transient_temperature` is the paper's method: an adaptive Runge–Kutta (scipy
  ``solve_ivp`` RK45, rtol 1e-6, atol 1e-4, as the paper's ``ode45``), restarted at
  every breakpoint of every period with the state it reached, so that no step straddles
  a jump;
* :func:`periodic_temperature` finds the asymptotic periodic solution T(t + P) = T(t)
  directly, by periodic collocation (:mod:`~cubesat_thermal.collocation`):
  Hermite–Simpson (Lobatto IIIA, order 4, A-stable) on a grid of steps that never
  straddles a breakpoint, solved by Newton's method, with each Newton step a periodic
  linear recurrence solved with cumulative sums; the whole computation is vectorised
  over any number of β and surface finishes at once, which :func:`extremes_vs_beta`
  uses for Fig 16.
"""

import collections
from dataclasses import dataclass, field

import numpy as np
from scipy.integrate import solve_ivp

from . import constants as k
from ._validation import in_range, real_array, scalar
from .collocation import (
    PERIODIC_STEPS,
    check_steps,
    hermite_cubic,
    hermite_extremes,
    hermite_simpson,
    locate_step,
    refined_steps,
    step_grid,
)
from .constants import TWO_PI
from .environment import PAPER
from .orbit import CircularOrbit, check_betas, check_radius, check_single_beta
from .orbit_load import ALBEDO_SAMPLES, load_geometries, load_geometry, sweep_means, sweep_step_loads
from .power import (
    check_internal_power,
    collocated_mean_power,
    evaluate_callable_power,
    load_with_internal_power,
    orbit_mean_load_and_power,
    step_internal_power,
    sweep_mean_power,
)
from .spacecraft import Spacecraft, check_spacecraft

__all__ = ["ABSOLUTE_TOLERANCE", "MAX_SWEEP_STEPS", "RELATIVE_TOLERANCE", "PeriodicTemperature", "TemperatureExtremes",
           "equilibrium_temperature", "extremes_vs_beta", "linear_time_constant", "mean_temperature",
           "periodic_temperature", "time_constant", "transient_temperature"]

#: The paper's ode45 tolerances (relative, absolute in K), used by the transient solve.
RELATIVE_TOLERANCE = 1e-6
ABSOLUTE_TOLERANCE = 1e-4

#: The most collocation steps one periodic solve may hold over all its (surface finish,
#: β) cases: about 3 s and a few hundred MB. A yearly sweep (182 β) at the paper's
#: 128 steps holds 23 296; a small heat capacity raises the steps per orbit (8 per τ).
MAX_SWEEP_STEPS = 1 << 18


def _check_heat_capacity(heat_capacity):
    return scalar("heat_capacity", heat_capacity, 0.0, np.inf, low_open=True, unit="J/K")


# ---------------------------------------------------------------- T0 and τ (Eqs 28, 32)

def equilibrium_temperature(mean_load, effective_area):
    """T0 = (Q0 / (A_eff σ))^(1/4) (Eq 28), K: the temperature at which the effective
    area ``effective_area`` (A_eff, m², Eq 2) radiates the orbit-mean load ``mean_load``
    (Q0, W, Eq 29). Numbers or arrays (broadcast)."""
    q0 = in_range("mean_load", mean_load, 0.0, np.inf, unit="W")
    area = in_range("effective_area", effective_area, 0.0, np.inf, low_open=True, unit="m²")
    q0, area = _plain(q0), _plain(area)
    return (q0 / (area * k.STEFAN_BOLTZMANN)) ** 0.25


def linear_time_constant(heat_capacity, effective_area, t0):
    """τ = C / (4 A_eff σ T0³) (Eq 32), s, for the heat capacity ``heat_capacity`` (C,
    J/K), the effective area ``effective_area`` (m²) and the mean temperature ``t0``
    (K). Numbers or arrays (broadcast)."""
    c = in_range("heat_capacity", heat_capacity, 0.0, np.inf, low_open=True, unit="J/K")
    area = in_range("effective_area", effective_area, 0.0, np.inf, low_open=True, unit="m²")
    t0 = in_range("t0", t0, 0.0, np.inf, low_open=True, unit="K")
    c, area, t0 = _plain(c), _plain(area), _plain(t0)
    return c / (4.0 * area * k.STEFAN_BOLTZMANN * t0**3)


def _plain(value):
    """A 0-d array as a Python float (whose power is the C library's), else the array."""
    return float(value) if value.ndim == 0 else value


def mean_temperature(spacecraft, radius, beta=0.0, *, environment=PAPER, internal_power=0.0, attitude="nadir"):
    """T0 = ((Q0 + P̄) / (A_eff σ))^(1/4) (Eq 28, with Q0 the orbit mean of Q_tot, Eq 29,
    and P̄ the orbit mean of the internal dissipation, 0 in the paper), K.

    Q0 is computed accurately (:attr:`OrbitHeatLoad.mean`: the jumping solar part in
    closed form piece by piece). At the paper's parameters (Libertad 2, R = 7110 km,
    β = 0) Q0 = 15.916181 W (solar 11.360375 W, which is also (I_s/2π)[2 α₄A₄
    + 2 α₂A₂(1 − sin ξ) + (α₁A₁ + α₆A₆)(1 + cos ξ)] by hand; albedo 2.626318 W; Earth IR
    1.929488 W), A_eff = 0.0526322 m² and T0 = 270.2365 K, where the paper prints
    270.210 K (−2.9 °C).

    Why the paper is 0.027 K lower. T0 moves by T0/(4 Q0) ≈ 4.24 K per watt of Q0 and
    by −T0/(4 A_eff) per m² of A_eff. Each candidate, recomputed with everything else
    held exact:

    * the rounded optics the paper prints, α_avg = 0.578 and ε_avg = 0.557 on the three
      cell faces, instead of the mixing rules' 0.578468 and 0.557024 (Eqs 7, 18): Q0
      = 15.909249 W, A_eff = 0.05263 m², T0 = **270.2098 K**, the printed 270.210 K
      (α alone gives 270.2074 K, ε alone 270.2390 K);
    * Q0 from a uniform anomaly grid, whose rectangle rule steps over the two eclipse
      jumps of about 15 W: 100 points 270.489 K, 360 points 270.332 K, 720 points
      270.244 K (361 points happen to give 270.218 K): the error is O(1/n) and its sign
      depends on where the jumps fall between samples;
    * Eq 27 by the trapezoid rule over the RK45 output of period 50: over the solver's
      own 30 steps 270.335 K, with four output points per step (ode45's default
      Refine) 270.243 K — too high, and the paper reports its two values agreeing;
    * σ = 5.67e-8 instead of CODATA 2014's 5.670373e-8: 270.241 K;
    * R_E = 6371 km (mean radius) instead of 6378 km: 270.205 K, but then ξ = 63.6°,
      not the paper's 63.8°.

    Only the rounded optics reproduce the printed value (to 0.0002 K), so the paper
    evidently used α_avg = 0.578 and ε_avg = 0.557 as printed. The library keeps the
    unrounded mixing rules and does not tune to 270.210 K.

    ``spacecraft`` a :class:`Spacecraft`; ``radius`` m; ``beta`` rad; ``environment``
    an :class:`~cubesat_thermal.environment.Environment` (default the paper's);
    ``internal_power`` W, a number ≥ 0, ``"harvested"`` or ``"harvested_mean"`` (both
    give the orbit-mean harvested power here; :mod:`~cubesat_thermal.power`);
    ``attitude`` "nadir" (the paper's, default), "sun" or "tumbling"
    (:mod:`~cubesat_thermal.attitude`).
    """
    load, power = orbit_mean_load_and_power(spacecraft, radius, beta, environment, internal_power, attitude)
    return equilibrium_temperature(load.mean + power, load.effective_area)


def time_constant(spacecraft, radius, beta=0.0, heat_capacity=k.HEAT_CAPACITY, *, environment=PAPER,
                  internal_power=0.0):
    """τ = C / (4 A_eff σ T0³) (Eq 32), s: the relaxation time of the linearised Eq 31
    about T0 (Eq 28). ≈ 65.2 min at the paper's parameters. ``radius`` m, ``beta`` rad,
    ``heat_capacity`` C, J/K; ``environment`` and ``internal_power`` as for
    :func:`mean_temperature` (T0 includes the internal dissipation)."""
    heat_capacity = _check_heat_capacity(heat_capacity)
    load, power = orbit_mean_load_and_power(spacecraft, radius, beta, environment, internal_power)
    t0 = equilibrium_temperature(load.mean + power, load.effective_area)
    return linear_time_constant(heat_capacity, load.effective_area, t0)


# ------------------------------------------------------------------ transient (Eq 1)

def transient_temperature(spacecraft, radius, beta, t_end, t_initial, heat_capacity=k.HEAT_CAPACITY, *,
                          times=None, environment=PAPER, internal_power=0.0, attitude="nadir"):
    """T(t) from Eq 1, C dT/dt = −σ A_eff T⁴ + Q_tot(t), from T(0) = ``t_initial`` (K)
    to ``t_end`` (s), integrated the way the paper did (Figs 8, 15).

    scipy ``solve_ivp`` RK45 (the ``ode45`` pair) with rtol 1e-6 and atol 1e-4 K, the
    time axis split at every breakpoint of every period (:func:`load_breakpoints`: at β = 0
    the paper's 0°, 90°, 180° ∓ ξ, 270°, plus the period boundaries) and the solver
    restarted at each with the state it ended with, so that no step straddles a jump of
    Q_tot or of its derivative. Q_tot(t) is an :class:`OrbitHeatLoad` evaluated at the
    solver's own times: the solar part exactly, on the piece being integrated (so the
    one-sided value at its ends), the albedo from its trigonometric interpolant
    (continuous over the whole orbit; error ≤ 1.1e-3 W, worth < 1e-4 K), Earth IR
    constant.

    ``spacecraft`` a :class:`Spacecraft`; ``radius`` m; ``beta`` rad; ``heat_capacity``
    C in J/K (921.6, one kilogram of aluminium); ``environment`` an
    :class:`~cubesat_thermal.environment.Environment` (default the paper's);
    ``internal_power`` P, W, added to the right side of Eq 1: a number, ``"harvested"``,
    ``"harvested_mean"`` or a callable P(ν) (:mod:`~cubesat_thermal.power`);
    ``attitude`` "nadir" (the paper's, default), "sun" or "tumbling"
    (:mod:`~cubesat_thermal.attitude`: for faces turning relative to nadir the Earth-IR
    load varies along the orbit too). Returns ``(times, temperatures)`` in s
    and K: the solver's steps (each split point once), or, if ``times`` (s, in
    [0, t_end]) is given, the solution there from each segment's RK45 dense output
    (the same steps: asking for output does not change the solution).
    """
    check_spacecraft(spacecraft)
    radius, beta = check_radius(radius), check_single_beta(beta)
    t_end = scalar("t_end", t_end, 0.0, np.inf, low_open=True, unit="s")
    t_initial = scalar("t_initial", t_initial, 0.0, np.inf, low_open=True, unit="K")
    heat_capacity = _check_heat_capacity(heat_capacity)
    if times is not None:
        times = real_array("times", times)
        misshapen = times.ndim != 1 or times.size == 0
        if misshapen or np.any(times < 0) or np.any(times > t_end):
            got = f"shape {times.shape}" if misshapen else f"values in [{times.min():g}, {times.max():g}]"
            raise ValueError(f"times must be a non-empty 1-D array of times in [0, t_end] = [0, {t_end:g}] s, "
                             f"got {got}")
    power = check_internal_power(internal_power, allow_callable=True)
    geometry = load_geometry(spacecraft, radius, beta, ALBEDO_SAMPLES, environment,
                             attitude)
    load, extra = load_with_internal_power(geometry, spacecraft, power)
    omega, period = load.mean_motion, load.period
    sigma_area = k.STEFAN_BOLTZMANN * load.effective_area
    harmonics = np.arange(len(load.albedo_cosine))
    alb_c, alb_s = load.albedo_cosine, load.albedo_sine
    if load.earth_ir_cosine is not None:                  # faces turning relative to nadir
        alb_c, alb_s = alb_c + load.earth_ir_cosine, alb_s + load.earth_ir_sine
    steady = load.earth_ir

    def rate(t, y, c0, c1, c2):
        nu = omega * t
        kn = harmonics * nu
        q = c0 + c1 * np.cos(nu) + c2 * np.sin(nu) + steady + np.cos(kn) @ alb_c + np.sin(kn) @ alb_s
        if extra is not None:
            q = q + evaluate_callable_power(extra, nu)
        return (q - sigma_area * y**4) / heat_capacity

    # Split points: each period's breakpoints, up to t_end.
    split = load.breakpoints[:-1] / omega
    periods = int(np.ceil(t_end / period))
    starts = (np.arange(periods)[:, None] * period + split[None, :]).ravel()
    pieces = np.tile(np.arange(len(split)), periods)
    inside = starts < t_end * (1.0 - 1e-15)
    starts, pieces = starts[inside], pieces[inside]
    ends = np.append(starts[1:], t_end)

    out_t, out_y = [np.array([0.0])], [np.array([t_initial])]
    state = t_initial
    for start, end, piece in zip(starts, ends, pieces):
        if times is not None:
            last = end == ends[-1]
            wanted = times[(times >= start) & ((times <= end) if last else (times < end))]
        sol = solve_ivp(rate, (start, end), [state], method="RK45", rtol=RELATIVE_TOLERANCE,
                        atol=ABSOLUTE_TOLERANCE, args=tuple(load.solar_coefficients[piece]),
                        dense_output=times is not None and wanted.size > 0)
        if not sol.success:      # pragma: no cover - RK45 does not fail on this ODE
            raise RuntimeError(sol.message)
        state = sol.y[0, -1]
        if times is None:
            out_t.append(sol.t[1:])
            out_y.append(sol.y[0, 1:])
        elif wanted.size:
            out_t.append(wanted)
            out_y.append(sol.sol(wanted)[0])
    if times is None:
        return np.concatenate(out_t), np.concatenate(out_y)
    picked_t, picked_y = np.concatenate(out_t[1:]), np.concatenate(out_y[1:])
    # Each requested time fell in exactly one segment; put the values back in order.
    order = np.argsort(picked_t, kind="stable")
    result = np.empty_like(times)
    result[np.argsort(times, kind="stable")] = picked_y[order]
    return times.copy(), result


# ------------------------------------------------------------ periodic collocation

@dataclass(frozen=True)
class _Collocated:
    """The periodic collocation of every (surface finish, β) case: step starts
    ``start`` (B, n) rad; step lengths ``h`` s, node and midpoint temperatures
    ``temperature``, ``midpoint`` K and the one-sided rates ``rate_start``,
    ``rate_end`` K/s, all (S, B, n); ``q0`` W (the external load), ``power`` W (the
    orbit-mean internal dissipation), ``t0`` K, ``time_constant`` τ s (Eq 32) and the
    extremes over each period ``t_min``, ``t_max`` K (between nodes too), (S, B); the
    orbit's ``period`` s and ``mean_motion`` rad/s."""

    start: np.ndarray
    h: np.ndarray
    temperature: np.ndarray
    midpoint: np.ndarray
    rate_start: np.ndarray
    rate_end: np.ndarray
    q0: np.ndarray
    t0: np.ndarray
    power: np.ndarray
    time_constant: np.ndarray
    t_min: np.ndarray
    t_max: np.ndarray
    period: float
    mean_motion: float


@dataclass(frozen=True)
class PeriodicTemperature:
    """The asymptotic periodic solution T_β(t) of Eq 1 over one orbit.

    ``true_anomaly`` (rad) and ``time`` (s) run from 0 to 2π and P inclusive (the last
    temperature repeats the first) on steps that never straddle a breakpoint;
    ``temperature`` K. ``t_min``, ``t_max`` K: the extremes of the solution (between
    nodes too). ``t0`` K: the mean temperature of Eq 28 from ``q0`` W (Eq 29, exact
    piecewise) plus ``internal_power`` W, the orbit mean of the internal dissipation
    (0 in the paper's model), T0 = ((Q0 + P̄)/(σ A_eff))^(1/4); ``time_constant`` τ s
    (Eq 32). ``rate_start`` and ``rate_end`` are the
    one-sided dT/dt (K/s) at the two ends of each step, from which
    :meth:`temperature_at` interpolates (the collocation's own cubic).
    """

    beta: float
    period: float
    true_anomaly: np.ndarray
    time: np.ndarray
    temperature: np.ndarray
    t_min: float
    t_max: float
    t0: float
    q0: float
    time_constant: float
    rate_start: np.ndarray = field(repr=False)
    rate_end: np.ndarray = field(repr=False)
    midpoint_temperature: np.ndarray = field(repr=False)
    internal_power: float = 0.0

    def temperature_at(self, time):
        """T(t), K, at any times t (s; taken modulo the period), by the collocation cubic."""
        step, s = locate_step(self.time, np.mod(real_array("time", time), self.period))
        h = self.time[step + 1] - self.time[step]
        return hermite_cubic(self.temperature[step], self.temperature[step + 1],
                             self.rate_start[step], self.rate_end[step], h, s)

    def _simpson(self, values_nodes, values_mid):
        h = np.diff(self.time)
        return float(np.sum(h * (values_nodes[:-1] + 4.0 * values_mid + values_nodes[1:])) / 6.0 / self.period)

    @property
    def time_average(self):
        """T̄ = (1/P) ∫₀^P T dt (Eq 40), K, by the collocation's Simpson rule."""
        return self._simpson(self.temperature, self.midpoint_temperature)

    @property
    def jensen_gap(self):
        """δ = T̄ − T0 (Eq 40), K: negative for any non-constant T (Jensen's inequality)."""
        return self.time_average - self.t0

    @property
    def t0_from_temperature(self):
        """T0 by Eq 27, (1/P ∫ T⁴ dt)^(1/4), K, from the computed periodic T(t): the
        paper's check against Eq 28 (``t0``)."""
        return self._simpson(self.temperature**4, self.midpoint_temperature**4) ** 0.25


_GRIDS = collections.OrderedDict()


def _step_grid(breakpoints, n_steps):
    """:func:`~cubesat_thermal.collocation.step_grid`, the last few thousand kept by
    their breakpoints and step count (read-only): every design sky of a year, and every
    finish, cuts the orbit at the same points."""
    key = (breakpoints.tobytes(), n_steps)
    grid = _GRIDS.get(key)
    if grid is None:
        grid = step_grid(breakpoints, n_steps)
        for part in grid:
            part.flags.writeable = False
        _GRIDS[key] = grid
        if len(_GRIDS) > 4096:
            _GRIDS.popitem(last=False)
    return grid


def _solve_periodic(crafts, radius, betas, heat_capacity, steps, power, albedo_samples, environment, attitude):
    """The periodic collocation for every (spacecraft, β) pair at once, as a
    :class:`_Collocated`: ``crafts`` the surface finishes (their faces alike; the first
    is checked as the load geometry's, the others against it, named ``spacecraft[i]``),
    ``radius`` m and ``betas`` rad (checked), ``power`` a checked
    :class:`~cubesat_thermal.power.InternalPower` (None: none); the loads' geometry is
    built here, one per β (:func:`~cubesat_thermal.orbit_load.load_geometry`)."""
    geometries = load_geometries(crafts[0], radius, betas, albedo_samples, environment, attitude)
    for i, craft in enumerate(crafts[1:], 1):
        geometries[0].check(craft, f"spacecraft[{i}]")
    alpha = np.array([c.absorptivity for c in crafts])                             # (S, 6)
    eps = np.array([c.emissivity for c in crafts])
    area = np.array([c.a_eff for c in crafts])[:, None]                            # (S, 1)
    orbit = CircularOrbit(radius)
    omega, period = orbit.mean_motion, orbit.period
    p_mean = sweep_mean_power(power, geometries, crafts)                           # (S, B)
    q0 = sweep_means(geometries, alpha, eps)                                       # (S, B)
    t0 = equilibrium_temperature(q0 + p_mean, area)
    # Keep h/τ small when the heat capacity is small (τ ∝ C) or the orbit long.
    tau = linear_time_constant(heat_capacity, area, t0)
    needed = refined_steps(steps, period, float(np.min(tau)),
                           f"radius {orbit.radius:g} m and heat_capacity {heat_capacity:g} J/K")
    cases = len(geometries) * len(crafts)
    if cases * needed > MAX_SWEEP_STEPS:
        raise ValueError(
            f"radius {orbit.radius:g} m and heat_capacity {heat_capacity:g} J/K need {needed} collocation steps per "
            f"orbit (8 per time constant tau = {float(np.min(tau)):.4g} s), and {cases} cases (surface finishes x "
            f"betas) at once would need {cases * needed} steps, more than {MAX_SWEEP_STEPS}: sweep fewer betas (a "
            "coarser beta_step) or fewer finishes, or take a larger heat capacity")
    grids = [_step_grid(g.breakpoints, needed) for g in geometries]
    start = np.array([grid[0] for grid in grids])                                  # (B, n)
    width = np.array([grid[1] for grid in grids])
    h = np.broadcast_to(width / omega, (len(crafts),) + width.shape)               # (S, B, n)
    collocated = None
    if power is not None and power.kind == "callable":      # the mean the collocation integrates
        collocated = collocated_mean_power(power, grids, h, period, p_mean, crafts)
    q = step_internal_power(power, geometries, crafts, grids, p_mean)
    q = q + sweep_step_loads(geometries, alpha, eps, grids)                        # (S, B, n, 3)
    sigma_area = np.broadcast_to(k.STEFAN_BOLTZMANN * area, t0.shape)
    cap = np.full(t0.shape, heat_capacity)
    t, tm, fs, fe = hermite_simpson(h, q[..., 0], q[..., 1], q[..., 2], sigma_area, cap, t0)
    t_min, t_max = hermite_extremes(t, fs, fe, h)
    if collocated is not None:
        p_mean = collocated
        t0 = equilibrium_temperature(q0 + p_mean, area)
        tau = linear_time_constant(heat_capacity, area, t0)
    return _Collocated(start=start, h=h, temperature=t, midpoint=tm, rate_start=fs, rate_end=fe, q0=q0, t0=t0,
                       power=p_mean, time_constant=tau, t_min=t_min, t_max=t_max, period=period,
                       mean_motion=omega)


def periodic_temperature(spacecraft, radius, beta, heat_capacity=k.HEAT_CAPACITY, *, steps=PERIODIC_STEPS,
                         albedo_samples=ALBEDO_SAMPLES, environment=PAPER, internal_power=0.0, attitude="nadir"):
    """The asymptotic periodic temperature T_β(t) of Eq 1 (Figs 8, 9b), found directly.

    Periodic collocation (Hermite–Simpson, order 4) on ``steps`` steps per orbit that
    never straddle a breakpoint of Q_tot, solved by Newton's method from T ≡ T0 (Eq 28;
    the first Newton step is the linearised Eq 31, two more reach 1e-7 K): the
    periodicity T(P) = T(0) is built into the equations rather than reached by marching
    period after period, as :func:`transient_temperature` does, with which it agrees
    after 50 periods to about 1e-3 K (the RK45 tolerance; the collocation itself is
    converged to 1e-5 K at 128 steps).

    ``spacecraft`` a :class:`Spacecraft`; ``radius`` the orbit radius, m; ``beta`` rad
    in [−π/2, π/2]; ``heat_capacity`` C, J/K; ``albedo_samples`` as in
    :func:`orbit_heat_load`; ``environment`` an
    :class:`~cubesat_thermal.environment.Environment` (default the paper's);
    ``internal_power`` P, W, dissipated inside (C dT/dt = Q_tot + P − σ A_eff T⁴): a
    number ≥ 0, ``"harvested"``, ``"harvested_mean"`` or a callable P(ν)
    (:mod:`~cubesat_thermal.power`). Returns a :class:`PeriodicTemperature` (K, s,
    rad, W) carrying T0 (Eqs 28, 29) and τ (Eq 32) as well. ``attitude`` "nadir" (the
    paper's, default), "sun" or "tumbling" (:mod:`~cubesat_thermal.attitude`).
    """
    radius, beta = check_radius(radius), check_single_beta(beta)
    heat_capacity = _check_heat_capacity(heat_capacity)
    steps = check_steps(steps)
    power = check_internal_power(internal_power, allow_callable=True)
    solved = _solve_periodic([spacecraft], radius, [beta], heat_capacity, steps, power, albedo_samples,
                             environment, attitude)
    t = solved.temperature[0, 0]
    nu = np.append(solved.start[0], TWO_PI)
    return PeriodicTemperature(
        beta=beta, period=solved.period, true_anomaly=nu, time=nu / solved.mean_motion,
        temperature=np.append(t, t[0]), t_min=float(solved.t_min[0, 0]), t_max=float(solved.t_max[0, 0]),
        t0=float(solved.t0[0, 0]), q0=float(solved.q0[0, 0]), time_constant=float(solved.time_constant[0, 0]),
        rate_start=solved.rate_start[0, 0], rate_end=solved.rate_end[0, 0],
        midpoint_temperature=solved.midpoint[0, 0], internal_power=float(solved.power[0, 0]))


@dataclass(frozen=True)
class TemperatureExtremes:
    """T_max(β) = max_t T_β(t) and T_min(β) = min_t T_β(t) (Fig 16), K, against
    ``beta`` (rad). Shapes (n_β,) for one spacecraft, (n_spacecraft, n_β) for several."""

    beta: np.ndarray
    t_min: np.ndarray
    t_max: np.ndarray


def extremes_vs_beta(spacecraft, radius, betas, heat_capacity=k.HEAT_CAPACITY, *, environment=PAPER,
                     internal_power=0.0, attitude="nadir"):
    """T_min(β) and T_max(β) of the periodic solution of Eq 1 (Fig 16), K.

    ``spacecraft`` is a :class:`Spacecraft`, or a sequence of them that differ only in
    their surface optics (e.g. ``[libertad2(eps_u=e) for e in (0.05, 0.1, 0.5)]``):
    the geometry of the loads (eclipse, terminators, albedo view factors from
    :func:`~cubesat_thermal.fluxes.load_factors`) is computed once per β and reused for
    every finish. ``radius`` m; ``betas`` rad in [−π/2, π/2], a number or 1-D array;
    ``heat_capacity`` J/K; ``environment`` an
    :class:`~cubesat_thermal.environment.Environment` (default the paper's);
    ``internal_power`` W, dissipated inside: a number ≥ 0, a 1-D array with one value
    per β, ``"harvested"`` (as made) or ``"harvested_mean"`` (its orbit mean at each β)
    (:mod:`~cubesat_thermal.power`); ``attitude`` "nadir" (the paper's, default), "sun"
    or "tumbling" (:mod:`~cubesat_thermal.attitude`).

    All (spacecraft, β) cases are solved together, as one array, by the periodic
    collocation of :func:`periodic_temperature` (same steps and loads, so the same
    extremes to rounding); the extremes are taken over each step's collocation cubic.
    Returns :class:`TemperatureExtremes`, arrays of shape (n_β,) for one spacecraft or
    (n_spacecraft, n_β) for a sequence.
    """
    several = not isinstance(spacecraft, Spacecraft)
    try:
        crafts = list(spacecraft) if several else [spacecraft]
    except TypeError:
        raise ValueError("spacecraft must be a Spacecraft or a sequence of them, "
                         f"got {type(spacecraft).__name__}") from None
    if not crafts:
        raise ValueError("spacecraft must be a Spacecraft or a non-empty sequence of them, got an empty sequence")
    check_spacecraft(crafts[0], "spacecraft[0]" if several else "spacecraft")
    radius = check_radius(radius)
    betas = check_betas(betas)
    heat_capacity = _check_heat_capacity(heat_capacity)
    power = check_internal_power(internal_power, n_betas=len(betas))
    solved = _solve_periodic(crafts, radius, betas, heat_capacity, PERIODIC_STEPS, power, ALBEDO_SAMPLES,
                             environment, attitude)
    t_min, t_max = solved.t_min, solved.t_max
    if not several:
        t_min, t_max = t_min[0], t_max[0]
    return TemperatureExtremes(beta=betas.copy(), t_min=t_min, t_max=t_max)
