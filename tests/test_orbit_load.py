"""The heat load along an orbit (orbit_load.py): its breakpoints, against the heat loads
of fluxes.py sampled directly, the albedo interpolant and its mirror sampling, the
one-sided solar load at the eclipse edges, and Q0 (Eq 29) in closed form."""

import numpy as np
import pytest

import cubesat_thermal as ct
from cubesat_thermal import constants as k
from cubesat_thermal.environment import Environment
from cubesat_thermal.orbit_load import load_breakpoints, load_geometry, orbit_heat_load, solar_mean
from cubesat_thermal.spacecraft import cubesat, libertad2
from cubesat_thermal.thermal import periodic_temperature, transient_temperature

R = 7110e3
XI = np.arcsin(k.EARTH_RADIUS / R)
PERIOD = ct.CircularOrbit(R).period


def test_breakpoints_at_beta_0_are_the_papers_five_subintervals():
    points = np.degrees(load_breakpoints(ct.libertad2(), R, 0.0))
    xi = np.degrees(XI)
    np.testing.assert_allclose(points, [0, 90, 180 - xi, 180 + xi, 270, 360], atol=1e-9)


@pytest.mark.parametrize("beta_deg", [20.0, 50.0, 63.0, 70.0, 90.0, -40.0])
def test_breakpoints_are_the_eclipse_edges_and_the_face_terminators(beta_deg):
    beta = np.radians(beta_deg)
    points = load_breakpoints(ct.libertad2(), R, beta)[1:-1]
    edge = np.isclose(np.cos(beta) * np.cos(points), -np.cos(XI), atol=1e-12)
    assert edge.sum() == (2 if abs(beta) < XI else 0)
    # Every other point is where a face's n·s changes sign, outside the eclipse.
    inside = np.cos(beta) * np.cos(points[~edge]) < -np.cos(XI)
    assert not inside.any()
    if abs(beta_deg) == 90.0:
        assert points.size == 0
    else:   # top/bottom at 90° and 270°, front/rear at 180° (if lit)
        assert np.allclose(np.sort(np.degrees(points[~edge]))[:1], [90.0])


@pytest.mark.parametrize("beta_deg", [0.0, 35.0, 63.0, 75.0, 90.0])
def test_orbit_heat_load_reproduces_heat_loads(beta_deg):
    sc, beta = ct.libertad2(), np.radians(beta_deg)
    load = orbit_heat_load(sc, R, beta)
    nu = np.radians(np.arange(0.25, 360.0, 0.5))       # off the breakpoints
    direct = ct.heat_loads(sc, R, beta, nu)
    np.testing.assert_allclose(load.solar(nu), direct.solar.sum(1), atol=1e-9)
    assert np.abs(load.albedo(nu) - direct.albedo.sum(1)).max() < 2e-3      # 65-sample interpolant
    assert load.earth_ir == pytest.approx(direct.earth_ir.sum(1)[0], rel=1e-12)
    np.testing.assert_allclose(load(nu), direct.total, atol=2e-3)


def test_albedo_interpolant_converges_with_samples():
    sc = ct.libertad2()
    nu = np.radians(np.arange(0.1, 360.0, 0.3))
    truth = ct.heat_loads(sc, R, 0.0, nu).albedo.sum(1)
    errors = [np.abs(orbit_heat_load(sc, R, 0.0, albedo_samples=m).albedo(nu) - truth).max() for m in (33, 65, 257)]
    assert errors[0] > errors[1] > errors[2]
    assert errors[1] < 2e-3 and errors[2] < 2e-5


def test_mirror_half_sampling_of_the_albedo_is_exact():
    # A box's faces pair up under ν → −ν, so only ν in [0, π] is computed; a spacecraft
    # without the rear face has no such pairing and is sampled all round.
    from cubesat_thermal.attitude import face_normals_local
    from cubesat_thermal.fourier import trigonometric_interpolant
    from cubesat_thermal.orbit_load import _mirror_partners, load_geometry
    box = ct.libertad2()
    no_rear = ct.Spacecraft(box.faces[:5])
    assert _mirror_partners(face_normals_local(box)) is not None
    assert _mirror_partners(face_normals_local(no_rear)) is None
    nu = np.arange(65) * 2 * np.pi / 65
    for sc in (box, no_rear):
        for beta in (0.0, 0.7, -1.2):
            geometry = load_geometry(sc, R, beta, 65)
            direct = ct.load_factors(sc, R, beta, nu)
            cosine, sine = trigonometric_interpolant(direct.albedo)
            np.testing.assert_allclose(geometry.albedo_cosine, cosine.T, atol=1e-12)
            np.testing.assert_allclose(geometry.albedo_sine, sine.T, atol=1e-12)
            np.testing.assert_allclose(geometry.earth_ir, direct.earth_ir[0], atol=1e-15)
    # and the five-faced craft goes through the solvers as well
    p = periodic_temperature(no_rear, R, 0.3)
    _, transient = transient_temperature(no_rear, R, 0.3, 31 * PERIOD, p.t0, times=30 * PERIOD + p.time)
    assert np.abs(transient - p.temperature).max() < 0.01


def test_solar_load_is_one_sided_at_the_eclipse_edges():
    load = orbit_heat_load(ct.libertad2(), R, 0.0)
    entry = np.pi - XI
    j = load.piece(entry)                                  # the eclipse piece starts here
    assert load.solar(entry, piece=j) == 0.0
    assert load.solar(entry, piece=j - 1) > 14.0            # the ~15 W jump


def test_q0_is_exact_at_the_paper_parameters():
    sc = ct.libertad2()
    load = orbit_heat_load(sc, R, 0.0)
    a = dict(zip(sc.face_names, sc.absorptivity * sc.areas))
    solar = k.SOLAR_CONSTANT / (2 * np.pi) * (2 * a["top"] + 2 * a["bottom"] * (1 - np.sin(XI))
                                              + (a["front"] + a["rear"]) * (1 + np.cos(XI)))
    nu = np.arange(8000) * 2 * np.pi / 8000               # the albedo is continuous: spectral
    albedo = ct.heat_loads(sc, R, 0.0, nu).albedo.sum(1).mean()
    q0 = solar + albedo + ct.heat_loads(sc, R, 0.0, [0.0]).earth_ir.sum()
    assert load.mean == pytest.approx(q0, abs=1e-6)
    assert load.mean == pytest.approx(15.916181, abs=2e-6)


@pytest.mark.parametrize("beta_deg", [0.0, 40.0, 75.0])
def test_solar_mean_is_the_integral_of_the_solar_load(beta_deg):
    load = orbit_heat_load(ct.libertad2(), R, np.radians(beta_deg))
    # Gauss-Legendre on each piece (the solar load is smooth there) against the closed form.
    x, w = np.polynomial.legendre.leggauss(8)
    a, b = load.breakpoints[:-1, None], load.breakpoints[1:, None]
    nu = 0.5 * (a + b) + 0.5 * (b - a) * x
    piece = np.broadcast_to(np.arange(len(a))[:, None], nu.shape)
    integral = np.sum(0.5 * (b - a) * w * load.solar(nu, piece)) / (2 * np.pi)
    assert solar_mean(load.solar_coefficients, load.breakpoints) == pytest.approx(integral, rel=1e-13)
    assert load.mean == pytest.approx(integral + load.albedo_cosine[0] + load.earth_ir, rel=1e-13)


def test_geometry_serves_several_finishes_as_the_single_loads_do():
    from cubesat_thermal.collocation import step_grid
    crafts = [ct.libertad2(eps_u=e, alpha_u=a) for e, a in ((0.05, 0.5), (0.5, 0.3))]
    geometry = load_geometry(crafts[0], R, 0.4)
    alpha = np.array([c.absorptivity for c in crafts])
    eps = np.array([c.emissivity for c in crafts])
    start, width, piece = step_grid(geometry.breakpoints, 64)
    q = geometry.step_loads(alpha, eps, start, width, piece)
    for i, craft in enumerate(crafts):
        load = geometry.load(craft)
        assert geometry.mean(alpha, eps)[i] == pytest.approx(load.mean, rel=1e-14)
        for j, s in enumerate((0.0, 0.5, 1.0)):
            np.testing.assert_allclose(q[i, :, j], load(start + s * width, piece), rtol=1e-12, atol=1e-12)


def test_eclipse_half_angle_cosine_is_cos_xi():
    assert ct.orbit.eclipse_half_angle_cosine(R) == pytest.approx(np.cos(XI), rel=1e-15)
    assert ct.CircularOrbit(R).eclipse_half_angle_cosine == ct.orbit.eclipse_half_angle_cosine(R)
    with pytest.raises(ValueError, match="radius"):
        ct.orbit.eclipse_half_angle_cosine(6000e3)


def test_sampled_load_steps_at_the_eclipse_edges():
    load = orbit_heat_load(ct.libertad2(), R, 0.0)
    nu, q = load.sampled(samples_per_degree=4)
    assert nu.shape == q.shape
    assert nu[0] == 0.0 and nu[-1] == pytest.approx(2 * np.pi)
    assert np.all(np.diff(nu) >= 0.0)
    assert np.degrees(np.diff(nu)).max() <= 0.25 + 1e-12                  # 4 samples a degree
    pieces = len(load.breakpoints) - 1
    assert len(nu) - len(np.unique(nu)) == pieces - 1                     # each inner breakpoint twice
    nu_pieces, piece = load.sampled_pieces(4)
    np.testing.assert_array_equal(nu_pieces, nu)
    np.testing.assert_array_equal(np.unique(piece), np.arange(pieces))
    np.testing.assert_allclose(q, load(nu, piece=piece), rtol=1e-14)
    # At eclipse entry (180° − ξ) the sunlit side carries Q_S, the shadowed side none.
    entry = np.pi - np.arcsin(k.EARTH_RADIUS / R)
    at = np.flatnonzero(np.isclose(nu, entry))
    assert len(at) == 2
    before, after = q[at]
    assert before - after == pytest.approx(float(load.solar(entry, piece=piece[at[0]])), rel=1e-12)
    assert before - after > 1.0
    coarse, _ = load.sampled(samples_per_degree=0.5)
    assert len(coarse) < len(nu)
    for bad in (0, -1.0, float("nan"), "4", None):
        with pytest.raises(ValueError, match="samples_per_degree"):
            load.sampled(bad)


def test_kept_geometry_is_the_one_built_afresh_and_keyed_by_all_it_depends_on():
    from cubesat_thermal.orbit_load import _GEOMETRIES, clear_geometry_cache

    craft = libertad2()
    first = load_geometry(craft, 7110e3, 0.3)
    assert load_geometry(libertad2(eps_u=0.7, alpha_u=0.9), 7110e3, 0.3) is first    # optics are not in the key
    clear_geometry_cache()
    fresh = load_geometry(craft, 7110e3, 0.3)
    assert fresh is not first
    for name in ("breakpoints", "solar", "albedo_cosine", "albedo_sine", "earth_ir"):
        assert np.array_equal(getattr(fresh, name), getattr(first, name))
    # Each thing the geometry depends on makes a new entry.
    others = [load_geometry(craft, 7000e3, 0.3), load_geometry(craft, 7110e3, 0.31),
              load_geometry(craft, 7110e3, 0.3, albedo_samples=129),
              load_geometry(craft, 7110e3, 0.3, environment=Environment.hot()),
              load_geometry(cubesat(units=(1, 1, 2)), 7110e3, 0.3)]
    assert len({id(g) for g in others + [fresh]}) == 6 and len(_GEOMETRIES) == 6
    with pytest.raises(ValueError):                     # kept arrays cannot be changed in place
        fresh.solar[0, 0, 0] = 1.0
    assert craft.areas.flags.writeable                  # the spacecraft's own arrays are untouched


@pytest.mark.parametrize("samples, message", [
    (8, "albedo_samples must lie in [9, inf), got 8"),
    (10, "albedo_samples must be an odd integer >= 9, got 10"),
    (9.5, "albedo_samples must be an odd integer >= 9, got 9.5"),
])
def test_bad_albedo_samples_messages_in_full(samples, message):
    with pytest.raises(ValueError) as error:
        ct.orbit_heat_load(ct.libertad2(), 7110e3, 0.0, samples)
    assert str(error.value) == message


@pytest.mark.parametrize("bad", [0, -1.0, np.nan, "4", None])
def test_bad_samples_per_degree_message(bad):
    load = ct.orbit_heat_load(ct.libertad2(), 7110e3, 0.0)
    with pytest.raises(ValueError) as error:
        load.sampled_pieces(bad)
    assert str(error.value) == f"samples_per_degree must be a positive number, got {bad!r}"


def test_sampled_pieces_default_to_four_samples_a_degree():
    load = ct.orbit_heat_load(ct.libertad2(), 7110e3, 0.0)
    nu, piece = load.sampled_pieces()
    for j in range(len(load.breakpoints) - 1):
        step = np.degrees(np.diff(nu[piece == j]))
        width = np.degrees(load.breakpoints[j + 1] - load.breakpoints[j])
        assert nu[piece == j][0] == load.breakpoints[j] and nu[piece == j][-1] == load.breakpoints[j + 1]
        assert np.all(step <= 0.25 + 1e-12)
        if width > 5.0:
            assert np.all(step > 0.24)


def _lopsided():
    """Libertad 2 with a dark front and a bright rear: Q(ν) is no longer even in ν."""
    import dataclasses

    faces = [dataclasses.replace(f, absorptivity={"front": 0.9, "rear": 0.1}.get(f.name, f.absorptivity))
             for f in ct.libertad2().faces]
    return ct.Spacecraft(tuple(faces))


@pytest.mark.parametrize("attitude", ["nadir", "sun"])
def test_the_orbit_load_is_the_direct_heat_load_for_an_uneven_box(attitude):
    # OrbitHeatLoad against heat_loads evaluated face by face at each ν: the solar part
    # exactly, the albedo (and a varying Earth IR) within their interpolants' error.
    sc, beta = _lopsided(), 0.5
    load = orbit_heat_load(sc, R, beta, attitude=attitude)
    nu = np.radians(np.arange(0.5, 360.0, 7.0))
    direct = ct.heat_loads(sc, R, beta, nu, attitude=attitude)
    np.testing.assert_allclose(load.solar(nu), direct.solar.sum(axis=1), rtol=0, atol=1e-9)
    np.testing.assert_allclose(load.albedo(nu), direct.albedo.sum(axis=1), rtol=0, atol=2e-3)
    np.testing.assert_allclose(load(nu), direct.total, rtol=0, atol=3e-3)
    odd = load.albedo(nu) - load.albedo(-nu)
    assert np.abs(odd).max() > 0.05                               # the sine terms matter here


def test_the_orbit_load_is_computed_in_double_precision():
    load = orbit_heat_load(_lopsided(), R, 0.5, attitude="sun")
    nu32 = np.radians(np.arange(1.0, 360.0, 13.0)).astype(np.float32)
    nu64 = nu32.astype(np.float64)
    for f in (load, load.solar, load.albedo, load.earth_ir_variation, load.piece):
        np.testing.assert_array_equal(f(nu32), f(nu64))


def test_an_anomaly_that_rounds_to_two_pi_is_in_the_last_piece():
    load = orbit_heat_load(ct.libertad2(), R, 0.0)
    assert np.mod(-1e-17, 2 * np.pi) == 2 * np.pi
    assert load.piece(-1e-17) == len(load.breakpoints) - 2
    assert float(load(-1e-17)) == pytest.approx(float(load(2 * np.pi - 1e-9)), abs=1e-6)


def test_sampled_defaults_to_four_samples_a_degree():
    load = ct.orbit_heat_load(ct.libertad2(), 7110e3, 0.0)
    nu, q = load.sampled()
    widths = np.diff(np.degrees(load.breakpoints))
    # max(2, ⌈4Δ⌉ + 1) samples on a piece of Δ degrees, Δ = 90, 26.2, 127.6, 26.2, 90 here.
    assert len(nu) == len(q) == sum(max(2, int(np.ceil(4 * w)) + 1) for w in widths)
    step = np.degrees(np.diff(nu))
    step = step[step > 0]
    assert np.all(step <= 0.25 + 1e-12) and np.all(step > 0.249)


def test_load_geometry_check_names_the_spacecraft():
    geometry = load_geometry(ct.libertad2(), R, 0.0)
    with pytest.raises(ValueError) as error:
        geometry.check(3.0)
    assert str(error.value) == "spacecraft must be a Spacecraft (see libertad2()), got float"
    with pytest.raises(ValueError) as error:
        geometry.check(3.0, "spacecraft[2]")
    assert str(error.value) == "spacecraft[2] must be a Spacecraft (see libertad2()), got float"


def test_harvested_power_is_the_sunlight_on_the_cells_times_their_fraction():
    # f_c η times the solar and albedo factors of each face (heat_loads per unit α: the
    # load factors), no Earth IR, against load_factors face by face at each ν.
    sc, beta = ct.libertad2(), 0.3
    harvested = load_geometry(sc, R, beta).harvested(sc)
    nu = np.radians(np.arange(0.5, 360.0, 11.0))
    factors = ct.load_factors(sc, R, beta, nu)
    expected = (factors.solar + factors.albedo) @ sc.electric_fraction
    assert np.max(expected) > 1.0
    np.testing.assert_allclose(harvested(nu), expected, rtol=0, atol=2e-3)
    assert harvested.earth_ir == 0.0
    assert harvested.effective_area == sc.a_eff


def _sign_changes(normal, beta):
    """Where n̂·ŝ(ν) changes sign over the orbit (a face's terminator), rad, found on a
    fine grid and refined by bisection: an independent list of the load's kinks."""
    from scipy.optimize import brentq

    def dot(nu):
        return float(ct.sun_direction_local(beta, [nu])[0] @ normal)

    grid = np.linspace(0.0, 2 * np.pi, 3601)
    values = np.array([dot(nu) for nu in grid])
    return [brentq(dot, a, b, xtol=1e-14) for a, b, va, vb in zip(grid[:-1], grid[1:], values[:-1], values[1:])
            if va * vb < 0]


@pytest.mark.parametrize("beta", [0.0, 0.4, -0.9, 1.3])
def test_breakpoints_are_the_terminators_and_the_eclipse_of_a_tilted_box(beta):
    # A box turned about its velocity axis and about the orbit normal: each pair of
    # opposite faces shares its two terminators, and no two pairs share one.
    from cubesat_thermal.attitude import face_normals_local
    from cubesat_thermal.orbit_load import _breakpoints

    turn_a, turn_b = np.radians(20.0), np.radians(35.0)
    sc = libertad2()
    normals = face_normals_local(sc)
    rot_x = np.array([[1, 0, 0], [0, np.cos(turn_a), -np.sin(turn_a)], [0, np.sin(turn_a), np.cos(turn_a)]])
    rot_y = np.array([[np.cos(turn_b), 0, np.sin(turn_b)], [0, 1, 0], [-np.sin(turn_b), 0, np.cos(turn_b)]])
    turned = normals @ (rot_y @ rot_x).T
    half = float(ct.eclipse_half_arc(R, beta))
    # the whole box, then three faces alone (no opposite face to share a terminator with)
    for normals in (turned, turned[[0, 2, 3]], np.array([[0.3, 0.2, 0.9]]) / np.linalg.norm([0.3, 0.2, 0.9])):
        points = _breakpoints(normals, R, beta)
        expected = [0.0, 2 * np.pi] + ([np.pi - half, np.pi + half] if half > 0 else [])
        for n in normals:
            expected += [nu for nu in _sign_changes(n, beta) if not (half > 0 and np.pi - half < nu < np.pi + half)]
        expected = np.sort(expected)
        expected = expected[np.concatenate([[True], np.diff(expected) > 1e-9])]     # opposite faces: one point
        assert len(points) == len(expected) and len(points) >= 4
        np.testing.assert_allclose(points, expected, rtol=0, atol=1e-9)


def test_a_piece_narrower_than_a_sample_gets_its_two_ends():
    load = ct.orbit_heat_load(ct.libertad2(), R, 0.0)
    nu, piece = load.sampled_pieces(0.001)                # 0.001 samples a degree: far fewer than a piece's width
    counts = np.bincount(piece)
    np.testing.assert_array_equal(counts, 2)
    np.testing.assert_array_equal(nu[0::2], load.breakpoints[:-1])


def test_the_geometry_cache_keeps_exactly_its_size(monkeypatch):
    from cubesat_thermal import orbit_load

    monkeypatch.setattr(orbit_load, "GEOMETRY_CACHE_SIZE", 3)
    craft = libertad2()
    first = [load_geometry(craft, R, beta) for beta in (0.1, 0.2, 0.3)]
    assert len(orbit_load._GEOMETRIES) == 3
    assert all(load_geometry(craft, R, beta) is g for beta, g in zip((0.1, 0.2, 0.3), first))
    load_geometry(craft, R, 0.4)                          # the least recently used one goes
    assert len(orbit_load._GEOMETRIES) == 3
    assert load_geometry(craft, R, 0.1) is not first[0]


def test_mirrored_faces_of_unequal_area_keep_their_own_albedo():
    # Front and rear mirror each other; give the rear twice the area (a Spacecraft need
    # not be a box): the albedo filled in from the mirror must be scaled by the areas.
    import dataclasses

    faces = tuple(dataclasses.replace(f, area=2 * f.area) if f.name == "rear" else f for f in libertad2().faces)
    sc = ct.Spacecraft(faces)
    load = orbit_heat_load(sc, R, 0.3)
    nu = np.radians(np.arange(1.0, 360.0, 9.0))
    direct = ct.heat_loads(sc, R, 0.3, nu)
    np.testing.assert_allclose(load.albedo(nu), direct.albedo.sum(axis=1), rtol=0, atol=2e-3)


def test_a_sun_pointing_geometry_is_kept_per_face_on_the_sun():
    craft = libertad2()
    left = load_geometry(craft, R, 0.3, attitude="sun:left")
    top = load_geometry(craft, R, 0.3, attitude="sun:top")
    assert top is not left and not np.array_equal(top.solar, left.solar)
    assert load_geometry(craft, R, 0.3, attitude="sun:left") is left


def test_the_albedo_of_many_anomalies_is_kept_and_stays_right():
    from cubesat_thermal import orbit_load

    load = orbit_heat_load(libertad2(), R, 0.3)
    k_ = np.arange(len(load.albedo_cosine))

    def series(nu):
        return np.cos(nu[:, None] * k_) @ load.albedo_cosine + np.sin(nu[:, None] * k_) @ load.albedo_sine

    orbit_load._KEPT_ALBEDO.clear()
    for shift in range(6):                                 # six arrays of 4096 anomalies: the last four kept
        nu = np.linspace(0.0, 2 * np.pi, 4096) + 1e-3 * shift
        first, again = load.albedo(nu), load.albedo(nu)
        np.testing.assert_allclose(first, series(nu), rtol=0, atol=1e-12)
        np.testing.assert_array_equal(again, first)
        again[0] += 1.0                                    # a copy: changing it changes nothing kept
        np.testing.assert_array_equal(load.albedo(nu), first)
    assert len(orbit_load._KEPT_ALBEDO) == 4


SKIES = [Environment.paper(), Environment.hot(), Environment.paper_beta_corrected(),
         *ct.design_environments(np.radians(98.0), 1800.0).values()]


@pytest.mark.parametrize("attitude", ["nadir", "sun", "tumbling"])
def test_a_sky_scales_the_unit_sky_geometry_as_if_built_in_that_sky(attitude):
    """Every kept geometry is the unit-sky one scaled by I_s, γ(β) I_s and I_E; built
    directly in each sky (the albedo taken at β) it is the same to rounding."""
    from cubesat_thermal.attitude import resolve_attitude
    from cubesat_thermal.orbit_load import _geometry, clear_geometry_cache

    craft = cubesat(units=(1, 2, 3), cells={"top": 0.6})
    clear_geometry_cache()
    for sky in SKIES:
        for beta in (0.0, 0.5, -1.2):
            kept = load_geometry(craft, R, beta, environment=sky, attitude=attitude)
            direct = _geometry(craft.areas.copy(), craft.normals.copy(), resolve_attitude(attitude, craft, beta), R,
                               beta, 65, sky.at_beta(beta))
            for name in ("breakpoints", "solar", "albedo_cosine", "albedo_sine", "earth_ir", "earth_ir_cosine",
                         "earth_ir_sine"):
                a, b = getattr(kept, name), getattr(direct, name)
                if b is None:
                    assert a is None
                else:
                    np.testing.assert_allclose(a, b, rtol=1e-13, atol=1e-10, err_msg=name)     # W per unit α, ε


@pytest.mark.parametrize("attitude", ["nadir", "sun", "tumbling"])
def test_geometries_of_a_sweep_are_the_single_ones_and_their_loads_the_orbit_loads(attitude):
    """load_geometries (built together) gives load_geometry's arrays at each β, and
    sweep_step_loads / sweep_means give each finish's OrbitHeatLoad at the steps' nodes
    and its Q0 (evaluated independently: the albedo series summed term by term, the
    solar part by solar_mean)."""
    from cubesat_thermal.collocation import step_grid
    from cubesat_thermal.orbit_load import clear_geometry_cache, load_geometries, sweep_means, sweep_step_loads

    crafts = [libertad2(), libertad2(eps_u=0.6, alpha_u=0.2)]
    betas = np.radians([-70.0, 0.0, 18.5, 55.0, 63.0, 80.0])
    sky = Environment.paper_beta_corrected()
    clear_geometry_cache()
    together = load_geometries(crafts[0], R, betas, environment=sky, attitude=attitude)
    clear_geometry_cache()
    alone = [load_geometry(crafts[0], R, b, environment=sky, attitude=attitude) for b in betas]
    for a, b in zip(together, alone, strict=True):
        for name in ("breakpoints", "solar", "albedo_cosine", "albedo_sine", "earth_ir"):
            np.testing.assert_allclose(getattr(a, name), getattr(b, name), rtol=1e-13, atol=1e-13)
    alpha = np.array([c.absorptivity for c in crafts])
    eps = np.array([c.emissivity for c in crafts])
    grids = [step_grid(g.breakpoints, 96) for g in together]
    steps = sweep_step_loads(together, alpha, eps, grids)                          # (S, B, n, 3)
    means = sweep_means(together, alpha, eps)
    assert steps.shape == (2, len(betas), 96, 3)
    for j, (g, (start, width, piece)) in enumerate(zip(together, grids, strict=True)):
        at = start[:, None] + np.array([0.0, 0.5, 1.0]) * width[:, None]
        for s, craft in enumerate(crafts):
            load = g.load(craft)
            expected = load(at, piece=np.broadcast_to(piece[:, None], at.shape))
            np.testing.assert_allclose(steps[s, j], expected, rtol=1e-12, atol=1e-10)
            assert means[s, j] == pytest.approx(load.mean, rel=1e-13)
