"""The paper's measured and modelled frequencies, typed once in ``yi2007_table1.toml`` and read here.

Yi et al. (2007): Table 1 (measured modes by excitation direction, the 0~74 Hz first mode), Table 2
(Experiment, Theory, FEM I, FEM II columns) and the 38 Hz first mode of Sec. 4.1. Every module that
shows or fits against the paper's values (the Table 2 reproduction, the yi2007 fit, the friction
figures, the calibration targets) reads them from this one file.
"""

from __future__ import annotations

import tomllib
from dataclasses import dataclass
from functools import lru_cache
from importlib import resources

__all__ = ["PaperData", "paper_data", "TABLE2_MODES"]

#: Modes of Table 2 in the paper's order.
TABLE2_MODES = ("rolling", "yawing", "pitching", "bouncing", "high_rolling")
_FILE = "yi2007_table1.toml"


@dataclass(frozen=True)
class PaperData:
    """The paper's frequencies [Hz] (source: the paper's Tables 1 and 2 and Sec. 4.1).

    table2 : mode -> (experiment, theory, fem1, fem2), the four columns of Table 2
    table1 : excitation direction -> {mode: frequency}
    first_mode_range_hz : the 1st (translational) mode's range under axial excitation, Table 1 (0~74 Hz)
    first_mode_hz : the measured first mode used in Sec. 4.1 (38 Hz)
    """

    table2: dict
    table1: dict
    first_mode_range_hz: tuple[float, float]
    first_mode_hz: float

    def column(self, name: str) -> dict:
        """One Table 2 column by name (``experiment``, ``theory``, ``fem1``, ``fem2``) as {mode: Hz}."""
        i = ("experiment", "theory", "fem1", "fem2").index(name)
        return {m: v[i] for m, v in self.table2.items()}


def _hz(text, where: str) -> float:
    from ..units import to_si

    return float(to_si(text, "frequency", f"{_FILE}: {where}"))


@lru_cache(maxsize=1)
def paper_data() -> PaperData:
    """Read the paper's values from the shipped data file (once per process)."""
    data = tomllib.loads(resources.files(__package__).joinpath(_FILE).read_text(encoding="utf-8"))
    experiment = {m: _hz(v["freq"], f"targets.{m}.freq") for m, v in data["targets"].items()}
    compare = {label: {m: _hz(v, f"compare.{label}.{m}") for m, v in col.items()}
               for label, col in data["compare"].items()}
    table2 = {m: (experiment[m], compare["theory"][m], compare["fem1"][m], compare["fem2"][m]) for m in TABLE2_MODES}
    table1, span = {}, None
    for direction, modes in data["table1"].items():
        row = {}
        for m, v in modes.items():
            if m == "translation_range":
                span = tuple(_hz(x, f"table1.{direction}.{m}") for x in v)
            else:
                row[m] = _hz(v, f"table1.{direction}.{m}")
        table1[direction] = row
    return PaperData(table2, table1, span, _hz(data["first_mode"]["measured"]["freq"], "first_mode.measured"))
