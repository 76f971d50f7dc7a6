"""heat_loads for one orbit (360 anomalies) at several β, beside the naive way: a
fresh adaptive 2-D quadrature of Eq 22 (scipy dblquad) for every face and anomaly; and
the albedo view factors of a whole β sweep (what a new orbit radius costs an explorer),
in blocks of viewfactors.ALBEDO_BLOCK points against all in one block."""

import numpy as np
from scipy import integrate

import cubesat_thermal as ct
from cubesat_thermal import constants as k
from cubesat_thermal import viewfactors
from cubesat_thermal.attitude import face_normals_local

R = 7110e3
NU = np.radians(np.arange(360.0))
SPACECRAFT = ct.libertad2()


def naive_albedo_factor(normal, sun, radius):
    h = radius / k.EARTH_RADIUS

    def integrand(phi, theta):
        r_e = np.array([np.sin(theta) * np.cos(phi), np.sin(theta) * np.sin(phi), np.cos(theta)])
        rho = np.array([0.0, 0.0, h]) - r_e
        dist = np.linalg.norm(rho)
        return (rho @ r_e / dist) * max(-(rho @ normal) / dist, 0.0) * max(r_e @ sun, 0.0) \
            / (np.pi * dist**2) * np.sin(theta)

    return integrate.dblquad(integrand, 0.0, np.arccos(1 / h), 0.0, 2 * np.pi, epsabs=1e-7, epsrel=1e-7)[0]


def naive_albedo(nu):
    normals = face_normals_local(SPACECRAFT)
    sun = ct.sun_direction_local(0.0, nu)
    return [[naive_albedo_factor(n, s, R) for n in normals] for s in sun]


def cases():
    for beta_deg in (0, 30, 60, 75, 90):
        beta = np.radians(beta_deg)
        yield (f"heat_loads, 360 anomalies, beta = {beta_deg} deg",
               lambda beta=beta: ct.heat_loads(SPACECRAFT, R, beta, NU), "budget 20 ms")
    sample = np.radians([10.0, 70.0, 100.0])
    yield ("naive dblquad per face and anomaly, 360 anomalies (from 3)",
           lambda: naive_albedo(sample), "vs heat_loads, 360 anomalies, beta = 0 deg", 360 / len(sample))
    yield from sweep_cases()


def sweep_albedo_factors(block=None):
    """The six faces' albedo view factors at 33 anomalies (0 to π) and 31 β (0 to 90°,
    3° apart): a chapter 12 sweep. ``block`` in place of ALBEDO_BLOCK for the call."""
    normals = face_normals_local(SPACECRAFT)
    sun = np.stack([ct.sun_direction_local(b, np.linspace(0.0, np.pi, 33)) for b in np.radians(np.arange(0, 91, 3.0))])
    kept = viewfactors.ALBEDO_BLOCK
    viewfactors.ALBEDO_BLOCK = block or kept
    try:
        return ct.albedo_view_factor(normals, sun[..., None, :], R)
    finally:
        viewfactors.ALBEDO_BLOCK = kept


def sweep_cases():
    yield ("albedo factors, 31 beta x 33 anomalies x 6 faces", sweep_albedo_factors,
           f"in blocks of {viewfactors.ALBEDO_BLOCK} points")
    yield ("albedo factors, the same sweep in one block", lambda: sweep_albedo_factors(10**12),
           "against the blocks above")
