"""One look for every figure of the book: sizes, colours for each heat source and face,
and axis helpers that label in the units readers use (degrees, minutes, °C)."""

import datetime as _dt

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

#: rcParams of the book's look, for figures that build their axes by hand. Prefer
#: new_figure / style_axes, which do not touch global state.
STYLE = {
    "axes.grid": True,
    "grid.alpha": 0.35,
    "axes.spines.top": False,
    "axes.spines.right": False,
    "legend.frameon": False,
}


def style_axes(ax):
    """The book's look on one axes: a light grid, no top and right spines. Applied per
    axes (not through rcParams, which would change every later figure of the session)."""
    if getattr(ax, "name", "") == "3d":
        return ax
    ax.grid(True, alpha=0.35)
    ax.spines[["top", "right"]].set_visible(False)
    return ax


def new_figure(size=WIDE, nrows=1, ncols=1, **subplot_kw):
    """A pyplot figure and its axes in the book's style, laid out with constrained layout.

    In a notebook the figure shows when the cell ends (end the line with ``;``); pass it
    to ``plt.close`` when it should not."""
    fig, axes = plt.subplots(nrows, ncols, figsize=size, layout="constrained", **subplot_kw)
    for ax in np.atleast_1d(axes).ravel():
        style_axes(ax)
    return fig, axes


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


_MONTHS = ("Jan", "Feb", "Mar", "Apr", "May", "Jun", "Jul", "Aug", "Sep", "Oct", "Nov", "Dec")


def month_axis(ax, launch, days, fontsize=8):
    """A top axis naming the first of each month (the year under January) for an x axis
    in days since ``launch`` (a datetime), over the range of ``days``."""
    start = launch.replace(tzinfo=None)
    first, last = float(np.min(days)), float(np.max(days))
    ticks, labels = [], []
    month = _dt.datetime(start.year, start.month, 1)
    while True:
        offset = (month - start).total_seconds() / 86400.0
        if offset > last:
            break
        if offset >= first:
            ticks.append(offset)
            name = _MONTHS[month.month - 1]
            labels.append(f"{name}\n{month.year}" if month.month == 1 or not labels else name)
        month = _dt.datetime(month.year + (month.month == 12), month.month % 12 + 1, 1)
    top = ax.secondary_xaxis("top")
    top.set_xticks(ticks)
    top.set_xticklabels(labels, fontsize=fontsize)
    top.tick_params(length=3)
    return top


def gecs_axes_3d(ax, lim, unit_label):
    """A 3-D axes framed as the geocentric equatorial system: equal limits ±``lim``,
    cubic box, X, Y, Z labelled along û₁, û₂, û₃ with ``unit_label``, clear panes."""
    ax.set_xlim(-lim, lim)
    ax.set_ylim(-lim, lim)
    ax.set_zlim(-lim, lim)
    ax.set_box_aspect((1, 1, 1))
    ax.set_xlabel(rf"$X$ along $\hat{{u}}_1$ {unit_label}")
    ax.set_ylabel(rf"$Y$ along $\hat{{u}}_2$ {unit_label}")
    ax.set_zlabel(rf"$Z$ along $\hat{{u}}_3$ {unit_label}")
    for axis in (ax.xaxis, ax.yaxis, ax.zaxis):
        axis.set_pane_color((1, 1, 1, 0))
    return ax
