"""One figure drawn again and again: the figures of the explorers.

A :class:`LiveFigure` holds one matplotlib figure, created once, outside pyplot (so a
notebook never shows it by itself, and a session of slider moves leaves no figure
behind). A subclass builds its artists in ``__init__`` and changes them in
``update(...)`` (``set_data``, ``set_height``, ``set_text`` …); :meth:`LiveFigure.png`
draws it at :data:`LIVE_DPI` and returns the PNG bytes.

The layout is computed once: the first :meth:`~LiveFigure.png` lays the axes out with
constrained layout, then freezes that layout, so that later frames are drawn once each
without a layout pass or a tight bounding box (a title or a tick label that grows later
is drawn where the first layout left room for it).

Most of a frame's drawing is its static part: axes, ticks, labels, legends, reference
curves (about nine tenths of the time, mostly text). A subclass names the artists its
``update`` moves with :meth:`~LiveFigure.animate`; :meth:`~LiveFigure.png` then draws
the rest once, keeps that picture, and on later frames draws only the named artists
over it (matplotlib's blitting). The kept picture is drawn again whenever an axis's
limits or anything not named changes (a text, a line's data, a patch's outline, the
number of artists), so a title, a legend entry or a rescaled axis is never stale, and an
artist left unnamed only costs a full draw when it moves. Animated artists are drawn
above the static ones, in their own z-order, and a legend that lies over the data of
their axes above them all, as in a whole draw. A legend or a text among them that has
not changed since the last frame is not laid out and rendered again: the pixels a
:class:`Stamp` kept of it are laid over the frame (text is most of a frame's drawing).
The canvas itself keeps the pixels of every text it draws, so a whole redraw lays its
unchanged tick labels, labels and titles over from them too (:class:`_KeptTextRenderer`).
Outside :meth:`~LiveFigure.png` nothing is animated, so the same figure saved or
displayed by other means is drawn whole.

>>> import numpy as np
>>> from cubesat_thermal.plots.live import LiveFigure
>>> class Sine(LiveFigure):
...     def __init__(self):
...         super().__init__((4.0, 2.0))
...         self.line, = self.ax.plot([], [])
...         self.ax.set_xlim(0, 6.3)
...         self.ax.set_ylim(-2, 2)
...     def update(self, amplitude):
...         x = np.linspace(0, 6.3, 50)
...         self.line.set_data(x, amplitude * np.sin(x))
>>> live = Sine()
>>> live.update(1.0)
>>> live.png()[:4] == b"\\x89PNG"
True
>>> live.update(1.5)
>>> round(float(live.line.get_ydata().max()), 2)
1.5
"""

import io
import time
from collections import OrderedDict

import numpy as np
from matplotlib.backends.backend_agg import FigureCanvasAgg, RendererAgg
from matplotlib.collections import Collection
from matplotlib.figure import Figure
from matplotlib.legend import Legend
from matplotlib.lines import Line2D
from matplotlib.offsetbox import OffsetBox
from matplotlib.patches import Patch
from matplotlib.text import Annotation, Text
from PIL import Image

from .style import style_axes

__all__ = ["LIVE_DPI", "LiveFigure", "Stamp", "emptiest_place", "redraw", "rounded_limits", "set_band"]

#: Pixels per inch of an explorer's figure: modest, so a frame renders and travels fast.
LIVE_DPI = 88


class LiveFigure:
    """A figure of ``size`` inches with ``nrows`` × ``ncols`` axes in the book's style
    (``subplot_kw`` to :meth:`matplotlib.figure.Figure.subplots`); ``self.axes`` is the
    array of axes, ``self.ax`` the first. Subclasses add artists and ``update``."""

    def __init__(self, size, nrows=1, ncols=1, dpi=LIVE_DPI, **subplot_kw):
        self.figure = Figure(figsize=size, dpi=dpi, layout="constrained")
        _KeptTextCanvas(self.figure)
        axes = self.figure.subplots(nrows, ncols, squeeze=False, **subplot_kw)
        for ax in axes.ravel():
            style_axes(ax)
        self.axes = axes.ravel()
        self.ax = self.axes[0]
        self._laid_out = False
        self._animated = []
        self._background = None
        self._background_key = None
        self._stamps = OrderedDict()        # what is drawn (_stamp_key) -> Stamp: see _draw_moving
        #: the last :meth:`png`'s cost, ms: ``draw`` (the Agg draw or blit), ``encode``
        #: (the PNG), and whether the whole figure was drawn (``full``)
        self.last_timing = None

    def animate(self, *artists):
        """Name artists that ``update`` changes: each frame draws them over the kept static
        picture (see the module docstring). Returns the first artist."""
        self._animated.extend(a for a in artists if a not in self._animated)
        self._animated.sort(key=lambda a: a.get_zorder())
        return artists[0] if artists else None

    def _moving(self):
        """The artists drawn over the kept picture: those named by :meth:`animate`, and
        the legend of any axes they are drawn in, where that legend overlaps the axes (so
        a curve passes under the legend, as in a whole draw), all in z-order."""
        renderer = self.figure.canvas.get_renderer()
        holders = {id(a.axes) for a in self._animated if a.axes is not None}
        legends = [ax.get_legend() for ax in self.figure.axes if id(ax) in holders and ax.get_legend() is not None]
        over = [leg for leg in legends if leg not in self._animated
                and leg.get_window_extent(renderer).overlaps(leg.axes.bbox)]
        return sorted(self._animated + over, key=lambda a: a.get_zorder())

    def _static_key(self):
        """What the kept static picture depends on, beyond the artists named by
        :meth:`animate`: every axis's limits and number of artists; the identity,
        visibility and string of every other text artist (titles, labels, legends, tick
        labels, annotations); the data of every other line, the outline of every other
        patch and the paths and offsets of every other collection. So an artist left out
        of :meth:`animate` costs a full draw when it moves, never a stale picture. What an
        animated artist holds (a legend's texts, a secondary axis's tick labels) is drawn
        with it at every frame, and is left out of the key."""
        animated = {id(part) for artist in self._animated for part in artist.findobj()}
        limits = tuple((ax.get_xlim(), ax.get_ylim(), len(ax.get_children())) for ax in self.figure.axes)
        texts = tuple((id(t), t.get_visible(), t.get_text(), t.get_position()) for t in self.figure.findobj(Text)
                      if id(t) not in animated)
        shapes = tuple(_fingerprint(a) for ax in self.figure.axes for group in (ax.lines, ax.patches, ax.collections)
                       for a in group if id(a) not in animated)
        return limits, texts, shapes, self.static_state()

    def static_state(self):
        """Anything else the static picture depends on that the key above does not see (a
        subclass's override: e.g. the scale of a secondary axis whose tick labels are set
        only when drawn). Compared between frames; () by default."""
        return ()

    def update(self, *args, **kwargs):
        raise NotImplementedError

    def relayout(self):
        """Lay the figure out again on the next :meth:`png` (after a change of labels
        large enough to need it)."""
        self.figure.set_layout_engine("constrained")
        self._laid_out = False

    def png(self):
        """The figure as PNG bytes at its dpi: one draw (plus one layout pass the first
        time), or, with artists named by :meth:`animate`, those artists drawn over the kept
        static picture."""
        canvas = self.figure.canvas
        start = time.perf_counter()
        full = True
        if not self._laid_out:
            canvas.draw()
            self.figure.set_layout_engine("none")
            self._laid_out = True
            self._background = None
        if not self._animated:
            canvas.draw()
            if self._overflows():
                self._lay_out_again()
        else:
            moving = self._moving()
            for artist in moving:
                artist.set_animated(True)
            try:
                key = self._static_key()
                if self._background is None or key != self._background_key:
                    canvas.draw()                              # everything but the animated artists
                    if self._overflows():                      # wider tick labels, a longer legend
                        self._lay_out_again()
                    self._background = canvas.copy_from_bbox(self.figure.bbox)
                    # as drawn: a rescaled axis gets its new tick labels only in the draw
                    self._background_key = self._static_key()
                else:
                    canvas.restore_region(self._background)
                    full = False
                for artist in moving:
                    if artist.get_visible():
                        self._draw_moving(artist)
            finally:
                for artist in moving:
                    artist.set_animated(False)
        drawn = time.perf_counter()
        width, height = canvas.get_width_height()
        image = Image.frombuffer("RGBA", (width, height), canvas.buffer_rgba(), "raw", "RGBA", 0, 1)
        buffer = io.BytesIO()
        image.convert("RGB").save(buffer, "png", compress_level=3)
        self.last_timing = {"draw": (drawn - start) * 1e3, "encode": (time.perf_counter() - drawn) * 1e3,
                            "full": full}
        return buffer.getvalue()

    #: How many pictures of legends and texts a figure keeps (:meth:`_draw_moving`).
    STAMPS_KEPT = 32

    def _draw_moving(self, artist):
        """Draw ``artist`` over the picture: a legend or a text drawn as it was in an
        earlier frame (:func:`_stamp_key`: the same texts, styles and place, whichever
        artist draws them; a legend made again with labels it had before) from the
        pixels a :class:`Stamp` kept of it then, anything else afresh."""
        key = _stamp_key(artist)
        if key is None:
            self.figure.draw_artist(artist)
            return
        stamp = self._stamps.get(key)
        if stamp is None:
            stamp = self._stamps[key] = Stamp()
            if len(self._stamps) > self.STAMPS_KEPT:
                self._stamps.popitem(last=False)
        else:
            self._stamps.move_to_end(key)
        stamp.draw(self.figure.canvas.get_renderer(), key, artist.draw)

    def _overflows(self):
        """Whether anything of an axes (tick labels, axis labels, title, legend) reaches
        past the figure's edge as last drawn: the frozen layout no longer fits."""
        return any(self._reaches_out(ax) for ax in self.figure.axes)

    def _reaches_out(self, axes):
        """Whether ``axes`` (its tick labels, labels, title and legend as now set) reaches
        past the figure's edge. Artists clipped to a box inside the axes (curves, bands:
        most of them) cannot, and are left out of the tight box, which would measure
        each of them only to cut it back to the axes (the same box, in a fraction of the
        time: a third of a whole redraw in chapter 10)."""
        inside = axes.bbox.extents
        extra = [a for a in axes.get_default_bbox_extra_artists() if not _clipped_inside(a, inside)]
        tight = axes.get_tightbbox(self.figure.canvas.get_renderer(), bbox_extra_artists=extra)
        box = self.figure.bbox
        return tight is not None and (tight.x0 < box.x0 - 0.5 or tight.x1 > box.x1 + 0.5
                                      or tight.y0 < box.y0 - 0.5 or tight.y1 > box.y1 + 0.5)

    def _lay_out_again(self):
        """One constrained-layout pass for the figure as it is now, then the layout frozen
        again and the figure drawn (the kept picture, if any, is taken after this)."""
        canvas = self.figure.canvas
        self.figure.set_layout_engine("constrained")
        canvas.draw()
        self.figure.set_layout_engine("none")
        canvas.draw()

    @property
    def size_pixels(self):
        width, height = self.figure.get_size_inches() * self.figure.dpi
        return int(round(width)), int(round(height))


def _clipped_inside(artist, extents):
    """Whether ``artist`` is clipped to a box (no clip path) within ``extents`` (x0, y0,
    x1, y1, pixels): all it draws lies in that box."""
    if not artist.get_clip_on() or artist.get_clip_path() is not None:
        return False
    box = artist.get_clip_box()
    if box is None:
        return False
    x0, y0, x1, y1 = box.extents
    return x0 >= extents[0] - 0.5 and y0 >= extents[1] - 0.5 and x1 <= extents[2] + 0.5 and y1 <= extents[3] + 0.5


def redraw(ax, draw, *args, **kwargs):
    """Clear ``ax`` (kept in the figure, in its place) and draw on it again with the
    axes-level ``draw(ax, *args, **kwargs)`` of :mod:`cubesat_thermal.plots`: for
    sketches whose every artist moves. Returns what ``draw`` returns."""
    ax.cla()
    style_axes(ax)
    return draw(ax, *args, **kwargs)


def _fingerprint(artist):
    """A cheap summary of what a line, patch or collection shows: its data or outline
    and its fill colour (a line's colour and style are set once)."""
    if not artist.get_visible():
        return id(artist), False
    if isinstance(artist, Line2D):
        data = artist.get_xydata()
    elif isinstance(artist, Patch):
        data = artist.get_path().vertices @ artist.get_patch_transform().get_matrix()[:2, :2].T
        data = np.concatenate([data.ravel(), artist.get_patch_transform().get_matrix()[:2, 2],
                               np.asarray(artist.get_facecolor(), dtype=float)])
    else:                                                   # a collection
        paths = artist.get_paths()
        data = np.concatenate([np.asarray(artist.get_offsets(), dtype=float).ravel()]
                              + [p.vertices.ravel() for p in paths[:64]] + [np.array([len(paths)], float),
                                 np.asarray(artist.get_facecolor(), dtype=float).ravel()])
    return id(artist), True, hash(np.ascontiguousarray(data, dtype=float).tobytes())


class _KeptTextRenderer(RendererAgg):
    """Agg that keeps the pixels of the texts it draws: a text drawn again as it was (the
    same string, font, angle, colour, clip and place, to the pixel's fraction) is laid
    over from them, as a :class:`Stamp` lays a legend, instead of being laid out and
    rasterised glyph by glyph again. A live figure's tick labels, axis labels and titles
    mostly stay where they were while its curves move, and text is most of a whole
    redraw (chapter 10's: about 70 texts, 300 glyphs). A text is kept the second time
    it is drawn as it was; the first time (and a text clipped to a path, and TeX) it is
    drawn afresh. The pixels are those the draw gives, to a unit or two of the 8-bit
    colour."""

    KEPT = 1024

    def __init__(self, width, height, dpi, kept=None):
        super().__init__(width, height, dpi)
        # the texts' pixels, and the transparent canvas they are drawn on: shared with
        # the canvases a Stamp draws on for this one (kept), so a text is rasterised once
        self._kept = kept if kept is not None else {"texts": OrderedDict(), "seen": OrderedDict(), "scratch": None}
        self._texts = self._kept["texts"]

    def sibling(self):
        """A transparent canvas of this one's size that draws texts from the same kept
        pixels (what a :class:`Stamp` draws on)."""
        return _KeptTextRenderer(int(self.width), int(self.height), self.dpi, self._kept)

    def draw_text(self, gc, x, y, s, prop, angle, ismath=False, mtext=None):
        if ismath == "TeX" or gc.get_clip_path() != (None, None):
            return super().draw_text(gc, x, y, s, prop, angle, ismath=ismath, mtext=mtext)
        clip = gc.get_clip_rectangle()
        features = (getattr(mtext, "get_fontfeatures", lambda: None)(), getattr(mtext, "get_language", lambda: None)())
        key = (s, float(x), float(y), float(angle), bool(ismath), _font_key(prop), tuple(gc.get_rgb()),
               gc.get_alpha(), gc.get_forced_alpha(), gc.get_antialiased(),
               None if clip is None else tuple(clip.bounds), str(features))
        kept = self._texts.get(key)
        if kept is None:
            # drawn afresh the first time: a text that is never drawn again as it was (the
            # value of a moving slider) costs nothing more; kept the second time
            if key not in self._kept["seen"]:
                self._kept["seen"][key] = None
                if len(self._kept["seen"]) > self.KEPT:
                    self._kept["seen"].popitem(last=False)
                return super().draw_text(gc, x, y, s, prop, angle, ismath=ismath, mtext=mtext)
            kept = self._texts[key] = self._rasterise(gc, x, y, s, prop, angle, ismath, mtext)
            if len(self._texts) > self.KEPT:
                self._texts.popitem(last=False)
        else:
            self._texts.move_to_end(key)
        if kept is not None:
            _lay(self, kept)

    def _rasterise(self, gc, x, y, s, prop, angle, ismath, mtext):
        """The text drawn alone on a transparent canvas of this one's size, cut to its
        pixels: ``(image, left, bottom)`` for :meth:`draw_image`, or None if it covers
        none."""
        if self._kept["scratch"] is None:
            self._kept["scratch"] = RendererAgg(int(self.width), int(self.height), self.dpi)
        scratch = self._kept["scratch"]
        scratch.clear()
        RendererAgg.draw_text(scratch, gc, x, y, s, prop, angle, ismath=ismath, mtext=mtext)
        rgba = np.asarray(scratch.buffer_rgba())
        # Look for its pixels near (x, y) first, within its size turned any way (a tenth of
        # the cost of the whole canvas); the whole canvas if they reach that box's edge.
        width, height, descent = self.get_text_width_height_descent(s, prop, ismath)
        reach = int(width + height + descent) + 4
        box = (slice(max(int(y) - reach, 0), int(y) + reach), slice(max(int(x) - reach, 0), int(x) + reach))
        found = _covered(rgba[box])
        if found is None or found[0] == 0 or found[2] == 0 or found[1] == rgba[box].shape[0] \
                or found[3] == rgba[box].shape[1]:
            box, found = (slice(0, None), slice(0, None)), _covered(rgba)
            if found is None:
                return None
        top, bottom, left, right = found
        return _cut(rgba, (top + box[0].start, bottom + box[0].start, left + box[1].start, right + box[1].start))


def _covered(rgba):
    """The rows and columns ``(top, bottom, left, right)`` (end exclusive) of an RGBA
    array's pixels that are not transparent, or None."""
    covered = rgba[..., 3] > 0
    rows, cols = np.flatnonzero(covered.any(axis=1)), np.flatnonzero(covered.any(axis=0))
    if rows.size == 0:
        return None
    return int(rows[0]), int(rows[-1]) + 1, int(cols[0]), int(cols[-1]) + 1


def _cut(rgba, found):
    """The pixels of a canvas's ``rgba`` buffer within ``found`` (:func:`_covered`), as
    ``(image, left, bottom)`` for :func:`_lay`. The buffer's first row is the top; an
    image is drawn from its bottom row up."""
    top, bottom, left, right = found
    return rgba[top:bottom, left:right][::-1].copy(), left, rgba.shape[0] - bottom


def _lay(renderer, picture):
    """Lay ``picture`` (:func:`_cut`) over ``renderer``'s canvas: one image draw."""
    image, left, bottom = picture
    gc = renderer.new_gc()
    renderer.draw_image(gc, left, bottom, image)
    gc.restore()


def _font_key(prop):
    """A font's properties (a FontProperties), as a hashable tuple."""
    return (tuple(prop.get_family()), prop.get_style(), prop.get_variant(), prop.get_weight(), prop.get_stretch(),
            prop.get_size_in_points(), prop.get_file(), prop.get_math_fontfamily())


class _KeptTextCanvas(FigureCanvasAgg):
    """The Agg canvas of a live figure, drawing with :class:`_KeptTextRenderer`."""

    def get_renderer(self):
        width, height = self.get_width_height(physical=True)
        key = width, height, self.figure.dpi
        if getattr(self, "_lastKey", None) != key or not isinstance(getattr(self, "renderer", None),
                                                                    _KeptTextRenderer):
            self.renderer = _KeptTextRenderer(width, height, self.figure.dpi)
            self._lastKey = key
        return self.renderer


class Stamp:
    """The pixels of one drawing (a legend, a text, an axis), kept: drawn once on a
    transparent canvas the size of the figure's, cut to what it covers, and then laid
    over each later frame with one image draw, until its ``key`` changes. Laying the
    kept pixels over a frame gives the frame the draw would have given (to a unit of
    the 8-bit colour), at a fraction of the cost of drawing its text again. A drawing
    is kept only the second time its key comes (for a stamp that follows one artist,
    twice running): one that changes at every frame (a text giving the slider's value)
    is drawn afresh, at no extra cost. Renderers other than Agg draw afresh."""

    def __init__(self):
        self._key = None
        self._image = None
        self._last = None                 # the key of the last frame, drawn afresh

    def draw(self, renderer, key, draw):
        """Lay the pixels ``draw(renderer)`` drew for ``key`` over ``renderer``'s canvas,
        drawing them first if ``key`` is new."""
        if not isinstance(renderer, RendererAgg):
            draw(renderer)
            return
        width, height = int(renderer.width), int(renderer.height)
        key = (width, height, renderer.dpi, key)
        if key != self._key and key != self._last:
            self._last = key
            draw(renderer)
            return
        if key != self._key:
            canvas = (renderer.sibling() if isinstance(renderer, _KeptTextRenderer)
                      else RendererAgg(width, height, renderer.dpi))
            draw(canvas)
            rgba = np.asarray(canvas.buffer_rgba())
            found = _covered(rgba)
            self._image = None if found is None else _cut(rgba, found)
            self._key = key
        if self._image is not None:
            _lay(renderer, self._image)


def _stamp_key(artist):
    """What the picture of a legend or a text depends on: for each of its texts, lines
    and patches (a legend's handles, its title and frame) its content, style and
    transform; for a legend also where it is anchored and the figure's size. Two equal
    keys draw the same pixels. None for anything else, for what may move without a
    change of its own (a legend placed "best" follows the data, an annotation's arrow
    its point), for a text in a box, and for an artist that keeps its own
    :class:`Stamp`."""
    if hasattr(artist, "_stamp"):
        return None
    if isinstance(artist, Legend):
        if artist._loc == 0:
            return None
        parts = [a for a in artist.findobj() if a is not artist]
        anchor = (artist._loc, artist.get_bbox_to_anchor().bounds, artist.figure.bbox.bounds)
    elif isinstance(artist, Text) and not isinstance(artist, Annotation):
        parts, anchor = [artist], ()
    else:
        return None
    key = [type(artist).__name__, anchor]
    for part in parts:
        common = (type(part).__name__, part.get_visible(), part.get_alpha(), part.get_zorder(),
                  part.get_transform().get_matrix().tobytes(), part.get_clip_on())
        if isinstance(part, Text):
            if part.get_bbox_patch() is not None:
                return None
            key.append(common + (part.get_text(), part.get_position(), str(part.get_color()),
                                 _font_key(part.get_fontproperties()), part.get_rotation(), part.get_ha(),
                                 part.get_va(), part.get_linespacing()))
        elif isinstance(part, (Line2D, Patch, Collection)):
            key.append(common + _fingerprint(part)[1:] + _style(part))
        elif not isinstance(part, OffsetBox):               # a container: its parts are listed
            return None
    return tuple(key)


def _style(artist):
    """The colours and line style of a line, patch or collection, as a hashable tuple."""
    if isinstance(artist, Line2D):
        return (str(artist.get_color()), str(artist.get_linestyle()), artist.get_linewidth(),
                str(artist.get_marker()), artist.get_markersize(), str(artist.get_markerfacecolor()),
                str(artist.get_markeredgecolor()))
    edge = np.asarray(artist.get_edgecolor(), dtype=float).ravel()
    return (tuple(edge), str(artist.get_linestyle()), tuple(np.atleast_1d(artist.get_linewidth())),
            str(getattr(artist, "get_hatch", lambda: None)()))


def rounded_limits(low, high, unit, pad=0.06, keep=None):
    """Axis limits around data from ``low`` to ``high``: widened by ``pad`` of the span
    (of at least one ``unit``) on each side, then out to whole multiples of ``unit``, so
    that a small change of the data leaves the axis where it was (a steady picture, and
    a kept static picture, see :class:`LiveFigure`). With ``keep``, the axis's present
    limits, those are kept while they hold the widened data and span at most half as
    much again as the new limits would: a slider swept across a range redraws the axis
    a few times, not at every crossing of a whole ``unit``.

    >>> rounded_limits(12.3, 47.9, 5.0)
    (10.0, 55.0)
    >>> rounded_limits(14.0, 47.9, 5.0, keep=(10.0, 55.0))
    (10.0, 55.0)
    >>> rounded_limits(30.0, 47.9, 5.0, keep=(10.0, 55.0))
    (25.0, 50.0)
    """
    margin = pad * max(high - low, unit)
    limits = (float(np.floor((low - margin) / unit) * unit), float(np.ceil((high + margin) / unit) * unit))
    if keep is not None:
        kept = (float(keep[0]), float(keep[1]))
        if kept[0] <= low - margin and kept[1] >= high + margin and kept[1] - kept[0] <= 1.5 * (limits[1] - limits[0]):
            return kept
    return limits


def set_band(patch, start, stop):
    """Move a vertical band made by ``ax.axvspan`` to ``start`` … ``stop`` (x data units);
    ``None`` hides it."""
    if start is None:
        patch.set_visible(False)
        return
    patch.set_visible(True)
    if hasattr(patch, "set_x"):                       # a Rectangle (matplotlib ≥ 3.9)
        patch.set_x(start)
        patch.set_width(stop - start)
    else:                                             # a Polygon
        xy = np.asarray(patch.get_xy(), dtype=float)
        xy[:, 0] = [start, start, stop, stop, start][:len(xy)]
        patch.set_xy(xy)


def emptiest_place(ax, lines, places, current=None):
    """A fixed rule in place of matplotlib's ``loc="best"`` for a legend drawn with the
    static picture: of ``places`` ((loc, (x0, x1, y0, y1)) in axes fraction, in order of
    preference), the one whose box holds the fewest points of ``lines`` (Line2D) at the
    axes' current limits; the ``current`` place is kept while none holds fewer by more
    than a tenth of the points. The
    legend then moves only when the choice changes (make it again then: a new legend
    redraws the static picture)."""
    x = np.concatenate([np.asarray(line.get_xdata(), dtype=float) for line in lines])
    y = np.concatenate([np.asarray(line.get_ydata(), dtype=float) for line in lines])
    (x_low, x_high), (y_low, y_high) = ax.get_xlim(), ax.get_ylim()
    fx, fy = (x - x_low) / (x_high - x_low), (y - y_low) / (y_high - y_low)
    counts = {loc: np.count_nonzero((fx >= x0) & (fx <= x1) & (fy >= y0) & (fy <= y1))
              for loc, (x0, x1, y0, y1) in places}
    best = min(counts, key=lambda loc: counts[loc])           # the first of the fewest
    slack = 0.1 * x.size                                      # so that a small move keeps the legend
    return current if current in counts and counts[current] <= counts[best] + slack else best
