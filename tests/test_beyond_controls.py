"""Chapter 11's explorers: every enabled control, stepped as a student steps it, changes
what the explorer shows (its frame or its readout), and a disabled one could not."""

import numpy as np
import pytest
from frames import pixels

import cubesat_thermal.widgets as w


def _next(control):
    """One student step of ``control`` (as the page's arrow keys, next option or +1)."""
    options = getattr(control, "options", None)
    if options:
        values = [o[1] if isinstance(o, tuple) else o for o in options]
        return values[(values.index(control.value) + 1) % len(values)]
    if isinstance(control.value, bool):
        return not control.value
    if hasattr(control, "base"):                                      # a log slider
        return control.value * control.base ** control.step
    if hasattr(control, "max"):
        return control.value + control.step if control.value + control.step <= control.max else control.min
    return control.value + 1                                          # a number field


def _shown(explorer):
    return explorer.png, explorer.message.value


@pytest.mark.parametrize("make", [w.RayTracingExplorer, w.InsulationExplorer, w.RealSunExplorer])
def test_every_enabled_control_changes_what_is_shown(make):
    explorer = make()
    for name, control in explorer.controls.items():
        before = _shown(explorer)
        if control.disabled:
            continue
        explorer.step(**{name: _next(control)})
        assert explorer.error is None, name
        shown = _shown(explorer)
        assert shown[0] != before[0] or shown[1] != before[1], f"{name} changed nothing"


def test_true_anomaly_is_enabled_for_the_albedo_alone():
    explorer = w.RayTracingExplorer()
    nu = explorer.controls["true_anomaly"]
    assert nu.disabled and explorer.state["quantity"] == "infrared"
    # Disabled because it cannot change anything: the same frame and readout.
    before = _shown(explorer)
    explorer.step(true_anomaly=nu.value + 5.0)
    # the same readout, and the same picture to a unit or two of the 8-bit colour (a text
    # drawn afresh the first time is laid over from kept pixels the second)
    assert _shown(explorer)[1] == before[1]
    assert np.abs(pixels(_shown(explorer)[0]) - pixels(before[0])).max() <= 2
    explorer.step(quantity="albedo")
    assert not nu.disabled
    # Even where the face sees only night ground (F̃ = 0 at ν = 150° and 155°) a step
    # shows, in the readout's ν.
    explorer.step(true_anomaly=150.0)
    assert explorer.state["estimate"] == 0.0 and "ν = 150°" in explorer.message.value
    before = _shown(explorer)
    explorer.step(true_anomaly=155.0)
    assert explorer.state["estimate"] == 0.0 and _shown(explorer)[1] != before[1]
    explorer.step(quantity="infrared")
    assert nu.disabled
    assert not w.RayTracingExplorer(quantity="albedo", draw=False).controls["true_anomaly"].disabled


def test_seed_changes_the_estimate_and_is_named():
    explorer = w.RayTracingExplorer(draw=False)
    first = explorer.state["estimate"]
    explorer.step(seed=2019)
    assert explorer.state["estimate"] != first
    assert "(seed 2019)" in explorer.message.value
