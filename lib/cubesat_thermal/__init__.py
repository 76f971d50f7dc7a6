"""cubesat_thermal: the single-node thermal model of the 3U CubeSat Libertad 2.

>>> import numpy as np
>>> import cubesat_thermal as ct
>>> loads = ct.heat_loads(ct.libertad2(), 7110e3, beta=0.0, true_anomaly=np.radians([0, 90]))
>>> loads.total.shape
(2,)
"""

from .constants import ORBIT_RADIUS, HEAT_CAPACITY
from .spacecraft import Face, Spacecraft, libertad2, average_absorptivity, average_emissivity, effective_area
from .orbit import CircularOrbit, in_eclipse, sun_direction_local
from .viewfactors import earth_ir_view_factor, albedo_view_factor
from .fluxes import HeatLoads, LoadFactors, heat_loads, load_factors
from .sun import julian_date, solar_vector, sun_mean_anomaly, sun_right_ascension_declination
from .seasons import beta_angle

__all__ = [
    "ORBIT_RADIUS", "HEAT_CAPACITY",
    "Face", "Spacecraft", "libertad2", "average_absorptivity", "average_emissivity", "effective_area",
    "CircularOrbit", "in_eclipse", "sun_direction_local",
    "earth_ir_view_factor", "albedo_view_factor",
    "HeatLoads", "LoadFactors", "heat_loads", "load_factors",
    "julian_date", "solar_vector", "sun_mean_anomaly", "sun_right_ascension_declination", "beta_angle",
]
