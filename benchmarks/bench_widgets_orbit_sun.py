"""OrbitSunExplorer.compute (chapter 08) for a changed inclination, altitude or date;
budget 150 ms per slider move. The Sun over the year is computed once, in __init__."""

import itertools

import cubesat_thermal.widgets as widgets

EXPLORER = widgets.OrbitSunExplorer(draw=False)
INCLINATIONS = itertools.cycle([97.0, 98.3])
ALTITUDES = itertools.cycle([600.0, 900.0])
DAYS = itertools.cycle([63.0, 250.0])


def _values(**changed):
    values = {"inclination": 98.0, "altitude": 732.0, "day": 0.0}
    values.update(changed)
    return values


def cases():
    yield ("OrbitSunExplorer.compute, inclination changed",
           lambda: EXPLORER.compute(**_values(inclination=next(INCLINATIONS))), "budget 150 ms")
    yield ("OrbitSunExplorer.compute, altitude changed",
           lambda: EXPLORER.compute(**_values(altitude=next(ALTITUDES))), "budget 150 ms")
    yield ("OrbitSunExplorer.compute, date changed",
           lambda: EXPLORER.compute(**_values(day=next(DAYS))), "budget 150 ms")
    yield ("OrbitSunExplorer() construction (Sun over the year)",
           lambda: widgets.OrbitSunExplorer(draw=False), "once per explorer, for reference")
    yield ("OrbitSunExplorer.compute + draw, date changed",
           _compute_and_draw, "redraw, for reference")


def _compute_and_draw():
    import matplotlib.pyplot as plt

    fig = EXPLORER.draw(EXPLORER.compute(**_values(day=next(DAYS))))
    fig.canvas.draw()
    plt.close(fig)
