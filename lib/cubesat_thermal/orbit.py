"""Circular orbits: mean motion, period, eclipse, J₂ nodal regression, and the
velocity-nadir attitude frame (Eqs 4, 9, 10, 42, 44).

>>> import math
>>> from cubesat_thermal import CircularOrbit
>>> orbit = CircularOrbit(7110e3)
>>> round(orbit.period / 60, 1), round(math.degrees(orbit.eclipse_half_angle), 1)
(99.4, 63.8)

The *local frame* used by the heat loads is the orbital (velocity-nadir) frame:
``x`` along the velocity, ``y`` along the orbit normal l̂ = r × v / |r × v|, ``z``
toward the zenith. A satellite in velocity-nadir attitude keeps its body axes fixed
in it: e1 = z (top), e3 = x (front) and e2 = e3 × e1 = −y (right).
"""

from dataclasses import dataclass

import numpy as np

from . import constants as k
from ._validation import angles_1d, in_range, scalar
from .sun import MEAN_LONGITUDE_RATE

__all__ = ["LOCAL_FROM_BODY", "SUN_SYNCHRONOUS_RATE", "CircularOrbit", "check_beta", "check_betas", "check_ltan",
           "check_radius", "check_single_beta", "eclipse_arc", "eclipse_half_angle_cosine", "eclipse_half_arc",
           "in_eclipse", "ltan_of", "mission_orbit", "orbit_normal", "orbit_summary", "raan_from_ltan",
           "sun_direction_local", "sun_synchronous_inclination"]

#: Body axes (e1, e2, e3) to local frame (x along-track, y orbit normal, z zenith)
#: for velocity-nadir attitude: the columns are e1, e2, e3 in local coordinates.
LOCAL_FROM_BODY = np.array([
    [0.0, 0.0, 1.0],
    [0.0, -1.0, 0.0],
    [1.0, 0.0, 0.0],
])


def check_radius(radius):
    """An orbit radius (m) above Earth's surface, as a float."""
    return scalar("radius", radius, k.EARTH_RADIUS, np.inf, low_open=True, unit="m (Earth's radius is 6378 km)")


def check_beta(beta):
    """β angle(s) in [−π/2, π/2] rad, as an array."""
    return in_range("beta", beta, -np.pi / 2, np.pi / 2, unit="rad")


def check_betas(betas):
    """A non-empty sweep of β angles, rad in [−π/2, π/2]: a number or a 1-D array, as a
    1-D array."""
    betas = angles_1d("betas", betas)
    if betas.size == 0:
        raise ValueError("betas must hold at least one beta angle, rad in [-pi/2, pi/2], got an empty array")
    in_range("betas", betas, -np.pi / 2, np.pi / 2, unit="rad")
    return betas


def eclipse_half_angle_cosine(radius):
    """cos ξ = √(1 − (R_E / R)²) (Eq 4), for the orbit radius R (m): the shadow condition
    is cos β cos ν < −cos ξ. The one place it is computed."""
    return float(np.sqrt(1.0 - (k.EARTH_RADIUS / check_radius(radius)) ** 2))


def check_single_beta(beta):
    """One β angle, rad in [−π/2, π/2], as a float (an array is refused)."""
    beta = check_beta(beta)
    if beta.ndim:
        raise ValueError(f"beta must be a single number, rad in [-pi/2, pi/2], got an array of shape {beta.shape}")
    return float(beta)


@dataclass(frozen=True)
class CircularOrbit:
    """A circular orbit of radius R (m), inclination i and RAAN Ω (rad, at epoch)."""

    radius: float
    inclination: float = np.pi / 2
    raan: float = 0.0

    def __post_init__(self):
        check_radius(self.radius)
        scalar("inclination", self.inclination, 0.0, np.pi, unit="rad")
        scalar("raan", self.raan, -np.inf, np.inf, unit="rad")

    @property
    def altitude(self):
        """Height above Earth's equatorial radius, m."""
        return self.radius - k.EARTH_RADIUS

    @property
    def mean_motion(self):
        """ω = √(μ / R³) (Eq 9), rad/s."""
        return float(np.sqrt(k.EARTH_MU / self.radius**3))

    @property
    def period(self):
        """P = 2π / ω (Eq 10), s."""
        return k.TWO_PI / self.mean_motion

    @property
    def eclipse_half_angle(self):
        """ξ = asin(R_E / R) (Eq 4), rad: half the eclipse arc at β = 0, and the β
        above which the orbit sees no eclipse at all."""
        return float(np.arcsin(k.EARTH_RADIUS / self.radius))

    @property
    def eclipse_half_angle_cosine(self):
        """cos ξ (Eq 4), from :func:`eclipse_half_angle_cosine`."""
        return eclipse_half_angle_cosine(self.radius)

    @property
    def nodal_regression_rate(self):
        """Ω̇ = (3 J₂ R_E² / 2R²) ω cos i (Eq 44), rad/s, in the paper's convention
        Ω(t) = Ω₀ − Ω̇ t (Eq 43). Negative for i > 90°, so Ω grows: the node moves east."""
        ratio = k.EARTH_RADIUS / self.radius
        return float(1.5 * k.EARTH_J2 * ratio**2 * self.mean_motion * np.cos(self.inclination))

    def eclipse_duration(self, beta=0.0):
        """Time spent in Earth's cylindrical shadow per orbit, s, at β (rad):
        2 w / ω with w from :func:`eclipse_half_arc` (2ξ/ω at β = 0, zero for |β| ≥ ξ)."""
        return 2.0 * eclipse_half_arc(self.radius, beta) / self.mean_motion

    def raan_at(self, t):
        """Ω(t) = Ω₀ − Ω̇ t (Eq 43), rad, for times t (s) since epoch."""
        return self.raan - self.nodal_regression_rate * np.asarray(t, dtype=float)

    def normal(self, t=0.0):
        """Unit orbit normal l̂ in the geocentric equatorial frame (Eq 42) at time t (s),
        shape (..., 3)."""
        return orbit_normal(self.inclination, self.raan_at(t))


def orbit_normal(inclination, raan):
    """l̂ = sin i sin Ω u₁ − sin i cos Ω u₂ + cos i u₃ (Eq 42), shape (..., 3)."""
    i = np.asarray(inclination, dtype=float)
    raan = np.asarray(raan, dtype=float)
    i, raan = np.broadcast_arrays(i, raan)
    return np.stack([np.sin(i) * np.sin(raan), -np.sin(i) * np.cos(raan), np.cos(i)], axis=-1)


def sun_direction_local(beta, true_anomaly):
    """The solar vector ŝ in the local frame, shape (len(true_anomaly), 3).

    For a circular orbit whose plane makes the angle β with the Sun, with the true
    anomaly ν measured from the orbit point nearest the Sun (the paper's ν at β = 0):
    ŝ = (−cos β sin ν, sin β, cos β cos ν) in (along-track, orbit normal, zenith).
    """
    beta = check_single_beta(beta)
    nu = angles_1d("true_anomaly", true_anomaly)
    cb = np.cos(beta)
    return np.stack([-cb * np.sin(nu), np.full_like(nu, np.sin(beta)), cb * np.cos(nu)], axis=-1)


def in_eclipse(beta, true_anomaly, radius):
    """True where the satellite is inside Earth's cylindrical shadow.

    Behind the Earth (ŝ·r̂ < 0) and closer to the shadow axis than R_E:
    cos β cos ν < −cos ξ. At β = 0 that is 180° − ξ < ν < 180° + ξ (Fig 3); for
    |β| ≥ ξ there is no eclipse.
    """
    radius = check_radius(radius)
    beta = check_single_beta(beta)
    nu = angles_1d("true_anomaly", true_anomaly)
    cos_xi = eclipse_half_angle_cosine(radius)
    return np.cos(beta) * np.cos(nu) < -cos_xi


def eclipse_half_arc(radius, beta):
    """Half the eclipse arc in true anomaly, rad, for the orbit radius R (m) and β (rad):
    the shadow is π − w < ν < π + w with cos w = cos ξ / cos β (from
    cos β cos ν < −cos ξ), w = ξ at β = 0 (Eq 4), and w = 0 (no eclipse) for |β| ≥ ξ.
    Vectorised over β."""
    radius = check_radius(radius)
    beta = check_beta(beta)
    cos_xi = eclipse_half_angle_cosine(radius)
    cos_beta = np.cos(beta)
    with np.errstate(divide="ignore", invalid="ignore"):
        ratio = np.where(cos_beta > cos_xi, cos_xi / np.where(cos_beta > 0, cos_beta, 1.0), 1.0)
    half = np.arccos(np.clip(ratio, -1.0, 1.0))
    return float(half) if half.ndim == 0 else half


#: Nodal rate of a Sun-synchronous orbit in the paper's sign (Eq 43), rad/s: the node must
#: turn east with the mean Sun, whose right ascension grows at L̇ = 0.98564735°/day
#: (Appendix A, Table A1), so Ω̇ = −L̇.
SUN_SYNCHRONOUS_RATE = -MEAN_LONGITUDE_RATE / k.SECONDS_PER_DAY


def sun_synchronous_inclination(radius):
    """The inclination i (rad) at which the node of a circular orbit of radius R (m) turns
    with the mean Sun, Ω̇ = −L̇ (paper's sign), or NaN if no inclination reaches it.

    Eq 44 is Ω̇(i) = Ω̇(0) cos i, so cos i = −L̇ / Ω̇(0) with Ω̇(0) the library's
    :attr:`~cubesat_thermal.orbit.CircularOrbit.nodal_regression_rate` of the equatorial
    orbit of the same radius. Above about 5970 km of altitude the J₂ torque is too weak
    (|Ω̇(0)| < L̇) and NaN is returned.
    """
    rate_equatorial = CircularOrbit(check_radius(radius), 0.0).nodal_regression_rate
    cosine = SUN_SYNCHRONOUS_RATE / rate_equatorial
    return float(np.arccos(cosine)) if abs(cosine) <= 1.0 else float("nan")


def eclipse_arc(radius, beta):
    """The eclipse arc in true anomaly, (entry, exit) = (π − w, π + w), rad, with w from
    :func:`eclipse_half_arc` (w = ξ of Eq 4 at β = 0), for one orbit radius R (m) and
    one β (rad in [−π/2, π/2]); None when the orbit sees no shadow (|β| ≥ ξ).

    >>> import numpy as np
    >>> [round(float(np.degrees(x)), 1) for x in eclipse_arc(7110e3, 0.0)]
    [116.2, 243.8]
    >>> eclipse_arc(7110e3, np.radians(70.0)) is None
    True
    """
    half = eclipse_half_arc(radius, check_single_beta(beta))
    if half <= 0.0:
        return None
    return float(np.pi - half), float(np.pi + half)


def orbit_summary(radius):
    """The numbers of a circular orbit of radius R (m) at β = 0, SI, as a dict:
    ``radius`` and ``altitude`` (m), ``xi`` (ξ, Eq 4, rad), ``omega`` (ω, Eq 9, rad/s),
    ``period`` (P, Eq 10, s), ``eclipse_fraction`` (2ξ/2π, dimensionless) and
    ``eclipse_duration`` (2ξ/ω from ν = ωt, Eq 8, s, from
    :meth:`CircularOrbit.eclipse_duration`). R ≤ R_E raises ValueError.

    >>> s = orbit_summary(7110e3)
    >>> round(s["eclipse_duration"] / 60, 1), round(s["period"] / 60, 1)
    (35.2, 99.4)
    """
    orbit = CircularOrbit(radius)
    xi = orbit.eclipse_half_angle
    return {
        "radius": float(orbit.radius),
        "altitude": float(orbit.altitude),
        "xi": xi,
        "omega": orbit.mean_motion,
        "period": orbit.period,
        "eclipse_fraction": xi / np.pi,
        "eclipse_duration": orbit.eclipse_duration(0.0),
    }


# ------------------------------------------------------- orbits as mission planners give them

def _launch_date(launch):
    import datetime as _dt

    if not isinstance(launch, _dt.datetime):
        raise ValueError(f"launch must be a datetime (UTC), got {launch!r}")
    return launch


def check_ltan(ltan):
    """A local time of the ascending node: hours in [0, 24) (10.5 for 10:30), or a
    string "HH:MM"; as hours, a float."""
    if isinstance(ltan, str):
        try:
            hours, minutes = ltan.strip().split(":")
            value = int(hours) + int(minutes) / 60.0
        except ValueError:
            raise ValueError(f"ltan must be hours in [0, 24) or a time 'HH:MM', got {ltan!r}") from None
        if not 0 <= int(minutes) < 60:
            raise ValueError(f"ltan must be hours in [0, 24) or a time 'HH:MM', got {ltan!r}")
        ltan = value
    return scalar("ltan", ltan, 0.0, 24.0, high_open=True, unit="hours")


def raan_from_ltan(ltan, when):
    """The right ascension of the ascending node Ω (rad, in [0, 2π)) of an orbit whose
    ascending node is at local (solar) time ``ltan`` on the date ``when`` (a UTC
    datetime): Ω = Ω_s + (LTAN − 12 h) × 15°/h, with Ω_s the Sun's right ascension of
    :func:`~cubesat_thermal.sun.sun_right_ascension_declination` (Appendix A, the true
    Sun, so LTAN here is apparent solar time). LTAN 12:00 puts the node under the Sun,
    06:00 and 18:00 make a dawn–dusk orbit. ``ltan`` hours in [0, 24) or "HH:MM"."""
    from .sun import julian_date, sun_right_ascension_declination

    hours = check_ltan(ltan)
    right_ascension, _ = sun_right_ascension_declination(julian_date(_launch_date(when)))
    return float(np.mod(float(right_ascension) + (hours - 12.0) * (np.pi / 12.0), k.TWO_PI))


def ltan_of(orbit, when):
    """The local time of the ascending node (hours in [0, 24)) of ``orbit`` at the date
    ``when`` (UTC datetime), ``orbit.raan`` taken as Ω at that date: the inverse of
    :func:`raan_from_ltan`."""
    from .sun import julian_date, sun_right_ascension_declination

    right_ascension, _ = sun_right_ascension_declination(julian_date(_launch_date(when)))
    return float(np.mod(12.0 + (orbit.raan - float(right_ascension)) * (12.0 / np.pi), 24.0))


def mission_orbit(altitude, inclination=None, *, launch, raan=None, ltan=None, sun_synchronous=False):
    """A :class:`CircularOrbit` from the numbers a mission planner gives, with its
    ``raan`` the node's right ascension Ω₀ at ``launch`` (a UTC datetime), as
    :func:`~cubesat_thermal.seasons.beta_angle` wants it.

    ``altitude`` m above R_E (> 0); ``inclination`` rad in [0, π], or
    ``sun_synchronous=True`` to take the Sun-synchronous inclination at that altitude
    (:func:`sun_synchronous_inclination`; give one or the other). The node: ``raan``
    (rad, Ω at launch) or ``ltan`` (the local time of the ascending node at launch,
    hours or "HH:MM", :func:`raan_from_ltan`); neither means Ω₀ = 0.

    >>> from datetime import datetime
    >>> orbit = mission_orbit(600e3, sun_synchronous=True, ltan="10:30",
    ...                       launch=datetime(2026, 3, 20))
    >>> round(float(np.degrees(orbit.inclination)), 2)
    97.79
    >>> round(ltan_of(orbit, datetime(2026, 3, 20)), 2)
    10.5
    """
    altitude = scalar("altitude", altitude, 0.0, np.inf, low_open=True, unit="m above Earth's radius")
    radius = k.EARTH_RADIUS + altitude
    _launch_date(launch)
    if sun_synchronous:
        if inclination is not None:
            raise ValueError("give either inclination or sun_synchronous=True, not both")
        inclination = sun_synchronous_inclination(radius)
        if np.isnan(inclination):
            raise ValueError(f"altitude {altitude:g} m is too high for a Sun-synchronous orbit "
                             "(J2 cannot turn the node with the Sun above about 5970 km)")
    elif inclination is None:
        raise ValueError("give an inclination (rad in [0, pi]) or sun_synchronous=True")
    inclination = scalar("inclination", inclination, 0.0, np.pi, unit="rad")
    if raan is not None and ltan is not None:
        raise ValueError("give either raan or ltan, not both")
    if ltan is not None:
        raan = raan_from_ltan(ltan, launch)
    raan = 0.0 if raan is None else scalar("raan", raan, -np.inf, np.inf, unit="rad")
    return CircularOrbit(radius, inclination, raan)
