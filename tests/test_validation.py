"""Bad input: a ValueError naming the parameter, its value and the allowed range."""

import numpy as np
import pytest

import cubesat_thermal as ct

R = 7110e3
NU = np.radians([0.0, 90.0])


@pytest.mark.parametrize("kwargs,words", [
    ({"eps_u": 0.0}, ["eps_u", "(0, 1]", "0.0"]),
    ({"eps_u": 1.2}, ["eps_u", "(0, 1]", "1.2"]),
    ({"alpha_u": -0.1}, ["alpha_u", "(0, 1]"]),
    ({"alpha_u": float("nan")}, ["alpha_u", "NaN"]),
    ({"cell_fraction": 1.5}, ["cell_fraction", "[0, 1]", "1.5"]),
    ({"cell_fraction": -0.01}, ["cell_fraction", "[0, 1]"]),
    ({"cell_efficiency": 0.95}, ["cell_efficiency", "0.91"]),
    ({"cell_emissivity": 0.0}, ["cell_emissivity", "(0, 1]"]),
])
def test_spacecraft_optics(kwargs, words):
    with pytest.raises(ValueError) as err:
        ct.libertad2(**kwargs)
    for word in words:
        assert word in str(err.value)


def test_unknown_face_name():
    with pytest.raises(ValueError, match="'roof'.*|face must be one of"):
        ct.libertad2().face("roof")


@pytest.mark.parametrize("radius", [6000e3, 6378e3, float("nan"), -1.0, "far"])
def test_radius_not_above_earth(radius):
    with pytest.raises(ValueError, match="radius"):
        ct.CircularOrbit(radius)
    with pytest.raises(ValueError, match="radius"):
        ct.earth_ir_view_factor(0.0, radius)
    with pytest.raises(ValueError, match="radius"):
        ct.albedo_view_factor([0, 0, -1.0], [0, 0, 1.0], radius)
    with pytest.raises(ValueError, match="radius"):
        ct.heat_loads(ct.libertad2(), radius, 0.0, NU)


@pytest.mark.parametrize("beta", [2.0, -1.6, float("nan"), [0.1, 0.2]])
def test_beta_outside_range(beta):
    with pytest.raises(ValueError, match="beta"):
        ct.heat_loads(ct.libertad2(), R, beta, NU)


def test_beta_message_names_the_range():
    with pytest.raises(ValueError, match=r"beta must lie in \[-1.5708, 1.5708\] rad, got 2.0"):
        ct.heat_loads(ct.libertad2(), R, 2.0, NU)


@pytest.mark.parametrize("tilt", [-0.1, 3.2, float("nan")])
def test_tilt_outside_range(tilt):
    with pytest.raises(ValueError, match="tilt"):
        ct.earth_ir_view_factor(tilt, R)


def test_wrongly_shaped_arrays():
    with pytest.raises(ValueError, match="true_anomaly"):
        ct.heat_loads(ct.libertad2(), R, 0.0, np.zeros((3, 2)))
    with pytest.raises(ValueError, match=r"normal must have shape \(\.\.\., 3\)"):
        ct.albedo_view_factor([0.0, -1.0], [0, 0, 1.0], R)
    with pytest.raises(ValueError, match="sun must be unit vectors"):
        ct.albedo_view_factor([0, 0, -1.0], [0, 0, 2.0], R)
    with pytest.raises(ValueError, match="broadcast together"):
        ct.albedo_view_factor(np.zeros((4, 3)) + [0, 0, -1.0], np.zeros((3, 3)) + [0, 0, 1.0], R)
    with pytest.raises(ValueError, match="true_anomaly"):
        ct.heat_loads(ct.libertad2(), R, 0.0, [0.0, float("nan")])


def test_spacecraft_argument_checked():
    with pytest.raises(ValueError, match="spacecraft must be a Spacecraft"):
        ct.heat_loads("libertad2", R, 0.0, NU)


def test_orbit_inclination_checked():
    with pytest.raises(ValueError, match="inclination"):
        ct.CircularOrbit(R, inclination=4.0)


_VALUES = [0.0, 1e-300, 0.5, 1.0, 1.0000000001, -0.0, -1e-9, 2, 0, 1, True, False, float("nan"), float("inf"),
           -float("inf"), np.float64(0.25), np.float64("nan"), np.float32(0.5), np.int64(1)]


@pytest.mark.parametrize("high", [1.0, np.inf])
@pytest.mark.parametrize("low_open,high_open", [(False, False), (True, False), (False, True), (True, True)])
def test_a_plain_number_is_checked_as_its_array_is(low_open, high_open, high):
    """One number takes a shortcut past NumPy; it must accept, refuse and word the refusal
    exactly as the same number made an array does (the way every array goes)."""
    from cubesat_thermal._validation import in_range, scalar

    def outcome(check, value, shown):
        try:
            return "ok", float(check("x", value, 0.0, high, low_open=low_open, high_open=high_open))
        except ValueError as error:                     # the array is shown as an array
            return "error", str(error).replace(repr(value), repr(shown))

    for value in _VALUES:
        for check in (scalar, in_range):
            plain, array = outcome(check, value, value), outcome(check, np.asarray(value), value)
            assert plain == array, (check.__name__, value)
    assert outcome(scalar, 0.0, 0.0)[0] == ("error" if low_open else "ok")
    assert outcome(scalar, 1.0, 1.0)[0] == ("error" if high_open and high == 1.0 else "ok")
    assert outcome(scalar, np.inf, np.inf)[0] == "error"
