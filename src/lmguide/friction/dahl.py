"""Dahl's model (Dahl 1968; Dahl 1976, AIAA J. 14(12) 1675-1682).

    dF/dx = sigma0 |1 - F sgn(v) / Fc|**alpha  sgn(1 - F sgn(v) / Fc)

Rate-independent: the force depends on the path of x only. With ``w = 1 - F s / Fc`` and ``s``
the sign of the motion, ``dw/d|x| = -(sigma0 / Fc) w**alpha``, which integrates in closed form
over any monotone displacement increment ``xi = |dx|``:

    alpha == 1:  w1 = w0 exp(-sigma0 xi / Fc)
    alpha != 1:  w1 = (w0**(1-alpha) - (1 - alpha) sigma0 xi / Fc)**(1/(1-alpha))   (>= 0)

so the per-step update is exact (no truncation error).
"""

from __future__ import annotations

import dataclasses
import math

import numba
import numpy as np

from .base import FrictionModel, check_positive

__all__ = ["Dahl", "dahl_step"]


@dataclasses.dataclass(frozen=True)
class Dahl(FrictionModel):
    """Dahl friction.

    Parameters
    ----------
    stiffness_n_per_m
        Rest stiffness sigma0 = dF/dx at F = 0 [N/m].
    coulomb_force_n
        Coulomb force Fc [N]: the force approached in sliding.
    exponent
        Shape exponent alpha [-] (1 in most uses).
    """

    stiffness_n_per_m: float = 1.0e5
    coulomb_force_n: float = 1.0
    exponent: float = 1.0

    name = "dahl"
    rate_independent = True
    fit_names = ("stiffness_n_per_m", "coulomb_force_n")

    def __post_init__(self):
        check_positive(self.stiffness_n_per_m, "dahl.stiffness_n_per_m")
        check_positive(self.coulomb_force_n, "dahl.coulomb_force_n")
        check_positive(self.exponent, "dahl.exponent")

    @property
    def breakaway_force_n(self) -> float:
        return self.coulomb_force_n

    @property
    def presliding_range_m(self) -> float:
        return self.coulomb_force_n / self.stiffness_n_per_m

    def params(self) -> np.ndarray:
        return np.array([self.stiffness_n_per_m, self.coulomb_force_n, self.exponent])



@numba.njit(cache=True)
def dahl_step(p, s, dx, h, v_end, out):
    sigma0, fc, alpha = p[0], p[1], p[2]
    f0 = s[0]
    if dx == 0.0:
        out[0] = f0
        w = max(1.0 - f0 * (1.0 if v_end >= 0 else -1.0) / fc, 0.0)
        return f0, sigma0 * (w if alpha == 1.0 else w ** alpha), 0.0
    sg = 1.0 if dx > 0 else -1.0
    w0 = max(1.0 - f0 * sg / fc, 0.0)
    xi = abs(dx)
    if alpha == 1.0:
        w1 = w0 * math.exp(-sigma0 * xi / fc)
    else:
        base = w0 ** (1.0 - alpha) - (1.0 - alpha) * sigma0 * xi / fc
        if alpha < 1.0:
            w1 = max(base, 0.0) ** (1.0 / (1.0 - alpha))
        else:
            w1 = base ** (1.0 / (1.0 - alpha)) if w0 > 0.0 else 0.0
    f1 = sg * fc * (1.0 - w1)
    out[0] = f1
    return f1, sigma0 * (w1 if alpha == 1.0 else w1 ** alpha), 0.0


Dahl.step_function = staticmethod(dahl_step)
