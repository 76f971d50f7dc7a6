"""The explorers of chapters 09 and 10 draw less per step, and show what they showed:
each frame of BetaYearExplorer (drawn over the kept picture, its legend, x label and
month axis laid over from kept pixels) equals the whole figure drawn afresh; a new launch
date no longer draws the whole figure; the month axis takes the ticks style.month_axis
gives; ExtremesExplorer's kept spacecraft and steady temperature axis change no number
it prints, and its axis always holds the curves."""

import datetime
import io

import matplotlib

matplotlib.use("Agg")

import numpy as np  # noqa: E402
import pytest  # noqa: E402
from matplotlib.figure import Figure  # noqa: E402
from PIL import Image  # noqa: E402

from cubesat_thermal.plots import beta_year as plots_beta_year  # noqa: E402
from cubesat_thermal.plots import live as plots_live  # noqa: E402
from cubesat_thermal.plots.extremes import steady_limits  # noqa: E402
from cubesat_thermal.plots.style import month_axis  # noqa: E402
from cubesat_thermal.power import orbit_mean_harvested_power  # noqa: E402
from cubesat_thermal.spacecraft import libertad2  # noqa: E402
from cubesat_thermal.units import celsius  # noqa: E402
from cubesat_thermal.widgets import BetaYearExplorer, ExtremesExplorer  # noqa: E402
from cubesat_thermal.widgets.extremes import ENVIRONMENTS  # noqa: E402


def frame(explorer):
    return np.asarray(Image.open(io.BytesIO(explorer.png)).convert("RGB")).astype(int)


def drawn_afresh(live, monkeypatch):
    """The live figure's frame drawn as the first frame is (the static picture drawn
    anew, then the moving artists over it), every artist drawn by matplotlib (no kept
    pixels)."""
    with monkeypatch.context() as m:
        m.setattr(plots_live.Stamp, "draw", lambda self, renderer, key, draw: draw(renderer))
        live._background = None
        png = live.png()
        assert live.last_timing["full"]
    live._background = None                # the kept picture is taken again at the next frame
    return np.asarray(Image.open(io.BytesIO(png)).convert("RGB")).astype(int)


@pytest.mark.parametrize("control, values", [
    ("launch", [datetime.date(2019, 4, 20), datetime.date(2019, 4, 21), datetime.date(2020, 1, 1)]),
    ("inclination", [98.1, 60.0]),
    ("raan", [120.0, 119.5]),                  # the second: a year mostly without eclipse
    ("altitude", [733.0, 800.0, 1500.0]),     # 800 km: only the legend's ξ changes
])
def test_beta_year_frames_equal_the_figure_drawn_afresh(control, values, monkeypatch):
    explorer = BetaYearExplorer()
    for value in values:
        explorer.step(**{control: value})
        shown = frame(explorer)
        whole = drawn_afresh(explorer.live, monkeypatch)
        assert shown.shape == whole.shape
        assert np.abs(shown - whole).max() <= 2          # to a unit or two of the 8-bit colour


def test_kept_pixels_draw_what_matplotlib_draws(monkeypatch):
    """The whole figure (as saved) with the legend, x label and month axis from kept
    pixels equals it drawn by matplotlib alone."""
    explorer = BetaYearExplorer()
    explorer.step(launch=datetime.date(2020, 2, 29), altitude=900.0)
    canvas = explorer.live.figure.canvas
    canvas.draw()
    canvas.draw()                          # the second from kept pixels
    kept = np.asarray(canvas.buffer_rgba()).astype(int)
    with monkeypatch.context() as m:
        m.setattr(plots_live.Stamp, "draw", lambda self, renderer, key, draw: draw(renderer))
        canvas.draw()
        plain = np.asarray(canvas.buffer_rgba()).astype(int)
    assert np.abs(kept - plain).max() <= 2


def test_a_new_launch_date_is_drawn_over_the_kept_picture():
    explorer = BetaYearExplorer()
    fulls, labels = [], []
    for day in range(20, 26):
        explorer.step(launch=datetime.date(2019, 4, day))
        fulls.append(explorer.live.last_timing["full"])
        labels.append(explorer.live.ax.get_xlabel())
    assert fulls[1:] == [False] * 5
    assert labels[-1] == "days since launch (2019-04-25 00:00 UTC)"
    months = explorer.live.months
    assert [t.get_text() for t in months.get_xticklabels()][:2] == ["May\n2019", "Jun"]
    assert months.get_xticks()[0] == pytest.approx(6.0)          # 2019-05-01 is 6 days after 04-25


@pytest.mark.parametrize("launch", [datetime.datetime(2019, 4, 19), datetime.datetime(2019, 1, 1),
                                    datetime.datetime(2023, 12, 31, 12), datetime.datetime(2049, 12, 31)])
def test_month_ticks_are_those_of_month_axis(launch):
    days = np.arange(0.0, 365.05, 0.1)
    ax = Figure().subplots()
    ax.set_xlim(days[0], days[-1])
    top = month_axis(ax, launch, days)
    ticks, labels = plots_beta_year._month_ticks(launch, days)
    np.testing.assert_array_equal(ticks, top.get_xticks())
    assert labels == [t.get_text() for t in top.get_xticklabels()]
    assert len(ticks) in (12, 13) and sum("\n" in label for label in labels) in (1, 2)


def test_extremes_kept_spacecraft_are_libertad2():
    explorer = ExtremesExplorer(draw=False)
    for eps_u, alpha_u in [(0.3, 0.5), (0.3, 0.6), (0.4, 0.6), (0.3, 0.6)]:
        kept = explorer.spacecraft(eps_u, alpha_u)
        assert explorer.spacecraft(eps_u, alpha_u) is kept
        fresh = libertad2(eps_u=eps_u, alpha_u=alpha_u)
        for name in fresh.face_names:
            assert kept.face(name).absorptivity == fresh.face(name).absorptivity
            assert kept.face(name).emissivity == fresh.face(name).emissivity
        np.testing.assert_array_equal(kept.areas, fresh.areas)


def test_extremes_numbers_do_not_depend_on_the_path():
    """A tour of the controls (kept sweeps, kept spacecraft, a grown axis) ends on the
    numbers and readout an explorer made at those values gives."""
    explorer = ExtremesExplorer()
    for finish in [o[1] for o in explorer.controls["finish"].options][1:6]:
        explorer.step(finish=finish)
    explorer.step(environment="hot")
    explorer.step(power="harvested_mean")
    explorer.step(altitude=700.0)
    explorer.step(eps_u=0.3, alpha_u=0.6)                # the harvest at 700 km, hot, kept from the finish
    explorer.step(raan=120.0)
    fresh = ExtremesExplorer(eps_u=0.3, alpha_u=0.6, environment="hot", power="harvested_mean", raan=120.0,
                             altitude=700.0, draw=False)
    for key in ("t_min_worst", "t_min_day", "t_max_worst", "t_max_day", "days_outside", "harvest_min",
                "harvest_max", "beta_abs_min", "beta_abs_max"):
        assert explorer.state[key] == fresh.state[key], key
    np.testing.assert_array_equal(explorer.state["year"].t_max, fresh.state["year"].t_max)
    assert explorer.message.value.replace(" <i>(β sweep reused)</i>", "") == \
        fresh.message.value.replace(" <i>(β sweep reused)</i>", "")


@pytest.mark.parametrize("steps", [
    [{"environment": "cold"}, {"environment": "hot"}, {"environment": "paper-corrected"}],
    [{"eps_u": 0.3}, {"alpha_u": 0.9}, {"power": "harvested"}, {"altitude": 500.0}, {"eps_u": 0.05}],
])
def test_extremes_harvest_is_the_library_s(steps):
    explorer = ExtremesExplorer(draw=False)
    for values in steps:
        explorer.step(**values)
        s = explorer.state
        sc = libertad2(eps_u=explorer.controls["eps_u"].value, alpha_u=explorer.controls["alpha_u"].value)
        grid = s["sweep"].beta
        direct = orbit_mean_harvested_power(sc, s["orbit"].radius, grid, ENVIRONMENTS[s["environment_name"]])
        mission = np.interp(np.abs(s["year"].beta), grid, direct)
        assert s["harvest_min"] == float(mission.min()) and s["harvest_max"] == float(mission.max())


def test_extremes_axis_holds_the_curves_and_settles():
    explorer = ExtremesExplorer()
    finishes = [o[1] for o in explorer.controls["finish"].options][1:]
    changes = []
    for _ in range(2):
        for finish in finishes[:12]:
            explorer.step(finish=finish)
            low, high = explorer.live.axes[0].get_ylim()
            sweep = explorer.state["sweep"]
            assert low < celsius(sweep.t_min.min()) and celsius(sweep.t_max.max()) < high
            assert explorer.live.axes[1].get_ylim() == (low, high)
            changes.append(explorer.live.last_timing["full"])
    assert not any(changes[12:])                    # the second tour: no whole draw
    assert sum(changes[:12]) <= 4


def test_steady_limits_by_hand():
    assert steady_limits(-24.0, 65.0) == (-30.0, 70.0)
    assert steady_limits(-45.0, 60.0, (-30.0, 70.0)) == (-70.0, 70.0)      # -60 needed, one unit more
    assert steady_limits(-24.0, 65.0, (-70.0, 70.0)) == (-70.0, 70.0)      # 140 <= 2 x 100: kept
    assert steady_limits(-24.0, 65.0, (-90.0, 120.0)) == (-30.0, 70.0)     # 210 > 2 x 100: the data's own
    assert steady_limits(0.0, 65.0, (-30.0, 70.0)) == (-30.0, 70.0)
