"""The spacecraft as six flat faces with areas and surface optics (Eqs 2, 7, 18).

>>> from cubesat_thermal import libertad2
>>> sc = libertad2()
>>> sc.face_names
('front', 'bottom', 'left', 'top', 'right', 'rear')
>>> round(float(sc.absorptivity[2]), 3), round(float(sc.emissivity[2]), 3)
(0.578, 0.557)

Body axes (Fig 1 of the paper): ``e1`` points away from Earth (the top face's normal,
so ``-e1`` is nadir and the camera looks through the bottom face), ``e3`` along the
long edges and the velocity (the front face's normal), ``e2 = e3 × e1``. With the
satellite pictured as a small car driving along ``e3`` with its bottom to the ground,
the right face looks along ``+e2`` and the left face along ``-e2``.
"""

from collections.abc import Mapping
from dataclasses import dataclass

import numpy as np

from . import constants as k
from ._validation import in_range, optical, real_array, scalar

__all__ = ["CELL_FACES", "FACE_ALIASES", "FACE_NAMES", "UNIT", "UNITS_RANGE", "VOLUME_RANGE", "Face", "Spacecraft",
           "average_absorptivity", "average_emissivity", "check_spacecraft", "cubesat", "effective_area",
           "electric_fraction", "face_name", "libertad2", "operating_range"]

#: Face order of the paper (index i = 1..6 in Fig 1 and Table 2).
FACE_NAMES = ("front", "bottom", "left", "top", "right", "rear")

_BODY_NORMALS = {
    "front": (0.0, 0.0, 1.0),
    "bottom": (-1.0, 0.0, 0.0),
    "left": (0.0, -1.0, 0.0),
    "top": (1.0, 0.0, 0.0),
    "right": (0.0, 1.0, 0.0),
    "rear": (0.0, 0.0, -1.0),
}

#: Faces that carry six solar cells each.
CELL_FACES = ("left", "top", "right")


@dataclass(frozen=True)
class Face:
    """One flat face: its name, outward normal in body axes (e1, e2, e3), area (m²),
    absorptivity α and emissivity ε (both in (0, 1]), whether it carries cells, and
    ``electric_fraction``, the fraction of the sunlight falling on the face (direct and
    reflected by the Earth) that its cells turn into electric power: f_c η
    (:func:`electric_fraction`), 0 for a bare face. The face's α already leaves it out
    (Eq 7), so α + electric_fraction is what the face would absorb with idle cells."""

    name: str
    normal: tuple
    area: float
    absorptivity: float
    emissivity: float
    has_cells: bool = False
    electric_fraction: float = 0.0

    def __post_init__(self):
        if not isinstance(self.name, str):
            raise ValueError(f"name must be a string (a face name such as 'top'), got {self.name!r}")
        if not isinstance(self.has_cells, (bool, np.bool_)):
            raise ValueError(f"has_cells of the {self.name} face must be True or False, got {self.has_cells!r}")
        scalar("area", self.area, 0.0, np.inf, low_open=True, unit="m²")
        optical(f"absorptivity of the {self.name} face", self.absorptivity)
        optical(f"emissivity of the {self.name} face", self.emissivity)
        scalar(f"electric_fraction of the {self.name} face", self.electric_fraction, 0.0,
               1.0 - self.absorptivity + 1e-12)
        n = real_array(f"normal of the {self.name} face", self.normal)
        if n.shape != (3,) or not np.isclose(np.linalg.norm(n), 1.0):
            raise ValueError(f"normal of the {self.name} face must be a unit 3-vector, got {self.normal!r}")


@dataclass(frozen=True)
class Spacecraft:
    """A single-node spacecraft: its faces, in the paper's order."""

    faces: tuple

    @property
    def face_names(self):
        return tuple(f.name for f in self.faces)

    @property
    def areas(self):
        """Face areas A_i, m²."""
        return np.array([f.area for f in self.faces])

    @property
    def absorptivity(self):
        """Face absorptivities α_i (the cell faces carry α_avg, Eq 7)."""
        return np.array([f.absorptivity for f in self.faces])

    @property
    def emissivity(self):
        """Face emissivities ε_i (the cell faces carry ε_avg, Eq 18)."""
        return np.array([f.emissivity for f in self.faces])

    @property
    def electric_fraction(self):
        """Fraction f_c η of the sunlight on each face turned into electric power (0 for
        faces without cells): the part Eq 7 takes out of the absorptivity."""
        return np.array([f.electric_fraction for f in self.faces])

    @property
    def normals(self):
        """Outward face normals in body axes (e1, e2, e3), shape (6, 3)."""
        return np.array([f.normal for f in self.faces], dtype=float)

    @property
    def a_eff(self):
        """Effective radiating area A_eff = Σ A_i ε_i (Eq 2), m²."""
        return effective_area(self.areas, self.emissivity)

    def face(self, name):
        """The face called ``name``; a ValueError lists the names there are."""
        for f in self.faces:
            if f.name == name:
                return f
        raise ValueError(f"face must be one of {self.face_names}, got {name!r}")


def check_spacecraft(spacecraft, name="spacecraft"):
    """``spacecraft`` if it is a :class:`Spacecraft`, else a ValueError naming ``name``."""
    if not isinstance(spacecraft, Spacecraft):
        raise ValueError(f"{name} must be a Spacecraft (see libertad2()), got {type(spacecraft).__name__}")
    return spacecraft


def effective_area(areas, emissivity):
    """A_eff = Σ_i A_i ε_i (Eq 2), m², summed over the last axis."""
    areas = in_range("areas", areas, 0.0, np.inf, unit="m²")
    emissivity = in_range("emissivity", emissivity, 0.0, 1.0, low_open=True)
    try:
        return np.sum(areas * emissivity, axis=-1)
    except ValueError:
        raise ValueError(f"areas and emissivity must broadcast together, got shapes {areas.shape} and "
                         f"{emissivity.shape}") from None


def electric_fraction(cell_fraction, cell_efficiency=k.CELL_EFFICIENCY):
    """f_c η: the fraction of the sunlight falling on a partly celled face that leaves it
    as electric power, the term Eq 7 subtracts, α_avg = f_c α_c + (1 − f_c) α_u − f_c η.
    0.169 for Libertad 2 (f_c = 60.36 %, η = 0.28)."""
    f = scalar("cell_fraction", cell_fraction, 0.0, 1.0)
    eta = scalar("cell_efficiency", cell_efficiency, 0.0, 1.0, high_open=True)
    return f * eta


def average_absorptivity(cell_fraction, alpha_u, cell_absorptivity=k.CELL_ABSORPTIVITY,
                         cell_efficiency=k.CELL_EFFICIENCY):
    """α_avg = f_c (α_c − η) + (1 − f_c) α_u (Eq 7): a partly celled face's absorptivity.

    The cells turn the fraction η of the sunlight falling on them (their efficiency, a
    fraction of the incident light) into electricity, so their
    effective absorptivity is α_c − η, and the face as a whole gives up
    :func:`electric_fraction` f_c η of the light it receives as electric power (see
    :mod:`~cubesat_thermal.power` for where that power goes).
    """
    f = scalar("cell_fraction", cell_fraction, 0.0, 1.0)
    alpha_u = optical("alpha_u", alpha_u)
    alpha_c = optical("cell_absorptivity", cell_absorptivity)
    eta = scalar("cell_efficiency", cell_efficiency, 0.0, alpha_c, high_open=True)
    return f * (alpha_c - eta) + (1.0 - f) * alpha_u


def average_emissivity(cell_fraction, eps_u, cell_emissivity=k.CELL_EMISSIVITY):
    """ε_avg = f_c ε_c + (1 − f_c) ε_u (Eq 18): a partly celled face's emissivity."""
    f = scalar("cell_fraction", cell_fraction, 0.0, 1.0)
    eps_u = optical("eps_u", eps_u)
    eps_c = optical("cell_emissivity", cell_emissivity)
    return f * eps_c + (1.0 - f) * eps_u


#: The faces by body axis, as CubeSat teams usually name them: ±X along e1 (top and
#: bottom), ±Y along e2 (right and left), ±Z along e3, the long axis of a 3U (front and
#: rear). Every function that takes a face name accepts either spelling.
FACE_ALIASES = {"+X": "top", "-X": "bottom", "+Y": "right", "-Y": "left", "+Z": "front", "-Z": "rear"}

#: One CubeSat unit (U), m: the edge of a 1U cube.
UNIT = 0.1

#: Allowed sizes of :func:`cubesat`: each edge in U, and the volume in U.
UNITS_RANGE = (0.5, 4.0)
VOLUME_RANGE = (1.0, 12.0)


def face_name(name, parameter="face"):
    """The paper's name ("front", "bottom", ...) of a face given by that name or by its
    axis ("+X", "-Z", ...; :data:`FACE_ALIASES`); a ValueError names ``parameter``."""
    if isinstance(name, str):
        key = name.strip()
        if key in FACE_NAMES:
            return key
        if key.upper() in FACE_ALIASES:
            return FACE_ALIASES[key.upper()]
    allowed = ", ".join(FACE_NAMES + tuple(FACE_ALIASES))
    raise ValueError(f"{parameter} must be a face name, one of {allowed}, got {name!r}")


def _per_face(parameter, value, check):
    """``value`` (one number for every face, or a mapping face name → number with every
    face named once) as a dict over FACE_NAMES, each checked by ``check(name, x)``."""
    if isinstance(value, Mapping):
        out = {}
        for key, x in value.items():
            name = face_name(key, f"a key of {parameter}")
            if name in out:
                raise ValueError(f"{parameter} names the {name} face twice (as {key!r})")
            out[name] = x
        missing = [n for n in FACE_NAMES if n not in out]
        if missing:
            raise ValueError(f"{parameter} must give every face a value, missing {', '.join(missing)}")
        return {n: check(f"{parameter}[{n!r}]", out[n]) for n in FACE_NAMES}
    return {n: check(parameter, value) for n in FACE_NAMES}


def _cell_coverage(cells, cell_fraction):
    """``cells`` (None, a sequence of face names, or a mapping face → coverage fraction)
    as a dict face → f_c over the celled faces."""
    if cells is None:
        return {}
    if isinstance(cells, str):
        cells = (cells,)
    if isinstance(cells, Mapping):
        pairs = [(face_name(key, "a key of cells"), value) for key, value in cells.items()]
    else:
        try:
            pairs = [(face_name(key, "cells"), cell_fraction) for key in cells]
        except TypeError:
            raise ValueError("cells must be None, a sequence of face names or a mapping face -> coverage "
                             f"fraction in [0, 1], got {cells!r}") from None
    out = {}
    for name, fraction in pairs:
        if name in out:
            raise ValueError(f"cells names the {name} face twice")
        out[name] = scalar(f"cell_fraction of the {name} face", fraction, 0.0, 1.0)
    return out


def _box_dimensions(units, dimensions):
    """The edges (d1, d2, d3) along e1, e2, e3, m, from ``units`` (U) or ``dimensions``."""
    if dimensions is not None:
        if units is not None:
            raise ValueError("give either units or dimensions, not both")
        d = real_array("dimensions", dimensions)
        if d.shape != (3,):
            raise ValueError(f"dimensions must be three edges (d1, d2, d3) in m, got shape {d.shape}")
        in_range("dimensions", d, 0.0, 1.0, low_open=True, unit="m")
        return tuple(float(x) for x in d)
    u = real_array("units", (1, 1, 3) if units is None else units)
    if u.shape != (3,):
        raise ValueError(f"units must be three edges (n1, n2, n3) in U of 10 cm, got shape {u.shape}")
    low, high = UNITS_RANGE
    in_range("units", u, low, high, unit="U (one U is 10 cm)")
    volume = float(np.prod(u))
    if not VOLUME_RANGE[0] <= volume <= VOLUME_RANGE[1]:
        raise ValueError(f"units must give a volume in [{VOLUME_RANGE[0]:g}, {VOLUME_RANGE[1]:g}] U, "
                         f"got {tuple(float(x) for x in u)!r} ({volume:g} U)")
    return tuple(float(x) / 10 for x in u)          # n / 10 is the correctly rounded n × 0.1 m


def cubesat(units=None, *, dimensions=None, absorptivity=k.BARE_ABSORPTIVITY, emissivity=k.BARE_EMISSIVITY,
            cells=None, cell_fraction=k.CELL_FRACTION, cell_absorptivity=k.CELL_ABSORPTIVITY,
            cell_efficiency=k.CELL_EFFICIENCY, cell_emissivity=k.CELL_EMISSIVITY):
    """A rectangular CubeSat of any size, as six flat faces with their optics.

    ``units`` (n1, n2, n3): the edges along the body axes e1 (top–bottom, ±X), e2
    (right–left, ±Y) and e3 (front–rear, ±Z, the long axis of a 3U), in U of 10 cm,
    each in [0.5, 4] and the volume in [1, 12] U (default (1, 1, 3), a 3U); or
    ``dimensions`` (d1, d2, d3) in m, each in (0, 1]. Face names are the paper's
    (:data:`FACE_NAMES`) or the axes "+X", "-X", "+Y", "-Y", "+Z", "-Z"
    (:data:`FACE_ALIASES`).

    ``absorptivity`` α_u and ``emissivity`` ε_u: the bare finish, one number in (0, 1]
    for every face, or a mapping face name → number that names every face. ``cells``:
    the faces carrying solar cells, a sequence of names (each covered by the fraction
    ``cell_fraction`` f_c) or a mapping face → f_c in [0, 1]. A celled face mixes its
    finish with the cells' (``cell_absorptivity`` α_c, ``cell_efficiency`` η,
    ``cell_emissivity`` ε_c) by the paper's Eqs 7 and 18
    (:func:`average_absorptivity`, :func:`average_emissivity`) and carries its
    :func:`electric_fraction` f_c η.

    Out of scope: deployed panels, antennas, or any shape other than a box (the faces
    of a box never see one another, which the single-node model relies on). Bad input
    raises ValueError naming the parameter, its value and the allowed range.

    >>> sc = cubesat((1, 2, 3), absorptivity=0.3, emissivity=0.8, cells=("+X", "-X"))
    >>> [round(a * 1e4) for a in sc.areas]            # cm², in FACE_NAMES order
    [200, 600, 300, 600, 300, 200]
    """
    d1, d2, d3 = _box_dimensions(units, dimensions)
    areas = {"front": d1 * d2, "rear": d1 * d2, "left": d1 * d3, "right": d1 * d3,
             "top": d2 * d3, "bottom": d2 * d3}
    alpha_u = _per_face("absorptivity", absorptivity, optical)
    eps_u = _per_face("emissivity", emissivity, optical)
    coverage = _cell_coverage(cells, cell_fraction)
    faces = []
    for name in FACE_NAMES:
        cells_here = name in coverage
        if cells_here:
            f = coverage[name]
            alpha = average_absorptivity(f, alpha_u[name], cell_absorptivity, cell_efficiency)
            eps = average_emissivity(f, eps_u[name], cell_emissivity)
            electric = electric_fraction(f, cell_efficiency)
        else:
            alpha, eps, electric = alpha_u[name], eps_u[name], 0.0
        faces.append(Face(name=name, normal=_BODY_NORMALS[name], area=areas[name], absorptivity=alpha,
                          emissivity=eps, has_cells=cells_here, electric_fraction=electric))
    return Spacecraft(tuple(faces))


def libertad2(eps_u=k.BARE_EMISSIVITY, alpha_u=k.BARE_ABSORPTIVITY, cell_fraction=k.CELL_FRACTION,
              cell_absorptivity=k.CELL_ABSORPTIVITY, cell_efficiency=k.CELL_EFFICIENCY,
              cell_emissivity=k.CELL_EMISSIVITY):
    """Libertad 2: a 10 × 10 × 30 cm box, solar cells on the left, top and right faces.

    ``eps_u`` and ``alpha_u`` are the bare (non-cell) surface finish; the cell faces mix
    it with the cells by Eqs 7 and 18. Defaults are the paper's: ε_u = 0.05, α_u = 0.5,
    f_c = 60.36 %, α_c = 0.91, η = 0.28, ε_c = 0.89, which give α_avg = 0.578 and
    ε_avg = 0.557. Each cell face also carries its :func:`electric_fraction` f_c η.
    One call of :func:`cubesat`: the 3U box with the paper's edges, 0.1 m and 0.3 m.
    """
    eps_u = optical("eps_u", eps_u)
    alpha_u = optical("alpha_u", alpha_u)
    cell_fraction = scalar("cell_fraction", cell_fraction, 0.0, 1.0)
    return cubesat(dimensions=(k.SHORT_SIDE, k.SHORT_SIDE, k.LONG_SIDE), absorptivity=alpha_u,
                   emissivity=eps_u, cells=CELL_FACES, cell_fraction=cell_fraction,
                   cell_absorptivity=cell_absorptivity, cell_efficiency=cell_efficiency,
                   cell_emissivity=cell_emissivity)


def operating_range(ranges=None):
    """The temperature range, K, acceptable to every subsystem at once: the largest
    minimum and the smallest maximum of the paper's Table 1 (0 °C to 60 °C for
    Libertad 2, set by the camera and the batteries). ``ranges`` maps names to
    (T_min, T_max) in °C; the default is ``constants.OPERATING_RANGES_CELSIUS``."""
    ranges = k.OPERATING_RANGES_CELSIUS if ranges is None else ranges
    if not isinstance(ranges, Mapping):
        raise ValueError(f"ranges must map subsystem names to (T_min, T_max) in °C, got {type(ranges).__name__}")
    try:
        ranges = {name: tuple(float(x) for x in in_range(f"ranges[{name!r}]", pair, -np.inf, np.inf))
                  for name, pair in ranges.items()}
    except ValueError as error:
        raise ValueError(f"ranges: {error}") from None
    if any(len(pair) != 2 for pair in ranges.values()):
        raise ValueError(f"ranges must give each subsystem a (T_min, T_max) pair in °C, got {ranges!r}")
    if not ranges:
        raise ValueError("ranges must name at least one subsystem, got an empty mapping")
    low = max(lo for lo, _ in ranges.values())
    high = min(hi for _, hi in ranges.values())
    if low > high:
        raise ValueError(f"ranges do not overlap: the largest minimum {low:g} °C is above the smallest maximum "
                         f"{high:g} °C")
    return low + k.ZERO_CELSIUS, high + k.ZERO_CELSIUS
