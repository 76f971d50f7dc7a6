"""Fourier modes of the heat load and the linear response of the temperature
(Eqs 33–40 of Garzón & Villanueva 2018, Figs 9a and 9b).

>>> import numpy as np
>>> from cubesat_thermal import libertad2
>>> from cubesat_thermal.orbit_load import orbit_heat_load
>>> from cubesat_thermal.thermal import periodic_temperature
>>> from cubesat_thermal.fourier import fourier_coefficients, linear_response
>>> load = orbit_heat_load(libertad2(), 7110e3, beta=0.0)
>>> series = fourier_coefficients(load, n_modes=2)          # Q0, a_1, a_2 (Eq 34)
>>> round(series.q0, 3), np.round(series.cosine, 3).tolist()
(15.916, [17.313, 2.545])
>>> periodic = periodic_temperature(libertad2(), 7110e3, beta=0.0)
>>> response = linear_response(series, t0=periodic.t0, time_constant=periodic.time_constant,
...                            mean_motion=2 * np.pi / periodic.period)
>>> np.round(response.cosine_amplitudes, 2).tolist()        # 𝒜_1, 𝒜_2 (Eq 38), K
[17.34, 1.3]
>>> np.round(np.degrees(response.phases), 1).tolist()       # ψ_1, ψ_2 (Eq 39)
[76.4, 83.1]

The linearisation. With T*(t) = T(t) − T0 and Q*(t) = Q_tot(t) − Q0, Eq 30 linearised
about T0 is Eq 31 (the paper's "to solve Eq. 30" means this Eq 31):
dT*/dt = −T*/τ + Q*(t)/C, τ = C/(4 A_eff σ T0³) (Eq 32). Its periodic solution is the
sum of the responses to each Fourier mode of Q* (Eqs 35–37). The paper expands Q* in
cosines alone (Eq 33), which suffices whenever Q* is even in ν: for Libertad 2 at every
β, because its front and rear faces are alike and the plane through the orbit normal
and the noon point is a mirror plane of the whole configuration. For a spacecraft
without that symmetry (a darker rear face, say) the sine terms b_n do not vanish, so
they are kept, and a mode a_n cos nωt + b_n sin nωt answers with

    p_n(t) = 𝒜_n cos(nωt − ψ_n) + ℬ_n sin(nωt − ψ_n),
    𝒜_n = a_n τ / (C √(1 + (nωτ)²)),  ℬ_n = b_n τ / (C √(1 + (nωτ)²)),  ψ_n = atan(nωτ),

which is Eq 37 with amplitude √(𝒜_n² + ℬ_n²) and the extra phase atan2(b_n, a_n) of
the mode's sine part. (Errata: in the caption of Fig 9b the second mode's phase is ψ₂,
not ψ₁.)
"""

from dataclasses import dataclass

import numpy as np

from . import constants as k
from ._validation import real_array, scalar
from .constants import TWO_PI

__all__ = ["QUADRATURE_NODES", "QUADRATURE_PANELS", "FourierSeries", "LinearResponse", "fourier_coefficients",
           "jensen_gap", "linear_response", "trigonometric_interpolant", "trigonometric_series"]

#: Gauss–Legendre nodes per panel, and the least number of panels per orbit, of the
#: quadrature used when the load is given as a callable.
QUADRATURE_NODES = 16
QUADRATURE_PANELS = 96
_X, _W = np.polynomial.legendre.leggauss(QUADRATURE_NODES)


def _check_modes(n_modes):
    ok = isinstance(n_modes, (int, np.integer)) and not isinstance(n_modes, bool) and n_modes >= 1
    if not ok:
        raise ValueError(f"n_modes must be an integer >= 1, got {n_modes!r}")
    return int(n_modes)


@dataclass(frozen=True)
class FourierSeries:
    """Q_tot(ν) ≈ Q0 + Σ_n (a_n cos nν + b_n sin nν), n = 1 … n_modes (Eqs 29, 33, 34),
    with ν = ωt the true anomaly. ``q0``, ``cosine`` (a_n) and ``sine`` (b_n) in W."""

    q0: float
    cosine: np.ndarray
    sine: np.ndarray

    @property
    def n_modes(self):
        return len(self.cosine)

    @property
    def modes(self):
        """n = 1 … n_modes."""
        return np.arange(1, self.n_modes + 1)

    def evaluate(self, true_anomaly, n_modes=None):
        """The partial sum Q_m(ν) = Q0 + Σ_{n ≤ m} (a_n cos nν + b_n sin nν), W, with
        m = ``n_modes`` (all by default); e.g. m = 2 is the paper's Q_2 of Fig 9a."""
        m = self.n_modes if n_modes is None else min(_check_modes(n_modes), self.n_modes)
        nu = real_array("true_anomaly", true_anomaly)
        phase = nu[..., None] * np.arange(1, m + 1)
        return self.q0 + np.cos(phase) @ self.cosine[:m] + np.sin(phase) @ self.sine[:m]


def fourier_coefficients(total_load, n_modes, *, breakpoints=None):
    """Q0, a_n and b_n (n = 1 … ``n_modes``) of the total heat load over one orbit, W:
    Q0 = (1/2π) ∫ Q dν (Eq 29), a_n = (1/π) ∫ Q cos nν dν (Eq 34), b_n = (1/π) ∫ Q sin nν
    dν (its sine companion, zero when Q is even in ν, as for Libertad 2 at any β), over ν = ωt ∈ [0, 2π].

    ``total_load`` is either

    * a 1-D array of M samples Q(2πj/M), j = 0 … M−1, uniform over one period starting
      at ν = 0 (endpoint excluded): the coefficients are those of the trigonometric
      interpolant (discrete Fourier transform), exact for any trigonometric polynomial
      of degree below M/2; needs M > 2 n_modes. Uniform samples of a load that jumps
      (the eclipse) carry O(1/M) errors; or
    * a callable Q(ν) (W, vectorised over ν in rad), such as an
      :class:`~cubesat_thermal.orbit_load.OrbitHeatLoad`: the integrals are done by
      Gauss–Legendre quadrature (16 nodes a panel, at least 96 panels an orbit and 4 per
      mode) on the pieces between ``breakpoints`` (rad; by default the callable's own
      ``breakpoints`` attribute, where Q or its slope jumps), so jumps cost no accuracy.

    Returns a :class:`FourierSeries`.
    """
    n_modes = _check_modes(n_modes)
    modes = np.arange(1, n_modes + 1)
    if callable(total_load):
        if breakpoints is None:
            breakpoints = getattr(total_load, "breakpoints", None)
        points = np.array([0.0, TWO_PI]) if breakpoints is None else real_array("breakpoints", breakpoints)
        points = np.unique(np.concatenate([np.mod(points[(points > 0) & (points < TWO_PI)], TWO_PI), [0.0, TWO_PI]]))
        panels = max(QUADRATURE_PANELS, 4 * n_modes)
        lengths = np.diff(points)
        counts = np.maximum(1, np.ceil(lengths / (TWO_PI / panels)).astype(int))
        edges = np.concatenate([np.linspace(a, b, c + 1)[:-1] for a, b, c in zip(points[:-1], points[1:], counts)]
                               + [[TWO_PI]])
        width = np.diff(edges)[:, None]
        nu = (edges[:-1, None] + 0.5 * width * (_X + 1.0)).ravel()
        weight = (0.5 * width * _W).ravel()
        values = real_array("total_load(true_anomaly)", total_load(nu))
        if values.shape != nu.shape:
            raise ValueError(f"total_load must return one value per true anomaly, got shape {values.shape}")
        phase = nu[:, None] * modes
        q0 = float(weight @ values) / TWO_PI
        cosine = (weight * values) @ np.cos(phase) / np.pi
        sine = (weight * values) @ np.sin(phase) / np.pi
        return FourierSeries(q0, cosine, sine)
    samples = real_array("total_load", total_load)
    if samples.ndim != 1:
        raise ValueError(f"total_load must be a 1-D array of samples or a callable, got shape {samples.shape}")
    if samples.size <= 2 * n_modes:
        raise ValueError(f"total_load must have more than 2 n_modes = {2 * n_modes} samples for "
                         f"n_modes = {n_modes}, got {samples.size}")
    cosine, sine = trigonometric_interpolant(samples)
    return FourierSeries(float(cosine[0]), cosine[1:n_modes + 1], sine[1:n_modes + 1])


def trigonometric_series(nu, cosine, sine):
    """Σ_k (``cosine[k]`` cos kν + ``sine[k]`` sin kν), k = 0 … K, at the anomalies ``nu``
    (rad, any shape), by Horner's scheme in e^{iν}: what cos(kν) @ cosine + sin(kν) @ sine
    gives (to rounding, |e^{iν}| = 1), without a cosine and a sine per term and anomaly.
    The evaluator of the series :func:`trigonometric_interpolant` gives.

    >>> import numpy as np
    >>> round(float(trigonometric_series(np.pi / 3, [1.0, 2.0], [0.0, 4.0])), 12)   # 1 + 2 cos + 4 sin
    5.464101615138
    """
    z = np.exp(1j * np.asarray(nu, dtype=float))
    terms = np.asarray(cosine, dtype=float) - 1j * np.asarray(sine, dtype=float)
    total = np.full(z.shape, terms[-1])
    for term in terms[-2::-1]:
        total = total * z + term
    return total.real


def trigonometric_interpolant(samples):
    """The coefficients of the trigonometric interpolant of n uniform samples of a
    periodic function, f(ν_j) at ν_j = 2πj/n along the first axis: c_k of cos kν and
    s_k of sin kν for k = 0 … n // 2 (c_0 the mean, s_0 = 0), each of shape
    (n // 2 + 1,) + the samples' other axes. For odd n the interpolant is exact at the
    samples (there is no Nyquist term)."""
    spectrum = np.fft.rfft(samples, axis=0) / len(samples)
    cosine = 2.0 * spectrum.real
    cosine[0] *= 0.5
    sine = -2.0 * spectrum.imag
    sine[0] = 0.0
    return cosine, sine


@dataclass(frozen=True)
class LinearResponse:
    """The periodic solution of the linearised Eq 31, mode by mode (Eqs 35–39).

    ``modes`` n = 1 … N; ``cosine_amplitudes`` 𝒜_n (Eq 38, K, signed like a_n),
    ``sine_amplitudes`` ℬ_n (K, from b_n), ``amplitudes`` √(𝒜_n² + ℬ_n²) (K),
    ``phases`` ψ_n = atan(nωτ) (Eq 39, rad), ``load_phases`` atan2(b_n, a_n) (rad, the
    phase of the sine part; 0 or π at β = 0); ``time`` (s); ``partial_sums`` (N + 1,
    len(time)): row m is T_m(t) = T0 + Σ_{n ≤ m} p_n(t) (Eqs 35–37, K), so row 2 is the
    paper's three-mode T_2 of Fig 9b and row 0 is T0.
    """

    t0: float
    modes: np.ndarray
    cosine_amplitudes: np.ndarray
    sine_amplitudes: np.ndarray
    phases: np.ndarray
    time: np.ndarray
    partial_sums: np.ndarray

    @property
    def amplitudes(self):
        return np.hypot(self.cosine_amplitudes, self.sine_amplitudes)

    @property
    def load_phases(self):
        return np.arctan2(self.sine_amplitudes, self.cosine_amplitudes)

    def partial_sum(self, n_modes):
        """T_m(t) on ``time`` for m = ``n_modes`` (0 … N), K."""
        if not (isinstance(n_modes, (int, np.integer)) and not isinstance(n_modes, bool)
                and 0 <= n_modes <= len(self.modes)):
            raise ValueError(f"n_modes must be an integer in [0, {len(self.modes)}], got {n_modes!r}")
        return self.partial_sums[int(n_modes)]


def linear_response(coefficients, *, t0, time_constant, mean_motion, heat_capacity=k.HEAT_CAPACITY, time=None):
    """The linear temperature response T_m(t) = T0 + Σ_{n ≤ m} p_n(t) (Eqs 35–39), K.

    ``coefficients`` a :class:`FourierSeries` of Q_tot (W); ``t0`` T0 (Eq 28, K);
    ``time_constant`` τ (Eq 32, s); ``mean_motion`` ω (Eq 9, rad/s); ``heat_capacity``
    C (J/K); ``time`` (s, 1-D; by default 361 points over one period 0 … 2π/ω). Each
    mode a_n cos nωt + b_n sin nωt of Q* answers with
    p_n = 𝒜_n cos(nωt − ψ_n) + ℬ_n sin(nωt − ψ_n), 𝒜_n = a_n τ/(C √(1 + (nωτ)²)) (Eq 38),
    ℬ_n likewise from b_n, ψ_n = atan(nωτ) (Eq 39). Returns a :class:`LinearResponse`
    with every partial sum m = 0 … N.
    """
    if not isinstance(coefficients, FourierSeries):
        raise ValueError(f"coefficients must be a FourierSeries (see fourier_coefficients), "
                         f"got {type(coefficients).__name__}")
    t0 = scalar("t0", t0, 0.0, np.inf, low_open=True, unit="K")
    tau = scalar("time_constant", time_constant, 0.0, np.inf, low_open=True, unit="s")
    omega = scalar("mean_motion", mean_motion, 0.0, np.inf, low_open=True, unit="rad/s")
    heat_capacity = scalar("heat_capacity", heat_capacity, 0.0, np.inf, low_open=True, unit="J/K")
    if time is None:
        time = np.linspace(0.0, TWO_PI / omega, 361)
    time = real_array("time", time)
    if time.ndim != 1:
        raise ValueError(f"time must be a 1-D array of times in s, got shape {time.shape}")
    n = coefficients.modes
    gain = tau / (heat_capacity * np.sqrt(1.0 + (n * omega * tau) ** 2))
    cos_amp, sin_amp = coefficients.cosine * gain, coefficients.sine * gain
    psi = np.arctan(n * omega * tau)
    phase = n[:, None] * omega * time[None, :] - psi[:, None]                         # (N, len(time))
    modes = cos_amp[:, None] * np.cos(phase) + sin_amp[:, None] * np.sin(phase)
    partial = t0 + np.concatenate([np.zeros((1, len(time))), np.cumsum(modes, axis=0)])
    return LinearResponse(t0=t0, modes=n, cosine_amplitudes=cos_amp, sine_amplitudes=sin_amp, phases=psi,
                          time=time, partial_sums=partial)


def jensen_gap(time, temperature, t0):
    """δ = T̄ − T0 (Eq 40), K, with T̄ = (1/P) ∫₀^P T dt by the trapezoid rule over
    samples ``temperature`` (K) at ``time`` (s) spanning one period, first to last
    (any spacing). Integrating T*(t) = T(t) − T0 over a period (errata: the paper's
    Eq 40 paragraph writes T(t) for T*) gives δ; Jensen's inequality with T0⁴ = mean of
    T⁴ (Eq 27) makes δ < 0 for any non-constant T. Exact collocation quadrature:
    :attr:`~cubesat_thermal.thermal.PeriodicTemperature.jensen_gap`.
    """
    time = real_array("time", time)
    temperature = real_array("temperature", temperature)
    t0 = scalar("t0", t0, 0.0, np.inf, low_open=True, unit="K")
    if time.ndim != 1 or temperature.shape != time.shape or time.size < 2 or not np.all(np.diff(time) > 0):
        raise ValueError("time must be a 1-D increasing array spanning one period and temperature the same shape, "
                         f"got shapes {time.shape} and {temperature.shape}")
    return float(np.trapezoid(temperature, time) / (time[-1] - time[0]) - t0)
