"""Speed of the heater sizing (cubesat_thermal.heater): the single node's closed form
with its thermostat solve (from the node heated all orbit, and from the periodic state
of a set point 1 K away, as chapter 13's explorer starts it), the two-node battery
heater sized by its root find on the event-driven periodic solve, and one such periodic
solve at a given rating.

Run with ``python benchmarks/run.py bench_heater.py``.
"""

import numpy as np

import cubesat_thermal as ct
from cubesat_thermal.heater import thermostat_periodic
from cubesat_thermal.network import shell_and_components

R = ct.ORBIT_RADIUS
SC = ct.libertad2()
ZERO_C = 273.15
BLANKET = shell_and_components(460.8, 460.8, 0.02, 0.003)       # chapter 11's blanket
NEIGHBOUR = ct.size_heater(SC, R, np.radians(18.5), ZERO_C - 1.0).state


def cases():
    yield ("size_heater, single node, beta = 18.5 deg", lambda: ct.size_heater(SC, R, np.radians(18.5), ZERO_C),
           "closed form and one thermostat periodic solve")
    yield ("size_heater, single node, from a neighbour's state",
           lambda: ct.size_heater(SC, R, np.radians(18.5), ZERO_C, guess=NEIGHBOUR),
           "the explorer's set point step: budget about 40 ms")
    yield ("size_heater, two nodes (blanket), beta = 0, sized",
           lambda: ct.size_heater(SC, R, 0.0, ZERO_C, network=BLANKET, node="components"),
           "root find on the rating to 0.01 W")
    yield ("thermostat_periodic, two nodes, beta = 0, 1.02 W",
           lambda: thermostat_periodic(BLANKET, SC, R, 0.0, "components", ZERO_C, 1.02),
           "one periodic solve by shooting, from the always-on state")
