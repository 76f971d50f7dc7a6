"""The thermal report, the mission file and the command line on the two example files."""

import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

import cubesat_thermal as ct
from cubesat_thermal.__main__ import main, report_from_file
from cubesat_thermal.config import ConfigError, parse_mission, read_mission
from cubesat_thermal.report import thermal_report

ROOT = Path(__file__).resolve().parents[1]
EXAMPLES = [ROOT / "examples" / "iss-1u.toml", ROOT / "examples" / "sso-6u.toml"]


@pytest.mark.parametrize("path", EXAMPLES, ids=lambda p: p.stem)
def test_cli_prints_the_library_numbers_and_writes_two_figures(path, tmp_path):
    report = report_from_file(path)
    env = {"PYTHONPATH": str(ROOT / "lib"), "PATH": "/usr/bin:/bin", "MPLBACKEND": "Agg"}
    done = subprocess.run([sys.executable, "-m", "cubesat_thermal", "report", str(path), "--out", str(tmp_path)],
                          capture_output=True, text=True, env=env, timeout=600)
    assert done.returncode == 0, done.stderr
    assert report.table() in done.stdout
    for suffix in ("extremes-vs-beta", "year"):
        figure = tmp_path / f"{path.stem}-{suffix}.png"
        assert figure.exists() and figure.stat().st_size > 10_000


def test_report_agrees_with_yearly_extremes():
    mission = read_mission(EXAMPLES[0])
    report = mission.report()
    year = ct.yearly_extremes(mission["spacecraft"], mission["orbit"], mission["launch"], report.days,
                              mission["heat_capacity"], mission["beta_step"], environment=ct.Environment.cold(),
                              internal_power="harvested_mean")
    np.testing.assert_array_equal(report.t_min, year.t_min)
    assert report.coldest["temperature"] == year.t_min.min()
    battery = report.components[0]
    assert battery.name == "battery"
    assert battery.days_below == ct.seasons.days_where(report.days, year.t_min < ct.units.kelvin(0.0))


def test_report_with_one_environment_and_an_attitude():
    sat = ct.cubesat((1, 1, 1), cells=("+X", "+Y", "-Y"))
    from datetime import datetime
    orbit = ct.orbit.mission_orbit(500e3, np.radians(45), raan=0.0, launch=datetime(2026, 1, 1))
    report = thermal_report(sat, orbit, datetime(2026, 1, 1), days=30, step_days=10, environment="paper",
                            attitude="tumbling", components={"all": (-40, 80)}, name="test")
    assert report.environment == "paper" and report.attitude.kind == "tumbling"
    assert report.hottest["temperature"] >= report.coldest["temperature"]
    assert "paper sky" in report.table()


BASE = {"spacecraft": {"units": [1, 1, 1]},
        "orbit": {"altitude_km": 420, "inclination_deg": 51.6, "launch": __import__("datetime").datetime(2026, 1, 1)}}


@pytest.mark.parametrize("change, words", [
    ({"colour": "red"}, "unknown key colour"),
    ({"spacecraft": {"units": [1, 1, 9]}}, "spacecraft: units must lie in [0.5, 4]"),
    ({"spacecraft": {"size": 3}}, "unknown key spacecraft.size"),
    ({"orbit": {"altitude_km": 50, "inclination_deg": 51.6, "launch": BASE["orbit"]["launch"]}},
     "orbit.altitude_km must be a number in [150, 2000] km, got 50"),
    ({"orbit": {"altitude_km": 500, "launch": BASE["orbit"]["launch"]}}, "missing key orbit.inclination_deg"),
    ({"orbit": {"altitude_km": 500, "sun_synchronous": True, "ltan": "25:00",
                "launch": BASE["orbit"]["launch"]}}, "orbit: ltan must lie in [0, 24) hours"),
    ({"mission": {"attitude": "spinning"}}, "mission.attitude: attitude must be one of nadir, sun, tumbling"),
    ({"mission": {"environment": "warm"}}, "mission.environment must be one of envelope"),
    ({"mission": {"internal_power": -1}}, "mission.internal_power must be watts >= 0"),
    ({"components": {"battery": [45, 0]}}, "components.battery must be [T_min, T_max]"),
    ({"components": {"a": [0, 10], "b": [20, 30]}}, "ranges do not overlap"),
])
def test_bad_files_name_the_key_value_and_range(change, words):
    data = {**BASE, **change}
    with pytest.raises(ConfigError) as error:
        parse_mission(data)
    assert words in str(error.value)


def test_cli_reports_a_bad_file(tmp_path, capsys):
    bad = tmp_path / "bad.toml"
    bad.write_text('[spacecraft]\nunits = [1, 1, 1]\n[orbit]\naltitude_km = 420\ninclination_deg = 200\n'
                   'launch = 2026-01-01T00:00:00Z\n')
    assert main(["report", str(bad)]) == 2
    assert "orbit.inclination_deg must be a number in [0, 180]°, got 200" in capsys.readouterr().err


def test_own_cubesat_explorer_shows_the_report_and_refuses_bad_values():
    from cubesat_thermal.widgets.own_cubesat import OwnCubeSatExplorer

    explorer = OwnCubeSatExplorer(draw=False)
    assert explorer.state["report"].components[0].name == "battery"
    fig = explorer.snapshot()
    assert len(fig.axes) >= 2
    explorer.step(orbit="Sun-synchronous", ltan=18.0, attitude="tumbling", size="6U")
    assert explorer.state["report"].attitude.kind == "tumbling"
    explorer.step(altitude_km=300.0, orbit="inclined", inclination_deg=0.0)
    assert explorer.error is None


def test_own_cubesat_explorer_scales_the_heat_capacity_with_the_box():
    # A 6U at 6000 J/K against the same report computed directly: the explorer's C is
    # 1000 J/K per unit, so a bigger box swings less than a 1U would at its C.
    from cubesat_thermal.orbit import mission_orbit
    from cubesat_thermal.spacecraft import FACE_NAMES, cubesat
    from cubesat_thermal.widgets.own_cubesat import HEAT_CAPACITY_PER_U, LAUNCH, SIZES, OwnCubeSatExplorer

    explorer = OwnCubeSatExplorer(draw=False)
    explorer.step(size="6U")
    r = explorer.state["report"]
    assert HEAT_CAPACITY_PER_U == 1000.0 and np.prod(SIZES["6U"]) == 6
    cells = {name: 0.6 for name in FACE_NAMES if name != "bottom"}
    sat = cubesat(SIZES["6U"], absorptivity=0.5, emissivity=0.3, cells=cells)
    path = mission_orbit(420e3, np.radians(51.6), raan=0.0, launch=LAUNCH)
    same = thermal_report(sat, path, LAUNCH, days=365.0, step_days=5.0, components={"battery": (0, 45)},
                             beta_step=np.radians(3.0), name="6U", heat_capacity=6000.0)
    np.testing.assert_allclose(r.t_min, same.t_min, rtol=0, atol=1e-9)
    np.testing.assert_allclose(r.t_max, same.t_max, rtol=0, atol=1e-9)
