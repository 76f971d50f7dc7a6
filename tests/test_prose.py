"""cubesat_thermal.prose: what a chapter glues, and the bound for a rounding-level number."""

import numpy as np
import pytest

from cubesat_thermal.prose import MAX_DIGITS, below, rounded


def test_rounded_keeps_six_significant_digits_by_default():
    assert rounded(270.2365017602743) == 270.237
    assert rounded(-8.861138934) == -8.86114
    assert rounded(1.518174031e-09) == 1.51817e-09
    assert rounded(np.float64(0.1603988397)) == 0.160399


def test_rounded_takes_up_to_seven_digits_and_no_more():
    assert rounded(270.2365017602743, digits=7) == 270.2365
    assert rounded(2.520930311406971, digits=1) == 3.0
    for digits in (0, 8, 2.5, True):
        with pytest.raises(ValueError, match=f"digits must be an integer from 1 to {MAX_DIGITS}"):
            rounded(1.0, digits=digits)


def test_rounded_passes_integers_and_text_and_refuses_the_rest():
    assert rounded(np.int64(41)) == 41 and type(rounded(np.int64(41))) is int
    assert rounded("21 February 2020") == "21 February 2020"
    assert rounded(True) is True
    for bad in (float("nan"), float("inf")):
        with pytest.raises(ValueError, match="must be finite"):
            rounded(bad)
    with pytest.raises(ValueError, match="got ndarray"):
        rounded(np.array([1.0, 2.0]))


def test_rounded_survives_last_bit_noise():
    """The point of it: two results a few ulps apart glue the same text."""
    x = 0.1603988397
    assert rounded(x) == rounded(np.nextafter(np.nextafter(x, 1), 1)) == rounded(x * (1 - 4e-16))


def test_below_returns_the_bound_or_says_the_check_failed():
    assert below(4.9e-9, 1e-8) == 1e-8
    assert below(-4.9e-9, 1e-8) == 1e-8
    with pytest.raises(ValueError, match=r"the value 2e-08 is not below the bound 1e-08"):
        below(2e-8, 1e-8)
    with pytest.raises(ValueError, match="not below"):
        below(float("nan"), 1e-8)
    for bound in (0.0, -1e-9, float("inf")):
        with pytest.raises(ValueError, match="bound must be a positive finite number"):
            below(0.0, bound)
