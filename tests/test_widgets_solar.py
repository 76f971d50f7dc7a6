"""The chapter 02 explorer (SolarExplorer): its numbers are the library's and the
physics of Eqs 5–7 — Q_S proportional to α on the bare faces, Eq 7 on the cell faces,
no eclipse and a constant Q_S at β = 90° — and a rejected α_u shows the library's
message. Also the chapter's figure functions, which must run and label their axes."""

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pytest  # noqa: E402

import cubesat_thermal as ct  # noqa: E402
from cubesat_thermal import constants as k  # noqa: E402
from cubesat_thermal import plots  # noqa: E402
from cubesat_thermal.widgets import SolarExplorer  # noqa: E402

R = k.ORBIT_RADIUS
BARE = [0, 1, 5]        # front, bottom, rear: α_i = α_u
CELLS = [2, 3, 4]       # left, top, right: α_i = α_avg (Eq 7)
A_SIDE, A_END = k.SHORT_SIDE * k.LONG_SIDE, k.SHORT_SIDE**2


@pytest.fixture
def explorer():
    return SolarExplorer(draw=False)


def hand_mean_beta0(alpha_u, alpha_avg):
    """Orbit mean of Q_S at β = 0 from the face table: top ∫cos over ±90°, front and rear
    ∫|sin| over their lit arcs, bottom the two slivers between 90° and the shadow."""
    xi = np.arcsin(k.EARTH_RADIUS / R)
    return k.SOLAR_CONSTANT / np.pi * (alpha_avg * A_SIDE + alpha_u * A_END * (1 + np.cos(xi))
                                       + alpha_u * A_SIDE * (1 - np.sin(xi)))


def test_paper_case_numbers(explorer):
    s = explorer.state
    assert s["alpha_avg"] == pytest.approx(0.578, abs=5e-4)
    top = np.searchsorted(s["true_anomaly"], 0.0)
    assert s["total"][top] == pytest.approx(s["alpha_avg"] * A_SIDE * 1367.0, rel=1e-12)   # 23.7 W
    assert s["total"][top] == pytest.approx(23.72, abs=0.01)
    assert s["mean"] == pytest.approx(hand_mean_beta0(0.5, s["alpha_avg"]), abs=0.01)
    # Maximum of α_avg A_s I_s cos ν + α_u A_e I_s sin ν: at tan ν = α_u A_e / (α_avg A_s).
    a, b = s["alpha_avg"] * A_SIDE * 1367.0, 0.5 * A_END * 1367.0
    assert s["max"] == pytest.approx(np.hypot(a, b), abs=1e-3)
    assert np.degrees(s["nu_max"]) % 180 == pytest.approx(np.degrees(np.arctan2(b, a)), abs=0.5)
    xi = ct.CircularOrbit(R).eclipse_half_angle
    np.testing.assert_allclose(s["eclipse"], [np.pi - xi, np.pi + xi], atol=np.radians(0.01))
    assert s["eclipse_duration"] == pytest.approx(2 * xi / ct.CircularOrbit(R).mean_motion, abs=1.0)


def test_values_equal_the_library(explorer):
    for alpha_u, cover, beta in [(0.5, 100 * k.CELL_FRACTION, 0.0), (0.8, 30.0, 40.0), (0.2, 90.0, -70.0)]:
        explorer.controls["alpha_u"].value = alpha_u
        explorer.controls["cell_fraction"].value = cover
        explorer.controls["beta"].value = beta
        sc = ct.libertad2(alpha_u=alpha_u, cell_fraction=cover / 100)
        direct = ct.heat_loads(sc, R, np.radians(beta), explorer.true_anomaly)
        np.testing.assert_allclose(explorer.state["solar"], direct.solar, rtol=1e-12, atol=1e-12)
        assert explorer.state["alpha_avg"] == pytest.approx(ct.average_absorptivity(cover / 100, alpha_u))
        assert explorer.state["mean"] == pytest.approx(direct.solar.sum(1)[:-1].mean())


def test_raising_alpha_u_raises_bare_faces_in_proportion(explorer):
    explorer.controls["beta"].value = 20.0
    before = explorer.state["solar"].copy()
    alpha_avg_before = explorer.state["alpha_avg"]
    explorer.controls["alpha_u"].value = 0.9
    after = explorer.state["solar"]
    np.testing.assert_allclose(after[:, BARE], before[:, BARE] * 0.9 / 0.5, rtol=1e-12)
    assert after[:, BARE].sum() > before[:, BARE].sum() > 0
    # Cell faces: only the uncovered (1 − f_c) share follows α_u (Eq 7).
    expected = alpha_avg_before + (1 - k.CELL_FRACTION) * (0.9 - 0.5)
    assert explorer.state["alpha_avg"] == pytest.approx(expected, rel=1e-12)
    np.testing.assert_allclose(after[:, CELLS], before[:, CELLS] * expected / alpha_avg_before, rtol=1e-12)


def test_full_cell_cover_makes_cell_faces_ignore_alpha_u(explorer):
    explorer.controls["cell_fraction"].value = 100.0
    first = explorer.state["solar"][:, CELLS].copy()
    assert explorer.state["alpha_avg"] == pytest.approx(k.CELL_ABSORPTIVITY - k.CELL_EFFICIENCY)
    explorer.controls["alpha_u"].value = 0.1
    np.testing.assert_allclose(explorer.state["solar"][:, CELLS], first, rtol=1e-12)


def test_beta_90_no_eclipse_and_constant_left_face(explorer):
    explorer.controls["beta"].value = 90.0
    s = explorer.state
    assert s["eclipse"] is None and s["eclipse_duration"] == 0.0
    assert np.ptp(s["total"]) < 1e-9
    assert s["total"][0] == pytest.approx(s["alpha_avg"] * A_SIDE * 1367.0, rel=1e-9)
    assert s["solar"][:, 2].min() == pytest.approx(s["total"][0], rel=1e-9)   # all on the left face


@pytest.mark.parametrize("beta_deg", [0.0, 30.0, 45.0, 60.0, -50.0])
def test_eclipse_shrinks_with_beta_as_the_hand_formula(explorer, beta_deg):
    explorer.controls["beta"].value = beta_deg
    xi = ct.CircularOrbit(R).eclipse_half_angle
    half = np.arccos(np.cos(xi) / np.cos(np.radians(beta_deg)))     # cos β cos ν = −cos ξ
    expected = 2 * half / ct.CircularOrbit(R).mean_motion
    assert explorer.state["eclipse_duration"] == pytest.approx(expected, abs=1.0)     # 1 s
    np.testing.assert_allclose(explorer.state["eclipse"], [np.pi - half, np.pi + half], atol=np.radians(0.01))


def test_eclipse_vanishes_above_xi(explorer):
    xi_deg = np.degrees(ct.CircularOrbit(R).eclipse_half_angle)
    explorer.controls["beta"].value = np.floor(xi_deg)            # 63°: a short eclipse
    assert 0 < explorer.state["eclipse_duration"] < 10 * 60
    explorer.controls["beta"].value = np.ceil(xi_deg)             # 64°: none
    assert explorer.state["eclipse"] is None
    assert explorer.state["total"].min() > 0


def test_rejected_alpha_u_shows_the_library_message(explorer):
    with pytest.raises(ValueError) as caught:
        ct.libertad2(alpha_u=0.0)
    explorer.controls["alpha_u"].value = 0.0
    assert explorer.state is None
    assert explorer.error == str(caught.value)
    assert "alpha_u" in explorer.error
    assert "alpha_u" in explorer.message.value and "Not a valid choice" in explorer.message.value
    explorer.controls["alpha_u"].value = 0.5
    assert explorer.error is None and explorer.state["mean"] > 0


def test_geometry_is_reused_for_the_optics_sliders(explorer):
    explorer.controls["beta"].value = 10.0
    cached = explorer.geometry(np.radians(10.0))
    explorer.controls["alpha_u"].value = 0.3
    explorer.controls["cell_fraction"].value = 20.0
    assert explorer.geometry(np.radians(10.0)) is cached


def test_draw_runs_and_readout_has_the_numbers():
    explorer = SolarExplorer(draw=True)
    fig = explorer.live.figure
    ax = fig.axes[0]
    assert ax.get_xlabel().startswith("true anomaly") and "(W)" in ax.get_ylabel()
    plt.close(fig)
    text = explorer.message.value
    assert f"{explorer.state['mean']:.2f} W" in text and "eclipse 35.2 min" in text
    explorer.controls["beta"].value = 80.0
    assert "no eclipse" in explorer.message.value


def test_figures_draw_with_labelled_axes():
    nu = np.radians(np.arange(0.0, 360.5, 1.0))
    loads = ct.heat_loads(ct.libertad2(), R, 0.0, nu)
    for fig in (plots.solar_faces_figure(loads, R, 0.0),
                plots.solar_beta_figure({b: ct.heat_loads(ct.libertad2(), R, b, nu) for b in (0.0, 1.0)}, R)):
        for ax in fig.axes:
            assert "(W)" in ax.get_ylabel()
        assert fig.axes[-1].get_xlabel().startswith("true anomaly")
        plt.close(fig)
    arc = np.degrees(ct.orbit.eclipse_arc(R, 0.0))
    xi = np.degrees(ct.CircularOrbit(R).eclipse_half_angle)
    assert arc == pytest.approx((180 - xi, 180 + xi), abs=0.01)
    with pytest.raises(ValueError, match="panels"):
        plots.solar_faces_figure(loads, R, 0.0, panels=("nope",))


def test_the_eclipse_swatch_comes_back_with_the_eclipse():
    # Past ξ the band and its legend entry go; back below ξ the entry's swatch must show.
    explorer = SolarExplorer()
    explorer.controls["beta"].value = 70.0
    assert not explorer.live.band.get_visible()
    explorer.controls["beta"].value = 0.0
    legend = explorer.live.ax.get_legend()
    entry = legend.get_texts()[0].get_text(), legend.legend_handles[0]
    assert entry[0] == "eclipse" and entry[1].get_visible()


def test_the_no_sun_note_keeps_to_three_faces_a_line():
    explorer = SolarExplorer()
    explorer.controls["beta"].value = 90.0
    note = explorer.live.note.get_label()
    assert note.startswith("no direct sun:\n") and all(line.count(",") <= 3 for line in note.splitlines())
    assert note.count(",") == 4                       # five faces dark at β = 90°: the left one lit


def test_a_one_kilometre_altitude_step_shows_in_the_readout():
    """The altitude slider moves by 1 km, which shifts the eclipse band by less than a
    pixel: the readout gives the period and the eclipse in seconds to the tenth, so the
    step shows (P = 2π √(R³/μ) grows by dP/dR = 3P / 2R, about 1.3 s per km at 732 km)."""
    from cubesat_thermal.widgets.solar import SolarExplorer

    explorer = SolarExplorer(draw=False)
    before = explorer.message.value
    period = explorer.state["period"]
    explorer.step(altitude=explorer.controls["altitude"].value + 1.0)
    assert explorer.message.value != before
    radius = explorer.state["radius"] - 0.5e3                       # halfway through the step
    assert explorer.state["period"] - period == pytest.approx(1.5 * period / radius * 1e3, rel=1e-3)
    assert f"({explorer.state['period']:.1f} s" in explorer.message.value
