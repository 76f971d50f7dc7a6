"""Chapter 00's explorer: sliders move the mixing rules, A_eff and T0 the way the physics says."""

import numpy as np
import pytest

import cubesat_thermal as ct
from cubesat_thermal.widgets import OpticsExplorer


@pytest.fixture
def explorer():
    return OpticsExplorer(draw=False)


def test_starts_at_the_paper_values(explorer):
    assert explorer.state["alpha_avg"] == pytest.approx(0.578, abs=5e-4)
    assert explorer.state["eps_avg"] == pytest.approx(0.557, abs=5e-4)
    assert explorer.state["a_eff"] == pytest.approx(ct.libertad2().a_eff, rel=1e-12)
    assert explorer.state["t0"] == pytest.approx(270.21, abs=0.05)
    assert "0.578" in explorer.message.value and "cm²" in explorer.message.value


def test_higher_emissivity_raises_a_eff_and_cools(explorer):
    before = dict(explorer.state)
    explorer.controls["eps_u"].value = 0.5
    after = explorer.state
    assert after["a_eff"] > before["a_eff"] and after["t0"] < before["t0"] - 10
    # Eq 2 by hand at ε_u = 0.5.
    eps_avg = ct.constants.CELL_FRACTION * 0.89 + (1 - ct.constants.CELL_FRACTION) * 0.5
    assert after["a_eff"] == pytest.approx(3 * 0.03 * eps_avg + (0.03 + 0.02) * 0.5, rel=1e-12)


def test_higher_absorptivity_warms(explorer):
    t0 = explorer.state["t0"]
    explorer.controls["alpha_u"].value = 0.8
    assert explorer.state["t0"] > t0 + 5
    assert explorer.state["alpha_avg"] > 0.578


def test_cell_coverage_moves_the_averages_toward_the_cells(explorer):
    explorer.controls["cell_coverage"].value = 100.0
    assert explorer.state["alpha_avg"] == pytest.approx(0.91 - 0.28)
    assert explorer.state["eps_avg"] == pytest.approx(0.89)
    explorer.controls["cell_coverage"].value = 0.0
    assert explorer.state["alpha_avg"] == pytest.approx(0.5) and explorer.state["eps_avg"] == pytest.approx(0.05)


def test_rejected_value_shows_the_library_message(explorer):
    explorer.controls["eps_u"].value = 0.0
    assert explorer.state is None
    assert explorer.error == "eps_u must lie in (0, 1], got 0.0"
    assert "eps_u must lie in (0, 1]" in explorer.message.value
    explorer.controls["eps_u"].value = 0.05
    assert explorer.error is None and explorer.state["t0"] == pytest.approx(270.21, abs=0.05)


def test_draws_a_figure():
    explorer = OpticsExplorer(draw=True)
    fig = explorer.live.figure
    assert len(fig.axes) == 1 and np.allclose(fig.axes[0].get_ylim(), (0, 1))


def test_the_orbit_moves_t0_as_the_library_says(explorer):
    """β and altitude change T0 (Eq 28) exactly as mean_temperature does on that orbit;
    past ξ the eclipse is gone and the satellite is warmer."""
    t0 = explorer.state["t0"]
    explorer.controls["beta"].value = 70.0                   # past ξ: no eclipse
    warm = explorer.state["t0"]
    assert warm == pytest.approx(ct.mean_temperature(ct.libertad2(), ct.units.radius_from_altitude_km(732.0),
                                                     np.radians(70.0)), rel=1e-12)
    assert warm > t0 + 10 and "β = 70°" in explorer.message.value
    explorer.controls["beta"].value = 0.0
    explorer.controls["altitude"].value = 1500.0
    assert explorer.state["t0"] == pytest.approx(ct.mean_temperature(ct.libertad2(), 6378e3 + 1500e3, 0.0),
                                                 rel=1e-9)
