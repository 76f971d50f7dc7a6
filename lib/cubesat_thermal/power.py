"""The electric power the solar cells harvest, and the internal dissipation it becomes.

>>> import cubesat_thermal as ct
>>> round(ct.orbit_mean_harvested_power(ct.libertad2(), 7110e3, beta=0.0), 3)    # W
2.478

The paper's Eq 7 gives a cell face the effective absorptivity α_c − η: the fraction η of
the sunlight falling on a cell (its efficiency, a fraction of the incident light, not of
the absorbed part) leaves the heat balance as electricity. In orbit that power
does not leave the satellite. It runs the electronics and ends up as heat inside, apart
from what the radio radiates away; over an orbit the battery gives back what it stored
in sunlight. The single-node model of the paper drops it, so its mean temperature is
that of a satellite whose harvested power is thrown overboard.

This module computes the harvested power from the same light whose absorption Eq 7
reduces: on each face the direct solar and albedo factors of
:func:`~cubesat_thermal.fluxes.load_factors`, weighted by the face's
``electric_fraction`` f_c η (:func:`~cubesat_thermal.spacecraft.electric_fraction`)
instead of its α. So the loads with ``cell_efficiency=0`` are exactly the loads plus
the harvested power, and dissipating the harvest the moment it is made gives the
temperature of ``libertad2(cell_efficiency=0)``.

The solvers (:func:`~cubesat_thermal.thermal.periodic_temperature`,
:func:`~cubesat_thermal.thermal.transient_temperature`,
:func:`~cubesat_thermal.thermal.extremes_vs_beta`,
:func:`~cubesat_thermal.seasons.yearly_extremes`,
:func:`~cubesat_thermal.thermal.mean_temperature`,
:func:`~cubesat_thermal.thermal.time_constant` and the two-node functions) take an
``internal_power`` P, W, added to the heat balance (C dT/dt = Q_tot + P − σ A_eff T⁴;
in the two-node model it is dissipated in the components). It is one of:

* 0, the default: the paper's model (α_c − η on the cells, the harvest not returned),
  so every number of the paper holds;
* a number > 0, W: **the components' load L**, and the energy balance closes. The cells
  turn the fraction η of the light falling on them into electricity, and all of it
  becomes heat inside: the load L where the components are, and the rest of the
  harvest, H − L on average, at the cells as it is harvested (a shunt regulator, or an
  array driven off its maximum power point). The heat added is
  (1 − L̄/H) P_e(ν) + L(ν), P_e the harvested power and H its orbit mean, so its mean
  is H for every L ≤ H: in a single node T0 is that of ``cell_efficiency=0`` and of
  ``"harvested_mean"`` whatever the load, and only the time profile (so T_min and
  T_max) changes; in the two-node model L goes into the components and the rest stays
  on the shell. A load above H does not close the power
  budget and is a ValueError naming L and H. A body without cells harvests nothing:
  for it a number is a plain dissipation from a stored source (a primary battery),
  added as it is;
* for the β sweeps (:func:`~cubesat_thermal.thermal.extremes_vs_beta`,
  :func:`~cubesat_thermal.two_node.two_node_extremes_vs_beta`), a 1-D array with one
  load per β, W;
* ``"harvested_mean"`` (:data:`HARVESTED_MEAN`): the orbit mean of the harvested power
  at each β, dissipated at a constant rate (the battery-buffered case);
* ``"harvested"`` (:data:`HARVESTED`): the harvested power dissipated the instant it is
  made (the other limiting case, and for a single node exactly ``cell_efficiency=0``;
  neither it nor the orbit mean bounds T_max from above);
* for the single-orbit solvers (:func:`~cubesat_thermal.thermal.periodic_temperature`,
  :func:`~cubesat_thermal.thermal.transient_temperature`,
  :func:`~cubesat_thermal.two_node.two_node_periodic`), a callable P(ν) of the true
  anomaly (rad, an array) returning W ≥ 0 of the same shape, evaluated at the solver's
  own anomalies: a load schedule L(ν), with the same balance as a number (its mean
  L̄ ≤ H, the rest at the cells). A jump of P is resolved only where the heat load has a breakpoint
  (the ``"harvested"`` option is handled exactly there, one-sided).
"""

import math
from dataclasses import dataclass, replace

import numpy as np

from ._validation import real_array, scalar
from .constants import TWO_PI
from .environment import PAPER, valid_environment
from .fluxes import load_factors
from .orbit import check_betas, check_radius, check_single_beta
from .orbit_load import ALBEDO_SAMPLES, OrbitHeatLoad, load_geometries, load_geometry, sweep_means, sweep_step_loads
from .spacecraft import check_spacecraft

__all__ = ["HARVESTED", "HARVESTED_MEAN", "harvested_power", "orbit_harvested_power", "orbit_mean_harvested_power",
           "internal_power_budget", "InternalPower", "check_internal_power", "evaluate_callable_power",
           "power_at", "power_mean", "has_cells", "shunt_fraction", "power_balance",
           "combined_load", "scaled_load", "power_as_load", "constant_load", "orbit_mean_load_and_power",
           "load_with_internal_power", "sweep_mean_power", "step_internal_power", "collocated_mean_power"]

#: ``internal_power`` option: the harvested power, dissipated the instant it is made.
HARVESTED = "harvested"
#: ``internal_power`` option: the orbit mean of the harvested power, dissipated steadily.
HARVESTED_MEAN = "harvested_mean"


def harvested_power(spacecraft, radius, beta, true_anomaly, environment=PAPER):
    """The electric power P_e(ν) the cells harvest, W, at the true anomalies
    ``true_anomaly`` (rad, a number or 1-D array; result shape (n,)):
    Σ_i f_c,i η [A_i I_s cos⁺ b_i (Eqs 5, 6, zero in eclipse) + A_i γ I_s F̃_iE(ν)
    (Eq 21)], the direct and Earth-reflected sunlight on each cell face times its
    ``electric_fraction`` (the term Eq 7 takes out of α). ``radius`` m, ``beta`` rad,
    ``environment`` an :class:`~cubesat_thermal.environment.Environment`."""
    check_spacecraft(spacecraft)
    factors = load_factors(spacecraft, radius, beta, true_anomaly, environment)
    return (factors.solar + factors.albedo) @ spacecraft.electric_fraction


def orbit_harvested_power(spacecraft, radius, beta, environment=PAPER, albedo_samples=ALBEDO_SAMPLES):
    """The harvested power along one orbit as an
    :class:`~cubesat_thermal.orbit_load.OrbitHeatLoad`, W: callable at any ν (rad),
    ``.mean`` the orbit mean (the direct part in closed form piece by piece), on the
    breakpoints of the heat load (it jumps at eclipse entry and exit)."""
    return load_geometry(spacecraft, radius, beta, albedo_samples,
                         environment).harvested(spacecraft)


def orbit_mean_harvested_power(spacecraft, radius, beta, environment=PAPER):
    """The orbit mean of the harvested power, W: a float for a single ``beta`` (rad),
    an array of shape (n,) for a 1-D array of them. About 2.48 W at β = 0, 3.79 W at
    18.5° and 4.92 W at 38.5° for Libertad 2 in the paper's environment."""
    check_spacecraft(spacecraft)
    radius = check_radius(radius)
    environment = valid_environment(environment)
    if np.ndim(beta) == 0:
        return float(orbit_harvested_power(spacecraft, radius, check_single_beta(beta), environment).mean)
    geometries = load_geometries(spacecraft, radius, check_betas(beta), ALBEDO_SAMPLES, environment)
    electric, dark = _electric_optics([spacecraft])
    return sweep_means(geometries, electric, dark)[0]


def internal_power_budget(spacecraft, radius, beta, environment=PAPER, radio_power=0.0):
    """The orbit-mean power dissipated inside the satellite, W: the orbit-mean harvested
    power (:func:`orbit_mean_harvested_power`) less ``radio_power``, the part the radio
    radiates away (W, ≥ 0, default 0). Over an orbit the battery returns what it
    stores, so everything else ends up as heat. Same shape rule as
    :func:`orbit_mean_harvested_power`; a ValueError if the radio would radiate more
    than is harvested."""
    radio = scalar("radio_power", radio_power, 0.0, math.inf, unit="W")
    harvested = orbit_mean_harvested_power(spacecraft, radius, beta, environment)
    budget = np.asarray(harvested) - radio
    if np.any(budget < 0.0):
        raise ValueError(f"radio_power must not exceed the orbit-mean harvested power "
                         f"({float(np.min(harvested)):.4g} W), got {radio:g} W")
    return float(budget) if np.ndim(budget) == 0 else budget


# ------------------------------------------------------------- internal_power values

@dataclass(frozen=True)
class InternalPower:
    """A checked ``internal_power``: ``kind`` one of "constant", "harvested",
    "harvested_mean", "callable"; ``value`` the constant, W (a float, or an (n_β,)
    array for a sweep), or the callable P(ν)."""

    kind: str
    value: object = 0.0

    @property
    def is_zero(self):
        return self.kind == "constant" and np.all(np.asarray(self.value) == 0.0)


def check_internal_power(internal_power, n_betas=None, allow_callable=False):
    """``internal_power`` (see the module docstring) as an :class:`InternalPower`, or a
    ValueError naming it. ``n_betas``: the number of β of a sweep, for which a 1-D
    array of that length is accepted (None: a single orbit or a year, no arrays);
    ``allow_callable``: whether a callable P(ν) is accepted (single orbits)."""
    if isinstance(internal_power, str):
        if internal_power in (HARVESTED, HARVESTED_MEAN):
            return InternalPower(internal_power)
        raise ValueError(f"internal_power must be a number of W, {HARVESTED!r} or {HARVESTED_MEAN!r}, "
                         f"got {internal_power!r}")
    if callable(internal_power):
        if not allow_callable:
            raise ValueError("internal_power may be a callable P(true_anomaly) only for a single orbit "
                             "(periodic_temperature, transient_temperature, two_node_periodic)")
        return InternalPower("callable", internal_power)
    arr = real_array("internal_power", internal_power)
    if np.any(arr < 0.0):
        raise ValueError(f"internal_power must lie in [0, inf) W, got {internal_power!r}")
    if arr.ndim == 0:
        return InternalPower("constant", float(arr))
    if n_betas is None or arr.ndim != 1 or arr.shape[0] != n_betas:
        wanted = "a number" if n_betas is None else f"a number or a 1-D array of {n_betas} (one per beta)"
        raise ValueError(f"internal_power must be {wanted} W, got an array of shape {arr.shape}")
    return InternalPower("constant", arr.copy())


def evaluate_callable_power(power, true_anomaly):
    """P(ν) of a callable ``internal_power``, checked: finite, ≥ 0, the shape of ν."""
    nu = np.asarray(true_anomaly, dtype=float)
    values = real_array("internal_power(true_anomaly)", power(nu))
    if values.shape != nu.shape and values.ndim != 0:
        raise ValueError(f"internal_power(true_anomaly) must return one value per anomaly, shape {nu.shape}, "
                         f"got shape {values.shape}")
    if np.any(values < 0.0):
        raise ValueError("internal_power(true_anomaly) must be ≥ 0 W everywhere")
    return np.broadcast_to(values, nu.shape)


def power_at(power, true_anomaly, piece=None):
    """One internal power at the anomalies ``true_anomaly`` (rad), W, of their shape: a
    number (constant), an :class:`~cubesat_thermal.orbit_load.OrbitHeatLoad` (one-sided
    at a breakpoint by ``piece``, as a load is) or a callable P(ν)
    (:func:`evaluate_callable_power`)."""
    nu = np.asarray(true_anomaly, dtype=float)
    if isinstance(power, OrbitHeatLoad):
        return power(nu, piece)
    if callable(power):
        return evaluate_callable_power(power, nu)
    return np.full(nu.shape, float(power))


def power_mean(power):
    """The orbit mean of one internal power (as for :func:`power_at`), W: a load's exact
    mean, a callable's over 2048 uniform anomalies."""
    if isinstance(power, OrbitHeatLoad):
        return power.mean
    if callable(power):
        return float(np.mean(evaluate_callable_power(power, np.arange(2048) * (TWO_PI / 2048))))
    return float(power)


def has_cells(spacecraft):
    """Whether ``spacecraft`` harvests anything: some face with ``electric_fraction`` > 0."""
    return bool(np.any(np.asarray(spacecraft.electric_fraction) > 0.0))


def shunt_fraction(load, harvest, where=""):
    """1 − L̄/H, the fraction of the harvested power dissipated at the cells as it is
    harvested, for an orbit-mean load ``load`` L̄ and harvest ``harvest`` H (W, numbers
    or arrays that broadcast); a ValueError naming both where L̄ > H (the power budget
    does not close). ``where`` says which case (e.g. a β) in the message."""
    load, harvest = np.asarray(load, float), np.asarray(harvest, float)
    over = load > harvest * (1.0 + 1e-12) + 1e-15
    if np.any(over):
        shape = np.broadcast(load, harvest).shape
        index = np.unravel_index(int(np.argmax(np.where(over, load - harvest, -np.inf))), shape)
        l_bad = float(np.broadcast_to(load, over.shape)[index])
        h_bad = float(np.broadcast_to(harvest, over.shape)[index])
        raise ValueError(f"internal_power (the components' load L = {l_bad:.4g} W) exceeds the orbit-mean harvested "
                         f"power H = {h_bad:.4g} W{where}: the power budget does not close (a load may be at most "
                         "what the cells harvest)")
    with np.errstate(divide="ignore", invalid="ignore"):
        fraction = np.where(harvest > 0.0, 1.0 - load / np.where(harvest > 0.0, harvest, 1.0), 1.0)
    return np.clip(fraction, 0.0, 1.0)


def power_balance(spacecraft, radius, beta, internal_power, environment=PAPER, attitude="nadir"):
    """Where the harvested electricity goes on one orbit at ``beta`` (rad): a dict of the
    orbit-mean harvest ``harvest`` H, the components' load ``load`` L̄ and ``at_cells``
    (H − L̄, dissipated at the cells), W, with ``returned`` whether the harvest comes
    back as heat (False only for the paper's model, ``internal_power=0``, and for a body
    without cells, whose number is a plain dissipation). ``internal_power`` a number,
    ``"harvested"``, ``"harvested_mean"`` or a callable L(ν)."""
    power = check_internal_power(internal_power, allow_callable=True)
    harvest = orbit_mean_harvested_power(spacecraft, radius, beta, environment) if has_cells(spacecraft) else 0.0
    if power.kind in (HARVESTED, HARVESTED_MEAN):
        return {"harvest": harvest, "load": harvest, "at_cells": 0.0, "returned": True}
    load = power_mean(power.value)
    if power.is_zero or not has_cells(spacecraft):
        return {"harvest": harvest, "load": load, "at_cells": 0.0, "returned": False}
    shunt_fraction(load, harvest, f" at beta = {np.degrees(float(beta)):.4g}°")
    return {"harvest": harvest, "load": load, "at_cells": harvest - load, "returned": True}


def combined_load(load, extra):
    """``load`` plus ``extra``, two :class:`OrbitHeatLoad` on the same breakpoints and
    albedo samples (W): their coefficients summed."""
    return replace(load, solar_coefficients=load.solar_coefficients + extra.solar_coefficients,
                   albedo_cosine=load.albedo_cosine + extra.albedo_cosine,
                   albedo_sine=load.albedo_sine + extra.albedo_sine, earth_ir=load.earth_ir + extra.earth_ir)


def scaled_load(load, factor):
    """``load`` (an :class:`OrbitHeatLoad`, W) times ``factor``."""
    return replace(load, solar_coefficients=load.solar_coefficients * factor,
                   albedo_cosine=load.albedo_cosine * factor, albedo_sine=load.albedo_sine * factor,
                   earth_ir=load.earth_ir * factor)


def power_as_load(load, power):
    """A constant internal ``power`` (W) as an :class:`OrbitHeatLoad` on ``load``'s
    breakpoints (its constant term)."""
    return replace(load, solar_coefficients=np.zeros_like(load.solar_coefficients),
                   albedo_cosine=np.zeros_like(load.albedo_cosine), albedo_sine=np.zeros_like(load.albedo_sine),
                   earth_ir=float(power))


def constant_load(load, value=None):
    """An :class:`~cubesat_thermal.orbit_load.OrbitHeatLoad` on ``load``'s breakpoints
    that is the constant ``value`` (W; default ``load``'s own orbit mean) and nothing
    else."""
    return power_as_load(load, load.mean if value is None else value)


# --------------------------------------------- internal power in the temperature solves

def orbit_mean_load_and_power(spacecraft, radius, beta, environment=PAPER, internal_power=0.0, attitude="nadir"):
    """The external :class:`~cubesat_thermal.orbit_load.OrbitHeatLoad` (W) of
    ``spacecraft`` on the orbit of radius ``radius`` (m) at ``beta`` (rad), and the
    orbit mean P̄ (W, a float) of ``internal_power`` (a number ≥ 0, ``"harvested"`` or
    ``"harvested_mean"``): the two parts of Q0 + P̄ in T0 (Eq 28) and τ (Eq 32). For a
    load L on a body with cells P̄ is the harvest H (module docstring)."""
    power = check_internal_power(internal_power)
    geometry = load_geometry(spacecraft, radius, beta, ALBEDO_SAMPLES, environment,
                             attitude)
    load = geometry.load(spacecraft)
    if power.kind == "constant" and (power.is_zero or not has_cells(spacecraft)):
        return load, power.value
    harvest = float(geometry.harvested(spacecraft).mean)
    if power.kind == "constant":                    # the load: the whole harvest comes back
        shunt_fraction(power.value, harvest, f" at beta = {np.degrees(float(beta)):.4g}°")
    return load, harvest


def load_with_internal_power(geometry, spacecraft, power):
    """Q_tot + P of one orbit for the transient solve of Eq 1: the external load of
    ``spacecraft`` on ``geometry`` (a :class:`~cubesat_thermal.orbit_load.LoadGeometry`)
    with the checked ``power`` (an :class:`InternalPower`) added as a load where it is
    one (``"harvested"`` as made, ``"harvested_mean"`` and a number as a constant, W).
    Returns ``(load, extra)``: ``extra`` the callable P(ν) to add at each ν (W), or None."""
    load = geometry.load(spacecraft)
    if power.kind == HARVESTED:
        load = combined_load(load, geometry.harvested(spacecraft))
    elif power.kind == HARVESTED_MEAN:
        load = combined_load(load, constant_load(geometry.harvested(spacecraft)))
    elif not power.is_zero and has_cells(spacecraft):          # a load L: the rest of the harvest at the cells
        harvested = geometry.harvested(spacecraft)
        fraction = float(shunt_fraction(power_mean(power.value), harvested.mean,
                                        f" at beta = {np.degrees(geometry.beta):.4g}°"))
        load = combined_load(load, scaled_load(harvested, fraction))
        if power.kind == "constant":
            load = combined_load(load, constant_load(load, power.value))
    elif power.kind == "constant" and power.value != 0.0:
        load = combined_load(load, constant_load(load, power.value))
    return load, (power.value if power.kind == "callable" else None)


def _electric_optics(crafts):
    electric = np.array([c.electric_fraction for c in crafts])                     # (S, 6)
    return electric, np.zeros_like(np.array([c.emissivity for c in crafts]))


def sweep_mean_power(power, geometries, crafts):
    """The orbit-mean internal power P̄, W, of every (surface finish, β) case of a
    periodic sweep, shape (S, B): ``power`` a checked :class:`InternalPower` (None:
    none), ``geometries`` one :class:`~cubesat_thermal.orbit_load.LoadGeometry` per β,
    ``crafts`` the S surface finishes. A callable P(ν) is averaged over 2048 uniform ν
    (for T0 and the step count; :func:`collocated_mean_power` gives the solve's own)."""
    shape = (len(crafts), len(geometries))
    kind = "constant" if power is None else power.kind
    if kind in (HARVESTED, HARVESTED_MEAN):
        return _sweep_harvest(geometries, crafts)
    if kind == "constant":
        load = np.broadcast_to(0.0 if power is None else power.value, shape).astype(float)
    else:
        fine = np.arange(2048) * (TWO_PI / 2048)
        load = np.full(shape, float(np.mean(evaluate_callable_power(power.value, fine))))
    if power is None or power.is_zero:
        return load
    cells = np.array([has_cells(c) for c in crafts])[:, None]                     # (S, 1)
    if not np.any(cells):
        return load
    harvest = _sweep_harvest(geometries, crafts)
    _sweep_shunt(load, harvest, cells, geometries)
    return np.where(cells, harvest, load)


def _sweep_harvest(geometries, crafts):
    electric, dark = _electric_optics(crafts)
    return sweep_means(geometries, electric, dark)                                 # (S, B)


def _sweep_shunt(load, harvest, cells, geometries):
    """(S, B) shunt fractions of a load on the bodies with cells (0 elsewhere), checked."""
    betas = [np.degrees(g.beta) for g in geometries]
    fraction = np.zeros(load.shape)
    for j, b in enumerate(betas):
        fraction[:, j] = np.where(cells[:, 0], shunt_fraction(np.where(cells[:, 0], load[:, j], 0.0), harvest[:, j],
                                                             f" at beta = {b:.4g}°"), 0.0)
    return fraction


def _step_nodes(grids):
    start = np.array([grid[0] for grid in grids])                                  # (B, n)
    width = np.array([grid[1] for grid in grids])
    return start[..., None] + width[..., None] * np.array([0.0, 0.5, 1.0])         # (B, n, 3)


def step_internal_power(power, geometries, crafts, grids, p_mean):
    """The internal power P, W, at the start, middle and end of every collocation step,
    to add to the external step loads (S, B, n, 3): ``grids`` the (start, width) rad of
    the steps of each β; ``p_mean`` (S, B) from :func:`sweep_mean_power`, the constant
    used for a number and for ``"harvested_mean"``, and the harvest H of a body with
    cells whose load is a number or a callable. Broadcasts against (S, B, n, 3)."""
    kind = "constant" if power is None else power.kind
    cells = np.array([has_cells(c) for c in crafts])[:, None]                     # (S, 1)
    if kind in ("constant", "callable") and not (power is None or power.is_zero) and np.any(cells):
        shape = (len(crafts), len(geometries))
        if kind == "constant":
            load_mean = np.broadcast_to(power.value, shape).astype(float)
            load_steps = load_mean[..., None, None]
        else:
            load_mean = np.full(shape, power_mean(power.value))
            load_steps = evaluate_callable_power(power.value, _step_nodes(grids))[None]
        fraction = _sweep_shunt(load_mean, p_mean, cells, geometries)      # p_mean is H where there are cells
        at_cells = fraction[..., None, None] * _step_harvest(geometries, crafts, grids)
        plain = p_mean[..., None, None] if kind == "constant" else load_steps
        return np.where(cells[..., None, None], at_cells + load_steps, plain)
    if kind == HARVESTED:
        return _step_harvest(geometries, crafts, grids)
    if kind == "callable":
        return evaluate_callable_power(power.value, _step_nodes(grids))[None]
    return p_mean[..., None, None]


def _step_harvest(geometries, crafts, grids):
    electric, dark = _electric_optics(crafts)
    return sweep_step_loads(geometries, electric, dark, grids)


def collocated_mean_power(power, grids, h, period, p_mean=None, crafts=None):
    """The orbit mean of a callable ``power`` P(ν), W, as the collocation integrates it
    (Simpson's rule on its steps ``grids``, of durations ``h`` s, shape (S, B, n), over
    the period ``period`` s), shape (S, B). For the finishes of ``crafts`` that have
    cells the callable is a load, the harvest comes back whole and the mean stays
    ``p_mean`` (S, B), the harvest H of :func:`sweep_mean_power`."""
    p = evaluate_callable_power(power.value, _step_nodes(grids))
    mean = np.broadcast_to(np.sum(h * (p[..., 0] + 4.0 * p[..., 1] + p[..., 2]), axis=-1) / 6.0 / period,
                           h.shape[:-1]).copy()
    if crafts is None or p_mean is None:
        return mean
    cells = np.array([has_cells(c) for c in crafts])[:, None]
    return np.where(cells, p_mean, mean)
