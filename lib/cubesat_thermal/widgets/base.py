"""The explorer pattern every chapter uses: controls → ``compute`` (library calls, SI
inside) → a state dict → a readout and a figure. A value the model rejects shows the
library's ValueError message in the readout, never a traceback.

The figure is built once (:meth:`Explorer.figure`, a :class:`~cubesat_thermal.plots.live.LiveFigure`
from :mod:`cubesat_thermal.plots`) and every later change only updates its artists
(:meth:`Explorer.draw`), then renders it once to a PNG at a modest dpi that replaces the
Output widget's outputs. No figure is rebuilt, no tight bounding box is computed per
frame, and no pyplot figure is opened, so a long session leaves none behind.

An explorer works without a kernel too: tests set ``explorer.controls[name].value`` and
read ``explorer.state``, ``explorer.error`` or the artists of ``explorer.live``;
benchmarks time ``explorer.compute(**values)`` and ``explorer.step(**values)`` (compute,
draw and PNG encoding of one change).

Every refresh also notes what it cost in :data:`TIMINGS` (the last few thousand, oldest
first): the explorer's class, the compute (with the readout), the artists' update and
the figure's draw or blit, and the PNG encode, in ms. A benchmark driving a live page
reads them back through the kernel to split a slider move into its parts.

An explorer whose sliders set a surface's α and ε (``alpha_u``, ``eps_u``) can put
:func:`finish_controls` among its controls: a "finish" menu of the rows of
:data:`cubesat_thermal.finishes.FINISHES` (after "custom (sliders)") and an "after 1000
h UV (Fortescue)" check box for the table's end-of-life values (a real end of life is
usually worse), enabled only for a row that has them. Choosing a finish sets
both sliders to its values and refreshes once; moving either slider by hand puts the
menu back to custom; the readout names the finish and its source. The menu is a way of
setting the sliders, not an input of ``compute``: :meth:`Explorer.values` leaves it out.
"""

import base64
import collections
import html
import itertools
import time

import ipywidgets as widgets
from IPython.display import display

from ..finishes import FINISHES, finish

__all__ = ["CUSTOM_FINISH", "Explorer", "TIMINGS", "enable_when", "finish_controls", "finish_options", "slider"]

#: One dict per refresh, oldest first: ``seq`` (a running count), ``explorer`` (the
#: class name), ``compute``, ``draw`` (artists' update and the Agg draw or blit),
#: ``encode`` (PNG) in ms, ``full`` (whether the whole figure was drawn) and ``finished``
#: (False while the refresh runs, and after one an exception other than ValueError ended).
TIMINGS = collections.deque(maxlen=5000)
_SEQUENCE = itertools.count(1)


def enable_when(controls, name, other, active):
    """Keep control ``name`` of ``controls`` (a dict of widgets) enabled only while
    ``active(value)`` holds for the value of control ``other``, disabled otherwise (a
    control the state of another makes inert: a student cannot move what changes
    nothing). Call it before the explorer is built, so that the state is set before the
    explorer's own observer refreshes."""
    def update(change=None):
        controls[name].disabled = not active(controls[other].value)

    controls[other].observe(update, names="value")
    update()


def slider(description, value, low, high, step, unit="", readout_format=".2f"):
    """A FloatSlider with its unit in the label, updating on release."""
    label = f"{description} ({unit})" if unit else description
    return widgets.FloatSlider(value=value, min=low, max=high, step=step, description=label,
                               continuous_update=False, readout_format=readout_format,
                               style={"description_width": "initial"},
                               layout=widgets.Layout(width="420px"))


#: The finish menu's first entry: α and ε as the sliders set them, no named surface.
CUSTOM_FINISH = "custom (sliders)"

#: The keys of the finish menu's controls, which :meth:`Explorer.values` leaves out.
FINISH_KEYS = ("finish", "end_of_life")


def finish_options():
    """The finish menu's ``(label, value)`` pairs: custom first, then every row of
    :data:`~cubesat_thermal.finishes.FINISHES` labelled with its name and its
    beginning-of-life α/ε."""
    return [(CUSTOM_FINISH, CUSTOM_FINISH)] + [
        (f"{f.name} (α/ε = {f.absorptivity:.2f}/{f.emissivity:.2f})", f.name) for f in FINISHES]


def _has_eol(name):
    row = None if name == CUSTOM_FINISH else finish(name)
    return row is not None and (row.absorptivity_eol is not None or row.emissivity_eol is not None)


def finish_controls(value=CUSTOM_FINISH, end_of_life=False):
    """The finish menu and its end-of-life check box, as ``{"finish": Dropdown,
    "end_of_life": Checkbox}`` for an explorer's controls (put them after its ``alpha_u``
    and ``eps_u`` sliders). ``value`` is a finish name (see
    :func:`cubesat_thermal.finishes.finish_names`) or :data:`CUSTOM_FINISH`; a finish
    sets the sliders' starting values."""
    if value != CUSTOM_FINISH:
        value = finish(value).name                               # ValueError naming the finishes
    if end_of_life and not _has_eol(value):
        raise ValueError(f"end_of_life needs a finish with end-of-life values; {value!r} has none")
    menu = widgets.Dropdown(options=finish_options(), value=value, description="finish",
                            style={"description_width": "initial"}, layout=widgets.Layout(width="420px"))
    eol = widgets.Checkbox(value=bool(end_of_life), description="after 1000 h UV (Fortescue)",
                           tooltip="the table's values after 1000 hours of UV; a real end of life is usually worse",
                           disabled=not _has_eol(value), indent=False, layout=widgets.Layout(width="420px"))
    return {"finish": menu, "end_of_life": eol}


class Explorer:
    """Base class: subclasses define ``controls`` (a dict of widgets) in ``__init__`` before
    calling ``super().__init__``, and implement ``compute(**values)`` (returns a dict),
    ``readout(state)`` (returns HTML), ``figure(state)`` (builds the explorer's
    :class:`~cubesat_thermal.plots.live.LiveFigure` once, from the first valid state) and
    ``draw(state)`` (updates ``self.live`` for a new state).

    ``self.live`` is that one figure (None before the first valid state or with
    ``draw=False``); ``self.png`` the last frame shown (PNG bytes; None while a refused choice is shown)."""

    title = ""

    def __init__(self, controls, draw=True):
        self.controls = dict(controls)
        self.state = None
        self.error = None
        self._draw_figures = draw
        self._holding = False
        self._setting_finish = False
        self.live = None
        self.png = None
        self.message = widgets.HTML()
        self.output = widgets.Output()
        for control in self.controls.values():
            control.observe(self._changed, names="value")
        header = [widgets.HTML(f"<b>{html.escape(self.title)}</b>")] if self.title else []
        self.widget = widgets.VBox(header + [widgets.VBox(list(self.controls.values())), self.message, self.output])
        if "finish" in self.controls:
            self._apply_finish()
        self.refresh()

    # Subclass interface -------------------------------------------------------------
    def compute(self, **values):
        raise NotImplementedError

    def readout(self, state):
        return ""

    def figure(self, state):
        return None

    def draw(self, state):
        """Update ``self.live`` for ``state``."""

    # Machinery ----------------------------------------------------------------------
    def values(self):
        """The controls' values that ``compute`` takes (all but the finish menu's)."""
        return {name: control.value for name, control in self.controls.items() if name not in FINISH_KEYS}

    @property
    def finish(self):
        """The :class:`~cubesat_thermal.finishes.Finish` the menu names (None for custom
        or without a menu)."""
        menu = self.controls.get("finish")
        return None if menu is None or menu.value == CUSTOM_FINISH else finish(menu.value)

    def _apply_finish(self):
        """Set the α and ε sliders to the chosen finish (end of life if ticked and
        given) and enable the check box only for a row with end-of-life values; the
        sliders' own observers refresh nothing meanwhile."""
        row, eol = self.finish, self.controls["end_of_life"]
        self._setting_finish = True
        try:
            eol.disabled = not _has_eol(self.controls["finish"].value)
            if eol.disabled:
                eol.value = False
            if row is not None:
                late = eol.value
                alpha = row.absorptivity_eol if late and row.absorptivity_eol is not None else row.absorptivity
                eps = row.emissivity_eol if late and row.emissivity_eol is not None else row.emissivity
                self.controls["alpha_u"].value = alpha
                self.controls["eps_u"].value = eps
        finally:
            self._setting_finish = False

    def _finish_changed(self, change):
        """The finish menu's part of a change: a new finish (or end of life) sets the
        sliders; a slider moved by hand puts the menu back to custom."""
        if self._setting_finish or "finish" not in self.controls:
            return
        owner = change["owner"]
        if owner is self.controls["finish"] or owner is self.controls["end_of_life"]:
            self._apply_finish()
        elif (owner is self.controls["alpha_u"] or owner is self.controls["eps_u"]) and self.finish is not None:
            self._setting_finish = True
            try:
                self.controls["finish"].value = CUSTOM_FINISH
                self.controls["end_of_life"].value = False
                self.controls["end_of_life"].disabled = True
            finally:
                self._setting_finish = False

    def finish_note(self):
        """The readout's line on the finish: its name, the α and ε the sliders hold, and
        its source (empty without a finish menu)."""
        if "finish" not in self.controls:
            return ""
        row = self.finish
        alpha, eps = self.controls["alpha_u"].value, self.controls["eps_u"].value
        if row is None:
            return f"<br>finish: custom, α_u = {alpha:.2f}, ε_u = {eps:.2f} (no named surface)"
        life = "end of life" if self.controls["end_of_life"].value else "beginning of life"
        note = f"; {row.note}" if row.note else ""
        return "<br>" + html.escape(f"finish: {row.name}, {life}: α_u = {alpha:.2f}, ε_u = {eps:.2f} "
                                    f"({row.source}{note})")

    def _changed(self, change):
        self._finish_changed(change)
        if not self._holding and not self._setting_finish:
            self.refresh()

    def step(self, **values):
        """Set the named controls to ``values`` and refresh once (compute, readout, draw,
        PNG): what one slider move costs. Returns ``self.state`` (None for a refused value)."""
        self._holding = True
        try:
            for name, value in values.items():
                self.controls[name].value = value
        finally:
            self._holding = False
        self.refresh()
        return self.state

    def refresh(self):
        """Recompute from the controls, then show the readout and redraw the figure."""
        start = time.perf_counter()
        timing = {"seq": next(_SEQUENCE), "explorer": type(self).__name__, "compute": None,
                  "draw": None, "encode": None, "full": None, "finished": False}
        TIMINGS.append(timing)
        try:
            state = self.compute(**self.values())
        except ValueError as err:
            self.error = str(err)
            self.state = None
            self.message.value = (f'<span style="color:#b00020"><b>Not a valid choice:</b> '
                                  f"{html.escape(self.error)}</span>")
            self.output.outputs = ()                    # no figure of an earlier choice under the message
            self.png = None
            timing["compute"] = (time.perf_counter() - start) * 1e3
            timing["finished"] = True
            return
        self.error = None
        self.state = state
        self.message.value = self.readout(state) + self.finish_note()
        computed = time.perf_counter()
        timing["compute"] = (computed - start) * 1e3
        if self._draw_figures:
            if self.live is None:
                self.live = self.figure(state)
            if self.live is not None:
                self.draw(state)
                updated = time.perf_counter()
                self._show()
                png = getattr(self.live, "last_timing", None) or {}
                timing["draw"] = (updated - computed) * 1e3 + png.get("draw", 0.0)
                timing["encode"] = png.get("encode")
                timing["full"] = png.get("full")
        timing["finished"] = True

    def snapshot(self):
        """The explorer's figure at its current state, as a matplotlib Figure: the static
        view a page shows before the live explorer (built here if the explorer was made
        with ``draw=False``). A refused state raises the library's ValueError."""
        if self.state is None:
            raise ValueError(self.error or "the explorer has no valid state to draw")
        if self.live is None:
            self.live = self.figure(self.state)
        self.draw(self.state)
        return self.live.figure

    def render_png(self):
        """The current figure as PNG bytes (None without one)."""
        return None if self.live is None else self.live.png()

    def _show(self):
        """Render the figure and put it into the output area by setting the Output
        widget's outputs, not by capturing display messages with ``with self.output:``:
        capture depends on the client routing messages by id, and a notebook executed
        head-less (nbclient, as the book build and nbval do) can stall on it."""
        self.png = self.render_png()
        width, height = self.live.size_pixels
        data = {"image/png": base64.b64encode(self.png).decode("ascii"),
                "text/plain": f"<Figure size {width}x{height} with {len(self.live.figure.axes)} Axes>"}
        self.output.outputs = ({"output_type": "display_data", "data": data, "metadata": {}},)

    def _ipython_display_(self):
        display(self.widget)
