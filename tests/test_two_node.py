"""The two-node model (two_node.py): its limits (strong coupling is the single node with
C = C_s + C_c), its energy balance, an independent time integration, what insulation
does to the components, bad input; and the chapter 11 insulation explorer."""

import datetime as dt

import numpy as np
import pytest
from scipy.integrate import solve_ivp

import cubesat_thermal as ct
from cubesat_thermal import constants as k
from cubesat_thermal.two_node import (
    shell_area,
    two_node_extremes_vs_beta,
    two_node_periodic,
    two_node_year,
    two_node_yearly_extremes,
)

R = 7110e3
SC = ct.libertad2()
HALF = 460.8                                  # half the paper's 921.6 J/K on each node
MLI = dict(conductance=0.02, radiative_coupling=0.003)
ORBIT = ct.CircularOrbit(R, inclination=np.radians(98.0), raan=np.radians(184.0))
LAUNCH = dt.datetime(2019, 4, 19)
DAYS = np.arange(0.0, 366.0)


def solve(beta=0.0, c_s=HALF, c_c=HALF, conductance=0.02, radiative_coupling=0.003, spacecraft=SC, **kw):
    return two_node_periodic(spacecraft, R, beta, c_s, c_c, conductance, radiative_coupling, **kw)


@pytest.mark.parametrize("beta_deg", [0.0, 40.0, 75.0])
@pytest.mark.parametrize("c_s,c_c", [(HALF, HALF), (200.0, 721.6)])
def test_strong_coupling_is_the_single_node_with_the_total_heat_capacity(beta_deg, c_s, c_c):
    beta = np.radians(beta_deg)
    single = ct.periodic_temperature(SC, R, beta, c_s + c_c)
    for radiative in (0.0, 0.07):
        two = solve(beta, c_s, c_c, conductance=1e3, radiative_coupling=radiative)
        times = np.linspace(0.0, single.period, 997)
        both = two.temperature_at(times)
        reference = single.temperature_at(times)
        assert np.abs(both[:, 0] - reference).max() < 0.05
        assert np.abs(both[:, 1] - reference).max() < 0.05
        for value in (two.shell_t_min, two.component_t_min):                 # 7.1e-3 K at most
            assert value == pytest.approx(single.t_min, abs=0.02)
        for value in (two.shell_t_max, two.component_t_max):
            assert value == pytest.approx(single.t_max, abs=0.02)
        assert two.component_mean == pytest.approx(single.time_average, abs=1e-3)      # 3.6e-4 K


def test_node_temperatures_converge_to_the_single_node_as_g_grows():
    single = ct.periodic_temperature(SC, R, 0.0, 2 * HALF)
    gaps = [np.abs(solve(conductance=g, radiative_coupling=0.0).component_temperature - single.temperature).max()
            for g in (10.0, 100.0, 1e3, 1e5)]
    assert np.all(np.diff(gaps) < 0)
    assert gaps[-1] < 1e-4


@pytest.mark.parametrize("beta_deg", [0.0, 30.0, 70.0, 90.0])
@pytest.mark.parametrize("coupling", [(1e3, 0.0), (1.0, 0.07), (0.02, 0.003), (0.0, 0.001)])
def test_mean_absorbed_equals_mean_emitted(beta_deg, coupling):
    two = solve(np.radians(beta_deg), conductance=coupling[0], radiative_coupling=coupling[1])
    assert two.mean_emitted == pytest.approx(two.q0, rel=1e-6)
    load = ct.orbit_heat_load(SC, R, np.radians(beta_deg))
    assert two.q0 == pytest.approx(load.mean, rel=1e-12)
    # Only the shell radiates to space, so its T0 is the single node's (Eq 28).
    assert two.t0 == pytest.approx(ct.thermal.mean_temperature(SC, R, np.radians(beta_deg)), rel=1e-12)


def test_component_mean_equals_shell_mean_with_conduction_alone():
    two = solve(conductance=0.05, radiative_coupling=0.0)
    assert two.component_mean == pytest.approx(two.shell_mean, abs=1e-5)
    # With radiation alone it is the means of T⁴ that agree.
    two = solve(conductance=0.0, radiative_coupling=0.003)
    times = np.linspace(0.0, two.period, 20001)
    temps = two.temperature_at(times)
    fourth = np.trapezoid(temps**4, times, axis=0) / two.period
    assert fourth[1] == pytest.approx(fourth[0], rel=1e-5)


def test_periodic_state_survives_an_independent_time_integration():
    """Start scipy's Radau (stiff, implicit) at the collocation's T(0) and integrate one
    orbit, restarting at every breakpoint of Q_tot: it must come back to T(0) and follow
    the collocation on the way."""
    two = solve(conductance=0.1, radiative_coupling=0.003, c_s=300.0, c_c=600.0)
    load = ct.orbit_heat_load(SC, R, 0.0)
    omega = load.mean_motion
    sa, sr = k.STEFAN_BOLTZMANN * SC.a_eff, k.STEFAN_BOLTZMANN * 0.003

    def rate(t, y, piece):
        q = load(omega * t, piece)
        link = 0.1 * (y[0] - y[1]) + sr * (y[0] ** 4 - y[1] ** 4)
        return [(q - sa * y[0] ** 4 - link) / 300.0, link / 600.0]

    state = [two.shell_temperature[0], two.component_temperature[0]]
    breaks = load.breakpoints / omega
    for piece, (start, end) in enumerate(zip(breaks[:-1], breaks[1:])):
        sol = solve_ivp(rate, (start, end), state, method="Radau", rtol=1e-10, atol=1e-8, args=(piece,),
                        dense_output=True)
        inside = np.linspace(start, end, 7)
        np.testing.assert_allclose(sol.sol(inside).T, two.temperature_at(inside), atol=1e-5)     # 2.2e-6 K
        state = sol.y[:, -1]
    np.testing.assert_allclose(state, [two.shell_temperature[0], two.component_temperature[0]], atol=1e-7)  # 9e-9 K


def test_collocation_is_converged_at_the_default_steps():
    coarse = solve(**MLI)
    fine = solve(steps=1024, **MLI)
    for name in ("shell_t_min", "shell_t_max", "component_t_min", "component_t_max", "component_mean"):
        assert getattr(coarse, name) == pytest.approx(getattr(fine, name), abs=1e-4)


@pytest.mark.parametrize("eps_u", [0.05, 0.1])
def test_weaker_coupling_shrinks_the_component_swing_and_raises_its_minimum(eps_u):
    sc = ct.libertad2(eps_u=eps_u)
    runs = [solve(spacecraft=sc, conductance=g, radiative_coupling=0.003) for g in (10.0, 1.0, 0.1, 0.02, 0.002)]
    swing = [r.component_swing for r in runs]
    t_min = [r.component_t_min for r in runs]
    assert np.all(np.diff(swing) < 0)
    assert np.all(np.diff(t_min) > 0)
    # ... while the shell, left to itself, swings wider than the single node.
    single = ct.periodic_temperature(sc, R, 0.0, 2 * HALF)
    assert runs[-1].shell_swing > single.t_max - single.t_min + 20.0
    # And over the mission year the same order holds for the coldest day.
    year = two_node_year(sc, ORBIT, LAUNCH, DAYS)
    coldest = [year.extremes(HALF, HALF, g, 0.003).component_t_min.min() for g in (10.0, 1.0, 0.1, 0.02)]
    assert np.all(np.diff(coldest) > 0)


def test_the_blanket_lifts_the_coldest_day_above_freezing():
    # ε_u = 0.05: the single node dips to −8.9 °C; a blanket (G = 0.02 W/K, A_r ε_r = 0.003 m²)
    # keeps the components above 0 °C all year, and under 60 °C.
    year = two_node_yearly_extremes(SC, ORBIT, LAUNCH, DAYS, HALF, HALF, **MLI)
    single = ct.yearly_extremes(SC, ORBIT, LAUNCH, DAYS)
    assert single.t_min.min() - k.ZERO_CELSIUS == pytest.approx(-8.86, abs=0.01)
    assert year.component_t_min.min() - k.ZERO_CELSIUS > 5.0
    assert year.component_t_max.max() - k.ZERO_CELSIUS < 30.0
    assert year.shell_t_min.min() < single.t_min.min() - 10.0
    assert year.days.shape == year.component_t_min.shape == (366,)


def test_sweep_composition_and_direct_solves_agree():
    betas = np.radians([0.0, 20.0, 45.0, 63.0, 80.0])
    sweep = two_node_extremes_vs_beta(SC, R, betas, HALF, HALF, **MLI)
    for i, beta in enumerate(betas):
        one = solve(beta, **MLI)
        assert sweep.component_t_min[i] == pytest.approx(one.component_t_min, abs=1e-6)     # Newton stops on the batch
        assert sweep.shell_t_max[i] == pytest.approx(one.shell_t_max, abs=1e-6)
        assert sweep.component_mean[i] == pytest.approx(one.component_mean, abs=1e-6)
    year = two_node_year(SC, ORBIT, LAUNCH, DAYS)
    assert year.grid[0] <= np.abs(year.beta).min() and year.grid[-1] >= np.abs(year.beta).max()
    extremes = year.extremes(HALF, HALF, **MLI)
    for day in (0, 35, 200, 308):
        direct = solve(float(year.beta[day]), **MLI)
        # Linear interpolation on the 0.5° grid: 4.0e-4 K and 8.0e-4 K at most.
        assert extremes.component_t_min[day] == pytest.approx(direct.component_t_min, abs=1.2e-3)
        assert extremes.shell_t_max[day] == pytest.approx(direct.shell_t_max, abs=2.4e-3)


def test_solar_irradiance_and_a_passed_heat_load():
    brighter = solve(environment=ct.Environment(solar_irradiance=1400.0), **MLI)
    assert brighter.component_mean > solve(**MLI).component_mean
    load = ct.orbit_heat_load(SC, R, 0.0)
    np.testing.assert_array_equal(solve(heat_load=load, **MLI).component_temperature,
                                  solve(**MLI).component_temperature)
    with pytest.raises(ValueError, match="heat_load"):
        solve(np.radians(10.0), heat_load=load, **MLI)
    with pytest.raises(ValueError, match="heat_load"):
        solve(spacecraft=ct.libertad2(eps_u=0.5), heat_load=load, **MLI)
    assert shell_area(SC) == pytest.approx(0.14)


@pytest.mark.parametrize("name,value", [
    ("conductance", -0.1), ("radiative_coupling", -1e-3), ("c_s", -5.0), ("c_c", -5.0), ("c_s", 0.0), ("c_c", 0.0),
    ("conductance", float("nan")), ("c_c", float("inf")),
])
def test_bad_parameters_are_rejected(name, value):
    kwargs = dict(conductance=0.02, radiative_coupling=0.003, c_s=HALF, c_c=HALF)
    kwargs[name] = value
    words = {"c_s": "shell_heat_capacity", "c_c": "component_heat_capacity"}.get(name, name)
    with pytest.raises(ValueError, match=words):
        solve(**kwargs)


def test_messages_and_the_remaining_checks():
    with pytest.raises(ValueError, match=r"conductance must lie in \[0, inf\) W/K, got -0.1"):
        solve(conductance=-0.1)
    with pytest.raises(ValueError, match="cannot both be zero"):
        solve(conductance=0.0, radiative_coupling=0.0)
    with pytest.raises(ValueError, match="beta"):
        solve(beta=2.0)
    with pytest.raises(ValueError, match="radius"):
        two_node_periodic(SC, 6000e3, 0.0, HALF, HALF, 0.02, 0.003)
    with pytest.raises(ValueError, match="spacecraft"):
        two_node_periodic("Libertad 2", R, 0.0, HALF, HALF, 0.02, 0.003)
    with pytest.raises(ValueError, match="component_heat_capacity"):
        two_node_yearly_extremes(SC, ORBIT, LAUNCH, DAYS, HALF, -1.0, 0.02, 0.003)
    with pytest.raises(ValueError, match="component_heat_capacity"):
        two_node_year(SC, ORBIT, LAUNCH, DAYS).extremes(HALF, 0.0, 0.02, 0.003)


@pytest.mark.parametrize("attitude", ["sun:top", "tumbling"])
def test_strong_coupling_is_the_single_node_in_other_attitudes_too(attitude):
    """Faces turning relative to nadir: the two nodes, tightly coupled, are the single
    node of the same attitude with the total heat capacity."""
    beta = np.radians(30.0)
    single = ct.periodic_temperature(SC, R, beta, 2 * HALF, attitude=attitude)
    nadir = ct.periodic_temperature(SC, R, beta, 2 * HALF)
    two = solve(beta, conductance=1e3, radiative_coupling=0.0, attitude=attitude)
    assert max(abs(single.t_min - nadir.t_min), abs(single.t_max - nadir.t_max)) > 3.0     # it matters here
    assert two.component_t_max == pytest.approx(single.t_max, abs=0.02)
    assert two.component_t_min == pytest.approx(single.t_min, abs=0.02)
    sweep = two_node_extremes_vs_beta(SC, R, [beta], HALF, HALF, 1e3, 0.0, attitude=attitude)
    assert sweep.component_t_max[0] == pytest.approx(two.component_t_max, abs=1e-9)


def test_a_year_with_a_sun_pointing_side_face_reads_the_sweep_at_signed_beta():
    """sun:left on an orbit visiting both signs of β: each day is the direct two-node
    solve at that day's β (away from ξ, where the grid cannot follow the cusp)."""
    orbit = ct.CircularOrbit(6798e3, inclination=np.radians(51.6))
    days = np.arange(0.0, 100.0, 2.0)
    year = two_node_yearly_extremes(SC, orbit, LAUNCH, days, HALF, HALF, **MLI, attitude="sun:left")
    assert year.beta.min() < -0.3 and year.beta.max() > 0.3
    picks = [i for i in range(len(days)) if abs(abs(year.beta[i]) - orbit.eclipse_half_angle) > np.radians(2.0)]
    for i in picks[::10]:
        direct = two_node_periodic(SC, orbit.radius, float(year.beta[i]), HALF, HALF, **MLI, attitude="sun:left")
        assert year.component_t_max[i] == pytest.approx(direct.component_t_max, abs=0.05)
        assert year.shell_t_min[i] == pytest.approx(direct.shell_t_min, abs=0.05)


# ------------------------------------------------------------------ the explorer

def insulation_explorer(**values):
    e = ct.widgets.InsulationExplorer(draw=False)
    for name, value in values.items():
        e.controls[name].value = value
    return e


def test_explorer_state_is_the_library():
    e = insulation_explorer(conductance=0.1, radiative_coupling=0.003, component_heat_capacity=500.0)
    assert e.error is None, e.error
    direct = two_node_periodic(SC, R, 0.0, HALF, 500.0, 0.1, 0.003)
    assert e.state["orbit"].component_t_min == pytest.approx(direct.component_t_min, abs=1e-9)
    assert e.state["component_swing"] == pytest.approx(direct.component_swing, abs=1e-9)
    year = two_node_yearly_extremes(SC, ORBIT, LAUNCH, DAYS, HALF, 500.0, 0.1, 0.003)
    assert e.state["component_t_min_year"] == pytest.approx(year.component_t_min.min(), abs=1e-9)


def test_explorer_weaker_insulation_coupling_calms_the_components():
    e = insulation_explorer(conductance=10.0)
    stiff = (e.state["component_swing"], e.state["component_t_min_year"])
    e.controls["conductance"].value = 0.01
    soft = (e.state["component_swing"], e.state["component_t_min_year"])
    assert soft[0] < stiff[0] / 5
    assert soft[1] > stiff[1] + 10.0
    e.controls["component_heat_capacity"].value = 1500.0          # more mass inside: calmer still
    assert e.state["component_swing"] < soft[0]


def test_explorer_shows_the_library_message_for_zero_heat_capacity():
    e = insulation_explorer(component_heat_capacity=0.0)
    assert e.state is None
    assert e.error == "component_heat_capacity must lie in (0, inf) J/K, got 0.0"


def test_explorer_draws():
    import matplotlib.pyplot as plt

    e = ct.widgets.InsulationExplorer(draw=True)
    assert len(e.live.figure.axes) == 3
    plt.close("all")


def _periodic(**kwargs):
    return two_node_periodic(SC, R, 0.0, **({"shell_heat_capacity": HALF, "component_heat_capacity": HALF} | MLI
                                           | kwargs))


@pytest.mark.parametrize("call, message", [
    (lambda: _periodic(shell_heat_capacity=0.0), "shell_heat_capacity must lie in (0, inf) J/K, got 0.0"),
    (lambda: _periodic(shell_heat_capacity=np.inf), "shell_heat_capacity must be finite (no NaN or infinity), got inf"),
    (lambda: _periodic(component_heat_capacity=0.0), "component_heat_capacity must lie in (0, inf) J/K, got 0.0"),
    (lambda: _periodic(conductance=-1.0), "conductance must lie in [0, inf) W/K, got -1.0"),
    (lambda: _periodic(radiative_coupling=-1.0), "radiative_coupling must lie in [0, inf) m² (A_r ε_r), got -1.0"),
    (lambda: _periodic(conductance=0.0, radiative_coupling=0.0),
     "conductance and radiative_coupling cannot both be zero: the components would be cut off from the shell, "
     "and their temperature would be any constant"),
    (lambda: _periodic(heat_load=3.0), "heat_load must hold one OrbitHeatLoad (orbit_load.orbit_heat_load) per beta, "
     "1 in all"),
    (lambda: _periodic(heat_load=ct.orbit_heat_load(SC, R, 0.3)),
     "heat_load must be the loads of this spacecraft at this radius and beta (got radius 7.11e+06 m, beta 0.3 rad)"),
    (lambda: two_node_extremes_vs_beta(SC, R, [0.0, 0.5], HALF, HALF, **MLI, heat_loads=3.0),
     "heat_loads must hold one OrbitHeatLoad (orbit_load.orbit_heat_load) per beta, got float"),
    (lambda: two_node_extremes_vs_beta(SC, R, [0.0, 0.5], HALF, HALF, **MLI,
                                       heat_loads=[ct.orbit_heat_load(SC, R, 0.0)]),
     "heat_loads must hold one OrbitHeatLoad (orbit_load.orbit_heat_load) per beta, 2 in all"),
    (lambda: two_node_year(SC, 3.0, LAUNCH, [0.0]), "orbit must be a CircularOrbit, got 3.0"),
    (lambda: two_node_year(3.0, ORBIT, LAUNCH, [0.0]), "spacecraft must be a Spacecraft (see libertad2()), got float"),
])
def test_bad_input_messages_in_full(call, message):
    with pytest.raises(ValueError) as error:
        call()
    assert str(error.value) == message


def test_one_coupling_alone_is_enough():
    # G = 0 with A_r ε_r > 0, or A_r ε_r = 0 with G > 0: the closed ends of the ranges.
    for kwargs in ({"conductance": 0.0}, {"radiative_coupling": 0.0}):
        solved = _periodic(**kwargs)
        assert np.all(np.isfinite(solved.component_temperature)) and np.ptp(solved.component_temperature) > 0.1


def test_the_two_node_year_sweeps_at_the_step_asked_for():
    from cubesat_thermal.seasons import beta_grid, bracketing_grid
    from cubesat_thermal.two_node import two_node_yearly_extremes

    days = np.arange(0.0, 40.0, 10.0)
    step = np.radians(5.0)
    year = two_node_yearly_extremes(ct.libertad2(), ORBIT, LAUNCH, days, 460.8, 460.8, 1.0, 0.003, beta_step=step)
    beta = ct.beta_angle(days, ORBIT, LAUNCH)
    np.testing.assert_array_equal(year.sweep.beta, bracketing_grid(beta_grid(ORBIT.radius, step), beta))


def test_the_two_node_solution_carries_its_parameters_and_t0_with_power():
    sc = ct.libertad2()
    r = two_node_periodic(sc, R, 0.0, 460.8, 460.8, 1.0, 0.003, internal_power=2.0)
    assert (r.shell_heat_capacity, r.component_heat_capacity, r.conductance, r.radiative_coupling) == (
        460.8, 460.8, 1.0, 0.003)
    # Eq 28 with the dissipated power added to the mean load
    assert r.t0 == pytest.approx(((r.q0 + 2.0) / (k.STEFAN_BOLTZMANN * sc.a_eff)) ** 0.25, rel=1e-12)


def test_the_harvested_mean_is_a_constant_power_in_the_two_node_model():
    from cubesat_thermal.orbit_load import load_geometry

    sc = ct.libertad2()
    mean = load_geometry(sc, R, 0.3).harvested(sc).mean
    assert mean > 1.0
    as_mean = two_node_periodic(sc, R, 0.3, 460.8, 460.8, 1.0, 0.003, internal_power="harvested_mean")
    constant = two_node_periodic(sc, R, 0.3, 460.8, 460.8, 1.0, 0.003, internal_power=mean)
    as_made = two_node_periodic(sc, R, 0.3, 460.8, 460.8, 1.0, 0.003, internal_power="harvested")
    np.testing.assert_allclose(as_mean.component_temperature, constant.component_temperature, rtol=0, atol=1e-6)
    assert np.abs(as_made.component_temperature - constant.component_temperature).max() > 0.05


def test_a_box_whose_sides_differ_in_emissivity_alone_is_read_at_signed_beta():
    import dataclasses

    faces = tuple(dataclasses.replace(f, emissivity=0.5) if f.name == "left" else f for f in ct.libertad2().faces)
    year = two_node_year(ct.Spacecraft(faces), ORBIT, LAUNCH, [0.0, 10.0])
    assert year.signed and not two_node_year(ct.libertad2(), ORBIT, LAUNCH, [0.0, 10.0]).signed
    with pytest.raises(ValueError) as error:
        two_node_year(ct.libertad2(), ORBIT, LAUNCH, [0.0, 10.0], beta_step=0.0)
    assert str(error.value) == "beta_step must lie in (0, 0.785398] rad, got 0.0"
