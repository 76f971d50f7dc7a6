"""View factors against independent numerical integration with scipy.

The library integrates the albedo factor exactly in azimuth and by Gauss-Legendre in
the polar angle; here both directions are integrated adaptively by scipy.integrate.quad,
with the integrand written straight from Eq 13 / Eq 22 as vectors (positions, normals,
dot products), and the places where a cosine switches off passed to quad as break
points.
"""

import numpy as np
import pytest
from scipy import integrate

import cubesat_thermal as ct
from cubesat_thermal import constants as k


def _integrand(theta, phi, h, normal, sun):
    """cos a_E cos a_i⁺ [cos b_E⁺] / (π ρ²) dS/R_E² on the Earth, satellite at h ẑ."""
    r_e = np.array([np.sin(theta) * np.cos(phi), np.sin(theta) * np.sin(phi), np.cos(theta)])
    rho = np.array([0.0, 0.0, h]) - r_e
    dist = np.linalg.norm(rho)
    cos_a_e = rho @ r_e / dist
    cos_a_i = max(-(rho @ normal) / dist, 0.0)
    lit = 1.0 if sun is None else max(r_e @ sun, 0.0)
    return cos_a_e * cos_a_i * lit / (np.pi * dist**2) * np.sin(theta)


def _zero_crossings(coeff_a, coeff_b, offset):
    """Azimuths in [0, 2π] where a + b cos(φ − offset) changes sign."""
    if abs(coeff_b) < 1e-15 or abs(coeff_a / coeff_b) >= 1:
        return []
    half = np.arccos(-coeff_a / coeff_b)
    return sorted(np.mod([offset - half, offset + half], 2 * np.pi))


def reference(normal, sun, radius):
    h = radius / k.EARTH_RADIUS
    theta_max = np.arccos(1 / h)
    normal = np.asarray(normal, float)

    def ring(theta):
        r_sat = np.array([0.0, 0.0, h])
        # Where the face's cosine and the ground's cosine change sign on this ring.
        q = np.sqrt(1 + h * h - 2 * h * np.cos(theta))
        points = _zero_crossings((np.cos(theta) - h) * normal[2] / q,
                                 np.sin(theta) * np.hypot(normal[0], normal[1]) / q,
                                 np.arctan2(normal[1], normal[0]))
        if sun is not None:
            points += _zero_crossings(np.cos(theta) * sun[2], np.sin(theta) * np.hypot(sun[0], sun[1]),
                                      np.arctan2(sun[1], sun[0]))
        del r_sat
        return integrate.quad(lambda phi: _integrand(theta, phi, h, normal, sun), 0, 2 * np.pi,
                              points=points or None, epsabs=1e-12, epsrel=1e-10, limit=200)[0]

    return integrate.quad(ring, 0, theta_max, epsabs=1e-10, epsrel=1e-9, limit=200)[0]


@pytest.mark.parametrize("radius", [6578e3, 7110e3, 8000e3, 12000e3])
@pytest.mark.parametrize("tilt_deg", [0, 20, 45, 63, 75, 90, 105, 120, 140, 170, 180])
def test_ir_view_factor_matches_quadrature(radius, tilt_deg):
    tilt = np.radians(tilt_deg)
    normal = np.array([np.sin(tilt), 0.0, -np.cos(tilt)])
    assert ct.earth_ir_view_factor(tilt, radius) == pytest.approx(reference(normal, None, radius), abs=1e-6)


def _sun(beta_deg, nu_deg):
    return ct.sun_direction_local(np.radians(beta_deg), [np.radians(nu_deg)])[0]


FACES = {
    "bottom": [0.0, 0.0, -1.0],
    "left": [0.0, 1.0, 0.0],
    "front": [1.0, 0.0, 0.0],
    "tilted 50°": [np.sin(np.radians(50)), 0.0, -np.cos(np.radians(50))],
    # faces whose own horizon cuts the visible cap (|90° − tilt| < η), up and down
    "tilted 70°": [np.sin(np.radians(70)), 0.0, -np.cos(np.radians(70))],
    "tilted 110°": [np.sin(np.radians(110)), 0.0, -np.cos(np.radians(110))],
    "tilted 130°": [np.sin(np.radians(130)), 0.0, -np.cos(np.radians(130))],
    "skew": list(np.array([0.5, 0.4, -0.6]) / np.linalg.norm([0.5, 0.4, -0.6])),
}


@pytest.mark.parametrize("face", FACES)
@pytest.mark.parametrize("beta_deg,nu_deg", [
    (0, 0), (0, 50), (0, 64), (0, 75), (0, 90), (0, 105), (0, 114),
    (35, 40), (35, 70), (35, 95), (35, 250), (60, 85), (60, 100), (80, 120), (-50, 290),
])
def test_albedo_view_factor_matches_quadrature(face, beta_deg, nu_deg):
    sun = _sun(beta_deg, nu_deg)
    ours = float(ct.albedo_view_factor(FACES[face], sun, 7110e3))
    # the library's quadrature is good to about 1.2e-7 here (the reference to ~1e-9)
    assert ours == pytest.approx(reference(FACES[face], sun, 7110e3), abs=5e-7)


def test_albedo_view_factor_at_other_radii():
    for radius in (6578e3, 9000e3):
        for nu in (0, 80, 100):
            sun = _sun(20, nu)
            for face in ("bottom", "front", "tilted 70°", "tilted 130°"):
                ours = float(ct.albedo_view_factor(FACES[face], sun, radius))
                assert ours == pytest.approx(reference(FACES[face], sun, radius), abs=5e-7)
