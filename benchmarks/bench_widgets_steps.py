"""One slider step of every explorer, in process: compute alone, then the whole step
(compute, readout, updating the one figure's artists and encoding its PNG) through the
public ``Explorer.step``; the note gives the draw + encode share and the PNG size.
Each step flips the control between two values and clears what the explorer keeps from
earlier positions (``clear_cache``), so it costs what a first visit to a value costs
(the library's orbit geometries stay kept, as they do in class). Budget: 40 ms per step
(the ray tracer excepted), so that the browser's round trip lands within 100-250 ms."""

import cubesat_thermal.widgets as w

#: (explorer, control, two values it flips between).
MOVES = [
    ("OpticsExplorer", "cell_coverage", 60.0, 90.0),
    ("OpticsExplorer", "beta", 10.0, 70.0),
    ("OrbitExplorer", "altitude", 500.0, 900.0),
    ("SolarExplorer", "alpha_u", 0.3, 0.6),
    ("EarthIRExplorer", "altitude_km", 500.0, 900.0),
    ("AlbedoExplorer", "true_anomaly", 60.0, 100.0),
    ("TemperatureExplorer", "t_initial", 250.0, 320.0),
    ("LinearisationExplorer", "eps_u", 0.3, 0.6),
    ("FourierExplorer", "n_modes", 3, 5),
    ("OrbitSunExplorer", "inclination", 97.0, 99.0),
    ("BetaYearExplorer", "inclination", 97.0, 99.0),
    ("ExtremesExplorer", "raan", 120.0, 184.0),
    ("RayTracingExplorer", "true_anomaly", 60.0, 90.0),
    ("InsulationExplorer", "component_heat_capacity", 400.0, 500.0),
    ("RealSunExplorer", "eps_u", 0.05, 0.1),
    ("OwnCubeSatExplorer", "alpha_u", 0.4, 0.6),
    ("ExtremesExplorer", "eps_u", 0.06, 0.08),
]


def _flipper(explorer, name, first, second, whole):
    flip = [first, second]
    values = explorer.values()

    def run():
        flip.reverse()
        if hasattr(explorer, "clear_cache"):            # each step as a first visit to its value
            explorer.clear_cache()
        if whole:
            return explorer.step(**{name: flip[0]})
        values[name] = flip[0]
        return explorer.compute(**values)

    return run


def cases():
    for cls, name, first, second in MOVES:
        explorer = getattr(w, cls)(draw=True)
        if cls == "RayTracingExplorer":
            explorer.step(quantity="albedo")
        compute_name = f"{cls}: {name}, compute"
        yield (compute_name, _flipper(explorer, name, first, second, False), "budget 40 ms with the drawing")
        explorer.step(**{name: first})
        size = len(explorer.png) / 1e3
        yield (f"{cls}: {name}, step (compute + draw + PNG)", _flipper(explorer, name, first, second, True),
               f"budget 40 ms; PNG {size:.0f} kB")
