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
    # the ISS orbit (51.6°) is in the medium band; the node's τ picks the column
    orbit = mission["orbit"]
    tau = ct.time_constant(mission["spacecraft"], orbit.radius, 0.0, mission["heat_capacity"],
                           internal_power="harvested_mean")
    assert report.sky["band"] == "medium" and report.sky["time_constant"] == tau
    assert report.sky["averaging_time"] == max(t for t in ct.environment.AVERAGING_TIMES if t <= tau)
    cases = ct.environment.design_environments(orbit.inclination, report.sky["averaging_time"])
    years = {name: ct.yearly_extremes(mission["spacecraft"], orbit, mission["launch"], report.days,
                                      mission["heat_capacity"], mission["beta_step"], environment=env,
                                      internal_power=mission["internal_power"])
             for name, env in cases.items()}
    t_min = np.min([years[n].t_min for n in cases if n.startswith("cold")], axis=0)
    t_max = np.max([years[n].t_max for n in cases if n.startswith("hot")], axis=0)
    np.testing.assert_array_equal(report.t_min, t_min)
    np.testing.assert_array_equal(report.t_max, t_max)
    assert report.coldest["temperature"] == t_min.min()
    assert years[report.sky["cold_case"]].t_min.min() == t_min.min()
    assert years[report.sky["hot_case"]].t_max.max() == t_max.max()
    year = years[report.sky["cold_case"]]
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


BASE = {"spacecraft": {"units": [1, 1, 1], "finish": "Polished aluminium"},
        "orbit": {"altitude_km": 420, "inclination_deg": 51.6, "launch": __import__("datetime").datetime(2026, 1, 1)}}


@pytest.mark.parametrize("change, words", [
    ({"colour": "red"}, "unknown key colour"),
    ({"spacecraft": {"units": [1, 1, 9], "finish": "Gold"}}, "spacecraft.units: units must lie in [0.5, 4]"),
    ({"spacecraft": {"size": 3}}, "unknown key spacecraft.size"),
    ({"orbit": {"altitude_km": 50, "inclination_deg": 51.6, "launch": BASE["orbit"]["launch"]}},
     "orbit.altitude_km must be a number in [150, 2000] km, got 50"),
    ({"orbit": {"altitude_km": 500, "launch": BASE["orbit"]["launch"]}}, "missing key orbit.inclination_deg"),
    ({"orbit": {"altitude_km": 500, "sun_synchronous": True, "ltan": "25:00",
                "launch": BASE["orbit"]["launch"]}}, "orbit.ltan: ltan must lie in [0, 24) hours"),
    ({"mission": {"attitude": "spinning"}}, "mission.attitude: attitude must be one of nadir, sun, tumbling"),
    ({"mission": {"environment": "warm"}}, "mission.environment must be one of design"),
    ({"mission": {"internal_power": -1}}, "mission.internal_power must be watts in [0, 1000]"),
    ({"components": {"battery": [45, 0]}}, "components.battery must be [T_min, T_max]"),
    ({"components": {"a": [0, 10], "b": [20, 30]}},
     "components.b and components.a: the operating ranges do not overlap"),
])
def test_bad_files_name_the_key_value_and_range(change, words):
    data = {**BASE, **change}
    with pytest.raises(ConfigError) as error:
        parse_mission(data)
    assert words in str(error.value)


def test_cli_reports_a_bad_file(tmp_path, capsys):
    bad = tmp_path / "bad.toml"
    bad.write_text('[spacecraft]\nunits = [1, 1, 1]\nfinish = "Gold"\n[orbit]\naltitude_km = 420\n'
                   'inclination_deg = 200\nlaunch = 2026-01-01T00:00:00Z\n')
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


def test_own_cubesat_explorer_disables_the_orbit_slider_the_orbit_does_not_read():
    """An inclined orbit ignores the LTAN and a Sun-synchronous one the inclination: the
    ignored slider is disabled (a student cannot move a slider that changes nothing),
    and moving it anyway leaves the report as it was."""
    from cubesat_thermal.widgets.own_cubesat import OwnCubeSatExplorer

    explorer = OwnCubeSatExplorer(draw=False)
    ltan, inclination = explorer.controls["ltan"], explorer.controls["inclination_deg"]
    assert (ltan.disabled, inclination.disabled) == (True, False)
    before = explorer.state["report"].hottest["temperature"]
    explorer.step(ltan=6.0)
    assert explorer.state["report"].hottest["temperature"] == before
    explorer.controls["orbit"].value = "Sun-synchronous"
    assert (ltan.disabled, inclination.disabled) == (False, True)
    sso = explorer.state["report"].hottest["temperature"]
    explorer.step(inclination_deg=10.0)
    assert explorer.state["report"].hottest["temperature"] == sso
    explorer.controls["orbit"].value = "inclined"
    assert (ltan.disabled, inclination.disabled) == (True, False)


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


def test_the_report_says_its_skies_and_where_the_harvest_went():
    # the ISS 1U's 1.2 W is the components' load: the rest of the harvest is dissipated
    # at the cells, and the report prints H, L and H − L; the SSO is read in the high band
    report = read_mission(EXAMPLES[0]).report()
    hot, cold = report.power["hottest"], report.power["coldest"]
    assert hot["load"] == cold["load"] == 1.2
    for moment in (hot, cold):
        assert moment["at_cells"] == pytest.approx(moment["harvest"] - 1.2, rel=1e-12)
    env = ct.environment.design_environments(report.orbit.inclination, report.sky["averaging_time"])
    expected = ct.orbit_mean_harvested_power(report.spacecraft, report.orbit.radius, abs(report.hottest["beta"]),
                                             env[report.sky["hot_case"]])
    assert hot["harvest"] == pytest.approx(expected, rel=1e-12)
    assert f"H - L {cold['at_cells']:.2f} / {hot['at_cells']:.2f} W at the cells" in report.table()
    assert "medium band (51.6°)" in report.table()
    sso = read_mission(EXAMPLES[1])
    assert ct.environment.inclination_band(sso["orbit"].inclination) == "high"
    with pytest.raises(ValueError, match=r"load L = 50 W\) exceeds the orbit-mean harvested power H = "):
        thermal_report(report.spacecraft, report.orbit, report.launch, days=10, internal_power=50.0)


def _short(path, **changes):
    """The example's mission over 30 days sampled every 10 (the report's parts, quickly)."""
    mission = read_mission(path)
    mission.update({"days": 30.0, "step_days": 10.0, **changes})
    return mission


def test_the_verdicts_hold_the_predicted_range_against_every_phase():
    # hand arithmetic on the report's own extremes: predicted = calculated -/+ u, and
    # the kelvin left are predicted_low - limit_low and limit_high - predicted_high
    limits = ct.margins.ComponentLimits("battery", operating=(0, 45), non_operating=(-30, 70), charge=(5, 40),
                                        discharge=(-20, 60), source="test")
    margins = ct.margins.Margins(7.5, 2.0, 3.0, "test margins")
    mission = _short(EXAMPLES[0], components={"battery": limits, "radio": (-20, 60)}, margins=margins)
    report = mission.report()
    cold = report.coldest["temperature"] - 273.15
    hot = report.hottest["temperature"] - 273.15
    assert report.calculated_range() == pytest.approx((cold, hot), abs=1e-12)
    assert report.predicted_range() == pytest.approx((cold - 7.5, hot + 7.5), abs=1e-12)
    expected = [("battery", "operating", 0, 45), ("battery", "non_operating", -30, 70), ("battery", "charge", 5, 40),
                ("battery", "discharge", -20, 60), ("radio", "operating", -20, 60)]
    assert [(v.component, v.phase) + v.limit for v in report.limits] == expected
    off_cold, off_hot = report.non_operating["calculated"]        # the components off
    assert report.non_operating["rerun"] and off_cold < cold and off_hot > hot
    for verdict, (_, phase, low, high) in zip(report.limits, expected):
        cold_phase, hot_phase = (off_cold, off_hot) if phase == "non_operating" else (cold, hot)
        assert verdict.margin_left_cold == pytest.approx(cold_phase - 7.5 - low, abs=1e-9)
        assert verdict.margin_left_hot == pytest.approx(high - (hot_phase + 7.5), abs=1e-9)
        left = min(cold_phase - 7.5 - low, high - (hot_phase + 7.5))  # the acceptance margin is 2 K
        assert verdict.state == ("CROSSED" if left < 0 else "within margin" if left < 2.0 else "clear")
        assert verdict.ok == (left >= 2.0)
    table = report.table()
    charge = report.limits[2]
    assert (f"battery      charge         5 to 40        {charge.margin_left_cold:>13.1f} "
            f"{charge.margin_left_hot:>13.1f}") in table
    assert "margins uncertainty 7.5 K, acceptance 2 K, qualification 3 K\nmargins from test margins" in table
    flat = " ".join(table.split())
    assert "charge: while the battery charges, in sunlight" in flat
    assert "model one node: one temperature for every component" in flat
    # the days-outside table is the operating range against the calculated extremes, as before
    assert report.components[0].low == 273.15 and report.components[0].high == 318.15


def test_the_components_may_be_pairs_limits_or_the_files_tables():
    forms = [{"battery": (0, 45)},
             {"battery": ct.margins.ComponentLimits("battery", operating=(0, 45))},
             {"battery": {"operating": (0, 45), "source": "file"}},
             [ct.margins.ComponentLimits("battery", operating=(0, 45))]]
    reports = [_short(EXAMPLES[0], components=form, step_days=15.0).report() for form in forms]
    for r in reports[1:]:
        assert r.limits == reports[0].limits and r.components == reports[0].components
    with pytest.raises(ValueError, match="unknown keys"):
        _short(EXAMPLES[0], components={"battery": {"operating": (0, 45), "storage": (0, 1)}}).report()
    with pytest.raises(ValueError, match="margins must be a Margins"):
        _short(EXAMPLES[0], margins=10.0).report()


def test_the_default_margins_are_the_uncorrelated_ones_and_the_report_says_so():
    mission = _short(EXAMPLES[1])
    assert mission["margins"] == ct.margins.UNCORRELATED
    report = mission.report()
    u = ct.margins.UNCORRELATED.uncertainty
    assert u == 17.0
    assert report.predicted_range() == pytest.approx((report.calculated_range()[0] - u,
                                                      report.calculated_range()[1] + u), abs=1e-12)
    assert f"margins from {ct.margins.UNCORRELATED.source}" in report.table()


@pytest.mark.parametrize("path, finish", [(EXAMPLES[0], "Polished aluminium"), (EXAMPLES[1], "Aluminium tape")],
                         ids=lambda x: getattr(x, "stem", x))
def test_the_examples_use_a_named_finish_and_their_limits(path, finish):
    mission = _short(path)
    row = ct.finishes.finish(finish)
    bare = [f for f in mission["spacecraft"].faces if not f.has_cells]
    assert bare and all((f.absorptivity, f.emissivity) == (row.absorptivity, row.emissivity) for f in bare)
    battery = mission["components"]["battery"]
    if path == EXAMPLES[1]:                 # the 6U gives the battery's every phase, the 1U its operating range
        assert battery.operating == (0.0, 45.0) and battery.phases() == ct.margins.PHASES
    else:
        assert battery == (0.0, 45.0)
    report = mission.report()
    phases = sum(len(c.phases()) if hasattr(c, "phases") else 1 for c in mission["components"].values())
    assert len(report.limits) == phases
    assert report.coldest["temperature"] < report.hottest["temperature"]
    assert -40.0 < report.calculated_range()[0] < report.calculated_range()[1] < 60.0    # a plausible 1U / 6U


class _Heater:
    node, set_point, rating, duty_cycle, orbit_mean_power, budget_left = "battery", 278.15, 2.5, 0.4, 1.0, -0.25


def test_the_summary_file_has_the_cases_ranges_limits_power_and_heater(tmp_path):
    report = _short(EXAMPLES[1]).report()
    path = report.save_summary(tmp_path, "sso")
    assert path == tmp_path / "sso-summary.md"
    text = path.read_text(encoding="utf-8")
    lo, hi = report.predicted_range()
    assert text.startswith("# Thermal summary: SSO 6U\n")
    assert f"- sky: {report.sky_line()}" in text
    c, h = report.coldest, report.hottest
    assert (f"- coldest {c['temperature'] - 273.15:.1f} °C on day {c['day']:g} (beta {np.degrees(c['beta']):.1f}°, "
            f"{report.sky['cold_case']})\n- hottest {h['temperature'] - 273.15:.1f} °C on day {h['day']:g} "
            f"(beta {np.degrees(h['beta']):.1f}°, {report.sky['hot_case']})") in text
    assert report.sky["cold_case"].startswith("cold") and report.sky["hot_case"].startswith("hot")
    assert f"- calculated range: {report.calculated_range()[0]:.1f} to {report.calculated_range()[1]:.1f} °C" in text
    u = ct.margins.UNCORRELATED.uncertainty
    assert f"- predicted range: {lo:.1f} to {hi:.1f} °C (calculated ± {u:g} K)" in text
    for v in report.limits:
        row = f"| {v.limit[0]:g} to {v.limit[1]:g} | {v.margin_left_cold:.1f} | {v.margin_left_hot:.1f} |"
        assert f"| {v.component} | {v.phase} | " in text and row in text
    camera = next(v for v in report.limits if v.component == "camera")
    assert camera.margin_left_cold == pytest.approx(lo - (-10.0), abs=1e-9)
    assert report.power_line() in text and "One node: one temperature" in text
    assert "## Heater" not in text
    with_heater = report.save_summary(tmp_path, "heated", heater=_Heater()).read_text(encoding="utf-8")
    assert ("- node: battery, thermostat set point 5.0 °C\n- rating 2.50 W, duty cycle 40 %, orbit mean 1.00 W\n"
            "- power budget left -0.25 W") in with_heater


def test_the_cli_writes_the_summary_and_says_where(tmp_path, capsys):
    source = EXAMPLES[0].read_text().replace("days = 365", "days = 20").replace("step_days = 2", "step_days = 10")
    mine = tmp_path / "mine.toml"
    mine.write_text(source)
    assert main(["report", str(mine), "--out", str(tmp_path / "out")]) == 0
    out = capsys.readouterr().out
    summary = tmp_path / "out" / "mine-summary.md"
    assert f"wrote {summary}" in out and summary.exists()
    assert "## Limits and the margin left" in summary.read_text(encoding="utf-8")
