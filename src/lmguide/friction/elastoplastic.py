"""The elastoplastic model (Dupont, Hayward, Armstrong, Altpeter, IEEE TAC 47(5) 2002).

    F     = sigma0 z + sigma1 dz/dt + sigma2 v
    dz/dt = v (1 - alpha(z, v) z / zss(v)),    zss(v) = sgn(v) g(v) / sigma0

with ``alpha = 0`` for ``|z| <= z_ba`` or when ``sgn(z) != sgn(v)`` (purely elastic: no drift in
pre-sliding, the model's point over LuGre), ``alpha = 1`` for ``|z| >= |zss|`` and the smooth
``alpha = (1 + sin(pi (|z| - (|zss| + z_ba)/2) / (|zss| - z_ba))) / 2`` between.

Per step at constant velocity ``dx / h`` the equation is integrated in the displacement (it is
rate-independent at fixed ``g``): exactly in the elastic region (to the point ``|z| = z_ba``,
located exactly) and in ``|z| >= |zss|`` (exponential), and with classical RK4 sub-steps of at most
``(|zss| - z_ba) / 32`` in the transition region (an approximation of 4th order, stated here).
"""

from __future__ import annotations

import dataclasses
import math

import numba
import numpy as np

from ..errors import InputError
from .base import FrictionModel, check_nonnegative, check_positive
from .stribeck import check_stribeck, stribeck_force

__all__ = ["Elastoplastic", "elastoplastic_step"]


@dataclasses.dataclass(frozen=True)
class Elastoplastic(FrictionModel):
    """Elastoplastic friction (Dupont et al. 2002).

    Parameters
    ----------
    bristle_stiffness_n_per_m, bristle_damping_n_s_per_m, viscous_n_s_per_m
        sigma0 [N/m], sigma1 [N s/m], sigma2 [N s/m], as in LuGre.
    coulomb_force_n, static_force_n, stribeck_velocity_m_s, stribeck_exponent
        The Stribeck curve g(v).
    breakaway_displacement_m
        z_ba [m]: the purely elastic range of z, 0 <= z_ba < Fc / sigma0.
    """

    bristle_stiffness_n_per_m: float = 1.0e5
    bristle_damping_n_s_per_m: float = math.sqrt(1.0e5)
    viscous_n_s_per_m: float = 0.4
    coulomb_force_n: float = 1.0
    static_force_n: float = 1.5
    stribeck_velocity_m_s: float = 0.001
    stribeck_exponent: float = 2.0
    breakaway_displacement_m: float = 5.0e-6

    name = "elastoplastic"
    fit_names = ("bristle_stiffness_n_per_m", "bristle_damping_n_s_per_m", "viscous_n_s_per_m",
                 "breakaway_displacement_m")

    def __post_init__(self):
        check_positive(self.bristle_stiffness_n_per_m, "elastoplastic.bristle_stiffness_n_per_m")
        check_nonnegative(self.bristle_damping_n_s_per_m, "elastoplastic.bristle_damping_n_s_per_m")
        check_nonnegative(self.viscous_n_s_per_m, "elastoplastic.viscous_n_s_per_m")
        check_stribeck(self.coulomb_force_n, self.static_force_n, self.stribeck_velocity_m_s,
                       self.stribeck_exponent, "elastoplastic")
        zba = check_nonnegative(self.breakaway_displacement_m, "elastoplastic.breakaway_displacement_m")
        zmin = self.coulomb_force_n / self.bristle_stiffness_n_per_m
        if zba >= zmin:
            raise InputError(f"got {zba!r} m; expected below coulomb_force_n / bristle_stiffness_n_per_m"
                             f" = {zmin:.4g} m", "elastoplastic.breakaway_displacement_m")

    @property
    def breakaway_force_n(self) -> float:
        return self.static_force_n

    @property
    def presliding_range_m(self) -> float:
        return self.static_force_n / self.bristle_stiffness_n_per_m

    def params(self) -> np.ndarray:
        return np.array([self.bristle_stiffness_n_per_m, self.bristle_damping_n_s_per_m,
                         self.viscous_n_s_per_m, self.coulomb_force_n, self.static_force_n,
                         self.stribeck_velocity_m_s, self.stribeck_exponent,
                         self.breakaway_displacement_m])



@numba.njit(cache=True)
def _alpha(u, zba, zmax):
    """alpha as a function of u = sgn(v) z (Dupont et al. 2002, Eq. (7))."""
    if u <= zba:
        return 0.0
    if u >= zmax:
        return 1.0
    return 0.5 * (1.0 + math.sin(math.pi * (u - 0.5 * (zmax + zba)) / (zmax - zba)))


@numba.njit(cache=True)
def _dudxi(u, zba, zmax):
    return 1.0 - _alpha(u, zba, zmax) * u / zmax


@numba.njit(cache=True)
def elastoplastic_step(p, s, dx, h, v_end, out):
    sigma0, sigma1, sigma2, fc, fs, vs, delta, zba = p[0], p[1], p[2], p[3], p[4], p[5], p[6], p[7]
    z0 = s[0]
    dz1 = 1.0
    if dx == 0.0:
        z1 = z0
    else:
        sg = 1.0 if dx > 0 else -1.0
        zmax = stribeck_force(dx / h, fc, fs, vs, delta) / sigma0
        u = sg * z0
        xi = abs(dx)
        if u < zba:                                   # elastic: du/dxi = 1, exact
            take = min(xi, zba - u)
            u += take
            xi -= take
        if xi > 0.0 and u < zmax:                     # transition: RK4 sub-steps
            nsub = int(math.ceil(xi / ((zmax - zba) / 32.0)))
            if nsub < 1:
                nsub = 1
            hh = xi / nsub
            for _ in range(nsub):
                k1 = _dudxi(u, zba, zmax)
                k2 = _dudxi(u + 0.5 * hh * k1, zba, zmax)
                k3 = _dudxi(u + 0.5 * hh * k2, zba, zmax)
                k4 = _dudxi(u + hh * k3, zba, zmax)
                u += hh * (k1 + 2 * k2 + 2 * k3 + k4) / 6.0
            xi = 0.0
        if xi > 0.0:                                  # |z| >= zmax: exact exponential decay to zmax
            u = zmax + (u - zmax) * math.exp(-xi / zmax)
        z1 = sg * u
        dz1 = _dudxi(u, zba, zmax)
    out[0] = z1
    if v_end != 0.0:
        sv = 1.0 if v_end > 0 else -1.0
        zm_e = stribeck_force(v_end, fc, fs, vs, delta) / sigma0
        a = _alpha(sv * z1, zba, zm_e)
        zdot = v_end * (1.0 - a * sv * z1 / zm_e)
        dzdot_dv = 1.0 - a * sv * z1 / zm_e
    else:
        zdot = 0.0
        dzdot_dv = 1.0
    f = sigma0 * z1 + sigma1 * zdot + sigma2 * v_end
    return f, sigma0 * dz1, sigma1 * dzdot_dv + sigma2


Elastoplastic.step_function = staticmethod(elastoplastic_step)
