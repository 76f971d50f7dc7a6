"""Warm starts of the two-node collocation (Newton's method from an earlier periodic
state), and the single node's yearly extremes from a TwoNodeYear's kept loads, each
against an independent computation: the cold start from T0, and
seasons.yearly_extremes."""

import numpy as np
import pytest

import cubesat_thermal as ct
import cubesat_thermal.network as network
import cubesat_thermal.widgets as w
from cubesat_thermal.collocation import PERIODIC_STEPS
from cubesat_thermal.power import HARVESTED_MEAN
from cubesat_thermal.seasons import yearly_extremes
from cubesat_thermal.two_node import two_node_periodic, two_node_year, warm_periodic
from cubesat_thermal.widgets.beyond import MISSION_DAYS, PAPER_LAUNCH, PAPER_ORBIT

R = 7110e3
PAPER = (460.8, 460.8, 0.02, 0.003)          # C_s, C_c J/K, G W/K, A_r ε_r m²


@pytest.fixture
def corrections(monkeypatch):
    """The Newton corrections (K) of every radau_collocation call, one list per call."""
    calls = []
    original = network.newton_converged

    def recording(size, previous, tolerance):
        if previous == np.inf:
            calls.append([])
        calls[-1].append(size)
        return original(size, previous, tolerance)

    monkeypatch.setattr(network, "newton_converged", recording)
    return calls


@pytest.fixture(scope="module")
def year():
    return two_node_year(ct.libertad2(), PAPER_ORBIT, PAPER_LAUNCH, MISSION_DAYS)


def _orbit(parameters, initial=None):
    """two_node_periodic (from T0), or warm_periodic from ``initial``."""
    if initial is None:
        return two_node_periodic(ct.libertad2(), R, 0.2, *parameters)
    return warm_periodic(ct.libertad2(), R, 0.2, *parameters, initial=initial)


def test_warm_periodic_without_a_start_is_two_node_periodic():
    a = warm_periodic(ct.libertad2(), R, 0.2, *PAPER)
    b = two_node_periodic(ct.libertad2(), R, 0.2, *PAPER)
    np.testing.assert_array_equal(a.coefficients, b.coefficients)


def test_orbit_warm_start_from_its_own_solution_needs_no_correction(corrections):
    cold = _orbit(PAPER)
    assert corrections[-1][0] > 1.0                     # from T0: kelvins to correct
    again = _orbit(PAPER, initial=cold)
    # The solution's cubics give back its step temperatures and stages: already converged.
    assert corrections[-1][0] < 1e-8
    np.testing.assert_allclose(again.coefficients, cold.coefficients, rtol=0, atol=1e-8)


@pytest.mark.parametrize("parameters", [(460.8, 470.8, 0.02, 0.003), (460.8, 460.8, 0.025, 0.003),
                                        (460.8, 460.8, 0.02, 0.004), (460.8, 100.0, 50.0, 0.0),
                                        (460.8, 1500.0, 0.001, 0.05)])
def test_orbit_warm_start_is_the_cold_solution(parameters, corrections):
    start = _orbit(PAPER)
    cold = _orbit(parameters)
    n_cold = len(corrections[-1])
    warm = _orbit(parameters, initial=start)
    n_warm = len(corrections[-1])
    for name in ("shell_t_min", "shell_t_max", "component_t_min", "component_t_max", "shell_mean",
                 "component_mean", "mean_emitted"):
        assert getattr(warm, name) == pytest.approx(getattr(cold, name), abs=1e-8), name
    np.testing.assert_allclose(warm.coefficients, cold.coefficients, rtol=0, atol=1e-8)
    assert warm.conductance == parameters[2] and warm.component_heat_capacity == parameters[1]
    if parameters[1:] in ((470.8, 0.02, 0.003), (460.8, 0.025, 0.003), (460.8, 0.02, 0.004)):
        assert n_warm < n_cold                          # a neighbour: fewer iterations


def test_orbit_warm_start_on_other_steps_starts_cold(corrections):
    # A small shell heat capacity needs more steps: the earlier cubics do not fit and
    # the solve starts from T0 (the same result as without them).
    start = _orbit(PAPER)
    small = (20.0, 460.8, 0.02, 0.003)
    cold = _orbit(small)
    warm = _orbit(small, initial=start)
    assert len(warm.time) > len(start.time)
    assert corrections[-1][0] == pytest.approx(corrections[-2][0], rel=1e-12)
    assert warm.shell_t_max == pytest.approx(cold.shell_t_max, abs=1e-12)


def test_a_warm_start_must_be_an_earlier_result():
    with pytest.raises(ValueError, match="initial must be None, an earlier TwoNodeTemperature"):
        _orbit(PAPER, initial=np.zeros((64, 4, 3)))


def test_year_warm_start_is_the_cold_solution(year, corrections):
    start = year.extremes(*PAPER)
    assert start.coefficients.shape == (len(year.grid), PERIODIC_STEPS, 4, 2)
    again = year.extremes(*PAPER, initial=start)
    assert corrections[-1][0] < 1e-8
    for parameters in [(460.8, 500.8, 0.02, 0.003), (460.8, 460.8, 0.0317, 0.003), (460.8, 460.8, 0.02, 0.0075)]:
        cold = year.extremes(*parameters)
        n_cold = len(corrections[-1])
        warm = year.extremes(*parameters, initial=start)
        assert len(corrections[-1]) < n_cold
        for name in ("component_t_min", "component_t_max", "shell_t_min", "shell_t_max"):
            np.testing.assert_allclose(getattr(warm, name), getattr(cold, name), rtol=0, atol=1e-8)
        np.testing.assert_allclose(warm.sweep.component_mean, cold.sweep.component_mean, rtol=0, atol=1e-8)
    np.testing.assert_allclose(again.component_t_min, start.component_t_min, rtol=0, atol=1e-8)
    with pytest.raises(ValueError, match="initial must be None, an earlier TwoNodeYearlyExtremes"):
        year.extremes(*PAPER, initial="last")


@pytest.mark.parametrize("internal_power, heat_capacity", [(0.0, 921.6), (0.0, 1500.0), (HARVESTED_MEAN, 921.6),
                                                           (HARVESTED_MEAN, 1500.0), ("harvested", 921.6),
                                                           (0.3, 921.6)])
def test_single_node_year_from_the_kept_loads_is_yearly_extremes(internal_power, heat_capacity):
    craft = ct.libertad2()
    prepared = two_node_year(craft, PAPER_ORBIT, PAPER_LAUNCH, MISSION_DAYS, internal_power=internal_power)
    mine = prepared.single_node_extremes(heat_capacity)
    reference = yearly_extremes(craft, PAPER_ORBIT, PAPER_LAUNCH, MISSION_DAYS, heat_capacity=heat_capacity,
                                internal_power=internal_power)
    np.testing.assert_allclose(mine.t_min, reference.t_min, rtol=0, atol=1e-9)
    np.testing.assert_allclose(mine.t_max, reference.t_max, rtol=0, atol=1e-9)
    np.testing.assert_array_equal(mine.days, reference.days)
    # Its sweep is the single node at each β of the grid.
    at = ct.periodic_temperature(craft, PAPER_ORBIT.radius, prepared.grid[-1], heat_capacity,
                                 internal_power=internal_power)
    assert mine.sweep.t_max[-1] == pytest.approx(at.t_max, abs=1e-6)          # Newton tolerance 1e-7 K
    assert mine.sweep.t_min[-1] == pytest.approx(at.t_min, abs=1e-6)
    # The kept loads are reused: the second call is the same to the last bit.
    np.testing.assert_array_equal(prepared.single_node_extremes(heat_capacity).t_min, mine.t_min)
    with pytest.raises(ValueError, match="heat_capacity"):
        prepared.single_node_extremes(0.0)


def test_explorer_moved_along_a_path_matches_a_fresh_explorer():
    """The explorer warm-starts every solve from its last state (or, a slider stepped
    again, from the line through its last two): after a walk over the sliders, each
    state is a fresh explorer's (cold) to the solver's tolerance."""
    walked = w.InsulationExplorer(draw=False)
    for values in [dict(conductance=0.05), dict(conductance=0.063), dict(conductance=0.079),
                   dict(conductance=0.07), dict(conductance=3.0), dict(radiative_coupling=0.01),
                   dict(component_heat_capacity=900.0), dict(component_heat_capacity=910.0),
                   dict(component_heat_capacity=920.0), dict(internal_power=HARVESTED_MEAN), dict(conductance=3.5),
                   dict(conductance=4.0), dict(internal_power=0.0)]:
        walked.step(**values)
        fresh = w.InsulationExplorer(draw=False, **{("conductance" if n == "conductance" else n): v
                                                    for n, v in _arguments(walked).items()})
        a, b = walked.state, fresh.state
        for name in ("component_swing", "shell_swing", "component_t_min_year", "component_t_max_year",
                     "single_t_min_year", "single_t_max_year"):
            assert a[name] == pytest.approx(b[name], abs=1e-8), (values, name)
        np.testing.assert_allclose(a["orbit"].coefficients, b["orbit"].coefficients, rtol=0, atol=1e-8)
        np.testing.assert_allclose(a["year"].component_t_min, b["year"].component_t_min, rtol=0, atol=1e-8)


def test_explorer_starts_a_stepped_slider_on_the_line_through_its_last_two(corrections):
    explorer = w.InsulationExplorer(draw=False)
    explorer.step(conductance=0.025)
    plain = corrections[-1][0]                          # the year's first correction from the last state
    explorer.step(conductance=0.03)
    explorer.step(conductance=0.035)
    extrapolated = corrections[-1][0]
    assert extrapolated < 0.3 * plain


def _arguments(explorer):
    values = explorer.values()
    return {"conductance": values["conductance"], "radiative_coupling": values["radiative_coupling"],
            "component_heat_capacity": values["component_heat_capacity"], "internal_power": values["internal_power"]}
