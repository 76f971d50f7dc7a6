"""OrbitExplorer.compute (chapter 01) for a changed altitude; budget 150 ms per slider move."""

import cubesat_thermal.widgets as widgets

EXPLORER = widgets.OrbitExplorer(draw=False)


def cases():
    for altitude_km in (600.0, 900.0, 2000.0):
        yield (f"OrbitExplorer.compute, altitude = {altitude_km:.0f} km",
               lambda h=altitude_km: EXPLORER.compute(altitude=h), "budget 150 ms")
    yield ("OrbitExplorer.compute + draw (Fig 3), altitude = 900 km",
           lambda: _compute_and_draw(900.0), "redraw, for reference")


def _compute_and_draw(altitude_km):
    import matplotlib.pyplot as plt

    fig = EXPLORER.draw(EXPLORER.compute(altitude=altitude_km))
    fig.canvas.draw()
    plt.close(fig)
