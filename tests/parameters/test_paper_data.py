"""The paper's Tables 1 and 2 are typed once, in the shipped data file, and read from there everywhere."""

import re
from pathlib import Path

from lmguide.parameters.paper_data import TABLE2_MODES, paper_data

SRC = Path(__file__).resolve().parents[2] / "src" / "lmguide"


def test_table2_reads_the_papers_columns():
    # Yi et al. (2007), Table 2 as printed: experiment, theory, FEM I, FEM II [Hz]
    d = paper_data()
    assert tuple(d.table2) == TABLE2_MODES
    assert d.table2["rolling"] == (153.0, 137.3, 136.3, 133.0)
    assert d.table2["high_rolling"] == (1450.0, 1889.0, 1890.0, 1728.0)
    assert d.column("fem2")["yawing"] == 467.9
    assert d.table1["vertical"]["bouncing"] == 1190.0
    assert d.first_mode_range_hz == (0.0, 74.0) and d.first_mode_hz == 38.0


def test_no_module_types_the_tables_again():
    """The paper's model columns (values no other quantity has) appear in no Python source."""
    typed = {"468.4", "545.3", "502.5", "585.3", "467.9", "561.9", "1889.0", "1728.0"}
    found = []
    for path in SRC.rglob("*.py"):
        for n, line in enumerate(path.read_text(encoding="utf-8").splitlines(), 1):
            if set(re.findall(r"\d+\.\d+", line)) & typed:
                found.append(f"{path.relative_to(SRC)}:{n}")
    assert found == []


def test_the_consumers_read_the_data_file():
    from lmguide.parameters.fit_yi2007 import PAPER_THEORY_HZ
    from lmguide.studies.table2 import PAPER_TABLE2
    from lmguide.experiments.modal_testing.targets import yi2007_targets

    d = paper_data()
    assert PAPER_TABLE2 == d.table2
    assert PAPER_THEORY_HZ == d.column("theory")
    t = yi2007_targets()
    assert {x.mode: x.freq_hz for x in t.targets} == d.column("experiment")
