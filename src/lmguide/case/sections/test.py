"""``[test]``: the modal test of the case, run virtually (:mod:`lmguide.experiments.modal_testing`).

Defaults are those of the paper's test (Sec. 2): a 0 to 3.2 kHz swept sine at 5 Hz/s, 8192 Hz
sampling, four top-corner tri-axial sensors. The damping values and the linear stand-in for
friction in x are assumed where the case does not give them (the paper reports neither).
"""

from __future__ import annotations

from ...errors import CaseError
from ..schema import Field, Section, register_section

__all__ = ["TEST"]

def _check(v) -> None:
    if "sweep_rate" in v and "sweep_rate_hz_per_s" in v:
        raise CaseError("give sweep_rate or sweep_rate_hz_per_s, not both", v.path)
    for k in v["excitation"] or {}:
        if k not in ("x", "y", "z"):
            raise CaseError(f"got direction {k!r}; allowed: x, y, z", f"{v.path}.excitation")


TEST = register_section(Section(
    "test", "The modal test: shaker sweep, sampling, sensors, excitation points, damping.",
    "lmguide virtual-test (and the report's virtual FRFs)",
    fields=(
        Field("sample_rate", "quantity", "frequency", default=None, minimum=0.0, open_bounds=True,
              doc="sampling rate [Hz]; default: 2.56 x the sweep stop (the usual analyser ratio) rounded up to "
                  "a power of two"),
        Field("force", "quantity", "force", default=1.0, minimum=0.0, open_bounds=True,
              doc="shaker force amplitude [N]"),
        Field("sweep_start", "quantity", "frequency", default=0.0, minimum=0.0, doc="sweep start [Hz]"),
        Field("sweep_stop", "quantity", "frequency", default=None, minimum=0.0, open_bounds=True,
              doc="sweep stop [Hz]; default: 1.5 x the case's highest rigid-model mode, rounded up to 100 Hz"),
        Field("sweep_rate", "quantity", "frequency_rate", default=5.0, minimum=0.0, open_bounds=True,
              doc="sweep rate [Hz/s] (the paper's 5 Hz/s)"),
        Field("sweep_rate_hz_per_s", "number", minimum=0.0, open_bounds=True,
              doc="sweep rate as a bare number in Hz/s (older spelling of sweep_rate)"),
        Field("damping_ratio", "number", default=0.02, minimum=0.0, maximum=1.0,
              doc="modal damping ratio of the elastic modes (assumed 0.02 where not given)"),
        Field("x_mode_freq", "quantity", "frequency", default=None, minimum=0.0, open_bounds=True,
              doc="frequency of a linear stand-in for friction in x [Hz] (the first x mode you measured); "
                  "without it (and without a friction model) x is not tested"),
        Field("x_mode_damping", "number", default=0.05, minimum=0.0, maximum=1.0, open_bounds=True,
              doc="damping ratio of that stand-in (assumed 0.05)"),
        Field("box_size", "vector", "length", doc="box whose top corners carry the sensors [m]"),
        Field("sensors", "vectors", "length", doc="sensor positions by name, [x, y, z] from the mass centre [m]"),
        Field("excitation", "vectors", "length", doc="shaker points by direction x, y, z [m]"),
    ),
    check=_check,
))
