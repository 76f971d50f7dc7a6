"""BetaYearExplorer (chapter 09): the time of one control change, compute only.

Every change (launch date, inclination, RAAN, altitude) recomputes β at 3651 instants
over the year (every 0.1 day) with seasons.beta_angle, then the extremes and the
eclipse-free stretches; nothing is cached between changes, so each case pays the full
cost."""

import datetime
import itertools

from cubesat_thermal.widgets import BetaYearExplorer

EXPLORER = BetaYearExplorer(draw=False)
LAUNCHES = itertools.cycle([datetime.date(2019, 4, 19), datetime.date(2030, 9, 1)])
INCLINATIONS = itertools.cycle([98.0, 51.6])
RAANS = itertools.cycle([184.0, 119.5])
ALTITUDES = itertools.cycle([732.0, 1500.0])


def _values(**changed):
    values = {"launch": datetime.date(2019, 4, 19), "inclination": 98.0, "raan": 184.0, "altitude": 732.0}
    values.update(changed)
    return values


def _compute_and_draw():
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig = EXPLORER.draw(EXPLORER.compute(**_values(raan=next(RAANS))))
    fig.canvas.draw()
    plt.close(fig)


def cases():
    yield ("BetaYearExplorer.compute, launch date changed",
           lambda: EXPLORER.compute(**_values(launch=next(LAUNCHES))), "budget 150 ms")
    yield ("BetaYearExplorer.compute, inclination changed",
           lambda: EXPLORER.compute(**_values(inclination=next(INCLINATIONS))), "budget 150 ms")
    yield ("BetaYearExplorer.compute, RAAN changed",
           lambda: EXPLORER.compute(**_values(raan=next(RAANS))), "budget 150 ms")
    yield ("BetaYearExplorer.compute, altitude changed",
           lambda: EXPLORER.compute(**_values(altitude=next(ALTITUDES))), "budget 150 ms")
    yield ("BetaYearExplorer.compute + draw, RAAN changed",
           _compute_and_draw, "redraw, for reference")
