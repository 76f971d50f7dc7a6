"""Properties of the view factors that follow from the geometry, derived in the docstrings.

Fully lit cap. Where the whole visible cap is sunlit, cos b_E = n̂_E·ŝ never clips, so
Eq 22 is linear in ŝ: F̃(ŝ) = V·ŝ with V = ∫ cos a_E cos a_i⁺ n̂_E /(π ρ²) dS. For a face
whose visible region is symmetric under the mirror x → −x (along-track), V has no
x-component; at β = 0, ŝ = (−sin ν, 0, cos ν), so F̃(ν) = V_z cos ν = F̃(0) cos ν. That
holds for the bottom, left and right faces, for |ν| ≤ 90° − θ_M.
"""

import numpy as np
import pytest

import cubesat_thermal as ct
from cubesat_thermal import constants as k

R = 7110e3
THETA_M = np.arccos(k.EARTH_RADIUS / R)


@pytest.mark.parametrize("radius", [6478e3, 7110e3, 9000e3, 20000e3, 60000e3])
def test_nadir_face_at_noon_is_a_one_dimensional_integral(radius):
    # Sun at the zenith, face to nadir: the integrand of Eq 22 does not depend on φ, so
    # F̃ = 2 ∫₀^θ_M sin θ cos θ (h cos θ − 1)(h − cos θ) / ρ⁴ dθ with ρ² = 1 + h² − 2h cos θ;
    # without the cos b_E = cos θ factor the same integral is Eq 16's 1/h².
    from scipy import integrate

    h = radius / k.EARTH_RADIUS
    theta_m = np.arccos(1 / h)

    def ring(theta, lit):
        rho2 = 1 + h * h - 2 * h * np.cos(theta)
        return 2 * np.sin(theta) * (h * np.cos(theta) - 1) * (h - np.cos(theta)) / rho2**2 * (
            np.cos(theta) if lit else 1.0)

    albedo = integrate.quad(ring, 0, theta_m, args=(True,), epsabs=1e-13, epsrel=1e-12)[0]
    assert integrate.quad(ring, 0, theta_m, args=(False,), epsabs=1e-13)[0] == pytest.approx(1 / h**2, rel=1e-10)
    assert float(ct.albedo_view_factor([0, 0, -1.0], [0, 0, 1.0], radius)) == pytest.approx(albedo, rel=1e-7)
    assert float(ct.earth_ir_view_factor(0.0, radius)) == pytest.approx(1 / h**2, rel=1e-12)


@pytest.mark.parametrize("normal", [[0, 0, -1.0], [0, 1.0, 0], [0, -1.0, 0]])
def test_fully_lit_cap_follows_cos_nu(normal):
    nu = np.linspace(-(np.pi / 2 - THETA_M), np.pi / 2 - THETA_M, 41)
    sun = ct.sun_direction_local(0.0, nu)
    values = ct.albedo_view_factor(np.array(normal), sun, R)
    at_noon = ct.albedo_view_factor(np.array(normal), [0, 0, 1.0], R)
    np.testing.assert_allclose(values, at_noon * np.cos(nu), rtol=1e-9)


def test_fully_lit_cap_is_linear_in_the_sun_for_any_face():
    normal = np.array([np.sin(0.7), 0.3, -np.cos(0.7)])
    normal /= np.linalg.norm(normal)
    # V from three sun directions well inside the fully lit set, then a fourth checked.
    suns = np.array([[0.0, 0.0, 1.0], [0.3, 0.0, 0.954], [0.0, 0.3, 0.954]])
    suns /= np.linalg.norm(suns, axis=1, keepdims=True)
    f = ct.albedo_view_factor(normal, suns, R)
    v = np.linalg.solve(suns, f)
    probe = np.array([-0.25, 0.2, 0.947])
    probe /= np.linalg.norm(probe)
    assert ct.albedo_view_factor(normal, probe, R) == pytest.approx(v @ probe, rel=1e-9)


def test_partly_lit_cap_is_below_the_linear_value():
    # Past 90° − θ_M the terminator cuts off the (negative) dark part, so F̃ > F̃(0) cos ν
    # while cos ν > 0, and F̃ > 0 up to 90° + θ_M although cos ν < 0 beyond 90°.
    nu = np.radians([70.0, 85.0, 100.0, 110.0])
    values = ct.albedo_view_factor([0, 0, -1.0], ct.sun_direction_local(0.0, nu), R)
    assert np.all(values > ct.albedo_view_factor([0, 0, -1.0], [0, 0, 1.0], R) * np.cos(nu))
    assert np.all(values > 0)


def test_dark_cap_gives_zero():
    nu = np.linspace(np.pi / 2 + THETA_M, 3 * np.pi / 2 - THETA_M, 25)
    for normal in ([0, 0, -1.0], [1.0, 0, 0], [0, 1.0, 0]):
        assert np.all(ct.albedo_view_factor(np.array(normal), ct.sun_direction_local(0.0, nu), R) == 0.0)


def test_face_looking_at_space_sees_nothing():
    sun = ct.sun_direction_local(0.3, np.linspace(0, 2 * np.pi, 13))
    assert np.all(ct.albedo_view_factor([0, 0, 1.0], sun, R) == 0.0)
    assert ct.earth_ir_view_factor(np.pi / 2 + np.arcsin(k.EARTH_RADIUS / R), R) == 0.0


def test_albedo_never_exceeds_the_ir_factor():
    # cos b_E ≤ 1, so F̃ ≤ F for the same face.
    tilts = np.radians([0, 30, 60, 90, 110])
    normals = np.stack([np.sin(tilts), 0 * tilts, -np.cos(tilts)], -1)
    sun = ct.sun_direction_local(0.2, np.linspace(0, 2 * np.pi, 37))
    f_alb = ct.albedo_view_factor(normals[:, None, :], sun[None, :, :], R)
    assert f_alb.shape == (5, 37)
    assert np.all(f_alb <= ct.earth_ir_view_factor(tilts, R)[:, None] + 1e-12)


def test_ir_view_factor_vectorised_and_continuous():
    tilt = np.linspace(0, np.pi, 2001)
    f = ct.earth_ir_view_factor(tilt, R)
    assert f.shape == tilt.shape
    assert np.all(np.diff(f) <= 1e-15)               # falls as the face turns away
    assert np.max(np.abs(np.diff(f))) < 2e-3         # no jump at the regime boundaries


@pytest.mark.parametrize("call, message", [
    (lambda: ct.earth_ir_view_factor(-0.1, R), "tilt must lie in [0, 3.14159] rad, got -0.1"),
    (lambda: ct.earth_ir_view_factor(0.1, 6e6),
     "radius must lie in (6.378e+06, inf) m (Earth's radius is 6378 km), got 6000000.0"),
    (lambda: ct.albedo_view_factor([0, 0, 2.0], [0, 0, 1.0], R),
     "normal must be unit vectors (length 1), got lengths np.float64(2.0)"),
    (lambda: ct.albedo_view_factor([0, 0, 1.0], [0, 1.0], R), "sun must have shape (..., 3), got shape (2,)"),
    (lambda: ct.albedo_view_factor(np.tile([0, 0, 1.0], (2, 1)), np.tile([0, 0, 1.0], (3, 1)), R),
     "normal and sun must broadcast together, got shapes (2, 3) and (3, 3)"),
    (lambda: ct.albedo_view_factor([0, 0, -1.0], [0, 0, 1.0], 6e6),
     "radius must lie in (6.378e+06, inf) m (Earth's radius is 6378 km), got 6000000.0"),
])
def test_bad_input_messages_in_full(call, message):
    with pytest.raises(ValueError) as error:
        call()
    assert str(error.value) == message


def test_ir_factor_at_the_exact_edge_of_the_full_view():
    # At tilt = 90° − η the whole disk is just in front of the face: Eq 12, cos t / h²,
    # exactly there (the partial-view formula takes over only beyond it).
    for radius in (6678e3, 7110e3, 9000e3):
        h = radius / k.EARTH_RADIUS
        edge = np.pi / 2 - np.arcsin(1.0 / h)
        assert float(ct.earth_ir_view_factor(edge, radius)) == pytest.approx(np.cos(edge) / h**2, rel=1e-12)


@pytest.mark.parametrize("radius", [6378e3 + 300e3, R, 6378e3 + 20000e3])
def test_albedo_in_blocks_is_the_albedo_in_one(radius, monkeypatch):
    """Blocks of rows (ALBEDO_BLOCK) are a matter of speed: any block gives the same view
    factors, for faces of every tilt and Suns of every zenith angle."""
    from cubesat_thermal import viewfactors

    rng = np.random.default_rng(7)
    normals, suns = (v / np.linalg.norm(v, axis=1)[:, None] for v in rng.normal(size=(2, 60, 3)))
    box = np.array([[0, 0, -1.0], [1, 0, 0], [0, 1, 0], [-1, 0, 0], [0, -1, 0], [0, 0, 1.0]])
    normals = np.concatenate([normals, box])
    monkeypatch.setattr(viewfactors, "ALBEDO_BLOCK", 10**12)
    whole = ct.albedo_view_factor(normals[:, None], suns[None], radius)
    assert np.count_nonzero(whole) > 1000                       # lit, partly lit and dark rows
    for block in (1, 97, 4000):
        monkeypatch.setattr(viewfactors, "ALBEDO_BLOCK", block)
        np.testing.assert_allclose(ct.albedo_view_factor(normals[:, None], suns[None], radius), whole,
                                   rtol=1e-13, atol=1e-16)
