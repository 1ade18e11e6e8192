"""What a solve that ended at the rounding of its ball positions reports (lmguide.ballset.resolution)."""

import pytest

from lmguide.ballset.newton import UNRESOLVED
from lmguide.ballset.resolution import dwarfed_load_warnings, refuse_unresolved
from lmguide.case import ExternalLoad
from lmguide.ballset import solve_equilibrium
from lmguide.errors import ConvergenceError
from lmguide.parameters import get_case


def test_refusal_starts_above_the_unresolved_share_and_only_at_rounding():
    scale = 2.0
    refuse_unresolved(0.99 * UNRESOLVED * scale, 1e-12 * scale, scale, "(Fz 1 N)", 1e-18)  # accepted
    refuse_unresolved(0.5, 1.0, scale, "(Fz 1 N)", 1e-18)  # within its tolerance: not at rounding
    with pytest.raises(ConvergenceError,
                       match=r"too small to resolve.*at most 0.0001 is accepted.*preload.interference"):
        refuse_unresolved(1.01 * UNRESOLVED * scale, 1e-12 * scale, scale, "(Fz 1 N)", 1e-18)


def test_warnings_say_which_share_of_the_load_is_left():
    assert dwarfed_load_warnings(0.9e-3, 100.0, 1.0) == ()
    (partly,) = dwarfed_load_warnings(0.02, 100.0, 1.0)
    assert "2 % of the load's largest component" in partly
    (none,) = dwarfed_load_warnings(3.0, 100.0, 1.0)
    assert "not resolved" in none
    assert dwarfed_load_warnings(1.0, 100.0, 0.0) == ()  # no load: nothing to resolve


def test_a_preloaded_carriage_under_a_femtonewton_says_its_effect_is_not_resolved():
    eq = solve_equilibrium(get_case("yi2007"), ExternalLoad(fz=-1e-15))
    assert any("not resolved" in w for w in eq.warnings)
    assert not any("unbalanced" in w for w in solve_equilibrium(get_case("yi2007"), ExternalLoad(fz=-10.0)).warnings)
