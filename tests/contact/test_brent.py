"""lmguide's Brent root finder returns scipy.optimize.brentq's root bit for bit (same algorithm, same
floating-point operations), on the Hertz eccentricity equation and on textbook functions."""

import math

import numpy as np
import pytest
from scipy.optimize import brentq as scipy_brentq
from scipy.special import ellipe, ellipkm1

from lmguide.contact.brent import brentq


def _eccentricity_residual(ratio):
    def residual(log_m1):
        m1 = math.exp(log_m1)
        k, e = float(ellipkm1(m1)), float(ellipe(1.0 - m1))
        return math.log((e / m1 - k) / (k - e)) - math.log(ratio)
    return residual


def test_hertz_eccentricity_roots_are_scipys_bit_for_bit():
    ratios = 1.0 + 10 ** np.random.default_rng(0).uniform(-5, 4, 400)
    a, b = math.log(1e-14), math.log(1.0 - 1e-9)
    for r in ratios:
        f = _eccentricity_residual(float(r))
        assert brentq(f, a, b, xtol=1e-15, rtol=1e-14) == scipy_brentq(f, a, b, xtol=1e-15, rtol=1e-14)


@pytest.mark.parametrize("f, a, b", [
    (lambda x: x**3 - 2 * x - 5, 2.0, 3.0),  # Newton's cubic, root 2.0945514815423265
    (math.cos, 0.0, 3.0),
    (lambda x: math.exp(x) - 10.0, -5.0, 10.0),
    (lambda x: x - 1e-3, 0.0, 1.0),
    (lambda x: (x - 0.3) ** 3, 0.0, 1.0),  # a triple root: many bisections
])
@pytest.mark.parametrize("xtol", [1e-13, 2e-12, 1e-6])
def test_textbook_roots_are_scipys_bit_for_bit(f, a, b, xtol):
    try:
        expected = scipy_brentq(f, a, b, xtol=xtol)
    except RuntimeError:
        with pytest.raises(RuntimeError):
            brentq(f, a, b, xtol=xtol)
        return
    assert brentq(f, a, b, xtol=xtol) == expected


def test_same_signs_and_bad_tolerances_are_refused():
    with pytest.raises(ValueError, match="different signs"):
        brentq(lambda x: x * x + 1.0, -1.0, 1.0)
    with pytest.raises(ValueError, match="xtol"):
        brentq(math.sin, 3.0, 3.5, xtol=0.0)
    with pytest.raises(ValueError, match="rtol"):
        brentq(math.sin, 3.0, 3.5, rtol=1e-17)
    assert brentq(lambda x: x, 0.0, 1.0) == 0.0  # a root at an end is returned as is
