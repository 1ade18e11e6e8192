"""``lmguide friction first-mode | sweep``: without ``--forces``, a case's own [friction] contact is tested at
shares of its own break-away force (the rule the report's friction section uses), not at the paper's levels
that are set for the paper's 4.2 N contact; the output says where the levels came from, and names the case."""

import json
from pathlib import Path

import pytest

from lmguide.cli.main import run
from lmguide.errors import InputError
from lmguide.friction import LuGre, breakaway_force_levels

pytestmark = pytest.mark.filterwarnings("ignore::DeprecationWarning")

EXAMPLE = Path(__file__).resolve().parents[2] / "docs" / "examples" / "size25_table20kg.toml"
#: The case's LuGre contact: break-away at its static force Fs (Canudas de Wit et al. 1995: the steady
#: friction at vanishing velocity), 9 N, twice the paper's contact.
FS = 9.0
FRICTION = f"""
[friction]
model = "lugre"
bristle_stiffness_n_per_m = "2 N/um"
coulomb_force_n = "6 N"
static_force_n = "{FS:g} N"
stribeck_velocity_m_s = "2 mm/s"
bristle_damping_n_s_per_m = 300
viscous_n_s_per_m = 20
"""
#: 5 % to 90 % of the break-away force: the rule (lmguide.friction.levels), written out here
SHARES = (0.05, 0.15, 0.35, 0.6, 0.9)
#: the paper's levels of Fig. 9, with 0.1 N for the first mode
PAPER_FIRST_MODE = [0.1, 0.2, 0.5, 1.0, 2.0, 3.0, 4.0, 4.5]


def _json(capsys, *args):
    assert run(list(args)) == 0
    return json.loads(capsys.readouterr().out)


@pytest.fixture(scope="module")
def case(tmp_path_factory):
    p = tmp_path_factory.mktemp("levels") / "fric.toml"
    p.write_text(EXAMPLE.read_text(encoding="utf-8") + FRICTION, encoding="utf-8")
    return str(p)


def test_first_mode_of_a_cases_friction_tests_shares_of_its_break_away_force(capsys, case):
    d = _json(capsys, "friction", "first-mode", "--case", case, "--json")
    assert d["force_amplitudes_n"] == pytest.approx([s * FS for s in SHARES], rel=1e-12)
    assert max(d["force_amplitudes_n"]) < FS  # all in pre-sliding
    assert "break-away force 9 N" in d["force_levels_source"] and "5, 15, 35, 60, 90 %" in d["force_levels_source"]
    assert d["case"] == case == d["friction_source"]["case"]


def test_first_mode_text_says_where_the_levels_came_from(capsys, case):
    assert run(["friction", "first-mode", "--case", case]) == 0
    text = " ".join(capsys.readouterr().out.split())
    assert "force levels: 5, 15, 35, 60, 90 % of the lugre model's break-away force 9 N" in text


def test_given_forces_win_and_say_so(capsys, case):
    d = _json(capsys, "friction", "first-mode", "--case", case, "--forces", "1,2", "--json")
    assert d["force_amplitudes_n"] == [1.0, 2.0] and d["force_levels_source"] == "--forces"


def test_without_a_cases_friction_the_paper_levels_stay_and_say_so(capsys):
    d = _json(capsys, "friction", "first-mode", "--json")
    assert d["force_amplitudes_n"] == PAPER_FIRST_MODE
    assert "the paper's" in d["force_levels_source"] and d["case"] == "yi2007"


def test_sweep_of_a_cases_friction_uses_the_same_rule(capsys, case):
    d = _json(capsys, "friction", "sweep", "--case", case, "--json")
    # each loop's amplitude is measured from its simulated force record, so to the integration's accuracy
    assert [lp["force_amplitude_n"] for lp in d["loops"]] == pytest.approx([s * FS for s in SHARES], rel=1e-6)
    assert "break-away force 9 N" in d["force_levels_source"]


def test_the_rule_scales_with_the_models_break_away_force():
    m = LuGre(coulomb_force_n=2.0, static_force_n=3.0)
    assert breakaway_force_levels(m) == pytest.approx(tuple(s * 3.0 for s in SHARES), rel=1e-12)
    assert breakaway_force_levels(m, (0.5,)) == (1.5,)


def test_the_rule_refuses_a_model_without_a_break_away_force():
    class NoBreakaway:
        name = "stub"
        breakaway_force_n = 0.0

    with pytest.raises(InputError, match="break-away force is 0 N"):
        breakaway_force_levels(NoBreakaway(), field="--forces")
    with pytest.raises(InputError, match="shares"):
        breakaway_force_levels(LuGre(), (0.5, 1.5))
