"""The heat-load half of the library against the numbers printed in Garzón & Villanueva (2018)."""

import numpy as np
import pytest

import cubesat_thermal as ct
from cubesat_thermal import constants as k

R = 7110e3


def test_mixing_rules_give_the_paper_averages():
    sc = ct.libertad2()
    cells = [sc.face_names.index(name) for name in ("left", "top", "right")]
    assert round(k.CELL_FRACTION, 4) == 0.6036
    assert np.round(sc.absorptivity[cells], 3).tolist() == [0.578] * 3      # Eq 7
    assert np.round(sc.emissivity[cells], 3).tolist() == [0.557] * 3        # Eq 18
    bare = [sc.face_names.index(name) for name in ("front", "bottom", "rear")]
    assert sc.absorptivity[bare].tolist() == [0.5] * 3
    assert sc.emissivity[bare].tolist() == [0.05] * 3


def test_environment_scaled_from_top_of_atmosphere():
    assert k.EARTH_IR == 213.0 and k.ALBEDO == 0.273
    assert k.EARTH_IR_TOA * k.TOA_TO_SURFACE == pytest.approx(213.0, abs=0.05)


def test_areas_and_effective_area():
    sc = ct.libertad2()
    assert sc.areas.tolist() == pytest.approx([0.01, 0.03, 0.03, 0.03, 0.03, 0.01])
    # Eq 2 by hand: three cell faces at ε_avg, two long and two short bare faces at ε_u.
    assert sc.a_eff == pytest.approx(3 * 0.03 * 0.557024 + 0.03 * 0.05 + 2 * 0.01 * 0.05, rel=1e-9)


def test_eclipse_half_angle_and_period():
    orbit = ct.CircularOrbit(R)
    assert np.degrees(orbit.eclipse_half_angle) == pytest.approx(63.8, abs=0.05)   # Eq 4
    assert orbit.period / 60 == pytest.approx(99.4, abs=0.05)                       # Eq 10


def test_nodal_regression_rate_for_inclination_98():
    orbit = ct.CircularOrbit(R, inclination=np.radians(98.0))
    per_day = np.degrees(orbit.nodal_regression_rate) * k.SECONDS_PER_DAY
    assert per_day == pytest.approx(-0.948, abs=0.0005)                              # Eq 44


def test_ir_view_factors_eqs_16_and_17():
    h = R / k.EARTH_RADIUS
    assert ct.earth_ir_view_factor(0.0, R) == pytest.approx(1 / h**2, rel=1e-12)     # Eq 16
    assert round(float(ct.earth_ir_view_factor(0.0, R)), 2) == 0.80
    eq17 = -np.sqrt(h * h - 1) / (np.pi * h * h) + np.arctan(1 / np.sqrt(h * h - 1)) / np.pi
    assert ct.earth_ir_view_factor(np.pi / 2, R) == pytest.approx(eq17, rel=1e-12)
    assert round(float(eq17), 2) == 0.23
    assert ct.earth_ir_view_factor(np.pi, R) == 0.0


def test_table_2_equation_12_column():
    loads = ct.heat_loads(ct.libertad2(), R, 0.0, np.radians([0.0, 123.0]))
    paper = {"front": 0.0243, "bottom": 0.2571, "left": 0.8119, "top": 0.0, "right": 0.8119, "rear": 0.0243}
    for row in loads.earth_ir:
        for name, value in zip(ct.libertad2().face_names, row):
            assert value == pytest.approx(paper[name], abs=5e-5), name
    # The paper's total, 1.9294 W, is its rounded entries summed and cut; ours is 1.92949 W.
    assert loads.earth_ir[0].sum() == pytest.approx(1.9294, abs=1e-4)


def test_solar_load_at_noon_and_in_eclipse_figure_4():
    sc = ct.libertad2()
    nu = np.radians([0.0, 90.0, 180.0])
    solar = ct.heat_loads(sc, R, 0.0, nu).solar.sum(axis=1)
    # At ν = 0 only the top face sees the Sun, head on: α_avg A I_s.
    assert solar[0] == pytest.approx(0.578468 * 0.03 * 1367, rel=1e-6)
    # At ν = 90° the Sun is straight behind: only the rear face, α_u A I_s.
    assert solar[1] == pytest.approx(0.5 * 0.01 * 1367, rel=1e-9)
    assert solar[2] == 0.0
