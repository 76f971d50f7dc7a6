"""The explorers' figures drawn by blitting (the static picture kept, the moving artists
drawn over it) show what a whole redraw shows, frame after frame."""

import datetime

import pytest
from frames import differ as _differ
from frames import pixels as _pixels
from frames import whole as _whole

import cubesat_thermal.widgets as w
from cubesat_thermal.plots.live import LiveFigure
from cubesat_thermal.power import HARVESTED_MEAN

#: (explorer, [(control, value), ...]): moves that keep the axes (the kept picture is
#: reused) and moves that rescale them or change a text (it is drawn again).
MOVES = {
    "OpticsExplorer": [("cell_coverage", 70.0), ("eps_u", 0.3), ("alpha_u", 0.8)],
    "InsulationExplorer": [("conductance", 0.021), ("conductance", 0.022), ("radiative_coupling", 0.004),
                           ("component_heat_capacity", 470.0), ("conductance", 5.0),
                           ("internal_power", HARVESTED_MEAN), ("component_heat_capacity", 0.0)],
    "RealSunExplorer": [("eps_u", 0.06), ("eps_u", 0.07), ("distance", False), ("eps_u", 0.5), ("distance", True),
                        ("eps_u", 0.0)],
    "BetaYearExplorer": [("inclination", 98.1), ("raan", 185.0), ("inclination", 51.6), ("altitude", 400.0),
                         ("altitude", 401.0), ("raan", 119.5), ("launch", datetime.date(2021, 1, 1)),
                         ("altitude", 0.0)],
    "OrbitSunExplorer": [("day", 10.0), ("day", 200.0), ("inclination", 51.6), ("altitude", 400.0),
                         ("altitude", -100.0)],
    "OwnCubeSatExplorer": [("alpha_u", 0.55), ("alpha_u", 0.6), ("eps_u", 0.32), ("altitude_km", 500.0),
                           ("inclination_deg", 98.0), ("size", "6U"), ("attitude", "sun"),
                           ("orbit", "Sun-synchronous"), ("ltan", 6.0), ("attitude", "tumbling"), ("alpha_u", 1.0)],
    "RayTracingExplorer": [("seed", 2019), ("seed", 2020), ("quantity", "albedo"), ("true_anomaly", 65.0),
                           ("true_anomaly", 70.0), ("n_rays", 1e5), ("face", "top"), ("face", "left"), ("seed", -1)],
    "TemperatureExplorer": [("t_initial", 321.0), ("t_initial", 322.0), ("eps_u", 0.4), ("beta", 80.0),
                            ("altitude", 900.0)],
    "FourierExplorer": [("n_modes", 4), ("n_modes", 5), ("beta", 75.0), ("altitude", 1400.0),
                        ("altitude", 1401.0), ("eps_u", 0.5), ("eps_u", 0.51)],
    "ExtremesExplorer": [("eps_u", 0.06), ("eps_u", 0.07), ("raan", 120.0), ("launch_day", 200),
                         ("power", "harvested")],
    "AlbedoExplorer": [("true_anomaly", 81.0), ("true_anomaly", 95.0), ("true_anomaly", 180.0), ("altitude", 733.0),
                       ("altitude", 1500.0), ("beta", 40.0), ("beta", 41.0), ("alpha_u", 0.3)],
    "LinearisationExplorer": [("eps_u", 0.06), ("eps_u", 0.07), ("eps_u", 0.5), ("heat_capacity", 930.0),
                              ("heat_capacity", 300.0), ("beta", 30.0), ("beta", 80.0), ("altitude", 733.0),
                              ("altitude", 1400.0)],
    "EarthIRExplorer": [("altitude_km", 740.0), ("altitude_km", 741.0), ("altitude_km", 732.0), ("eps_u", 0.3),
                        ("eps_u", 0.31), ("altitude_km", 1900.0), ("altitude_km", 200.0)],
    "OrbitExplorer": [("altitude", 733.0), ("altitude", 760.0), ("altitude", 1800.0), ("altitude", 20.0)],
    "SolarExplorer": [("alpha_u", 0.52), ("alpha_u", 0.53), ("cell_fraction", 50.0), ("beta", 3.0), ("beta", 4.0),
                      ("beta", -30.0), ("beta", 85.0), ("altitude", 733.0), ("altitude", 1400.0), ("alpha_u", 1.0)],
}


@pytest.mark.parametrize("name", sorted(MOVES))
def test_blitted_frames_match_whole_redraws(name):
    explorer = getattr(w, name)()
    live = explorer.live
    assert live._animated, "this figure names no animated artist"
    reused = 0
    for control, value in MOVES[name]:
        before = live._background
        explorer.step(**{control: value})
        reused += live._background is before
        if explorer.state is None:                      # a refused value: the message, no figure
            assert explorer.error and explorer.png is None
            continue
        blitted, whole = _pixels(explorer.png), _pixels(_whole(live))
        assert blitted.shape == whole.shape
        differ = _differ(blitted, whole)
        # Only where a moving artist crosses a static one drawn above it can the two differ.
        assert differ.mean() < 0.002, (control, value, differ.mean())
    assert reused >= 1, "no frame reused the kept static picture"


def test_static_key_sees_a_text_and_the_limits_changing():
    class Two(LiveFigure):
        def __init__(self):
            super().__init__((3.0, 2.0))
            self.line, = self.ax.plot([0, 1], [0, 1])
            self.label = self.ax.set_xlabel("one")
            self.animate(self.line)

        def update(self, y):
            self.line.set_ydata([0, y])

    live = Two()
    live.png()
    kept = live._background
    live.update(0.5)
    live.png()
    assert live._background is kept                         # only the animated line moved
    live.label.set_text("two")
    live.png()
    assert live._background is not kept                     # a text changed: drawn again
    kept = live._background
    live.ax.set_ylim(0, 3)
    live.png()
    assert live._background is not kept                     # the limits changed: drawn again
    assert not live.line.get_animated()                     # outside png nothing is animated


def test_an_artist_left_out_of_animate_is_never_stale():
    class Two(LiveFigure):
        def __init__(self):
            super().__init__((3.0, 2.0))
            self.ax.set_ylim(0, 2)
            self.moving, = self.ax.plot([0, 1], [0, 1])
            self.forgotten, = self.ax.plot([0, 1], [1, 1])
            self.band = self.ax.axvspan(0.2, 0.4)
            self.animate(self.moving)

    live = Two()
    live.png()
    kept = live._background
    live.moving.set_ydata([0, 1.5])
    live.png()
    assert live._background is kept
    live.forgotten.set_ydata([0.5, 0.5])
    live.png()
    assert live._background is not kept
    kept = live._background
    live.band.set_x(0.5)
    live.png()
    assert live._background is not kept


@pytest.mark.parametrize("name", ["OwnCubeSatExplorer", "ExtremesExplorer", "AlbedoExplorer", "InsulationExplorer",
                                  "LinearisationExplorer"])
def test_legends_and_texts_laid_over_from_kept_pixels_are_the_ones_drawn(name, monkeypatch):
    """A legend or text unchanged since the last frame is laid over from the pixels a
    Stamp kept of it: the frame is the one drawing it afresh gives, to a unit or two of
    the 8-bit colour, pixel for pixel (no shift), and the stamps are used."""
    from cubesat_thermal.plots import live as plots_live

    explorers = [getattr(w, name)(), getattr(w, name)()]
    monkeypatch.setattr(plots_live, "_stamp_key", lambda artist: None, raising=True)
    plain = explorers[1]
    monkeypatch.undo()
    stamped = explorers[0]
    used = 0
    for control, value in MOVES[name][:4] * 2:
        frames = []
        for explorer, stamps in ((stamped, True), (plain, False)):
            if not stamps:
                monkeypatch.setattr(plots_live, "_stamp_key", lambda artist: None)
            explorer.step(**{control: value})
            monkeypatch.undo()
            frames.append(_pixels(explorer.png))
        assert abs(frames[0] - frames[1]).max() <= 2, (control, value)
        used += sum(stamp._image is not None for stamp in stamped.live._stamps.values())
    assert used, "no legend or text was laid over from kept pixels"


@pytest.mark.parametrize("name", ["ExtremesExplorer", "OwnCubeSatExplorer", "EarthIRExplorer", "SolarExplorer",
                                  "TemperatureExplorer"])
def test_texts_laid_over_from_kept_pixels_are_the_ones_agg_draws(name, monkeypatch):
    """A live figure's canvas keeps the pixels of the texts it draws (tick labels,
    labels, titles, legends' texts) and lays them over again where a text is drawn
    again as it was: every frame, whole or blitted, is the one plain Agg with no kept
    pixels gives, to a unit or two of the 8-bit colour, pixel for pixel."""
    from matplotlib.backends.backend_agg import RendererAgg

    from cubesat_thermal.plots import live as plots_live

    kept, plain = getattr(w, name)(), getattr(w, name)()
    for control, value in MOVES[name][:6]:
        kept.step(**{control: value})
        with monkeypatch.context() as m:
            m.setattr(plots_live._KeptTextRenderer, "draw_text", RendererAgg.draw_text)
            m.setattr(plots_live, "_stamp_key", lambda artist: None)
            plain.step(**{control: value})
        if kept.png is None:
            assert plain.png is None
            continue
        assert abs(_pixels(kept.png) - _pixels(plain.png)).max() <= 2, (control, value)
    assert len(kept.live.figure.canvas.get_renderer()._texts) > 10
