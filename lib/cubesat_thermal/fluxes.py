"""Heat loads on each face over an orbit: direct solar (Eqs 5, 6), albedo (Eq 21) and
Earth infrared (Eq 12), summed into Q_tot (Eq 3).

>>> import numpy as np
>>> import cubesat_thermal as ct
>>> loads = ct.heat_loads(ct.libertad2(), 7110e3, beta=0.0, true_anomaly=np.radians([0.0]))
>>> np.round(loads.earth_ir[0], 4)        # Table 2, Eq 12 column
array([0.0243, 0.2571, 0.8119, 0.    , 0.8119, 0.0243])

The orbit enters only through its radius R and its β angle: for velocity-nadir
attitude, any circular orbit is thermally equivalent to a polar one with the same β
(the paper's argument), so the loads are functions of the true anomaly ν, measured from
the orbit point nearest the Sun.
"""

from dataclasses import dataclass

import numpy as np

from ._validation import angles_1d
from .attitude import (
    MEAN_PROJECTED_COSINE,
    resolve_attitude,
    sphere_albedo_view_factor,
    sphere_earth_ir_view_factor,
)
from .environment import PAPER, check_environment
from .orbit import check_radius, check_single_beta, in_eclipse, sun_direction_local
from .spacecraft import check_spacecraft
from .viewfactors import albedo_view_factor, earth_ir_view_factor

__all__ = ["HeatLoads", "LoadFactors", "heat_loads", "load_factors", "orbit_frame_factors", "orientation_factors"]


@dataclass(frozen=True)
class HeatLoads:
    """Absorbed heat per face, W, each of shape (len(true_anomaly), 6) in face order."""

    true_anomaly: np.ndarray
    solar: np.ndarray
    albedo: np.ndarray
    earth_ir: np.ndarray

    @property
    def per_face(self):
        """Q_S,i + Q_alb,i + Q_E,i, W, shape (n, 6)."""
        return self.solar + self.albedo + self.earth_ir

    @property
    def total(self):
        """Q_tot = Q_S + Q_alb + Q_E summed over the faces (Eq 3), W, shape (n,)."""
        return self.per_face.sum(axis=1)


@dataclass(frozen=True)
class LoadFactors:
    """Heat per unit absorptivity (solar, albedo) or emissivity (Earth IR) of each face,
    W, shape (len(true_anomaly), 6): the geometry of the loads, free of surface optics.
    Multiply by a spacecraft's α_i or ε_i to get its loads; the widgets and the
    emissivity sweeps reuse one LoadFactors for many surface finishes."""

    true_anomaly: np.ndarray
    solar: np.ndarray
    albedo: np.ndarray
    earth_ir: np.ndarray

    def loads(self, spacecraft):
        """The :class:`HeatLoads` of ``spacecraft`` under this geometry."""
        check_spacecraft(spacecraft)
        alpha, eps = spacecraft.absorptivity, spacecraft.emissivity
        return HeatLoads(self.true_anomaly, self.solar * alpha, self.albedo * alpha, self.earth_ir * eps)


def load_factors(spacecraft, radius, beta, true_anomaly, environment=PAPER, attitude="nadir"):
    """The optics-free part of :func:`heat_loads`: face areas times irradiance times
    geometry. Solar A_i I_s cos b_i⁺ (Eqs 5, 6, zero in eclipse), albedo A_i γ I_s F̃_iE(ν)
    (Eq 21) and Earth IR A_i I_E F_iE (Eq 12), W, each (n, 6). Only the spacecraft's
    face areas and normals are used. ``environment`` an
    :class:`~cubesat_thermal.environment.Environment` (default the paper's: I_s =
    1367 W/m², γ = 0.273, I_E = 213 W/m²): the solar factors are proportional to I_s,
    the albedo factors to γ I_s, the Earth-IR factors to I_E. ``attitude`` "nadir" (the
    paper's velocity–nadir), "sun" or "tumbling" (:mod:`~cubesat_thermal.attitude`)."""
    radius = check_radius(radius)
    beta = check_single_beta(beta)
    nu = angles_1d("true_anomaly", true_anomaly)
    environment = check_environment(environment, beta=beta)        # an albedo that follows β, taken at β
    orientation = resolve_attitude(attitude, spacecraft, beta)           # checks the spacecraft too
    return orientation_factors(spacecraft.areas, orientation, radius, beta, nu, environment)


def orientation_factors(areas, orientation, radius, beta, nu, environment):
    """:func:`load_factors` for faces of ``areas`` (6,) m² held as ``orientation`` (a
    :class:`~cubesat_thermal.attitude.FaceOrientation`), on inputs already checked:
    ``radius`` m, ``beta`` rad (floats), ``nu`` rad (1-D), ``environment`` an
    :class:`~cubesat_thermal.environment.Environment`. Fixed in the orbit frame, the
    solar factor is A I_s cos b⁺ (Eqs 5, 6), the albedo A γ I_s F̃_E (Eq 21), the Earth
    IR A I_E F_E of each face's fixed tilt (Eq 12); turning with the attitude, the same
    with each face's normal along the orbit; averaged over every orientation, A I_s / 4
    while sunlit, and the sphere's albedo and Earth-IR view factors."""
    irradiance = environment.solar_irradiance
    sun = sun_direction_local(beta, nu)                                   # (n, 3)
    lit = ~in_eclipse(beta, nu, radius)
    if orientation.frame == "averaged":
        solar = np.outer(lit, areas * irradiance * MEAN_PROJECTED_COSINE)
        albedo = np.outer(sphere_albedo_view_factor(sun[:, 2], radius), areas * environment.albedo * irradiance)
        earth_ir = areas * environment.earth_ir * sphere_earth_ir_view_factor(radius)
    elif orientation.frame == "orbit":
        return orbit_frame_factors(areas, orientation.normals, radius, [beta], nu, environment)[0]
    else:
        normals = orientation.normals_at(nu)                                   # (n, 6, 3)
        solar = areas * irradiance * np.clip(np.einsum("nfc,nc->nf", normals, sun), 0.0, None) * lit[:, None]
        albedo = areas * environment.albedo * irradiance * albedo_view_factor(normals, sun[:, None, :], radius)
        tilt = np.arccos(np.clip(-normals[..., 2], -1.0, 1.0))
        return LoadFactors(nu, solar, albedo, areas * environment.earth_ir * earth_ir_view_factor(tilt, radius))
    return LoadFactors(nu, solar, albedo, np.broadcast_to(earth_ir, solar.shape).copy())


def orbit_frame_factors(areas, normals, radius, betas, nu, environment):
    """:func:`orientation_factors` of faces of ``areas`` (6,) m² fixed in the orbit frame
    with outward ``normals`` (6, 3) (local frame), at every β of ``betas`` (rad, checked
    floats) on the same anomalies ``nu`` (rad, 1-D): a list of :class:`LoadFactors`, one
    per β, from one evaluation of the view factors over every (β, ν)."""
    irradiance = environment.solar_irradiance
    sun = np.stack([sun_direction_local(b, nu) for b in betas])                # (B, n, 3)
    lit = np.stack([~in_eclipse(b, nu, radius) for b in betas])                # (B, n)
    solar = areas * irradiance * np.clip(sun @ normals.T, 0.0, None) * lit[..., None]
    albedo = areas * environment.albedo * irradiance * albedo_view_factor(normals, sun[..., None, :], radius)
    tilt = np.arccos(np.clip(-normals[:, 2], -1.0, 1.0))
    earth_ir = areas * environment.earth_ir * earth_ir_view_factor(tilt, radius)
    return [LoadFactors(nu, s, a, np.broadcast_to(earth_ir, s.shape).copy())
            for s, a in zip(solar, albedo, strict=True)]


def heat_loads(spacecraft, radius, beta, true_anomaly, environment=PAPER, attitude="nadir"):
    """Solar, albedo and Earth-IR heat absorbed by each face along a circular orbit.

    ``spacecraft`` a :class:`Spacecraft`; ``radius`` the orbit radius, m; ``beta`` the
    angle between the orbit plane and the Sun, rad in [−π/2, π/2]; ``true_anomaly`` ν,
    rad, a number or 1-D array, measured from the orbit point nearest the Sun.
    Velocity-nadir attitude, Earth's cylindrical shadow; ``environment`` an
    :class:`~cubesat_thermal.environment.Environment`, by default the paper's
    (I_s = 1367 W/m², γ = 0.273, I_E = 213 W/m²). ``attitude`` "nadir" (default),
    "sun" or "tumbling" (:mod:`~cubesat_thermal.attitude`). Returns :class:`HeatLoads`
    in W.
    """
    return load_factors(spacecraft, radius, beta, true_anomaly, environment, attitude).loads(spacecraft)
