"""Friction experiments, virtually and from records (the paper, Sec. 4).

- :mod:`.loops` : loop metrics (mean slope, loop area, drift, break-away, one-DOF frequency),
- :mod:`.hysteresis` : the hysteresis tests of Figs. 9 and 10 run on a model,
- :mod:`.first_mode` : describing function and the first mode against force level (Table 1),
- :mod:`.records` : the CSV record format and its reader,
- :mod:`.identify` : least-squares and NNLS identification with identifiability reports,
- :mod:`.carry_over` : the paper's test of a fit at 0.5 N carried over to the other forces.
"""

import importlib

#: each public name and the module it lives in: imported on first use, so that a command pays only
#: for what it uses (identification pulls in scipy.optimize and scipy.signal)
_WHERE = {"CarryOver": "carry_over", "carry_over": "carry_over",
          "describing_function": "first_mode", "first_mode_vs_force": "first_mode",
          "resonance_time_domain": "first_mode",
          "force_sweep": "hysteresis", "frequency_sweep": "hysteresis", "hysteresis_test": "hysteresis",
          "FitResult": "identify", "fit_gms": "identify", "fit_maxwell_slip": "identify", "fit_model": "identify",
          "predict_force": "identify",
          "loop_metrics": "loops", "one_dof_frequency_hz": "loops",
          "Record": "records", "read_record": "records", "write_record": "records"}

__all__ = list(_WHERE)


def __getattr__(name):
    if name in _WHERE:
        value = getattr(importlib.import_module(f"{__name__}.{_WHERE[name]}"), name)
        globals()[name] = value
        return value
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")


def __dir__():
    return sorted(set(globals()) | set(_WHERE))
