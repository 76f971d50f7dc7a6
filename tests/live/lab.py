"""JupyterLab started for a test or a benchmark, and the notebook actions a student does.

``LabServer`` starts ``python -m jupyterlab`` from the running interpreter's environment
on 127.0.0.1 (a fresh port, a random token, no browser) with its root directory on a
temporary copy of ``notebooks/`` (and ``book/``, which the chapters link to, and
``examples/``, the mission files chapter 12 reads, and ``tests/data/``, the reference
tables of chapter 14), so the
stored notebooks are never touched. Settings and workspaces live in that temporary
folder too: every cell is attached to the page (windowing mode "none"), no news, no
update check, no restored layout. ``stop()`` ends the server by its process id.

``open_notebook``, ``run_all`` and the explorer helpers drive Chromium through
Playwright's sync API. Used by ``tests/live`` and ``benchmarks/bench_browser_latency.py``.
"""

import json
import os
import pathlib
import secrets
import shutil
import signal
import socket
import subprocess
import sys
import tempfile
import time
import urllib.error
import urllib.request

ROOT = pathlib.Path(__file__).resolve().parents[2]
NOTEBOOKS = ROOT / "notebooks"
CHROMIUM = shutil.which("chromium") or shutil.which("chromium-browser")
CHROMIUM_ARGS = ["--no-sandbox", "--disable-gpu", "--disable-background-networking",
                 "--disable-component-update", "--disable-sync", "--no-first-run", "--disable-quic"]

SETTINGS = {
    "@jupyterlab/notebook-extension/tracker.jupyterlab-settings": {"windowingMode": "none"},
    "@jupyterlab/apputils-extension/notification.jupyterlab-settings": {
        "fetchNews": "false", "checkForUpdates": False},
}


def chapters():
    return sorted(p.name for p in NOTEBOOKS.glob("[0-9][0-9]-*.ipynb"))


def missing():
    """Why the live checks cannot run here, or None."""
    if CHROMIUM is None:
        return "Chromium is not installed (Debian: apt-get install chromium)"
    try:
        import playwright.sync_api  # noqa: F401
    except ImportError:
        return "Playwright's Python package is not installed (it is in requirements.lock)"
    try:
        import jupyterlab  # noqa: F401
        import jupyterlab_myst  # noqa: F401
    except ImportError as err:
        return f"{err.name} is not installed (it is in requirements.lock)"
    return None


def _free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


class LabServer:
    def __init__(self, startup_timeout=120):
        self.tmp = pathlib.Path(tempfile.mkdtemp(prefix="live-lab-"))
        self.root = self.tmp / "root"
        shutil.copytree(NOTEBOOKS, self.root / "notebooks",
                        ignore=shutil.ignore_patterns(".ipynb_checkpoints", "__pycache__"))
        if (ROOT / "book").is_dir():
            shutil.copytree(ROOT / "book", self.root / "book", ignore=shutil.ignore_patterns("_ext"))
        if (ROOT / "examples").is_dir():      # the mission files chapter 12 reads
            shutil.copytree(ROOT / "examples", self.root / "examples")
        if (ROOT / "tests" / "data").is_dir():     # the reference tables chapter 14 reads
            shutil.copytree(ROOT / "tests" / "data", self.root / "tests" / "data")
        settings = self.tmp / "settings"
        for name, values in SETTINGS.items():
            path = settings / name
            path.parent.mkdir(parents=True, exist_ok=True)
            path.write_text(json.dumps(values))
        self.port = _free_port()
        self.token = secrets.token_hex(16)
        self.url = f"http://127.0.0.1:{self.port}/"
        self.log = open(self.tmp / "server.log", "wb")
        env = dict(os.environ, JUPYTER_RUNTIME_DIR=str(self.tmp / "runtime"), PYDEVD_DISABLE_FILE_VALIDATION="1")
        self.process = subprocess.Popen(
            [sys.executable, "-m", "jupyterlab", "--no-browser",
             "--ServerApp.ip=127.0.0.1", f"--ServerApp.port={self.port}", "--ServerApp.port_retries=0",
             f"--IdentityProvider.token={self.token}", f"--ServerApp.root_dir={self.root}",
             f"--LabApp.user_settings_dir={settings}", f"--LabApp.workspaces_dir={self.tmp / 'workspaces'}",
             "--LabApp.news_url=", "--LabApp.check_for_updates_class=jupyterlab.NeverCheckForUpdate",
             "--LabApp.extension_manager=readonly", "--ServerApp.open_browser=False"]
            + (["--allow-root"] if hasattr(os, "geteuid") and os.geteuid() == 0 else []),
            stdout=self.log, stderr=subprocess.STDOUT, env=env, start_new_session=True)
        deadline = time.monotonic() + startup_timeout
        while True:
            if self.process.poll() is not None:
                log = self.log_text()
                self.stop()
                raise RuntimeError(f"JupyterLab exited with {self.process.returncode}:\n{log}")
            try:
                with urllib.request.urlopen(f"{self.url}api/status?token={self.token}", timeout=2) as r:
                    if r.status == 200:
                        break
            except OSError:
                pass
            if time.monotonic() > deadline:
                log = self.log_text()
                self.stop()
                raise RuntimeError(f"JupyterLab did not answer in {startup_timeout} s:\n{log}")
            time.sleep(0.3)

    def log_text(self):
        self.log.flush()
        return (self.tmp / "server.log").read_text(errors="replace")[-4000:]

    def notebook_url(self, name):
        return f"{self.url}lab/tree/notebooks/{name}?token={self.token}&reset"

    def api(self, path, method="GET", attempts=1):
        """A call to the server's REST API; the decoded JSON answer (None if empty).
        An HTTP error is retried ``attempts - 1`` times, then raised with the server's
        message."""
        request = urllib.request.Request(f"{self.url}api/{path}", method=method,
                                         headers={"Authorization": f"token {self.token}"})
        for attempt in range(attempts):
            try:
                with urllib.request.urlopen(request, timeout=30) as response:
                    body = response.read()
                return json.loads(body) if body else None
            except urllib.error.HTTPError as err:
                message = err.read().decode(errors="replace")[:500]
                if attempt + 1 == attempts:
                    raise RuntimeError(f"{method} api/{path}: HTTP {err.code}: {message}") from None
                time.sleep(1.0)

    def shut_down_kernels(self, name):
        """End the sessions (and kernels) of notebook ``name``."""
        for session in self.api("sessions"):
            if session.get("path", "").endswith(name):
                self.api(f"sessions/{session['id']}", method="DELETE")

    def stop(self):
        """End the server (and the kernels it started, in its process group) by its id."""
        if self.process.poll() is None:
            try:
                os.killpg(self.process.pid, signal.SIGTERM)
            except ProcessLookupError:
                pass
            try:
                self.process.wait(timeout=15)
            except subprocess.TimeoutExpired:
                os.killpg(self.process.pid, signal.SIGKILL)
                self.process.wait(timeout=5)
        self.log.close()
        shutil.rmtree(self.tmp, ignore_errors=True)


def dialogs(page):
    """The text of every JupyterLab dialog open in ``page``."""
    return [t.strip()[:300] for t in page.locator(".jp-Dialog").all_inner_texts()]


def launch(playwright):
    return playwright.chromium.launch(executable_path=CHROMIUM, args=CHROMIUM_ARGS)


# --- notebook actions ------------------------------------------------------------------

NOTEBOOK = ".jp-NotebookPanel:not(.lm-mod-hidden)"


def open_notebook(page, lab, name, timeout=120_000):
    """Open ``name`` in a fresh layout and wait until its kernel is idle."""
    page.goto(lab.notebook_url(name), wait_until="domcontentloaded")
    page.wait_for_selector(f"{NOTEBOOK} .jp-Notebook .jp-Cell", timeout=timeout)
    wait_idle(page, timeout=timeout)


def kernel_status(page):
    return page.evaluate("""() => {
        const el = document.querySelector('%s .jp-Notebook-ExecutionIndicator');
        return el ? el.getAttribute('data-status') : null; }""" % NOTEBOOK)


def wait_idle(page, timeout=300_000, settle=0.5):
    """Wait until the execution indicator says idle and no prompt shows [*], held for ``settle`` s."""
    deadline = time.monotonic() + timeout / 1000
    idle_since = None
    while True:
        busy = page.evaluate("""() => {
            const el = document.querySelector('%s .jp-Notebook-ExecutionIndicator');
            const status = el ? el.getAttribute('data-status') : 'unknown';
            const queued = Array.from(document.querySelectorAll('%s .jp-InputPrompt'))
                .some(p => p.textContent.includes('*'));
            return status !== 'idle' || queued; }""" % (NOTEBOOK, NOTEBOOK))
        now = time.monotonic()
        if not busy:
            idle_since = idle_since or now
            if now - idle_since >= settle:
                return
        else:
            idle_since = None
        if now > deadline:
            raise TimeoutError(f"kernel still busy after {timeout / 1000:.0f} s (status {kernel_status(page)})")
        time.sleep(0.2)


def run_all(page, timeout=600_000):
    """Run → Run All Cells, through the menu bar, then wait for the kernel to go idle."""
    page.click(f"{NOTEBOOK} .jp-Notebook")
    page.locator(".lm-MenuBar-itemLabel", has_text="Run").first.click()
    page.locator(".lm-Menu-item:visible", has_text="Run All Cells").first.click()
    # The first cell is queued at once; give the indicator the chance to leave idle.
    page.wait_for_function("""() => Array.from(document.querySelectorAll('%s .jp-InputPrompt'))
        .some(p => p.textContent.includes('*')) ||
        document.querySelector('%s .jp-Notebook-ExecutionIndicator')?.getAttribute('data-status') !== 'idle'"""
                           % (NOTEBOOK, NOTEBOOK), timeout=30_000)
    wait_idle(page, timeout=timeout)


def save_and_read(page, lab, name, timeout=60):
    """Save the open notebook from JupyterLab (Ctrl+S) and return it as saved (nbformat
    JSON from the contents API). The read waits for the save to be over: the file's
    modification time has moved and the document's tab is no longer marked dirty (a read
    during the server's atomic write can find a half-written file)."""
    path = f"contents/notebooks/{name}"
    before = lab.api(f"{path}?content=0")["last_modified"]
    page.click(f"{NOTEBOOK} .jp-Notebook")
    page.keyboard.press("Escape")
    page.keyboard.press("Control+s")
    deadline = time.monotonic() + timeout
    while lab.api(f"{path}?content=0")["last_modified"] == before:
        if time.monotonic() > deadline:
            raise TimeoutError(f"{name} was not saved in {timeout} s; dialogs: {dialogs(page)}")
        time.sleep(0.2)
    page.wait_for_function("""() => {
        const t = document.querySelector('#jp-main-dock-panel .lm-TabBar-tab.lm-mod-current');
        return t && !t.classList.contains('jp-mod-dirty'); }""", timeout=timeout * 1000)
    time.sleep(0.5)
    return lab.api(f"{path}?content=1", attempts=3)["content"]


def explorers(page):
    """A locator for each explorer's root (the top-level VBox of a widget-view output)."""
    return page.locator(f"{NOTEBOOK} .jp-OutputArea-output > .jupyter-widgets.widget-vbox")


def stored_explorers(name):
    """How many explorers (widget-view outputs) the stored notebook ``name`` shows."""
    nb = json.loads((NOTEBOOKS / name).read_text())
    return sum(1 for cell in nb["cells"] if cell["cell_type"] == "code" for out in cell.get("outputs", [])
               if "application/vnd.jupyter.widget-view+json" in out.get("data", {}))


def wait_explorers(page, count, timeout=60_000):
    """Wait until ``count`` explorers are drawn, each with its figure (the widget manager
    draws views after the kernel has gone idle, the first time after loading its code)."""
    page.wait_for_function("""(n) => {
        const roots = Array.from(document.querySelectorAll('%s .jp-OutputArea-output > .jupyter-widgets.widget-vbox'));
        return roots.length >= n && roots.every(
            r => r.querySelector('.widget-output img, .jupyter-widgets-output-area img'));
    }""" % NOTEBOOK, arg=count, timeout=timeout)
    return explorers(page)


def explorer_image(root):
    """The src of the image in the explorer's Output widget ('' if none)."""
    return root.evaluate("""r => { const img = r.querySelector('.widget-output img, .jupyter-widgets-output-area img');
                                  return img ? img.getAttribute('src') : ''; }""")


def first_slider(root):
    return root.locator(".widget-slider .noUi-handle, .widget-slider .ui-slider-handle").first


def step_slider(root, handle, direction=None):
    """Press an arrow key on the slider's handle; returns the key used. Steps right unless
    the handle sits at its maximum (``direction`` forces "ArrowRight" or "ArrowLeft")."""
    if direction is None:
        now, top = handle.get_attribute("aria-valuenow"), handle.get_attribute("aria-valuemax")
        direction = "ArrowLeft" if now is not None and top is not None and float(now) >= float(top) else "ArrowRight"
    handle.focus()
    handle.press(direction)
    return direction


def wait_image_change(root, before, timeout=60_000):
    """Wait until the explorer's image src differs from ``before``; returns the new src."""
    root.page.wait_for_function(
        """([r, before]) => { const img = r.querySelector('.widget-output img, .jupyter-widgets-output-area img');
                              return img && img.getAttribute('src') && img.getAttribute('src') !== before; }""",
        arg=[root.element_handle(), before], timeout=timeout, polling="raf")
    return explorer_image(root)


# --- the kernel behind a page ----------------------------------------------------------

def kernel_id(lab, name):
    """The id of the kernel of notebook ``name``'s session (None without one)."""
    for session in lab.api("sessions"):
        if session.get("path", "").endswith(name):
            return session["kernel"]["id"]
    return None


def kernel_eval(lab, kernel, expression, setup="", timeout=60):
    """Evaluate ``expression`` in a running kernel from a second client (the page's own
    session is left alone): ``setup`` is run first, silently, and the expression's repr
    comes back from the execute reply (``user_expressions``). The exchange runs on the
    kernel's websocket in a thread of its own, away from Playwright's event loop."""
    import asyncio
    import concurrent.futures
    import uuid

    from tornado.websocket import websocket_connect

    async def exchange():
        url = f"ws://127.0.0.1:{lab.port}/api/kernels/{kernel}/channels?token={lab.token}"
        ws = await websocket_connect(url)
        try:
            msg_id = uuid.uuid4().hex
            ws.write_message(json.dumps({
                "header": {"msg_id": msg_id, "msg_type": "execute_request", "username": "bench",
                           "session": uuid.uuid4().hex, "version": "5.3", "date": ""},
                "parent_header": {}, "metadata": {}, "channel": "shell", "buffers": [],
                "content": {"code": setup, "silent": True, "store_history": False,
                            "user_expressions": {"value": expression}, "allow_stdin": False,
                            "stop_on_error": True}}))
            while True:
                raw = await asyncio.wait_for(ws.read_message(), timeout)
                if raw is None:
                    raise RuntimeError("the kernel's websocket closed")
                if isinstance(raw, bytes):
                    continue
                msg = json.loads(raw)
                reply = msg["header"]["msg_type"] == "execute_reply"
                if reply and msg.get("parent_header", {}).get("msg_id") == msg_id:
                    content = msg["content"]
                    if content.get("status") != "ok":
                        raise RuntimeError(f"kernel: {content.get('ename')}: {content.get('evalue')}")
                    value = content["user_expressions"]["value"]
                    if value.get("status") != "ok":
                        raise RuntimeError(f"kernel: {value.get('ename')}: {value.get('evalue')}")
                    return value["data"]["text/plain"]
        finally:
            ws.close()

    with concurrent.futures.ThreadPoolExecutor(1) as pool:
        return pool.submit(asyncio.run, exchange()).result(timeout + 5)


def explorer_timings(lab, kernel, after=0):
    """The kernel's per-refresh costs (``cubesat_thermal.widgets.base.TIMINGS``) with a
    sequence number above ``after``: a list of dicts."""
    import ast
    text = kernel_eval(lab, kernel, f"__import__('json').dumps([t for t in _b.TIMINGS if t['seq'] > {int(after)}])",
                       setup="import cubesat_thermal.widgets.base as _b")
    return json.loads(ast.literal_eval(text))


# --- every control of an explorer ------------------------------------------------------

#: The controls of an explorer, in page order: slider handles, dropdowns, toggle buttons,
#: check boxes, number and date fields, disabled ones too (so that a control's index
#: stays its own while others are disabled and enabled): see :func:`disabled`.
CONTROLS = (".widget-slider .noUi-handle, .widget-dropdown select, .widget-toggle-buttons, "
            ".widget-checkbox input[type=checkbox], .widget-text input, .widget-datepicker input")

_CONTROLS_JS = """(r, sel) => Array.from(r.querySelectorAll(sel)).map(el => {
    const kind = el.classList.contains('noUi-handle') ? 'slider'
        : el.tagName === 'SELECT' ? 'dropdown'
        : el.classList.contains('widget-toggle-buttons') ? 'toggle'
        : el.type === 'checkbox' ? 'checkbox'
        : el.type === 'date' || el.closest('.widget-datepicker') ? 'date' : 'number';
    const box = el.closest('.widget-inline-hbox, .widget-checkbox, .widget-toggle-buttons, .widget-hbox');
    const label = box ? (box.querySelector('.widget-label') || box).innerText.trim() : '';
    return [kind, label.split('\\n')[0].slice(0, 60)]; })"""

#: Arms the timing of one step in the page (``window.__latency``): ``t0`` at the first
#: key, pointer, input or change event inside the explorer; ``dom`` when a new image (a
#: new element or src) is in its Output widget, ``painted`` when that image is decoded
#: and the next frame has started; ``text`` when the readout's text has changed. ``same``
#: says whether the new image's src equals the one before (a frame of an unchanged figure).
ARM = """(root, [wait, timeout]) => {
    const sel = '.widget-output img, .jupyter-widgets-output-area img';
    // textContent, not innerText: innerText lays the page out, and this runs at every
    // mutation of the explorer (a couple of hundred a step), in the path to the paint
    const readout = () => Array.from(root.querySelectorAll('.widget-html-content'))
        .map(e => e.textContent).join('\\n');
    const img0 = root.querySelector(sel);
    const before = img0 ? img0.getAttribute('src') : null;
    const text0 = readout();
    const lat = window.__latency = {t0: null, dom: null, painted: null, text: null, same: null,
                                    tracebacks: 0};
    // Answered: a new frame painted, or a changed readout with no new frame ``wait`` ms
    // later, or nothing within ``timeout`` ms. A promise the step awaits, so nothing
    // polls the page while the kernel computes (a poll at every animation frame took
    // the page's main thread for about 12 ms each, on the kernel's machine).
    let answered;
    window.__answered = new Promise(resolve => { answered = resolve; });
    setTimeout(() => answered(), timeout);
    const start = () => { if (lat.t0 === null) lat.t0 = performance.now(); };
    for (const ev of ['keydown', 'pointerdown', 'input', 'change'])
        root.addEventListener(ev, start, {once: true, capture: true});
    const obs = new MutationObserver(() => {
        if (lat.t0 === null) return;
        if (lat.text === null && readout() !== text0) {
            lat.text = performance.now() - lat.t0;
            setTimeout(() => { if (lat.dom === null) answered(); }, wait);
        }
        lat.tracebacks = root.querySelectorAll(
            '.jp-RenderedText[data-mime-type="application/vnd.jupyter.stderr"]').length;
        const img = root.querySelector(sel);
        if (!img || (img === img0 && img.getAttribute('src') === before) || lat.dom !== null) return;
        lat.dom = performance.now() - lat.t0;
        lat.same = img.getAttribute('src') === before;
        img.decode().catch(() => null).then(() => requestAnimationFrame(() => {
            lat.painted = performance.now() - lat.t0; answered(); }));
    });
    obs.observe(root, {subtree: true, childList: true, attributes: true, characterData: true});
}"""

_DISABLED_JS = """el => { const slider = el.closest('.noUi-target');
    if (slider) return slider.hasAttribute('disabled');
    const buttons = el.querySelectorAll('button');
    if (buttons.length) return Array.from(buttons).every(b => b.disabled);
    return el.disabled === true; }"""


def disabled(root, k):
    """Whether control ``k`` of the explorer ``root`` is disabled now (a student cannot
    move it): the end-of-life box of a finish without end-of-life values, or a slider
    the present state of another control makes inert (chapter 12's LTAN on an inclined
    orbit)."""
    return bool(root.locator(CONTROLS).nth(k).evaluate(_DISABLED_JS))


def controls(root):
    """``[(kind, label), ...]``: each control of the explorer ``root``, in page order."""
    return [tuple(c) for c in root.evaluate(_CONTROLS_JS, CONTROLS)]


def _act(root, k, kind, state):
    """Move control ``k`` (of ``kind``) one step; ``state`` keeps the direction of a
    slider or a field (turned back at an end). Returns what was done, for a message."""
    control = root.locator(CONTROLS).nth(k)
    if kind == "slider":
        now, low, high = (control.get_attribute(a) for a in ("aria-valuenow", "aria-valuemin", "aria-valuemax"))
        key = state.get("key", "ArrowRight")
        if now is not None and high is not None and float(now) >= float(high):
            key = "ArrowLeft"
        elif now is not None and low is not None and float(now) <= float(low):
            key = "ArrowRight"
        state["key"] = key
        control.focus()
        control.press(key)
        return f"{key} from {now}"
    if kind == "dropdown":
        n, i = control.evaluate("s => [s.options.length, s.selectedIndex]")
        control.select_option(index=(i + 1) % n)
        return f"option {i} → {(i + 1) % n}"
    if kind == "toggle":
        buttons = control.locator("button")
        n = buttons.count()
        i = next((j for j in range(n) if "mod-active" in (buttons.nth(j).get_attribute("class") or "")), 0)
        buttons.nth((i + 1) % n).click()
        return f"button {i} → {(i + 1) % n}"
    if kind == "checkbox":
        control.click()
        return "toggled"
    if kind == "date":
        import datetime
        now = datetime.date.fromisoformat(control.input_value())
        sign = state.setdefault("sign", 1)
        control.fill((now + datetime.timedelta(days=sign)).isoformat())
        control.press("Enter")
        return f"{now} {'+' if sign > 0 else '-'}1 day"
    now = float(control.input_value() or 0)
    sign = state.setdefault("sign", 1)
    control.fill(f"{now + sign:g}")
    control.press("Enter")
    return f"{now:g} {'+' if sign > 0 else '-'}1"


def step_control(root, k, kind, state, timeout=30_000, readout_wait=3_000):
    """Move control ``k`` one step and wait until what the explorer shows has answered:
    a new frame painted, or a changed readout with no new frame ``readout_wait`` ms
    later. Returns ``window.__latency`` (ms from the first event: ``dom``, ``painted``,
    ``text``; ``same``; ``tracebacks``) with ``action``; ``painted`` and ``text`` both
    None when nothing answered within ``timeout``."""
    page = root.page
    root.evaluate(ARM, [readout_wait, timeout])
    action = _act(root, k, kind, state)
    page.evaluate("() => window.__answered")          # resolved in the page (see ARM)
    lat = page.evaluate("() => window.__latency")
    lat["action"] = action
    return lat
