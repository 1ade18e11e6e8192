"""The LuGre model, exactly as Eqs. (19)-(20) of the paper (Canudas de Wit et al. 1995).

    F     = sigma0 z + sigma1 dz/dt + sigma2 v                      # Eq. (19)
    dz/dt = v - |v| z / g_z(v)                                      # Eq. (20)

``z`` is the average bristle deflection [m]; the paper's ``g(v)`` (here ``g_z``) is a length, the
Stribeck force curve of :mod:`lmguide.friction.stribeck` divided by ``sigma0``:
``g_z(v) = (Fc + (Fs - Fc) exp(-|v/vs|**delta)) / sigma0`` (Canudas de Wit et al. 1995, Eqs. (2)-(4)).
The defaults are Canudas de Wit et al. (1995), Table I.

Per step, with the velocity held at ``vbar = dx / h``, Eq. (20) is linear in ``z`` and is
integrated exactly: ``z1 = zss + (z0 - zss) exp(-|dx| / g_z(vbar))`` with ``zss = sgn(vbar) g_z(vbar)``.
``dz/dt`` in Eq. (19) is evaluated from Eq. (20) at the end of the step with ``v_end``.

Slope at a reversal. At slow rates (``sigma1 dz/dt`` and ``sigma2 v`` vanish where ``v = 0``, and
``|v| << vs`` gives ``g = Fs``) Eqs. (19)-(20) reduce to ``dF/dx = sigma0 (1 - sgn(v) F / Fs)``. Just
after a reversal at force ``F_r`` the motion has the opposite sign, so the slope there is

    dF/dx = sigma0 (1 + |F_r| / Fs)

which grows with the amplitude, from ``sigma0`` for small loops towards ``2 sigma0`` near break-away
(not ``sigma0`` whatever the amplitude; checked against the closed-form branch in
``tests/experiments/friction/test_hysteresis.py``). Each branch is an exponential with the one
length ``Fs / sigma0``: ``1 + F/Fs = (1 + F_r/Fs) exp(-sigma0 s / Fs)`` a distance ``s`` back from the
reversal, and a loop between ``+-F0`` has the mean slope ``2 F0 sigma0 / (Fs ln((Fs + F0)/(Fs - F0)))``,
which falls from ``sigma0`` by a factor of about 2 between ``F0 = 0.05 Fs`` and ``0.95 Fs``. That
rigid family of loops is why a fit at one force level does not carry over to others (the paper,
Sec. 4.2): a contact whose loops soften more steeply with the force (the synthetic contact's mean
slope falls 17x from 0.2 N to 4 N) cannot be matched at more than one level by one ``sigma0``.
"""

from __future__ import annotations

import dataclasses
import math

import numba
import numpy as np

from .base import FrictionModel, check_nonnegative, check_positive
from .stribeck import check_stribeck, stribeck_force_slope

__all__ = ["LuGre", "lugre_step", "CANUDAS_1995_TABLE_I"]

#: Canudas de Wit, Olsson, Astrom, Lischinsky, IEEE TAC 40(3) 1995, Table I (with m = 1 kg).
CANUDAS_1995_TABLE_I = dict(bristle_stiffness_n_per_m=1.0e5, bristle_damping_n_s_per_m=math.sqrt(1.0e5),
                            viscous_n_s_per_m=0.4, coulomb_force_n=1.0, static_force_n=1.5,
                            stribeck_velocity_m_s=0.001, stribeck_exponent=2.0)


@dataclasses.dataclass(frozen=True)
class LuGre(FrictionModel):
    """LuGre friction, Eqs. (19)-(20).

    Parameters
    ----------
    bristle_stiffness_n_per_m
        sigma0 [N/m].
    bristle_damping_n_s_per_m
        sigma1 [N s/m].
    viscous_n_s_per_m
        sigma2 [N s/m].
    coulomb_force_n, static_force_n
        Fc and Fs of the Stribeck curve [N].
    stribeck_velocity_m_s
        vs [m/s].
    stribeck_exponent
        delta [-].
    """

    bristle_stiffness_n_per_m: float = 1.0e5
    bristle_damping_n_s_per_m: float = math.sqrt(1.0e5)
    viscous_n_s_per_m: float = 0.4
    coulomb_force_n: float = 1.0
    static_force_n: float = 1.5
    stribeck_velocity_m_s: float = 0.001
    stribeck_exponent: float = 2.0

    name = "lugre"
    fit_names = ("bristle_stiffness_n_per_m", "bristle_damping_n_s_per_m", "viscous_n_s_per_m")

    def __post_init__(self):
        check_positive(self.bristle_stiffness_n_per_m, "lugre.bristle_stiffness_n_per_m")
        check_nonnegative(self.bristle_damping_n_s_per_m, "lugre.bristle_damping_n_s_per_m")
        check_nonnegative(self.viscous_n_s_per_m, "lugre.viscous_n_s_per_m")
        check_stribeck(self.coulomb_force_n, self.static_force_n, self.stribeck_velocity_m_s,
                       self.stribeck_exponent, "lugre")

    @property
    def breakaway_force_n(self) -> float:
        return self.static_force_n

    @property
    def presliding_range_m(self) -> float:
        """Canudas de Wit et al. 1995, Property 1: |z| <= Fs / sigma0."""
        return self.static_force_n / self.bristle_stiffness_n_per_m

    def params(self) -> np.ndarray:
        return np.array([self.bristle_stiffness_n_per_m, self.bristle_damping_n_s_per_m,
                         self.viscous_n_s_per_m, self.coulomb_force_n, self.static_force_n,
                         self.stribeck_velocity_m_s, self.stribeck_exponent])



@numba.njit(cache=True)
def lugre_step(p, s, dx, h, v_end, out):
    sigma0, sigma1, sigma2, fc, fs, vs, delta = p[0], p[1], p[2], p[3], p[4], p[5], p[6]
    z0 = s[0]
    if dx == 0.0:
        z1 = z0
        dz1 = 1.0
    else:
        vbar = dx / h
        sg = 1.0 if dx > 0 else -1.0
        g, dg = stribeck_force_slope(vbar, fc, fs, vs, delta)
        gz = g / sigma0
        dgz = dg / sigma0
        zss = sg * gz
        e = math.exp(-abs(dx) / gz)
        z1 = zss + (z0 - zss) * e                          # exact solution of Eq. (20), v = vbar
        # d z1 / d(dx), including the dependence of g on vbar = dx / h
        dzss = sg * dgz / h
        de = e * (-sg / gz + abs(dx) * dgz / (h * gz * gz))
        dz1 = dzss * (1.0 - e) + (z0 - zss) * de
    out[0] = z1
    g, dg = stribeck_force_slope(v_end, fc, fs, vs, delta)
    ge = g / sigma0
    dge = dg / sigma0
    zdot = v_end - abs(v_end) * z1 / ge                    # Eq. (20) at the end of the step
    f = sigma0 * z1 + sigma1 * zdot + sigma2 * v_end       # Eq. (19)
    dfdx = (sigma0 - sigma1 * abs(v_end) / ge) * dz1
    sv = 1.0 if v_end >= 0 else -1.0
    dfdv = sigma1 * (1.0 - sv * z1 / ge + abs(v_end) * z1 * dge / (ge * ge)) + sigma2
    return f, dfdx, dfdv


LuGre.step_function = staticmethod(lugre_step)
