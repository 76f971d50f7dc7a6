"""Chapter 00's explorer: the compute behind one slider change."""

from cubesat_thermal.widgets import OpticsExplorer


def cases():
    explorer = OpticsExplorer(draw=False)
    values = explorer.values()
    values["eps_u"] = 0.1
    yield "OpticsExplorer.compute, eps_u changed", lambda: explorer.compute(**values), "budget 150 ms"
