"""The explorer pattern every chapter uses: controls → ``compute`` (library calls, SI
inside) → a state dict → a readout and a figure. A value the model rejects shows the
library's ValueError message in the readout, never a traceback.

An explorer works without a kernel too: tests set ``explorer.controls[name].value`` and
read ``explorer.state`` or ``explorer.error``; benchmarks time ``explorer.compute``.
"""

import html

import ipywidgets as widgets
import matplotlib.pyplot as plt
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
    ``readout(state)`` (returns HTML) and ``draw(state)`` (returns a matplotlib figure)."""

    title = ""

    def __init__(self, controls, draw=True):
        self.controls = dict(controls)
        self.state = None
        self.error = None
        self._draw_figures = draw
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

    def draw(self, state):
        return None

    # Machinery ----------------------------------------------------------------------
    def values(self):
        return {name: control.value for name, control in self.controls.items()}

    def _changed(self, change):
        self.refresh()

    def refresh(self):
        """Recompute from the controls, then show the readout and redraw the figure."""
        try:
            state = self.compute(**self.values())
        except ValueError as err:
            self.error = str(err)
            self.state = None
            self.message.value = (f'<span style="color:#b00020"><b>Not a valid choice:</b> '
                                  f"{html.escape(self.error)}</span>")
            return
        self.error = None
        self.state = state
        self.message.value = self.readout(state)
        if self._draw_figures:
            fig = self.draw(state)
            if fig is not None:
                self._show(fig)
                plt.close(fig)

    def _show(self, fig):
        """Put ``fig`` into the output area by setting the Output widget's outputs, not by
        capturing display messages with ``with self.output:``: capture depends on the
        client routing messages by id, and a notebook executed head-less (nbclient, as
        the book build and nbval do) can stall on it. Outside a kernel there is no
        display formatter, and nothing is shown."""
        shell = _shell()
        if shell is None:
            return
        data, metadata = shell.display_formatter.format(fig)
        self.output.outputs = ({"output_type": "display_data", "data": data, "metadata": metadata},)

    def _ipython_display_(self):
        display(self.widget)


def _shell():
    try:
        from IPython import get_ipython
    except ImportError:  # pragma: no cover
        return None
    return get_ipython()
