"""Exact Hertz theory of an elliptical point contact (Johnson 1985, Sec. 4.2 and 3.6).

With relative curvatures ``A = 1/(2 R_a) <= B = 1/(2 R_b)`` and the contact ellipse
``a >= b``, ``e^2 = 1 - (b/a)^2``, the surface displacement under the Hertz pressure
``p0 sqrt(1 - x^2/a^2 - y^2/b^2)`` gives (Johnson Eqs. 3.41-3.43 with K, E the complete
elliptic integrals of modulus e):

    B/A = [E/(1 - e^2) - K] / (K - E)                   (fixes the eccentricity)
    a^3 = 3 P (K - E) / (2 pi e^2 A E*)
    delta = 3 P K / (2 pi a E*),   p0 = 3 P / (2 pi a b)

The major axis ``a`` lies along the direction of the smaller curvature: across the groove for a
ball in a groove. The eccentricity equation is solved in ``1 - e^2`` with ``ellipkm1`` so that
close conformities (``e`` near 1) stay accurate.
"""

from __future__ import annotations

import math

from .brent import brentq
from .geometry import BallGroove
from .point_contact import PointContact

__all__ = ["hertz_contact", "hertz_eccentricity"]


def _elliptic(m1: float) -> tuple[float, float]:
    """K(e), E(e) with parameter m = e^2 = 1 - m1."""
    from scipy.special import ellipe, ellipkm1  # imported where used: a command only pays for its stages

    return float(ellipkm1(m1)), float(ellipe(1.0 - m1))


def hertz_eccentricity(curvature_ratio: float) -> float:
    """``1 - e^2 = (b/a)^2`` for the curvature ratio ``B/A >= 1``."""
    if curvature_ratio < 1.0:
        raise ValueError("curvature_ratio must be >= 1")
    if curvature_ratio - 1.0 < 1e-5:
        # Nearly circular: B/A = 1 + 3 e^2 / 4 + O(e^4) from the series of K and E (the direct
        # equation loses its digits there). Relative error of e^2 below 1e-5.
        return 1.0 - 4.0 * (curvature_ratio - 1.0) / 3.0

    def residual(log_m1: float) -> float:
        m1 = math.exp(log_m1)
        k, e = _elliptic(m1)
        return math.log((e / m1 - k) / (k - e)) - math.log(curvature_ratio)

    return math.exp(brentq(residual, math.log(1e-14), math.log(1.0 - 1e-9), xtol=1e-15, rtol=1e-14))


def hertz_contact(geometry: BallGroove, e_star: float) -> PointContact:
    """Constants of the exact Hertz law for a ball in a groove (contact modulus ``e_star`` [Pa])."""
    curv_small = 1.0 / (2.0 * geometry.radius_transverse)  # A, across the groove
    curv_large = 1.0 / (2.0 * geometry.radius_rolling)  # B, rolling direction
    m1 = hertz_eccentricity(curv_large / curv_small)
    m = 1.0 - m1  # e^2
    if m < 1e-6:  # K - E = pi/2 (m/2 + 3 m^2/16 + ...), K = pi/2 (1 + m/4 + ...)
        k = math.pi / 2 * (1 + m / 4)
        k_minus_e_over_e2 = math.pi / 4 * (1 + 3 * m / 8)
    else:
        k, e = _elliptic(m1)
        k_minus_e_over_e2 = (k - e) / m
    c_major = (3.0 * k_minus_e_over_e2 / (2.0 * math.pi * curv_small * e_star)) ** (1.0 / 3.0)
    c_minor = c_major * math.sqrt(m1)
    c_delta = 3.0 * k / (2.0 * math.pi * c_major * e_star)  # delta = c_delta P^(2/3)
    coefficient = c_delta ** (-1.5)
    c_pressure = 3.0 / (2.0 * math.pi * c_major * c_minor)
    return PointContact("hertz", coefficient, c_major, c_minor, c_pressure, geometry)
