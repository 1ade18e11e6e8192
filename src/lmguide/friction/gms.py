"""The generalized Maxwell-slip (GMS) model (Al-Bender, Lampaert, Swevers, IEEE TAC 50(11) 2005).

N elements share the displacement; element ``i`` has stiffness ``k_i`` [N/m] and weight
``alpha_i`` (sum 1). A sticking element follows the spring, ``dF_i/dt = k_i v``, until
``|F_i|`` reaches ``alpha_i s(v)``; it then slips, ``dF_i/dt = C (sgn(v) alpha_i - F_i / s(v))``
(written here in the odd-symmetric form; for v > 0 it is the published
``sgn(v) C (alpha_i - F_i / s(v))``), and sticks again when the velocity reverses.
``s(v)`` is the Stribeck curve of :mod:`lmguide.friction.stribeck` and ``C`` [N/s] the attraction
parameter (how fast a slipping element's force follows s(v)). F = sum_i F_i + sigma2 v.

Per step the velocity is the trapezoidal rule's linear one, ``v(t) = v0 + (v_end - v0) t / h``
with ``v0 = 2 dx / h - v_end`` (``vbar = dx / h`` held when that is not one-signed, as on a
prescribed path). A sticking element is exact (``F_i + k_i d(t)``); its stick-to-slip time is the
root of ``F_i + k_i d(t) = sgn(v) alpha_i s(v(t))`` in the step (secant method in a bracket), so
the limit is taken at the velocity of the switch; a slipping element relaxes exponentially with
``s`` frozen at the velocity of the middle of its slipping interval (second order). Velocity
reversals fall on step boundaries (the kernels split a step at a reversal).
"""

from __future__ import annotations

import dataclasses
import math

import numba
import numpy as np

from ..errors import InputError
from .base import FrictionModel, check_nonnegative, check_positive
from .maxwell_slip import _as_vector
from .stribeck import check_stribeck, stribeck_force, stribeck_force_slope

__all__ = ["GeneralizedMaxwellSlip", "gms_step"]


@dataclasses.dataclass(frozen=True)
class GeneralizedMaxwellSlip(FrictionModel):
    """GMS friction with N elements.

    Parameters
    ----------
    stiffnesses_n_per_m
        k_i [N/m].
    weights
        alpha_i [-], > 0, normalised to sum to 1.
    coulomb_force_n, static_force_n, stribeck_velocity_m_s, stribeck_exponent
        The Stribeck curve s(v) [N].
    attraction_n_per_s
        C [N/s].
    viscous_n_s_per_m
        sigma2 [N s/m].
    """

    stiffnesses_n_per_m: tuple = (1.0e5,)
    weights: tuple = (1.0,)
    coulomb_force_n: float = 1.0
    static_force_n: float = 1.5
    stribeck_velocity_m_s: float = 0.001
    stribeck_exponent: float = 2.0
    attraction_n_per_s: float = 1.0e3
    viscous_n_s_per_m: float = 0.0

    name = "gms"
    fit_names = ("attraction_n_per_s", "viscous_n_s_per_m", "coulomb_force_n", "static_force_n")

    def __post_init__(self):
        k = _as_vector(self.stiffnesses_n_per_m, "gms.stiffnesses_n_per_m")
        a = np.asarray(_as_vector(self.weights, "gms.weights"))
        if len(a) != len(k):
            raise InputError(f"got {len(a)} weights for {len(k)} stiffnesses; expected equal lengths",
                             "gms.weights")
        object.__setattr__(self, "stiffnesses_n_per_m", k)
        object.__setattr__(self, "weights", tuple(float(x) for x in a / a.sum()))
        check_stribeck(self.coulomb_force_n, self.static_force_n, self.stribeck_velocity_m_s,
                       self.stribeck_exponent, "gms")
        check_positive(self.attraction_n_per_s, "gms.attraction_n_per_s")
        check_nonnegative(self.viscous_n_s_per_m, "gms.viscous_n_s_per_m")

    @property
    def n_elements(self) -> int:
        return len(self.stiffnesses_n_per_m)

    @property
    def breakaway_force_n(self) -> float:
        return self.static_force_n

    @property
    def initial_stiffness_n_per_m(self) -> float:
        return float(np.sum(self.stiffnesses_n_per_m))

    @property
    def presliding_range_m(self) -> float:
        return float(np.max(np.asarray(self.weights) * self.static_force_n / np.asarray(self.stiffnesses_n_per_m)))

    def params(self) -> np.ndarray:
        return np.concatenate(([self.viscous_n_s_per_m, self.n_elements, self.coulomb_force_n,
                                self.static_force_n, self.stribeck_velocity_m_s, self.stribeck_exponent,
                                self.attraction_n_per_s], self.stiffnesses_n_per_m, self.weights))

    def initial_state(self) -> np.ndarray:
        """Element forces F_i then slip flags (0 stuck, +1/-1 slipping in that direction)."""
        return np.zeros(2 * self.n_elements)


@numba.njit(cache=True)
def gms_step(p, s, dx, h, v_end, out):
    sigma2 = p[0]
    n = int(p[1])
    fc, fs, vs, delta, c = p[2], p[3], p[4], p[5], p[6]
    f = 0.0
    kstick = 0.0
    if dx == 0.0:
        for i in range(2 * n):
            out[i] = s[i]
        for i in range(n):
            f += s[i]
            if s[n + i] == 0.0:
                kstick += p[7 + i]
        return f + sigma2 * v_end, kstick, sigma2
    sg = 1.0 if dx > 0 else -1.0
    # the velocity over the step is linear (trapezoidal rule): v(t) = v0 + (v_end - v0) t / h
    v0 = 2.0 * dx / h - v_end
    if v0 * sg < 0.0 or v_end * sg < 0.0:              # not one-signed (a prescribed path): hold vbar
        v0 = dx / h
        ve = dx / h
    else:
        ve = v_end
    acc = (ve - v0) / h
    s_end = stribeck_force(ve, fc, fs, vs, delta)
    # slipping over the whole step: s at the mid-step velocity (v0 + v_end) / 2 = dx / h
    s_full, ds_full = stribeck_force_slope(dx / h, fc, fs, vs, delta)
    e_full = math.exp(-c * h / s_full)
    for i in range(n):
        k = p[7 + i]
        a = p[7 + n + i]
        fi = s[i]
        flag = s[n + i]
        tau = h
        if flag != 0.0 and flag != sg:
            flag = 0.0                                 # velocity reversed: the element sticks
        if flag == 0.0:
            trial = fi + k * dx
            if sg * trial <= a * s_end:
                fi = trial
                kstick += k
            else:
                # stick-to-slip time: fi + k d(t) = sg a s(v(t)), d(t) = v0 t + acc t^2 / 2,
                # by the secant method from the bracket [0, h] (the residual changes sign there)
                lo = 0.0
                rlo = sg * fi - a * stribeck_force(v0, fc, fs, vs, delta)
                if rlo >= 0.0:                         # already beyond the limit: slips now
                    tau = 0.0
                else:
                    hi = h
                    rhi = sg * trial - a * s_end
                    tau = h * rlo / (rlo - rhi)
                    for _ in range(30):
                        vt = v0 + acc * tau
                        r = sg * (fi + k * (v0 * tau + 0.5 * acc * tau * tau)) - a * stribeck_force(vt, fc, fs, vs, delta)
                        if r < 0.0:
                            lo = tau
                            rlo = r
                        else:
                            hi = tau
                            rhi = r
                        if abs(r) <= 1e-14 * a * fs or hi - lo <= 1e-15 * h:
                            break
                        tau = lo + (hi - lo) * rlo / (rlo - rhi)
                        if not (lo < tau < hi):
                            tau = 0.5 * (lo + hi)
                    fi = fi + k * (v0 * tau + 0.5 * acc * tau * tau)
                flag = sg
        else:
            tau = 0.0
        if tau == 0.0:                                 # slipping over the whole step
            rel = fi - sg * a * s_full
            fi = sg * a * s_full + rel * e_full
            # its dependence on dx through s(dx / h), for the Newton iteration on the step
            kstick += (sg * a * (1.0 - e_full) + rel * e_full * c * h / (s_full * s_full)) * ds_full / h
        elif tau < h:                                  # slipping over [tau, h]: exponential relaxation
            s_mid = stribeck_force(v0 + acc * 0.5 * (tau + h), fc, fs, vs, delta)    # midpoint in time
            fi = sg * a * s_mid + (fi - sg * a * s_mid) * math.exp(-c * (h - tau) / s_mid)
        out[i] = fi
        out[n + i] = flag
        f += fi
    return f + sigma2 * v_end, kstick, sigma2


GeneralizedMaxwellSlip.step_function = staticmethod(gms_step)
