"""Identified modes named from their shapes: the measured side of the common modal result.

:class:`MeasuredModes` pairs what the curve fit identified (:class:`~.ema.ModalParameters`) with the
name each shape gets from the rigid-body motion fitted to the corner sensors (Fig. 4,
:func:`~.shape_naming.name_measured_mode`), and answers as every model's result does
(:class:`lmguide.modal.protocol.ModalModes`), so tables, reports and correlations take it alike.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .ema import ModalParameters
from .shape_naming import MeasuredModeName, name_measured_mode

__all__ = ["MeasuredModes", "name_measured_modes"]


@dataclass(frozen=True, eq=False)
class MeasuredModes:
    """Identified modes with their names.

    Attributes
    ----------
    parameters : the identified frequencies, damping ratios and complex shapes per channel
    names : each mode's name, purity, rigidity and fitted rigid-body motion
    """

    parameters: ModalParameters
    names: tuple[MeasuredModeName, ...]

    model = "measured"
    #: measured modes come from no ball-spring model
    spring_model = ""

    @property
    def freq_hz(self) -> np.ndarray:
        return self.parameters.freq_hz

    @property
    def damping_ratio(self) -> np.ndarray:
        return self.parameters.damping_ratio

    @property
    def mode_names(self) -> tuple[str, ...]:
        return tuple(n.name for n in self.names)

    @property
    def rigidity(self) -> np.ndarray:
        """(n,) share of each measured shape explained by rigid-body motion (0..1)."""
        return np.array([n.rigidity for n in self.names])

    @property
    def rigid_shapes(self) -> np.ndarray:
        """(n, 6) rigid-body motion fitted to each shape at the mass centre [m, rad per unit shape]."""
        return np.array([n.rigid_motion for n in self.names], dtype=float).reshape(-1, 6)

    def to_dict(self) -> dict:
        d = {"model": self.model, "spring_model": self.spring_model, **self.parameters.to_dict()}
        d["mode_names"] = list(self.mode_names)
        d["names"] = [n.to_dict() for n in self.names]
        return d

    def plot(self, ax=None):
        """Frequencies by name, each bar shaded by its rigid-body share (:mod:`lmguide.plotting.modal_testing`)."""
        from ...plotting.modal_testing import plot_measured_modes

        return plot_measured_modes(self, ax=ax)

    def __repr__(self) -> str:
        modes = ", ".join(f"{n} {f:.4g} Hz" for n, f in zip(self.mode_names, self.freq_hz))
        return f"MeasuredModes({modes}; {self.parameters.method})"


def name_measured_modes(parameters: ModalParameters, channels, points: dict, mass_matrix) -> MeasuredModes:
    """Name every identified mode from its shape at the sensors ``points`` (channel point -> position)."""
    names = tuple(name_measured_mode(parameters.shapes[:, k], channels, points, mass_matrix)
                  for k in range(len(parameters.freq_hz)))
    return MeasuredModes(parameters, names)
