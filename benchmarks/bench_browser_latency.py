"""What the student feels: slider to pixels, in a live JupyterLab, in Chromium.

For every explorer of every chapter (the chapter opened in JupyterLab and run with
Run All Cells), the first slider is moved by STEPS key presses on its handle, one at a
time. Each step is timed in the page (``performance.now()``) from the keydown event to

- "to DOM": the new image (a new element or a different src) in the explorer's Output
  widget, and
- "to pixels": that image decoded and the next animation frame started.

The table gives the median and the maximum over the steps (one warm-up step first, not
counted). The run.py line of each explorer is the best time of one further step seen
from Python (key press to painted frame), noted with the in-page median and maximum.

Needs Chromium, Playwright and JupyterLab (``make bench`` installs the last two); says
so and measures nothing without them. Starts one JupyterLab server on a temporary copy
of notebooks/ and ends it by its process id. Run alone:
``python benchmarks/bench_browser_latency.py [chapter-prefix ...]``.
"""

import pathlib
import statistics
import sys

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parents[1] / "tests" / "live"))
import lab as L  # noqa: E402

STEPS = 12
BUDGET_MS = 150

ARM = """(root, handle) => {
    const sel = '.widget-output img, .jupyter-widgets-output-area img';
    const img0 = root.querySelector(sel);
    const before = img0 ? img0.getAttribute('src') : null;
    const lat = window.__latency = {t0: null, dom: null, painted: null};
    handle.addEventListener('keydown', () => { lat.t0 = performance.now(); }, {once: true, capture: true});
    const obs = new MutationObserver(() => {
        const img = root.querySelector(sel);
        // a new image element, or a new src: the frame arrived (an identical PNG of an
        // unchanged figure still arrives as a new element of the re-rendered output)
        if (!img || (img === img0 && img.getAttribute('src') === before) || lat.dom !== null
            || lat.t0 === null) return;
        lat.dom = performance.now() - lat.t0;
        obs.disconnect();
        img.decode().catch(() => null).then(() => requestAnimationFrame(() => {
            lat.painted = performance.now() - lat.t0; }));
    });
    obs.observe(root, {subtree: true, childList: true, attributes: true, attributeFilter: ['src']});
}"""


def _direction(handle, direction):
    """Keep stepping the same way; turn back at either end of the slider."""
    now, low, high = (handle.get_attribute(a) for a in ("aria-valuenow", "aria-valuemin", "aria-valuemax"))
    if now is not None and high is not None and float(now) >= float(high):
        return "ArrowLeft"
    if now is not None and low is not None and float(now) <= float(low):
        return "ArrowRight"
    return direction


def _timed_step(page, root, handle, direction, timeout=60_000):
    """One key press timed in the page: (to DOM ms, to pixels ms, direction used)."""
    direction = _direction(handle, direction)
    root.evaluate(ARM, handle.element_handle())
    handle.press(direction)
    page.wait_for_function("() => window.__latency && window.__latency.painted !== null",
                           timeout=timeout, polling="raf")
    lat = page.evaluate("() => window.__latency")
    return lat["dom"], lat["painted"], direction


def _python_step(page, root, handle):
    """A zero-argument function: one key press, until its new frame is painted."""
    state = {"direction": "ArrowRight"}

    def run():
        *_, state["direction"] = _timed_step(page, root, handle, state["direction"])

    return run


def _labels(root):
    return root.evaluate("""(r) => {
        const b = r.querySelector('b'); const s = r.querySelector('.widget-slider .widget-label');
        return [b ? b.innerText.trim() : '', s ? s.innerText.trim() : '']; }""")


ROWS = []   # (chapter, explorer index, title, slider, [to DOM ms], [to pixels ms])


def cases(prefixes=(), steps=STEPS):
    """Measures each chapter's explorers when its turn comes (the chapter stays open while
    run.py times the one-step cases), then prints the whole table."""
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
                    roots = L.wait_explorers(page, L.stored_explorers(name))
                    for i in range(roots.count()):
                        root = roots.nth(i)
                        root.scroll_into_view_if_needed()
                        handle = L.first_slider(root)
                        if not handle.count():
                            continue
                        title, slider = _labels(root)
                        handle.focus()
                        direction, dom, painted = "ArrowRight", [], []
                        for k in range(steps + 1):
                            d, px, direction = _timed_step(page, root, handle, direction)
                            if k:                       # the first step warms up
                                dom.append(d)
                                painted.append(px)
                        ROWS.append((name, i, title, slider, dom, painted))
                        yield (f"{name[:2]} #{i} {slider}"[:58], _python_step(page, root, handle),
                               f"in page: to pixels median {statistics.median(painted):.0f} ms, "
                               f"max {max(painted):.0f} ms over {len(painted)} steps; budget {BUDGET_MS} ms")
                finally:
                    page.close()
                    server.shut_down_kernels(name)
            browser.close()
    finally:
        server.stop()
    table(ROWS)


def table(rows):
    """The slider-to-pixels table: median and maximum per explorer, ms."""
    print()
    print(f"{'chapter':<26} {'#':>2} {'explorer / first slider':<62} {'steps':>5} "
          f"{'DOM med':>8} {'DOM max':>8} {'px med':>8} {'px max':>8}")
    for name, i, title, slider, dom, painted in rows:
        label = f"{title[:36]}… / {slider}" if len(title) > 37 else (f"{title} / {slider}" if title else slider)
        print(f"{name.removesuffix('.ipynb'):<26} {i:>2} {label[:62]:<62} {len(dom):>5} "
              f"{statistics.median(dom):>6.0f}ms {max(dom):>6.0f}ms "
              f"{statistics.median(painted):>6.0f}ms {max(painted):>6.0f}ms")
    if rows:
        every = [x for row in rows for x in row[5]]
        print(f"{'all explorers':<26} {'':>2} {'':<62} {len(every):>5} {'':>8} {'':>8} "
              f"{statistics.median(every):>6.0f}ms {max(every):>6.0f}ms")
    print(flush=True)


if __name__ == "__main__":
    sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
    from _common import best_of

    spec_cases = cases
    print(f"{'module':<8} {'case':<58} {'time':>12}   note")
    for name, function, note in spec_cases(sys.argv[1:]):
        seconds = best_of(function, repeat=1)
        print(f"{'browser':<8} {name:<58} {seconds * 1e3:>9.2f} ms   {note}", flush=True)
