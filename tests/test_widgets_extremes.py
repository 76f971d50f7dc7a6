"""The chapter 10 explorer (ExtremesExplorer) and figures: its numbers are the library's
(yearly_extremes on the paper's orbit: worst T_min −8.86 °C for ε_u = 0.05), the
physics goes the right way (a higher ε_u lowers both extremes, a dawn–dusk orbit keeps
the satellite warm), the β sweep is reused when only the orbit's orientation or the
launch date changes, the verdict counts agree with the curves, and a rejected value
shows the library's message."""

import datetime as dt

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pytest  # noqa: E402

import cubesat_thermal as ct  # noqa: E402
from cubesat_thermal import constants as k  # noqa: E402
from cubesat_thermal import plots  # noqa: E402
from cubesat_thermal.units import celsius  # noqa: E402
from cubesat_thermal.widgets import ExtremesExplorer  # noqa: E402
from cubesat_thermal.widgets.extremes import EPOCH, PAPER_LAUNCH_DAY, preview_beta_grid  # noqa: E402

R = k.ORBIT_RADIUS
LAUNCH = dt.datetime(2019, 4, 19)
PAPER_ORBIT = ct.CircularOrbit(R, np.radians(98.0), np.radians(184.0))


@pytest.fixture(scope="module")
def explorer():
    return ExtremesExplorer(draw=False)


@pytest.fixture
def fresh(explorer):
    """The module's explorer reset to the paper's values (sweeps stay cached)."""
    values = {"eps_u": 0.05, "alpha_u": 0.5, "power": "none", "environment": "paper", "altitude": 732.0,
              "inclination": 98.0, "raan": 184.0, "launch_day": PAPER_LAUNCH_DAY}
    for name, value in values.items():
        explorer.controls[name].value = value
    assert explorer.error is None
    return explorer


def test_paper_launch_day_is_april_19():
    assert EPOCH + dt.timedelta(days=PAPER_LAUNCH_DAY) == LAUNCH


def test_paper_values(fresh):
    s = fresh.state
    # The chapter's -8.86 °C and 43.64 °C come from the 0.5° grid; the explorer's preview
    # grid (packed below ξ) lands within 0.03 K of them.
    assert celsius(s["t_min_worst"]) == pytest.approx(-8.86, abs=0.03)     # paper: "as much as 9 °C" below 0
    assert celsius(s["t_max_worst"]) == pytest.approx(43.64, abs=0.03)     # paper: inside 60 °C
    assert s["t_min_day"] == pytest.approx(35.0, abs=1.0)                  # where β is lowest, 18.5°
    assert s["t_max_day"] == pytest.approx(308.0, abs=1.0)                 # where β is highest, 38.5°
    assert np.degrees(s["beta_abs_min"]) == pytest.approx(18.5, abs=0.05)
    assert np.degrees(s["beta_abs_max"]) == pytest.approx(38.5, abs=0.05)
    assert s["days_above"] == 0.0 and s["days_eclipse_free"] == 0.0
    assert 250 < s["days_below"] < 365


def test_year_equals_the_library(fresh):
    for raan, inclination, launch_day in [(184.0, 98.0, PAPER_LAUNCH_DAY), (120.0, 97.0, 30), (300.0, 60.0, 400)]:
        fresh.controls["raan"].value = raan
        fresh.controls["inclination"].value = inclination
        fresh.controls["launch_day"].value = launch_day
        orbit = ct.CircularOrbit(R, np.radians(inclination), np.radians(raan))
        library = ct.yearly_extremes(ct.libertad2(), orbit, EPOCH + dt.timedelta(days=launch_day), fresh.days)
        year = fresh.state["year"]
        np.testing.assert_allclose(year.beta, library.beta, rtol=0, atol=1e-12)
        # The same composition on the explorer's preview grid, within its stated error.
        np.testing.assert_allclose(year.t_min, library.t_min, rtol=0, atol=0.8)
        np.testing.assert_allclose(year.t_max, library.t_max, rtol=0, atol=0.8)
        sweep = ct.extremes_vs_beta(ct.libertad2(), R, preview_beta_grid(R))
        np.testing.assert_allclose(year.t_min, np.interp(np.abs(library.beta), sweep.beta, sweep.t_min), atol=1e-6)
        assert fresh.state["t_min_worst"] == pytest.approx(library.t_min.min(), abs=0.05)


def test_chunked_sweep_equals_the_library(fresh):
    sweep = fresh.state["sweep"]
    library = ct.extremes_vs_beta(ct.libertad2(), R, preview_beta_grid(R))
    np.testing.assert_allclose(sweep.beta, library.beta)
    np.testing.assert_allclose(sweep.t_min, library.t_min, rtol=0, atol=1e-6)
    np.testing.assert_allclose(sweep.t_max, library.t_max, rtol=0, atol=1e-6)


def test_raising_eps_u_lowers_both_extremes(fresh):
    states = []
    for eps in (0.05, 0.1, 0.5):
        fresh.controls["eps_u"].value = eps
        states.append(fresh.state)
    worst_min = [celsius(s["t_min_worst"]) for s in states]
    worst_max = [celsius(s["t_max_worst"]) for s in states]
    np.testing.assert_allclose(worst_min, [-8.86, -13.16, -36.0], atol=0.05)      # the chapter's numbers
    np.testing.assert_allclose(worst_max, [43.64, 38.91, 13.33], atol=0.05)
    for lower, higher in zip(states, states[1:]):
        # at every β and every day, not just the worst
        assert np.all(higher["sweep"].t_max < lower["sweep"].t_max)
        assert np.all(higher["sweep"].t_min < lower["sweep"].t_min)
        assert np.all(higher["year"].t_min < lower["year"].t_min)
    assert states[2]["days_below"] == pytest.approx(365.0)


def test_changing_only_the_orbit_orientation_reuses_the_sweep(fresh):
    sweep, calls = fresh.state["sweep"], fresh.sweep_calls
    for name, value in (("raan", 120.0), ("inclination", 97.5), ("launch_day", 200), ("raan", 10.0)):
        fresh.controls[name].value = value
        assert fresh.state["sweep"] is sweep
        assert fresh.state["sweep_reused"]
        assert fresh.sweep_calls == calls
    # the year did change
    assert fresh.state["t_min_worst"] != pytest.approx(fresh.reference.t_min.min(), abs=0.1)


def test_optics_or_altitude_change_computes_a_new_sweep(fresh):
    calls = fresh.sweep_calls
    fresh.controls["alpha_u"].value = 0.63
    assert fresh.sweep_calls == calls + 1 and not fresh.state["sweep_reused"]
    fresh.controls["altitude"].value = 650.0
    assert fresh.sweep_calls == calls + 2
    xi = ct.CircularOrbit(k.EARTH_RADIUS + 650e3).eclipse_half_angle
    assert np.any(np.isclose(fresh.state["sweep"].beta, xi))        # the grid holds the new ξ
    fresh.controls["altitude"].value = 732.0
    fresh.controls["alpha_u"].value = 0.5
    assert fresh.sweep_calls == calls + 2                            # both back from the cache
    assert fresh.progress.layout.display == "none"                   # hidden after every sweep


def test_progress_bar_shows_during_a_new_sweep_that_runs_long(monkeypatch):
    explorer = ExtremesExplorer(draw=False)
    monkeypatch.setattr(explorer, "PROGRESS_AFTER", 0.0)            # every sweep "runs long"
    seen = []
    original = ct.thermal.extremes_vs_beta

    def spy(*args, **kwargs):
        seen.append((explorer.progress.layout.display, explorer.progress.value))
        return original(*args, **kwargs)

    monkeypatch.setattr("cubesat_thermal.widgets.extremes.extremes_vs_beta", spy)
    explorer.controls["eps_u"].value = 0.2
    assert [value for _, value in seen] == list(range(explorer.SWEEP_CHUNKS))
    assert all(display != "none" for display, _ in seen)
    assert explorer.progress.layout.display == "none"
    assert explorer.progress.value == explorer.progress.max


def test_a_quick_sweep_never_shows_the_progress_bar(monkeypatch):
    """Below PROGRESS_AFTER the bar is not touched: no layout change in the page."""
    explorer = ExtremesExplorer(draw=False)
    monkeypatch.setattr(explorer, "PROGRESS_AFTER", float("inf"))
    changes = []
    explorer.progress.layout.observe(lambda change: changes.append(change["new"]), "display")
    explorer.progress.observe(lambda change: changes.append(change["new"]), "value")
    calls = explorer.sweep_calls
    explorer.controls["eps_u"].value = 0.21
    explorer.controls["altitude"].value = 640.0
    assert explorer.sweep_calls == calls + 2 and changes == []
    assert explorer.progress.layout.display == "none"


def test_verdict_counts_agree_with_the_curves(fresh):
    low, high = ct.operating_range()
    for eps, raan in ((0.05, 184.0), (0.1, 184.0), (0.05, 150.0), (0.5, 184.0)):
        fresh.controls["eps_u"].value = eps
        fresh.controls["raan"].value = raan
        s, days = fresh.state, fresh.days
        step = days[1] - days[0]
        below = s["year"].t_min < low
        above = s["year"].t_max > high
        # trapezoid weights: each sample a day step, the two ends half of one
        ends = lambda mask: int(mask[0]) + int(mask[-1])  # noqa: E731
        assert s["days_below"] == pytest.approx(step * (below.sum() - 0.5 * ends(below)))
        assert s["days_above"] == pytest.approx(step * (above.sum() - 0.5 * ends(above)))
        assert max(s["days_below"], s["days_above"]) <= s["days_outside"] <= s["days_below"] + s["days_above"]
        assert (s["days_outside"] == 0.0) == bool(s["year"].t_min.min() >= low and s["year"].t_max.max() <= high)
        assert s["t_min_worst"] == s["year"].t_min.min() and s["t_max_worst"] == s["year"].t_max.max()


def test_dawn_dusk_orbit_is_inside_the_band(fresh):
    ra, _ = ct.sun_right_ascension_declination(ct.julian_date(LAUNCH))
    fresh.controls["inclination"].value = 98.3                      # Sun-synchronous at 732 km
    fresh.controls["raan"].value = round(np.degrees(ra) + 90.0)     # node at 18 h local time
    s = fresh.state
    assert s["days_outside"] == 0.0
    assert np.degrees(s["beta_abs_min"]) > 55.0
    assert s["days_eclipse_free"] > 200.0
    assert celsius(s["t_max_worst"]) == pytest.approx(celsius(fresh.state["sweep"].t_max.max()), abs=0.05)


def test_rejected_values_show_the_library_message(fresh):
    for name, value, call in (("eps_u", 0.0, lambda: ct.libertad2(eps_u=0.0)),
                              ("alpha_u", 0.0, lambda: ct.libertad2(alpha_u=0.0)),
                              ("altitude", 0.0, lambda: ct.CircularOrbit(k.EARTH_RADIUS))):
        with pytest.raises(ValueError) as caught:
            call()
        good = fresh.controls[name].value
        fresh.controls[name].value = value
        assert fresh.state is None
        assert fresh.error == str(caught.value)
        assert "Not a valid choice" in fresh.message.value
        fresh.controls[name].value = good
        assert fresh.error is None and fresh.state["t_min_worst"] > 0


def test_draw_runs_and_readout_has_the_numbers():
    explorer = ExtremesExplorer(draw=True)
    fig = explorer.live.figure
    left, right = fig.axes
    assert left.get_xlabel().startswith(r"$\beta$") and "(°C)" in left.get_ylabel()
    assert "days" in right.get_xlabel() and "(°C)" in right.get_ylabel()
    plt.close(fig)
    text = explorer.message.value
    assert "worst T<sub>min</sub> = <b>-8.8" in text and "43.6" in text
    assert "outside 0 °C to 60 °C" in explorer.message.value
    assert explorer.progress in explorer.widget.children


def test_figures_draw_with_labelled_axes():
    crafts = [ct.libertad2(eps_u=e) for e in (0.05, 0.1, 0.5)]
    year = ct.yearly_extremes(crafts, PAPER_ORBIT, LAUNCH, np.linspace(0, 365, 74), beta_step=np.radians(5.0))
    for beta_panel in (False, True):
        fig = plots.yearly_extremes_figure(year, [0.05, 0.1, 0.5], beta_panel=beta_panel, radius=R)
        assert "days" in fig.axes[-1].get_xlabel() and "(°C)" in fig.axes[-1].get_ylabel()
        assert len(fig.axes) == (2 if beta_panel else 1)
        plt.close(fig)


def test_verdict_rows_and_days_where():
    days = np.linspace(0.0, 10.0, 11)
    assert ct.seasons.days_where(days, np.ones(11, bool)) == pytest.approx(10.0)
    assert ct.seasons.days_where(days, days <= 3) == pytest.approx(3.5)
    year = ct.seasons.YearlyExtremes(days=days, beta=np.zeros(11), sweep=None,
                                     t_min=np.array([[k.ZERO_CELSIUS - 1] * 11, [k.ZERO_CELSIUS + 5] * 11]),
                                     t_max=np.array([[k.ZERO_CELSIUS + 30] * 11, [k.ZERO_CELSIUS + 61] * 5
                                                     + [k.ZERO_CELSIUS + 50] * 6]))
    first, second = ct.seasons.verdict_rows(year, [0.05, 0.1])
    assert first["days_below"] == pytest.approx(10.0) and first["days_above"] == 0.0
    assert first["eps_u"] == 0.05 and first["t_min"] == pytest.approx(k.ZERO_CELSIUS - 1)
    assert second["days_below"] == 0.0 and second["days_above"] == pytest.approx(4.5)
    assert second["days_outside"] == pytest.approx(4.5) and second["t_max_day"] == 0.0


def test_first_control_is_eps_u_and_the_new_controls_exist(fresh):
    names = list(fresh.controls)
    assert names[0] == "eps_u"
    assert {"power", "environment"} <= set(names)
    assert [value for _, value in fresh.controls["power"].options] == ["none", "harvested_mean", "harvested"]
    assert [value for _, value in fresh.controls["environment"].options] == ["paper", "paper-corrected", "hot", "cold"]


@pytest.mark.parametrize("power, environment", [("harvested_mean", "paper"), ("harvested", "paper"),
                                                ("none", "hot"), ("harvested_mean", "cold"),
                                                ("harvested_mean", "paper-corrected")])
def test_power_and_environment_equal_the_library(fresh, power, environment):
    fresh.controls["power"].value = power
    fresh.controls["environment"].value = environment
    s = fresh.state
    library_power = 0.0 if power == "none" else power
    env = {"paper": ct.Environment.paper(), "hot": ct.Environment.hot(), "cold": ct.Environment.cold(),
           "paper-corrected": ct.Environment.paper_beta_corrected()}[environment]
    assert s["environment"] == env and s["internal_power"] == library_power
    library = ct.yearly_extremes(ct.libertad2(), PAPER_ORBIT, LAUNCH, fresh.days, environment=env,
                                 internal_power=library_power)
    np.testing.assert_allclose(s["year"].t_min, library.t_min, rtol=0, atol=0.8)     # the preview grid
    np.testing.assert_allclose(s["year"].t_max, library.t_max, rtol=0, atol=0.8)
    sweep = ct.extremes_vs_beta(ct.libertad2(), R, preview_beta_grid(R), environment=env,
                                internal_power=library_power)
    np.testing.assert_allclose(s["sweep"].t_min, sweep.t_min, rtol=0, atol=1e-6)     # chunks = one sweep
    np.testing.assert_allclose(s["sweep"].t_max, sweep.t_max, rtol=0, atol=1e-6)
    harvest = ct.orbit_mean_harvested_power(ct.libertad2(), R, np.abs(library.beta[::40]), env)
    assert s["harvest_min"] <= harvest.min() + 1e-3 and s["harvest_max"] >= harvest.max() - 1e-3


def test_dissipated_harvest_and_hot_sky_warm_the_satellite(fresh):
    def worst(power, environment):
        fresh.controls["power"].value = power
        fresh.controls["environment"].value = environment
        return fresh.state["t_min_worst"], fresh.state["t_max_worst"]

    none, mean, made = worst("none", "paper"), worst("harvested_mean", "paper"), worst("harvested", "paper")
    # the orbit mean warms the cold end most, the instantaneous harvest the hot end most
    assert mean[0] > made[0] > none[0] and made[1] > mean[1] > none[1]
    cold, hot = worst("none", "cold"), worst("none", "hot")
    assert cold[0] < none[0] < hot[0] and cold[1] < none[1] < hot[1]
    assert celsius(worst("harvested", "hot")[1]) > 60.0                # the ceiling is crossed


def test_power_or_environment_change_computes_a_new_sweep_and_caches_it(fresh):
    fresh.controls["alpha_u"].value = 0.52                             # keys no other test has made
    calls = fresh.sweep_calls
    fresh.controls["power"].value = "harvested_mean"
    fresh.controls["environment"].value = "hot"
    assert fresh.sweep_calls == calls + 2 and not fresh.state["sweep_reused"]
    fresh.controls["raan"].value = 150.0                               # orbit only: reused
    assert fresh.sweep_calls == calls + 2 and fresh.state["sweep_reused"]
    fresh.controls["power"].value = "harvested_mean"
    fresh.controls["environment"].value = "paper"
    assert fresh.sweep_calls == calls + 2                              # back from the cache


def test_readout_names_power_environment_and_the_erbe_range(fresh):
    fresh.controls["power"].value = "harvested_mean"
    fresh.controls["environment"].value = "cold"
    text = fresh.message.value
    assert "orbit mean" in text and "1322" in text and "ERBE" not in text
    fresh.controls["inclination"].value = 45.0
    assert "ERBE means for i &gt; 60°" in fresh.message.value
    fresh.controls["inclination"].value = 150.0
    assert "ERBE means for i &gt; 60°" in fresh.message.value


def test_unknown_power_or_environment_is_refused():
    with pytest.raises(ValueError, match="power"):
        ExtremesExplorer(power="battery", draw=False)
    with pytest.raises(ValueError, match="environment"):
        ExtremesExplorer(environment="mars", draw=False)
