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
"""

import base64
import html

import ipywidgets as widgets
from IPython.display import display


def slider(description, value, low, high, step, unit="", readout_format=".2f"):
    """A FloatSlider with its unit in the label, updating on release."""
    label = f"{description} ({unit})" if unit else description
    return widgets.FloatSlider(value=value, min=low, max=high, step=step, description=label,
                               continuous_update=False, readout_format=readout_format,
                               style={"description_width": "initial"},
                               layout=widgets.Layout(width="420px"))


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
        self.live = None
        self.png = None
        self.message = widgets.HTML()
        self.output = widgets.Output()
        for control in self.controls.values():
            control.observe(self._changed, names="value")
        header = [widgets.HTML(f"<b>{html.escape(self.title)}</b>")] if self.title else []
        self.widget = widgets.VBox(header + [widgets.VBox(list(self.controls.values())), self.message, self.output])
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
        return {name: control.value for name, control in self.controls.items()}

    def _changed(self, change):
        if not self._holding:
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
        try:
            state = self.compute(**self.values())
        except ValueError as err:
            self.error = str(err)
            self.state = None
            self.message.value = (f'<span style="color:#b00020"><b>Not a valid choice:</b> '
                                  f"{html.escape(self.error)}</span>")
            self.output.outputs = ()                    # no figure of an earlier choice under the message
            self.png = None
            return
        self.error = None
        self.state = state
        self.message.value = self.readout(state)
        if self._draw_figures:
            if self.live is None:
                self.live = self.figure(state)
            if self.live is not None:
                self.draw(state)
                self._show()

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
