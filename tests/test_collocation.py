"""The periodic collocation (collocation.py) both temperature models share: the step
grid, the periodic recurrences against a plain loop, the Hermite cubic and its
extremes against dense sampling, the Newton stopping test, and the step bound that
turns an orbit of months, or a heat capacity of milligrams, into a clear refusal."""

import ast
import datetime as dt
import pathlib
import time

import numpy as np
import pytest

import cubesat_thermal as ct
from cubesat_thermal import collocation as co
from cubesat_thermal.two_node import two_node_extremes_vs_beta, two_node_periodic, two_node_year

R = 7110e3
SC = ct.libertad2()
RNG = np.random.default_rng(7)


def _loop(a, b, x0):
    x = [x0]
    for ak, bk in zip(a, b):
        x.append(ak @ x[-1] + bk if np.ndim(ak) else ak * x[-1] + bk)
    return np.array(x)


# ------------------------------------------------------------------- the step grid

@pytest.mark.parametrize("beta_deg", [0.0, 30.0, 70.0])
@pytest.mark.parametrize("steps", [8, 128, 1000])
def test_step_grid_covers_the_period_without_straddling_a_breakpoint(beta_deg, steps):
    points = ct.load_breakpoints(SC, R, np.radians(beta_deg))
    start, width, piece = co.step_grid(points, steps)
    assert start.shape == width.shape == piece.shape == (steps,)
    ends = start + width
    np.testing.assert_allclose(ends[:-1], start[1:], rtol=0, atol=1e-12)       # contiguous
    assert start[0] == 0.0 and ends[-1] == pytest.approx(2 * np.pi, abs=1e-12)
    assert np.all(start >= points[piece] - 1e-12) and np.all(ends <= points[piece + 1] + 1e-12)
    assert set(piece) == set(range(len(points) - 1))                            # every piece has a step


def test_locate_step_finds_the_step_and_the_fraction():
    nodes = np.array([0.0, 1.0, 3.0, 4.0])
    step, s = co.locate_step(nodes, np.array([0.0, 0.5, 2.0, 3.0, 4.0]))
    np.testing.assert_array_equal(step, [0, 0, 1, 2, 2])
    np.testing.assert_allclose(s, [0.0, 0.5, 0.5, 0.0, 1.0])


# ------------------------------------------------------------ periodic recurrences

@pytest.mark.parametrize("low", [0.2, 1e-30])          # the second takes the logarithmic branch
def test_periodic_recurrence_is_the_periodic_orbit_of_the_loop(low):
    a = RNG.uniform(low, 0.9, size=50)
    b = RNG.normal(size=50)
    x = co.periodic_recurrence(a, b)
    np.testing.assert_allclose(_loop(a, b, x[0])[1:], np.append(x[1:], x[0]), rtol=1e-10, atol=1e-12)


def test_periodic_recurrence_with_negative_factors_and_a_leading_shape():
    a = RNG.uniform(-0.9, 0.9, size=(3, 40))
    b = RNG.normal(size=(3, 40))
    x = co.periodic_recurrence(a, b)
    for i in range(3):
        np.testing.assert_allclose(_loop(a[i], b[i], x[i, 0])[1:], np.append(x[i, 1:], x[i, 0]), atol=1e-12)


def test_periodic_recurrence_with_a_tiny_last_factor_or_a_zero_one():
    # Π a below 1e-250 only at the last factor, and a factor exactly 0 (x_{k+1} = b_k
    # there): still the periodic orbit of the loop, and no numpy warning on the way.
    import warnings

    for last in (1e-300, 1e-320, 0.0):
        a = np.append(RNG.uniform(0.5, 0.9, size=30), last)
        b = RNG.normal(size=31)
        with warnings.catch_warnings():
            warnings.simplefilter("error")
            x = co.periodic_recurrence(a, b)
        assert x[0] == pytest.approx(b[-1], abs=1e-12)            # x_0 = a_30 x_30 + b_30 ≈ b_30
        np.testing.assert_allclose(_loop(a, b, x[0])[1:], np.append(x[1:], x[0]), rtol=1e-10, atol=1e-12)


def test_periodic_recurrence_with_zero_factors_by_hand():
    # x1 = 0.5 x0 + 1, x2 = 0 x1 + 2 = 2, x3 = 0.5·2 + 3 = 4, x0 = 0.7·4 + 4 = 6.8, x1 = 4.4;
    # a row with two zero factors: x1 = 1, x2 = 0, x3 = 2, x0 = 0.2·2 − 1 = −0.6.
    a = np.array([[0.5, 0.0, 0.5, 0.7], [0.0, 0.0, -0.3, 0.2]])
    b = np.array([[1.0, 2.0, 3.0, 4.0], [1.0, 0.0, 2.0, -1.0]])
    np.testing.assert_allclose(co.periodic_recurrence(a, b), [[6.8, 4.4, 2.0, 4.0], [-0.6, 1.0, 0.0, 2.0]],
                               rtol=1e-12, atol=1e-15)


def test_periodic_affine_recurrence_is_the_periodic_orbit_of_the_loop():
    a = 0.4 * RNG.normal(size=(37, 2, 2))
    b = RNG.normal(size=(37, 2))
    x = co.periodic_affine_recurrence(a, b)
    np.testing.assert_allclose(_loop(a, b, x[0])[1:], np.vstack([x[1:], x[:1]]), atol=1e-12)


def test_periodic_next_is_a_roll():
    x = np.arange(24.0).reshape(2, 4, 3)
    np.testing.assert_array_equal(co.periodic_next(x), np.roll(x, -1, -1))
    np.testing.assert_array_equal(co.periodic_next(x, axis=-2), np.roll(x, -1, -2))


# --------------------------------------------------------------- cubics and extremes

def test_hermite_coefficients_are_the_hermite_cubic():
    t0, t1, f0, f1, h = RNG.normal(size=(5, 10))
    s = np.linspace(0.0, 1.0, 11)[:, None]
    c = co.hermite_coefficients(t0, t1, f0, f1, h)
    np.testing.assert_allclose(c[..., 0] + s * (c[..., 1] + s * (c[..., 2] + s * c[..., 3])),
                               co.hermite_cubic(t0, t1, f0, f1, h, s), atol=1e-12)
    # values and slopes at the ends
    np.testing.assert_allclose(co.hermite_cubic(t0, t1, f0, f1, h, 1.0), t1, atol=1e-12)
    np.testing.assert_allclose(c[..., 1] / h, f0, rtol=1e-12)


def test_cubic_extremes_match_dense_sampling():
    # A periodic piecewise cubic (each step ends where the next starts), four of them.
    t, fs, fe, h = RNG.normal(size=(4, 4, 30))
    coefficients = co.hermite_coefficients(t, co.periodic_next(t), fs, fe, np.abs(h) + 0.5)
    low, high = co.cubic_extremes(coefficients)
    s = np.linspace(0.0, 1.0, 20001)[:, None, None]
    dense = sum(coefficients[..., m] * s**m for m in range(4))               # (S, 4, 30)
    np.testing.assert_allclose(low, dense.min(axis=(0, 2)), atol=1e-8)
    np.testing.assert_allclose(high, dense.max(axis=(0, 2)), atol=1e-8)
    assert np.all(low <= dense.min(axis=(0, 2)) + 1e-12)


def test_newton_stopping_test():
    assert co.newton_converged(1e-8, np.inf, 1e-7)
    assert not co.newton_converged(1e-3, np.inf, 1e-7)              # nothing to extrapolate from yet
    assert co.newton_converged(1e-4, 1e-1, 1e-7)                    # next ≈ 1e-12/1e-2 = 1e-10
    assert not co.newton_converged(1e-4, 1e-3, 1e-7)                # next ≈ 1e-6
    assert not co.newton_converged(2e-2, 1.0, 1e-5)                 # quadratic regime only below 1e-2 K


def test_hermite_simpson_solves_a_constant_load_exactly():
    # Q constant: T ≡ (Q/σA)^(1/4) whatever the guess.
    h = np.full(16, 100.0)
    q = np.full(16, 15.9)
    sigma_area, cap = np.array(3e-9), np.array(921.6)
    t, tm, fs, fe = co.hermite_simpson(h, q, q, q, sigma_area, cap, np.array(250.0))
    np.testing.assert_allclose(t, (15.9 / 3e-9) ** 0.25, rtol=1e-12)
    np.testing.assert_allclose(fs, 0.0, atol=1e-12)


# ------------------------------------------------------------------ the step bound

def test_refined_steps_keeps_eight_steps_per_time_constant():
    assert co.refined_steps(128, 6000.0, 3900.0, "x") == 128
    assert co.refined_steps(128, 6000.0, 2.0, "x") == 24000
    with pytest.raises(ValueError, match=r"radius 1e\+11 m .* 4096"):
        co.refined_steps(128, 1e10, 3900.0, "radius 1e+11 m and heat_capacity 921.6 J/K")
    with pytest.raises(ValueError, match=r"steps must lie in \[8, 32768\]"):
        co.check_steps(1e9)


@pytest.mark.parametrize("call", [
    lambda: ct.periodic_temperature(SC, 1e11, 0.0),
    lambda: ct.extremes_vs_beta(SC, 1e11, [0.0, 0.5]),
    lambda: ct.periodic_temperature(SC, R, 0.0, heat_capacity=1e-3),
    lambda: two_node_periodic(SC, 1e11, 0.0, 460.8, 460.8, 0.02, 0.003),
    lambda: two_node_periodic(SC, R, 0.0, 1e-3, 460.8, 0.02, 0.003),
    lambda: two_node_extremes_vs_beta(SC, 1e11, [0.0], 460.8, 460.8, 0.02, 0.003),
])
def test_an_orbit_of_months_or_a_tiny_heat_capacity_is_refused_at_once(call):
    # P/τ in the millions would need tens of millions of steps (minutes, gigabytes).
    started = time.perf_counter()
    with pytest.raises(ValueError, match=r"heat_capacity .* J/K give an orbit period P = .* time constants"):
        call()
    assert time.perf_counter() - started < 2.0


def test_a_long_but_reasonable_orbit_still_solves():
    # Beyond the Moon (1e9 m, P = 36 days): 22681 steps, the Earth's loads nearly gone.
    p = ct.periodic_temperature(SC, 1e9, 0.0)
    assert len(p.time) - 1 > co.PERIODIC_STEPS and np.isfinite(p.temperature).all()


# ------------------------------------------------------------ sweeps need a β

def test_empty_beta_sweeps_are_refused():
    for call in (lambda: ct.extremes_vs_beta(SC, R, np.array([])),
                 lambda: two_node_extremes_vs_beta(SC, R, np.array([]), 460.8, 460.8, 0.02, 0.003)):
        with pytest.raises(ValueError, match=r"betas must hold at least one beta angle, rad in \[-pi/2, pi/2\]"):
            call()
    orbit = ct.CircularOrbit(R, np.radians(98.0), np.radians(184.0))
    for call in (lambda: ct.yearly_extremes(SC, orbit, dt.datetime(2019, 4, 19), []),
                 lambda: two_node_year(SC, orbit, dt.datetime(2019, 4, 19), [])):
        with pytest.raises(ValueError, match="days must be a number or a non-empty 1-D array"):
            call()


# --------------------------------------------------------- one machinery for both

def test_both_models_collocate_on_the_same_steps():
    single = ct.periodic_temperature(SC, R, 0.5)
    two = two_node_periodic(SC, R, 0.5, 460.8, 460.8, 1e3, 0.0)
    np.testing.assert_array_equal(single.true_anomaly, two.true_anomaly)
    points = ct.load_breakpoints(SC, R, 0.5)
    start, _, _ = co.step_grid(points, co.PERIODIC_STEPS)
    np.testing.assert_array_equal(single.true_anomaly[:-1], start)


def test_no_module_imports_another_modules_private_names():
    root = pathlib.Path(ct.__file__).parent
    offenders = []
    for path in root.rglob("*.py"):
        for node in ast.walk(ast.parse(path.read_text())):
            if isinstance(node, ast.ImportFrom) and node.level > 0 and node.module not in (None, "_validation"):
                offenders += [f"{path.name}: {node.module}.{a.name}" for a in node.names
                              if a.name.startswith("_") and not a.name.startswith("__")]
    assert not [o for o in offenders if o.split(": ")[1].split(".")[0] in ("thermal", "orbit_load", "collocation")]


def test_hermite_simpson_meets_its_collocation_equations():
    # A varying load on 64 steps: the returned nodes, midpoints and rates satisfy the
    # Hermite–Simpson equations of the docstring to rounding, with f = (Q − σA T⁴)/C.
    n, c, sigma_area = 64, 921.6, 5.670374419e-8 * 0.05
    h = np.full(n, 5966.0 / n)
    nu = 2 * np.pi * np.arange(n + 1) / n
    q_of = lambda x: 16.0 + 12.0 * np.cos(x) + 3.0 * np.sin(2 * x)          # noqa: E731
    qs, qe, qm = q_of(nu[:-1]), q_of(nu[1:]), q_of(0.5 * (nu[:-1] + nu[1:]))
    t, tm, fs, fe = co.hermite_simpson(h, qs, qm, qe, np.array(sigma_area), np.array(c), np.array(270.0),
                                       tolerance=1e-10)
    te = np.roll(t, -1)
    np.testing.assert_allclose(fs, (qs - sigma_area * t**4) / c, rtol=1e-13)
    np.testing.assert_allclose(fe, (qe - sigma_area * te**4) / c, rtol=1e-13)
    np.testing.assert_allclose(tm, 0.5 * (t + te) + h * (fs - fe) / 8, rtol=1e-14)
    fm = (qm - sigma_area * tm**4) / c
    residual = te - t - h * (fs + 4 * fm + fe) / 6
    assert np.abs(residual).max() < 1e-9
    assert np.ptp(t) > 5.0


def test_periodic_next_along_any_axis_is_a_roll():
    x = np.arange(24.0).reshape(2, 3, 4)
    for axis in (0, 1, 2, -1, -2):
        np.testing.assert_array_equal(co.periodic_next(x, axis), np.roll(x, -1, axis))


def test_the_step_and_period_limits_say_what_they_allow():
    with pytest.raises(ValueError) as error:
        co.check_steps(4)
    assert str(error.value) == f"steps must lie in [8, {co.MAX_STEPS}] steps per orbit, got 4"
    with pytest.raises(ValueError) as error:
        ct.periodic_temperature(ct.libertad2(), 1e11, 0.0)
    message = str(error.value)
    assert message.startswith("radius 1e+11 m and heat_capacity 921.6 J/K give an orbit period P = 9.952e+09 s")
    assert message.endswith("(an orbit this long is no longer under the Earth's albedo and infrared)")
