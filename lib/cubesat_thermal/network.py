"""One lumped thermal network for one, two or N nodes, and its periodic state.

>>> import cubesat_thermal as ct
>>> from cubesat_thermal.network import Node, ThermalNetwork, network_periodic
>>> net = ThermalNetwork(
...     nodes=(Node("shell", 460.8, faces="all"), Node("components", 400.0), Node("battery", 60.8, power=0.5)),
...     conductances={("shell", "components"): 0.5, ("components", "battery"): 0.2},
...     radiative_couplings={("shell", "components"): 0.003})
>>> run = network_periodic(net, ct.libertad2(), 7110e3, 0.0)
>>> [round(ct.units.celsius(t), 2) for t in run.mean]               # shell, components, battery
[-1.9, -0.92, 1.58]
>>> bool(abs(run.mean_emitted - (run.q0 + 0.5)) < 1e-6)            # the energy balance closes
True

The model. Node i has a heat capacity C_i (J/K), absorbs the external load (Eq 3) of the
faces assigned to it, Q_i(t), radiates σ Σ_{f ∈ i} ε_f A_f T_i⁴ to space from them, and
dissipates an internal power P_i(t). Nodes exchange heat through linear conductances
G_ij (W/K: bolts, brackets, harness) and grey radiative couplings σ (Aε)_ij (T_i⁴ − T_j⁴)
((Aε)_ij in m², an area times an effective emittance):

    C_i dT_i/dt = Q_i(t) + P_i(t) − σ (εA)_i T_i⁴ − Σ_j G_ij (T_i − T_j) − σ Σ_j (Aε)_ij (T_i⁴ − T_j⁴)

Written with the weighted Laplacians L_G = diag(Σ_j G_ij) − G and L_R = diag(Σ_j (Aε)_ij)
− (Aε), the coupling terms are L_G T + σ L_R T⁴: symmetric, zero row sums, so adding the
equations, Σ_i C_i dT_i/dt = Σ_i (Q_i + P_i) − σ Σ_i (εA)_i T_i⁴, and over a period of the
periodic state everything absorbed and dissipated leaves through the faces.

The single node of the paper is the network with one node holding every face
(:func:`single_node`), the two-node model of :mod:`~cubesat_thermal.two_node` the one
with a shell holding every face and the components holding none (:func:`shell_and_components`).

The solve. The periodic state T(t + P) = T(t) is found directly by periodic
collocation, on steps that never straddle a breakpoint of the loads
(:func:`~cubesat_thermal.collocation.step_grid`), by Newton's method:

* with one node, the single node's Hermite–Simpson rule
  (:func:`~cubesat_thermal.collocation.hermite_simpson`), so the network of one node
  *is* :func:`~cubesat_thermal.thermal.periodic_temperature`;
* with two or more, a three-stage Radau IIA collocation on each step (order 5, L-stable
  and stiffly accurate: a stiff coupling, whose modes decay within a fraction of a
  step, is damped within the step instead of ringing). Each Newton correction reduces,
  step by step, to a periodic affine recurrence in N-vectors, δx_{k+1} = A_k δx_k + b_k
  with δx_N = δx_0 (a block-cyclic system), solved by a prefix scan of the affine maps
  (:func:`~cubesat_thermal.collocation.periodic_affine_recurrence`).

:func:`network_transient` integrates the same equations in time from given
temperatures (scipy's Radau, piece by piece between the breakpoints).
"""

from collections.abc import Mapping
from dataclasses import dataclass, field

import numpy as np
from scipy.integrate import solve_ivp

from . import constants as k
from ._validation import scalar
from .collocation import (
    PERIODIC_STEPS,
    check_steps,
    cubic_extremes,
    hermite_coefficients,
    hermite_extremes,
    hermite_simpson,
    locate_step,
    newton_converged,
    periodic_affine_recurrence,
    periodic_next,
    refined_steps,
    step_grid,
)
from .constants import TWO_PI
from .environment import PAPER, check_environment
from .orbit import CircularOrbit, check_radius, check_single_beta
from .orbit_load import ALBEDO_SAMPLES, load_geometry
from .power import power_at, power_mean
from .spacecraft import FACE_NAMES, check_spacecraft, face_name

__all__ = ["Node", "ThermalNetwork", "NetworkTemperature", "network_periodic", "network_transient",
           "coupling_matrices", "cubic_coefficients", "network_jacobian", "network_rates", "network_response",
           "radau_collocation", "radau_mean", "single_node", "shell_and_components", "RADAU_NODES", "RADAU_MATRIX",
           "RADAU_WEIGHTS", "STIFFNESS_LIMIT"]

#: Above this ratio of the step to the fastest coupling time constant the network is
#: *stiff*: an explicit method would need far smaller steps. Radau IIA is L-stable, so the
#: collocation still solves it; :attr:`NetworkTemperature.stiffness` reports the ratio.
STIFFNESS_LIMIT = 1.0


# ------------------------------------------------------------------------ the network

@dataclass(frozen=True)
class Node:
    """A node: ``name``; ``heat_capacity`` C, J/K (> 0); ``faces`` the external faces
    whose loads it absorbs and from which it radiates to space (face names, "+X" … axis
    names, or "all"; none for an interior node); ``power`` the power it dissipates, W (a
    number ≥ 0, or a callable P(ν) of the true anomaly in rad)."""

    name: str
    heat_capacity: float
    faces: tuple = ()
    power: object = 0.0

    def __post_init__(self):
        if not isinstance(self.name, str) or not self.name.strip():
            raise ValueError(f"a node's name must be a non-empty string, got {self.name!r}")
        object.__setattr__(self, "heat_capacity", scalar(f"heat_capacity of node {self.name!r}", self.heat_capacity,
                                                         0.0, np.inf, low_open=True, high_open=True, unit="J/K"))
        faces = FACE_NAMES if (isinstance(self.faces, str) and self.faces == "all") else self.faces
        if isinstance(faces, str):
            faces = (faces,)
        try:
            faces = tuple(face_name(f, f"faces of node {self.name!r}") for f in faces)
        except TypeError:
            raise ValueError(f"faces of node {self.name!r} must be face names or 'all', got {self.faces!r}") from None
        if len(set(faces)) != len(faces):
            raise ValueError(f"node {self.name!r} lists a face twice: {faces}")
        object.__setattr__(self, "faces", faces)
        if not callable(self.power):
            object.__setattr__(self, "power", scalar(f"power of node {self.name!r}", self.power, 0.0, np.inf,
                                                     high_open=True, unit="W"))


def _pairs(couplings, names, what, unit):
    """A symmetric matrix (N, N) from {(name_a, name_b): value ≥ 0}."""
    matrix = np.zeros((len(names), len(names)))
    if couplings is None:
        couplings = {}
    if not isinstance(couplings, Mapping):
        raise ValueError(f"{what} must be a dict {{(node, node): value in {unit}}}, got {type(couplings).__name__}")
    for pair, value in couplings.items():
        try:
            a, b = pair
        except (TypeError, ValueError):
            raise ValueError(f"{what} are keyed by pairs of node names, got {pair!r}") from None
        for n in (a, b):
            if n not in names:
                raise ValueError(f"{what}: unknown node {n!r} (the nodes are {', '.join(names)})")
        if a == b:
            raise ValueError(f"{what}: a node cannot be coupled to itself ({a!r})")
        value = scalar(f"{what} between {a!r} and {b!r}", value, 0.0, np.inf, high_open=True, unit=unit)
        i, j = names.index(a), names.index(b)
        matrix[i, j] += value
        matrix[j, i] += value
    return matrix


def _laplacian(matrix):
    return np.diag(matrix.sum(axis=1)) - matrix


@dataclass(frozen=True)
class ThermalNetwork:
    """A lumped network: ``nodes`` (a tuple of :class:`Node`; every face of the
    spacecraft belongs to at most one), ``conductances`` {(node, node): G in W/K} and
    ``radiative_couplings`` {(node, node): (Aε) in m²}. Every node must be connected to
    a node with faces, or it would have no way to lose its heat."""

    nodes: tuple
    conductances: dict = field(default_factory=dict)
    radiative_couplings: dict = field(default_factory=dict)
    #: True for a network sealed from space: no node has faces and the heat only moves
    #: between the nodes (a conduction test); only :func:`network_response` solves it.
    closed: bool = False

    def __post_init__(self):
        nodes = self.nodes
        if isinstance(nodes, Node):
            nodes = (nodes,)
        nodes = tuple(nodes) if isinstance(nodes, (tuple, list)) else ()
        if not nodes or not all(isinstance(n, Node) for n in nodes):
            raise ValueError("a ThermalNetwork needs one or more Node in nodes")
        object.__setattr__(self, "nodes", nodes)
        names = self.names
        if len(set(names)) != len(names):
            raise ValueError(f"node names must differ, got {names}")
        taken = [f for n in nodes for f in n.faces]
        if len(set(taken)) != len(taken):
            raise ValueError("a face belongs to one node at most; "
                             f"assigned twice: {sorted({f for f in taken if taken.count(f) > 1})}")
        if not isinstance(self.closed, bool):
            raise ValueError(f"closed must be True or False, got {self.closed!r}")
        if self.closed and taken:
            raise ValueError(f"a closed network has no faces, but nodes hold {sorted(taken)}")
        if not taken and not self.closed:
            raise ValueError("no node of nodes holds a face: the network could not lose its heat to space "
                             "(closed=True makes a sealed network, for network_response)")
        g = _pairs(self.conductances, names, "conductances", "W/K")
        r = _pairs(self.radiative_couplings, names, "radiative_couplings", "m² (A ε)")
        # Every node reaches a node with faces through nonzero couplings.
        linked = (g + r) > 0.0
        reached = np.array([bool(n.faces) for n in nodes])
        if self.closed:   # sealed: every node must reach the first one instead
            reached[0] = True
        for _ in range(len(nodes)):
            reached = reached | (linked[:, reached].any(axis=1))
        if not reached.all():
            cut = [names[i] for i in np.flatnonzero(~reached)]
            raise ValueError(f"nodes {cut} are coupled to no node with faces (through conductances or "
                             "radiative_couplings): their temperature would be any constant, or rise without bound")
        object.__setattr__(self, "_g", g)
        object.__setattr__(self, "_r", r)

    @property
    def names(self):
        """The node names, in order."""
        return tuple(n.name for n in self.nodes)

    @property
    def heat_capacities(self):
        """C of each node, J/K, shape (N,)."""
        return np.array([n.heat_capacity for n in self.nodes])

    @property
    def conductance_matrix(self):
        """G_ij, W/K, symmetric (N, N), zero diagonal."""
        return self._g.copy()

    @property
    def radiative_matrix(self):
        """(Aε)_ij, m², symmetric (N, N), zero diagonal."""
        return self._r.copy()

    def face_masks(self, spacecraft):
        """(N, 6): 1 where a face of ``spacecraft`` belongs to the node."""
        index = {f.name: i for i, f in enumerate(spacecraft.faces)}
        masks = np.zeros((len(self.nodes), len(spacecraft.faces)))
        for i, node in enumerate(self.nodes):
            for f in node.faces:
                masks[i, index[f]] = 1.0
        return masks


def single_node(heat_capacity=k.HEAT_CAPACITY, power=0.0):
    """The paper's single node as a network: one node holding every face."""
    return ThermalNetwork((Node("satellite", heat_capacity, "all", power),))


def shell_and_components(shell_heat_capacity, component_heat_capacity, conductance, radiative_coupling, power=0.0):
    """The two-node model (:mod:`~cubesat_thermal.two_node`) as a network: a shell holding
    every face, and the components inside it dissipating ``power``."""
    return ThermalNetwork(
        (Node("shell", shell_heat_capacity, "all"), Node("components", component_heat_capacity, (), power)),
        conductances={("shell", "components"): conductance},
        radiative_couplings={("shell", "components"): radiative_coupling})


# ------------------------------------------------------------------ the collocation

_ROOT6 = np.sqrt(6.0)
#: Radau IIA, three stages (order 5, stage order 3, L-stable, stiffly accurate): nodes
#: c_j in the step, the coefficients a_ij, and the weights b_j = a_3j (the last stage is
#: the end of the step).
RADAU_NODES = np.array([(4.0 - _ROOT6) / 10.0, (4.0 + _ROOT6) / 10.0, 1.0])
RADAU_MATRIX = np.array([
    [(88.0 - 7.0 * _ROOT6) / 360.0, (296.0 - 169.0 * _ROOT6) / 1800.0, (-2.0 + 3.0 * _ROOT6) / 225.0],
    [(296.0 + 169.0 * _ROOT6) / 1800.0, (88.0 + 7.0 * _ROOT6) / 360.0, (-2.0 - 3.0 * _ROOT6) / 225.0],
    [(16.0 - _ROOT6) / 36.0, (16.0 + _ROOT6) / 36.0, 1.0 / 9.0],
])
RADAU_WEIGHTS = RADAU_MATRIX[2]

# The collocation cubic of a step through s = 0, c1, c2, 1: u(s) = Σ_m coefficient_m s^m
# with (coefficient_0 … coefficient_3) = CUBIC @ (T_k, Y1, Y2, Y3).
CUBIC = np.linalg.inv(np.vander(np.concatenate([[0.0], RADAU_NODES]), 4, increasing=True))


def network_rates(t, q, capacity, emission, lap_g, lap_r):
    """dT/dt (K/s) of every node, on the last axis: ``t`` (..., N) K, ``q`` (..., N) the
    absorbed and dissipated power Q_i + P_i, W; ``capacity`` C (N,), J/K; ``emission``
    σ(εA)_i (N,), W/K⁴; ``lap_g`` L_G (N, N), W/K; ``lap_r`` σ L_R (N, N), W/K⁴."""
    t4 = t**4
    if t.shape[-1] == 2:            # two nodes: the products written out (matmul is slow on 2-vectors)
        return (q - emission * t4 - _times_vector(lap_g, t) - _times_vector(lap_r, t4)) / capacity
    return (q - emission * t4 - t @ lap_g.T - t4 @ lap_r.T) / capacity


def network_jacobian(t, capacity, emission, lap_g, lap_r):
    """∂(dT/dt)/∂T, shape (..., N, N): rows the equation's node, columns the temperature's."""
    t3 = 4.0 * t**3
    jac = lap_g + lap_r * t3[..., None, :]
    n = t.shape[-1]
    jac[..., np.arange(n), np.arange(n)] += emission * t3
    return -jac / capacity[:, None]


def _radau_combination(f):
    """Σ_i a_ji f_i over the stages of ``f`` (..., 3, N)."""
    a = RADAU_MATRIX
    return (a[:, 0, None] * f[..., None, 0, :] + a[:, 1, None] * f[..., None, 1, :]
            + a[:, 2, None] * f[..., None, 2, :])


def _times_vector(m, v):
    """m @ v for stacks of matrices ``m`` (..., r, N) and vectors ``v`` (..., N)."""
    if m.shape[-1] == 2:
        return m[..., 0] * v[..., None, 0] + m[..., 1] * v[..., None, 1]
    return (m @ v[..., None])[..., 0]


def radau_collocation(h, q, capacity, emission, lap_g, lap_r, guess, tolerance=1e-9, max_iterations=40, start=None):
    """Periodic Radau IIA collocation of the network equations by Newton's method.

    ``h`` (..., n) step lengths, s; ``q`` (..., n, 3, N) the absorbed and dissipated
    power of each node at the three nodes of each step, W; ``capacity``, ``emission``,
    ``lap_g``, ``lap_r`` as for :func:`network_rates`; ``guess`` (...) or (..., N) K.
    Unknowns: the step-start temperatures x_k and the stage temperatures Y_kj (j = 1, 2,
    3; Y_k3 = x_{k+1}), with Y_kj = x_k + h Σ_i a_ji f(Y_ki, Q_ki). Linearised, each step's
    3N stage equations give δY_k = P_k δx_k + p_k (a batched 3N × 3N solve), so
    δx_{k+1} = P_k3 δx_k + p_k3: a periodic affine recurrence in N-vectors.

    ``start`` (optional) the Newton iteration's first iterate instead of ``guess``: a
    pair (x, stages) of those shapes, typically an earlier solution of a nearby problem
    on the same steps (a warm start: the same periodic state to ``tolerance``, in fewer
    iterations); ignored when its shapes do not match. Returns x (..., n, N) and the
    stages (..., n, 3, N), K."""
    shape, n = h.shape, q.shape[-1]
    if start is not None and np.shape(start[0]) == shape + (n,) and np.shape(start[1]) == shape + (3, n):
        x = np.array(start[0], dtype=float)
        stages = np.array(start[1], dtype=float)
        stages[..., 2, :] = periodic_next(x, axis=-2)                    # stage 3 is x_{k+1}
    else:
        guess = np.asarray(guess, dtype=float)
        if guess.shape[-1:] != (n,) or guess.ndim != len(shape):
            guess = np.broadcast_to(guess[..., None], shape[:-1] + (n,))
        x = np.broadcast_to(guess[..., None, :], shape + (n,)).copy()
        stages = np.broadcast_to(x[..., None, :], shape + (3, n)).copy()
    hh = h[..., None, None]
    diagonal = np.arange(3 * n)
    # The right-hand sides: [I; I; I] (3N, N), the gains of δx_k, then the residual.
    rhs = np.zeros(shape + (3 * n, n + 1))
    rhs[..., :, :n] = np.tile(np.eye(n), (3, 1))
    # −h a_ji of block (j, i) of the 3N × 3N matrix at every entry (j, node, i, node),
    # laid out once: each iteration's matrix is then one product with the Jacobians.
    h_a = np.ascontiguousarray(np.broadcast_to(-h[..., None, None, None, None] * RADAU_MATRIX[:, None, :, None],
                                               shape + (3, n, 3, n)))
    previous = np.inf
    for _ in range(max_iterations):
        f = network_rates(stages, q, capacity, emission, lap_g, lap_r)      # (..., n, 3, N)
        residual = stages - x[..., None, :] - hh * _radau_combination(f)
        jac = network_jacobian(stages, capacity, emission, lap_g, lap_r)    # (..., n, 3, N, N)
        # M = I − h (a_ji J_i) as a 3N × 3N block matrix, rows (j, node), columns (i, node).
        m = np.multiply(h_a, np.swapaxes(jac, -3, -2)[..., None, :, :, :]).reshape(shape + (3 * n, 3 * n))
        m[..., diagonal, diagonal] += 1.0
        rhs[..., n] = -residual.reshape(shape + (3 * n,))
        solved = np.linalg.solve(m, rhs)                                  # (..., n, 3N, N + 1)
        gain, offset = solved[..., :n], solved[..., n]
        dx = periodic_affine_recurrence(gain[..., 2 * n:, :], offset[..., 2 * n:])
        d_stages = (_times_vector(gain, dx) + offset).reshape(shape + (3, n))
        stages += d_stages
        x += dx
        size = max(np.abs(dx).max(), np.abs(d_stages).max())
        # Stage 3 is x_{k+1}; keep them one (they agree to rounding after the update).
        stages[..., 2, :] = periodic_next(x, axis=-2)
        if newton_converged(size, previous, tolerance):
            break
        previous = size
    else:   # pragma: no cover - Newton converges in a handful of iterations on these problems
        raise RuntimeError(f"the network's Newton iteration did not converge (last correction {size:.3g} K)")
    return x, stages


def cubic_coefficients(x, stages):
    """Coefficients (..., n, 4, N) of each step's Radau collocation cubic in s ∈ [0, 1]."""
    points = np.concatenate([x[..., None, :], stages], axis=-2)            # (..., n, 4, N)
    return CUBIC @ points


def radau_mean(h, values, period):
    """Period mean of a quantity given at the Radau nodes (..., n, 3): Σ h Σ_j b_j v_j / P
    (exact for the collocation cubic)."""
    return np.sum(h * (values @ RADAU_WEIGHTS), axis=-1) / period


# ------------------------------------------------------------------ one orbit

@dataclass(frozen=True)
class NetworkTemperature:
    """The periodic state of a network over one orbit.

    ``names`` the nodes; ``true_anomaly`` (rad) and ``time`` (s) from 0 to 2π and P
    inclusive, on steps that never straddle a breakpoint; ``temperature`` (n + 1, N) K
    at those times (the last row repeats the first); ``t_min``, ``t_max``, ``mean``
    (N,) K, the extremes between the nodes too; ``q0`` W, the orbit mean of all the
    external load (Eq 29); ``node_q0`` (N,) W, of each node's faces; ``power`` (N,) W,
    the orbit mean each node dissipates; ``mean_emitted`` W, the orbit mean of what the
    faces radiate; ``mean_absorbed`` W, the orbit mean of the loads and the power as the
collocation integrates them (the two agree to Newton's tolerance in the periodic state,
and with q0 + Σ power to the quadrature's accuracy, 1e-9 of the load or better); ``stiffness`` the step
    over the fastest time constant of the couplings (above :data:`STIFFNESS_LIMIT` the
    network is stiff, which Radau IIA is built for)."""

    names: tuple
    beta: float
    period: float
    true_anomaly: np.ndarray
    time: np.ndarray
    temperature: np.ndarray
    t_min: np.ndarray
    t_max: np.ndarray
    mean: np.ndarray
    q0: float
    node_q0: np.ndarray
    power: np.ndarray
    mean_emitted: float
    mean_absorbed: float
    stiffness: float
    coefficients: np.ndarray = field(repr=False)   # (n, 4, N): each step's cubic, K

    def node(self, name):
        """The index of node ``name``."""
        if name not in self.names:
            raise ValueError(f"unknown node {name!r} (the nodes are {', '.join(self.names)})")
        return self.names.index(name)

    @property
    def swing(self):
        """T_max − T_min of each node, K."""
        return self.t_max - self.t_min

    def temperature_at(self, time):
        """Every node's temperature at times t (s, modulo the period), K, by the
        collocation cubics: shape ``np.shape(time) + (N,)``."""
        step, s = locate_step(self.time, np.mod(np.asarray(time, dtype=float), self.period))
        c = self.coefficients[step]
        s = s[..., None]
        return c[..., 0, :] + s * (c[..., 1, :] + s * (c[..., 2, :] + s * c[..., 3, :]))


def _node_loads(network, spacecraft, radius, beta, environment, attitude):
    """Each node's external load as an OrbitHeatLoad (None for a node with no face),
    σ(εA) of each node, W/K⁴, and the loads' common breakpoints (rad): every node's load
    comes from the one geometry of the spacecraft's faces."""
    geometry = load_geometry(spacecraft, radius, beta, ALBEDO_SAMPLES, environment, attitude)
    masks = network.face_masks(spacecraft)
    emitting = masks * spacecraft.areas * spacecraft.emissivity                       # (N, 6), m²
    loads = [geometry.load_for(mask * spacecraft.absorptivity, mask * spacecraft.emissivity, float(area.sum()))
             if mask.any() else None for mask, area in zip(masks, emitting)]
    return loads, k.STEFAN_BOLTZMANN * emitting.sum(axis=1), geometry.breakpoints


def coupling_matrices(network):
    """C (N,) J/K, L_G (N, N) W/K and σ L_R (N, N) W/K⁴ of ``network``: the arrays of
    :func:`network_rates` that do not depend on the spacecraft."""
    return (network.heat_capacities, _laplacian(network.conductance_matrix),
            k.STEFAN_BOLTZMANN * _laplacian(network.radiative_matrix))


def _prepare(network, spacecraft, radius, beta, environment, attitude):
    """The inputs checked once, at the public edge, and the network's arrays: radius,
    β, each node's load and power, the loads' breakpoints, σ(εA), C, L_G and σ L_R."""
    if not isinstance(network, ThermalNetwork):
        raise ValueError(f"network must be a ThermalNetwork, got {type(network).__name__}")
    if network.closed:
        raise ValueError("a closed network sees no orbit: solve it with network_response")
    check_spacecraft(spacecraft)
    radius, beta = check_radius(radius), check_single_beta(beta)
    loads, emission, breakpoints = _node_loads(network, spacecraft, radius, beta,
                                               check_environment(environment, beta=beta), attitude)
    return (radius, beta, loads, [n.power for n in network.nodes], breakpoints, emission) + coupling_matrices(network)


def network_periodic(network, spacecraft, radius, beta, *, steps=PERIODIC_STEPS, environment=PAPER,
                     attitude="nadir"):
    """The periodic temperatures of every node of ``network`` (a :class:`ThermalNetwork`)
    on ``spacecraft`` (its faces, by name, are assigned to the nodes) over one orbit of
    radius ``radius`` (m) at ``beta`` (rad), in ``environment`` and ``attitude`` as for
    :func:`~cubesat_thermal.orbit_load.orbit_heat_load`; ``steps`` collocation steps per
    orbit at least (more if a node's radiative time constant needs them). Returns a
    :class:`NetworkTemperature` (K, s, W)."""
    steps = check_steps(steps)
    radius, beta, loads, powers, breakpoints, emission, capacity, lap_g, lap_r = _prepare(
        network, spacecraft, radius, beta, environment, attitude)
    orbit = CircularOrbit(radius)
    omega, period = orbit.mean_motion, orbit.period
    q0_nodes = np.array([0.0 if load is None else load.mean for load in loads])
    p0 = np.array([power_mean(p) for p in powers])
    t0 = ((q0_nodes.sum() + p0.sum()) / emission.sum()) ** 0.25                      # Eq 28, all faces
    # At least 8 steps per radiative time constant of each node with faces.
    faced = emission > 0
    tau = float(np.min(capacity[faced] / (4.0 * (emission[faced] + np.diag(lap_r)[faced]) * t0**3)))
    steps = refined_steps(steps, period, tau, f"radius {radius:g} m and the nodes' heat capacities")
    start, width, piece = step_grid(breakpoints, steps)
    h = width / omega
    n = len(network.nodes)
    if n == 1:
        return _single(network, loads[0], powers[0], emission[0], start, width, piece, h, omega, period, beta,
                       t0, q0_nodes)
    nu = start[:, None] + width[:, None] * RADAU_NODES                            # (n, 3)
    p = np.stack([power_at(power, nu) for power in powers], axis=-1)              # (n, 3, N)
    q = p + np.stack([np.zeros(nu.shape) if load is None else load(nu, piece[:, None]) for load in loads], axis=-1)
    x, stages = radau_collocation(h, q, capacity, emission, lap_g, lap_r, np.full(n, t0))
    coefficients = cubic_coefficients(x, stages)
    lows, highs = cubic_extremes(np.moveaxis(coefficients, -1, -3))
    means = radau_mean(h, np.moveaxis(stages, -1, 0), period)
    emitted = float(np.sum(emission * radau_mean(h, np.moveaxis(stages, -1, 0) ** 4, period)))
    absorbed = float(np.sum(radau_mean(h, np.moveaxis(q, -1, 0), period)))
    power_means = radau_mean(h, np.moveaxis(p, -1, 0), period)
    # The fastest coupling: the largest eigenvalue of C⁻¹ (L_G + 4σ L_R T0³ + 4σ εA T0³).
    rates = np.linalg.eigvals((lap_g + 4.0 * t0**3 * (lap_r + np.diag(emission))) / capacity[:, None])
    stiffness = float(np.max(h) * np.max(np.abs(rates)))
    nu_nodes = np.append(start, TWO_PI)
    return NetworkTemperature(
        names=network.names, beta=beta, period=period, true_anomaly=nu_nodes, time=nu_nodes / omega,
        temperature=np.concatenate([x, x[:1]]), t_min=lows, t_max=highs, mean=means,
        q0=float(q0_nodes.sum()), node_q0=q0_nodes, power=power_means, mean_emitted=emitted,
        mean_absorbed=absorbed, stiffness=stiffness, coefficients=coefficients)


def _single(network, load, power, emission, start, width, piece, h, omega, period, beta, t0, q0_nodes):
    """One node: the single node's Hermite–Simpson collocation (``emission`` σ(εA),
    W/K⁴), with the periodic state's means by the collocation's own Simpson rule."""
    nu = np.stack([start, start + 0.5 * width, np.append(start[1:], TWO_PI)])     # step starts, middles, ends
    p = power_at(power, nu)
    q = load(nu, piece) + p

    def simpson(values):
        return float(np.sum(h * (values[0] + 4.0 * values[1] + values[2])) / 6.0 / period)

    t, tm, fs, fe = hermite_simpson(h, q[0], q[1], q[2], np.array(emission), np.array(network.heat_capacities[0]),
                                    np.array(t0))
    te = periodic_next(t)
    coefficients = hermite_coefficients(t, te, fs, fe, h)[:, :, None]              # (n, 4, 1)
    low, high = hermite_extremes(t, fs, fe, h)
    temps = np.stack([t, tm, te])
    nu_nodes = np.append(start, TWO_PI)
    return NetworkTemperature(
        names=network.names, beta=beta, period=period, true_anomaly=nu_nodes, time=nu_nodes / omega,
        temperature=np.append(t, t[0])[:, None], t_min=np.array([low]), t_max=np.array([high]),
        mean=np.array([simpson(temps)]), q0=float(q0_nodes.sum()), node_q0=q0_nodes, power=np.array([simpson(p)]),
        mean_emitted=emission * simpson(temps**4), mean_absorbed=simpson(q), stiffness=0.0,
        coefficients=coefficients)


# ------------------------------------------------------------------ in time

def network_transient(network, spacecraft, radius, beta, t_end, t_initial, *, environment=PAPER, attitude="nadir",
                      rtol=1e-8, atol=1e-8):
    """The temperatures of every node from ``t_initial`` (K, a number for all nodes or
    one per node) at t = 0 (ν = 0) to ``t_end`` (s), by scipy's stiff Radau integrator
    piece by piece between the loads' breakpoints (where a load jumps). Returns the times
    (s) and the temperatures (times, N), K, at the integrator's own steps."""
    radius, beta, loads, powers, breakpoints, emission, capacity, lap_g, lap_r = _prepare(
        network, spacecraft, radius, beta, environment, attitude)
    orbit = CircularOrbit(radius)
    t_end = scalar("t_end", t_end, 0.0, 1000 * orbit.period, low_open=True, unit="s (up to 1000 orbits)")
    rtol = scalar("rtol", rtol, 1e-13, 1e-2, unit="(relative tolerance)")
    atol = scalar("atol", atol, 1e-13, 1.0, unit="K (absolute tolerance)")
    n = len(network.nodes)
    start = np.broadcast_to(np.asarray(t_initial, dtype=float), (n,)).copy()
    for value in start:
        scalar("t_initial", value, 0.0, np.inf, low_open=True, high_open=True, unit="K")
    omega, period = orbit.mean_motion, orbit.period
    edges = breakpoints / omega
    cuts = np.unique(np.concatenate([(np.arange(int(t_end // period) + 1)[:, None] * period + edges).ravel(),
                                     [t_end]]))
    cuts = cuts[(cuts >= 0.0) & (cuts <= t_end)]
    times, temps = [np.array([0.0])], [start[None, :]]
    y = start
    for a, b in zip(cuts[:-1], cuts[1:]):
        if b - a <= 0.0:
            continue
        mid_nu = np.mod(omega * 0.5 * (a + b), TWO_PI)

        def rhs(t, temp, mid_nu=mid_nu):
            nu = np.mod(omega * t, TWO_PI)
            q = np.array([(0.0 if load is None else float(load(nu, load.piece(mid_nu)))) + float(power_at(p, nu))
                          for load, p in zip(loads, powers)])
            return network_rates(temp, q, capacity, emission, lap_g, lap_r)

        def jac(t, temp):
            return network_jacobian(temp, capacity, emission, lap_g, lap_r)

        sol = solve_ivp(rhs, (a, b), y, method="Radau", jac=jac, rtol=rtol, atol=atol)
        y = sol.y[:, -1]
        times.append(sol.t[1:])
        temps.append(sol.y[:, 1:].T)
    return np.concatenate(times), np.concatenate(temps)


def network_response(network, t_end, t_initial, *, load_times=None, loads=None, emission=None, times=None,
                     rtol=1e-10, atol=1e-10):
    """The temperatures of a network driven by given loads rather than an orbit, from
    ``t_initial`` (K, a number or one per node) at t = 0 to ``t_end`` (s), by scipy's
    Radau integrator: C_i dT_i/dt = P_i + Q_i(t) − e_i T_i⁴ − (L_G T)_i − σ (L_R T⁴)_i.

    ``network`` a :class:`ThermalNetwork` (typically ``closed=True``; its nodes' powers
    must be numbers, W); ``loads`` (m, N) W at ``load_times`` (m,) s, increasing,
    interpolated linearly and held at the ends (none: no load); ``emission`` e_i =
    σ(εA)_i, W/K⁴, per node (none: no emission to space); ``times`` where to report, s
    in [0, t_end] (none: the integrator's own steps). Returns the times (s) and the
    temperatures (times, N), K."""
    if not isinstance(network, ThermalNetwork):
        raise ValueError(f"network must be a ThermalNetwork, got {type(network).__name__}")
    n = len(network.nodes)
    t_end = scalar("t_end", t_end, 0.0, np.inf, low_open=True, high_open=True, unit="s")
    rtol = scalar("rtol", rtol, 1e-13, 1e-2, unit="(relative tolerance)")
    atol = scalar("atol", atol, 1e-13, 1.0, unit="K (absolute tolerance)")
    start = np.broadcast_to(np.asarray(t_initial, dtype=float), (n,)).copy()
    for value in start:
        scalar("t_initial", value, 0.0, np.inf, low_open=True, high_open=True, unit="K")
    if any(callable(node.power) for node in network.nodes):
        raise ValueError("network_response takes node powers as numbers (W); give a varying load as loads")
    power = np.array([node.power for node in network.nodes])
    if loads is None:
        def load(t):
            return power
    else:
        times = np.asarray(load_times, dtype=float)
        table = np.asarray(loads, dtype=float)
        if times.ndim != 1 or times.size < 2 or table.shape != (times.size, n):
            raise ValueError(f"load_times must be (m,) with m >= 2 and loads (m, {n}), got shapes "
                             f"{np.shape(load_times)} and {np.shape(loads)}")
        if not (np.all(np.isfinite(times)) and np.all(np.isfinite(table)) and np.all(np.diff(times) > 0)):
            raise ValueError("load_times must be finite and increasing, and loads finite")

        def load(t):
            return power + np.array([np.interp(t, times, column) for column in table.T])
    e = np.zeros(n) if emission is None else np.broadcast_to(np.asarray(emission, dtype=float), (n,)).copy()
    for value in e:
        scalar("emission", value, 0.0, np.inf, high_open=True, unit="W/K⁴")
    capacity, lap_g, lap_r = coupling_matrices(network)
    sol = solve_ivp(lambda t, temp: network_rates(temp, load(t), capacity, e, lap_g, lap_r), (0.0, t_end), start,
                    method="Radau", jac=lambda t, temp: network_jacobian(temp, capacity, e, lap_g, lap_r),
                    rtol=rtol, atol=atol, dense_output=times is not None)
    if times is None:
        return sol.t, sol.y.T
    times = np.asarray(times, dtype=float)
    if times.ndim != 1 or not np.all((times >= 0.0) & (times <= t_end)):
        raise ValueError(f"times must be a 1-D array in [0, t_end = {t_end:g} s]")
    return times, sol.sol(times).T
