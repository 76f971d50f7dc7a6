"""The yearly temperature extremes (Fig 17) against the paper's conclusions."""

import datetime as dt

import numpy as np
import pytest

import cubesat_thermal as ct
from cubesat_thermal import constants as k
from cubesat_thermal import seasons, sun
from cubesat_thermal.environment import Environment

ORBIT = ct.CircularOrbit(7110e3, inclination=np.radians(98.0), raan=np.radians(184.0))
LAUNCH = dt.datetime(2019, 4, 19)
DAYS = np.arange(0.0, 366.0)
R = 7110e3
SC = ct.libertad2()
JD0 = ct.julian_date(LAUNCH)
EMISSIVITIES = (0.05, 0.1, 0.5)


@pytest.fixture(scope="module")
def year():
    return ct.yearly_extremes([ct.libertad2(eps_u=e) for e in EMISSIVITIES], ORBIT, LAUNCH, DAYS)


def celsius(kelvin):
    return np.asarray(kelvin) - 273.15


def test_coldest_days_match_the_paper(year):
    # "T_min(t) can be below the lower limit by as much as 9 °C" (ε_u = 0.05), "13 °C" (0.1).
    coldest = celsius(year.t_min.min(axis=1))
    assert coldest[0] == pytest.approx(-9.0, abs=0.5)
    assert coldest[1] == pytest.approx(-13.0, abs=0.5)
    # ε_u = 0.5: "substantially below the lower limit", all year.
    assert celsius(year.t_min[2].max()) < -25.0


def test_hottest_days_stay_inside_60_celsius(year):
    hottest = celsius(year.t_max.max(axis=1))
    assert np.all(hottest < 60.0)
    assert hottest[0] > hottest[1] > hottest[2]


def test_extremes_follow_beta(year):
    # The coldest day is the day of smallest β; the warmest the day of largest β (β < ξ all year).
    assert np.all(np.abs(year.beta) < ORBIT.eclipse_half_angle)
    assert np.argmin(year.t_min[0]) == np.argmin(np.abs(year.beta))
    assert np.argmax(year.t_max[0]) == np.argmax(np.abs(year.beta))


def test_composition_equals_a_direct_solve_on_sample_days(year):
    for day in (0, 35, 200, 308):
        direct = ct.periodic_temperature(ct.libertad2(eps_u=0.1), ORBIT.radius, float(year.beta[day]))
        assert year.t_min[1, day] == pytest.approx(direct.t_min, abs=0.05)
        assert year.t_max[1, day] == pytest.approx(direct.t_max, abs=0.05)


def test_beta_grid_holds_the_kink():
    grid = ct.beta_grid(7110e3)
    assert ct.CircularOrbit(7110e3).eclipse_half_angle in grid
    assert grid[0] == 0.0 and grid[-1] == pytest.approx(np.pi / 2)


def test_single_spacecraft_shapes():
    one = ct.yearly_extremes(ct.libertad2(), ORBIT, LAUNCH, [0.0, 10.0, 20.0])
    assert one.t_min.shape == one.t_max.shape == (3,)
    assert np.all(one.t_min < one.t_max)


def test_bad_input():
    with pytest.raises(ValueError, match="days"):
        ct.yearly_extremes(ct.libertad2(), ORBIT, LAUNCH, [-1.0])


def test_unequal_sides_are_read_at_signed_beta_also_under_the_real_sun():
    """A box whose left face is darker: the year is read at β itself, and with the real
    Sun the three-irradiance reading does the same (checked against direct solves at a
    day's β and I_s)."""
    lopsided = ct.Spacecraft(tuple(
        ct.Face(f.name, f.normal, f.area, 0.9 if f.name == "left" else f.absorptivity, f.emissivity, f.has_cells)
        for f in ct.libertad2().faces))
    orbit = ct.CircularOrbit(ORBIT.radius, inclination=np.radians(51.6))      # visits both signs of β
    days = np.arange(0.0, 60.0, 2.0)
    year = ct.yearly_extremes(lopsided, orbit, LAUNCH, days, environment=sun.environment_on)
    assert year.beta.min() < -0.2 and year.beta.max() > 0.2 and year.sweep[0].beta.min() < 0.0
    picks = [i for i in range(len(days)) if abs(abs(year.beta[i]) - orbit.eclipse_half_angle) > np.radians(2.0)]
    for i in picks[::6]:
        sky = sun.environment_on(ct.julian_date(LAUNCH) + days[i])
        direct = ct.periodic_temperature(lopsided, orbit.radius, float(year.beta[i]), environment=sky)
        assert year.t_max[i] == pytest.approx(direct.t_max, abs=0.05)
        assert year.t_min[i] == pytest.approx(direct.t_min, abs=0.05)


# ------------------------------------------------------------- the year in numbers

def test_beta_year_summary_of_the_paper_orbit():
    s = ct.seasons.beta_year_summary(np.arange(0.0, 365.05, 0.1), ORBIT, ct.constants.LAUNCH_DATE)
    assert np.degrees(s["beta_min"]) == pytest.approx(18.5, abs=0.05) and round(s["day_min"]) == 35
    assert np.degrees(s["beta_max"]) == pytest.approx(38.5, abs=0.05) and round(s["day_max"]) == 308
    assert s["eclipse_free"] == [] and s["eclipse_free_days"] == 0.0
    assert s["node_rate"] > 0                                                  # eastward for i = 98°


def test_eclipse_free_spans_and_days_where():
    days = np.arange(6.0)
    beta = np.radians([0.0, 70.0, 70.0, 0.0, 80.0, 80.0])
    assert ct.seasons.eclipse_free_spans(days, beta, ORBIT.radius) == [(0.5, 2.5), (3.5, 5.0)]
    assert ct.seasons.days_where(days, np.abs(beta) > 1.0) == pytest.approx(3.5)
    assert ct.seasons.days_where(np.linspace(0, 365, 366), np.ones(366, bool)) == pytest.approx(365.0)
    with pytest.raises(ValueError, match="beta"):
        ct.seasons.eclipse_free_spans(days, beta[:3], ORBIT.radius)
    with pytest.raises(ValueError, match="days"):
        ct.seasons.days_where(days[::-1], np.ones(6, bool))


def test_verdict_rows_against_table_1(year):
    rows = ct.seasons.verdict_rows(year, EMISSIVITIES)
    low, high = ct.operating_range()
    for row, t_min, t_max in zip(rows, year.t_min, year.t_max):
        assert row["t_min"] == pytest.approx(t_min.min()) and row["t_max"] == pytest.approx(t_max.max())
        assert row["days_outside"] >= max(row["days_below"], row["days_above"])
        if t_min.min() >= low and t_max.max() <= high:
            assert row["days_outside"] == 0.0
    with pytest.raises(ValueError, match="emissivities"):
        ct.seasons.verdict_rows(year, [0.05])
def test_sweep_at_beta_reads_every_row_at_the_absolute_beta():
    from cubesat_thermal.seasons import bracketing_grid, sweep_at_beta
    grid = np.radians([0.0, 10.0, 20.0, 30.0, 90.0])
    values = np.array([[0.0, 1.0, 2.0, 3.0, 9.0], [5.0, 5.0, 5.0, 5.0, 5.0]])
    beta = np.radians([-15.0, 5.0, 25.0])
    np.testing.assert_allclose(sweep_at_beta(grid, values, beta), [[1.5, 0.5, 2.5], [5.0, 5.0, 5.0]])
    np.testing.assert_allclose(sweep_at_beta(grid, values[0], beta), [1.5, 0.5, 2.5])
    np.testing.assert_array_equal(bracketing_grid(grid, beta), grid[:4])
    with pytest.raises(ValueError, match="values must have 5 entries"):
        sweep_at_beta(grid, values[:, :3], beta)


# the year under the real Sun (the Earth–Sun distance)

@pytest.fixture(scope="module")
def years():
    crafts = [ct.libertad2(eps_u=e) for e in (0.05, 0.1)]
    constant = ct.yearly_extremes(crafts, ORBIT, LAUNCH, DAYS)
    real = ct.yearly_extremes(crafts, ORBIT, LAUNCH, DAYS, environment=sun.environment_on)
    return constant, real


def test_fig_17_with_the_real_sun(years):
    constant, real = years
    def c(x):
        return np.asarray(x) - k.ZERO_CELSIUS

    np.testing.assert_allclose(c(constant.t_min.min(axis=1)), [-8.86, -13.16], atol=0.01)
    np.testing.assert_allclose(c(real.t_min.min(axis=1)), [-9.97, -14.21], atol=0.01)
    np.testing.assert_allclose(c(real.t_max.max(axis=1)), [45.90, 41.12], atol=0.01)
    # The coldest days (low β, in May) fall near aphelion and get colder; the warmest
    # (high β, late winter) fall after perihelion and get warmer.
    assert np.all(real.t_min.min(axis=1) < constant.t_min.min(axis=1) - 1.0)
    assert np.all(real.t_max.max(axis=1) > constant.t_max.max(axis=1) + 2.0)
    assert np.all(np.argmin(real.t_min, axis=1) == 43)
    assert np.all(np.argmax(real.t_max, axis=1) == 290)
    # Early July (aphelion, day 77) colder, early January (perihelion, day 260) warmer.
    assert np.all(real.t_min[:, 77] < constant.t_min[:, 77] - 1.0)
    assert np.all(real.t_max[:, 260] > constant.t_max[:, 260] + 1.0)
    assert isinstance(real.sweep, tuple) and len(real.sweep) == 3


def test_composition_equals_a_direct_solve_at_that_days_irradiance(years, sky):
    _, real = years
    for day in (0, 43, 77, 150, 260, 290, 365):
        irradiance = float(sun.solar_irradiance(JD0 + day))
        direct = ct.periodic_temperature(ct.libertad2(eps_u=0.1), R, float(real.beta[day]), environment=sky(irradiance))
        assert real.t_min[1, day] == pytest.approx(direct.t_min, abs=2e-3)
        assert real.t_max[1, day] == pytest.approx(direct.t_max, abs=2e-3)


def test_a_constant_function_gives_the_constant_year(years):
    constant, _ = years
    flat = ct.yearly_extremes([ct.libertad2(eps_u=e) for e in (0.05, 0.1)], ORBIT, LAUNCH, DAYS,
                              environment=lambda jd: Environment.paper())
    np.testing.assert_allclose(flat.t_min, constant.t_min, atol=1e-9)
    np.testing.assert_allclose(flat.t_max, constant.t_max, atol=1e-9)
    one = ct.yearly_extremes(SC, ORBIT, LAUNCH, DAYS[:30], environment=sun.environment_on)
    assert one.t_min.shape == (30,)


def test_an_environment_function_must_give_environments_that_differ_only_in_irradiance():
    with pytest.raises(ValueError, match=r"environment\(jd\) must be an Environment"):
        ct.yearly_extremes(SC, ORBIT, LAUNCH, DAYS[:3], environment=lambda jd: 1367.0)
    with pytest.raises(ValueError, match="only the solar irradiance"):
        ct.yearly_extremes(SC, ORBIT, LAUNCH, DAYS[:3],
                           environment=lambda jd: Environment(albedo=0.2 + 1e-3 * (jd - JD0)))


_DAYS_RANGE = "days must lie in [0, 11580] days after launch (the solar algorithm holds up to 2051-01-01), got "


@pytest.mark.parametrize("call, message", [
    (lambda: ct.beta_angle(0.0, 3.0, LAUNCH), "orbit must be a CircularOrbit, got 3.0"),
    (lambda: ct.beta_angle(0.0, ORBIT, "2019"), "launch must be a datetime (UTC), got '2019'"),
    (lambda: ct.beta_angle(0.0, ORBIT, dt.datetime(1949, 1, 1)),
     "launch must lie between 1950-01-01 0 h and 2051-01-01 0 h UTC, where the solar algorithm (Appendix A) "
     "holds, got datetime.datetime(1949, 1, 1, 0, 0)"),
    (lambda: ct.beta_angle(0.0, ORBIT, dt.datetime(2051, 1, 2)),
     "launch must lie between 1950-01-01 0 h and 2051-01-01 0 h UTC, where the solar algorithm (Appendix A) "
     "holds, got datetime.datetime(2051, 1, 2, 0, 0)"),
    (lambda: ct.beta_angle(-1.0, ORBIT, LAUNCH), _DAYS_RANGE + "-1.0"),
    (lambda: ct.beta_angle(20000.0, ORBIT, LAUNCH), _DAYS_RANGE + "20000.0"),
    (lambda: seasons.beta_contributions(3.0, LAUNCH, [0.0]), "orbit must be a CircularOrbit, got 3.0"),
    (lambda: seasons.beta_grid(R, 0.0), "step must lie in (0, 0.785398] rad, got 0.0"),
    (lambda: seasons.beta_grid(R, 1.0), "step must lie in (0, 0.785398] rad, got 1.0"),
    (lambda: seasons.check_grid_step(1.0, "beta_step"), "beta_step must lie in (0, 0.785398] rad, got 1.0"),
    (lambda: seasons.check_days(-1.0), "days must lie in [0, inf) days after launch, got -1.0"),
    (lambda: seasons.check_days([[1.0]]),
     "days must be a number or a non-empty 1-D array of days after launch, got shape (1, 1)"),
    (lambda: seasons.check_days([]),
     "days must be a number or a non-empty 1-D array of days after launch, got shape (0,)"),
    (lambda: seasons.sweep_at_beta([0, 1.0], [1.0, 2, 3], 0.5),
     "values must have 2 entries (one per grid point) on its last axis, got shape (3,)"),
    (lambda: seasons.sweep_at_beta([0, 1.0], 3.0, 0.5),
     "values must have 2 entries (one per grid point) on its last axis, got shape ()"),
    (lambda: seasons.eclipse_free_spans([0, 1.0, 2.0], [0.0, 2.0, 0.0], R),
     "beta must lie in [-1.5708, 1.5708] rad, got [0.0, 2.0, 0.0]"),
    (lambda: seasons.eclipse_free_spans([0, 1.0, 2.0], [0.0, 0.0], R),
     "beta must have one value per day, shape (3,), got shape (2,)"),
    (lambda: seasons.eclipse_free_spans([0.0], [0.0], R),
     "days must be a 1-D increasing array of at least two days, got shape (1,)"),
    (lambda: seasons.eclipse_free_spans([0, 2.0, 1.0], [0.0, 0.0, 0.0], R),
     "days must be a 1-D increasing array of at least two days, got shape (3,)"),
    (lambda: seasons.eclipse_free_spans([0, np.inf], [0.0, 0.0], R),
     "days must be finite (no NaN or infinity), got [0, inf]"),
])
def test_bad_input_messages_in_full(call, message):
    with pytest.raises(ValueError) as error:
        call()
    assert str(error.value) == message


def test_the_ends_of_the_allowed_ranges():
    # Day 0 and the last day of Appendix A's range, a β grid step of exactly π/4, and
    # the first and last allowed launch instants.
    last = sun.JULIAN_DATE_MAX - JD0
    assert np.all(np.isfinite(ct.beta_angle([0.0, last], ORBIT, LAUNCH)))
    np.testing.assert_allclose(seasons.beta_grid(R, np.pi / 4),
                               sorted([0.0, np.pi / 4, np.arcsin(k.EARTH_RADIUS / R), np.pi / 2]), atol=1e-15)
    for launch in (dt.datetime(1950, 1, 1), dt.datetime(2051, 1, 1)):
        assert np.isfinite(ct.beta_angle(0.0, ORBIT, launch))


# --- the smaller pieces of the year, each against a hand computation ---------------------

def test_beta_contributions_against_the_closed_form_of_each_part():
    # sin β = cos δ sin i sin(Ω − Ω_s) + sin δ cos i (Eqs 41-45); each part drops one
    # ingredient, and Ω(t), Ω_s(t), δ_s(t) are the orbit's and the Sun's own.
    days = np.arange(0.0, 365.5, 7.0)
    parts = seasons.beta_contributions(ORBIT, LAUNCH, days)
    i = ORBIT.inclination
    ra, dec = sun.sun_right_ascension_declination(sun.julian_date(LAUNCH) + days)
    raan = ORBIT.raan_at(days * k.SECONDS_PER_DAY)
    np.testing.assert_allclose(parts["raan"], raan, rtol=0, atol=1e-15)
    np.testing.assert_allclose(parts["declination"], dec, rtol=0, atol=1e-15)
    np.testing.assert_allclose(parts["sun_right_ascension"], ra, rtol=0, atol=1e-15)
    np.testing.assert_allclose(np.sin(parts["node_sun_angle"] - (raan - ra)), 0.0, atol=1e-12)
    assert np.all(np.abs(np.diff(parts["node_sun_angle"])) < 1.0)            # unwrapped
    np.testing.assert_array_equal(parts["beta"], ct.beta_angle(days, ORBIT, LAUNCH))
    np.testing.assert_allclose(np.sin(parts["no_declination"]), np.sin(i) * np.sin(raan - ra), atol=1e-12)
    start = raan[0] - ra[0]
    np.testing.assert_allclose(np.sin(parts["no_node_drift"]),
                               np.cos(dec) * np.sin(i) * np.sin(start) + np.sin(dec) * np.cos(i), atol=1e-12)
    np.testing.assert_allclose(np.sin(parts["fixed_node"]),
                               np.cos(dec) * np.sin(i) * np.sin(ORBIT.raan - ra) + np.sin(dec) * np.cos(i), atol=1e-12)
    assert set(parts) == {"beta", "no_declination", "no_node_drift", "fixed_node", "node_sun_angle", "declination",
                          "sun_right_ascension", "raan"}
    one = seasons.beta_contributions(ORBIT, LAUNCH, 10.0)                     # a single day keeps its shape
    assert np.shape(one["no_node_drift"]) == () and float(one["beta"]) == pytest.approx(
        float(ct.beta_angle(10.0, ORBIT, LAUNCH)), abs=1e-15)


def test_days_where_weights_each_sample_by_half_its_gaps():
    days = np.array([0.0, 1.0, 3.0, 7.0])                 # weights 0.5, 1.5, 3, 2
    assert seasons.days_where(days, [True, False, True, True]) == pytest.approx(5.5, abs=1e-15)
    assert seasons.days_where(days, np.array([1, 0, 1, 1])) == pytest.approx(5.5, abs=1e-15)    # 0/1 as bool
    rows = np.array([[True, True, False, False], [False, False, False, True], [True, True, True, True]])
    np.testing.assert_allclose(seasons.days_where(days, rows), [2.0, 2.0, 7.0], rtol=0, atol=1e-15)
    assert seasons.days_where([0.0, 2.0], [True, True]) == pytest.approx(2.0, abs=1e-15)    # two days suffice
    assert seasons.days_where([5.0], [True]) == 0.0
    with pytest.raises(ValueError, match="days must be increasing"):
        seasons.days_where([2.0, 1.0], [True, True])


def test_verdict_rows_name_each_spacecraft_and_its_optics():
    days = np.array([0.0, 1.0, 2.0])
    cold = np.array([[270.0, 268.0, 275.0], [280.0, 281.0, 282.0]])
    hot = cold + 60.0
    year = seasons.YearlyExtremes(days=days, beta=np.zeros(3), t_min=cold, t_max=hot, sweep=None)
    rows = seasons.verdict_rows(year, band=(273.15, 333.15))
    assert [r["eps_u"] for r in rows] == [None, None]
    assert rows[0]["t_min"] == 268.0 and rows[0]["t_min_day"] == 1.0 and rows[0]["days_below"] == pytest.approx(1.5)
    assert rows[1]["t_max"] == 342.0 and rows[1]["t_max_day"] == 2.0 and rows[1]["days_above"] == pytest.approx(2.0)
    rows = seasons.verdict_rows(year, emissivities=[0.05, 0.1], band=(273.15, 333.15))
    assert [r["eps_u"] for r in rows] == [0.05, 0.1]


def test_increasing_days_allow_two_days():
    summary = seasons.beta_year_summary([0.0, 30.0], ORBIT, LAUNCH)
    assert summary is not None


def test_yearly_extremes_sweeps_at_the_step_asked_for():
    days = np.arange(0.0, 60.0, 10.0)
    year = seasons.yearly_extremes(ct.libertad2(), ORBIT, LAUNCH, days, beta_step=np.radians(5.0))
    np.testing.assert_array_equal(year.sweep.beta, seasons.beta_grid(ORBIT.radius, np.radians(5.0)))
    assert np.degrees(np.diff(year.sweep.beta)).max() <= 5.0 + 1e-9 and len(year.sweep.beta) < 25


def test_a_signed_year_sweeps_a_grid_mirrored_about_zero():
    import dataclasses

    sc = ct.libertad2()
    faces = tuple(dataclasses.replace(f, absorptivity=0.3) if f.name == "left" else f for f in sc.faces)
    lopsided = ct.Spacecraft(faces)
    year = seasons.yearly_extremes(lopsided, ORBIT, LAUNCH, [0.0, 100.0], beta_step=np.radians(5.0))
    grid = seasons.beta_grid(ORBIT.radius, np.radians(5.0))
    np.testing.assert_array_equal(year.sweep.beta, np.concatenate([-grid[:0:-1], grid]))


def test_yearly_extremes_names_a_bad_spacecraft_by_index():
    with pytest.raises(ValueError) as error:
        seasons.yearly_extremes([ct.libertad2(), "box"], ORBIT, LAUNCH, [0.0, 1.0])
    assert str(error.value) == "spacecraft[1] must be a Spacecraft (see libertad2()), got str"


def test_a_year_under_the_real_sun_keeps_the_internal_power():
    days = np.array([0.0, 120.0, 240.0])
    off = seasons.yearly_extremes(ct.libertad2(), ORBIT, LAUNCH, days, environment=sun.environment_on)
    on = seasons.yearly_extremes(ct.libertad2(), ORBIT, LAUNCH, days, environment=sun.environment_on,
                                 internal_power=3.0)
    assert np.all(on.t_min > off.t_min + 5.0) and np.all(on.t_max > off.t_max + 3.0)
    # against a direct solve on day 120, at that day's irradiance and |β|
    jd = sun.julian_date(LAUNCH) + 120.0
    direct = ct.periodic_temperature(ct.libertad2(), ORBIT.radius, abs(float(on.beta[1])),
                                     environment=sun.environment_on(jd), internal_power=3.0)
    assert float(on.t_max[1]) == pytest.approx(direct.t_max, abs=0.05)


def test_yearly_extremes_say_what_they_refuse():
    cases = [
        (lambda: seasons.yearly_extremes(3.0, ORBIT, LAUNCH, [0.0, 1.0]),
         "spacecraft must be a Spacecraft or a sequence of them, got float"),
        (lambda: seasons.yearly_extremes(ct.libertad2(), ORBIT, LAUNCH, [0.0, 1.0], beta_step=0.0),
         "beta_step must lie in (0, 0.785398] rad, got 0.0"),
        (lambda: seasons.yearly_extremes(ct.libertad2(), ORBIT, LAUNCH, [0.0, 1.0],
                                         environment=lambda jd: Environment(albedo=0.3 + 1e-3 * (jd % 2))),
         "environment(jd) may vary only the solar irradiance over the mission: its albedo and earth_ir must be "
         "the same every day"),
        (lambda: seasons.beta_year_summary([0.0, 1.0, 1.0, 2.0], ORBIT, LAUNCH),
         "days must be a 1-D increasing array of at least two days, got shape (4,)"),
    ]
    for call, message in cases:
        with pytest.raises(ValueError) as error:
            call()
        assert str(error.value) == message


def test_a_sun_pointing_side_face_reads_the_year_at_signed_beta():
    # Pointing the left face at the Sun makes the two sides of the orbit plane differ:
    # the sweep must cover −90° … 90°.
    year = seasons.yearly_extremes(ct.libertad2(), ORBIT, LAUNCH, [0.0, 100.0], beta_step=np.radians(5.0),
                                   attitude="sun:left")
    grid = seasons.beta_grid(ORBIT.radius, np.radians(5.0))
    np.testing.assert_array_equal(year.sweep.beta, np.concatenate([-grid[:0:-1], grid]))


def test_the_eclipse_free_days_are_the_spans_lengths():
    orbit = ct.CircularOrbit(7110e3, inclination=np.radians(98.0), raan=np.radians(94.0))
    summary = seasons.beta_year_summary(np.arange(0.0, 365.0, 1.0), orbit, LAUNCH)
    (start, stop), = summary["eclipse_free"]
    days = np.arange(0.0, 365.0, 1.0)
    beta = np.abs(ct.beta_angle(days, orbit, LAUNCH))
    xi = orbit.eclipse_half_angle
    inside = (days > start) & (days < stop)
    assert np.all(beta[inside] >= xi) and np.all(beta[~inside] < xi)          # the days past ξ, and only those
    assert summary["eclipse_free_days"] == pytest.approx(stop - start, abs=1e-12) and stop - start > 20
