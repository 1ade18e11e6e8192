"""The Stribeck curve: steady-state friction force against sliding velocity.

``g(v) = Fc + (Fs - Fc) exp(-|v / vs|**delta)``  [N]

This is the curve of Canudas de Wit et al. (1995), Eq. (4) (with the exponent ``delta`` of
Armstrong-Helouvry; ``delta = 2`` in Canudas de Wit et al.). The paper (Yi et al. 2007) writes
Eq. (20) with ``g(v)`` as a *displacement* (the steady-state bristle deflection); that is this
force curve divided by ``sigma0`` (see :mod:`lmguide.friction.lugre`).
"""

from __future__ import annotations

import math

import numba

__all__ = ["stribeck_force", "stribeck_slope", "stribeck_force_slope", "check_stribeck"]


@numba.njit(cache=True, fastmath=False)
def stribeck_force(v, fc, fs, vs, delta):
    """Steady-state friction magnitude g(v) [N] at sliding velocity ``v`` [m/s] (always > 0)."""
    # Canudas de Wit et al. 1995, Eq. (4)
    r = v / vs
    if delta == 2.0:                       # the common case, without pow()
        return fc + (fs - fc) * math.exp(-r * r)
    return fc + (fs - fc) * math.exp(-abs(r) ** delta)


@numba.njit(cache=True)
def stribeck_slope(v, fc, fs, vs, delta):
    """dg/dv [N s/m] of :func:`stribeck_force` (0 at v = 0 for delta > 1)."""
    if v == 0.0:
        return 0.0
    r = abs(v / vs)
    e = math.exp(-r * r) if delta == 2.0 else math.exp(-r ** delta)
    sg = 1.0 if v > 0 else -1.0
    return -(fs - fc) * e * delta * r ** (delta - 1.0) * sg / vs


@numba.njit(cache=True)
def stribeck_force_slope(v, fc, fs, vs, delta):
    """(g(v), dg/dv) with one exponential."""
    if delta == 2.0:                       # the common case, without pow()
        q = v / vs
        e = math.exp(-q * q)
        return fc + (fs - fc) * e, -2.0 * (fs - fc) * e * q / vs
    r = abs(v / vs)
    e = math.exp(-r ** delta)
    g = fc + (fs - fc) * e
    if v == 0.0:
        return g, 0.0
    sg = 1.0 if v > 0 else -1.0
    return g, -(fs - fc) * e * delta * r ** (delta - 1.0) * sg / vs


def check_stribeck(fc: float, fs: float, vs: float, delta: float, where: str) -> None:
    """Validate Stribeck parameters, raising :class:`~lmguide.errors.InputError` naming the field."""
    from ..errors import InputError

    for name, value in (("coulomb_force_n", fc), ("static_force_n", fs),
                        ("stribeck_velocity_m_s", vs), ("stribeck_exponent", delta)):
        if not (isinstance(value, (int, float)) and math.isfinite(value) and value > 0):
            raise InputError(f"got {value!r}; expected a finite number > 0", f"{where}.{name}")
    if fs < fc:
        raise InputError(f"got {fs!r} N below coulomb_force_n = {fc!r} N; expected static >= Coulomb",
                         f"{where}.static_force_n")
