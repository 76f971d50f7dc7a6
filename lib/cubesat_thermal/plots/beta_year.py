"""Figures of chapter 09, the β angle over a year: β(t) for the paper's orbit (Fig 13),
what drives its shape, the polar orbits seen from the pole (Fig 14), and the check that
any circular orbit loads the satellite like a polar one with the same β.

>>> import numpy as np
>>> import cubesat_thermal as ct
>>> from cubesat_thermal.constants import LAUNCH_DATE
>>> from cubesat_thermal.plots.beta_year import beta_decomposition_figure
>>> orbit = ct.CircularOrbit(7110e3, inclination=np.radians(98), raan=np.radians(184))
>>> fig = beta_decomposition_figure(orbit, LAUNCH_DATE, np.arange(0.0, 365.05, 0.5))
>>> all(ax.get_ylabel() for ax in fig.axes)
True

β and the numbers of the year come from :func:`~cubesat_thermal.seasons.beta_angle` (Eqs 41-45)
and :func:`~cubesat_thermal.seasons.beta_year_summary`.
:func:`~cubesat_thermal.seasons.beta_contributions` recomputes sin β = ŝ · l̂ with one ingredient held still (the
Sun's declination, or the angle between the node and the Sun, or the node itself), a
what-if for the figure that takes β apart; its unmodified curve equals ``beta_angle``.
"""

import datetime as _dt

import numpy as np
from matplotlib.legend import Legend
from matplotlib.patches import Arc, Circle, Rectangle
from matplotlib.text import Text

from .. import constants as k
from ..seasons import beta_contributions
from .live import LiveFigure, Stamp, emptiest_place
from .style import PALETTE, SOURCE_COLORS, SOURCE_LABELS, SUN_COLOR, WIDE, month_axis, new_figure

__all__ = ["draw_beta_year", "BetaYearLive",
           "beta_decomposition_figure", "polar_orbits_figure", "orbit_equivalence_figure"]

BETA_COLOR = PALETTE["ink"]
XI_COLOR = PALETTE["red"]
FREE_COLOR = PALETTE["sand"]          # the band of β where the orbit sees no eclipse
EARTH_COLOR = PALETTE["mist"]          # the paper's light-grey disk, tinted
SHADOW_COLOR = "0.35"            # the paper's dark-grey eclipse zone
REFERENCE_COLOR = "0.55"



def _launch_text(launch):
    return f"{launch:%Y-%m-%d %H:%M} UTC" if isinstance(launch, _dt.datetime) else str(launch)


#: The marks of β's extremes: (summary key of the value, of its day, word, colour).
_MARKS = (("beta_min", "day_min", "min", PALETTE["blue"]), ("beta_max", "day_max", "max", XI_COLOR))


def _xi_label(xi):
    """The legend entry of the eclipse limit ``xi`` (deg)."""
    return rf"$\xi$ = {xi:.1f}°: no eclipse for |$\beta$| ≥ $\xi$"


def _mark_label(word, value, day, days, ylim):
    """The label of one extreme (``word`` "min" or "max", ``value`` deg on ``day``):
    its text, offset (points), and alignment. It goes above the max and below the min,
    unless that leaves the axes (``ylim``), and leans inwards near the ends of ``days``."""
    span = days[-1] - days[0]
    height = ylim[1] - ylim[0]
    above = value < ylim[1] - 0.12 * height if word == "max" else value < ylim[0] + 0.12 * height
    ha = "left" if day < days[0] + 0.12 * span else "right" if day > days[-1] - 0.12 * span else "center"
    return f"{word} {value:.1f}° on day {day:.0f}", (0, 9 if above else -9), ha, "bottom" if above else "top"


def draw_beta_year(ax, summary, launch, reference=None, ylim=None, marks=True, months=True):
    """β(t) of a :func:`beta_year_summary` on ``ax``, in degrees against days after
    launch: the curve (drawn thick and red where |β| ≥ ξ, on the days without eclipse),
    the eclipse limits ±ξ with the eclipse-free bands shaded, and the minimum and maximum
    marked. ``reference`` an optional (days, β rad, label) drawn
    dashed beneath."""
    days, beta = summary["days"], np.degrees(summary["beta"])
    xi = np.degrees(summary["xi"])
    if ylim is None:
        low = min(0.0, beta.min() - 5.0)
        high = max(xi + 6.0, beta.max() + 6.0)
        ylim = (-90.0 if low < -xi else low, 90.0 if high > 90 else high)
    for sign in (1, -1):
        edge = sign * xi
        if ylim[0] <= edge <= ylim[1]:
            ax.axhline(edge, color=XI_COLOR, lw=1.2, ls="--", label=_xi_label(xi) if sign == 1 else None)
            ax.axhspan(edge, sign * 90.0, color=FREE_COLOR, lw=0, zorder=0)
    if reference is not None:
        ref_days, ref_beta, ref_label = reference
        ax.plot(ref_days, np.degrees(ref_beta), color=REFERENCE_COLOR, lw=1.2, ls=(0, (4, 2)), label=ref_label)
    ax.plot(days, beta, color=BETA_COLOR, lw=2, label=r"$\beta(t)$")
    if summary["eclipse_free"]:
        ax.plot(days, np.where(np.abs(beta) >= xi, beta, np.nan), color=XI_COLOR, lw=3.2,
                label="no eclipse on these days")
    if marks:
        for key, day_key, word, color in _MARKS:
            value, day = np.degrees(summary[key]), summary[day_key]
            text, offset, ha, va = _mark_label(word, value, day, days, ylim)
            ax.plot(day, value, "o", color=color, ms=6, zorder=5, clip_on=False)
            ax.annotate(text, (day, value), xytext=offset, textcoords="offset points", ha=ha, va=va, fontsize=9)
    ax.set_xlim(days[0], days[-1])
    ax.set_ylim(*ylim)
    ax.set_xlabel(f"days since launch ({_launch_text(launch)})")
    ax.set_ylabel(r"$\beta$ (°)")
    if months and isinstance(launch, _dt.datetime):
        month_axis(ax, launch, days)
    return ax


def beta_decomposition_figure(orbit, launch, days):
    """What shapes β(t), three panels against days after launch. (a) The two angles β
    depends on besides i: Ω − Ω_s (the node's angle from the Sun, drifting by Ω̇ − Ω̇_s)
    and the Sun's declination δ_s. (b) β, β with δ_s held at 0 (node drift only) and β
    with Ω − Ω_s held at its launch value (declination only). (c) β against what it
    would be if the node stayed put (no J₂ regression). Degrees throughout."""
    parts = beta_contributions(orbit, launch, days)
    fig, axes = new_figure((7.0, 7.6), nrows=3, ncols=1, sharex=True)
    ax = axes[0]
    angle = np.degrees(parts["node_sun_angle"])
    ax.plot(days, angle, color=PALETTE["steel"], lw=2, label=r"$\Omega - \Omega_s$ (left scale)")
    ax.set_ylabel(r"$\Omega - \Omega_s$ (°)", color=PALETTE["steel"])
    right = ax.twinx()
    right.plot(days, np.degrees(parts["declination"]), color=SUN_COLOR, lw=2, label=r"$\delta_s$ (right scale)")
    right.set_ylabel(r"Sun's declination $\delta_s$ (°)", color=SUN_COLOR)
    right.set_ylim(-26, 26)
    right.spines[["top"]].set_visible(False)
    handles = ax.get_legend_handles_labels()[0] + right.get_legend_handles_labels()[0]
    ax.legend(handles, [h.get_label() for h in handles], loc="lower left", fontsize=8)
    ax.set_title(r"(a) the two angles in sin $\beta$ = cos $\delta_s$ sin $i$ sin($\Omega - \Omega_s$) + "
                 r"sin $\delta_s$ cos $i$", fontsize=9)

    ax = axes[1]
    ax.plot(days, np.degrees(parts["beta"]), color=BETA_COLOR, lw=2.2, label=r"$\beta$ (both effects)")
    ax.plot(days, np.degrees(parts["no_declination"]), color=PALETTE["steel"], lw=1.5, ls="--",
            label=r"$\delta_s$ held at 0: node drift only")
    ax.plot(days, np.degrees(parts["no_node_drift"]), color=SUN_COLOR, lw=1.5, ls="-.",
            label=r"$\Omega - \Omega_s$ held at launch: declination only")
    ax.set_ylabel(r"$\beta$ (°)")
    ax.legend(loc="upper left", fontsize=8, ncols=1)
    ax.set_title(r"(b) $\beta$ and its two parts", fontsize=9)

    ax = axes[2]
    xi = np.degrees(orbit.eclipse_half_angle)
    ax.axhspan(xi, 90, color=FREE_COLOR, lw=0, zorder=0)
    ax.axhspan(-90, -xi, color=FREE_COLOR, lw=0, zorder=0)
    ax.axhline(xi, color=XI_COLOR, lw=1, ls="--", label=rf"$\pm\xi$ = ±{xi:.1f}°")
    ax.axhline(-xi, color=XI_COLOR, lw=1, ls="--")
    ax.plot(days, np.degrees(parts["fixed_node"]), color="0.5", lw=1.5, ls="--",
            label=r"node held at $\Omega_0$ (no $J_2$ drift)")
    ax.plot(days, np.degrees(parts["beta"]), color=BETA_COLOR, lw=2.2, label=r"$\beta$ with the drift")
    ax.set_ylim(-90, 90)
    ax.set_yticks(np.arange(-90, 91, 30))
    ax.set_ylabel(r"$\beta$ (°)")
    ax.set_xlabel(f"days since launch ({_launch_text(launch)})")
    ax.set_xlim(days[0], days[-1])
    ax.legend(loc="lower left", fontsize=8)
    ax.set_title("(c) without nodal regression the Sun would sweep through the orbit plane", fontsize=9)
    return fig


def _polar_panel(ax, beta, radius, extent):
    re = k.EARTH_RADIUS / 1e3
    r = radius / 1e3
    ax.add_patch(Rectangle((-extent, -re), extent, 2 * re, color=SHADOW_COLOR, lw=0, zorder=1))
    ax.add_patch(Circle((0, 0), re, facecolor=EARTH_COLOR, edgecolor="0.3", lw=0.8, zorder=2))
    # The lit half of the disk, towards the Sun (+u1), a little lighter.
    ax.add_patch(Arc((0, 0), 2 * re, 2 * re, theta1=-90, theta2=90, color=SUN_COLOR, lw=1.5, zorder=3))
    node = np.array([np.cos(beta), np.sin(beta)])
    ax.plot([-r * node[0], r * node[0]], [-r * node[1], r * node[1]], color="k", lw=3.2, zorder=4,
            solid_capstyle="round")
    # Orbit normal l = sin Ω u1 − cos Ω u2 for i = 90°.
    normal = np.array([np.sin(beta), -np.cos(beta)])
    ax.annotate("", xy=0.55 * r * normal, xytext=(0, 0), zorder=6,
                arrowprops={"arrowstyle": "-|>", "color": PALETTE["blue"], "lw": 1.4})
    ax.text(*(0.62 * r * normal + np.array([250, 0])), r"$\hat l$", color=PALETTE["blue"], fontsize=11,
            ha="left", va="center", zorder=6)
    # The Sun direction and the angle Ω = β from it, measured outside the disk.
    ax.annotate("", xy=(0.99 * extent, 0.0), xytext=(1.04 * r, 0), zorder=6,
                arrowprops={"arrowstyle": "-|>", "color": SUN_COLOR, "lw": 1.8})
    ax.text(0.99 * extent, -350, "Sun", color=SUN_COLOR, ha="right", va="top", fontsize=9)
    deg = np.degrees(beta)
    if deg > 0.5:
        reach = 1.17 * r
        ax.plot([r * node[0], reach * node[0]], [r * node[1], reach * node[1]], color="k", lw=0.8, ls=":",
                zorder=4)
        ax.add_patch(Arc((0, 0), 2 * 1.12 * r, 2 * 1.12 * r, theta1=0, theta2=deg, color="k", lw=1.0, zorder=5))
        mid = np.radians(deg / 2)
        ax.text(1.16 * r * np.cos(mid), 1.16 * r * np.sin(mid), r"$\Omega$", fontsize=10, ha="left",
                va="bottom", zorder=6)
    ax.set_xlim(-extent, extent)
    ax.set_ylim(-extent, extent)
    ax.set_aspect("equal")
    ax.set_xlabel(r"$X$ along $\hat u_1$ (10$^3$ km)")
    ticks = np.arange(-8000, 8001, 4000)
    ax.set_xticks(ticks, [f"{t / 1e3:.0f}" for t in ticks])
    ax.set_yticks(ticks, [f"{t / 1e3:.0f}" for t in ticks])
    ax.grid(False)
    ax.set_title(rf"$\beta = \Omega$ = {deg:.0f}°", fontsize=10)


def polar_orbits_figure(betas, radius=k.ORBIT_RADIUS):
    """Fig 14: polar orbits (i = 90°) of radius ``radius`` (m) seen from above the North
    Pole (along û₃), one panel per β in ``betas`` (rad, 0 ≤ β ≤ π/2). The Sun is along û₁,
    so the orbit plane, which contains û₃ and the ascending node at RAAN Ω, shows as a line
    through the Earth at the angle Ω from the Sun, and β = Ω (sin β = ŝ·l̂ with
    l̂ = sin Ω û₁ − cos Ω û₂). Earth's disk, the eclipse zone behind it (the shadow
    cylinder, a band of width 2R_E), the orbit normal l̂ and the Sun's direction drawn;
    axes in thousands of km."""
    betas = np.atleast_1d(np.asarray(betas, dtype=float))
    if np.any(betas < 0) or np.any(betas > np.pi / 2 + 1e-12):
        raise ValueError(f"betas must lie in [0, pi/2] rad for the polar orbits of Fig 14, got {betas!r}")
    fig, axes = new_figure((2.9 * len(betas) + 0.4, 3.6), nrows=1, ncols=len(betas))
    extent = 1.3 * radius / 1e3
    for ax, beta in zip(np.atleast_1d(axes), betas):
        _polar_panel(ax, float(beta), radius, extent)
    np.atleast_1d(axes)[0].set_ylabel(r"$Y$ along $\hat u_2$ (10$^3$ km)")
    return fig


def orbit_equivalence_figure(direct, library, shift, title=""):
    """Heat loads of one orbit computed two ways (:class:`~cubesat_thermal.fluxes.HeatLoads`
    totals, W). ``direct``: from the true geometry in the geocentric equatorial frame,
    its ``true_anomaly`` holding the argument of latitude u (rad, from the ascending
    node); ``library``: :func:`heat_loads` at the orbit's β against ν (rad, from the orbit
    point nearest the Sun); ``shift``: u₀, the argument of latitude of that point (rad).
    Left: each against its own angle; right: the direct loads against u − u₀ on the
    library's curves."""
    fig, axes = new_figure((7.6, 4.1), nrows=1, ncols=2, sharey=True)
    u = np.degrees(np.asarray(direct.true_anomaly))
    nu = np.degrees(np.asarray(library.true_anomaly))
    shifted = np.mod(u - np.degrees(shift), 360.0)
    sources = [("solar", lambda h: h.solar.sum(1)), ("albedo", lambda h: h.albedo.sum(1)),
               ("earth_ir", lambda h: h.earth_ir.sum(1)), ("total", lambda h: h.total)]
    for name, pick in sources:
        color = SOURCE_COLORS[name]
        axes[0].plot(nu, pick(library), color=color, lw=1.8, label=SOURCE_LABELS[name])
        axes[0].plot(u, pick(direct), "o", ms=2.8, color=color, mfc="none", mew=0.8)
        order = np.argsort(shifted)
        axes[1].plot(nu, pick(library), color=color, lw=1.8)
        axes[1].plot(shifted[order], pick(direct)[order], "o", ms=2.8, color=color, mfc="none", mew=0.8)
    axes[0].plot([], [], "o", ms=3, color="0.3", mfc="none", label="direct, in the GECS")
    axes[0].plot([], [], "-", color="0.3", label=r"heat_loads at $\beta$")
    axes[0].set_xlabel(r"lines: $\nu$ (°);  circles: $u$ from the node (°)")
    axes[1].set_xlabel(r"$\nu$ and $u - u_0$ (°)")
    axes[0].set_ylabel("heat absorbed (W)")
    axes[0].set_title("each against its own angle", fontsize=9)
    axes[1].set_title(rf"circles shifted by $u_0$ = {np.degrees(shift):.1f}°", fontsize=9)
    for ax in axes:
        ax.set_xlim(0, 360)
        ax.set_xticks(np.arange(0, 361, 90))
    fig.legend(*axes[0].get_legend_handles_labels(), loc="outside lower center", ncols=3, fontsize=8)
    if title:
        fig.suptitle(title, fontsize=10)
    return fig


#: Where the explorer's legend may go, in order of preference (see
#: :func:`~cubesat_thermal.plots.live.emptiest_place`).
_LEGEND_PLACES = (("center right", (0.55, 1.0, 0.4, 0.58)), ("center left", (0.0, 0.45, 0.4, 0.58)),
                  ("upper right", (0.55, 1.0, 0.78, 0.98)), ("lower right", (0.55, 1.0, 0.02, 0.2)),
                  ("upper left", (0.0, 0.45, 0.78, 0.98)), ("lower left", (0.0, 0.45, 0.02, 0.2)))


class _StampedLegend(Legend):
    """A legend drawn from its kept pixels (:class:`~cubesat_thermal.plots.live.Stamp`)
    while its texts, its place and the axes' box stay the same, in a whole draw too."""

    def __init__(self, *args, **kwargs):
        super().__init__(*args, **kwargs)
        self._stamp = Stamp()

    def draw(self, renderer):
        if not self.get_visible():
            return
        key = (tuple(t.get_text() for t in self.texts), self._loc, self.axes.bbox.bounds)
        self._stamp.draw(renderer, key, super().draw)


class _StandIn(Text):
    """Draws the text ``source`` (an axis label, whose own drawing is turned off) where
    its axis places it, from kept pixels while its text and place stay the same. Being
    an artist of its own, it can be drawn over the kept static picture of a
    :class:`~cubesat_thermal.plots.live.LiveFigure` (an axis draws its label itself)."""

    def __init__(self, source):
        super().__init__()
        self.source = source
        self._stamp = Stamp()
        self.set_in_layout(False)
        source.draw = lambda renderer: None

    def draw(self, renderer):
        source = self.source
        if not source.get_visible():
            return
        self.update_from(source)
        self.set_text(source.get_text())
        self.set_position(source.get_position())
        key = (source.get_text(), tuple(source.get_transform().transform(source.get_position())))
        self._stamp.draw(renderer, key, super().draw)


_MONTH_NAMES = ("Jan", "Feb", "Mar", "Apr", "May", "Jun", "Jul", "Aug", "Sep", "Oct", "Nov", "Dec")


def _month_ticks(launch, days):
    """The ticks (days after ``launch``) and labels of :func:`~.style.month_axis` over
    the range of ``days``: the first of each month, the year under January and under
    the first month shown."""
    start = launch.replace(tzinfo=None)
    first, last = float(np.min(days)), float(np.max(days))
    ticks, labels = [], []
    month = _dt.datetime(start.year, start.month, 1)
    while (offset := (month - start).total_seconds() / 86400.0) <= last:
        if offset >= first:
            ticks.append(offset)
            name = _MONTH_NAMES[month.month - 1]
            labels.append(f"{name}\n{month.year}" if month.month == 1 or not labels else name)
        month = _dt.datetime(month.year + (month.month == 12), month.month % 12 + 1, 1)
    return ticks, labels


def _stamped_axes(axes, key):
    """``axes`` (a secondary axis) drawn from its kept pixels
    (:class:`~cubesat_thermal.plots.live.Stamp`) while ``key()`` (what its ticks and
    labels follow), its limits and its box stay the same."""
    stamp, plain = Stamp(), axes.draw

    def draw(renderer):
        if axes.get_visible():
            stamp.draw(renderer, (key(), axes.get_xlim(), axes.bbox.bounds), plain)

    axes.draw = draw
    return axes


class BetaYearLive(LiveFigure):
    """The chapter 09 explorer's figure, built once (by :func:`draw_beta_year`, from
    the first ``summary``) and updated: β(t) from −90° to 90°, red where there is no
    eclipse, the limits ±ξ with their bands, the extremes marked, titled with the
    orbit's altitude, inclination and RAAN at launch; ``reference`` (days, β rad,
    label) dashed beneath, drawn once."""

    YLIM = (-90.0, 90.0)

    def __init__(self, summary, launch, reference=None):
        super().__init__(WIDE)
        ax = self.ax
        draw_beta_year(ax, summary, launch, reference=reference, ylim=self.YLIM)
        ax.set_yticks(np.arange(-90, 91, 30))
        lines = list(ax.lines)
        self.xi_lines, self.bands = lines[:2], list(ax.patches)[:2]
        self.reference = lines[2] if reference is not None else None
        self.beta = lines[2 + (reference is not None)]
        if summary["eclipse_free"]:
            self.free = lines[3 + (reference is not None)]
        else:
            self.free, = ax.plot([], [], color=XI_COLOR, lw=3.2, label="no eclipse on these days")
        self.marks = [line for line in lines if line.get_marker() == "o"]
        self.labels = list(ax.texts)
        self.title = ax.set_title(r"$\beta(t)$: altitude 00000 km, i = 000.0°, $\Omega_0$ = 000.0°", fontsize=10)
        self._launch = self._legend = None
        # what a slider moves is drawn at every frame over the kept picture: the ±ξ lines
        # and bands, the curve and its marks, the title, the legend (its ξ entry follows
        # the altitude, and the curve passes under it). So are what the launch date moves,
        # the x label (by a stand-in: the axis draws its own label with the static
        # picture) and the month axis; these and the legend, whose text would cost every
        # control some 30 ms a frame, are laid over each frame from kept pixels, drawn
        # again only when they change
        self.xlabel = self.figure.add_artist(_StandIn(ax.xaxis.label))
        # the month axis (a launch given as a datetime) is made once; a new launch sets its ticks
        self.months = _stamped_axes(ax.child_axes[0], lambda: self._launch) if ax.child_axes else None
        # the month axis first: at the bands' z-order 0 it is drawn beneath them, as in a
        # whole draw, where the parent axes draw their child axes before their patches
        self.animate(*([self.months] if self.months is not None else []), *self.xi_lines, *self.bands, self.beta,
                     self.free, *self.marks, *self.labels, self.title, ax.xaxis.label, self.xlabel)

    def update(self, summary, launch, orbit):
        """β(t) of ``summary`` (:func:`~cubesat_thermal.seasons.beta_year_summary`) for
        ``orbit`` (a CircularOrbit) launched at ``launch`` (a UTC datetime)."""
        ax = self.ax
        days, beta = summary["days"], np.degrees(summary["beta"])
        xi = np.degrees(summary["xi"])
        for sign, line, band in zip((1, -1), self.xi_lines, self.bands):
            line.set_ydata([sign * xi] * 2)
            band.set_y(min(sign * xi, sign * 90.0))
            band.set_height(90.0 - xi)
        self.xi_lines[0].set_label(_xi_label(xi))
        self.beta.set_data(days, beta)
        free = bool(summary["eclipse_free"])
        self.free.set_data(days, np.where(np.abs(beta) >= xi, beta, np.nan) if free else [np.nan] * len(days))
        for (key, day_key, word, _), mark, label in zip(_MARKS, self.marks, self.labels):
            value, day = np.degrees(summary[key]), summary[day_key]
            text, offset, ha, va = _mark_label(word, value, day, days, self.YLIM)
            mark.set_data([day], [value])
            label.set_text(text)
            label.xy = (day, value)
            label.xyann = offset
            label.set_horizontalalignment(ha)
            label.set_verticalalignment(va)
        ax.set_xlim(days[0], days[-1])
        if launch != self._launch:
            ax.set_xlabel(f"days since launch ({_launch_text(launch)})")
            if isinstance(launch, _dt.datetime) and self.months is not None:
                self.months.set_xticks(*_month_ticks(launch, days), fontsize=8)
                # a month label at either end of the year (a launch on the 1st) can reach
                # past the frozen layout, which only a whole draw would notice: lay out again
                if self._laid_out and self._reaches_out(self.months):
                    self.relayout()
            self._launch = launch
        handles = [self.xi_lines[0]] + ([self.reference] if self.reference is not None else []) + [self.beta]
        handles += [self.free] if free else []
        # the legend is made again when its entries or its place change; the ξ entry's
        # text alone is set in place
        legend = (tuple(h.get_label() for h in handles[1:]), emptiest_place(ax, [self.beta], _LEGEND_PLACES,
                                                                                      self._legend and self._legend[1]))
        if legend != self._legend:
            old = ax.get_legend()
            if old in self._animated:
                self._animated.remove(old)
            ax.legend_ = _StampedLegend(ax, handles, [h.get_label() for h in handles], loc=legend[1], fontsize=8)
            self.animate(ax.legend_)
            self._legend = legend
        else:
            ax.get_legend().get_texts()[0].set_text(handles[0].get_label())
        self.title.set_text(rf"$\beta(t)$: altitude {(orbit.radius - k.EARTH_RADIUS) / 1e3:.0f} km, "
                            rf"i = {np.degrees(orbit.inclination):.1f}°, $\Omega_0$ = {np.degrees(orbit.raan):.1f}°")


