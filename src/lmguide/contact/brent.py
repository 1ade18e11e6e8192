"""Brent's root finder, scipy's ``brentq`` step for step, without importing ``scipy.optimize``.

``import scipy.optimize`` takes about a second (it loads every optimiser), and the Hertz contact
law needs one scalar root per contact; this is the algorithm of scipy's C ``brentq``
(scipy/optimize/Zeros/brentq.c: R. P. Brent, Algorithms for Minimization Without Derivatives, 1973,
Ch. 4, in Charles Harris's formulation) written with the same floating-point operations in the
same order, so its root is bit for bit scipy's (tests/contact/test_brent.py checks that against
``scipy.optimize.brentq`` itself).
"""

from __future__ import annotations

import math

__all__ = ["brentq"]


def brentq(f, xa: float, xb: float, *, xtol: float = 2e-12, rtol: float = 8.881784197001252e-16,
           maxiter: int = 100) -> float:
    """A root of ``f`` in ``[xa, xb]`` (``f(xa)`` and ``f(xb)`` of opposite signs), as ``scipy.optimize.brentq``.

    Raises
    ------
    ValueError
        If ``f`` has the same sign at both ends, or the tolerances are not positive.
    RuntimeError
        If ``maxiter`` iterations do not converge.
    """
    if not xtol > 0:
        raise ValueError(f"xtol too small ({xtol:g} <= 0)")
    if rtol < 4 * 2.220446049250313e-16:
        raise ValueError(f"rtol too small ({rtol:g} < {4 * 2.220446049250313e-16:g})")
    xpre, xcur = float(xa), float(xb)
    xblk = fblk = spre = scur = 0.0
    fpre = float(f(xpre))
    fcur = float(f(xcur))
    if fpre == 0:
        return xpre
    if fcur == 0:
        return xcur
    if math.copysign(1.0, fpre) == math.copysign(1.0, fcur):
        raise ValueError("f(a) and f(b) must have different signs")
    for _ in range(maxiter):
        if fpre != 0 and fcur != 0 and math.copysign(1.0, fpre) != math.copysign(1.0, fcur):
            xblk = xpre
            fblk = fpre
            spre = scur = xcur - xpre
        if abs(fblk) < abs(fcur):
            xpre, xcur, xblk = xcur, xblk, xcur
            fpre, fcur, fblk = fcur, fblk, fcur
        delta = (xtol + rtol * abs(xcur)) / 2
        sbis = (xblk - xcur) / 2
        if fcur == 0 or abs(sbis) < delta:
            return xcur
        if abs(spre) > delta and abs(fcur) < abs(fpre):
            if xpre == xblk:
                stry = -fcur * (xcur - xpre) / (fcur - fpre)  # interpolate
            else:
                dpre = (fpre - fcur) / (xpre - xcur)  # extrapolate
                dblk = (fblk - fcur) / (xblk - xcur)
                stry = -fcur * (fblk * dblk - fpre * dpre) / (dblk * dpre * (fblk - fpre))
            if 2 * abs(stry) < min(abs(spre), 3 * abs(sbis) - delta):
                spre = scur  # good short step
                scur = stry
            else:
                spre = sbis  # bisect
                scur = sbis
        else:
            spre = sbis  # bisect
            scur = sbis
        xpre = xcur
        fpre = fcur
        if abs(scur) > delta:
            xcur += scur
        else:
            xcur += delta if sbis > 0 else -delta
        fcur = float(f(xcur))
    raise RuntimeError(f"brentq: no convergence in {maxiter} iterations")
