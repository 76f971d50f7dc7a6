"""Two nodes: an outer shell and the components inside it, coupled through insulation.
The model the paper's closing sections call for to judge a multilayer insulation
blanket (MLI), beyond its single node (Karam 1998; Gilmore 2002).

>>> import cubesat_thermal as ct
>>> from cubesat_thermal.two_node import two_node_periodic
>>> mli = two_node_periodic(ct.libertad2(), 7110e3, 0.0, shell_heat_capacity=460.8,
...                         component_heat_capacity=460.8, conductance=0.02, radiative_coupling=0.003)
>>> round(mli.shell_t_max - mli.shell_t_min, 1), round(mli.component_t_max - mli.component_t_min, 2)
(65.0, 4.27)

The model. Node s, the *shell*, is every external surface: it absorbs all of Q_tot(t)
(Eq 3, the loads of the single node, unchanged), radiates σ A_eff T_s⁴ to space (Eq 2)
and has heat capacity C_s. Node c, the *components* (electronics, battery, camera),
sees only the shell, through a conductance G (W/K: standoffs, brackets, harness) and an
internal radiative exchange σ A_r ε_r (T_s⁴ − T_c⁴), with heat capacity C_c:

    C_s dT_s/dt = Q_tot(t) − σ A_eff T_s⁴ − G (T_s − T_c) − σ A_r ε_r (T_s⁴ − T_c⁴)
    C_c dT_c/dt =                          G (T_s − T_c) + σ A_r ε_r (T_s⁴ − T_c⁴) + P(t)

P(t) is the power dissipated by the components (``internal_power``,
:mod:`~cubesat_thermal.power`; 0 by default, as in the paper): for a constant P at
steady state G (T_c − T_s) + σ A_r ε_r (T_c⁴ − T_s⁴) = P, so with conduction alone the
components sit P/G above the shell. On a body with cells a number (or a schedule) is
the components' load L: it goes into the components, and the rest of the harvest,
(1 − L̄/H) P_e(t), is dissipated at the cells and stays on the shell (added to Q_tot),
so the whole harvest H comes back as heat; ``"harvested"`` and ``"harvested_mean"``
put all of it into the components.

``radiative_coupling`` is the product A_r ε_r, m²: A_r the area the two exchange
through (the inner walls, about 0.14 m² for a 3U box) and ε_r an effective emittance
(for two large grey parallel surfaces 1/(1/ε₁ + 1/ε₂ − 1); for a blanket between them,
its effective emittance ε*, of order 0.01 to 0.05 for the small, seamed blankets a
CubeSat can carry). A blanket means a small G and a small A_r ε_r; bolting the boards
to the walls means a large G.

Three facts follow from the equations, without solving them:

* adding them, C_s dT_s/dt + C_c dT_c/dt = Q_tot + P − σ A_eff T_s⁴; over a period of
  the periodic state the left side integrates to zero, so the shell's mean of T_s⁴ is
  (Q0 + P̄)/(σ A_eff): the shell's T0 is the single node's T0 (Eq 28), whatever the
  coupling;
* over a period the components' equation integrates to zero, so the mean of
  G (T_s − T_c) + σ A_r ε_r (T_s⁴ − T_c⁴) is −P̄: with conduction alone and no
  dissipation, T̄_c = T̄_s, and T̄_c = T̄_s + P̄/G with it;
* as G → ∞ the two temperatures merge and obey Eq 1 with C = C_s + C_c.

The solve. The periodic state is found directly, as
:func:`~cubesat_thermal.thermal.periodic_temperature` finds the single node's:
periodic collocation on the same steps, which never straddle a breakpoint of Q_tot,
with the same loads (:func:`~cubesat_thermal.orbit_load.orbit_heat_load`), solved by
Newton's method from T_s ≡ T_c ≡ T0, or from an earlier periodic state
(:func:`warm_periodic`, ``TwoNodeYear.extremes(..., initial=...)``: a warm start, the
same state to Newton's tolerance in fewer iterations, as an explorer moving a slider
uses it). One thing changes, the collocation rule. A strong coupling makes the system
stiff: the shell and the components pull together on the time scale
C_s C_c / (G (C_s + C_c)), a fraction of a second for G = 1000 W/K, against steps of
46 s. The single node's Hermite–Simpson rule (Lobatto IIIA) is A-stable but not L-stable: its
amplification of such a mode tends to +1, so after each jump of Q_tot the
shell–component difference decays over many steps instead of at once, and the slopes
of the interpolating cubics ring (0.08 K between nodes at G = 1000 W/K). Here each
step is a three-stage Radau IIA collocation instead (order 5, L-stable and stiffly
accurate: a stiff mode is damped within the step), the same family of direct periodic
methods. Each Newton correction reduces, step by step, to a periodic affine recurrence
δ_{k+1} = A_k δ_k + b_k, δ_N = δ_0, in 2-vectors, solved with a prefix scan of the
affine maps (log₂ N rounds of batched 2 × 2 products, no Python loop over steps), and
everything is vectorised over β. The steps are refined only for the shell's own
radiative time constant, as the single node's are.
"""

from dataclasses import dataclass, field

import numpy as np

from . import constants as k
from ._validation import scalar
from .collocation import (
    PERIODIC_STEPS,
    check_steps,
    cubic_extremes,
    hermite_extremes,
    hermite_simpson,
    locate_step,
    refined_steps,
    step_grid,
)
from .constants import TWO_PI
from .environment import PAPER, valid_environment
from .network import (
    CUBIC,
    RADAU_NODES,
    coupling_matrices,
    cubic_coefficients,
    radau_collocation,
    radau_mean,
    shell_and_components,
)
from .orbit import CircularOrbit, check_betas, check_radius, check_single_beta
from .orbit_load import ALBEDO_SAMPLES, OrbitHeatLoad, load_geometry
from .power import (
    HARVESTED,
    HARVESTED_MEAN,
    check_internal_power,
    combined_load,
    has_cells,
    power_at,
    power_mean,
    scaled_load,
    shunt_fraction,
)
from .seasons import (
    YearlyExtremes,
    beta_angle,
    beta_grid,
    bracketing_grid,
    check_days,
    check_grid_step,
    sweep_at_beta,
)
from .spacecraft import Spacecraft, check_spacecraft
from .thermal import TemperatureExtremes, equilibrium_temperature, linear_time_constant

__all__ = ["TwoNodeTemperature", "TwoNodeExtremes", "TwoNodeYear", "TwoNodeYearlyExtremes", "two_node_periodic",
           "two_node_extremes_vs_beta", "two_node_year", "two_node_yearly_extremes", "shell_area", "warm_periodic"]


def shell_area(spacecraft):
    """Total area of the faces, m² (0.14 m² for Libertad 2): the inner wall area A_r a
    blanket lining them would cover."""
    return float(np.sum(spacecraft.areas))


# ------------------------------------------------------------------------ checks

def _check_parameters(shell_heat_capacity, component_heat_capacity, conductance, radiative_coupling):
    c_s = scalar("shell_heat_capacity", shell_heat_capacity, 0.0, np.inf, low_open=True, high_open=True, unit="J/K")
    c_c = scalar("component_heat_capacity", component_heat_capacity, 0.0, np.inf, low_open=True, high_open=True,
                 unit="J/K")
    g = scalar("conductance", conductance, 0.0, np.inf, high_open=True, unit="W/K")
    r = scalar("radiative_coupling", radiative_coupling, 0.0, np.inf, high_open=True, unit="m² (A_r ε_r)")
    if g == 0.0 and r == 0.0:
        raise ValueError("conductance and radiative_coupling cannot both be zero: the components would be cut off "
                         "from the shell, and their temperature would be any constant")
    return c_s, c_c, g, r


def _check_loads(loads, spacecraft, radius, betas, name):
    try:
        loads = tuple(loads)
    except TypeError:
        raise ValueError(f"{name} must hold one OrbitHeatLoad (orbit_load.orbit_heat_load) per beta, "
                         f"got {type(loads).__name__}") from None
    if len(loads) != len(betas) or not all(isinstance(load, OrbitHeatLoad) for load in loads):
        raise ValueError(f"{name} must hold one OrbitHeatLoad (orbit_load.orbit_heat_load) per beta, "
                         f"{len(betas)} in all")
    for load, beta in zip(loads, betas):
        if (not np.isclose(load.radius, radius, rtol=1e-12) or not np.isclose(load.beta, beta, rtol=0, atol=1e-12)
                or not np.isclose(load.effective_area, spacecraft.a_eff, rtol=1e-12)):
            raise ValueError(f"{name} must be the loads of this spacecraft at this radius and beta "
                             f"(got radius {load.radius:g} m, beta {load.beta:g} rad)")
    return loads


# ------------------------------------------------------------------ the collocation
# The shell and the components are a network of two nodes (network.shell_and_components):
# the collocation is the network's Radau IIA (network.radau_collocation), here on the
# stage arrays of many β at once.

def _stage_arrays(loads, steps, powers=None):
    """Q_tot at the three Radau nodes of every step (the last, the step's end, is
    one-sided: each step uses its own piece's solar coefficients), for each load; the
    step starts and widths (rad); and the internal power P at the same nodes, W, from
    ``powers`` (one per load: a number, an OrbitHeatLoad on the load's breakpoints,
    evaluated one-sided as the load is, or a callable of ν; None: all zero)."""
    start, width, q, p = [], [], [], []
    powers = [0.0] * len(loads) if powers is None else powers
    for load, power in zip(loads, powers):
        s, w, piece = step_grid(load.breakpoints, steps)
        nu = s[:, None] + w[:, None] * RADAU_NODES                      # (n, 3)
        q.append(load(nu, piece[:, None]))
        p.append(power_at(power, nu, piece[:, None]))
        start.append(s)
        width.append(w)
    return np.array(start), np.array(width), np.array(q), np.array(p)


def _cubic_extremes(coefficients):
    """min and max over the period of the piecewise collocation cubics (coefficients
    (..., N, 4, 2)), (..., 2) each, by :func:`~cubesat_thermal.collocation.cubic_extremes`."""
    return cubic_extremes(np.moveaxis(coefficients, -1, -3))


def _points(coefficients):
    """The step-start temperatures (..., n, 2) and the stages (..., n, 3, 2) of the
    collocation cubics ``coefficients`` (..., n, 4, 2): the cubics at s = 0, c1, c2, 1
    (the inverse of :func:`~cubesat_thermal.network.cubic_coefficients`)."""
    points = _VANDER @ coefficients
    return points[..., 0, :], points[..., 1:, :]


#: The cubic's powers s^m at s = 0 and the Radau nodes: points = _VANDER @ coefficients.
_VANDER = np.linalg.inv(CUBIC)


def _warm_start(initial, name, kinds):
    """The collocation cubics (..., n, 4, 2) of ``initial`` (None, one of ``kinds``, an
    earlier result to start Newton's method from, or such cubics themselves, K), checked."""
    if initial is None:
        return None
    if isinstance(initial, kinds):
        return initial.coefficients
    cubics = np.asarray(initial, dtype=float) if isinstance(initial, np.ndarray) else None
    if (cubics is None or cubics.ndim < 3 or cubics.shape[-2:] != (4, 2) or not np.all(np.isfinite(cubics))
            or not np.all(cubics[..., 0, :] > 0.0)):
        raise ValueError(f"{name} must be None, an earlier {' or '.join(c.__name__ for c in kinds)} to start from, "
                         "or its collocation cubics (an array (..., n, 4, 2) of finite values, step-start "
                         f"temperatures > 0 K), got {type(initial).__name__}"
                         + (f" of shape {cubics.shape}" if cubics is not None else ""))
    return cubics


def _solve(loads, effective_area, parameters, steps, powers=None, stage_cache=None, initial=None):
    """Collocate every load (one per β) at once, with the components dissipating
    ``powers`` (see :func:`_stage_arrays`); ``stage_cache`` (a dict, or None) keeps the
    stage arrays of these loads and powers per step count, which do not depend on the
    parameters; ``initial`` (None, or the collocation cubics (B, n, 4, 2) of an earlier
    solve) the warm start of Newton's method, used when its steps are these (else the
    solve starts from T0). Returns the step starts and lengths (B, n)
    rad and s, the step-start temperatures (B, n, 2), the stages (B, n, 3, 2), Q0 (B,),
    T0 (B,) and the orbit-mean internal power (B,), W."""
    c_s, c_c, g, r = parameters
    sa = k.STEFAN_BOLTZMANN * effective_area
    sr = k.STEFAN_BOLTZMANN * r
    q0 = np.array([load.mean for load in loads])
    p0 = np.array([power_mean(power) for power in powers]) if powers is not None else np.zeros_like(q0)
    t0 = equilibrium_temperature(q0 + p0, effective_area)
    orbit = CircularOrbit(loads[0].radius)
    omega, period = orbit.mean_motion, orbit.period
    # At least 8 steps per radiative time constant of the shell alone, C_s/(4σ(A_eff + A_r ε_r)T0³).
    tau = c_s / (4.0 * (sa + sr) * np.min(t0) ** 3)
    steps = refined_steps(steps, period, tau, f"radius {orbit.radius:g} m and shell_heat_capacity {c_s:g} J/K")
    if stage_cache is None:
        start, width, q, p = _stage_arrays(loads, steps, powers)
    else:
        if steps not in stage_cache:
            stage_cache[steps] = _stage_arrays(loads, steps, powers)
        start, width, q, p = stage_cache[steps]
    h = width / omega
    capacity, lap_g, lap_r = coupling_matrices(shell_and_components(*parameters))
    start_from = None if initial is None or np.shape(initial)[:-2] != h.shape else _points(initial)
    x, stages = radau_collocation(h, np.stack([q, p], axis=-1), capacity, np.array([sa, 0.0]), lap_g, lap_r, t0,
                                  start=start_from)
    if powers is not None:                   # the mean the collocation integrates
        p0 = radau_mean(h, p, period)
        t0 = equilibrium_temperature(q0 + p0, effective_area)
    return start, width, h, x, stages, q0, t0, p0


def _internal_powers(internal_power, geometries, spacecraft, allow_callable):
    """The per-β internal powers for :func:`_solve` (None if zero), from a checked
    ``internal_power`` and the :class:`LoadGeometry` of each β."""
    power = check_internal_power(internal_power, n_betas=None if allow_callable else len(geometries),
                                 allow_callable=allow_callable)
    if power.kind == "constant":
        values = np.broadcast_to(power.value, (len(geometries),))
        return None if not np.any(values) else [float(v) for v in values]
    if power.kind == "callable":
        return [power.value] * len(geometries)
    harvested = [g.harvested(spacecraft) for g in geometries]
    return harvested if power.kind == HARVESTED else [h.mean for h in harvested]


def _split_load(internal_power, geometries, loads, spacecraft, n_betas=None, allow_callable=False):
    """The shell's loads with their share of a components' load L on a body with cells:
    the rest of the harvest, (1 − L̄/H) P_e(ν), dissipated at the cells on the shell
    (:mod:`~cubesat_thermal.power`); ``loads`` unchanged for a body without cells, for
    no load, and for ``"harvested"`` and ``"harvested_mean"`` (the whole harvest in the
    components). A ValueError naming L and H where L̄ > H."""
    power = check_internal_power(internal_power, n_betas=n_betas, allow_callable=allow_callable)
    if power.kind in (HARVESTED, HARVESTED_MEAN) or power.is_zero or not has_cells(spacecraft):
        return list(loads)
    means = (np.broadcast_to(power.value, (len(geometries),)) if power.kind == "constant"
             else [power_mean(power.value)] * len(geometries))
    out = []
    for load, geometry, mean in zip(loads, geometries, means):
        harvested = geometry.harvested(spacecraft)
        fraction = float(shunt_fraction(float(mean), harvested.mean, f" at beta = {np.degrees(geometry.beta):.4g}°"))
        out.append(combined_load(load, scaled_load(harvested, fraction)))
    return out


# ------------------------------------------------------------------ one orbit

@dataclass(frozen=True)
class TwoNodeTemperature:
    """The periodic state of the two-node model over one orbit.

    ``true_anomaly`` (rad) and ``time`` (s) run from 0 to 2π and P inclusive on steps
    that never straddle a breakpoint; ``shell_temperature`` and
    ``component_temperature`` K at those times (the last repeats the first). Extremes
    ``shell_t_min`` … ``component_t_max`` K (between nodes too, from the collocation
    cubics); time averages ``shell_mean`` and ``component_mean`` K; ``t0`` K, the single
    node's mean temperature (Eq 28), which is also the shell's (mean of T_s⁴)^(1/4);
    ``q0`` W (Eq 29; with a components' load on a body with cells it includes the rest
    of the harvest, dissipated on the shell); ``mean_emitted`` W, the period mean of σ A_eff T_s⁴ (equal to
    ``q0 + internal_power`` in the periodic state); ``internal_power`` W, the orbit
    mean of the power the components dissipate. The parameters are kept: ``shell_heat_capacity``,
    ``component_heat_capacity`` J/K, ``conductance`` W/K, ``radiative_coupling`` m².
    """

    beta: float
    period: float
    true_anomaly: np.ndarray
    time: np.ndarray
    shell_temperature: np.ndarray
    component_temperature: np.ndarray
    shell_t_min: float
    shell_t_max: float
    component_t_min: float
    component_t_max: float
    shell_mean: float
    component_mean: float
    t0: float
    q0: float
    mean_emitted: float
    shell_heat_capacity: float
    component_heat_capacity: float
    conductance: float
    radiative_coupling: float
    coefficients: np.ndarray = field(repr=False)   # (n, 4, 2): each step's collocation cubic, K
    internal_power: float = 0.0

    @property
    def shell_swing(self):
        """T_max − T_min of the shell, K."""
        return self.shell_t_max - self.shell_t_min

    @property
    def component_swing(self):
        """T_max − T_min of the components, K."""
        return self.component_t_max - self.component_t_min

    def temperature_at(self, time):
        """(T_s, T_c) at times t (s, taken modulo the period), K, by the collocation
        cubics: an array of shape ``np.shape(time) + (2,)``."""
        step, s = locate_step(self.time, np.mod(np.asarray(time, dtype=float), self.period))
        c = self.coefficients[step]                                          # (..., 4, 2)
        s = s[..., None]
        return c[..., 0, :] + s * (c[..., 1, :] + s * (c[..., 2, :] + s * c[..., 3, :]))


def _check_common(spacecraft, radius, parameters, environment, steps):
    check_spacecraft(spacecraft)
    radius = check_radius(radius)
    parameters = _check_parameters(*parameters)
    environment = valid_environment(environment)
    return radius, parameters, environment, check_steps(steps)


def two_node_periodic(spacecraft, radius, beta, shell_heat_capacity, component_heat_capacity, conductance,
                      radiative_coupling, *, steps=PERIODIC_STEPS, environment=PAPER, heat_load=None,
                      internal_power=0.0, attitude="nadir"):
    """The periodic temperatures of the shell and of the components over one orbit.

    ``spacecraft`` a :class:`~cubesat_thermal.spacecraft.Spacecraft` (its faces make the
    shell); ``radius`` the orbit radius, m; ``beta`` rad in [−π/2, π/2];
    ``shell_heat_capacity`` C_s and ``component_heat_capacity`` C_c, J/K (> 0);
    ``conductance`` G, W/K (≥ 0); ``radiative_coupling`` A_r ε_r, m² (≥ 0; not both
    zero with G); ``steps`` collocation steps per orbit (more if the shell's own time
    constant needs them); ``environment`` an
    :class:`~cubesat_thermal.environment.Environment` (default the paper's);
    ``internal_power`` P, W, dissipated in the components: a number ≥ 0,
    ``"harvested"``, ``"harvested_mean"`` or a callable P(ν)
    (:mod:`~cubesat_thermal.power`; on a body with cells a number or a callable is the
    load L, and the rest of the harvest stays on the shell); ``attitude`` "nadir" (the paper's, default), "sun"
    or "tumbling" (:mod:`~cubesat_thermal.attitude`). ``heat_load`` may pass the
    :func:`~cubesat_thermal.orbit_load.orbit_heat_load` of this spacecraft, radius and β
    (and environment and attitude) to reuse (the explorer does; it is checked against
    them). Returns a
    :class:`TwoNodeTemperature` (K, s, W). With G → ∞ both temperatures tend to
    :func:`~cubesat_thermal.thermal.periodic_temperature` with C = C_s + C_c.
    """
    return warm_periodic(spacecraft, radius, beta, shell_heat_capacity, component_heat_capacity, conductance,
                         radiative_coupling, steps=steps, environment=environment, heat_load=heat_load,
                         internal_power=internal_power, attitude=attitude)


def warm_periodic(spacecraft, radius, beta, shell_heat_capacity, component_heat_capacity, conductance,
                  radiative_coupling, *, steps=PERIODIC_STEPS, environment=PAPER, heat_load=None,
                  internal_power=0.0, attitude="nadir", initial=None):
    """:func:`two_node_periodic` started from an earlier periodic state: ``initial`` an
    earlier :class:`TwoNodeTemperature` of the same orbit (or collocation cubics of the
    shape of its ``coefficients``, e.g. extrapolated from two earlier ones; None: from
    T0, as :func:`two_node_periodic`). A warm start, as an explorer moving one slider
    uses it: the same periodic state to the solver's tolerance, 1e-9 K, in fewer Newton
    iterations; it is used only when its steps are the ones this solve takes. Other
    arguments and the result as for :func:`two_node_periodic`."""
    radius, parameters, environment, steps = _check_common(
        spacecraft, radius, (shell_heat_capacity, component_heat_capacity, conductance, radiative_coupling),
        environment, steps)
    beta = check_single_beta(beta)
    power = check_internal_power(internal_power, allow_callable=True)
    initial = _warm_start(initial, "initial", (TwoNodeTemperature,))
    geometry = None
    if heat_load is None or power.kind in (HARVESTED, HARVESTED_MEAN) or not power.is_zero:
        geometry = load_geometry(spacecraft, radius, beta, ALBEDO_SAMPLES, environment,
                                 attitude)
    if heat_load is None:
        heat_load = geometry.load(spacecraft)
    (heat_load,) = _check_loads([heat_load], spacecraft, radius, [beta], "heat_load")
    (heat_load,) = _split_load(internal_power, [geometry], [heat_load], spacecraft, allow_callable=True)
    powers = _internal_powers(internal_power, [geometry], spacecraft, allow_callable=True)
    start, width, h, x, stages, q0, t0, p0 = _solve([heat_load], spacecraft.a_eff, parameters, steps, powers,
                                                    initial=None if initial is None else initial[None])
    start, h, x, stages = start[0], h[0], x[0], stages[0]
    omega, period = heat_load.mean_motion, heat_load.period
    coefficients = cubic_coefficients(x, stages)
    lows, highs = _cubic_extremes(coefficients)
    means = radau_mean(h, np.moveaxis(stages, -1, 0), period)
    emitted = k.STEFAN_BOLTZMANN * spacecraft.a_eff * radau_mean(h, stages[..., 0] ** 4, period)
    nu = np.append(start, TWO_PI)
    return TwoNodeTemperature(
        beta=beta, period=period, true_anomaly=nu, time=nu / omega,
        shell_temperature=np.append(x[:, 0], x[0, 0]), component_temperature=np.append(x[:, 1], x[0, 1]),
        shell_t_min=float(lows[0]), shell_t_max=float(highs[0]),
        component_t_min=float(lows[1]), component_t_max=float(highs[1]),
        shell_mean=float(means[0]), component_mean=float(means[1]), t0=float(t0[0]), q0=float(q0[0]),
        mean_emitted=float(emitted), shell_heat_capacity=parameters[0], component_heat_capacity=parameters[1],
        conductance=parameters[2], radiative_coupling=parameters[3], coefficients=coefficients,
        internal_power=float(p0[0]))


# ------------------------------------------------------------- against β, and a year

@dataclass(frozen=True)
class TwoNodeExtremes:
    """The extremes of both nodes against ``beta`` (rad), K, each of shape (n_β,):
    ``shell_t_min``, ``shell_t_max``, ``component_t_min``, ``component_t_max``; and the
    components' time average ``component_mean``; ``coefficients`` (n_β, n, 4, 2) each
    step's collocation cubic, K (a warm start for :meth:`TwoNodeYear.extremes`)."""

    beta: np.ndarray
    shell_t_min: np.ndarray
    shell_t_max: np.ndarray
    component_t_min: np.ndarray
    component_t_max: np.ndarray
    component_mean: np.ndarray
    coefficients: np.ndarray = field(default=None, repr=False, compare=False)


def _sweep(loads, betas, effective_area, parameters, steps, powers=None, stage_cache=None, initial=None):
    _, _, h, x, stages, _, _, _ = _solve(loads, effective_area, parameters, steps, powers, stage_cache, initial)
    period = loads[0].period
    coefficients = cubic_coefficients(x, stages)
    lows, highs = _cubic_extremes(coefficients)                              # (B, 2)
    lows, highs = lows.T, highs.T
    mean = radau_mean(h, stages[..., 1], period)
    return TwoNodeExtremes(beta=np.array(betas, dtype=float), shell_t_min=lows[0], shell_t_max=highs[0],
                           component_t_min=lows[1], component_t_max=highs[1], component_mean=mean,
                           coefficients=coefficients)


def two_node_extremes_vs_beta(spacecraft, radius, betas, shell_heat_capacity, component_heat_capacity, conductance,
                              radiative_coupling, *, steps=PERIODIC_STEPS, environment=PAPER,
                              heat_loads=None, internal_power=0.0, attitude="nadir"):
    """T_min(β) and T_max(β) of the shell and of the components (the two-node Fig 16),
    K, all β solved at once by the collocation of :func:`two_node_periodic`.

    Arguments as for :func:`two_node_periodic`, with ``betas`` rad (a number or 1-D
    array) and ``heat_loads`` optionally one
    :func:`~cubesat_thermal.orbit_load.orbit_heat_load` per β; ``internal_power`` as
    for :func:`two_node_periodic`, or a 1-D array with one value per β (W), not a
    callable. Returns :class:`TwoNodeExtremes`.
    """
    radius, parameters, environment, steps = _check_common(
        spacecraft, radius, (shell_heat_capacity, component_heat_capacity, conductance, radiative_coupling),
        environment, steps)
    betas = check_betas(betas)
    check_internal_power(internal_power, n_betas=len(betas))
    geometries = [load_geometry(spacecraft, radius, float(b), ALBEDO_SAMPLES, environment,
                                attitude) for b in betas]
    if heat_loads is None:
        heat_loads = [g.load(spacecraft) for g in geometries]
    loads = _check_loads(heat_loads, spacecraft, radius, betas, "heat_loads")
    loads = _split_load(internal_power, geometries, loads, spacecraft, n_betas=len(betas))
    powers = _internal_powers(internal_power, geometries, spacecraft, allow_callable=False)
    return _sweep(loads, betas, spacecraft.a_eff, parameters, steps, powers)


@dataclass(frozen=True)
class TwoNodeYearlyExtremes:
    """The two-node extremes over a mission, K, at ``days`` after launch (n_days,), with
    the β(t) (rad) they follow and the β ``sweep`` (a :class:`TwoNodeExtremes`) they were
    read from: ``component_t_min``, ``component_t_max`` (what the electronics feel),
    ``shell_t_min``, ``shell_t_max``."""

    days: np.ndarray
    beta: np.ndarray
    component_t_min: np.ndarray
    component_t_max: np.ndarray
    shell_t_min: np.ndarray
    shell_t_max: np.ndarray
    sweep: TwoNodeExtremes

    @property
    def coefficients(self):
        """The collocation cubics of the sweep, (n_β, n, 4, 2) K (see :class:`TwoNodeExtremes`)."""
        return self.sweep.coefficients


@dataclass(frozen=True)
class TwoNodeYear:
    """A mission prepared for the two-node yearly extremes: β(t) on ``days``, the β grid
    points that bracket the visited |β| (``grid``, rad) and the heat load at each
    (``loads``, OrbitHeatLoads of ``spacecraft``), with the power the components
    dissipate at each (``powers``, None for none; see :func:`two_node_year`). The loads
    depend on the surface optics and the orbit but not on the insulation, so
    :meth:`extremes` can be called for many couplings at the cost of the collocation
    alone (the loads at the collocation nodes are kept after the first call).
    :meth:`single_node_extremes` gives the single node's yearly extremes from the same
    loads."""

    spacecraft: Spacecraft
    radius: float
    days: np.ndarray
    beta: np.ndarray
    grid: np.ndarray
    loads: tuple
    powers: tuple = None
    signed: bool = False
    _stages: dict = field(default_factory=dict, init=False, repr=False, compare=False)
    _single_stages: dict = field(default_factory=dict, init=False, repr=False, compare=False)

    def extremes(self, shell_heat_capacity, component_heat_capacity, conductance, radiative_coupling, *,
                 steps=PERIODIC_STEPS, initial=None):
        """The :class:`TwoNodeYearlyExtremes` for these capacities and couplings: the sweep
        over ``grid`` read at |β(t)| (at β(t) itself when ``signed``: a box whose two
        sides differ) by linear interpolation. ``initial`` may pass an earlier result of
        this year (a :class:`TwoNodeYearlyExtremes`, or collocation cubics of the shape of
        its ``coefficients``) to start Newton's method from, as for
        :func:`two_node_periodic` (the same extremes to the solver's tolerance)."""
        parameters = _check_parameters(shell_heat_capacity, component_heat_capacity, conductance, radiative_coupling)
        initial = _warm_start(initial, "initial", (TwoNodeYearlyExtremes, TwoNodeExtremes))
        sweep = _sweep(self.loads, self.grid, self.spacecraft.a_eff, parameters, check_steps(steps),
                       None if self.powers is None else list(self.powers), self._stages, initial)

        def read(values):
            return sweep_at_beta(self.grid, values, self.beta, self.signed)

        return TwoNodeYearlyExtremes(
            days=self.days, beta=self.beta, component_t_min=read(sweep.component_t_min),
            component_t_max=read(sweep.component_t_max), shell_t_min=read(sweep.shell_t_min),
            shell_t_max=read(sweep.shell_t_max), sweep=sweep)

    def single_node_extremes(self, heat_capacity=k.HEAT_CAPACITY, *, steps=PERIODIC_STEPS):
        """The single node's yearly extremes over this mission, a
        :class:`~cubesat_thermal.seasons.YearlyExtremes` (K): one node of heat capacity
        ``heat_capacity`` (J/K; C_s + C_c to compare with the two nodes) that absorbs the
        shell's loads and dissipates the components' power, collocated as
        :func:`~cubesat_thermal.thermal.periodic_temperature` collocates it
        (Hermite–Simpson, on the steps it takes) at the points of ``grid``, from the loads
        kept here, and read at β(t) as :meth:`extremes` reads. The same extremes as
        :func:`~cubesat_thermal.seasons.yearly_extremes` for the same spacecraft, mission
        and power, to the collocation's Newton tolerance, on the same steps (a heat
        capacity small enough to need more than ``steps`` is refined here for the β of
        ``grid`` alone, and may differ from a sweep of every β by the collocation's
        error, 1e-6 K at 50 J/K); the loads at the collocation
        nodes are kept per step count, so a new heat capacity costs the collocation
        alone. ``sweep`` holds the extremes on ``grid``."""
        heat_capacity = scalar("heat_capacity", heat_capacity, 0.0, np.inf, low_open=True, high_open=True,
                               unit="J/K")
        steps = check_steps(steps)
        powers = [0.0] * len(self.loads) if self.powers is None else list(self.powers)
        area = self.spacecraft.a_eff
        q0 = np.array([load.mean for load in self.loads])
        t0 = equilibrium_temperature(q0 + np.array([power_mean(p) for p in powers]), area)
        period = self.loads[0].period
        tau = linear_time_constant(heat_capacity, area, float(np.min(t0)))
        steps = refined_steps(steps, period, tau, f"radius {self.radius:g} m and heat_capacity {heat_capacity:g} J/K")
        if steps not in self._single_stages:
            h, q = [], []
            for load, power in zip(self.loads, powers):
                start, width, piece = step_grid(load.breakpoints, steps)
                nu = np.stack([start, start + 0.5 * width, np.append(start[1:], TWO_PI)])  # starts, middles, ends
                q.append(load(nu, piece) + power_at(power, nu, piece))
                h.append(width / load.mean_motion)
            self._single_stages[steps] = np.array(h), np.array(q)
        h, q = self._single_stages[steps]
        sigma_area = np.full(len(self.loads), k.STEFAN_BOLTZMANN * area)
        t, _, fs, fe = hermite_simpson(h, q[:, 0], q[:, 1], q[:, 2], sigma_area,
                                       np.full(len(self.loads), heat_capacity), t0)
        t_min, t_max = hermite_extremes(t, fs, fe, h)
        return YearlyExtremes(days=self.days, beta=self.beta,
                              t_min=sweep_at_beta(self.grid, t_min, self.beta, self.signed),
                              t_max=sweep_at_beta(self.grid, t_max, self.beta, self.signed),
                              sweep=TemperatureExtremes(beta=self.grid.copy(), t_min=t_min, t_max=t_max))


def two_node_year(spacecraft, orbit, launch, days, *, beta_step=np.radians(0.5), environment=PAPER,
                  internal_power=0.0, attitude="nadir"):
    """Prepare the two-node yearly extremes of ``spacecraft`` on ``orbit`` (a
    CircularOrbit whose raan is Ω₀ at ``launch``, a UTC datetime) at ``days`` since
    launch: β(t) by :func:`~cubesat_thermal.seasons.beta_angle`, the grid of
    :func:`~cubesat_thermal.seasons.beta_grid` (every ``beta_step`` rad, ξ included)
    cut to the points that bracket the |β(t)| visited, and the heat load at each, in
    ``environment`` (an :class:`~cubesat_thermal.environment.Environment`, held all
    year), with the components dissipating ``internal_power`` (W: a number ≥ 0,
    ``"harvested"`` or ``"harvested_mean"``, at each β; :mod:`~cubesat_thermal.power`),
    in ``attitude`` ("nadir", the paper's, "sun" or "tumbling",
    :mod:`~cubesat_thermal.attitude`). Returns a :class:`TwoNodeYear`; call its
    ``extremes(...)``.

    As for the single node (:func:`~cubesat_thermal.seasons.yearly_extremes`), the
    orbit is taken to be in its periodic state for each day's β, read at |β| when the
    box's left and right faces share their optics (and no side face points at the
    Sun), else at β itself from a grid over [−π/2, π/2]."""
    check_spacecraft(spacecraft)
    if not isinstance(orbit, CircularOrbit):
        raise ValueError(f"orbit must be a CircularOrbit, got {orbit!r}")
    signed = (not np.isclose(spacecraft.face("left").absorptivity, spacecraft.face("right").absorptivity)
              or not np.isclose(spacecraft.face("left").emissivity, spacecraft.face("right").emissivity))
    if not (isinstance(attitude, str) and attitude == "nadir"):
        from .attitude import check_attitude

        signed = signed or not check_attitude(attitude).same_at_opposite_beta()
    environment = valid_environment(environment)
    check_internal_power(internal_power)
    days = check_days(days)
    beta = beta_angle(days, orbit, launch)
    grid = beta_grid(orbit.radius, check_grid_step(beta_step, "beta_step"))
    if signed:
        grid = np.concatenate([-grid[:0:-1], grid])
    grid = bracketing_grid(grid, beta, signed)
    geometries = [load_geometry(spacecraft, orbit.radius, float(b), ALBEDO_SAMPLES,
                                environment, attitude)
                  for b in grid]
    loads = tuple(_split_load(internal_power, geometries, [g.load(spacecraft) for g in geometries], spacecraft))
    powers = _internal_powers(internal_power, geometries, spacecraft, allow_callable=False)
    return TwoNodeYear(spacecraft=spacecraft, radius=orbit.radius, days=days, beta=beta, grid=grid, loads=loads,
                       powers=None if powers is None else tuple(powers), signed=signed)


def two_node_yearly_extremes(spacecraft, orbit, launch, days, shell_heat_capacity, component_heat_capacity,
                             conductance, radiative_coupling, *, beta_step=np.radians(0.5),
                             environment=PAPER, steps=PERIODIC_STEPS, internal_power=0.0, attitude="nadir"):
    """The yearly extremes of the components (and of the shell) in the two-node model,
    K: a β sweep read at |β(t)| (or β(t), see :func:`two_node_year`), as
    :func:`~cubesat_thermal.seasons.yearly_extremes` does for the single node.
    Equivalent to ``two_node_year(...).extremes(...)``; returns
    :class:`TwoNodeYearlyExtremes`."""
    _check_parameters(shell_heat_capacity, component_heat_capacity, conductance, radiative_coupling)
    year = two_node_year(spacecraft, orbit, launch, days, beta_step=beta_step, environment=environment,
                         internal_power=internal_power, attitude=attitude)
    return year.extremes(shell_heat_capacity, component_heat_capacity, conductance, radiative_coupling, steps=steps)
