"""View factors from a flat face to the Earth: infrared (Eqs 13, 16, 17) and albedo (Eq 22).

>>> import numpy as np
>>> from cubesat_thermal.viewfactors import earth_ir_view_factor
>>> round(float(earth_ir_view_factor(0.0, 7110e3)), 4)     # Eq 16, 1/h²
0.8047
>>> round(float(earth_ir_view_factor(np.pi / 2, 7110e3)), 4)   # Eq 17
0.2281

Geometry. The satellite sits at distance R from Earth's centre; h = R / R_E. A point
of the Earth's surface is given by spherical angles (θ, φ) about the zenith of the
satellite, so the visible cap is θ ≤ θ_M = acos(1/h), and the Earth's disk seen from
the satellite has angular radius η = asin(1/h) = π/2 − θ_M.

Albedo quadrature. On each ring θ = const both cosines that switch on and off, the
face's cos a_i and the ground's cos b_E, are of the form A + B cos(φ − φ₀). The product
of their positive parts is integrated over φ exactly (intersection of two arcs, then a
trigonometric antiderivative). What is left is a 1-D integral over θ whose integrand is
smooth except where a ring first touches the face's horizon or the terminator; the
interval [0, θ_M] is split at those two angles and each piece gets Gauss-Legendre nodes.
The result agrees with adaptive 2-D quadrature to better than 1e-6.
"""

import numpy as np

from . import constants as k
from ._validation import in_range, unit_vectors
from .orbit import check_radius

__all__ = ["ALBEDO_NODES", "albedo_view_factor", "earth_ir_view_factor", "ir_regime_edges"]

#: Gauss-Legendre nodes per θ sub-interval of the albedo quadrature.
ALBEDO_NODES = 8
_X, _W = np.polynomial.legendre.leggauss(ALBEDO_NODES)
_X = 0.5 * (_X + 1.0)
_W = 0.5 * _W
_TINY = 1e-14


def earth_ir_view_factor(tilt, radius):
    """Plate-to-Earth view factor F_iE (Eq 13) for a face tilted ``tilt`` rad from nadir.

    Exact for a diffuse sphere: F = cos(tilt)/h² while the whole disk is in front of the
    face (Eq 16 at tilt 0), a closed form while the face's horizon cuts the disk
    (Eq 17 at tilt = π/2), and 0 once the Earth is behind the face. ``tilt`` in [0, π],
    any shape; ``radius`` the orbit radius in m.
    """
    tilt = in_range("tilt", tilt, 0.0, np.pi, unit="rad")
    h = check_radius(radius) / k.EARTH_RADIUS
    eta = np.arcsin(1.0 / h)                      # angular radius of the Earth's disk
    root = np.sqrt(h * h - 1.0)
    t = np.atleast_1d(tilt)
    c, s = np.cos(t), np.sin(t)
    out = np.where(t <= np.pi / 2 - eta, c / (h * h), 0.0)
    part = (t > np.pi / 2 - eta) & (t < np.pi / 2 + eta)
    cp, sp = c[part], s[part]
    out[part] = (0.5 - np.arcsin(np.clip(root / (h * sp), -1.0, 1.0)) / np.pi
                 + (cp * np.arccos(np.clip(-root * cp / sp, -1.0, 1.0))
                    - root * np.sqrt(np.clip(1.0 - h * h * cp * cp, 0.0, None))) / (np.pi * h * h))
    return out.reshape(tilt.shape)


def _geometric_mesh(d, theta_max):
    """Break points d, 2d, 4d, ... up to θ_M / 2."""
    count = max(int(np.floor(np.log2(theta_max / (2.0 * d)))) + 1, 0) if 2.0 * d < theta_max else 0
    return d * 2.0 ** np.arange(count)


def _arc(a, b):
    """Where A + B cos(φ − φ₀) > 0 (B ≥ 0): arc start relative to φ₀ and its length."""
    with np.errstate(divide="ignore", invalid="ignore"):
        r = np.where(b > _TINY, -a / np.where(b > _TINY, b, 1.0), np.where(a > 0, -2.0, 2.0))
    half = np.arccos(np.clip(r, -1.0, 1.0))
    return -half, 2.0 * half


def _ring_integral(a1, b1, p1, a2, b2, p2, clip_second=True):
    """∫₀^{2π} [a1 + b1 cos(φ−p1)]⁺ [a2 + b2 cos(φ−p2)]⁺ dφ, elementwise and exact.
    With ``clip_second`` False the second factor is taken as it is, negative parts too.

    Works in u = φ − p1. The two arcs where the factors are positive meet in at most two
    pieces; on a piece of length L centred at u = c the integral of the product is
    a1 a2 L + 2 sin(L/2) [a1 b2 cos(c + δ) + a2 b1 cos c]
    + b1 b2 [L cos δ / 2 + sin L cos(2c + δ) / 2], with δ = p1 − p2.
    """
    start1, len1 = _arc(a1, b1)
    if clip_second:
        start2, len2 = _arc(a2, b2)
    else:
        start2, len2 = np.zeros_like(a2), np.full_like(a2, 2.0 * np.pi)
    delta = p1 - p2
    cos_d, sin_d = np.cos(delta), np.sin(delta)
    full2 = len2 >= 2.0 * np.pi - 1e-12
    offset = np.where(full2, 0.0, np.mod(start2 - delta - start1, 2.0 * np.pi))
    len_a = np.maximum(np.minimum(offset + len2, len1) - offset, 0.0)
    len_b = np.maximum(np.minimum(offset + len2 - 2.0 * np.pi, len1), 0.0)

    def piece(begin, length):
        c = begin + 0.5 * length
        cos_c, sin_c = np.cos(c), np.sin(c)
        cos_c2 = cos_c * cos_d - sin_c * sin_d            # cos(c + δ)
        sin_c2 = sin_c * cos_d + cos_c * sin_d
        sin_half = np.sin(0.5 * length)
        return (a1 * a2 * length + 2.0 * sin_half * (a1 * b2 * cos_c2 + a2 * b1 * cos_c)
                + b1 * b2 * (0.5 * length * cos_d
                             + sin_half * np.cos(0.5 * length) * (cos_c * cos_c2 - sin_c * sin_c2)))

    total = piece(start1 + offset, len_a)
    wraps = len_b > 0.0
    if np.any(wraps):
        idx = np.nonzero(wraps)
        extra = np.zeros_like(total)

        def pick(x):
            return np.broadcast_to(x, total.shape)[idx]

        a1, b1, a2, b2 = pick(a1), pick(b1), pick(a2), pick(b2)
        cos_d, sin_d = pick(cos_d), pick(sin_d)
        extra[idx] = piece(pick(start1), pick(len_b))
        total = total + extra
    return total


def albedo_view_factor(normal, sun, radius):
    """Albedo view factor F̃_iE (Eq 22) of a face, dimensionless.

    ∫ cos a_E cos a_i cos b_E / (π ρ²) dS over the part of the visible cap that is lit
    and in front of the face. ``normal`` (face normals) and ``sun`` (solar vector ŝ) are
    unit vectors in the local frame (z toward the zenith), shapes (..., 3) that
    broadcast together; ``radius`` in m. Returns the broadcast shape without the last
    axis. At β = 0 for the bottom face this is the paper's Eq 24 (Fig 7).
    """
    normal = unit_vectors("normal", normal)
    sun = unit_vectors("sun", sun)
    h = check_radius(radius) / k.EARTH_RADIUS
    try:
        shape = np.broadcast_shapes(normal.shape, sun.shape)
    except ValueError:
        raise ValueError(f"normal and sun must broadcast together, got shapes {normal.shape} and {sun.shape}") from None
    n = np.broadcast_to(normal, shape).reshape(-1, 3)
    s = np.broadcast_to(sun, shape).reshape(-1, 3)
    out = np.zeros(n.shape[0])

    theta_max = np.arccos(1.0 / h)
    eta = np.pi / 2 - theta_max
    # The cap is all dark when the Sun's zenith angle ζ exceeds π/2 + θ_M and all lit
    # below π/2 − θ_M; the face sees no Earth once its tilt from nadir reaches π/2 + η.
    zeta = np.arccos(np.clip(s[:, 2], -1.0, 1.0))
    tilt = np.arccos(np.clip(-n[:, 2], -1.0, 1.0))
    sees_earth = tilt < np.pi / 2 + eta
    partly = sees_earth & (zeta < np.pi / 2 + theta_max) & (zeta > np.pi / 2 - theta_max)
    fully = sees_earth & (zeta <= np.pi / 2 - theta_max)
    if np.any(partly):
        out[partly] = _cap_integral(n[partly], s[partly], h, clip_sun=True)
    if np.any(fully):
        # All lit: cos b_E = n̂_E·ŝ never clips, so F̃ = V·ŝ with V = ∫ g cos a_i⁺ n̂_E dS,
        # one 3-vector per distinct face normal.
        normals, which = np.unique(n[fully], axis=0, return_inverse=True)
        axes = np.tile(np.eye(3), (len(normals), 1))
        v = _cap_integral(np.repeat(normals, 3, axis=0), axes, h, clip_sun=False).reshape(-1, 3)
        out[fully] = np.einsum("ij,ij->i", v[which.ravel()], s[fully])
    return out.reshape(shape[:-1])


#: Quadrature points (rows × pieces × nodes) of the albedo integral evaluated at once:
#: a block's temporaries then stay in the processor's cache, where a whole sweep's (a
#: hundred thousand points and more) would not, and the sweep runs about a third faster
#: (``benchmarks/bench_fluxes.py``). Rows are independent, so the result does not depend
#: on the block.
ALBEDO_BLOCK = 6_000


def _cap_integral(n, s, h, clip_sun):
    """Eq 22 for rows of normals n and sun vectors s, (m, 3) each; with ``clip_sun``
    False the factor cos b_E is kept where negative (used for the linear, all-lit case).
    Evaluated in blocks of rows (:data:`ALBEDO_BLOCK`)."""
    pieces = len(_geometric_mesh(np.log(h), np.arccos(1.0 / h))) + 3          # at most
    rows = max(ALBEDO_BLOCK // (pieces * ALBEDO_NODES), 1)
    if len(n) <= rows:
        return _cap_block(n, s, h, clip_sun)
    return np.concatenate([_cap_block(n[i:i + rows], s[i:i + rows], h, clip_sun) for i in range(0, len(n), rows)])


def _cap_block(n, s, h, clip_sun):
    """:func:`_cap_integral` of one block of rows."""
    theta_max = np.arccos(1.0 / h)
    eta = np.pi / 2 - theta_max
    zeta = np.arccos(np.clip(s[:, 2], -1.0, 1.0))
    tilt = np.arccos(np.clip(-n[:, 2], -1.0, 1.0))
    # Break points in θ: where the terminator and the face's horizon meet a ring (the
    # integrand has a (θ − θ_k)^{3/2} kink there), plus a geometric mesh d, 2d, 4d, ...
    # toward θ = 0, because 1/ρ has a pole at θ = ±i d with d = ln h, close to the
    # interval for low orbits.
    theta_sun = np.clip(np.abs(np.pi / 2 - zeta), 0.0, theta_max) if clip_sun else np.full(len(n), theta_max)
    alpha = np.abs(np.pi / 2 - tilt)              # nadir angle of the face's horizon
    theta_face = np.where(alpha < eta, np.arcsin(np.clip(h * np.sin(alpha), -1, 1)) - alpha, theta_max)
    mesh = _geometric_mesh(np.log(h), theta_max)
    columns = [np.zeros((len(n), 1)), np.broadcast_to(mesh, (len(n), len(mesh))), np.full((len(n), 1), theta_max)]
    # A split at 0 or at θ_M is no split: a column of those alone (the faces of a box in
    # velocity-nadir attitude, whose horizons cut no ring) would add only empty pieces.
    columns += [split[:, None] for split in (theta_sun, theta_face) if np.any((split > 0.0) & (split < theta_max))]
    edges = np.sort(np.concatenate(columns, axis=1), axis=1)
    widths = np.diff(edges, axis=1)                               # (m, pieces)
    theta = edges[:, :-1, None] + widths[:, :, None] * _X         # (m, pieces, q)
    weight = widths[:, :, None] * _W

    ct, st = np.cos(theta), np.sin(theta)
    # ρ / R_E = √(1 + h² − 2h cos θ), written without the cancellation near θ = 0 that
    # gives ρ = 0 (and a division by zero) for an orbit just above the surface.
    q = np.sqrt((h - 1.0) ** 2 + 4.0 * h * np.sin(0.5 * theta) ** 2)
    nz = n[:, 2, None, None]
    nxy = np.hypot(n[:, 0], n[:, 1])[:, None, None]
    sz = s[:, 2, None, None]
    sxy = np.hypot(s[:, 0], s[:, 1])[:, None, None]
    pn = np.arctan2(n[:, 1], n[:, 0])[:, None, None]
    ps = np.arctan2(s[:, 1], s[:, 0])[:, None, None]
    ring = _ring_integral((ct - h) * nz / q, st * nxy / q, pn, ct * sz, st * sxy, ps, clip_second=clip_sun)
    integrand = st * (h * ct - 1.0) / q**3 * ring
    return np.sum(weight * integrand, axis=(1, 2)) / np.pi


def ir_regime_edges(radius):
    """The tilts from nadir (rad) where a face's horizon first touches and last leaves
    the Earth's disk, π/2 − η and π/2 + η, with η = asin(R_E / R) = ξ (Eq 4) the disk's
    angular radius seen from the orbit radius R (m). Below the first the whole disk is in
    front of the face (F_iE = cos(tilt)/h², Eq 16), above the second the Earth is behind
    it (F_iE = 0); between them Eq 17 holds.

    >>> import numpy as np
    >>> [round(float(np.degrees(x)), 1) for x in ir_regime_edges(7110e3)]
    [26.2, 153.8]
    """
    eta = np.arcsin(k.EARTH_RADIUS / check_radius(radius))
    return np.pi / 2 - eta, np.pi / 2 + eta
