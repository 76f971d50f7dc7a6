"""What the student feels: every control of every explorer, to pixels, in a live
JupyterLab, in Chromium.

For every explorer of every chapter (the chapter opened in JupyterLab and run with Run
All Cells), each control in turn (every slider, dropdown, toggle, check box and field,
in page order) is moved STEPS times, one step at a time, after one warm-up step not
counted: a slider by an arrow key on its handle (turned back at either end), a dropdown
to its next option, toggle buttons to the next button, a check box clicked, a field by
one unit. Each step is split into

- "compute": the kernel's compute and readout (``Explorer.compute``, ``readout``);
- "draw": the artists' update and the figure's Agg draw, or the blit of the moving
  artists over the kept static picture (the share of full draws is printed too);
- "encode": the PNG encode;
- "to pixels": in the page (``performance.now()``), from the first key, pointer or
  change event to the new image decoded and the next animation frame started.

The first three are read back from the kernel after each step
(``cubesat_thermal.widgets.base.TIMINGS``, through a second client on the kernel's
websocket, outside the timed window); "to pixels" less their sum is the round trip
(messages, the browser's decode and paint). A control whose step brings no new image
but a changed readout is timed to the readout (marked "readout"); one that changes
nothing within 30 s is marked "none". The table gives the median and the maximum per
control, ms.

Needs Chromium, Playwright and JupyterLab (``make bench`` installs the last two); says
so and measures nothing without them. Starts one JupyterLab server on a temporary copy
of notebooks/ and ends it by its process id. Run alone:
``python benchmarks/bench_browser_latency.py [chapter-prefix ...]`` (``STEPS=n`` in the
environment for another number of steps).
"""

import os
import pathlib
import statistics
import sys

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parents[1] / "tests" / "live"))
import lab as L  # noqa: E402

STEPS = int(os.environ.get("STEPS", "4"))
BUDGET_MS = 150

ROWS = []   # dicts: chapter, explorer, title, control, kind, answer, and lists per part


def _title(root):
    return root.evaluate("r => { const b = r.querySelector('b'); return b ? b.innerText.trim() : ''; }")


def _measured_step(server, kernel, root, k, kind, state):
    """One step of control ``k``: the page's latency dict with the kernel's parts (summed
    over the refreshes the step caused) as ``compute``, ``draw``, ``encode``, ``full``."""
    lat = L.step_control(root, k, kind, state)
    records = L.explorer_timings(server, kernel, after=state.get("seq", 0))
    if records:
        state["seq"] = records[-1]["seq"]
    lat["refreshes"] = len(records)
    for part in ("compute", "draw", "encode"):
        lat[part] = sum(r[part] or 0.0 for r in records) if records else None
    lat["full"] = any(r["full"] for r in records)
    return lat


def _python_step(server, kernel, root, k, kind, state):
    def run():
        _measured_step(server, kernel, root, k, kind, state)
    return run


def measure_control(server, kernel, root, k, kind, steps):
    """``steps`` timed steps of control ``k`` after one warm-up step: a row's lists."""
    state = {}
    last = L.explorer_timings(server, kernel)
    state["seq"] = last[-1]["seq"] if last else 0
    row = {"px": [], "compute": [], "draw": [], "encode": [], "full": 0, "answers": [], "refreshes": []}
    if L.disabled(root, k):                 # inert in the present state of another control
        row["answers"].append("disabled")
        return row, state
    for i in range(steps + 1):
        lat = _measured_step(server, kernel, root, k, kind, state)
        if not i:
            continue
        answer = "image" if lat["painted"] is not None else ("readout" if lat["text"] is not None else "none")
        row["answers"].append(answer)
        row["px"].append(lat["painted"] if answer == "image" else lat["text"])
        row["refreshes"].append(lat["refreshes"])
        for part in ("compute", "draw", "encode"):
            if lat[part] is not None:
                row[part].append(lat[part])
        row["full"] += bool(lat["full"])
    return row, state


def cases(prefixes=(), steps=STEPS):
    """Measures each chapter's controls when its turn comes, then prints the table."""
    missing = L.missing()
    if missing:
        print(f"browser latency not measured: {missing}")
        return
    from playwright.sync_api import sync_playwright

    ROWS.clear()
    server = L.LabServer()
    try:
        with sync_playwright() as p:
            browser = L.launch(p)
            for name in L.chapters():
                if prefixes and not name.startswith(tuple(prefixes)):
                    continue
                page = browser.new_page(viewport={"width": 1280, "height": 900})
                try:
                    L.open_notebook(page, server, name)
                    L.run_all(page)
                    try:
                        roots = L.wait_explorers(page, L.stored_explorers(name), timeout=240_000)
                    except Exception as err:        # a loaded machine: say so, measure the rest
                        print(f"{name}: explorers not drawn ({type(err).__name__}); not measured", flush=True)
                        continue
                    kernel = L.kernel_id(server, name)
                    for i in range(roots.count()):
                        root = roots.nth(i)
                        root.scroll_into_view_if_needed()
                        title = _title(root)
                        for k, (kind, label) in enumerate(L.controls(root)):
                            row, state = measure_control(server, kernel, root, k, kind, steps)
                            row.update(chapter=name, explorer=i, title=title, control=label, kind=kind)
                            ROWS.append(row)
                            table([row], header=not ROWS[:-1], totals=False)
                            if not row["px"] or None in row["px"]:
                                continue
                            yield (f"{name[:2]} #{i} {label}"[:58], _python_step(server, kernel, root, k, kind, state),
                                   f"in page: to pixels median {statistics.median(row['px']):.0f} ms, "
                                   f"max {max(row['px']):.0f} ms over {len(row['px'])} steps; budget {BUDGET_MS} ms")
                finally:
                    page.close()
                    server.shut_down_kernels(name)
            browser.close()
    finally:
        server.stop()
        table(ROWS)


def _med(values):
    return f"{statistics.median(values):>6.0f}" if values else f"{'–':>6}"


def table(rows, header=True, totals=True):
    """Per control: to pixels median and maximum, the kernel's parts (medians) and the
    round trip (to pixels less the parts, median), ms."""
    if header:
        print()
        print(f"{'ch':<3} {'#':>2} {'control':<34} {'kind':<8} {'n':>2} {'px med':>6} {'px max':>6} "
              f"{'compute':>7} {'draw':>6} {'encode':>6} {'trip':>6} {'full':>4} answer")
    for r in rows:
        px = [x for x in r["px"] if x is not None]
        trips = [p - c - d - e for p, c, d, e in zip(r["px"], r["compute"], r["draw"], r["encode"])
                 if p is not None] if len(r["compute"]) == len(r["px"]) else []
        answers = "/".join(sorted(set(r["answers"])))
        refreshes = max(r["refreshes"], default=0)
        note = answers + (f", {refreshes} refreshes a step" if refreshes > 1 else "")
        print(f"{r['chapter'][:2]:<3} {r['explorer']:>2} {r['control'][:34]:<34} {r['kind']:<8} {len(r['px']):>2} "
              f"{_med(px)} {(max(px) if px else float('nan')):>6.0f} {_med(r['compute']):>7} {_med(r['draw'])} "
              f"{_med(r['encode'])} {_med(trips)} {r['full']:>4} {note}")
    every = [x for r in rows for x in r["px"] if x is not None]
    if every and totals:
        per_control = [statistics.median([x for x in r["px"] if x is not None]) for r in rows
                       if any(x is not None for x in r["px"])]
        over = sum(1 for r in rows if r["px"] and None not in r["px"]
                   and (statistics.median(r["px"]) > BUDGET_MS or max(r["px"]) > 250))
        print(f"all {len(rows)} controls, {len(every)} steps: to pixels median {statistics.median(every):.0f} ms, "
              f"max {max(every):.0f} ms; median of the per-control medians {statistics.median(per_control):.0f} ms; "
              f"{over} controls over {BUDGET_MS} ms median or 250 ms max")
    print(flush=True)


if __name__ == "__main__":
    sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
    from _common import best_of

    print(f"{'module':<8} {'case':<58} {'time':>12}   note")
    for name, function, note in cases(sys.argv[1:]):
        seconds = best_of(function, repeat=1)
        print(f"{'browser':<8} {name:<58} {seconds * 1e3:>9.2f} ms   {note}", flush=True)
