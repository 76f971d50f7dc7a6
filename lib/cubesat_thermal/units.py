"""Conversions at the edges: the library is SI inside (m, s, K, rad); widgets, axes and
printed tables speak km, min, °C and degrees through these helpers.

>>> from cubesat_thermal.units import celsius, kelvin
>>> round(celsius(270.21), 2), kelvin(0.0)
(-2.94, 273.15)
"""

import numpy as np

from .constants import EARTH_RADIUS, SECONDS_PER_DAY, ZERO_CELSIUS

__all__ = ["altitude_km", "celsius", "degrees_per_day", "kelvin", "minutes", "radius_from_altitude_km", "wrap_degrees"]


def celsius(kelvin_value):
    """K → °C."""
    if np.ndim(kelvin_value):
        return np.asarray(kelvin_value, dtype=float) - ZERO_CELSIUS
    return float(kelvin_value) - ZERO_CELSIUS


def kelvin(celsius_value):
    """°C → K."""
    if np.ndim(celsius_value):
        return np.asarray(celsius_value, dtype=float) + ZERO_CELSIUS
    return float(celsius_value) + ZERO_CELSIUS


def radius_from_altitude_km(altitude_km):
    """Orbit radius, m, from the altitude above R_E in km."""
    if np.ndim(altitude_km):
        return EARTH_RADIUS + 1e3 * np.asarray(altitude_km, dtype=float)
    return EARTH_RADIUS + 1e3 * float(altitude_km)


def altitude_km(radius):
    """Altitude above R_E, km, from the orbit radius in m."""
    if np.ndim(radius):
        return (np.asarray(radius, dtype=float) - EARTH_RADIUS) / 1e3
    return (float(radius) - EARTH_RADIUS) / 1e3


def minutes(seconds):
    """s → min."""
    return np.asarray(seconds, dtype=float) / 60.0 if np.ndim(seconds) else float(seconds) / 60.0


def degrees_per_day(rate):
    """rad/s → °/day (a nodal or solar rate, e.g. Ω̇ of Eq 44, at the edges)."""
    return np.asarray(rate, dtype=float) * (np.degrees(1.0) * SECONDS_PER_DAY) if np.ndim(rate) \
        else float(rate) * (np.degrees(1.0) * SECONDS_PER_DAY)


def wrap_degrees(angle_deg, centre=0.0):
    """Angles in degrees (an edge unit: a printed or plotted difference of right
    ascensions, say) wrapped into (centre − 180°, centre + 180°].

    >>> wrap_degrees([190.0, -180.0, 540.0]).tolist()
    [-170.0, 180.0, 180.0]
    """
    return centre - ((centre - np.asarray(angle_deg, dtype=float) + 180.0) % 360.0 - 180.0)
