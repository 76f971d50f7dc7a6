"""Chapter 11's explorers say and draw what is true: the rays that hit the Earth counted
geometrically, lit or not; one single node (of the two nodes' total heat capacity) in
every panel of the insulation explorer; the real-Sun legend clear of the warmest day."""

import numpy as np
import pytest
from test_live_figure import _differ, _pixels, _whole

import cubesat_thermal as ct
import cubesat_thermal.widgets as w
from cubesat_thermal import constants as k
from cubesat_thermal.plots.beyond import RayTracingLive
from cubesat_thermal.raytrace import ray_scores

R = k.ORBIT_RADIUS
BOTTOM = np.array([0.0, 0.0, -1.0])


# ------------------------------------------------------------------ ray tracing

@pytest.mark.parametrize("face, nu", [("bottom", 180.0), ("bottom", 150.0), ("left", 180.0)])
def test_a_face_that_sees_only_the_night_side_is_said_to(face, nu):
    e = w.RayTracingExplorer(face=face, quantity="albedo", true_anomaly=nu, n_rays=1000)
    s = e.state
    assert s["exact"] == 0.0 and s["estimate"] == 0.0
    assert s["hits"] > 0 and s["lit_hits"] == 0
    assert f"{s['hits']:,} hit the Earth (0 on sunlit ground)" in e.readout(s)
    note = e.live.note
    assert note.get_visible()
    assert note.get_text() == RayTracingLive.NOTE_UNLIT
    assert "unlit" in note.get_text() and "misses" not in note.get_text()
    left = e.live.axes[0]
    assert not left.xaxis.get_visible() and not left.yaxis.get_visible()      # no meaningless 0 … 1 ticks


def test_hits_are_geometric_in_albedo_too():
    e = w.RayTracingExplorer(face="bottom", quantity="albedo", true_anomaly=90.0, n_rays=10_000, seed=2018,
                             draw=False)
    s = e.state
    geometric = int(np.count_nonzero(ray_scores(BOTTOM, R, 10_000, seed=2018)))
    sun = ct.sun_direction_local(0.0, [np.pi / 2])[0]
    lit = int(np.count_nonzero(ray_scores(BOTTOM, R, 10_000, seed=2018, sun=sun)))
    assert s["hits"] == geometric and s["lit_hits"] == lit
    assert 0 < lit < geometric                          # half the ground seen is lit at ν = 90°
    assert f"{geometric:,} hit the Earth ({lit:,} on sunlit ground)" in e.readout(s)
    e.controls["quantity"].value = "infrared"
    assert e.state["hits"] == geometric                 # the same rays hit, whatever they score


def test_a_face_that_sees_no_earth_misses_and_the_axes_come_back():
    e = w.RayTracingExplorer(face="top", quantity="albedo", true_anomaly=90.0, n_rays=1000)
    assert e.state["hits"] == 0
    assert e.live.note.get_visible() and e.live.note.get_text() == RayTracingLive.NOTE_MISSES
    e.controls["face"].value = "bottom"
    left = e.live.axes[0]
    assert not e.live.note.get_visible()
    assert left.xaxis.get_visible() and left.yaxis.get_visible() and left.get_xscale() == "log"
    e.controls["true_anomaly"].value = 180.0
    assert e.live.note.get_visible() and e.live.note.get_text() == RayTracingLive.NOTE_UNLIT


# ------------------------------------------------------------------ insulation

def test_one_single_node_in_the_orbit_and_year_panels():
    e = w.InsulationExplorer(draw=False)
    e.controls["component_heat_capacity"].value = 10.0
    s = e.state
    assert s["single_heat_capacity"] == pytest.approx(460.8 + 10.0, abs=1e-12)
    orbit_single = ct.periodic_temperature(ct.libertad2(), R, 0.0, 470.8)
    assert s["single"].t_min == pytest.approx(orbit_single.t_min, abs=1e-9)
    # The year's sweep (over the β the mission visits) is of the same single node.
    sweep = s["single_year"].sweep
    at = ct.periodic_temperature(ct.libertad2(), R, sweep.beta[0], 470.8)
    assert sweep.beta[0] == pytest.approx(np.radians(18.5), abs=np.radians(0.5))
    assert sweep.t_min[0] == pytest.approx(at.t_min, abs=1e-6)
    assert sweep.t_max[0] == pytest.approx(at.t_max, abs=1e-6)
    assert e.single_year is s["single_year"]


# ------------------------------------------------------------------ the real Sun

@pytest.mark.parametrize("eps_u", [0.05, 0.5, 1.0])
def test_real_sun_legend_is_clear_of_the_warmest_day(eps_u):
    e = w.RealSunExplorer(eps_u=eps_u)
    s = e.state
    live = e.live
    live.png()
    box = live.ax.get_legend().get_window_extent(live.figure.canvas.get_renderer())
    for curve in (s["real"], s["constant"]):
        day = int(np.argmax(curve.t_max))
        point = live.ax.transData.transform((curve.days[day], curve.t_max[day] - k.ZERO_CELSIUS))
        assert not box.contains(*point), (eps_u, box, point)
    # and clear of every point of the curves drawn
    for line in (live.constant_max, live.constant_min, live.real_max, live.real_min):
        xy = live.ax.transData.transform(line.get_xydata())
        inside = ((xy[:, 0] >= box.x0) & (xy[:, 0] <= box.x1) & (xy[:, 1] >= box.y0) & (xy[:, 1] <= box.y1))
        assert not inside.any(), (eps_u, line.get_label())


# ------------------------------------------------------------------ blitted frames of these states

@pytest.mark.parametrize("explorer, moves", [
    (lambda: w.RayTracingExplorer(quantity="albedo", true_anomaly=90.0, n_rays=1000),
     [("true_anomaly", 180.0), ("face", "left"), ("face", "top"), ("true_anomaly", 90.0), ("face", "bottom")]),
    (lambda: w.RealSunExplorer(eps_u=0.01), [("eps_u", 0.05), ("eps_u", 0.5), ("distance", False), ("eps_u", 0.01),
                                            ("distance", True)]),
    (lambda: w.InsulationExplorer(), [("component_heat_capacity", 10.0), ("internal_power", ct.HARVESTED_MEAN)]),
], ids=["ray-tracing", "real-sun", "insulation"])
def test_blitted_frames_of_the_new_states_match_whole_redraws(explorer, moves):
    e = explorer()
    for control, value in moves:
        e.step(**{control: value})
        blitted, whole = _pixels(e.png), _pixels(_whole(e.live))
        assert _differ(blitted, whole).mean() < 0.002, (control, value)
