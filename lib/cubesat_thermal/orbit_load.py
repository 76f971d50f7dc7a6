"""The total heat load Q_tot(ν) (Eq 3) along one orbit, held exact where it matters and
cheap to evaluate at any true anomaly: the load both temperature models integrate.

>>> import numpy as np
>>> from cubesat_thermal import libertad2
>>> from cubesat_thermal.orbit_load import load_breakpoints, orbit_heat_load
>>> load = orbit_heat_load(libertad2(), 7110e3, beta=0.0)
>>> round(load.mean, 6)                                                # Q0, Eq 29, W
15.916181
>>> np.round(np.degrees(load_breakpoints(libertad2(), 7110e3, 0.0)), 2)   # the paper's split
array([  0.  ,  90.  , 116.23, 243.77, 270.  , 360.  ])

Everything is SI: W, m, rad. The true anomaly ν is measured from the orbit point nearest
the Sun. Q_tot(ν) is held as an :class:`OrbitHeatLoad`:

* the orbit is cut at the *breakpoints* where Q_tot or dQ_tot/dt jumps: eclipse entry
  and exit, cos β cos ν = −cos ξ (none for |β| ≥ ξ), and the terminators of the faces,
  where a face's n̂·ŝ changes sign (those inside the eclipse are dropped). At β = 0 that
  is the paper's split 0°, 90°, 180° − ξ, 180° + ξ, 270°;
* on each piece the set of sunlit faces is fixed, so the direct solar load (Eqs 5, 6) is
  exactly c0 + c1 cos ν + c2 sin ν, with coefficients computed from the face normals;
  it is evaluated and integrated in closed form (:func:`solar_mean`), with the
  one-sided value at the ends;
* the albedo load (Eq 21) never jumps: it is continuous over the whole orbit and its
  corners are weak (C²-like, where the terminator enters or leaves the visible cap or
  crosses a face's horizon; at the eclipse edges it has already faded to zero). So it
  needs no splitting: it is sampled once on a uniform grid of M = 65 anomalies
  (:func:`~cubesat_thermal.fluxes.load_factors`; only the 33 in [0, π] for a box,
  whose faces pair up under the mirror ν → −ν) and carried by its trigonometric
  interpolant (degree 32), which is evaluated exactly at any ν. Against 3600 direct
  evaluations the interpolant is off by at most 1.1e-3 W at β = 0 (peak albedo 8.2 W),
  5e-4 W at 30°, 2e-5 W at 60°, nothing at 90°; 129 samples give 6e-5 W at β = 0. The
  temperature filters it further: the periodic T(t) moves by 3e-5 K at most when M
  goes from 65 to 513. (Piecewise Chebyshev interpolation split at the cap tangencies
  converged no faster, for the weak corners inside the pieces.)
* the Earth-IR load (Eq 12) is constant.

The optics-free part of all this, a :class:`LoadGeometry` (per face, W per unit α or
ε), is what the β sweeps compute once per β and reuse for every surface finish. Each
load is linear in its own intensity (the solar one in I_s, the albedo in γ I_s, the
Earth IR in I_E), so a geometry is built once under :data:`UNIT_SKY` and scaled for
each sky (:meth:`LoadGeometry.scaled`): the six design skies of a year share their view
factors. :func:`load_geometry` keeps the last :data:`GEOMETRY_CACHE_SIZE` unit-sky
geometries it built, keyed by everything they depend on (face areas and normals,
radius, β, albedo samples; the attitude, and the face kept on the Sun), and as many
scaled ones (keyed by the sky's I_s, γ at β and I_E as well), so a second sweep with
another finish or another sky on the same orbit, as an explorer's sliders ask for,
skips the geometry (about nine tenths of a sweep's time) and only solves.
:func:`load_geometries` does it for every β of a sweep, the inputs checked once, and
:func:`sweep_step_loads` and :func:`sweep_means` evaluate the loads of every β at once.
The arrays of a kept geometry are read-only; :func:`clear_geometry_cache` forgets them
all.
"""

from collections import OrderedDict
from dataclasses import dataclass

import numpy as np

from ._validation import scalar
from .attitude import face_normals_local, resolve_attitude
from .constants import TWO_PI
from .environment import PAPER, Environment, valid_environment
from .fluxes import orbit_frame_factors, orientation_factors
from .fourier import trigonometric_interpolant, trigonometric_series
from .orbit import (
    CircularOrbit,
    check_betas,
    check_radius,
    check_single_beta,
    eclipse_half_arc,
    in_eclipse,
    sun_direction_local,
)
from .spacecraft import FACE_NAMES, check_spacecraft

__all__ = ["ALBEDO_SAMPLES", "GEOMETRY_CACHE_SIZE", "LoadGeometry", "clear_geometry_cache", "OrbitHeatLoad",
           "check_albedo_samples", "load_breakpoints",
           "load_geometries", "load_geometry", "orbit_heat_load", "solar_mean", "sweep_means",
           "sweep_step_loads", "UNIT_SKY"]

#: Uniform anomalies at which the albedo load is sampled for its trigonometric
#: interpolant (odd, so the interpolant has no Nyquist term), for every solver.
ALBEDO_SAMPLES = 65

#: How many :class:`LoadGeometry` :func:`load_geometry` keeps, unit-sky and scaled each (a few kB each).
GEOMETRY_CACHE_SIZE = 1024

_GEOMETRIES = OrderedDict()
_UNIT_GEOMETRIES = OrderedDict()

#: The sky of unit intensities (I_s = 1 W/m², γ = 1, I_E = 1 W/m²) whose geometry every
#: environment scales: each load is linear in its own intensity (Eqs 5, 6, 12, 21).
UNIT_SKY = Environment(1.0, 1.0, 1.0, label="unit sky")

_MERGE = 1e-12          # breakpoints closer than this (rad) are one


def check_albedo_samples(albedo_samples):
    """A number of albedo samples: an odd integer ≥ 9, as an int."""
    samples = scalar("albedo_samples", albedo_samples, 9, np.inf)
    if samples != int(samples) or int(samples) % 2 == 0:
        raise ValueError(f"albedo_samples must be an odd integer >= 9, got {albedo_samples!r}")
    return int(samples)


# ------------------------------------------------------------------- breakpoints

def load_breakpoints(spacecraft, radius, beta):
    """The true anomalies (rad) where Q_tot or its time derivative jumps, sorted, from
    0 to 2π inclusive: eclipse entry and exit (cos β cos ν = −cos ξ, Eq 4 and Fig 3;
    none for |β| ≥ ξ) and each face's terminator, where n̂_i·ŝ (Eq 5) changes sign,
    unless it falls inside the eclipse. At β = 0 for Libertad 2: 0°, 90°, 180° − ξ,
    180° + ξ, 270°, 360° (the paper's five subintervals, errata: the list in the paper
    omits [(180° + ξ)/ω, 270°/ω]). ``radius`` m, ``beta`` rad in [−π/2, π/2].
    """
    check_spacecraft(spacecraft)
    return _breakpoints(face_normals_local(spacecraft), check_radius(radius), check_single_beta(beta))


def _breakpoints(normals, radius, beta):
    cb, sb = np.cos(beta), np.sin(beta)
    points = [0.0, TWO_PI]
    eclipse = None
    half = eclipse_half_arc(radius, beta)                  # 0 for |β| ≥ ξ
    if half > _MERGE:
        eclipse = (np.pi - half, np.pi + half)
        points += list(eclipse)
    # n̂·ŝ = −n_x cos β sin ν + n_y sin β + n_z cos β cos ν = A + B cos(ν − φ).
    for nx, ny, nz in normals:
        a, b = ny * sb, cb * np.hypot(nx, nz)
        if b > 1e-14 and abs(a) < b:
            phase = np.arctan2(-nx, nz)
            half = np.arccos(-a / b)
            for nu in np.mod([phase - half, phase + half], TWO_PI):
                if eclipse is None or not (eclipse[0] < nu < eclipse[1]):
                    points.append(float(nu))
    points = np.sort(np.array(points))
    keep = np.concatenate([[True], np.diff(points) > _MERGE])
    points = points[keep]
    points[-1] = TWO_PI              # the last point, within _MERGE of 2π, is 2π itself
    return points


def solar_mean(coefficients, breakpoints):
    """(1/2π) ∫₀^{2π} Q_S dν (the solar part of Q0, Eq 29), W, in closed form piece by
    piece: on piece j, [a_j, b_j], Q_S = c0 + c1 cos ν + c2 sin ν integrates to
    c0 (b − a) + c1 (sin b − sin a) − c2 (cos b − cos a). ``coefficients`` (..., J, 3) W,
    ``breakpoints`` (J + 1,) rad from 0 to 2π, or (..., J + 1) broadcasting with the
    coefficients (one set per β of a sweep); returns shape (...)."""
    breakpoints = np.asarray(breakpoints, dtype=float)
    a, b = breakpoints[..., :-1], breakpoints[..., 1:]
    c = np.asarray(coefficients, dtype=float)
    pieces = c[..., 0] * (b - a) + c[..., 1] * (np.sin(b) - np.sin(a)) - c[..., 2] * (np.cos(b) - np.cos(a))
    return np.sum(pieces, axis=-1) / TWO_PI


# ------------------------------------------------------------------- the load

#: Albedo loads evaluated on at least this many anomalies are kept (the last few, by the
#: hash of the anomalies and of the series): see :meth:`OrbitHeatLoad.albedo`.
_KEPT_ALBEDO_SIZE = 2048
_KEPT_ALBEDO = {}

@dataclass(frozen=True)
class OrbitHeatLoad:
    """Q_tot(ν) = Q_S + Q_alb + Q_E (Eq 3) of one spacecraft along one orbit, W.

    ``breakpoints`` (rad, 0 … 2π) cut the orbit into pieces on which the direct solar
    load is ``c0 + c1 cos ν + c2 sin ν`` (``solar_coefficients[j]``, W); the albedo load
    is the trigonometric series Σ_k (``albedo_cosine[k]`` cos kν + ``albedo_sine[k]``
    sin kν), W; ``earth_ir`` is the constant Earth-IR load, W; ``effective_area`` is
    A_eff (Eq 2), m². See the module docstring for why this is exact or nearly so.
    """

    radius: float
    beta: float
    breakpoints: np.ndarray
    solar_coefficients: np.ndarray
    albedo_cosine: np.ndarray
    albedo_sine: np.ndarray
    earth_ir: float
    effective_area: float
    earth_ir_cosine: np.ndarray = None
    earth_ir_sine: np.ndarray = None

    @property
    def mean_motion(self):
        """ω (Eq 9), rad/s."""
        return CircularOrbit(self.radius).mean_motion

    @property
    def period(self):
        """P (Eq 10), s."""
        return CircularOrbit(self.radius).period

    def piece(self, true_anomaly):
        """Index of the piece holding each ν (taken modulo 2π; a breakpoint belongs to
        the piece that starts there)."""
        nu = np.mod(np.asarray(true_anomaly, dtype=float), TWO_PI)
        return np.clip(np.searchsorted(self.breakpoints, nu, side="right") - 1, 0, len(self.breakpoints) - 2)

    def solar(self, true_anomaly, piece=None):
        """Direct solar load Q_S(ν) (Eqs 5, 6), W. ``piece`` (same shape, or None for
        the piece holding ν) chooses the one-sided value at a breakpoint."""
        nu = np.asarray(true_anomaly, dtype=float)
        c = self.solar_coefficients[self.piece(nu) if piece is None else piece]
        return c[..., 0] + c[..., 1] * np.cos(nu) + c[..., 2] * np.sin(nu)

    def albedo(self, true_anomaly):
        """Albedo load Q_alb(ν) (Eq 21), W, from its trigonometric interpolant. The last
        few evaluations on many anomalies are kept (an explorer's move of C or ε leaves
        the quadrature nodes and the albedo series as they were)."""
        nu = np.asarray(true_anomaly, dtype=float)
        key = None
        if nu.size >= _KEPT_ALBEDO_SIZE:
            key = hash((nu.shape, nu.tobytes(), self.albedo_cosine.tobytes(), self.albedo_sine.tobytes()))
            if key in _KEPT_ALBEDO:
                return _KEPT_ALBEDO[key].copy()
        albedo = trigonometric_series(nu, self.albedo_cosine, self.albedo_sine)
        if key is not None:
            if len(_KEPT_ALBEDO) >= 4:
                del _KEPT_ALBEDO[next(iter(_KEPT_ALBEDO))]
            _KEPT_ALBEDO[key] = albedo.copy()
        return albedo

    def __call__(self, true_anomaly, piece=None):
        """Q_tot(ν) (Eq 3), W, for ν in rad (any shape)."""
        total = self.solar(true_anomaly, piece) + self.albedo(true_anomaly) + self.earth_ir
        if self.earth_ir_cosine is not None:
            total = total + self.earth_ir_variation(true_anomaly)
        return total

    def sampled_pieces(self, samples_per_degree=4):
        """ν (rad) sampled piece by piece between the breakpoints, each piece from its
        start to its end (so a breakpoint appears twice, once for each side), at least
        ``samples_per_degree`` samples a degree of ν and two a piece; and the index of
        the piece of each sample, for the one-sided values of :meth:`solar` and
        :meth:`__call__` there."""
        if not (isinstance(samples_per_degree, (int, float, np.integer, np.floating))
                and np.isfinite(samples_per_degree) and samples_per_degree > 0):
            raise ValueError(f"samples_per_degree must be a positive number, got {samples_per_degree!r}")
        edges = self.breakpoints
        counts = [max(2, int(np.ceil(np.degrees(b - a) * samples_per_degree)) + 1)
                  for a, b in zip(edges[:-1], edges[1:])]
        nu = np.concatenate([np.linspace(a, b, n) for a, b, n in zip(edges[:-1], edges[1:], counts)])
        return nu, np.repeat(np.arange(len(counts)), counts)

    def sampled(self, samples_per_degree=4):
        """ν (rad) and Q_tot(ν) (Eq 3, W) sampled piece by piece
        (:meth:`sampled_pieces`), each piece with its own one-sided values at its ends,
        so that a jump (the eclipse edges) is a step between two samples at the same ν.

        >>> import cubesat_thermal as ct
        >>> nu, q = ct.orbit_heat_load(ct.libertad2(), 7110e3, 0.0).sampled()
        >>> nu.shape == q.shape, float(nu[0]), round(float(nu[-1]), 6)
        (True, 0.0, 6.283185)
        """
        nu, piece = self.sampled_pieces(samples_per_degree)
        return nu, self(nu, piece=piece)

    def earth_ir_variation(self, true_anomaly):
        """The part of the Earth-IR load that varies along the orbit, W (zero mean; 0
        unless the faces turn relative to nadir, as Sun-pointing,
        :mod:`~cubesat_thermal.attitude`)."""
        nu = np.asarray(true_anomaly, dtype=float)
        if self.earth_ir_cosine is None:
            return np.zeros_like(nu)
        return trigonometric_series(nu, self.earth_ir_cosine, self.earth_ir_sine)

    @property
    def mean(self):
        """Q0 = (1/P) ∫₀^P Q_tot dt (Eq 29), W: the solar part integrated piece by piece
        in closed form (:func:`solar_mean`; it jumps at eclipse entry and exit), the
        albedo part as the constant term of its interpolant (the mean of the uniform
        samples of this continuous periodic load: 3e-7 W from the converged value with
        65 samples), plus the constant Earth IR."""
        return float(solar_mean(self.solar_coefficients, self.breakpoints) + self.albedo_cosine[0] + self.earth_ir)


# ------------------------------------------------------------- optics-free geometry

@dataclass(frozen=True)
class LoadGeometry:
    """Optics-free part of Q_tot(ν) for one β: per face, W per unit α (solar, albedo)
    or per unit ε (Earth IR). Apply a surface finish with :meth:`load`.

    ``radius`` m, ``beta`` rad; the face ``areas`` (m²) and body ``normals`` it was
    built for; ``breakpoints`` (J + 1,) rad; ``solar`` (J, 6, 3), the coefficients of
    1, cos ν, sin ν on each piece; ``albedo_cosine`` and ``albedo_sine`` (6, K + 1), the
    albedo interpolant of each face; ``earth_ir`` (6,)."""

    radius: float
    beta: float
    areas: np.ndarray
    normals: np.ndarray
    breakpoints: np.ndarray
    solar: np.ndarray
    albedo_cosine: np.ndarray
    albedo_sine: np.ndarray
    earth_ir: np.ndarray
    earth_ir_cosine: np.ndarray = None
    earth_ir_sine: np.ndarray = None

    def check(self, spacecraft, name="spacecraft"):
        """``spacecraft``, checked to have the face areas and normals of this geometry
        (only the surface optics may differ); else a ValueError naming ``name``."""
        check_spacecraft(spacecraft, name)
        if not (np.array_equal(spacecraft.areas, self.areas) and np.array_equal(spacecraft.normals, self.normals)):
            raise ValueError(f"{name} must have the same face areas and normals as the first spacecraft "
                             "(only the surface optics may differ)")
        return spacecraft

    def scaled(self, solar_irradiance, albedo, earth_ir):
        """This geometry, built under :data:`UNIT_SKY`, in the sky of ``solar_irradiance``
        I_s (W/m²), ``albedo`` γ and ``earth_ir`` I_E (W/m²): the solar factors times I_s,
        the albedo factors times γ I_s, the Earth-IR factors times I_E."""
        reflected = albedo * solar_irradiance
        turning = {} if self.earth_ir_cosine is None else {
            "earth_ir_cosine": self.earth_ir_cosine * earth_ir, "earth_ir_sine": self.earth_ir_sine * earth_ir}
        return LoadGeometry(self.radius, self.beta, self.areas, self.normals, self.breakpoints,
                            self.solar * solar_irradiance, self.albedo_cosine * reflected,
                            self.albedo_sine * reflected, self.earth_ir * earth_ir, **turning)

    def load(self, spacecraft):
        """The :class:`OrbitHeatLoad` (W) of ``spacecraft``'s surface optics under this
        geometry (Eq 3)."""
        return self.load_for(spacecraft.absorptivity, spacecraft.emissivity, float(spacecraft.a_eff))

    def harvested(self, spacecraft):
        """The electric power the cells of ``spacecraft`` harvest along the orbit, as an
        :class:`OrbitHeatLoad` in W (callable at any ν, ``.mean`` its orbit mean): the
        solar and albedo factors weighted by each face's ``electric_fraction`` f_c η
        instead of its α, no Earth IR (the cells do not convert it)."""
        return self.load_for(spacecraft.electric_fraction, np.zeros(len(self.areas)), float(spacecraft.a_eff))

    def load_for(self, alpha, eps, effective_area):
        """The :class:`OrbitHeatLoad` (W) for per-face weights ``alpha`` on the solar and
        albedo factors and ``eps`` on the Earth-IR factors (each (6,)), with A_eff
        ``effective_area`` (m²)."""
        turning = {} if self.earth_ir_cosine is None else {      # faces turning relative to nadir
            "earth_ir_cosine": eps @ self.earth_ir_cosine, "earth_ir_sine": eps @ self.earth_ir_sine}
        return OrbitHeatLoad(
            radius=self.radius, beta=self.beta, breakpoints=self.breakpoints,
            solar_coefficients=np.einsum("f,jfc->jc", alpha, self.solar),
            albedo_cosine=alpha @ self.albedo_cosine, albedo_sine=alpha @ self.albedo_sine,
            earth_ir=float(eps @ self.earth_ir), effective_area=effective_area, **turning)

    def mean(self, alpha, eps):
        """Q0 (Eq 29), W, for several surface finishes at once: ``alpha``, ``eps`` (S, 6)
        give shape (S,); as :attr:`OrbitHeatLoad.mean` (:func:`sweep_means` of this
        geometry alone)."""
        return sweep_means([self], alpha, eps)[:, 0]

    def step_loads(self, alpha, eps, start, width, piece):
        """Q_tot at the start, middle and end of every step, W, shape (S, n, 3), for the
        surface finishes ``alpha``, ``eps`` (S, 6) and the steps of
        :func:`~cubesat_thermal.collocation.step_grid` (``start``, ``width`` rad and
        ``piece``, (n,)): :func:`sweep_step_loads` of this geometry alone."""
        return sweep_step_loads([self], alpha, eps, [(start, width, piece)])[:, 0]


def sweep_means(geometries, alpha, eps):
    """Q0 (Eq 29), W, shape (S, B), of the surface finishes ``alpha``, ``eps`` (S, 6)
    under each of the B ``geometries`` (alike in faces and albedo samples), all at once:
    the solar part integrated piece by piece in closed form (:func:`solar_mean`; the
    pieces of every β padded to the most, with empty ones at 2π), the albedo part the
    constant term of its interpolant, plus the Earth IR."""
    counts = [len(g.breakpoints) - 1 for g in geometries]
    solar = np.zeros((len(geometries), max(counts)) + geometries[0].solar.shape[1:])           # (B, J, 6, 3)
    points = np.full((len(geometries), max(counts) + 1), TWO_PI)
    for g, count, coefficients, edges in zip(geometries, counts, solar, points):
        coefficients[:count], edges[:count + 1] = g.solar, g.breakpoints
    solar_part = solar_mean(np.einsum("sf,bjfc->sbjc", alpha, solar), points)             # (S, B)
    albedo = alpha @ np.array([g.albedo_cosine[:, 0] for g in geometries]).T
    return solar_part + albedo + eps @ np.array([g.earth_ir for g in geometries]).T


def _powers(nodes, count):
    """e^{ikν} for k = 0 … count − 1 at the anomalies ``nodes`` (..., m), as powers of
    e^{iν}: shape (..., m, count), read-only. The last few are kept by the anomalies
    (the design skies of a year share their steps)."""
    key = (nodes.shape, count, nodes.tobytes())
    kept = _KEPT_POWERS.get(key)
    if kept is not None:
        return kept
    powers = np.empty(nodes.shape + (count,), dtype=complex)
    powers[..., 0] = 1.0
    powers[..., 1:] = np.exp(1j * nodes)[..., None]
    np.cumprod(powers, axis=-1, out=powers)
    powers.flags.writeable = False
    if len(_KEPT_POWERS) >= 8:
        del _KEPT_POWERS[next(iter(_KEPT_POWERS))]
    _KEPT_POWERS[key] = powers
    return powers


_KEPT_POWERS = {}


def sweep_step_loads(geometries, alpha, eps, grids):
    """Q_tot at the start, middle and end of every step, W, shape (S, B, n, 3), of the
    surface finishes ``alpha``, ``eps`` (S, 6) under each of the B ``geometries`` (alike
    in faces and albedo samples), on the steps ``grids`` of each (``(start, width,
    piece)`` of :func:`~cubesat_thermal.collocation.step_grid`, n steps each), all at
    once. The solar load is one-sided: each step uses its own piece's coefficients.
    The albedo is continuous, so each anomaly (nodes and midpoints) is evaluated once,
    and e^{ikν} comes from powers of e^{iν}. (Real matrix products only: a complex one
    goes multi-threaded in OpenBLAS at these sizes, which stalls on a busy machine.)"""
    start = np.array([grid[0] for grid in grids])                                  # (B, n)
    width = np.array([grid[1] for grid in grids])
    coefficients = np.stack([g.solar[grid[2]] for g, grid in zip(geometries, grids)])  # (B, n, 6, 3)
    solar = np.einsum("sf,bnfc->sbnc", alpha, coefficients)                        # (S, B, n, 3)
    n_beta, n_steps = start.shape
    nodes = np.empty((n_beta, 2 * n_steps + 1))
    nodes[:, 0:-1:2], nodes[:, 1::2], nodes[:, -1] = start, start + 0.5 * width, TWO_PI
    powers = _powers(nodes, geometries[0].albedo_cosine.shape[1])

    def series(cosine, sine, weights):            # Σ_k (a_k cos kν + b_k sin kν), (S, B, 2n + 1)
        a = np.einsum("sf,bfk->bks", weights, np.stack(cosine))
        b = np.einsum("sf,bfk->bks", weights, np.stack(sine))
        return (powers.real @ a + powers.imag @ b).transpose(2, 0, 1)

    varying = series([g.albedo_cosine for g in geometries], [g.albedo_sine for g in geometries], alpha)
    if geometries[0].earth_ir_cosine is not None:            # Earth IR of faces turning (attitude)
        varying = varying + series([g.earth_ir_cosine for g in geometries], [g.earth_ir_sine for g in geometries],
                                   eps)
    ir = eps @ np.array([g.earth_ir for g in geometries]).T                        # (S, B)
    index = 2 * np.arange(n_steps)[:, None] + np.arange(3)                         # (n, 3)
    nu = nodes[:, index]                                                           # (B, n, 3)
    return (solar[..., 0, None] + solar[..., 1, None] * np.cos(nu) + solar[..., 2, None] * np.sin(nu)
            + varying[:, :, index] + ir[:, :, None, None])


def load_geometry(spacecraft, radius, beta, albedo_samples=ALBEDO_SAMPLES, environment=PAPER, attitude="nadir"):
    """The optics-free :class:`LoadGeometry` of ``spacecraft``'s loads (Eqs 5, 6, 12, 21)
    on the orbit of radius ``radius`` (m) at ``beta`` (rad), the albedo sampled at
    ``albedo_samples`` anomalies, in ``environment`` (an
    :class:`~cubesat_thermal.environment.Environment`, default the paper's). Only the
    spacecraft's face areas and normals are used (and, Sun-pointing, which face its cells
    keep on the Sun). ``attitude`` "nadir" (default), "sun" or "tumbling", resolved once
    into a :class:`~cubesat_thermal.attitude.FaceOrientation`
    (:func:`~cubesat_thermal.attitude.resolve_attitude`). The geometry is kept (see the
    module docstring)."""
    radius, beta = check_radius(radius), check_single_beta(beta)
    albedo_samples = check_albedo_samples(albedo_samples)
    environment = valid_environment(environment)
    orientation = resolve_attitude(attitude, spacecraft, beta)           # checks the spacecraft too
    scales = (environment.solar_irradiance, environment.albedo_at(beta), environment.earth_ir)
    return _kept_geometry(spacecraft, _body_key(spacecraft), orientation, radius, beta, albedo_samples, scales)


def load_geometries(spacecraft, radius, betas, albedo_samples=ALBEDO_SAMPLES, environment=PAPER, attitude="nadir"):
    """:func:`load_geometry` at every β of ``betas`` (rad, a 1-D array), as a list: the
    same geometries, the inputs checked once rather than once per β (a sweep's share of
    its time when the geometries are kept)."""
    radius, betas = check_radius(radius), check_betas(betas)
    albedo_samples = check_albedo_samples(albedo_samples)
    environment = valid_environment(environment)
    albedo = np.broadcast_to(environment.albedo_at(betas), betas.shape).tolist()
    betas = betas.tolist()
    orientation = resolve_attitude(attitude, spacecraft, betas[0])
    body = _body_key(spacecraft)
    if orientation.frame == "orbit":          # the missing unit-sky geometries built together
        _build_unit_geometries(spacecraft, body, orientation, radius, betas, albedo_samples)
    geometries = []
    for i, (beta, reflectance) in enumerate(zip(betas, albedo)):
        if i and orientation.frame == "inertial":                   # only Sun-pointing turns with β
            orientation = resolve_attitude(attitude, spacecraft, beta)
        scales = (environment.solar_irradiance, reflectance, environment.earth_ir)
        geometries.append(_kept_geometry(spacecraft, body, orientation, radius, beta, albedo_samples, scales))
    return geometries


def _body_key(spacecraft):
    """What of ``spacecraft`` its geometries depend on: its faces' areas and normals."""
    return spacecraft.areas.tobytes(), spacecraft.normals.tobytes()


def _unit_key(body, orientation_key, radius, beta, albedo_samples):
    return (*body, radius, beta, albedo_samples, orientation_key)


def _build_unit_geometries(spacecraft, body, orientation, radius, betas, albedo_samples):
    """Build and keep the unit-sky geometries of faces fixed in the orbit frame
    (``orientation``) missing at the β of ``betas``, their view factors evaluated over
    every missing (β, ν) at once. ``body`` is :func:`_body_key` of ``spacecraft``."""
    orientation_key = orientation.key
    missing = list(dict.fromkeys(b for b in betas
                                 if _unit_key(body, orientation_key, radius, b, albedo_samples)
                                 not in _UNIT_GEOMETRIES))
    if len(missing) < 2:
        return
    at = _sampled_anomalies(orientation, albedo_samples)
    factors = orbit_frame_factors(spacecraft.areas, orientation.normals, radius, missing, at, UNIT_SKY)
    for beta, sampled in zip(missing, factors, strict=True):
        unit = _geometry(spacecraft.areas.copy(), spacecraft.normals.copy(), orientation, radius, beta,
                         albedo_samples, UNIT_SKY, sampled)
        _keep(_UNIT_GEOMETRIES, _unit_key(body, orientation_key, radius, beta, albedo_samples), _read_only(unit))


def _kept_geometry(spacecraft, body, orientation, radius, beta, albedo_samples, scales):
    """The kept geometry for checked inputs, else built and kept: the sky's three
    intensities ``scales`` (I_s, the albedo at β, I_E) scale the kept unit-sky geometry
    of the same faces, orbit and attitude. ``body`` is :func:`_body_key` of
    ``spacecraft``."""
    shape = _unit_key(body, orientation.key, radius, beta, albedo_samples)
    key = shape + scales
    kept = _GEOMETRIES.get(key)
    if kept is not None:
        _GEOMETRIES.move_to_end(key)
        return kept
    unit = _UNIT_GEOMETRIES.get(shape)
    if unit is None:
        unit = _read_only(_geometry(spacecraft.areas.copy(), spacecraft.normals.copy(), orientation, radius, beta,
                                    albedo_samples, UNIT_SKY))
        _keep(_UNIT_GEOMETRIES, shape, unit)
    else:
        _UNIT_GEOMETRIES.move_to_end(shape)
    geometry = _read_only(unit.scaled(*scales))
    _keep(_GEOMETRIES, key, geometry)
    return geometry


def _read_only(geometry):
    for value in vars(geometry).values():
        if isinstance(value, np.ndarray):
            value.flags.writeable = False
    return geometry


def _keep(cache, key, value):
    cache[key] = value
    if len(cache) > GEOMETRY_CACHE_SIZE:
        cache.popitem(last=False)


def clear_geometry_cache():
    """Forget the geometries :func:`load_geometry` has kept."""
    _GEOMETRIES.clear()
    _UNIT_GEOMETRIES.clear()
    _KEPT_POWERS.clear()


def _sampled_anomalies(orientation, count):
    """The uniform anomalies (rad) at which :func:`_geometry` samples the albedo of faces
    fixed in the orbit frame (``orientation``): all ``count`` of them, or the half in
    [0, π] when every face has a mirror partner."""
    grid = np.arange(count) * (TWO_PI / count)
    return grid if _mirror_partners(orientation.normals) is None else grid[:count // 2 + 1]


def _geometry(areas, body_normals, orientation, radius, beta, count, environment, sampled=None):
    """The :class:`LoadGeometry` of faces of ``areas`` held as ``orientation`` (a
    :class:`~cubesat_thermal.attitude.FaceOrientation`), inputs checked.

    The orbit is cut where the direct solar load changes form: at eclipse entry and exit
    and, for faces fixed in the orbit frame (velocity–nadir), at each face's terminator;
    between the cuts it is c0 + c1 cos ν + c2 sin ν. Faces fixed in inertial space
    (Sun-pointing) keep their angle to the Sun, and averaged ones (tumbling) take
    A I_s / 4, so theirs is constant while sunlit and only the eclipse cuts the orbit.
    The albedo is sampled at ``count`` uniform anomalies and carried by its
    trigonometric interpolant; so is the Earth IR of faces fixed in inertial space,
    which varies as they turn (its mean goes to ``earth_ir``, the rest to
    ``earth_ir_cosine`` and ``earth_ir_sine``); otherwise the Earth IR is constant.

    The Earth–satellite geometry is symmetric under the mirror x → −x of the local
    frame, which takes ŝ(ν) to ŝ(−ν); so a face fixed in the orbit frame sees at −ν what
    its mirror-image face sees at ν. When every face has a mirror partner (a box flying
    edge-on: front ↔ rear, the others their own), only ν in [0, π] is computed and the
    rest filled in exactly: half the cost. ``sampled``: the :class:`~cubesat_thermal.fluxes.LoadFactors`
    of faces fixed in the orbit frame at :func:`_sampled_anomalies`, if already evaluated
    (:func:`~cubesat_thermal.fluxes.orbit_frame_factors`)."""
    fixed = orientation.frame == "orbit"
    points = _breakpoints(orientation.normals if fixed else np.zeros((0, 3)), radius, beta)
    mid = 0.5 * (points[:-1] + points[1:])
    partner = _mirror_partners(orientation.normals) if fixed else None
    half = count // 2                                      # count = 2 half + 1
    if fixed:
        factors = sampled if sampled is not None else orientation_factors(
            areas, orientation, radius, beta, _sampled_anomalies(orientation, count), environment)
    else:                                                  # the pieces' middles too, if turning
        grid = np.arange(count) * (TWO_PI / count)
        factors = orientation_factors(areas, orientation, radius, beta, np.concatenate([mid, grid]), environment)
    lit = ~in_eclipse(beta, mid, radius)
    if fixed:
        normals = orientation.normals
        cb, sb = np.cos(beta), np.sin(beta)
        lit = (sun_direction_local(beta, mid) @ normals.T > 0.0) & lit[:, None]                # (J, 6)
        basis = np.stack([normals[:, 1] * sb, normals[:, 2] * cb, -normals[:, 0] * cb], axis=-1)   # (6, 3)
        solar = (areas * environment.solar_irradiance * lit)[:, :, None] * basis[None]
        albedo, earth_ir = factors.albedo, factors.earth_ir
    else:
        solar = np.zeros((len(mid), len(FACE_NAMES), 3))
        solar[:, :, 0] = factors.solar[:len(mid)] * lit[:, None]        # constant on each piece
        albedo, earth_ir = factors.albedo[len(mid):], factors.earth_ir[len(mid):]
    if partner is not None:
        full = np.empty((count, len(areas)))
        full[:half + 1] = albedo
        # ν_{count−j} = −ν_j (mod 2π), j = half … 1
        full[half + 1:] = albedo[half:0:-1][:, partner] * (areas / areas[partner])
        albedo = full
    alb_cos, alb_sin = (c.T.copy() for c in trigonometric_interpolant(albedo))
    turning = {}
    if fixed:
        ir_mean = earth_ir[0].copy()
    else:
        ir_cos, ir_sin = (c.T.copy() for c in trigonometric_interpolant(earth_ir))
        ir_mean = ir_cos[:, 0].copy()
        if orientation.frame == "inertial":
            ir_cos[:, 0] = 0.0
            turning = {"earth_ir_cosine": ir_cos, "earth_ir_sine": ir_sin}
    return LoadGeometry(radius, beta, areas, body_normals, points, solar, alb_cos, alb_sin, ir_mean, **turning)


def _mirror_partners(normals):
    """For each face, the index of the face whose local normal is its mirror image under
    x → −x (along-track), or None if some face has no such partner."""
    mirrored = normals * np.array([-1.0, 1.0, 1.0])
    match = np.all(np.abs(mirrored[:, None, :] - normals[None, :, :]) < 1e-12, axis=-1)
    return np.argmax(match, axis=1) if np.all(match.sum(axis=1) == 1) else None


def orbit_heat_load(spacecraft, radius, beta, albedo_samples=ALBEDO_SAMPLES, *, environment=PAPER,
                    attitude="nadir"):
    """The total heat load Q_tot(ν) (Eq 3) of ``spacecraft`` on a circular orbit of
    radius ``radius`` (m) at angle ``beta`` (rad, in [−π/2, π/2]) to the Sun, as an
    :class:`OrbitHeatLoad` (W, callable at any true anomaly ν in rad).
    ``albedo_samples`` (odd, ≥ 9) uniform anomalies sample the albedo load.
    ``environment`` an :class:`~cubesat_thermal.environment.Environment` (default the
    paper's: I_s = 1367 W/m², γ = 0.273, I_E = 213 W/m²); ``attitude`` "nadir" (the
    paper's, default), "sun" or "tumbling" (:mod:`~cubesat_thermal.attitude`).
    """
    return load_geometry(spacecraft, radius, beta, albedo_samples, environment, attitude).load(spacecraft)
