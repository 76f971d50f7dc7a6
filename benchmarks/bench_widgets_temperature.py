"""TemperatureExplorer (chapter 05): the time of one slider change, compute only.

Every change solves the periodic state (:func:`periodic_temperature`) and the transient
from T(0) over five periods (:func:`transient_temperature`, the paper's split-interval
RK45, sampled on the plot grid). The slowest position is the smallest positive heat
capacity, 9.6 J/K, where τ is under a minute and the RK45 steps are limited by
stability rather than accuracy; the largest, 3686.4 J/K, is the cheapest."""

import itertools

from cubesat_thermal import constants as k
from cubesat_thermal.widgets import TemperatureExplorer

EXPLORER = TemperatureExplorer(draw=False)
STARTS = itertools.cycle([200.0, 320.0])
EMISSIVITIES = itertools.cycle([0.1, 0.5])


def _values(**changed):
    values = {"t_initial": 320.0, "heat_capacity": k.HEAT_CAPACITY, "eps_u": k.BARE_EMISSIVITY}
    values.update(changed)
    return values


def cases():
    yield ("TemperatureExplorer.compute, T(0) changed",
           lambda: EXPLORER.compute(**_values(t_initial=next(STARTS))), "budget 150 ms")
    yield ("TemperatureExplorer.compute, eps_u changed",
           lambda: EXPLORER.compute(**_values(eps_u=next(EMISSIVITIES))), "budget 150 ms")
    for capacity in (9.6, 96.0, 921.6, 3686.4):
        yield (f"TemperatureExplorer.compute, C changed to {capacity:g} J/K",
               lambda capacity=capacity: EXPLORER.compute(**_values(heat_capacity=capacity)), "budget 150 ms")
    yield ("TemperatureExplorer.compute, T(0) = 1 K, eps_u = 1",
           lambda: EXPLORER.compute(**_values(t_initial=1.0, eps_u=1.0)), "budget 150 ms")
