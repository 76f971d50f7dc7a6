"""Input checks shared by the public functions: each failure is a ValueError that
names the parameter, the value it got and the range it allows."""

import math

import numpy as np


def _shown(value):
    arr = np.asarray(value)
    return repr(value) if arr.size <= 6 else f"array of shape {arr.shape}"


def real_array(name, value):
    """``value`` as a float array; NaN, infinities and non-numbers are rejected."""
    try:
        arr = np.asarray(value, dtype=float)
    except (TypeError, ValueError):
        raise ValueError(f"{name} must be a real number or array of them, got {_shown(value)}") from None
    if not np.all(np.isfinite(arr)):
        raise ValueError(f"{name} must be finite (no NaN or infinity), got {_shown(value)}")
    return arr


#: Python and NumPy floats and ints (not bools): checked without making an array first.
_PLAIN_NUMBERS = (float, int, np.float64)


def _plainly_in(value, low, high, low_open, high_open):
    """Whether a plain number ``value`` lies in the range: the checks of
    :func:`in_range` on one number, without NumPy's reductions (most checks are of one
    number, made many times a sweep). False sends it the slow way, which words the error."""
    if type(value) not in _PLAIN_NUMBERS:
        return False
    value = float(value)
    return (math.isfinite(value) and (value > low if low_open else value >= low)
            and (value < high if high_open else value <= high))


def in_range(name, value, low, high, *, low_open=False, high_open=False, unit=""):
    """Check ``low <= value <= high`` (``<`` on an open end), elementwise; returns the array."""
    if _plainly_in(value, low, high, low_open, high_open):
        return np.array(float(value))
    arr = real_array(name, value)
    too_low = arr <= low if low_open else arr < low
    too_high = arr >= high if high_open else arr > high
    if np.any(too_low) or np.any(too_high):
        left = "(" if low_open or low == -math.inf else "["       # an infinite end is never reached
        right = ")" if high_open or high == math.inf else "]"
        lo = "-inf" if low == -math.inf else f"{low:g}"
        hi = "inf" if high == math.inf else f"{high:g}"
        suffix = f" {unit}" if unit else ""
        raise ValueError(f"{name} must lie in {left}{lo}, {hi}{right}{suffix}, got {_shown(value)}")
    return arr


def scalar(name, value, low, high, **kwargs):
    """A single real number in the given range, as a Python float."""
    if _plainly_in(value, low, high, kwargs.get("low_open", False), kwargs.get("high_open", False)):
        return float(value)
    arr = in_range(name, value, low, high, **kwargs)
    if arr.ndim != 0:
        raise ValueError(f"{name} must be a single number, got an array of shape {arr.shape}")
    return float(arr)


def optical(name, value):
    """An absorptivity or emissivity: a number in (0, 1]."""
    return scalar(name, value, 0.0, 1.0, low_open=True)


def vectors(name, value):
    """An array of 3-vectors, shape (..., 3), finite."""
    arr = real_array(name, value)
    if arr.ndim == 0 or arr.shape[-1] != 3:
        raise ValueError(f"{name} must have shape (..., 3), got shape {arr.shape}")
    return arr


def unit_vectors(name, value):
    """Vectors of shape (..., 3) of unit length (to 1e-6); returned normalised."""
    arr = vectors(name, value)
    norm = np.linalg.norm(arr, axis=-1)
    if np.any(np.abs(norm - 1.0) > 1e-6):
        raise ValueError(f"{name} must be unit vectors (length 1), got lengths {_shown(norm)}")
    return arr / norm[..., None]


def angles_1d(name, value):
    """A 1-D array of finite angles (a scalar becomes length 1)."""
    arr = real_array(name, value)
    if arr.ndim > 1:
        raise ValueError(f"{name} must be a number or a 1-D array, got shape {arr.shape}")
    return np.atleast_1d(arr)
