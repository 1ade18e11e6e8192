"""How the fitted values of ``yi2007.toml`` were obtained (run: ``python -m lmguide.parameters.fit_yi2007``).

The paper's Table 2 Theory column (Eqs. 13-18) has five frequencies. What the text does not give
and no catalogue fixes is fitted to them, five values for five frequencies:

* the contact stiffness factor (the stiffness the Table implies, relative to the contact law at the
  stated 7 um preload),
* Jx, Jy, Jz of block + payload,
* the height of the rows below the mass centre (payload height is not given).

Everything else (mass 2.50 kg, 14 balls per row, 7 um preload: paper; ball, grooves, pitch, row
spacing, contact angle: assumed) is held. The FEM I column is *not* used: lmguide's rigid model
predicts it from the same inputs.
"""

from __future__ import annotations

import dataclasses
import math

import numpy as np

from ..case import RigidBody
from ..errors import CaseError
from ..ballset import solve_equilibrium
from .paper_data import paper_data
from ..modal.closed_form import closed_form_modes, paper_layout, row_stiffness_per_length

__all__ = ["PAPER_THEORY_HZ", "fit_yi2007", "apply_fit"]

#: Table 2, Theory column [Hz] (paper), from the paper's data file.
PAPER_THEORY_HZ = paper_data().column("theory")


def apply_fit(case, factor: float, jx: float, jy: float, jz: float, depth_shift: float):
    """``case`` with the five fitted values set (``depth_shift`` moves every row in z) [SI]."""
    rows = tuple(dataclasses.replace(r, z=r.z + depth_shift) for r in case.rows)
    body = RigidBody(case.body.mass, ((jx, 0.0, 0.0), (0.0, jy, 0.0), (0.0, 0.0, jz)))
    return case.replace(rows=rows, body=body, contact_stiffness_factor=factor)


def fit_yi2007(case):
    """Fit the five values exactly; returns (fitted case, dict of values, dict of residuals in %).

    The closed form separates, so the fit is a sequence of exact steps, not a search:
    bouncing (Eq. 13) fixes the stiffness factor (the preload split K1/K2 of Eq. A3 does not depend
    on it); pitching (14) fixes Jy; yawing (15) fixes Jz; the product of the rolling pair's
    frequencies fixes Jx (det of Eq. 17 does not depend on the rows' height b) and their sum then
    fixes b (a quadratic; the root with the mass centre above the rows is taken).

    Raises
    ------
    CaseError
        If the inertias the Table implies are not those of a real body (J1 + J2 < J3).
    """
    w2 = {k: (2 * math.pi * f) ** 2 for k, f in PAPER_THEORY_HZ.items()}
    eq = solve_equilibrium(case)
    geo = paper_layout(case, row_stiffness_per_length(case, eq))
    if geo is None:
        raise CaseError("the fit needs the paper's symmetric 4-row layout", "rows")
    M = case.body.mass
    s, c = math.sin(geo.beta), math.cos(geo.beta)
    kz = 2 * geo.L * (geo.K1 + geo.K2 * s**2)  # Eq. (13) numerator
    factor = case.contact_stiffness_factor * w2["bouncing"] * M / kz
    scale = factor / case.contact_stiffness_factor
    K1, K2, L = geo.K1 * scale, geo.K2 * scale, geo.L
    jy = L**3 * (K1 + K2 * s**2) / (6 * w2["pitching"])  # Eq. (14)
    jz = K2 * L**3 * c**2 / (6 * w2["yawing"])  # Eq. (15)
    p1 = 2 * K2 * L * c**2  # Eq. (18)
    p2_0 = -K2 * L * geo.c2 * math.sin(2 * geo.beta)  # p2, p3 at b = 0
    p3_0 = 2 * L * (K1 * geo.c1**2 + K2 * geo.c2**2 * s**2)
    jx = (p1 * p3_0 - p2_0**2) / (M * w2["rolling"] * w2["high_rolling"])  # det of Eq. (17)
    p3 = jx * (w2["rolling"] + w2["high_rolling"] - p1 / M)  # trace of Eq. (17)
    # p3(b) = 2 L K2 c^2 b^2 - 2 L K2 c2 sin(2 beta) b + p3_0
    roots = np.roots([2 * L * K2 * c**2, -2 * L * K2 * geo.c2 * math.sin(2 * geo.beta), p3_0 - p3])
    roots = roots[np.isreal(roots)].real
    if roots.size == 0 or roots.max() <= 0:
        raise CaseError("no row height reproduces the rolling pair of Table 2", "rows.z")
    depth = float(roots.max())
    values = {"contact_stiffness_factor": factor, "jx": jx, "jy": jy, "jz": jz,
              "depth_shift_m": -(depth - geo.b)}
    fitted = apply_fit(case, factor, jx, jy, jz, values["depth_shift_m"])  # validates J1 + J2 >= J3
    f = closed_form_modes(fitted).by_name()
    res = {k: 100 * (f[k] / v - 1) for k, v in PAPER_THEORY_HZ.items()}
    return fitted, values, res


if __name__ == "__main__":  # pragma: no cover
    from . import get_case

    case = get_case("yi2007")
    fitted, values, res = fit_yi2007(case)
    for k, v in values.items():
        print(f"{k:26s} {v:.6g}")
    print("row z after the fit [mm]:", [round(r.z * 1e3, 4) for r in fitted.rows])
    print("residual vs Theory [%]:", {k: round(v, 5) for k, v in res.items()})
