"""The one interface every modal result shares: closed form, rigid, solid and measured modes.

A result of any model answers the same questions the same way, so a table, a report section or a
test-analysis correlation (MAC) takes any of them:

- ``model`` : which model made it (``closed_form``, ``rigid``, ``solid``, ``measured``, ...)
- ``spring_model`` : the ball springs it used (``tangent``, ``normal``; ``""`` for measured modes)
- ``freq_hz`` : (n,) natural frequencies, ascending [Hz]
- ``mode_names`` : (n,) names from the shapes (:data:`lmguide.modal.naming.MODE_NAMES`, ``free_*``)
- ``rigid_shapes`` : (n, 6) each mode's rigid-body motion at the mass centre ``(x, y, z, rx, ry, rz)``
  [m, rad per unit modal amplitude]
- ``to_dict()`` : a JSON-ready dict (what ``--json`` prints)
- ``plot(ax=None)`` : draws on ``ax`` (a new figure when None) and returns the matplotlib Axes
"""

from __future__ import annotations

from typing import Protocol, runtime_checkable

import numpy as np

__all__ = ["ModalModes"]


@runtime_checkable
class ModalModes(Protocol):
    """What every modal result offers (see the module docstring)."""

    @property
    def model(self) -> str: ...

    @property
    def spring_model(self) -> str: ...

    @property
    def freq_hz(self) -> np.ndarray: ...

    @property
    def mode_names(self) -> tuple[str, ...]: ...

    @property
    def rigid_shapes(self) -> np.ndarray: ...

    def to_dict(self) -> dict: ...

    def plot(self, ax=None): ...
