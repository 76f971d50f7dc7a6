"""The satellite temperature of the single-node model (Eq 1): the paper's split-interval
transient solve, the asymptotic periodic solution found directly, the mean temperature
T0 (Eqs 27–29), the time constant τ (Eq 32), and the extremes against β (Fig 16).

>>> from cubesat_thermal import libertad2
>>> from cubesat_thermal.thermal import periodic_temperature
>>> periodic = periodic_temperature(libertad2(), 7110e3, beta=0.0)
>>> round(periodic.t0, 3), round(periodic.time_constant / 60, 1)       # Eqs 28, 32
(270.237, 65.2)
>>> round(periodic.t_min - 273.15, 2), round(periodic.t_max - 273.15, 2)   # °C
(-20.74, 14.5)

Everything is SI: s, K, W, rad. The true anomaly ν is measured from the orbit point
nearest the Sun and advances as ν(t) = ω t (Eq 8 with ν0 = 0), so a time t and the
anomaly ω t are used interchangeably; one period is P = 2π/ω (Eq 10).

The heat load along the orbit. Q_tot(ν) (Eq 3) is held as an :class:`OrbitHeatLoad`,
exact where it matters and cheap to evaluate at any ν:

* the orbit is cut at the *breakpoints* where Q_tot or dQ_tot/dt jumps: eclipse entry
  and exit, cos β cos ν = −cos ξ (none for |β| ≥ ξ), and the terminators of the faces,
  where a face's n̂·ŝ changes sign (those inside the eclipse are dropped). At β = 0 that
  is the paper's split 0°, 90°, 180° − ξ, 180° + ξ, 270°;
* on each piece the set of sunlit faces is fixed, so the direct solar load (Eqs 5, 6) is
  exactly c0 + c1 cos ν + c2 sin ν, with coefficients computed from the face normals;
  it is evaluated and integrated in closed form, with the one-sided value at the ends;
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

Two solvers integrate Eq 1, C dT/dt = −σ A_eff T⁴ + Q_tot(t):

* :func:`transient_temperature` is the paper's method: an adaptive Runge–Kutta (scipy
  ``solve_ivp`` RK45, rtol 1e-6, atol 1e-4, as the paper's ``ode45``), restarted at
  every breakpoint of every period with the state it reached, so that no step straddles
  a jump;
* :func:`periodic_temperature` finds the asymptotic periodic solution T(t + P) = T(t)
  directly, by periodic collocation: Hermite–Simpson (Lobatto IIIA, order 4, A-stable)
  on a grid of steps that never straddles a breakpoint, solved by Newton's method. Each
  Newton step is a cyclic bidiagonal linear system, a first-order linear recurrence
  that numpy solves with cumulative sums (no Python loop over steps), and the whole
  computation is vectorised over any number of β and surface finishes at once, which
  :func:`extremes_vs_beta` uses for Fig 16.
"""

from dataclasses import dataclass, field

import numpy as np
from scipy.integrate import solve_ivp

from . import constants as k
from ._validation import angles_1d, real_array, scalar
from .fluxes import check_solar_constant, face_normals_local, load_factors
from .orbit import CircularOrbit, check_beta, check_radius, check_single_beta
from .spacecraft import Spacecraft, check_spacecraft

#: Uniform anomalies at which the albedo load is sampled for its trigonometric
#: interpolant (odd, so the interpolant has no Nyquist term), for every solver.
ALBEDO_SAMPLES = 65

#: Collocation steps per period of :func:`periodic_temperature` and of the β sweeps.
PERIODIC_STEPS = 128

#: The paper's ode45 tolerances (relative, absolute in K), used by the transient solve.
RELATIVE_TOLERANCE = 1e-6
ABSOLUTE_TOLERANCE = 1e-4

_TWO_PI = 2.0 * np.pi
_MERGE = 1e-12          # breakpoints closer than this (rad) are one


# --------------------------------------------------------------------------- checks



def _check_heat_capacity(heat_capacity):
    return scalar("heat_capacity", heat_capacity, 0.0, np.inf, low_open=True, unit="J/K")


def _check_albedo_samples(albedo_samples):
    samples = scalar("albedo_samples", albedo_samples, 9, np.inf)
    if samples != int(samples) or int(samples) % 2 == 0:
        raise ValueError(f"albedo_samples must be an odd integer >= 9, got {albedo_samples!r}")
    return int(samples)




# ------------------------------------------------------------------- load geometry

def load_breakpoints(spacecraft, radius, beta):
    """The true anomalies (rad) where Q_tot or its time derivative jumps, sorted, from
    0 to 2π inclusive: eclipse entry and exit (cos β cos ν = −cos ξ, Eq 4 and Fig 3;
    none for |β| ≥ ξ) and each face's terminator, where n̂_i·ŝ (Eq 5) changes sign,
    unless it falls inside the eclipse. At β = 0 for Libertad 2: 0°, 90°, 180° − ξ,
    180° + ξ, 270°, 360° (the paper's five subintervals, errata: the list in the paper
    omits [(180° + ξ)/ω, 270°/ω]).
    """
    check_spacecraft(spacecraft)
    return _breakpoints(face_normals_local(spacecraft), check_radius(radius), check_single_beta(beta))


def _breakpoints(normals, radius, beta):
    cb, sb = np.cos(beta), np.sin(beta)
    cos_xi = np.sqrt(1.0 - (k.EARTH_RADIUS / radius) ** 2)
    points = [0.0, _TWO_PI]
    eclipse = None
    if cb > cos_xi:
        half = np.arccos(min(cos_xi / cb, 1.0))
        if half > _MERGE:
            eclipse = (np.pi - half, np.pi + half)
            points += list(eclipse)
    # n̂·ŝ = −n_x cos β sin ν + n_y sin β + n_z cos β cos ν = A + B cos(ν − φ).
    for nx, ny, nz in normals:
        a, b = ny * sb, cb * np.hypot(nx, nz)
        if b > 1e-14 and abs(a) < b:
            phase = np.arctan2(-nx, nz)
            half = np.arccos(-a / b)
            for nu in np.mod([phase - half, phase + half], _TWO_PI):
                if eclipse is None or not (eclipse[0] < nu < eclipse[1]):
                    points.append(float(nu))
    points = np.sort(np.array(points))
    keep = np.concatenate([[True], np.diff(points) > _MERGE])
    points = points[keep]
    points[-1] = _TWO_PI
    if len(points) > 1 and points[-1] - points[-2] <= _MERGE:
        points = np.delete(points, -2)
    return points


@dataclass(frozen=True)
class _Geometry:
    """Optics-free part of Q_tot(ν) for one β: per face, W per unit α (solar, albedo)
    or per unit ε (Earth IR). Apply a surface finish with :meth:`load`."""

    radius: float
    beta: float
    areas: np.ndarray
    normals: np.ndarray
    breakpoints: np.ndarray        # (J + 1,)
    solar: np.ndarray              # (J, 6, 3): coefficients of 1, cos ν, sin ν
    albedo_cosine: np.ndarray      # (6, K + 1)
    albedo_sine: np.ndarray        # (6, K + 1)
    earth_ir: np.ndarray           # (6,)

    def check(self, spacecraft, name="spacecraft"):
        check_spacecraft(spacecraft, name)
        if not (np.array_equal(spacecraft.areas, self.areas) and np.array_equal(spacecraft.normals, self.normals)):
            raise ValueError(f"{name} must have the same face areas and normals as the first spacecraft "
                             "(only the surface optics may differ)")
        return spacecraft

    def load(self, spacecraft):
        alpha, eps = spacecraft.absorptivity, spacecraft.emissivity
        return OrbitHeatLoad(
            radius=self.radius, beta=self.beta, breakpoints=self.breakpoints,
            solar_coefficients=np.einsum("f,jfc->jc", alpha, self.solar),
            albedo_cosine=alpha @ self.albedo_cosine, albedo_sine=alpha @ self.albedo_sine,
            earth_ir=float(eps @ self.earth_ir), effective_area=float(spacecraft.a_eff))


def _geometry(spacecraft, radius, beta, albedo_samples, solar_constant=k.SOLAR_CONSTANT):
    """The optics-free :class:`_Geometry` of ``spacecraft``'s loads at one β, for the
    solar irradiance ``solar_constant`` (W/m², already checked)."""
    normals = face_normals_local(spacecraft)
    points = _breakpoints(normals, radius, beta)
    mid = 0.5 * (points[:-1] + points[1:])
    cb, sb = np.cos(beta), np.sin(beta)
    sun = np.stack([-cb * np.sin(mid), np.full_like(mid, sb), cb * np.cos(mid)], axis=-1)
    cos_xi = np.sqrt(1.0 - (k.EARTH_RADIUS / radius) ** 2)
    lit = (sun @ normals.T > 0.0) & ~(cb * np.cos(mid) < -cos_xi)[:, None]          # (J, 6)
    basis = np.stack([normals[:, 1] * sb, normals[:, 2] * cb, -normals[:, 0] * cb], axis=-1)   # (6, 3)
    solar = (spacecraft.areas * solar_constant * lit)[:, :, None] * basis[None]
    albedo, earth_ir = _albedo_samples(spacecraft, normals, radius, beta, albedo_samples, solar_constant)
    spectrum = np.fft.rfft(albedo, axis=0) / albedo_samples                         # (K + 1, 6)
    cosine = 2.0 * spectrum.real
    cosine[0] *= 0.5
    sine = -2.0 * spectrum.imag
    sine[0] = 0.0
    return _Geometry(radius, beta, spacecraft.areas, spacecraft.normals, points, solar,
                     cosine.T.copy(), sine.T.copy(), earth_ir)


def _mirror_partners(normals):
    """For each face, the index of the face whose local normal is its mirror image under
    x → −x (along-track), or None if some face has no such partner."""
    mirrored = normals * np.array([-1.0, 1.0, 1.0])
    match = np.all(np.abs(mirrored[:, None, :] - normals[None, :, :]) < 1e-12, axis=-1)
    return np.argmax(match, axis=1) if np.all(match.sum(axis=1) == 1) else None


def _albedo_samples(spacecraft, normals, radius, beta, count, solar_constant=k.SOLAR_CONSTANT):
    """Albedo load factors (W per unit α) at ν_j = 2πj/count, shape (count, 6), and the
    Earth-IR factors (W per unit ε), shape (6,), from
    :func:`~cubesat_thermal.fluxes.load_factors`.

    The Earth–satellite geometry is symmetric under the mirror x → −x of the local
    frame, which takes ŝ(ν) to ŝ(−ν); so a face sees at −ν what its mirror-image face
    sees at ν. When every face has a mirror partner (a box flying edge-on: front ↔ rear,
    the others their own), only ν in [0, π] is computed and the rest filled in exactly:
    half the cost."""
    grid = np.arange(count) * (_TWO_PI / count)
    partner = _mirror_partners(normals)
    if partner is None:
        factors = load_factors(spacecraft, radius, beta, grid, solar_constant)
        return factors.albedo, factors.earth_ir[0].copy()
    half = count // 2                                      # count = 2 half + 1
    factors = load_factors(spacecraft, radius, beta, grid[:half + 1], solar_constant)
    areas = spacecraft.areas
    albedo = np.empty((count, len(areas)))
    albedo[:half + 1] = factors.albedo
    # ν_{count−j} = −ν_j (mod 2π), j = half … 1
    albedo[half + 1:] = factors.albedo[half:0:-1][:, partner] * (areas / areas[partner])
    return albedo, factors.earth_ir[0].copy()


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

    @property
    def mean_motion(self):
        """ω (Eq 9), rad/s."""
        return CircularOrbit(self.radius).mean_motion

    @property
    def period(self):
        """P (Eq 10), s."""
        return _TWO_PI / self.mean_motion

    def piece(self, true_anomaly):
        """Index of the piece holding each ν (taken modulo 2π; a breakpoint belongs to
        the piece that starts there)."""
        nu = np.mod(np.asarray(true_anomaly, dtype=float), _TWO_PI)
        return np.clip(np.searchsorted(self.breakpoints, nu, side="right") - 1, 0, len(self.breakpoints) - 2)

    def solar(self, true_anomaly, piece=None):
        """Direct solar load Q_S(ν) (Eqs 5, 6), W. ``piece`` (same shape, or None for
        the piece holding ν) chooses the one-sided value at a breakpoint."""
        nu = np.asarray(true_anomaly, dtype=float)
        c = self.solar_coefficients[self.piece(nu) if piece is None else piece]
        return c[..., 0] + c[..., 1] * np.cos(nu) + c[..., 2] * np.sin(nu)

    def albedo(self, true_anomaly):
        """Albedo load Q_alb(ν) (Eq 21), W, from its trigonometric interpolant."""
        nu = np.asarray(true_anomaly, dtype=float)
        kn = nu[..., None] * np.arange(len(self.albedo_cosine))
        return np.cos(kn) @ self.albedo_cosine + np.sin(kn) @ self.albedo_sine

    def __call__(self, true_anomaly, piece=None):
        """Q_tot(ν) (Eq 3), W, for ν in rad (any shape)."""
        return self.solar(true_anomaly, piece) + self.albedo(true_anomaly) + self.earth_ir

    @property
    def mean(self):
        """Q0 = (1/P) ∫₀^P Q_tot dt (Eq 29), W: the solar part integrated piece by piece
        in closed form (it jumps at eclipse entry and exit), the albedo part as the
        constant term of its interpolant (the mean of the uniform samples of this
        continuous periodic load: 3e-7 W from the converged value with 65 samples),
        plus the constant Earth IR."""
        a, b = self.breakpoints[:-1], self.breakpoints[1:]
        c = self.solar_coefficients
        solar = np.sum(c[:, 0] * (b - a) + c[:, 1] * (np.sin(b) - np.sin(a)) - c[:, 2] * (np.cos(b) - np.cos(a)))
        return float(solar / _TWO_PI + self.albedo_cosine[0] + self.earth_ir)


def orbit_heat_load(spacecraft, radius, beta, albedo_samples=ALBEDO_SAMPLES, *, solar_constant=k.SOLAR_CONSTANT):
    """The total heat load Q_tot(ν) (Eq 3) of ``spacecraft`` on a circular orbit of
    radius ``radius`` (m) at angle ``beta`` (rad, in [−π/2, π/2]) to the Sun, as an
    :class:`OrbitHeatLoad` (W, callable at any true anomaly ν in rad).
    ``albedo_samples`` (odd, ≥ 9) uniform anomalies sample the albedo load.
    ``solar_constant`` is I_s, W/m² (default the paper's 1367 W/m²), to which the solar
    and albedo loads are proportional.
    """
    check_spacecraft(spacecraft)
    radius, beta = check_radius(radius), check_single_beta(beta)
    return _geometry(spacecraft, radius, beta, _check_albedo_samples(albedo_samples),
                     check_solar_constant(solar_constant)).load(spacecraft)


# ---------------------------------------------------------------- T0 and τ (Eqs 28, 32)

def mean_temperature(spacecraft, radius, beta=0.0):
    """T0 = (Q0 / (A_eff σ))^(1/4) (Eq 28, with Q0 the orbit mean of Q_tot, Eq 29), K.

    Q0 is computed accurately (:attr:`OrbitHeatLoad.mean`: the jumping solar part in
    closed form piece by piece). At the paper's parameters (Libertad 2, R = 7110 km,
    β = 0) Q0 = 15.916181 W (solar 11.360375 W, which is also (I_s/2π)[2 α₄A₄
    + 2 α₂A₂(1 − sin ξ) + (α₁A₁ + α₆A₆)(1 + cos ξ)] by hand; albedo 2.626318 W; Earth IR
    1.929488 W), A_eff = 0.0526322 m² and T0 = 270.2365 K, where the paper prints
    270.210 K (−2.9 °C).

    Why the paper is 0.027 K lower. T0 moves by T0/(4 Q0) ≈ 4.24 K per watt of Q0 and
    by −T0/(4 A_eff) per m² of A_eff. Each candidate, recomputed with everything else
    held exact:

    * the rounded optics the paper prints, α_avg = 0.578 and ε_avg = 0.557 on the three
      cell faces, instead of the mixing rules' 0.578468 and 0.557024 (Eqs 7, 18): Q0
      = 15.909249 W, A_eff = 0.05263 m², T0 = **270.2098 K**, the printed 270.210 K
      (α alone gives 270.2074 K, ε alone 270.2390 K);
    * Q0 from a uniform anomaly grid, whose rectangle rule steps over the two eclipse
      jumps of about 15 W: 100 points 270.489 K, 360 points 270.332 K, 720 points
      270.244 K (361 points happen to give 270.218 K): the error is O(1/n) and its sign
      depends on where the jumps fall between samples;
    * Eq 27 by the trapezoid rule over the RK45 output of period 50: over the solver's
      own 30 steps 270.335 K, with four output points per step (ode45's default
      Refine) 270.243 K — too high, and the paper reports its two values agreeing;
    * σ = 5.67e-8 instead of CODATA 2014's 5.670373e-8: 270.241 K;
    * R_E = 6371 km (mean radius) instead of 6378 km: 270.205 K, but then ξ = 63.6°,
      not the paper's 63.8°.

    Only the rounded optics reproduce the printed value (to 0.0002 K), so the paper
    evidently used α_avg = 0.578 and ε_avg = 0.557 as printed. The library keeps the
    unrounded mixing rules and does not tune to 270.210 K.

    ``spacecraft`` a :class:`Spacecraft`; ``radius`` m; ``beta`` rad.
    """
    load = orbit_heat_load(spacecraft, radius, beta)
    return _t0(load.mean, load.effective_area)


def _t0(q0, effective_area):
    return (q0 / (effective_area * k.STEFAN_BOLTZMANN)) ** 0.25


def _time_constant(heat_capacity, effective_area, t0):
    return heat_capacity / (4.0 * effective_area * k.STEFAN_BOLTZMANN * t0**3)


def time_constant(spacecraft, radius, beta=0.0, heat_capacity=k.HEAT_CAPACITY):
    """τ = C / (4 A_eff σ T0³) (Eq 32), s: the relaxation time of the linearised Eq 31
    about T0 (Eq 28). ≈ 65.2 min at the paper's parameters."""
    heat_capacity = _check_heat_capacity(heat_capacity)
    load = orbit_heat_load(spacecraft, radius, beta)
    return _time_constant(heat_capacity, load.effective_area, _t0(load.mean, load.effective_area))


# ------------------------------------------------------------------ transient (Eq 1)

def transient_temperature(spacecraft, radius, beta, t_end, t_initial, heat_capacity=k.HEAT_CAPACITY, *,
                          times=None):
    """T(t) from Eq 1, C dT/dt = −σ A_eff T⁴ + Q_tot(t), from T(0) = ``t_initial`` (K)
    to ``t_end`` (s), integrated the way the paper did (Figs 8, 15).

    scipy ``solve_ivp`` RK45 (the ``ode45`` pair) with rtol 1e-6 and atol 1e-4 K, the
    time axis split at every breakpoint of every period (:func:`load_breakpoints`: at β = 0
    the paper's 0°, 90°, 180° ∓ ξ, 270°, plus the period boundaries) and the solver
    restarted at each with the state it ended with, so that no step straddles a jump of
    Q_tot or of its derivative. Q_tot(t) is an :class:`OrbitHeatLoad` evaluated at the
    solver's own times: the solar part exactly, on the piece being integrated (so the
    one-sided value at its ends), the albedo from its trigonometric interpolant
    (continuous over the whole orbit; error ≤ 1.1e-3 W, worth < 1e-4 K), Earth IR
    constant.

    ``spacecraft`` a :class:`Spacecraft`; ``radius`` m; ``beta`` rad; ``heat_capacity``
    C in J/K (921.6, one kilogram of aluminium). Returns ``(times, temperatures)`` in s
    and K: the solver's steps (each split point once), or, if ``times`` (s, in
    [0, t_end]) is given, the solution there from each segment's RK45 dense output
    (the same steps: asking for output does not change the solution).
    """
    check_spacecraft(spacecraft)
    radius, beta = check_radius(radius), check_single_beta(beta)
    t_end = scalar("t_end", t_end, 0.0, np.inf, low_open=True, unit="s")
    t_initial = scalar("t_initial", t_initial, 0.0, np.inf, low_open=True, unit="K")
    heat_capacity = _check_heat_capacity(heat_capacity)
    if times is not None:
        times = real_array("times", times)
        if times.ndim != 1 or np.any(times < 0) or np.any(times > t_end):
            got = f"shape {times.shape}" if times.ndim != 1 else f"values in [{times.min():g}, {times.max():g}]"
            raise ValueError(f"times must be a 1-D array of times in [0, t_end] = [0, {t_end:g}] s, got {got}")
    load = orbit_heat_load(spacecraft, radius, beta)
    omega, period = load.mean_motion, load.period
    sigma_area = k.STEFAN_BOLTZMANN * load.effective_area
    harmonics = np.arange(len(load.albedo_cosine))
    alb_c, alb_s = load.albedo_cosine, load.albedo_sine
    steady = load.earth_ir

    def rate(t, y, c0, c1, c2):
        nu = omega * t
        kn = harmonics * nu
        q = c0 + c1 * np.cos(nu) + c2 * np.sin(nu) + steady + np.cos(kn) @ alb_c + np.sin(kn) @ alb_s
        return (q - sigma_area * y**4) / heat_capacity

    # Split points: each period's breakpoints, up to t_end.
    split = load.breakpoints[:-1] / omega
    periods = int(np.ceil(t_end / period))
    starts = (np.arange(periods)[:, None] * period + split[None, :]).ravel()
    pieces = np.tile(np.arange(len(split)), periods)
    inside = starts < t_end * (1.0 - 1e-15)
    starts, pieces = starts[inside], pieces[inside]
    ends = np.append(starts[1:], t_end)

    out_t, out_y = [np.array([0.0])], [np.array([t_initial])]
    state = t_initial
    for start, end, piece in zip(starts, ends, pieces):
        if times is not None:
            last = end == ends[-1]
            wanted = times[(times >= start) & ((times <= end) if last else (times < end))]
        sol = solve_ivp(rate, (start, end), [state], method="RK45", rtol=RELATIVE_TOLERANCE,
                        atol=ABSOLUTE_TOLERANCE, args=tuple(load.solar_coefficients[piece]),
                        dense_output=times is not None and wanted.size > 0)
        if not sol.success:      # pragma: no cover - RK45 does not fail on this ODE
            raise RuntimeError(sol.message)
        state = sol.y[0, -1]
        if times is None:
            out_t.append(sol.t[1:])
            out_y.append(sol.y[0, 1:])
        elif wanted.size:
            out_t.append(wanted)
            out_y.append(sol.sol(wanted)[0])
    if times is None:
        return np.concatenate(out_t), np.concatenate(out_y)
    picked_t, picked_y = np.concatenate(out_t[1:]), np.concatenate(out_y[1:])
    # Each requested time fell in exactly one segment; put the values back in order.
    order = np.argsort(picked_t, kind="stable")
    result = np.empty_like(times)
    result[np.argsort(times, kind="stable")] = picked_y[order]
    return times.copy(), result


# ------------------------------------------------------ periodic collocation (vectorised)

def _step_grid(points, n_steps):
    """Steps of one period that never straddle a breakpoint: each piece gets at least one
    step, the rest by length (largest remainders). Returns the start anomaly of each
    step, its length (rad) and its piece, all of shape (n_steps,)."""
    lengths = np.diff(points)
    pieces = len(lengths)
    share = lengths / _TWO_PI * (n_steps - pieces)
    counts = 1 + np.floor(share).astype(int)
    short = n_steps - counts.sum()
    if short > 0:
        counts[np.argsort(-(share - np.floor(share)), kind="stable")[:short]] += 1
    piece = np.repeat(np.arange(pieces), counts)
    first = np.repeat(np.cumsum(counts) - counts, counts)
    width = lengths[piece] / counts[piece]
    start = points[piece] + (np.arange(n_steps) - first) * width
    return start, width, piece


def _periodic_recurrence(a, b):
    """Solve x_{k+1} = a_k x_k + b_k (k = 0 … N−1) with x_N = x_0, along the last axis.

    x_k = Π_{i<k} a_i · x_0 + y_k with y_k = Σ_{j<k} b_j Π_{j<i<k} a_i, and periodicity
    fixes x_0 = y_N / (1 − Π a): cumulative products and sums, no loop. Normally
    0 < a_k < 1 (a_k approximates e^{−h/τ}); when the decay over a period is so strong
    that 1/Π a would overflow (a tiny heat capacity), or some a_k ≤ 0, the products are
    carried as signs and logarithms and the sums by ``logaddexp.accumulate``, positive
    and negative terms apart.
    """
    zeros = np.zeros(a.shape[:-1] + (1,))
    if np.all(a > 0.0):
        prod = np.cumprod(a, axis=-1)                                                # Π_{i≤k} a_i
        if np.min(prod[..., -1]) > 1e-250:
            y = prod * np.cumsum(b / prod, axis=-1)                                  # y_1..y_N
            x0 = y[..., -1:] / (1.0 - prod[..., -1:])
            x = np.empty_like(y)
            x[..., :1] = x0
            x[..., 1:] = prod[..., :-1] * x0 + y[..., :-1]
            return x
    sign = np.sign(a)
    with np.errstate(divide="ignore"):
        log_a = np.log(np.abs(a))
    log_prod = np.concatenate([zeros, np.cumsum(log_a, axis=-1)], axis=-1)
    sign_prod = np.concatenate([zeros + 1.0, np.cumprod(sign, axis=-1)], axis=-1)   # S_k
    w = b * sign_prod[..., 1:]
    with np.errstate(divide="ignore"):
        lw = np.log(np.abs(w)) - log_prod[..., 1:]
    pos = np.logaddexp.accumulate(np.where(w > 0, lw, -np.inf), axis=-1)
    neg = np.logaddexp.accumulate(np.where(w < 0, lw, -np.inf), axis=-1)
    y = sign_prod[..., 1:] * (np.exp(log_prod[..., 1:] + pos) - np.exp(log_prod[..., 1:] + neg))
    x0 = y[..., -1] / (1.0 - sign_prod[..., -1] * np.exp(log_prod[..., -1]))
    x = sign_prod[..., :-1] * np.exp(log_prod[..., :-1]) * x0[..., None]
    x[..., 1:] += y[..., :-1]
    return x


def _collocation(h, q_start, q_mid, q_end, sigma_area, heat_capacity, guess, tolerance=1e-7, max_iterations=40):
    """Periodic Hermite–Simpson collocation of C dT/dt = Q − σA T⁴ by Newton's method.

    Unknowns: the node temperatures T_k (k = 0 … N−1, T_N = T_0). On step k, with
    f = (Q − σA T⁴)/C evaluated with the step's own (one-sided) loads,
        T_m = (T_k + T_{k+1})/2 + h (f_k − f_{k+1})/8,
        r_k = T_{k+1} − T_k − h (f_k + 4 f_m + f_{k+1})/6 = 0.
    The Jacobian is cyclic bidiagonal; each Newton correction solves a periodic linear
    recurrence. Newton stops when the largest correction, or the one predicted for the
    next iteration from the quadratic convergence (size³/previous²), is below
    ``tolerance`` K: from T ≡ T0, three iterations at the paper's parameters. All arrays
    are (..., N): any leading shape is solved at once.
    """
    g = (sigma_area / heat_capacity)[..., None]                  # σA/C
    qs, qm, qe = q_start / heat_capacity[..., None], q_mid / heat_capacity[..., None], q_end / heat_capacity[..., None]
    h6, h8 = h / 6.0, h / 8.0
    h23, h2 = 4.0 * h6, 0.5 * h
    t = np.broadcast_to(guess[..., None], q_start.shape).copy()
    previous = np.inf
    for _ in range(max_iterations):
        t3 = g * t * t * t                                       # σA T³/C
        t4 = t3 * t
        te, te3, te4 = _next(t), _next(t3), _next(t4)
        fs, fe = qs - t4, qe - te4
        tm = 0.5 * (t + te) + h8 * (fs - fe)
        tm3 = g * tm * tm * tm
        r = te - t - h6 * (fs + fe) - h23 * (qm - tm3 * tm)
        # ∂r/∂T_k and ∂r/∂T_{k+1}, with ∂f/∂T = −4 σA T³/C.
        dm = h23 * 4.0 * tm3
        d = h23 * t3 - 1.0 + dm * (0.5 - h2 * t3)
        e = h23 * te3 + 1.0 + dm * (0.5 + h2 * te3)
        step = _periodic_recurrence(-d / e, -r / e)
        t += step
        size = np.abs(step).max()
        # Quadratic convergence: the next correction would be about size³/previous².
        if size < tolerance or (previous < np.inf and size < 1e-2 and size**3 < tolerance * previous**2):
            break
        previous = size
    t4 = g * t**4
    fs, fe = qs - t4, qe - _next(t4)
    tm = 0.5 * (t + _next(t)) + h8 * (fs - fe)
    return t, tm, fs, fe


def _next(x):
    """x_{k+1} along the last axis, periodically (a faster np.roll(x, -1, -1))."""
    return np.concatenate([x[..., 1:], x[..., :1]], axis=-1)


def _hermite(t0, t1, f0, f1, h, s):
    """Cubic Hermite interpolant on a step of length h at fractions s ∈ [0, 1]."""
    s2, s3 = s * s, s * s * s
    return ((2 * s3 - 3 * s2 + 1) * t0 + (s3 - 2 * s2 + s) * h * f0
            + (-2 * s3 + 3 * s2) * t1 + (s3 - s2) * h * f1)


def _extremes(t, fs, fe, h):
    """min and max of the solution over the period, K: over the nodes and the interior
    stationary points of each step's collocation cubic (the Hermite cubic with the
    step's one-sided slopes), found as the roots of its quadratic derivative."""
    te = _next(t)
    c1 = h * fs
    c2 = 3.0 * (te - t) - h * (2.0 * fs + fe)
    c3 = 2.0 * (t - te) + h * (fs + fe)
    # Roots of c1 + 2 c2 s + 3 c3 s² in the cancellation-free form; no real root, or a
    # root outside [0, 1], falls back to the step's start (a node, already a candidate).
    root = np.sqrt(np.clip(c2 * c2 - 3.0 * c1 * c3, 0.0, None))
    q = -(c2 + np.where(c2 >= 0.0, root, -root))
    with np.errstate(divide="ignore", invalid="ignore"):
        roots = np.stack([q / (3.0 * c3), c1 / q], axis=-1)
    roots = np.where(np.isfinite(roots) & (roots > 0.0) & (roots < 1.0), roots, 0.0)
    inner = _hermite(t[..., None], te[..., None], fs[..., None], fe[..., None], h[..., None], roots)
    values = np.concatenate([t, inner.reshape(inner.shape[:-2] + (-1,))], axis=-1)
    return values.min(axis=-1), values.max(axis=-1)


def _stage_loads(geometry, alpha, eps, n_steps):
    """Q_tot at the start, middle and end of every step, for several surface finishes.

    ``alpha``, ``eps`` (S, 6). Returns the step starts and widths (n,) rad, the loads
    (S, n, 3) W (solar one-sided: each step uses its own piece's coefficients) and Q0
    (S,) W (Eq 29, as :attr:`OrbitHeatLoad.mean`)."""
    start, width, piece = _step_grid(geometry.breakpoints, n_steps)
    solar = np.einsum("sf,jfc->sjc", alpha, geometry.solar)                        # (S, J, 3)
    alb_cos, alb_sin = alpha @ geometry.albedo_cosine, alpha @ geometry.albedo_sine   # (S, K + 1)
    ir = eps @ geometry.earth_ir                                                   # (S,)
    # Nodes and midpoints: the albedo is continuous, so each anomaly is evaluated once,
    # and e^{ikν} comes from powers of e^{iν}. (Real matrix products only: a complex
    # one goes multi-threaded in OpenBLAS at these sizes, which stalls on a busy machine.)
    nodes = np.empty(2 * n_steps + 1)
    nodes[0:-1:2], nodes[1::2], nodes[-1] = start, start + 0.5 * width, _TWO_PI
    powers = np.empty((len(nodes), alb_cos.shape[1]), dtype=complex)
    powers[:, 0] = 1.0
    powers[:, 1:] = np.exp(1j * nodes)[:, None]
    np.cumprod(powers, axis=1, out=powers)
    albedo = powers.real @ alb_cos.T + powers.imag @ alb_sin.T                     # (2n + 1, S)
    index = 2 * np.arange(n_steps)[:, None] + np.arange(3)                         # (n, 3)
    c = solar[:, piece]                                                            # (S, n, 3)
    q = (c[:, :, None, 0] + c[:, :, None, 1] * np.cos(nodes[index]) + c[:, :, None, 2] * np.sin(nodes[index])
         + albedo[index].transpose(2, 0, 1) + ir[:, None, None])
    a, b = geometry.breakpoints[:-1], geometry.breakpoints[1:]
    solar_mean = (solar[..., 0] @ (b - a) + solar[..., 1] @ (np.sin(b) - np.sin(a))
                  - solar[..., 2] @ (np.cos(b) - np.cos(a))) / _TWO_PI
    return start, width, q, solar_mean + alb_cos[:, 0] + ir


@dataclass(frozen=True)
class PeriodicTemperature:
    """The asymptotic periodic solution T_β(t) of Eq 1 over one orbit.

    ``true_anomaly`` (rad) and ``time`` (s) run from 0 to 2π and P inclusive (the last
    temperature repeats the first) on steps that never straddle a breakpoint;
    ``temperature`` K. ``t_min``, ``t_max`` K: the extremes of the solution (between
    nodes too). ``t0`` K: the mean temperature of Eq 28 from ``q0`` W (Eq 29, exact
    piecewise); ``time_constant`` τ s (Eq 32). ``rate_start`` and ``rate_end`` are the
    one-sided dT/dt (K/s) at the two ends of each step, from which
    :meth:`temperature_at` interpolates (the collocation's own cubic).
    """

    beta: float
    period: float
    true_anomaly: np.ndarray
    time: np.ndarray
    temperature: np.ndarray
    t_min: float
    t_max: float
    t0: float
    q0: float
    time_constant: float
    rate_start: np.ndarray = field(repr=False)
    rate_end: np.ndarray = field(repr=False)
    midpoint_temperature: np.ndarray = field(repr=False)

    def temperature_at(self, time):
        """T(t), K, at any times t (s; taken modulo the period), by the collocation cubic."""
        t = np.mod(real_array("time", time), self.period)
        step = np.clip(np.searchsorted(self.time, t, side="right") - 1, 0, len(self.time) - 2)
        h = self.time[step + 1] - self.time[step]
        s = (t - self.time[step]) / h
        return _hermite(self.temperature[step], self.temperature[step + 1],
                        self.rate_start[step], self.rate_end[step], h, s)

    def _simpson(self, values_nodes, values_mid):
        h = np.diff(self.time)
        return float(np.sum(h * (values_nodes[:-1] + 4.0 * values_mid + values_nodes[1:])) / 6.0 / self.period)

    @property
    def time_average(self):
        """T̄ = (1/P) ∫₀^P T dt (Eq 40), K, by the collocation's Simpson rule."""
        return self._simpson(self.temperature, self.midpoint_temperature)

    @property
    def jensen_gap(self):
        """δ = T̄ − T0 (Eq 40), K: negative for any non-constant T (Jensen's inequality)."""
        return self.time_average - self.t0

    @property
    def t0_from_temperature(self):
        """T0 by Eq 27, (1/P ∫ T⁴ dt)^(1/4), K, from the computed periodic T(t): the
        paper's check against Eq 28 (``t0``)."""
        return self._simpson(self.temperature**4, self.midpoint_temperature**4) ** 0.25


def _solve_periodic(geometries, crafts, omega, heat_capacity, steps):
    """The periodic collocation for every (spacecraft, β) pair at once.

    ``geometries`` one :class:`_Geometry` per β (same face geometry), ``crafts`` the
    surface finishes. Returns the step starts and widths (B, n) rad, the node and
    midpoint temperatures and the one-sided rates (S, B, n), and Q0, T0 (S, B)."""
    alpha = np.array([c.absorptivity for c in crafts])                             # (S, 6)
    eps = np.array([c.emissivity for c in crafts])
    area = np.array([c.a_eff for c in crafts])[:, None]                            # (S, 1)
    period = _TWO_PI / omega
    stages = [_stage_loads(g, alpha, eps, steps) for g in geometries]
    q0 = np.array([s[3] for s in stages]).T                                        # (S, B)
    t0 = _t0(q0, area)
    # Keep h/τ small when the heat capacity is small (τ ∝ C): at least 8 steps per τ.
    needed = int(np.ceil(8.0 * period / np.min(_time_constant(heat_capacity, area, t0))))
    if needed > steps:
        steps = needed
        stages = [_stage_loads(g, alpha, eps, steps) for g in geometries]
    start = np.array([s[0] for s in stages])                                       # (B, n)
    width = np.array([s[1] for s in stages])
    q = np.stack([s[2] for s in stages], axis=1)                                   # (S, B, n, 3)
    h = np.broadcast_to(width / omega, q.shape[:-1])
    sigma_area = np.broadcast_to(k.STEFAN_BOLTZMANN * area, t0.shape)
    cap = np.full(t0.shape, heat_capacity)
    t, tm, fs, fe = _collocation(h, q[..., 0], q[..., 1], q[..., 2], sigma_area, cap, t0)
    return start, width, h, t, tm, fs, fe, q0, t0


def periodic_temperature(spacecraft, radius, beta, heat_capacity=k.HEAT_CAPACITY, *, steps=PERIODIC_STEPS,
                         albedo_samples=ALBEDO_SAMPLES, solar_constant=k.SOLAR_CONSTANT):
    """The asymptotic periodic temperature T_β(t) of Eq 1 (Figs 8, 9b), found directly.

    Periodic collocation (Hermite–Simpson, order 4) on ``steps`` steps per orbit that
    never straddle a breakpoint of Q_tot, solved by Newton's method from T ≡ T0 (Eq 28;
    the first Newton step is the linearised Eq 31, two more reach 1e-7 K): the
    periodicity T(P) = T(0) is built into the equations rather than reached by marching
    period after period, as :func:`transient_temperature` does, with which it agrees
    after 50 periods to about 1e-3 K (the RK45 tolerance; the collocation itself is
    converged to 1e-5 K at 128 steps).

    ``spacecraft`` a :class:`Spacecraft`; ``radius`` the orbit radius, m; ``beta`` rad
    in [−π/2, π/2]; ``heat_capacity`` C, J/K; ``albedo_samples`` as in
    :func:`orbit_heat_load`; ``solar_constant`` I_s, W/m² (default 1367 W/m²).
    Returns a :class:`PeriodicTemperature` (K, s, rad, W) carrying T0 (Eqs 28, 29) and
    τ (Eq 32) as well.
    """
    check_spacecraft(spacecraft)
    radius, beta = check_radius(radius), check_single_beta(beta)
    heat_capacity = _check_heat_capacity(heat_capacity)
    steps = int(scalar("steps", steps, 8, np.inf))
    geometry = _geometry(spacecraft, radius, beta, _check_albedo_samples(albedo_samples),
                         check_solar_constant(solar_constant))
    omega = np.sqrt(k.EARTH_MU / radius**3)
    start, width, h, t, tm, fs, fe, q0, t0 = _solve_periodic([geometry], [spacecraft], omega, heat_capacity, steps)
    t, tm, fs, fe, h = t[0, 0], tm[0, 0], fs[0, 0], fe[0, 0], h[0, 0]
    t_min, t_max = _extremes(t, fs, fe, h)
    t0 = float(t0[0, 0])
    nu = np.append(start[0], _TWO_PI)
    return PeriodicTemperature(
        beta=beta, period=_TWO_PI / omega, true_anomaly=nu, time=nu / omega, temperature=np.append(t, t[0]),
        t_min=float(t_min), t_max=float(t_max), t0=t0, q0=float(q0[0, 0]),
        time_constant=float(_time_constant(heat_capacity, spacecraft.a_eff, t0)),
        rate_start=fs, rate_end=fe, midpoint_temperature=tm)


# -------------------------------------------------------------- extremes against β

@dataclass(frozen=True)
class TemperatureExtremes:
    """T_max(β) = max_t T_β(t) and T_min(β) = min_t T_β(t) (Fig 16), K, against
    ``beta`` (rad). Shapes (n_β,) for one spacecraft, (n_spacecraft, n_β) for several."""

    beta: np.ndarray
    t_min: np.ndarray
    t_max: np.ndarray


def extremes_vs_beta(spacecraft, radius, betas, heat_capacity=k.HEAT_CAPACITY, *, solar_constant=k.SOLAR_CONSTANT):
    """T_min(β) and T_max(β) of the periodic solution of Eq 1 (Fig 16), K.

    ``spacecraft`` is a :class:`Spacecraft`, or a sequence of them that differ only in
    their surface optics (e.g. ``[libertad2(eps_u=e) for e in (0.05, 0.1, 0.5)]``):
    the geometry of the loads (eclipse, terminators, albedo view factors from
    :func:`~cubesat_thermal.fluxes.load_factors`) is computed once per β and reused for
    every finish. ``radius`` m; ``betas`` rad in [−π/2, π/2], a number or 1-D array;
    ``heat_capacity`` J/K; ``solar_constant`` I_s, W/m² (default 1367 W/m²).

    All (spacecraft, β) cases are solved together, as one array, by the periodic
    collocation of :func:`periodic_temperature` (same steps and loads, so the same
    extremes to rounding); the extremes are taken over each step's collocation cubic.
    Returns :class:`TemperatureExtremes`, arrays of shape (n_β,) for one spacecraft or
    (n_spacecraft, n_β) for a sequence.
    """
    several = not isinstance(spacecraft, Spacecraft)
    try:
        crafts = list(spacecraft) if several else [spacecraft]
    except TypeError:
        raise ValueError("spacecraft must be a Spacecraft or a sequence of them, "
                         f"got {type(spacecraft).__name__}") from None
    if not crafts:
        raise ValueError("spacecraft must be a Spacecraft or a non-empty sequence of them, got an empty sequence")
    check_spacecraft(crafts[0], "spacecraft[0]" if several else "spacecraft")
    radius = check_radius(radius)
    betas = angles_1d("betas", betas)
    check_beta(betas)
    heat_capacity = _check_heat_capacity(heat_capacity)
    solar_constant = check_solar_constant(solar_constant)
    geometries = [_geometry(crafts[0], radius, float(b), ALBEDO_SAMPLES, solar_constant) for b in betas]
    for i, craft in enumerate(crafts[1:], 1):
        geometries[0].check(craft, f"spacecraft[{i}]")
    omega = np.sqrt(k.EARTH_MU / radius**3)
    _, _, h, t, _, fs, fe, _, _ = _solve_periodic(geometries, crafts, omega, heat_capacity, PERIODIC_STEPS)
    t_min, t_max = _extremes(t, fs, fe, h)
    if not several:
        t_min, t_max = t_min[0], t_max[0]
    return TemperatureExtremes(beta=betas.copy(), t_min=t_min, t_max=t_max)
