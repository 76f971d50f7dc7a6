"""Hypothesis settings for the property and fuzz tests.

``ci`` (the default) is derandomised, so a run is reproducible and a failure on one
machine fails on every machine, with few examples to stay within about a minute on two
cores. ``HYPOTHESIS_PROFILE=dev`` draws more examples at random, to look for new
counterexamples while developing."""

import os

import pytest
from hypothesis import HealthCheck, settings

from cubesat_thermal.environment import Environment

settings.register_profile(
    "ci", derandomize=True, max_examples=15, deadline=None, database=None, print_blob=True,
    suppress_health_check=[HealthCheck.too_slow],
)
settings.register_profile(
    "dev", max_examples=200, deadline=None, print_blob=True, suppress_health_check=[HealthCheck.too_slow],
)
settings.load_profile(os.environ.get("HYPOTHESIS_PROFILE", "ci"))


@pytest.fixture
def sky():
    """The paper's environment under a solar irradiance: ``sky(irradiance)``, W/m²."""
    def make(irradiance):
        return Environment(solar_irradiance=irradiance)
    return make


@pytest.fixture(autouse=True)
def _fresh_geometries():
    """Every test builds its load geometries afresh: a geometry kept by an earlier test
    would hide a fault in the code that builds it."""
    from cubesat_thermal.orbit_load import clear_geometry_cache

    clear_geometry_cache()
    yield
