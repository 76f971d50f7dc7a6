"""Fig 1: Libertad 2 drawn as a box with its faces numbered and named, body axes, and
the solar cells on the left, top and right faces."""

import numpy as np
from mpl_toolkits.mplot3d.art3d import Poly3DCollection

from .. import constants as k
from ..spacecraft import FACE_NAMES
from .live import LiveFigure
from .style import FACE_COLORS

__all__ = ["spacecraft_figure", "OpticsLive"]

# Plot axes (X, Y, Z) = (e3, −e2, e1): the long axis runs left to right, the top up.
_TO_PLOT = np.array([[0.0, 0.0, 1.0], [0.0, -1.0, 0.0], [1.0, 0.0, 0.0]])
_HALF = np.array([k.SHORT_SIDE, k.SHORT_SIDE, k.LONG_SIDE]) / 2   # half sizes along e1, e2, e3


def _face_corners(normal):
    """The four corners, in body axes, of the face with outward ``normal``."""
    n = np.asarray(normal, float)
    axis = int(np.argmax(np.abs(n)))
    others = [i for i in range(3) if i != axis]
    corners = []
    for a, b in ((-1, -1), (1, -1), (1, 1), (-1, 1)):
        p = np.zeros(3)
        p[axis] = n[axis] * _HALF[axis]
        p[others[0]] = a * _HALF[others[0]]
        p[others[1]] = b * _HALF[others[1]]
        corners.append(p)
    return np.array(corners), axis, others


def _hexagons(normal, count=k.CELLS_PER_FACE):
    """Six hexagonal cells in a row along the face's long side (schematic)."""
    corners, axis, others = _face_corners(normal)
    long_axis = max(others, key=lambda i: _HALF[i])
    short_axis = min(others, key=lambda i: _HALF[i])
    radius = 0.42 * min(2 * _HALF[long_axis] / count, 2 * _HALF[short_axis])
    cells = []
    for j in range(count):
        centre = np.zeros(3)
        centre[axis] = corners[0][axis] * 1.001
        centre[long_axis] = -_HALF[long_axis] + (j + 0.5) * 2 * _HALF[long_axis] / count
        angles = np.radians(np.arange(0, 360, 60) + 30)
        pts = np.repeat(centre[None, :], 6, axis=0)
        pts[:, long_axis] += radius * np.cos(angles)
        pts[:, short_axis] += radius * np.sin(angles)
        cells.append(pts)
    return cells


def spacecraft_figure(spacecraft, views=((24, -55), (-24, 125))):
    """Fig 1 as 3-D drawings from two sides: faces coloured and labelled "i name", the
    cell faces carrying six hexagonal cells, the camera opening on the bottom face, and
    the body axes e1 (away from Earth), e2 and e3 (along the velocity) beside the box."""
    import matplotlib.pyplot as plt

    fig = plt.figure(figsize=(8.0, 3.8), layout="constrained")
    for column, (elevation, azimuth) in enumerate(views, start=1):
        ax = fig.add_subplot(1, len(views), column, projection="3d", computed_zorder=False)
        el, az = np.radians(elevation), np.radians(azimuth)
        towards_viewer = np.array([np.cos(el) * np.cos(az), np.cos(el) * np.sin(az), np.sin(el)])
        for index, face in enumerate(spacecraft.faces, start=1):
            normal_plot = np.asarray(face.normal) @ _TO_PLOT.T
            if normal_plot @ towards_viewer <= 0:
                continue                      # hidden face: not drawn
            corners, _, _ = _face_corners(face.normal)
            ax.add_collection3d(Poly3DCollection([corners @ _TO_PLOT.T], facecolor=FACE_COLORS[face.name],
                                                 edgecolor="k", linewidth=0.8, alpha=0.55))
            if face.has_cells:
                for cell in _hexagons(face.normal):
                    ax.add_collection3d(Poly3DCollection([cell @ _TO_PLOT.T], facecolor="0.3",
                                                         edgecolor="0.1", linewidth=0.4))
            if face.name == "bottom":
                t = np.linspace(0, 2 * np.pi, 60)
                lens = np.stack([np.full_like(t, -_HALF[0] * 1.002), 0.025 * np.cos(t),
                                 0.06 + 0.025 * np.sin(t)], -1)
                ax.add_collection3d(Poly3DCollection([lens @ _TO_PLOT.T], facecolor="0.85", edgecolor="0.3"))
            label_at = (np.asarray(face.normal) * (_HALF + 0.03)) @ _TO_PLOT.T
            ax.text(*label_at, f"{index} {face.name}", ha="center", va="center", fontsize=9,
                    bbox={"boxstyle": "round,pad=0.15", "fc": "white", "ec": "none", "alpha": 0.8})
        # Body-axis triad, drawn beside the box so the faces do not hide it.
        origin = np.array([0.0, 0.0, -0.21 if column == 1 else 0.21]) @ _TO_PLOT.T
        for axis, name in enumerate(("1", "2", "3")):
            tip = np.zeros(3)
            tip[axis] = 0.08
            tip = tip @ _TO_PLOT.T
            ax.quiver(*origin, *tip, color="k", linewidth=1.2, arrow_length_ratio=0.2)
            ax.text(*(origin + tip * 1.3), rf"$\hat{{e}}_{name}$", fontsize=11, ha="center", va="center")
        ax.set_xlim(-0.2, 0.2)
        ax.set_ylim(-0.2, 0.2)
        ax.set_zlim(-0.2, 0.2)
        ax.set_box_aspect((1, 1, 1), zoom=1.25)
        ax.view_init(elev=elevation, azim=azimuth)
        ax.set_axis_off()
    return fig


assert tuple(FACE_NAMES) == tuple(FACE_COLORS)


class OpticsLive(LiveFigure):
    """The explorer's figure of chapter 00, built once and updated: α_i and ε_i face by
    face as paired bars (hatched: ε), coloured by face, with the finish in the title."""

    def __init__(self, face_names):
        super().__init__((7.4, 2.8))
        ax = self.ax
        x = np.arange(len(face_names))
        colors = [FACE_COLORS[name] for name in face_names]
        zeros = np.zeros(len(face_names))
        self.alpha = ax.bar(x - 0.2, zeros, 0.4, color=colors, edgecolor="k", zorder=2,
                            label="absorptivity α")
        self.eps = ax.bar(x + 0.2, zeros, 0.4, color=colors, edgecolor="k", hatch="//", alpha=0.6, zorder=2,
                          label="emissivity ε")
        ax.set_xticks(x, [f"{i} {n}" for i, n in enumerate(face_names, start=1)])
        ax.set_ylim(0, 1)
        ax.set_ylabel("α, ε (dimensionless)")
        ax.legend(loc="upper left", bbox_to_anchor=(1.01, 1.0), fontsize=8)       # clear of any bar
        ax.set_title(r"cell coverage $f_c$ = 100.0 %: $\alpha_{avg}$ = 0.000, $\varepsilon_{avg}$ = 0.000",
                     fontsize=9)
        self.animate(*self.alpha, *self.eps, ax.title)

    def update(self, spacecraft, cell_fraction, alpha_avg, eps_avg):
        """Bars of ``spacecraft``'s α and ε per face; the title gives the cell coverage
        ``cell_fraction`` (0 to 1) and the cell faces' ``alpha_avg``, ``eps_avg``."""
        for bar, value in zip(self.alpha, spacecraft.absorptivity):
            bar.set_height(value)
        for bar, value in zip(self.eps, spacecraft.emissivity):
            bar.set_height(value)
        self.ax.title.set_text(rf"cell coverage $f_c$ = {100 * cell_fraction:.1f} %: "
                               rf"$\alpha_{{avg}}$ = {alpha_avg:.3f}, $\varepsilon_{{avg}}$ = {eps_avg:.3f}")
