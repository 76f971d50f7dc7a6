"""One look for every figure of the book: sizes, colours for each heat source and face,
and axis helpers that label in the units readers use (degrees, minutes, °C)."""

import matplotlib.pyplot as plt
import numpy as np

#: Figure sizes, inches.
WIDE = (7.0, 3.6)
SQUARE = (5.0, 5.0)
TALL = (7.0, 5.5)

#: One colour per heat source, used in every figure.
SOURCE_COLORS = {"solar": "#d98c00", "albedo": "#3a78c2", "earth_ir": "#b23a48", "total": "#222222"}
SOURCE_LABELS = {"solar": r"$Q_S$ direct solar", "albedo": r"$Q_{alb}$ albedo",
                 "earth_ir": r"$Q_E$ Earth infrared", "total": r"$Q_{tot}$"}

#: One colour per face, in the paper's face order.
FACE_COLORS = {"front": "#4e79a7", "bottom": "#f28e2b", "left": "#59a14f", "top": "#e15759",
               "right": "#b07aa1", "rear": "#76b7b2"}

ECLIPSE_COLOR = "0.85"
STYLE = {
    "axes.grid": True,
    "grid.alpha": 0.35,
    "axes.spines.top": False,
    "axes.spines.right": False,
    "font.size": 10,
    "axes.titlesize": 10,
    "legend.fontsize": 8,
    "legend.frameon": False,
    "figure.dpi": 100,
    "savefig.dpi": 100,
}


def new_figure(size=WIDE, **subplot_kw):
    """A figure and axes in the book's style."""
    with plt.rc_context(STYLE):
        fig, ax = plt.subplots(figsize=size, layout="constrained", **subplot_kw)
    return fig, ax


def degree_axis(ax, axis="x", label=r"true anomaly $\nu$ (°)", start=0, stop=360, step=45):
    """Label an axis in degrees with ticks every ``step``."""
    ticks = np.arange(start, stop + step / 2, step)
    if axis == "x":
        ax.set_xlim(start, stop)
        ax.set_xticks(ticks)
        ax.set_xlabel(label)
    else:
        ax.set_ylim(start, stop)
        ax.set_yticks(ticks)
        ax.set_ylabel(label)


def shade_eclipse(ax, start_deg, stop_deg, label="eclipse"):
    """Grey band over an eclipse arc given in degrees of true anomaly."""
    ax.axvspan(start_deg, stop_deg, color=ECLIPSE_COLOR, zorder=0, label=label, lw=0)
