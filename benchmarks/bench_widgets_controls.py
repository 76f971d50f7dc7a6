"""Every control of every explorer of chapters 00-14, stepped in process as a
student steps it in the page (a slider by its step from where the chapter leaves it,
turned back at either end; a dropdown to its next option; a check box toggled; a date
by one day): the kernel's share of a slider move, split as the live benchmark splits it
(``cubesat_thermal.widgets.base.TIMINGS``: compute with the readout, the artists' update
with the draw or blit, the PNG encode), with how many steps drew the whole figure
rather than blitting over the kept picture. Less noisy than the browser; the round trip
is bench_browser_latency's. Run alone: ``python benchmarks/bench_widgets_controls.py
[ExplorerName ...]`` prints a table; through run.py each control is one case."""

import datetime
import statistics
import sys

import ipywidgets as widgets

import cubesat_thermal.widgets as w
from cubesat_thermal.widgets.base import TIMINGS

STEPS = 6

#: The explorers of chapters 00-14, with the arguments their chapter gives.
EXPLORERS = {
    "OpticsExplorer": {}, "OrbitExplorer": {}, "SolarExplorer": {}, "EarthIRExplorer": {}, "AlbedoExplorer": {},
    "TemperatureExplorer": {}, "LinearisationExplorer": {}, "FourierExplorer": {}, "OrbitSunExplorer": {},
    "BetaYearExplorer": {}, "ExtremesExplorer": {}, "RayTracingExplorer": {}, "InsulationExplorer": {},
    "RealSunExplorer": {}, "OwnCubeSatExplorer": {}, "SignOffExplorer": {},
    "FUNcubeExplorer": {"flight": (250.0, 300.0, 275.0), "eclipse_fraction": 0.35},
}


def _next(control, state):
    """The value one student step away (``state`` keeps a slider's direction)."""
    if isinstance(control, widgets.Checkbox):
        return not control.value
    if isinstance(control, (widgets.Dropdown, widgets.ToggleButtons)):
        values = [o[1] if isinstance(o, tuple) else o for o in control.options]
        return values[(values.index(control.value) + 1) % len(values)]
    if isinstance(control, widgets.DatePicker):
        return control.value + datetime.timedelta(days=1)
    if isinstance(control, widgets.FloatLogSlider):
        exponent = __import__("math").log(control.value, control.base)
        sign = state.setdefault("sign", 1)
        if not control.min <= exponent + sign * control.step <= control.max:
            sign = state["sign"] = -sign
        return control.base ** (exponent + sign * control.step)
    if not hasattr(control, "min"):               # a field: one unit up
        return control.value + 1
    sign = state.setdefault("sign", 1)
    if not control.min <= control.value + sign * control.step <= control.max:
        sign = state["sign"] = -sign
    return control.value + sign * control.step


def control_steps(explorer, name, steps=STEPS):
    """``steps`` student steps of control ``name`` (after one not counted): the
    TIMINGS records, one per refresh."""
    state, records = {}, []
    for i in range(steps + 1):
        before = TIMINGS[-1]["seq"] if TIMINGS else 0
        explorer.step(**{name: _next(explorer.controls[name], state)})
        if i:
            records.extend(r for r in TIMINGS if r["seq"] > before)
    return records


def summary(records):
    med = {p: statistics.median(r[p] or 0.0 for r in records) for p in ("compute", "draw", "encode")}
    return med, sum(bool(r["full"]) for r in records), len(records)


def cases():
    for cls, kwargs in EXPLORERS.items():
        explorer = getattr(w, cls)(**kwargs)
        for name in explorer.controls:
            if getattr(explorer.controls[name], "disabled", False):      # inert in this state
                continue
            state = {}
            yield (f"{cls}: {name}", lambda e=explorer, n=name, s=state: e.step(**{n: _next(e.controls[n], s)}),
                   "one student step, kernel side (compute + draw + PNG)")


if __name__ == "__main__":
    chosen = sys.argv[1:] or list(EXPLORERS)
    print(f"{'explorer':<24} {'control':<24} {'compute':>8} {'draw':>8} {'encode':>8} {'total':>8}  full draws")
    for cls in chosen:
        explorer = getattr(w, cls)(**EXPLORERS.get(cls, {}))
        for name in explorer.controls:
            if getattr(explorer.controls[name], "disabled", False):      # inert in this state
                continue
            med, full, n = summary(control_steps(explorer, name))
            print(f"{cls:<24} {name:<24} {med['compute']:>6.1f}ms {med['draw']:>6.1f}ms {med['encode']:>6.1f}ms "
                  f"{sum(med.values()):>6.1f}ms  {full}/{n}", flush=True)
