"""Every explorer: each control at its minimum and maximum shows either a state or the
library's message (never a traceback), then back to its start restores the state; a
slider step changes the figure's artists in place, on one figure per explorer that
pyplot never holds."""

import base64
import html
import warnings

import matplotlib

matplotlib.use("Agg")

import ipywidgets as widgets  # noqa: E402
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pytest  # noqa: E402
from frames import pixels  # noqa: E402

import cubesat_thermal.widgets as w  # noqa: E402

EXPLORERS = ["OpticsExplorer", "OrbitExplorer", "SolarExplorer", "EarthIRExplorer", "AlbedoExplorer",
             "TemperatureExplorer", "LinearisationExplorer", "FourierExplorer", "OrbitSunExplorer",
             "BetaYearExplorer", "ExtremesExplorer", "RayTracingExplorer", "InsulationExplorer", "RealSunExplorer"]

#: Controls that reach their extremes only at a cost the test suite should not pay.
SKIP = {("RayTracingExplorer", "n_rays")}

#: Settings under which the first slider changes the figure (ν matters for albedo only).
PREPARE = {"RayTracingExplorer": {"quantity": "albedo"}}


def _extremes(control):
    if isinstance(control, (widgets.FloatSlider, widgets.IntSlider)):
        return [control.min, control.max]
    if isinstance(control, widgets.FloatLogSlider):
        return [control.base ** control.min, control.base ** control.max]
    if isinstance(control, (widgets.Dropdown, widgets.ToggleButtons)):
        return [control.options[0][1] if isinstance(control.options[0], tuple) else control.options[0],
                control.options[-1][1] if isinstance(control.options[-1], tuple) else control.options[-1]]
    if isinstance(control, widgets.Checkbox):
        return [False, True]
    return []


@pytest.mark.parametrize("name", EXPLORERS)
def test_every_control_at_its_extremes_then_back(name):
    explorer = getattr(w, name)(draw=False)
    start = {key: control.value for key, control in explorer.controls.items()}   # the finish menu too
    for key, control in explorer.controls.items():
        if (name, key) in SKIP:
            continue
        for value in _extremes(control):
            explorer.controls[key].value = value
            assert (explorer.state is None) != (explorer.error is None)
            if explorer.error is not None:
                assert "Not a valid choice" in explorer.message.value
                assert "Traceback" not in explorer.message.value
        explorer.controls[key].value = start[key]
        assert explorer.error is None, (key, explorer.error)


def _first_slider(explorer):
    for key, control in explorer.controls.items():
        if isinstance(control, (widgets.FloatSlider, widgets.IntSlider)):
            return key, control
    raise AssertionError("no slider")


def _artist_data(figure):
    data = []
    for ax in figure.axes:
        for line in ax.lines:
            data.append(np.asarray(line.get_ydata(), dtype=float).tobytes()
                        + np.asarray(line.get_xdata(), dtype=float).tobytes())
        data.extend(text.get_text() for text in ax.texts)
        data.append(ax.get_title())
        data.extend(tuple(np.round(p.get_height(), 12) for p in ax.patches if hasattr(p, "get_height")))
    return data


@pytest.mark.parametrize("name", EXPLORERS)
def test_a_step_updates_one_figure_in_place(name):
    before = len(plt.get_fignums())
    explorer = getattr(w, name)(draw=True)
    explorer.step(**PREPARE.get(name, {}))
    live, figure = explorer.live, explorer.live.figure
    assert explorer.png[:4] == b"\x89PNG" and len(explorer.output.outputs) == 1
    first = explorer.png
    key, control = _first_slider(explorer)
    artists = _artist_data(figure)
    for value in (control.min + 0.37 * (control.max - control.min), control.value):
        value = type(control.value)(round(value / control.step) * control.step)
        explorer.step(**{key: value})
        assert explorer.error is None
        assert explorer.live is live and explorer.live.figure is figure
        assert len(plt.get_fignums()) == before                 # no pyplot figure, no leak
    explorer.step(**{key: type(control.value)(round((control.min + 0.37 * (control.max - control.min))
                                                    / control.step) * control.step)})
    assert _artist_data(figure) != artists
    assert explorer.png != first
    data = explorer.output.outputs[0]["data"]
    assert set(data) == {"image/png", "text/plain"} and isinstance(data["image/png"], str)


def test_step_sets_several_controls_and_refreshes_once(monkeypatch):
    explorer = w.TemperatureExplorer(draw=False)
    calls = []
    original = explorer.compute
    monkeypatch.setattr(explorer, "compute", lambda **v: calls.append(v) or original(**v))
    state = explorer.step(beta=70.0, altitude=1000.0)
    assert len(calls) == 1 and state["eclipse"] is None
    assert explorer.controls["beta"].value == 70.0


def test_each_refresh_notes_its_parts_in_timings():
    """A drawn step notes its compute, draw and encode (ms, each a real share of the step's
    wall time); a refused value notes its compute alone."""
    import time

    from cubesat_thermal.widgets.base import TIMINGS

    explorer = w.TemperatureExplorer()
    start = time.perf_counter()
    explorer.step(beta=30.0)
    wall = (time.perf_counter() - start) * 1e3
    record = TIMINGS[-1]
    assert record["explorer"] == "TemperatureExplorer" and record["full"] in (True, False) and record["finished"]
    parts = [record["compute"], record["draw"], record["encode"]]
    assert all(part > 0.0 for part in parts) and sum(parts) <= wall
    explorer.step(heat_capacity=0.0)
    refused = TIMINGS[-1]
    assert refused["seq"] == record["seq"] + 1
    assert refused["compute"] > 0.0 and refused["draw"] is None and refused["encode"] is None
    assert refused["finished"]


def test_fourier_beta_reaches_90_and_says_no_eclipse():
    explorer = w.FourierExplorer(draw=False)
    assert explorer.controls["beta"].max == 90.0
    explorer.step(beta=90.0, n_modes=10)
    assert explorer.state["eclipse"] is None and "no eclipse" in explorer.message.value
    no_eclipse = explorer.state["heat_error"]
    explorer.step(beta=0.0)
    assert "eclipse from ν" in explorer.message.value
    assert no_eclipse < 0.2 * explorer.state["heat_error"]       # the jumps gone, the high modes die out


@pytest.mark.parametrize("name, control", [("TemperatureExplorer", "beta"), ("TemperatureExplorer", "altitude"),
                                           ("LinearisationExplorer", "beta"), ("LinearisationExplorer", "altitude"),
                                           ("FourierExplorer", "altitude"), ("SolarExplorer", "altitude"),
                                           ("AlbedoExplorer", "alpha_u")])
def test_new_orbit_controls_change_the_result(name, control):
    explorer = getattr(w, name)(draw=False)
    before = explorer.message.value
    c = explorer.controls[control]
    explorer.controls[control].value = c.min + 0.8 * (c.max - c.min)
    assert explorer.error is None and explorer.message.value != before


@pytest.mark.parametrize("name", ["OpticsExplorer", "SolarExplorer", "FourierExplorer", "BetaYearExplorer"])
def test_snapshot_draws_the_static_view_without_a_live_widget(name):
    explorer = getattr(w, name)(draw=False)
    assert explorer.live is None
    figure = explorer.snapshot()
    assert figure is explorer.live.figure and len(figure.axes) >= 1
    assert getattr(figure, "number", None) not in plt.get_fignums()


def test_snapshot_of_a_refused_state_raises_the_library_message():
    explorer = w.TemperatureExplorer(draw=False)
    explorer.controls["heat_capacity"].value = 0.0
    with pytest.raises(ValueError, match="heat_capacity"):
        explorer.snapshot()


def _shows_a_figure_or_the_message(explorer):
    """The explorer after a change: a valid state drawn into a fresh PNG in its output
    area with its readout, or no state and the library's ValueError message, escaped, as
    the whole readout; never both, never a traceback."""
    assert (explorer.state is None) != (explorer.error is None)
    assert "Traceback" not in explorer.message.value
    if explorer.state is None:
        with pytest.raises(ValueError) as refused:
            explorer.compute(**explorer.values())
        assert explorer.error == str(refused.value) and explorer.error
        assert explorer.message.value == ('<span style="color:#b00020"><b>Not a valid choice:</b> '
                                          f"{html.escape(explorer.error)}</span>")
        assert explorer.output.outputs == () and explorer.png is None     # no stale figure under it
    else:
        assert "Not a valid choice" not in explorer.message.value
        assert explorer.message.value == explorer.readout(explorer.state) + explorer.finish_note()
        assert explorer.png[:4] == b"\x89PNG"
        # drawn again, the same picture: to a unit or two of the 8-bit colour, as the
        # texts and legends drawn afresh the first time are laid over from kept pixels later
        assert np.abs(pixels(explorer.png) - pixels(explorer.render_png())).max() <= 2
        data = explorer.output.outputs[-1]["data"]
        assert base64.b64decode(data["image/png"]) == explorer.png


@pytest.mark.parametrize("name", EXPLORERS)
def test_every_control_at_its_extremes_draws_or_shows_the_message(name):
    """As above with the figure drawn: each control alone at each extreme (the one
    before back at its start in the same step), then all of them at their minima
    together and at their maxima together."""
    explorer = getattr(w, name)(draw=True)
    start = {key: control.value for key, control in explorer.controls.items()}   # the finish menu too
    corners, restore = [{}, {}], {}
    with warnings.catch_warnings():
        warnings.simplefilter("error")                  # no overflow or NaN drawn in silence
        for key, control in explorer.controls.items():
            if (name, key) in SKIP:
                continue
            for corner, value in zip(corners, _extremes(control)):
                corner[key] = value
                explorer.step(**restore, **{key: value})
                restore = {}
                _shows_a_figure_or_the_message(explorer)
            restore = {key: start[key]}
        for corner in corners:
            explorer.step(**corner)
            _shows_a_figure_or_the_message(explorer)
        explorer.step(**start)
        _shows_a_figure_or_the_message(explorer)
        assert explorer.error is None, explorer.error
