"""Force levels of the virtual friction tests, scaled to a model's break-away force.

A hysteresis or first-mode test is about pre-sliding, so its force amplitudes belong below the force at
which the carriage breaks away and slides. The paper's levels (Yi et al. 2007, Sec. 4, Fig. 9: 0.2 to
4.5 N) are set for its own carriage, which breaks away near 4.2 N; for another contact they need not
span its pre-sliding range, and lmguide takes the levels as fixed shares of that contact's own break-away force
(:attr:`FrictionModel.breakaway_force_n`), 5 % to 90 %: from small loops, where the contact is nearly
linear, to short of gross sliding. The shares are lmguide's choice, not a standard's.
"""

from __future__ import annotations

import math

from ..errors import InputError
from .base import FrictionModel

__all__ = ["BREAKAWAY_SHARES", "breakaway_force_levels", "breakaway_levels_text"]

#: Force amplitudes of the tests, as shares of the model's break-away force (see the module docstring).
BREAKAWAY_SHARES = (0.05, 0.15, 0.35, 0.6, 0.9)


def breakaway_force_levels(model: FrictionModel, shares=BREAKAWAY_SHARES, *,
                           field: str = "force_amplitudes_n") -> tuple[float, ...]:
    """The force amplitudes ``shares`` x the break-away force of ``model`` [N], in increasing order.

    ``field`` names the input a caller gives instead (its levels), for the message where the model has no
    positive, finite break-away force to scale by.
    """
    fb = float(model.breakaway_force_n)
    if not (math.isfinite(fb) and fb > 0):
        raise InputError(f"the {model.name} model's break-away force is {fb:g} N, so force levels cannot be taken "
                         "as shares of it; give the force levels", field)
    if not shares or any(not (0 < s < 1) for s in shares):
        raise InputError(f"got shares {tuple(shares)!r}; expected shares of the break-away force between 0 and 1, "
                         "exclusive", "shares")
    # 12 significant digits: the product's last-bit noise (0.15 x 9 N = 1.3499999999999999) kept out of outputs
    return tuple(float(f"{s * fb:.12g}") for s in sorted(shares))


def breakaway_levels_text(model: FrictionModel, shares=BREAKAWAY_SHARES) -> str:
    """Where :func:`breakaway_force_levels` levels come from, in words."""
    pct = ", ".join(f"{100 * s:g}" for s in sorted(shares))
    return f"{pct} % of the {model.name} model's break-away force {float(model.breakaway_force_n):.4g} N"
