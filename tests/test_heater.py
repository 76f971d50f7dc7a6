"""The thermostat heater (cubesat_thermal.heater): the single node's rating against its
closed form computed here from the face loads, the two-node battery heater and a
three-node battery heater (shell, components, battery) against direct event-driven
integrations written here, the sized rating as the smallest that
holds, the power budget, and the refusals."""

import math

import numpy as np
import pytest
from scipy.integrate import solve_ivp

import cubesat_thermal as ct
from cubesat_thermal import constants as k
from cubesat_thermal.heater import RATING_TOLERANCE, SET_POINT_SLACK, thermostat_periodic
from cubesat_thermal.network import shell_and_components

SC = ct.libertad2()
R = k.ORBIT_RADIUS
BETA = math.radians(18.5)
ZERO_C = 273.15                                    # the set point, 0 °C in K
BLANKET = (460.8, 460.8, 0.02, 0.003)              # chapter 11's blanket: C_s, C_c, G, A_r eps_r


@pytest.fixture(scope="module")
def box():
    return ct.size_heater(SC, R, BETA, ZERO_C)


@pytest.fixture(scope="module")
def battery():
    """The blanketed components at beta = 0 (at 18.5 deg they stay above 0 °C unheated)."""
    return ct.size_heater(SC, R, 0.0, ZERO_C, network=shell_and_components(*BLANKET), node="components")


# ------------------------------------------------------------------ the single node

def test_single_node_rating_is_the_closed_form(box):
    # sigma A_eff T_set^4 - min Q(t), with Q from the face loads themselves (fluxes, not
    # the orbit load's interpolant) on a fine grid of anomalies
    nu = np.linspace(0.0, 2.0 * np.pi, 72001)
    q_min = ct.heat_loads(SC, R, BETA, nu).total.min()
    closed_form = 5.670373e-8 * np.sum(SC.areas * SC.emissivity) * ZERO_C**4 - q_min
    print(f"single node: rating {box.rating:.6f} W, closed form here {closed_form:.6f} W")
    assert box.closed_form == box.rating and box.sized
    assert abs(box.rating - closed_form) < 0.05
    assert abs(box.rating - 14.7) < 0.1
    assert box.node == "satellite" and box.set_point == ZERO_C and box.hysteresis == 1.0


def test_single_node_budget_is_the_harvest_less_the_heater(box):
    harvest = ct.orbit_mean_harvested_power(SC, R, BETA)
    assert abs(box.harvest - harvest) < 1e-12 and abs(harvest - 3.8) < 0.05
    assert box.load == 0.0
    assert math.isclose(box.orbit_mean_power, box.rating * box.duty_cycle, rel_tol=1e-12)
    assert math.isclose(box.budget_left, harvest - box.load - box.orbit_mean_power, rel_tol=1e-12)
    assert box.rating > 3 * harvest                         # the whole box: four times the harvest
    assert 0.0 < box.duty_cycle < 1.0 and box.switches >= 1
    assert box.t_min >= ZERO_C - SET_POINT_SLACK            # held at its coldest instant


def test_single_node_thermostat_against_a_direct_integration(box):
    load = ct.orbit_heat_load(SC, R, BETA)
    direct = direct_thermostat(load, (ct.HEAT_CAPACITY,), 5.670373e-8 * SC.a_eff, None, 0, ZERO_C, 1.0, box.rating)
    print(f"single node: duty {box.duty_cycle:.6f} (direct {direct['duty']:.6f}), "
          f"t_max {box.t_max:.6f} K (direct {direct['t_max']:.6f})")
    # tolerances as for two nodes below (measured: duty to 2e-10, t_max to 2e-4 K, read
    # from samples of the dense output near a sharp sunlit peak)
    assert abs(box.duty_cycle - direct["duty"]) < 1e-5
    assert abs(box.t_max - direct["t_max"]) < 1e-3
    assert abs(box.t_min - direct["t_min"]) < 1e-4
    assert box.switches == direct["switches"]


@pytest.mark.parametrize("rating, band, least", [(25.0, 0.3, 10), (30.0, 0.05, 60)])
def test_single_node_switching_often_against_a_direct_integration(rating, band, least):
    # a narrow band and a rating well above the need: the heater cycles many times in
    # eclipse (with 0.05 K, several times inside one of the single node's fixed steps);
    # every sample of the periodic orbit against the direct DOP853 run's dense output at
    # the same instant (the orbit's first state is only its start: the direct run
    # iterates orbits to its own periodic state)
    run = ct.size_heater(SC, R, BETA, ZERO_C, rating=rating, hysteresis=band)
    load = ct.orbit_heat_load(SC, R, BETA)
    emission = 5.670373e-8 * SC.a_eff

    def rates(t, temp, piece, on):
        q = float(load(load.mean_motion * t, piece)) + (rating if on else 0.0)
        return [(q - emission * temp[0] ** 4) / ct.HEAT_CAPACITY]

    direct = thermostat_orbits(rates, load, run.temperature[0].copy(), 0, ZERO_C, band, rating, 1e-8, 400)
    print(f"single node, {rating} W, band {band} K: duty {run.duty_cycle:.8f} (direct {direct['duty']:.8f}), "
          f"switches {run.switches} (direct {direct['switches']}), t_max {run.t_max:.6f} K "
          f"(direct {direct['t_max']:.6f})")
    assert run.switches == direct["switches"] and run.switches > least
    assert abs(run.duty_cycle - direct["duty"]) < 1e-5
    assert abs(run.t_min - direct["t_min"]) < 1e-4 and abs(run.t_max - direct["t_max"]) < 1e-3
    assert ZERO_C - 1e-6 < run.t_min and run.t_max > ZERO_C + 20.0
    # the trace: temperature and heater state at every sample (away from the switches,
    # where the two runs' instants differ by their event tolerances)
    switch_times = np.array([seg[0] for seg in direct["segments"]])
    worst, checked = 0.0, 0
    for t, temp, on in zip(run.time, run.temperature[:, 0], run.heater_on, strict=True):
        start, end, state, dense = next(seg for seg in direct["segments"] if seg[0] <= t <= seg[1])
        worst = max(worst, abs(temp - dense(t)[0]))
        if np.min(np.abs(switch_times - t)) > 1e-3 and abs(end - t) > 1e-3:
            assert on == state, f"the heater's state at t = {t:.3f} s"
            checked += 1
    print(f"  the trace against the dense output: {worst:.2e} K at worst, {checked} states checked")
    assert worst < 1e-6 and checked > 1000


def test_a_one_node_network_with_a_varying_power_against_a_direct_integration():
    # a network of one node (the single node's fixed-step integration, with its power a
    # callable P(nu) evaluated at the steps) against the direct DOP853 run with P
    # written out here
    from cubesat_thermal.network import single_node

    def power(nu):
        return 1.0 + 0.5 * np.cos(nu)

    rating = 15.0
    run = thermostat_periodic(single_node(power=power), SC, R, BETA, "satellite", ZERO_C, rating)
    load = ct.orbit_heat_load(SC, R, BETA)
    emission = 5.670373e-8 * SC.a_eff

    def rates(t, temp, piece, on):
        nu = load.mean_motion * t
        q = float(load(nu, piece)) + 1.0 + 0.5 * math.cos(nu) + (rating if on else 0.0)
        return [(q - emission * temp[0] ** 4) / ct.HEAT_CAPACITY]

    direct = thermostat_orbits(rates, load, np.array([280.0]), 0, ZERO_C, 1.0, rating, 1e-8, 400)
    print(f"one-node network, P(nu): duty {run['duty_cycle']:.8f} (direct {direct['duty']:.8f}), "
          f"t_min {run['t_min']:.6f} K (direct {direct['t_min']:.6f}), t_max {run['t_max']:.6f} K "
          f"(direct {direct['t_max']:.6f})")
    assert 0.0 < run["duty_cycle"] < 1.0 and run["switches"] == direct["switches"]
    assert abs(run["duty_cycle"] - direct["duty"]) < 1e-5
    assert abs(run["t_min"] - direct["t_min"]) < 1e-4 and abs(run["t_max"] - direct["t_max"]) < 1e-3


def test_the_load_series_and_its_minimum_against_cosines_and_sines():
    from cubesat_thermal.fourier import trigonometric_series as _series
    from cubesat_thermal.heater import _minimum_load
    load = ct.orbit_heat_load(SC, R, BETA)
    nu = np.linspace(-1.0, 7.5, 5001)
    k_nu = np.outer(nu, np.arange(len(load.albedo_cosine)))
    written = np.cos(k_nu) @ load.albedo_cosine + np.sin(k_nu) @ load.albedo_sine
    assert np.max(np.abs(_series(nu, load.albedo_cosine, load.albedo_sine) - written)) < 1e-12
    assert np.max(np.abs(_series(nu, load.albedo_cosine, load.albedo_sine) - load.albedo(nu))) < 1e-12
    # the minimum of Q (W), one-sided at the eclipse's jumps: the load itself on a grid
    # ten times finer than the one polished, piece by piece
    fine, piece = load.sampled_pieces(samples_per_degree=200)
    q = load(fine, piece)
    print(f"min Q {_minimum_load(load):.9f} W, on 200 a degree {q.min():.9f} W")
    assert _minimum_load(load) <= q.min() + 1e-12
    assert q.min() - _minimum_load(load) < 1e-6


def test_a_lower_rating_lets_the_single_node_fall_below_the_set_point(box):
    low = ct.size_heater(SC, R, BETA, ZERO_C, rating=0.8 * box.rating)
    assert not low.sized and low.rating == 0.8 * box.rating
    assert low.t_min < ZERO_C - 0.1
    # the load L of the components is taken out of the budget with the heater
    loaded = ct.size_heater(SC, R, BETA, ZERO_C, internal_power=1.5)
    assert loaded.load == 1.5
    assert math.isclose(loaded.budget_left, loaded.harvest - 1.5 - loaded.orbit_mean_power, rel_tol=1e-12)
    # in eclipse the harvest is zero, so the load lowers the closed form by itself (to
    # the albedo interpolant's ripple on the cells in eclipse, 1e-5 W); with a load on a
    # body with cells the whole harvest comes back as heat and the box never cools to
    # 0 °C at this beta: no heater
    assert abs(loaded.closed_form - (box.closed_form - 1.5)) < 1e-4
    assert loaded.t_min > ZERO_C and loaded.rating == 0.0 and loaded.duty_cycle == 0.0


def test_the_closed_form_is_the_smallest_rating_that_holds_the_box(box):
    # the heater switches on in eclipse, where Q is nearly constant: any less and it drops
    short = ct.size_heater(SC, R, BETA, ZERO_C, rating=box.rating - 0.05)
    assert short.t_min < ZERO_C - 0.01


# ------------------------------------------------------------------ two nodes

def direct_thermostat(load, capacities, emission, couplings, node, set_point, hysteresis, rating,
                      start=250.0, tolerance=1e-7, max_orbits=400):
    """An independent thermostat: the shell (node 0: every face, the load ``load``) and,
    with ``couplings`` (G W/K, A_r eps_r m^2), the components (node 1), integrated orbit
    after orbit from a cold start with scipy's DOP853 and terminal events at the
    switching temperatures, restarted at each switch and at each breakpoint of the load,
    until the state at the start of an orbit changes by less than ``tolerance`` K. The
    duty cycle, switches ON and extremes of the heated node over the last orbit."""
    sigma = 5.670373e-8
    omega = load.mean_motion

    def rates(t, temp, piece, on):
        q = float(load(omega * t, piece))
        heat = rating if on else 0.0
        if couplings is None:
            return [(q - emission * temp[0] ** 4 + heat) / capacities[0]]
        g, ar = couplings
        flow = g * (temp[0] - temp[1]) + sigma * ar * (temp[0] ** 4 - temp[1] ** 4)
        return [(q - emission * temp[0] ** 4 - flow + (heat if node == 0 else 0.0)) / capacities[0],
                (flow + (heat if node == 1 else 0.0)) / capacities[1]]

    return thermostat_orbits(rates, load, np.full(len(capacities), start), node, set_point, hysteresis, rating,
                             tolerance, max_orbits)


def thermostat_orbits(rates, load, temp, node, set_point, hysteresis, rating, tolerance, max_orbits):
    """The event-driven loop of the direct integrations: ``rates(t, T, piece, on)``
    integrated orbit after orbit from ``temp`` with scipy's DOP853, restarted at each
    switch of the thermostat on ``node`` and at each breakpoint of ``load``, until the
    state at the start of an orbit repeats to ``tolerance`` K: the heated node's duty
    cycle, switches ON, extremes and the heater's orbit mean over the last orbit."""
    omega, period = load.mean_motion, load.period
    edges = load.breakpoints / omega
    on, previous = False, None
    for _ in range(max_orbits):
        first = temp.copy()
        on_time, switches, samples, segments = 0.0, 0, [temp[node]], []
        for piece, (a, b) in enumerate(zip(edges[:-1], edges[1:])):
            t = a
            while t < b - 1e-9:
                if not on and temp[node] < set_point:
                    on, switches = True, switches + 1
                elif on and temp[node] > set_point + hysteresis:
                    on = False
                level = set_point + hysteresis if on else set_point

                def crossing(tt, y, *args, level=level):
                    return y[node] - level
                crossing.terminal, crossing.direction = True, (1.0 if on else -1.0)
                sol = solve_ivp(rates, (t, b), temp, method="DOP853", args=(piece, on), events=crossing,
                                rtol=1e-11, atol=1e-9, dense_output=True)
                end = sol.t_events[0][0] if sol.status == 1 else b
                samples.extend(sol.sol(np.linspace(t, end, 200))[node])
                segments.append((t, end, on, sol.sol))
                if on:
                    on_time += end - t
                temp = sol.y_events[0][0] if sol.status == 1 else sol.y[:, -1]
                t = end
                if sol.status == 1:
                    on = not on
                    switches += on
        if previous is not None and np.max(np.abs(first - previous)) < tolerance:
            return {"duty": on_time / period, "switches": switches, "t_min": min(samples),
                    "t_max": max(samples), "mean": rating * on_time / period, "segments": segments}
        previous = first
    raise AssertionError("the direct integration did not settle")


def test_two_node_heater_against_a_direct_integration(battery):
    load = ct.orbit_heat_load(SC, R, 0.0)
    emission = 5.670373e-8 * SC.a_eff
    direct = direct_thermostat(load, BLANKET[:2], emission, BLANKET[2:], 1, ZERO_C, 1.0, battery.rating)
    print(f"two nodes: rating {battery.rating:.6f} W, duty {battery.duty_cycle:.6f} (direct {direct['duty']:.6f}), "
          f"mean {battery.orbit_mean_power:.6f} W (direct {direct['mean']:.6f}), "
          f"t_min {battery.t_min:.6f} K (direct {direct['t_min']:.6f}), "
          f"t_max {battery.t_max:.6f} K (direct {direct['t_max']:.6f})")
    # Both periodic states are converged to 1e-6 K or better (the direct run to 1e-7 K
    # from one orbit to the next); a state error of 1e-6 K moves a switch by 1e-6 K over
    # the node's rate there (about 1e-4 K/s), 0.01 s, 2e-6 of the orbit: so the duty
    # and the mean (W) to 1e-5. The minimum is the switch-on event, found by both to the
    # integrators' tolerance: 1e-4 K. The maximum is read from samples of the dense
    # output (8 per step here, 200 per piece there): 1e-3 K. (Measured: the duty and the
    # mean to 3e-9, the maximum to 2e-5 K.)
    assert abs(battery.duty_cycle - direct["duty"]) < 1e-5
    assert abs(battery.orbit_mean_power - direct["mean"]) < 1e-5
    assert abs(battery.t_min - direct["t_min"]) < 1e-4
    assert abs(battery.t_max - direct["t_max"]) < 1e-3
    assert battery.switches == direct["switches"]


def test_two_node_heater_below_its_rating_against_a_direct_integration(battery):
    # a rating 20 % short: the node falls below the set point, by as much as the direct run says
    rating = 0.8 * battery.rating
    net = shell_and_components(*BLANKET)
    short = thermostat_periodic(net, SC, R, 0.0, "components", ZERO_C, rating)
    direct = direct_thermostat(ct.orbit_heat_load(SC, R, 0.0), BLANKET[:2], 5.670373e-8 * SC.a_eff, BLANKET[2:], 1,
                               ZERO_C, 1.0, rating)
    print(f"20 % short ({rating:.6f} W): t_min {short['t_min']:.6f} K (direct {direct['t_min']:.6f}), "
          f"duty {short['duty_cycle']:.6f} (direct {direct['duty']:.6f})")
    assert short["t_min"] < ZERO_C - 0.01
    assert abs(short["t_min"] - direct["t_min"]) < 1e-4           # a smooth minimum, sampled finely by both
    assert abs(short["duty_cycle"] - direct["duty"]) < 1e-5       # tolerances as above


def test_the_integration_stops_at_every_jump_of_the_load(battery):
    # each piece between the breakpoints (eclipse entry and exit, the faces'
    # terminators) is integrated on its own: every breakpoint is the end of a segment
    load = ct.orbit_heat_load(SC, R, 0.0)
    edges = load.breakpoints / load.mean_motion
    assert len(edges) >= 4
    for edge in edges:
        assert np.min(np.abs(battery.time - edge)) < 1e-6
    assert battery.time[0] == 0.0 and abs(battery.time[-1] - load.period) < 1e-6
    assert np.all(np.diff(battery.time) >= 0.0)
    # the heater's state is a switch, not a ramp: ON only above the set point's band start
    on = battery.temperature[battery.heater_on, 1]
    assert on.min() >= ZERO_C - SET_POINT_SLACK and on.max() <= ZERO_C + 1.0 + SET_POINT_SLACK


def test_the_sized_battery_rating_is_the_smallest_that_holds(battery):
    assert battery.sized and battery.closed_form is None and battery.node == "components"
    assert battery.t_min >= ZERO_C - SET_POINT_SLACK
    assert battery.residual < 1e-6
    net = shell_and_components(*BLANKET)
    lower = thermostat_periodic(net, SC, R, 0.0, "components", ZERO_C, battery.rating - 2 * RATING_TOLERANCE)
    assert lower["t_min"] < ZERO_C - SET_POINT_SLACK
    # the budget: harvest less load less the heater's mean
    assert abs(battery.harvest - ct.orbit_mean_harvested_power(SC, R, 0.0)) < 1e-12
    assert battery.load == 0.0
    assert math.isclose(battery.orbit_mean_power, battery.rating * battery.duty_cycle, rel_tol=1e-12)
    assert math.isclose(battery.budget_left, battery.harvest - battery.load - battery.orbit_mean_power,
                        rel_tol=1e-12)
    assert battery.budget_left > 0                       # the battery alone can be paid for


def test_a_node_that_never_cools_to_the_set_point_needs_no_heater():
    warm = ct.size_heater(SC, R, BETA, ZERO_C, network=shell_and_components(*BLANKET), node="components")
    assert warm.rating == 0.0 and warm.duty_cycle == 0.0 and warm.switches == 0
    assert warm.t_min > ZERO_C and warm.budget_left == warm.harvest


# ------------------------------------------------------------------ refusals

NET = shell_and_components(*BLANKET)


@pytest.mark.parametrize("kwargs, words", [
    ({"rating": -1.0}, "rating"),
    ({"hysteresis": -0.5}, "hysteresis"),
    ({"hysteresis": 0.0}, "hysteresis"),
    ({"hysteresis": 1e-6, "network": NET, "node": "components", "rating": 5.0, "beta": 0.0}, "chatters"),
    ({"heat_capacity": 1e8, "rating": 30.0, "set_point": 290.0}, "wider than the heater can cross"),
    ({"node": "battery", "network": NET}, "battery"),
    ({"network": NET}, "node"),
    ({"node": "components"}, "components"),
    ({"set_point": 0.0}, "set_point"),
    ({"set_point": -5.0}, "set_point"),
    ({"set_point": float("nan")}, "set_point"),
    ({"network": NET, "node": "components", "internal_power": 1.0}, "internal_power"),
    ({"network": NET, "node": "components", "heat_capacity": 100.0}, "heat_capacity"),
    ({"network": "two nodes", "node": "components"}, "network"),
    ({"network": NET, "node": "components", "rating": 0.01, "beta": 0.0}, "too small"),
])
def test_bad_input_is_a_value_error_that_names_it(kwargs, words):
    kwargs = dict(kwargs)
    beta = kwargs.pop("beta", BETA)
    set_point = kwargs.pop("set_point", ZERO_C)
    with pytest.raises(ValueError, match=words):
        ct.size_heater(SC, R, beta, set_point, **kwargs)


# ------------------------------------------------------------------ three nodes

def _three_nodes():
    """Shell (every face), components, and a battery strapped to the components: the
    network of tests/test_network.py, with the battery's heater the thermostat's."""
    from cubesat_thermal.network import Node, ThermalNetwork
    return ThermalNetwork(
        nodes=(Node("shell", 460.8, faces="all"), Node("components", 400.0), Node("battery", 60.8)),
        conductances={("shell", "components"): 0.5, ("components", "battery"): 0.2},
        radiative_couplings={("shell", "components"): 0.003})


def direct_three_node_thermostat(load, rating, set_point, hysteresis=1.0, start=265.0, tolerance=1e-7,
                                 max_orbits=400):
    """The three-node thermostat integrated here with its couplings written out by hand
    (shell 0 with the faces, components 1, battery 2 heated), with scipy's DOP853 and
    terminal events at the switching temperatures, restarted at each switch and at each
    breakpoint of the load, orbit after orbit until the start of an orbit repeats to
    ``tolerance`` K: the battery's duty cycle, switches and extremes over the last orbit."""
    sigma = 5.670373e-8
    emission = sigma * SC.a_eff
    capacities = np.array([460.8, 400.0, 60.8])
    omega = load.mean_motion

    def rates(t, temp, piece, on):
        q = float(load(omega * t, piece))
        shell_comp = 0.5 * (temp[0] - temp[1]) + sigma * 0.003 * (temp[0] ** 4 - temp[1] ** 4)
        comp_batt = 0.2 * (temp[1] - temp[2])
        return [(q - emission * temp[0] ** 4 - shell_comp) / capacities[0],
                (shell_comp - comp_batt) / capacities[1],
                (comp_batt + (rating if on else 0.0)) / capacities[2]]

    return thermostat_orbits(rates, load, np.full(3, start), 2, set_point, hysteresis, rating, tolerance,
                             max_orbits)


def test_three_node_battery_heater_against_a_direct_integration():
    """A shell, the components and a battery with a thermostat heater (on below 0 °C, off
    above 1 °C) at beta = 0: the network's periodic thermostat against the integration
    above, whose couplings are written out here, not taken from the network."""
    sized = ct.size_heater(SC, R, 0.0, ZERO_C, network=_three_nodes(), node="battery")
    direct = direct_three_node_thermostat(ct.orbit_heat_load(SC, R, 0.0), sized.rating, ZERO_C)
    print(f"three nodes, {sized.rating:.6f} W on the battery: duty {sized.duty_cycle:.6f} "
          f"(direct {direct['duty']:.6f}), t_min {sized.t_min:.6f} K (direct {direct['t_min']:.6f}), "
          f"t_max {sized.t_max:.6f} K (direct {direct['t_max']:.6f}), switches {sized.switches}")
    assert 0.0 < sized.duty_cycle < 1.0 and sized.switches >= 1     # the thermostat switches in the orbit
    assert sized.t_min >= ZERO_C - SET_POINT_SLACK                   # the sized heater holds the battery
    # tolerances as for two nodes (test_two_node_heater_against_a_direct_integration)
    assert abs(sized.duty_cycle - direct["duty"]) < 1e-5
    assert abs(sized.t_min - direct["t_min"]) < 1e-4
    assert abs(sized.t_max - direct["t_max"]) < 1e-3
    assert sized.switches == direct["switches"]
    # the budget: the harvest less the heater's orbit mean (no load on this network)
    assert math.isclose(sized.budget_left, sized.harvest - sized.orbit_mean_power, rel_tol=1e-12)
