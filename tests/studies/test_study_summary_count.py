"""The printed summary of a study says how many designs each output's statistics come from, and an axis
study's designs each have a mode of every name."""

import json
import re
import shutil
from pathlib import Path

import numpy as np

from lmguide.cli.main import run
from lmguide.studies.analysis import load_table

ROOT = Path(__file__).resolve().parents[2]
EXAMPLE = ROOT / "docs" / "examples" / "size25_table20kg.toml"


def test_the_summary_counts_the_designs_behind_each_output(tmp_path, capsys):
    # three loads a size-25 carriage carries and one (1e12 N) no contact law admits: 3 of 4 have a result
    shutil.copy(EXAMPLE, tmp_path / "case.toml")
    loads = ["-100 N", "-196 N", "-400 N", "-1e12 N"]
    (tmp_path / "s.toml").write_text(f"""[study]
case = "case.toml"
method = "grid"
outputs = ["max_ball_load_n", "lift_off_count"]
[[parameters]]
path = "load.fz"
values = {json.dumps(loads)}
[engine]
workers = 1
""", encoding="utf-8")
    assert run(["study", str(tmp_path / "s.toml"), "--quiet"]) == 0
    out = capsys.readouterr().out
    header = next(line for line in out.splitlines() if "mean" in line and "median" in line)
    assert "designs" in header
    for name in ("max_ball_load_n", "lift_off_count"):
        row = next(line for line in out.splitlines() if re.search(rf"\b{name}\b", line))
        assert re.search(r"\b3/4\b", row), row


def test_every_design_of_an_axis_study_has_a_mode_of_every_name(tmp_path):
    """The carriage moved along its rail and the preload changed: the rigid table has six modes and six
    names in every design, so no frequency is missing from a design that has a result."""
    shutil.copy(ROOT / "src" / "lmguide" / "parameters" / "axis_machine_table.toml", tmp_path / "axis.toml")
    (tmp_path / "s.toml").write_text("""[study]
case = "axis.toml"
method = "grid"
outputs = ["frequencies"]
[[parameters]]
path = "axis.carriages[0].x"
values = ["-200 mm", "-100 mm", "0 mm"]
[[parameters]]
path = "preload.interference"
values = ["2 um", "5 um"]
[engine]
workers = 1
""", encoding="utf-8")
    assert run(["study", str(tmp_path / "s.toml"), "--quiet"]) == 0
    t = load_table(tmp_path / "s.study")
    freq = t[[c for c in t.columns if c.startswith("freq_")]].to_numpy()
    assert (t["status"] == 0).all()
    assert freq.shape[1] >= 5 and np.isfinite(freq).all()
