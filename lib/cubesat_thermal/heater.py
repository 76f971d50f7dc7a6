"""A thermostat heater: its rating, duty cycle and orbit-mean power, and what it leaves
of the power budget.

>>> import numpy as np
>>> import cubesat_thermal as ct
>>> from cubesat_thermal.units import kelvin
>>> box = ct.size_heater(ct.libertad2(), ct.ORBIT_RADIUS, np.radians(18.5), kelvin(0.0))
>>> round(box.rating, 2), round(box.harvest, 2)          # W: the whole box held at 0 °C
(14.68, 3.79)
>>> round(box.duty_cycle, 3), round(box.orbit_mean_power, 2), round(box.budget_left, 2)
(0.09, 1.32, 2.47)
>>> cold = ct.size_heater(ct.libertad2(), ct.ORBIT_RADIUS, 0.0, kelvin(0.0))
>>> round(cold.orbit_mean_power, 2), round(cold.harvest, 2), round(cold.budget_left, 2)   # W, β = 0
(3.3, 2.48, -0.82)
>>> blanket = ct.network.shell_and_components(460.8, 460.8, 0.02, 0.003)    # chapter 11's
>>> battery = ct.size_heater(ct.libertad2(), ct.ORBIT_RADIUS, 0.0, kelvin(0.0),
...                          network=blanket, node="components")
>>> round(battery.rating, 1), round(battery.duty_cycle, 2), round(battery.orbit_mean_power, 2)
(1.0, 0.19, 0.2)
>>> round(battery.budget_left, 2), battery.switches
(2.28, 1)

The lesson. Holding the whole satellite (the single node) at 0 °C at the coldest
instant of Libertad 2's orbit at β = 18.5° takes a heater of 14.7 W, almost four times
the 3.8 W its cells harvest on average over that orbit. It is ON for 9 % of the orbit,
in eclipse, so the battery must deliver 14.7 W then, and its orbit mean, 1.3 W, is a
third of the harvest; at β = 0 the mean, 3.3 W, is more than the 2.5 W harvested, and
the heater cannot be paid for at all. You cannot heat the whole box. Isolate what
needs the warmth instead, the battery among the components behind chapter 11's blanket
(G = 0.02 W/K, A_r ε_r = 0.003 m², half the paper's heat capacity on each side), and
heat it alone: at β = 0 about 1 W of rating, ON a fifth of the orbit, 0.2 W on average,
which the harvest pays for with 2.3 W to spare (at β = 18.5° that blanketed node, with
nothing dissipated, stays above 0 °C and needs no heater).

The model. The heater is an on/off element of ``rating`` P_h (W) on one node of the
thermal network (:mod:`~cubesat_thermal.network`), driven by a thermostat with
hysteresis: it switches ON when the node cools to the ``set_point`` T_set and OFF when
the node has warmed to T_set + ``hysteresis`` (K, > 0; a zero band would make an ideal
thermostat chatter, so it is refused). The node's equation gains P_h u(t), u = 1 while
ON and 0 while OFF, and the rest of the network is unchanged.

The periodic state. The network's equations (:func:`~cubesat_thermal.network.network_rates`)
are integrated over one orbit from ν = 0 by scipy's stiff Radau
(:func:`~cubesat_thermal.network.network_jacobian` as its Jacobian), piece by piece
between the loads' breakpoints (never across the jumps at eclipse entry and exit, each
piece with its own one-sided load), with *event detection* on the heated node: while
OFF an event at T = T_set (falling) stops the integration, the heater turns ON and the
integration restarts from that instant and state; while ON the same at T_set +
hysteresis (rising). The single node (the whole box, N = 1) is not stiff (its time
constant is of the order of the orbit) and is integrated instead by the classical
fourth-order Runge–Kutta on fixed steps of :data:`SINGLE_NODE_STEP` in each piece, its
load at the steps' ends and midpoints computed once for every orbit, each switch found
inside its step by a root find on the step's length and the rest of the step taken
from there (over an orbit the same T(P) as a tight DOP853 integration to about 1e-9
K, the time ON to 1e-7 s). That is the orbit map Φ: (T(0), u(0)) → (T(P), u(P)). The periodic
state is its fixed point, found by shooting: Newton's method on T(0) with u(0) held, the
Jacobian of Φ by finite differences (one extra orbit per node), safeguarded by
orbit-to-orbit iteration whenever a Newton step does not reduce the residual or the heater's
state at the end of the orbit is not the one it started with. It stops when T(P) and
T(0) agree to :data:`PERIODIC_TOLERANCE` and u(P) = u(0); if that has not happened
within :data:`MAX_ORBITS` orbits the heater's cycle spans several orbits (a band too wide
for the rating to cross in one orbit is refused before any shooting) and that is a
ValueError naming the hysteresis and the rating. Three cases need no shooting: if
the node without the heater never cools to T_set, the heater never switches on
(duty 0); if with the heater always on it never warms to T_set + hysteresis, it never
switches off (duty 1; both are the collocation of
:func:`~cubesat_thermal.network.network_periodic`, with the heater's power added); and
if with the heater always on it never even reaches T_set, the rating is too small to
ever reach the set point: a ValueError.

The rating. Without a network the satellite is the paper's single node, C dT/dt = Q(t)
− σ A_eff T⁴ + P_h u(t), Q(t) the absorbed load of Eq 3 with the internal power, as
:func:`~cubesat_thermal.thermal.periodic_temperature` has it. Held at T_set, the node
needs at most σ A_eff T_set⁴ − min_t Q(t): that rating, in closed form, holds T ≥ T_set
at the coldest instant of the orbit (``closed_form``), and it is the one sized. It is
also the smallest that holds whenever the node reaches T_set while Q is at its minimum
(in eclipse, where Q is the Earth IR alone and nearly constant: any less and the node
drops below T_set for the rest of the eclipse), as Libertad 2's does at β = 18.5°; a
node that never cools to T_set without a heater needs none (rating 0). On a
network there is no closed form (the heated node's need depends on the other nodes,
which the heater warms too), so the smallest rating whose periodic state keeps the node
no more than :data:`SET_POINT_SLACK` below T_set is found by bisection to
:data:`RATING_TOLERANCE`, between the rating with which the node, heated all orbit,
just reaches T_set at its coldest (a lower bound, found by a root find on the
collocation) and a rating found to hold. A ``rating`` may also be given.

The energy book-keeping. The heater is paid for with electricity, out of the orbit-mean
harvest H (:func:`~cubesat_thermal.power.orbit_mean_harvested_power`, for the attitude
flown), as the components' load L is in :func:`~cubesat_thermal.power.power_balance`:
L + P̄_h ≤ H, with P̄_h = P_h × duty cycle the heater's orbit mean. ``budget_left`` =
H − L − P̄_h, negative when the heater cannot be paid for. For the single node L is
``internal_power`` (a number, the components' load; H for ``"harvested"`` and
``"harvested_mean"``), and the heat of Q(t) is the library's (on a body with cells a
load returns the whole harvest as heat, :mod:`~cubesat_thermal.power`); the heater's
heat is added to it, so with a load on a body with cells the heater's share of the
harvest is counted twice (once as the shunted rest, once as the heater), which warms the
node by about P̄_h/(4σ A_eff T³) and shortens the duty cycle a little. With the
default ``internal_power=0`` (the paper's model, whose harvest is not returned as heat)
the heater's heat is the only electric heat. On a network L is the orbit mean of what
its nodes dissipate (their ``power``), and the network's loads are those of
:func:`~cubesat_thermal.network.network_periodic` (no shunt).
"""

from dataclasses import dataclass, field, replace

import numpy as np
from scipy.integrate import solve_ivp
from scipy.optimize import brentq, minimize_scalar

from . import constants as k
from ._validation import scalar
from .collocation import PERIODIC_STEPS, check_steps, hermite_cubic
from .constants import TWO_PI
from .environment import PAPER
from .fourier import trigonometric_series
from .network import (
    Node,
    ThermalNetwork,
    _prepare,
    network_jacobian,
    network_periodic,
    network_rates,
)
from .orbit import CircularOrbit, check_radius, check_single_beta
from .orbit_load import ALBEDO_SAMPLES, OrbitHeatLoad, load_geometry
from .power import (
    HARVESTED,
    HARVESTED_MEAN,
    check_internal_power,
    combined_load,
    has_cells,
    load_with_internal_power,
    power_at,
    power_mean,
    scaled_load,
)
from .spacecraft import check_spacecraft

__all__ = ["HeaterSizing", "size_heater", "thermostat_periodic", "PERIODIC_TOLERANCE", "MAX_ORBITS", "MAX_SWITCHES",
           "RATING_TOLERANCE", "SET_POINT_SLACK", "RELATIVE_TOLERANCE", "ABSOLUTE_TOLERANCE", "SINGLE_NODE_STEP"]

#: The periodic state with the thermostat: T(P) and T(0) agree to this, K (and the
#: heater is in the same state at both ends).
PERIODIC_TOLERANCE = 1e-6
#: The most orbits (shots and Newton's finite differences together) one periodic solve may take.
MAX_ORBITS = 100
#: The most times the heater may switch on in one orbit before the band is called too narrow.
MAX_SWITCHES = 1000
#: The sized rating on a network is found to this, W (it errs on the side that holds).
RATING_TOLERANCE = 0.01
#: A node whose minimum is no more than this below the set point is held at it, K (the
#: integration's accuracy at the switching events, well below the dip of a rating
#: RATING_TOLERANCE too small).
SET_POINT_SLACK = 1e-5
#: scipy Radau's tolerances in the thermostat's integration of a network (relative; absolute, K).
RELATIVE_TOLERANCE = 1e-8
ABSOLUTE_TOLERANCE = 1e-6

_SINGLE = "satellite"          # the single node's name (network.single_node)
_SAMPLES_PER_STEP = 8          # dense-output samples between two integrator steps, for the extremes
#: The single node's fixed step, s (about 600 an orbit): RK4's error over an orbit
#: is then about 1e-9 K (measured against DOP853 at 1e-13), well inside PERIODIC_TOLERANCE.
SINGLE_NODE_STEP = 10.0
_SAMPLES_PER_SINGLE_STEP = 4   # Hermite samples per fixed step of the single node (every 2.5 s), for the extremes


# ------------------------------------------------------------------ the result

@dataclass(frozen=True)
class HeaterSizing:
    """A thermostat heater on one node, over the periodic orbit it keeps.

    ``node`` the heated node's name ("satellite" for the single node); ``set_point`` and
    ``hysteresis`` K (ON below T_set, OFF above T_set + hysteresis); ``rating`` W, the
    power while ON; ``closed_form`` W, σ A_eff T_set⁴ − min Q(t) for the single node
    (None on a network); ``sized`` whether the rating was sized (True) or given;
    ``duty_cycle`` the fraction of the orbit the heater is ON; ``orbit_mean_power`` W,
    rating × duty cycle; ``harvest`` H W, the orbit-mean harvested power; ``load`` L W,
    the components' orbit-mean load; ``budget_left`` W, H − L − orbit_mean_power
    (negative: the heater cannot be paid for); ``t_min``, ``t_max`` K, the heated node's
    extremes over the periodic orbit with the heater; ``switches`` the number of times
    the heater switches ON per orbit; ``residual`` K, |T(P) − T(0)| of the periodic
    state found; ``orbits`` the orbits integrated to find it. ``names``, ``time`` (s,
    0 … P), ``temperature`` (times, N) K of every node and ``heater_on`` (times,) of the
    periodic orbit, for plotting (each switch appears twice, once on each side);
    ``state`` the periodic state found ((T(0), u(0), the orbit map's Jacobian or
    None), as :func:`thermostat_periodic` returns it: a ``guess`` for a sizing nearby)."""

    node: str
    set_point: float
    hysteresis: float
    rating: float
    closed_form: object
    sized: bool
    duty_cycle: float
    orbit_mean_power: float
    harvest: float
    load: float
    budget_left: float
    t_min: float
    t_max: float
    switches: int
    residual: float
    orbits: int
    names: tuple = field(repr=False)
    time: np.ndarray = field(repr=False)
    temperature: np.ndarray = field(repr=False)
    heater_on: np.ndarray = field(repr=False)
    state: tuple = field(default=None, repr=False, compare=False)


# ------------------------------------------------------------------ one orbit, event driven

class _Thermostat:
    """The network's equations with an on/off heater on node ``index``, integrated over
    one orbit with event detection (see the module docstring)."""

    def __init__(self, prepared, index, set_point, hysteresis, rating, period):
        _, _, loads, powers, breakpoints, emission, capacity, lap_g, lap_r = prepared
        self.loads, self.powers = loads, powers
        self.emission, self.capacity, self.lap_g, self.lap_r = emission, capacity, lap_g, lap_r
        self.index, self.on_at, self.off_at, self.rating = index, set_point, set_point + hysteresis, rating
        self.period = period
        self.omega = TWO_PI / period
        self.edges = breakpoints * (period / TWO_PI)
        self.pieces = np.arange(len(breakpoints) - 1)
        self.solar, self.cosine, self.sine, self.constant, self.called = self._tables()
        self.harmonics = np.arange(self.cosine.shape[1])
        self._steps = None             # the single node's fixed steps and loads (_grid), once needed
        # the single node's C, e = σ(εA) + σ L_R and g = L_G as plain floats (_single_rate)
        self._single = (float(capacity[0]), float(emission[0] + lap_r[0, 0]), float(lap_g[0, 0]))

    def _tables(self):
        """Each node's heat as coefficients, so that one call evaluates all nodes: the
        solar (pieces, N, 3) of 1, cos ν, sin ν, the harmonic series (N, K) of cos kν and
        sin kν (albedo, and Earth IR of turning faces), the constants (N,), W; and the
        callables left to evaluate, [(node, P(ν))]."""
        n = len(self.loads)
        parts = [[] for _ in range(n)]
        constant, called = np.zeros(n), []
        for i, (load, power) in enumerate(zip(self.loads, self.powers)):
            for part in (load, power):
                if isinstance(part, OrbitHeatLoad):
                    parts[i].append(part)
                elif callable(part):
                    called.append((i, part))
                elif part is not None:
                    constant[i] += float(part)
        size = max([len(p.albedo_cosine) for ps in parts for p in ps]
                   + [len(p.earth_ir_cosine) for ps in parts for p in ps if p.earth_ir_cosine is not None] + [1])
        solar = np.zeros((len(self.pieces), n, 3))
        cosine, sine = np.zeros((n, size)), np.zeros((n, size))
        for i, ps in enumerate(parts):
            for p in ps:
                solar[:, i] += p.solar_coefficients
                cosine[i, :len(p.albedo_cosine)] += p.albedo_cosine
                sine[i, :len(p.albedo_sine)] += p.albedo_sine
                if p.earth_ir_cosine is not None:
                    cosine[i, :len(p.earth_ir_cosine)] += p.earth_ir_cosine
                    sine[i, :len(p.earth_ir_sine)] += p.earth_ir_sine
                constant[i] += p.earth_ir
        return solar, cosine, sine, constant, called

    def heat(self, t, piece, on):
        """Q_i + P_i (+ the heater) of every node at time t on ``piece`` (one-sided at
        its ends), W."""
        nu = self.omega * t
        kn = self.harmonics * nu
        c = self.solar[piece]
        q = (c[:, 0] + c[:, 1] * np.cos(nu) + c[:, 2] * np.sin(nu) + self.cosine @ np.cos(kn)
             + self.sine @ np.sin(kn) + self.constant)
        for i, power in self.called:
            q[i] += float(power_at(power, nu))
        if on:
            q[self.index] += self.rating
        return q

    def switched(self, temperature, on):
        """The thermostat's state for the node at ``temperature`` (K), coming from ``on``."""
        if not on and temperature[self.index] < self.on_at:
            return True
        if on and temperature[self.index] > self.off_at:
            return False
        return on

    def node_heat(self, times, piece):
        """Q + P of the heated node alone (without the heater) at the ``times`` (s, an
        array) on ``piece``, W: :meth:`heat` for many instants at once."""
        i = self.index
        nu = self.omega * np.asarray(times, dtype=float)
        c = self.solar[piece, i]
        q = (c[0] + c[1] * np.cos(nu) + c[2] * np.sin(nu) + trigonometric_series(nu, self.cosine[i], self.sine[i])
             + self.constant[i])
        for j, power in self.called:
            if j == i:
                q = q + np.asarray(power_at(power, nu), dtype=float)
        return q

    def orbit(self, y, on, record=False):
        """One orbit from T(0) = ``y`` with the heater ``on``: T(P), u(P), the time ON
        (s), the switches ON, and (``record``) the samples (times, temperatures, states)."""
        if len(self.capacity) == 1:
            return self._single_orbit(y, on, record)
        y = np.array(y, dtype=float)
        on = self.switched(y, on)
        on_time, switches = 0.0, 0
        times, temps, states = [np.array([0.0])], [y[None, :]], [np.array([on])]
        i = self.index

        def jac(t, temp):
            return network_jacobian(temp, self.capacity, self.emission, self.lap_g, self.lap_r)

        for piece, a, b in zip(self.pieces, self.edges[:-1], self.edges[1:]):
            t = a
            while b - t > 1e-9 * self.period:
                def rhs(tt, temp, piece=piece, on=on):
                    return network_rates(temp, self.heat(tt, piece, on), self.capacity, self.emission, self.lap_g,
                                         self.lap_r)

                if on:
                    def event(tt, temp):
                        return temp[i] - self.off_at
                    event.direction = 1.0
                else:
                    def event(tt, temp):
                        return temp[i] - self.on_at
                    event.direction = -1.0
                event.terminal = True
                sol = solve_ivp(rhs, (t, b), y, method="Radau", jac=jac, events=event, rtol=RELATIVE_TOLERANCE,
                                atol=ABSOLUTE_TOLERANCE, dense_output=record)
                if not sol.success:       # pragma: no cover - Radau does not fail on these equations
                    raise RuntimeError(f"the thermostat's integration failed: {sol.message}")
                hit = sol.status == 1
                end = float(sol.t_events[0][0]) if hit else b
                if record:
                    steps = sol.t if not hit else np.append(sol.t[sol.t < end], end)
                    fine = np.unique(np.concatenate([np.linspace(s0, s1, _SAMPLES_PER_STEP + 1)
                                                     for s0, s1 in zip(steps[:-1], steps[1:])]))
                    times.append(fine[1:])
                    temps.append(sol.sol(fine[1:]).T)
                    states.append(np.full(len(fine) - 1, on))
                y = sol.y_events[0][0].copy() if hit else sol.y[:, -1].copy()
                if on:
                    on_time += end - t
                t = end
                if hit:
                    on = not on
                    switches += on
                    if switches > MAX_SWITCHES:
                        raise ValueError(f"hysteresis = {self.off_at - self.on_at:.6g} K makes the thermostat switch "
                                         f"on more than {MAX_SWITCHES} times an orbit (it chatters): widen it")
                    if record:
                        times.append(np.array([t]))
                        temps.append(y[None, :])
                        states.append(np.array([on]))
        samples = (np.concatenate(times), np.concatenate(temps), np.concatenate(states)) if record else None
        return y, on, on_time, switches, samples

    def _grid(self):
        """The single node's fixed steps, piece by piece: [(times, Q at the steps' ends and
        midpoints (2n + 1,), W)], computed once for every orbit of this model."""
        if self._steps is None:
            self._steps = []
            for piece, a, b in zip(self.pieces, self.edges[:-1], self.edges[1:]):
                n = max(1, int(np.ceil((b - a) / SINGLE_NODE_STEP)))
                half = np.linspace(a, b, 2 * n + 1)
                self._steps.append((half[::2].tolist(), self.node_heat(half, piece).tolist()))
        return self._steps

    def _single_rate(self, q, heater, temp):
        """dT/dt of the single node, K/s: (Q + P_h − e T⁴ − g T) / C, with e = σ(εA) +
        σ L_R and g = L_G (both couplings 0 for a node on its own)."""
        capacity, e, g = self._single
        return (q + heater - e * temp**4 - g * temp) / capacity

    def _single_orbit(self, y, on, record):
        """:meth:`orbit` for a single node (N = 1), C dT/dt = Q(t) + P_h u − e T⁴ − g T
        (e = σ(εA) + σ L_R, g = L_G, both 0 for a node on its own): not stiff (its time
        constant is of the order of the orbit), so integrated by the classical
        fourth-order Runge–Kutta on fixed steps of about SINGLE_NODE_STEP in each piece
        (Q at the steps' ends and midpoints computed once for every orbit), each switch
        found inside its step by a root find on the step's length (brentq, to 1e-9 s)
        and the rest of that step taken from it; the samples are the steps' ends and
        cubic Hermite points between them."""
        temp = float(np.asarray(y, dtype=float).reshape(-1)[0])
        on = first = self.switched(np.array([temp]), on)
        start = temp
        rate = self._single_rate
        on_at, off_at, rating = self.on_at, self.off_at, self.rating
        on_time, switches = 0.0, 0
        steps = []                      # (t0, s, T0, T1, Q(t0), Q(t0 + s), on, a switch at t0)

        def advance(temp0, s, q0, qm, q1, heater):
            k1 = rate(q0, heater, temp0)
            k2 = rate(qm, heater, temp0 + 0.5 * s * k1)
            k3 = rate(qm, heater, temp0 + 0.5 * s * k2)
            k4 = rate(q1, heater, temp0 + s * k3)
            return temp0 + s * (k1 + 2.0 * k2 + 2.0 * k3 + k4) / 6.0

        for piece, (times, q) in zip(self.pieces, self._grid()):
            t0, q0, switched_at = times[0], q[0], False
            j, n = 0, len(times) - 1
            while j < n:
                t1, q1 = times[j + 1], q[2 * j + 2]
                s = t1 - t0
                qm = q[2 * j + 1] if t0 == times[j] else float(self.node_heat([t0 + 0.5 * s], piece)[0])
                heater = rating if on else 0.0
                temp0 = temp
                end = advance(temp0, s, q0, qm, q1, heater)
                level = off_at if on else on_at
                if (end > level) if on else (end < level):
                    def miss(length, t0=t0, temp0=temp0, q0=q0, heater=heater, level=level, piece=piece):
                        qm, q1 = self.node_heat([t0 + 0.5 * length, t0 + length], piece)
                        return advance(temp0, length, q0, qm, q1, heater) - level

                    length = brentq(miss, 0.0, s, xtol=1e-9)
                    qm, q_end = self.node_heat([t0 + 0.5 * length, t0 + length], piece)
                    end = advance(temp0, length, q0, qm, q_end, heater)
                    if record:
                        steps.append((t0, length, temp0, end, q0, float(q_end), on, switched_at))
                    if on:
                        on_time += length
                    t0, q0, temp, switched_at = t0 + length, float(q_end), end, True
                    on = not on
                    switches += on
                    if switches > MAX_SWITCHES:
                        raise ValueError(f"hysteresis = {off_at - on_at:.6g} K makes the thermostat switch "
                                         f"on more than {MAX_SWITCHES} times an orbit (it chatters): widen it")
                    continue
                if record:
                    steps.append((t0, s, temp0, end, q0, q1, on, switched_at))
                if on:
                    on_time += s
                temp, switched_at = end, False
                j += 1
                t0, q0 = times[j], q[2 * j]
        samples = self._single_samples(steps, start, first) if record else None
        return np.array([temp]), on, on_time, switches, samples

    def _single_samples(self, steps, start, first):
        """The single node's samples (times, temperatures (times, 1), states) from its
        steps: T(0), then for each step its start again after a switch (the other
        state) and _SAMPLES_PER_SINGLE_STEP cubic Hermite points up to its end."""
        t0, s, a, b, qa, qb, on, after = (np.array(c) for c in zip(*steps))
        heater = np.where(on, self.rating, 0.0)
        fa, fb = self._single_rate(qa, heater, a), self._single_rate(qb, heater, b)
        theta = np.arange(1, _SAMPLES_PER_SINGLE_STEP + 1) / _SAMPLES_PER_SINGLE_STEP
        inner = hermite_cubic(a[:, None], b[:, None], fa[:, None], fb[:, None], s[:, None], theta)
        times = np.column_stack([t0, t0[:, None] + s[:, None] * theta])
        temps = np.column_stack([a, inner])
        keep = np.ones(times.shape, dtype=bool)
        keep[:, 0] = after.astype(bool)
        states = np.repeat(on.astype(bool)[:, None], times.shape[1], axis=1)
        return (np.concatenate([[0.0], times[keep]]), np.concatenate([[start], temps[keep]])[:, None],
                np.concatenate([[first], states[keep]]))


def _shoot(model, y, on, jacobian=None, limit=MAX_ORBITS):
    """The periodic state of the thermostat: (T(0), u(0), orbits, residual, Jacobian,
    the orbit from that state as :meth:`_Thermostat.orbit` returns it with its samples),
    by Newton's method on the orbit map Φ (its Jacobian by finite differences, then
    kept up to date by Broyden's rank-one updates; ``jacobian`` a starting one), with
    orbit-to-orbit iteration as its safeguard. The orbits that may turn out to start from
    the periodic state are recorded as they are integrated (recording does not change
    the integration), so that orbit is not integrated again."""
    n = len(y)
    on = model.switched(y, on)
    last = model.orbit(y, on, record=True)
    end, end_on = last[0], last[1]
    orbits = 1
    while orbits < limit:
        residual = float(np.max(np.abs(end - y)))
        if residual < PERIODIC_TOLERANCE and end_on == on:
            return y, on, orbits, residual, jacobian, last
        if end_on == on and jacobian is None and orbits + n < limit:
            jacobian = np.empty((n, n))
            for j in range(n):
                shifted = y.copy()
                shifted[j] += 1e-4
                moved, moved_on, _, _, _ = model.orbit(shifted, on)
                if moved_on != on or model.switched(shifted, on) != on:
                    jacobian = None                  # a switch moved: no derivative here
                    break
                jacobian[:, j] = (moved - end) / 1e-4
            orbits += n
        if end_on == on and jacobian is not None and orbits < limit:
            try:
                step = np.linalg.solve(jacobian - np.eye(n), y - end)
            except np.linalg.LinAlgError:
                step = np.full(n, np.nan)
            if np.all(np.isfinite(step)):
                step = step * min(1.0, 20.0 / max(float(np.max(np.abs(step))), 1e-300))   # at most 20 K
                trial = y + step
                tried = model.orbit(trial, on, record=True)
                trial_end, trial_end_on = tried[0], tried[1]
                orbits += 1
                if model.switched(trial, on) == on and float(np.max(np.abs(trial_end - trial))) < residual:
                    change = trial_end - end                  # Broyden: J s = ΔΦ
                    jacobian = jacobian + np.outer(change - jacobian @ step, step) / float(step @ step)
                    y, end, end_on, last = trial, trial_end, trial_end_on, tried
                    continue
            jacobian = None                          # stale: recomputed at the next chance
        y, on = end, end_on                          # one more orbit
        last = model.orbit(y, on, record=True)
        end, end_on = last[0], last[1]
        orbits += 1
    raise ValueError(f"no periodic state of the thermostat was found within {limit} orbits (|T(P) - T(0)| = "
                     f"{float(np.max(np.abs(end - y))):.3g} K): with this hysteresis = "
                     f"{model.off_at - model.on_at:.6g} K and rating = {model.rating:.6g} W the heater's cycle may "
                     "span several orbits; narrow the band or change the rating")


# ------------------------------------------------------------------ the periodic state

def _heated(network, index, watts):
    """``network`` with ``watts`` (W) more dissipated in node ``index`` at every instant."""
    node = network.nodes[index]
    power = node.power
    if isinstance(power, OrbitHeatLoad):
        power = replace(power, earth_ir=power.earth_ir + watts)
    elif callable(power):
        power = (lambda p: (lambda nu: p(nu) + watts))(power)
    else:
        power = power + watts
    nodes = network.nodes[:index] + (replace(node, power=power),) + network.nodes[index + 1:]
    return replace(network, nodes=nodes)


def _check_node(network, node):
    names = network.names
    if node is None:
        if len(names) == 1:
            return 0
        raise ValueError(f"node must name the heated node of the network (one of {', '.join(names)}), got None")
    if node not in names:
        raise ValueError(f"unknown node {node!r}: node must be one of {', '.join(names)}")
    return names.index(node)


def thermostat_periodic(network, spacecraft, radius, beta, node, set_point, rating, *, hysteresis=1.0,
                        environment=PAPER, attitude="nadir", steps=PERIODIC_STEPS, guess=None):
    """The periodic state of ``network`` (a :class:`~cubesat_thermal.network.ThermalNetwork`)
    with a thermostat heater of ``rating`` W on ``node`` (a name), ON below ``set_point``
    K and OFF above ``set_point + hysteresis``, on the orbit of ``radius`` (m) at ``beta``
    (rad). Returns a dict: ``duty_cycle``, ``switches``, ``t_min``, ``t_max`` (K, the
    heated node's), ``residual`` K, ``orbits``, ``time`` (s), ``temperature`` (times, N)
    K, ``heater_on`` (times,), ``state`` ((T(0), u(0), the orbit map's Jacobian or None),
    a ``guess`` for the next call, at a nearby rating).
    A ValueError if the rating can never bring the node to the set point. See the module
    docstring for the method."""
    if not isinstance(network, ThermalNetwork):
        raise ValueError(f"network must be a ThermalNetwork, got {type(network).__name__}")
    index = _check_node(network, node)
    set_point = _check_set_point(set_point)
    hysteresis = _check_hysteresis(hysteresis)
    rating = scalar("rating", rating, 0.0, np.inf, high_open=True, unit="W")
    steps = check_steps(steps)
    period = CircularOrbit(radius).period
    bare = network_periodic(network, spacecraft, radius, beta, steps=steps, environment=environment,
                            attitude=attitude)
    if bare.t_min[index] >= set_point:              # never switches on
        return _steady(bare, index, False, period)
    full = network_periodic(_heated(network, index, rating), spacecraft, radius, beta, steps=steps,
                            environment=environment, attitude=attitude)
    if full.t_max[index] < set_point:
        raise ValueError(f"rating = {rating:.6g} W is too small to ever bring node {network.names[index]!r} to "
                         f"set_point = {set_point:.6g} K: on all orbit it peaks at {full.t_max[index]:.6g} K; "
                         "rating must be larger (sizing it, with rating=None, finds the one needed)")
    if full.t_max[index] < set_point + hysteresis:  # never switches off
        return _steady(full, index, True, period)
    capacity = network.heat_capacities[index]
    if rating * period / capacity < hysteresis:
        raise ValueError(f"hysteresis = {hysteresis:.6g} K is wider than the heater can cross in one orbit "
                         f"(rating x period / heat capacity = {rating * period / capacity:.3g} K on node "
                         f"{network.names[index]!r}): its cycle would span several orbits, and the orbit has no "
                         "periodic state with the heater switching; narrow the band or raise the rating")
    model = _Thermostat(_prepare(network, spacecraft, radius, beta, environment, attitude), index, set_point,
                        hysteresis, rating, period)
    if guess is None:
        y0, on0, jacobian = full.temperature[0].copy(), False, None
    else:
        y0, on0, jacobian = np.array(guess[0], dtype=float), bool(guess[1]), guess[2]
        if y0.shape != (len(network.nodes),) or not np.all(np.isfinite(y0)):
            raise ValueError(f"guess must be the state of a sizing of this network ({len(network.nodes)} node "
                             f"temperatures, K), got temperatures of shape {y0.shape}")
        if jacobian is not None and np.shape(jacobian) != (len(y0), len(y0)):
            jacobian = None
    y, on, orbits, residual, jacobian, (_, _, on_time, switches, samples) = _shoot(model, y0, on0, jacobian)
    time, temperature, heater_on = samples                   # the periodic orbit, as integrated in the shooting
    return {"duty_cycle": float(on_time / period), "switches": int(switches),
            "t_min": float(temperature[:, index].min()), "t_max": float(temperature[:, index].max()),
            "residual": residual, "orbits": orbits, "time": time, "temperature": temperature,
            "heater_on": heater_on, "state": (y, on, jacobian)}


def _steady(run, index, on, period):
    """The thermostat's result for a heater that never switches (from a collocation)."""
    return {"duty_cycle": 1.0 if on else 0.0, "switches": 0, "t_min": float(run.t_min[index]),
            "t_max": float(run.t_max[index]), "residual": 0.0, "orbits": 0, "time": run.time,
            "temperature": run.temperature, "heater_on": np.full(len(run.time), on),
            "state": (run.temperature[0].copy(), on, None)}


# ------------------------------------------------------------------ sizing

def _check_set_point(set_point):
    return scalar("set_point", set_point, 0.0, np.inf, low_open=True, high_open=True, unit="K")


def _check_hysteresis(hysteresis):
    return scalar("hysteresis", hysteresis, 0.0, 100.0, low_open=True,
                  unit="K (a zero band would make the thermostat chatter)")


def _single_node_network(spacecraft, radius, beta, environment, attitude, internal_power, heat_capacity):
    """The paper's single node as a network whose one node dissipates the internal power
    as :func:`~cubesat_thermal.thermal.periodic_temperature` has it (an OrbitHeatLoad
    on the loads' breakpoints), and its load L, W."""
    power = check_internal_power(internal_power)
    geometry = load_geometry(spacecraft, radius, beta, ALBEDO_SAMPLES, environment, attitude)
    external = geometry.load(spacecraft)
    total, _ = load_with_internal_power(geometry, spacecraft, power)
    inside = combined_load(total, scaled_load(external, -1.0))           # the internal part alone
    load = geometry.harvested(spacecraft).mean if power.kind in (HARVESTED, HARVESTED_MEAN) else float(power.value)
    return ThermalNetwork((Node(_SINGLE, heat_capacity, "all", inside),)), load, total


def _minimum_load(total):
    """min over the orbit of the single node's Q(t) (W), piece by piece (one-sided at
    the jumps): sampled at 20 per degree, then polished by a bounded minimisation."""
    nu, piece = total.sampled_pieces(samples_per_degree=20)
    q = total(nu, piece)
    j = int(np.argmin(q))
    lo, hi = nu[max(j - 1, 0)], nu[min(j + 1, len(nu) - 1)]
    if piece[max(j - 1, 0)] != piece[j]:
        lo = nu[j]
    if piece[min(j + 1, len(nu) - 1)] != piece[j]:
        hi = nu[j]
    if hi > lo:
        best = minimize_scalar(lambda x: float(total(x, piece[j])), bounds=(lo, hi), method="bounded",
                               options={"xatol": 1e-10})
        return float(min(q[j], best.fun))
    return float(q[j])


def size_heater(spacecraft, radius, beta, set_point, *, node=None, environment=PAPER, attitude="nadir",
                internal_power=0.0, heat_capacity=k.HEAT_CAPACITY, network=None, rating=None, hysteresis=1.0,
                steps=PERIODIC_STEPS, guess=None):
    """Size a thermostat heater that holds a node at or above ``set_point`` (K) over the
    periodic orbit, and say what it costs of the power budget.

    ``spacecraft`` a :class:`~cubesat_thermal.spacecraft.Spacecraft`; ``radius`` m;
    ``beta`` rad; ``set_point`` T_set, K (> 0); ``environment``, ``attitude`` as for
    :func:`~cubesat_thermal.thermal.periodic_temperature`. Without ``network``: the
    paper's single node ("satellite"), of ``heat_capacity`` J/K, with ``internal_power``
    (a number ≥ 0, the components' load L; ``"harvested"`` or ``"harvested_mean"``), and
    the rating sized in closed form, σ A_eff T_set⁴ − min_t Q(t). With ``network`` (a
    :class:`~cubesat_thermal.network.ThermalNetwork`, e.g.
    :func:`~cubesat_thermal.network.shell_and_components`): the heater on ``node`` (its
    name, e.g. "components"), the load L the nodes' own dissipation (``internal_power``
    must stay 0 and ``heat_capacity`` at its default), and the rating sized by bisection
    on the event-driven periodic solve. ``rating`` W (≥ 0) to check a given heater
    instead of sizing one; ``hysteresis`` K (> 0): ON below T_set, OFF above T_set +
    hysteresis; ``steps`` the collocation steps of the solves without switching
    (:func:`~cubesat_thermal.network.network_periodic`); ``guess`` the ``state`` of an
    earlier :class:`HeaterSizing` of the same node nearby (another set point or finish),
    to start the periodic solve of a rating in closed form or given from (the same
    periodic state to :data:`PERIODIC_TOLERANCE`, in fewer orbits; None: from the
    node heated all orbit). Returns a :class:`HeaterSizing` (K, W, s). The model, the
    thermostat, the energy book-keeping and the lesson are in the module docstring
    (:mod:`~cubesat_thermal.heater`)."""
    check_spacecraft(spacecraft)
    set_point = _check_set_point(set_point)
    hysteresis = _check_hysteresis(hysteresis)
    steps = check_steps(steps)
    if rating is not None:
        rating = scalar("rating", rating, 0.0, np.inf, high_open=True, unit="W")
    if guess is not None and not (isinstance(guess, tuple) and len(guess) == 3):
        raise ValueError(f"guess must be the state of a HeaterSizing ((T(0), u(0), Jacobian)) or None, got {guess!r}")
    radius, beta = check_radius(radius), check_single_beta(beta)
    geometry = load_geometry(spacecraft, radius, beta, ALBEDO_SAMPLES, environment, attitude)
    harvest = float(geometry.harvested(spacecraft).mean) if has_cells(spacecraft) else 0.0
    # each parameter on its own first, then the ones refused together
    power = check_internal_power(internal_power)
    heat_capacity = scalar("heat_capacity", heat_capacity, 0.0, np.inf, low_open=True, high_open=True, unit="J/K")
    if node is not None and not isinstance(node, str):
        raise ValueError(f"node must be a node's name (a string) or None, got {node!r}")
    if network is not None and not isinstance(network, ThermalNetwork):
        raise ValueError(f"network must be a ThermalNetwork (network.shell_and_components, …) or None, "
                         f"got {type(network).__name__}")
    closed_form = None
    if network is None:
        if node is not None and node != _SINGLE:
            raise ValueError(f"unknown node {node!r}: without a network the only node is {_SINGLE!r} (or None)")
        network, load, total = _single_node_network(spacecraft, radius, beta, environment, attitude,
                                                    internal_power, heat_capacity)
        emission = k.STEFAN_BOLTZMANN * float(spacecraft.a_eff)
        closed_form = max(0.0, emission * set_point**4 - _minimum_load(total))
        index = 0
    else:
        index = _check_node(network, node)
        if not (power.kind == "constant" and power.is_zero):
            raise ValueError(f"internal_power must be 0 with a network (the nodes' power is the load), "
                             f"got {internal_power!r}")
        if heat_capacity != k.HEAT_CAPACITY:
            raise ValueError(f"heat_capacity is the single node's; with a network the nodes carry theirs, "
                             f"got heat_capacity = {heat_capacity!r}")
        load = float(sum(power_mean(n.power) for n in network.nodes))
    name = network.names[index]
    args = (network, spacecraft, radius, beta, name, set_point)
    options = {"hysteresis": hysteresis, "environment": environment, "attitude": attitude, "steps": steps}
    sized, run = rating is None, None
    if sized:
        if closed_form is not None:
            rating = closed_form
        else:
            rating, run = _bisect_rating(args, options, index)
    if run is None:
        run = thermostat_periodic(*args, rating, guess=guess, **options)
    if sized and run["duty_cycle"] == 0.0:          # the node never cools to the set point
        rating = 0.0
    mean = float(rating * run["duty_cycle"])
    return HeaterSizing(
        node=name, set_point=set_point, hysteresis=hysteresis, rating=float(rating), closed_form=closed_form,
        sized=sized, duty_cycle=run["duty_cycle"], orbit_mean_power=mean, harvest=harvest, load=load,
        budget_left=harvest - load - mean, t_min=run["t_min"], t_max=run["t_max"], switches=run["switches"],
        residual=run["residual"], orbits=run["orbits"], names=network.names, time=run["time"],
        temperature=run["temperature"], heater_on=run["heater_on"], state=run["state"])


def _bisect_rating(args, options, index):
    """The smallest rating (W, to RATING_TOLERANCE, on the side that holds) whose
    thermostat keeps the node no more than SET_POINT_SLACK below the set point, and its
    periodic state (None for a rating of 0)."""
    network, spacecraft, radius, beta, name, set_point = args
    periodic = {key: options[key] for key in ("environment", "attitude", "steps")}

    def always_on_minimum(watts):
        run = network_periodic(_heated(network, index, watts), spacecraft, radius, beta, **periodic)
        return float(run.t_min[index]) - set_point

    if always_on_minimum(0.0) >= 0.0:
        return 0.0, None
    high = 1.0
    while always_on_minimum(high) < 0.0:
        high *= 2.0
        if high > 1e5:
            raise ValueError(f"set_point = {set_point:.6g} K cannot be held on node {name!r} by any heater "
                             "up to 1e5 W")
    low = brentq(always_on_minimum, 0.0 if high == 1.0 else high / 2.0, high, xtol=1e-6)   # heated all orbit
    runs = {}

    def dip(watts):
        """How far below the set point the node falls with this rating, K (≤ slack: held)."""
        guess = runs[min(runs, key=lambda w: abs(w - watts))]["state"] if runs else None
        runs[watts] = thermostat_periodic(*args, watts, guess=guess, **options)
        return set_point - runs[watts]["t_min"]

    # A first estimate: what the node needs, held at the set point, against the other
    # nodes' temperatures when it is heated all orbit by the lower bound (an upper
    # estimate for a node that the thermostat warms ahead of its coldest moment).
    model = _Thermostat(_prepare(network, spacecraft, radius, beta, options["environment"], options["attitude"]),
                        index, set_point, options["hysteresis"], 0.0, CircularOrbit(radius).period)
    warm = network_periodic(_heated(network, index, low), spacecraft, radius, beta, **periodic)
    need = low
    for piece, a, b in zip(model.pieces, model.edges[:-1], model.edges[1:]):
        for t, temp in zip(np.linspace(a, b, 40), warm.temperature_at(np.linspace(a, b, 40))):
            temp[index] = set_point
            rate = network_rates(temp, model.heat(t, piece, False), model.capacity, model.emission, model.lap_g,
                                 model.lap_r)
            need = max(need, -float(rate[index] * model.capacity[index]))
    # Then a bracket [fails, holds] closed to RATING_TOLERANCE: below the rating needed
    # the dip grows about as (P* − P)², so √dip is nearly linear in P, and a secant
    # through the last two ratings that fail estimates P* (tried a little above, to
    # close the bracket from above); bisection when that does not halve the bracket.
    fails, high, width = [], np.inf, np.inf
    estimate = max(need, low + RATING_TOLERANCE)
    while True:
        if estimate > 1e5:
            raise ValueError(f"set_point = {set_point:.6g} K cannot be held on node {name!r} by any heater "
                             "up to 1e5 W")
        below = dip(estimate)
        if below <= SET_POINT_SLACK:
            high = estimate
        else:
            fails.append((estimate, below))
        lo = fails[-1][0] if fails else low
        if high - lo <= RATING_TOLERANCE:
            break
        slow, width = high - lo > 0.5 * width, high - lo        # the last step did not halve the bracket
        if len(fails) >= 2 and not (np.isfinite(high) and slow):
            (p1, d1), (p2, d2) = fails[-2], fails[-1]
            slope = (np.sqrt(d1) - np.sqrt(d2)) / (p2 - p1)
            estimate = p2 + np.sqrt(d2) / slope + 0.5 * RATING_TOLERANCE if slope > 0 else 2.0 * p2
        elif not np.isfinite(high):
            estimate = 1.5 * lo + RATING_TOLERANCE                                # grow until one holds
        elif not fails:
            estimate = max(lo, high - max(0.08 * high, 2.0 * RATING_TOLERANCE))   # step down from a hold
        else:
            estimate = 0.5 * (lo + high)
        if np.isfinite(high) and not (lo + 0.25 * RATING_TOLERANCE < estimate < high - 0.25 * RATING_TOLERANCE):
            estimate = 0.5 * (lo + high)
    return high, runs[high]
