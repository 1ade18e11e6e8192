"""Axis statics under tiny loads without preload (:mod:`lmguide.assembly.rounding`): against hand solutions.

Without preload a load of nanonewtons compresses each ball by femtometres, and the force balance's residual
is the rounding of the ball positions, above any relative force tolerance: the axis Newton iterations end
where a step no longer moves any ball past that rounding, or has stalled there (elastic rails)."""

import sys
from pathlib import Path

import numpy as np
import pytest

sys.path.insert(0, str(Path(__file__).resolve().parent))

from axis_cases import axis_dict, load  # noqa: E402

from lmguide.assembly import axis_from_case, solve_axis_load  # noqa: E402
from lmguide.assembly.rounding import STALL_ITERATIONS, Stall  # noqa: E402
from lmguide.errors import ConvergenceError  # noqa: E402

E = 206e9  # steel, the default rail material


def _axis(interference="0 um", beam=False):
    """The symmetric 2 x 2 axis of axis_cases: two vertical upper rows of 12 balls per carriage."""
    d = axis_dict(interference=interference)
    if beam:
        for r in d["axis"]["rails"]:
            r.update({"model": "beam", "area": "1 m^2", "iy": "1.7e4 mm^4", "iz": "1.9e4 mm^4",
                      "j": "2.5e4 mm^4", "bolt_pitch": "5 mm", "bolt_normal_stiffness": "1e8 N/m",
                      "bolt_shear_stiffness": "1e8 N/m", "bolt_rotational_stiffness": "1e4 N*m"})
    return axis_from_case(load(d))


@pytest.mark.parametrize("fz", [-1e-9, -1e-6, -1e-3])
def test_tiny_loads_on_rigid_rails_give_the_hand_solution(fz):
    # a downward load at the mass centre of the symmetric axis: the 4 carriages' 2 vertical upper rows of
    # 12 balls share it equally, P = |Fz| / 96, and the lower rows carry nothing
    st = solve_axis_load(_axis(), np.array([0, 0, fz, 0, 0, 0]))
    upper = st.balls.row <= 1
    assert st.balls.load_n[upper] == pytest.approx(np.full(upper.sum(), abs(fz) / 96), rel=1e-5)
    assert st.balls.load_n[~upper].max() <= 1e-5 * abs(fz) / 96
    assert not st.warnings


def _hetenyi(x, xs, forces, k, EI):
    """Deflection of an infinite beam on a Winkler foundation under point forces (Hetenyi 1946)."""
    beta = (k / (4 * EI)) ** 0.25
    r = beta * np.abs(x[:, None] - xs[None, :])
    return (forces[None, :] * beta / (2 * k) * np.exp(-r) * (np.cos(r) + np.sin(r))).sum(axis=1)


@pytest.mark.parametrize("fz", [-1e-9, -1e-6, -1e-3])
def test_tiny_loads_on_beam_rails_balance_and_bend_the_rails_as_hetenyi(fz):
    # by symmetry each carriage carries a quarter, and each rail bends under the ball forces it is given as
    # Hetenyi's beam on a Winkler bed does (bolts 1e8 N/m every 5 mm: beta * pitch = 0.17; the rail's ends
    # 6.9 / beta from the carriages; shear suppressed by a large area, as in test_elastic_rail): measured 2e-5
    st = solve_axis_load(_axis(beam=True), np.array([0, 0, fz, 0, 0, 0]))
    assert [c.fz_n for c in st.carriages] == pytest.approx([fz / 4] * 4, rel=1e-5)
    assert not st.warnings
    x, node = st.rails.rail_deflection("r0")
    on_r0 = st.ball_carriage <= 1  # carriages c00 and c01 ride on r0
    fz_rail = -(st.balls.load_n * st.balls.normal[:, 2])[on_r0]  # the balls push the rail down
    expected = _hetenyi(x, st.balls.position_m[on_r0, 0], fz_rail, 1e8 / 5e-3, E * 1.7e-8)
    near = np.abs(np.abs(x) - 0.1) <= 0.05
    np.testing.assert_allclose(node[near, 1], expected[near], rtol=2e-4, atol=2e-4 * np.abs(expected).max())


def test_a_load_below_the_rounding_is_refused_by_name():
    with pytest.raises(ConvergenceError, match="too small to resolve.*preload.interference"):
        solve_axis_load(_axis(), np.array([0, 0, -1e-15, 0, 0, 0]))
    with pytest.raises(ConvergenceError, match="too small to resolve"):
        solve_axis_load(_axis(beam=True), np.array([0, 0, -1e-15, 0, 0, 0]))


def test_a_load_that_touches_no_ball_is_refused():
    # 1e-25 N: within the tolerance at the nominal position, where no ball touches
    with pytest.raises(ConvergenceError, match="no ball is in contact.*preload.interference"):
        solve_axis_load(_axis(), np.array([0, 0, -1e-25, 0, 0, 0]))


def test_a_load_the_preload_dwarfs_is_warned_of():
    st = solve_axis_load(_axis(interference="5 um"), np.array([0, 0, -1e-15, 0, 0, 0]))
    assert any("below what the solve resolves" in w for w in st.warnings)
    ordinary = solve_axis_load(_axis(interference="5 um"), np.array([0, 0, -100.0, 0, 0, 0]))
    assert not any("unbalanced" in w for w in ordinary.warnings)


def test_stall_counts_only_small_steps_that_do_not_halve_the_imbalance():
    s = Stall(1e-18)
    assert not any(s(1.0 / 2 ** (2 * k), 1e-20) for k in range(10))  # halving: never stalled
    s = Stall(1e-18)
    assert not any(s(1.0, 1.0) for _ in range(10))  # large steps: still working
    s = Stall(1e-18)
    seen = [s(1.0, 1e-16) for _ in range(STALL_ITERATIONS + 1)]
    assert seen == [False] * STALL_ITERATIONS + [True]


def test_a_round_off_push_along_x_without_a_drive_is_said_to_be_left_out():
    # x is free without a drive: an Fx within 1e-9 of the load is taken as round-off and left out, in words
    axis = _axis(interference="5 um")
    st = solve_axis_load(axis, np.array([1e-7, 0, -500.0, 0, 0, 0]))
    assert any("Fx (1e-07 N) is left out" in w for w in st.warnings)
    assert not any("left out" in w for w in solve_axis_load(axis, np.array([0, 0, -500.0, 0, 0, 0])).warnings)


DRIVE = {"position": ["0 mm", "0 mm", "-30 mm"], "stiffness": "200 N/um"}


def _resting_axis(interference="2 um", drive=None):
    """The 2 x 2 axis on carriages of two 45 deg rows that both push the table up (a table resting on them)."""
    d = axis_dict(interference=interference, drive=drive)
    d["rows"] = [{"name": n, "y": y, "z": "-20 mm", "contact_angle": "45 deg", "direction": dr, "balls": 12,
                  "ball_pitch": "5 mm"} for n, y, dr in (("r", "8 mm", "+y+z"), ("l", "-8 mm", "-y+z"))]
    return axis_from_case(load(d))


@pytest.mark.parametrize("drive", [None, DRIVE])
@pytest.mark.parametrize("fz", [1e-9, 1e-3, 100.0])
def test_an_upward_load_on_resting_carriages_is_refused_whatever_its_size(fz, drive):
    # with a drive, its two-sided spring holds x and the moments of its lever: the test runs on the motions it
    # leaves free, where +z still opens every ball
    with pytest.raises(ConvergenceError, match=r"lifts the table off every ball.*along \+z.*at any preload"):
        solve_axis_load(_resting_axis(drive=drive), np.array([0, 0, fz, 0, 0, 0]))


@pytest.mark.parametrize("drive", [None, DRIVE])
def test_resting_carriages_carry_a_downward_load_and_are_said_to_preload_nothing(drive):
    st = solve_axis_load(_resting_axis(drive=drive), np.array([0, 0, -100.0, 0, 0, 0]))
    assert sum(c.fz_n for c in st.carriages) == pytest.approx(-100.0, rel=1e-9)
    assert any("no rows push against each other" in w for w in st.warnings)
    assert not any("push against" in w for w in solve_axis_load(_axis(interference="5 um"),
                                                                 np.array([0, 0, -100.0, 0, 0, 0])).warnings)
