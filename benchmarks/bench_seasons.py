"""The yearly pipeline of Fig 17: beta(t) for 365 days, the beta sweep for three
finishes, and their composition."""

import datetime as dt

import numpy as np

import cubesat_thermal as ct

ORBIT = ct.CircularOrbit(7110e3, inclination=np.radians(98.0), raan=np.radians(184.0))
CRAFTS = [ct.libertad2(eps_u=e) for e in (0.05, 0.1, 0.5)]
DAYS = np.arange(365.0)


def cases():
    yield ("yearly_extremes, 365 days x 3 emissivities",
           lambda: ct.yearly_extremes(CRAFTS, ORBIT, dt.datetime(2019, 4, 19), DAYS), "budget 1.5 s")
