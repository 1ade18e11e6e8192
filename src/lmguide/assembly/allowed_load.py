"""An axis statics that, past a contact law's hard limit, names where the load came from and the largest
part of it the carriages' balls carry (:mod:`lmguide.ballset.allowed_load` for one carriage)."""

from __future__ import annotations

from collections.abc import Callable

import numpy as np

from ..ballset.allowed_load import components_text, within_limits
from .description import Axis, LoadCase, x_load_error, x_load_unbalanced
from .statics import AxisStatics, solve_axis_load

__all__ = ["solve_axis_within_limits", "solve_load_case_within_limits"]


def solve_axis_within_limits(axis: Axis, fixed, part, *, field: str, balls=None, name: str = "load",
                             describe: Callable[[float], str] | None = None) -> AxisStatics:
    """:func:`~lmguide.assembly.solve_axis_load` under ``fixed + part`` (generalized loads (6,) at the axis's
    mass centre); past a hard validity limit the :class:`~lmguide.contact.validity.ValidityError` names
    ``field`` (where ``part`` was given) and the largest part of ``part`` that is valid on top of ``fixed``.
    ``describe(s)`` words the part ``s`` of ``part`` as the user gave it (default: its components at the
    mass centre).
    """
    fixed, part = np.asarray(fixed, dtype=float), np.asarray(part, dtype=float)
    describe = (lambda s: components_text(s * part, ("Fx", "Fy", "Fz", "Mx", "My", "Mz"))) if describe is None else describe
    without = "the load case without it" if np.any(fixed) else "the preload"
    return within_limits(lambda s: solve_axis_load(axis, fixed + s * part, balls=balls, name=name), describe,
                         field=field, without=without)


def solve_load_case_within_limits(axis: Axis, load_case=None, *, balls=None) -> AxisStatics:
    """:func:`~lmguide.assembly.solve_axis` under a load case of ``axis`` (default: its first); past a hard
    validity limit the refusal names the load case's table (``axis.load_cases[i]``) and the largest part of
    it that is valid."""
    lc = load_case if isinstance(load_case, LoadCase) else axis.load_case(load_case)
    f = axis.generalized_load(lc)
    if axis.drive is None and x_load_unbalanced(f):
        raise x_load_error(axis, lc)  # named by the load case's entry that pushes along x
    i = next((k for k, c in enumerate(axis.load_cases) if c.name == lc.name), None)
    field = f"axis.load_cases[{i}]" if i is not None else "load_case"

    def describe(s):
        return f"load case {lc.name!r}" if s == 1.0 else ""  # the part: a fraction of every load of the case

    return solve_axis_within_limits(axis, np.zeros(6), f, field=field, balls=balls,
                                    name=lc.name, describe=describe)
