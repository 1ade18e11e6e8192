"""Static friction map: Coulomb + Stribeck + viscous.

    F = g(v) sgn(v) + sigma2 v        for v != 0
    |F| <= Fs                          for v == 0 (stick: the force that keeps the contact at rest)

with the Stribeck curve ``g(v)`` of :mod:`lmguide.friction.stribeck` (Armstrong-Helouvry, Dupont,
Canudas de Wit 1994; Canudas de Wit et al. 1995, Eq. (4)). The model has no state and no
pre-sliding displacement: below ``Fs`` the carriage does not move at all, which is exactly what the
paper's hysteresis test contradicts (Sec. 4.1).

In :func:`lmguide.friction.simulate.simulate` the set-valued law is solved exactly at each step:
the carriage sticks when the force needed to hold it is within ``Fs``; break-away from rest is
located inside the step (the holding force is linear over a step); a sliding carriage that comes
to rest sticks at the end of the step in which its velocity would reverse. Driven kinematically (prescribed ``x(t)``),
the force at ``v == 0`` is not defined by the law and is reported as 0.
"""

from __future__ import annotations

import dataclasses
import math

import numba
import numpy as np

from .base import FrictionModel, check_nonnegative
from .stribeck import check_stribeck, stribeck_force, stribeck_slope

__all__ = ["StaticFriction", "static_step", "static_carriage_step"]


@dataclasses.dataclass(frozen=True)
class StaticFriction(FrictionModel):
    """Coulomb + Stribeck + viscous friction (no state).

    Parameters
    ----------
    coulomb_force_n
        Coulomb (kinetic) friction level Fc [N].
    static_force_n
        Static (break-away) friction Fs [N], >= Fc.
    stribeck_velocity_m_s
        Stribeck velocity vs [m/s].
    stribeck_exponent
        Exponent delta of the Stribeck curve [-] (2 in Canudas de Wit et al. 1995).
    viscous_n_s_per_m
        Viscous coefficient sigma2 [N s/m].
    """

    coulomb_force_n: float = 1.0
    static_force_n: float = 1.5
    stribeck_velocity_m_s: float = 0.001
    stribeck_exponent: float = 2.0
    viscous_n_s_per_m: float = 0.4

    name = "static"
    set_valued = True
    fit_names = ("coulomb_force_n", "static_force_n", "viscous_n_s_per_m")

    def __post_init__(self):
        check_stribeck(self.coulomb_force_n, self.static_force_n, self.stribeck_velocity_m_s,
                       self.stribeck_exponent, "static")
        check_nonnegative(self.viscous_n_s_per_m, "static.viscous_n_s_per_m")

    @property
    def breakaway_force_n(self) -> float:
        return self.static_force_n

    @property
    def presliding_range_m(self) -> float:
        return 0.0

    def params(self) -> np.ndarray:
        return np.array([self.coulomb_force_n, self.static_force_n, self.stribeck_velocity_m_s,
                         self.stribeck_exponent, self.viscous_n_s_per_m])



@numba.njit(cache=True)
def static_step(p, s, dx, h, v_end, out):
    """Force at velocity ``v_end`` (0 at rest; the simulator handles sticking itself)."""
    out[0] = 0.0
    if v_end == 0.0:
        return 0.0, 0.0, p[4]
    g = stribeck_force(v_end, p[0], p[1], p[2], p[3])
    return math.copysign(g, v_end) + p[4] * v_end, 0.0, p[4]


@numba.njit(cache=True)
def _static_slip(p, h, lin_extra, m, r0):
    """Root of the slip equation ``r0 + (2m/h + lin_extra) v + sgn(v) g(|v|) + sigma2 v = 0``."""
    fc, fs, vs, delta, sigma2 = p[0], p[1], p[2], p[3], p[4]
    lin = 2.0 * m / h + lin_extra
    sg = -1.0 if r0 > 0 else 1.0
    lo = 0.0
    hi = abs(r0) / lin + 1e-300
    for _ in range(200):
        rh = r0 + sg * (lin * hi + stribeck_force(hi, fc, fs, vs, delta) + sigma2 * hi)
        if sg * rh >= 0.0:
            break
        lo = hi
        hi *= 2.0
    w = 0.5 * (lo + hi)
    for _ in range(200):                                 # Newton safeguarded by bisection on |v|
        rr = sg * r0 + lin * w + stribeck_force(w, fc, fs, vs, delta) + sigma2 * w
        if rr < 0:
            lo = w
        else:
            hi = w
        dr = lin + stribeck_slope(w, fc, fs, vs, delta) + sigma2
        wn = w - rr / dr if dr > 0 else 0.5 * (lo + hi)
        if not (lo < wn < hi):
            wn = 0.5 * (lo + hi)
        if abs(wn - w) <= 1e-15 * w + 1e-300 or hi - lo <= 1e-15 * hi:
            w = wn
            break
        w = wn
    v1 = sg * w
    return v1, sg * stribeck_force(w, fc, fs, vs, delta) + sigma2 * v1


@numba.njit(cache=True)
def static_carriage_step(p, h, m, kd, cd, x0, v0, a0, f0, fext1, u1, du1):
    """One trapezoidal step of the carriage with set-valued Coulomb/Stribeck/viscous friction:
    returns (x1, v1, f1) (the ``dynamic_step`` of :class:`StaticFriction`, see
    :mod:`lmguide.friction.kernels`).

    Stick test exact at the end of the step. Break-away from rest is located inside the step: the
    force needed to hold the carriage varies linearly over the step, so it reaches Fs at
    ``theta = (Fs - |f0|) / (|f_end| - |f0|)``; the carriage then slides from rest, with zero
    acceleration, over the rest of the step.
    """
    fs = p[1]
    extra = kd * 0.5 * h + cd
    r0 = m * (2.0 * (0.0 - v0) / h - a0) + kd * (x0 + 0.5 * h * v0 - u1) + cd * (0.0 - du1) - fext1
    if abs(r0) <= fs:
        return x0 + 0.5 * h * v0, 0.0, -r0              # stick: friction balances the rest
    if v0 == 0.0 and abs(f0) <= fs and abs(r0) > abs(f0):
        theta = (fs - abs(f0)) / (abs(r0) - abs(f0))
        h2 = (1.0 - theta) * h
        r2 = kd * (x0 - u1) + cd * (0.0 - du1) - fext1     # from rest, a = 0, over h2
        v1, f1 = _static_slip(p, h2, kd * 0.5 * h2 + cd, m, r2)
        return x0 + 0.5 * h2 * v1, v1, f1
    v1, f1 = _static_slip(p, h, extra, m, r0)
    return x0 + 0.5 * h * (v0 + v1), v1, f1


StaticFriction.step_function = staticmethod(static_step)
StaticFriction.dynamic_step = staticmethod(static_carriage_step)
