"""Row sets that cannot hold the block are refused as mechanisms naming the free directions; the most
loaded ball's contacts pass the contact law's validity limits."""

import math

import numpy as np
import pytest

from lmguide.ballset import solve_equilibrium
from lmguide.ballset.support import MechanismError
from lmguide.case import ExternalLoad, case_from_dict
from lmguide.contact import ValidityError
from lmguide.modal.rigid import rigid_modes

from casefactory import paper_layout_dict, two_row_case


def _case(mutate=None, **kw):
    d = paper_layout_dict(**kw)
    if mutate:
        mutate(d)
    return case_from_dict(d)


def test_one_row_is_a_mechanism_about_its_line():
    c = _case(lambda d: d.update(rows=d["rows"][:1]))
    with pytest.raises(MechanismError) as exc:
        solve_equilibrium(c, ExternalLoad(fz=-10.0))
    assert "rx" in exc.value.directions
    assert "rx" in str(exc.value)


def test_one_ball_per_row_leaves_pitching_and_yawing_free():
    def one_ball(d):
        for r in d["rows"]:
            r["balls"] = 1

    with pytest.raises(MechanismError) as exc:
        solve_equilibrium(_case(one_ball))
    assert set(exc.value.directions) == {"ry", "rz"}


def test_rows_all_pushing_up_cannot_hold_a_preloaded_block():
    def all_up(d):
        for r in d["rows"]:
            r["direction"] = r["direction"].replace("-z", "+z")

    c = _case(all_up)
    with pytest.raises(MechanismError) as exc:
        solve_equilibrium(c, ExternalLoad())
    assert exc.value.directions[0] == "z"
    assert "+z" in str(exc.value)
    # the same rows under a load that presses the block down do hold it: a block resting on its balls
    eq = solve_equilibrium(c, ExternalLoad(fz=-50.0))
    assert eq.balls.load_n.sum() > 0
    modes = rigid_modes(c, eq)
    assert np.all(modes.freq_hz > 1.0)


def test_a_load_pulling_the_block_off_keeps_the_solver_message():
    from lmguide.errors import ConvergenceError

    with pytest.raises(ConvergenceError, match="lifts off every ball"):
        solve_equilibrium(two_row_case(interference="1 um"), ExternalLoad(fz=50.0))


def test_balls_that_carry_next_to_nothing_do_not_hold_the_block_sideways():
    """Vertical rows hold the block laterally only through the contact-angle term P/|A|: under a
    micro-newton load that is no support, and y (with yaw) is reported free, not a 0 Hz 'mode'."""
    with pytest.raises(MechanismError) as exc:
        solve_equilibrium(two_row_case(), ExternalLoad(fz=-1e-6), tol=1e-6)
    assert "y" in exc.value.directions
    eq = solve_equilibrium(two_row_case(), ExternalLoad(fz=-300.0))  # a real load: held
    assert eq.stiffness_matrix[1, 1] > 0


def test_the_four_row_guide_is_no_mechanism():
    for beta in (30.0, 45.0, 60.0):
        eq = solve_equilibrium(_case(beta_deg=beta))
        assert eq.warnings == ()
        assert np.all(rigid_modes(_case(beta_deg=beta), eq).freq_hz > 10.0)


def _max_pressure(c, eq):
    from lmguide.ballset import ball_contacts

    rail, block = ball_contacts(c).split(eq.balls.load_n.max(), check=False)
    return max(float(rail.max_pressure_pa), float(block.max_pressure_pa))


def test_equilibrium_warns_in_the_soft_band_and_refuses_past_the_hard_limit():
    """A size-25-like four-row guide at 45 deg (4.7625 mm balls): a moderate load gives no warning, one
    that puts the most loaded ball past 4.2 GPa a pressure warning, and a huge one a refusal."""
    c = _case(lambda d: d["ball"].update(diameter="4.7625 mm"), beta_deg=45.0, interference="3 um")
    eq = solve_equilibrium(c, ExternalLoad(fz=-196.0))  # a 20 kg table
    assert eq.warnings == ()
    assert _max_pressure(c, eq) < 4.2e9
    from scipy.optimize import brentq

    def excess(log_f):
        return math.log(_max_pressure(c, solve_equilibrium(c, ExternalLoad(fz=-math.exp(log_f)))) / 4.2e9)

    f_edge = math.exp(brentq(excess, math.log(196.0), math.log(1.2e5), xtol=1e-6))
    inside = solve_equilibrium(c, ExternalLoad(fz=-0.99 * f_edge))
    assert not any("maximum contact pressure" in w for w in inside.warnings)
    heavy = solve_equilibrium(c, ExternalLoad(fz=-1.01 * f_edge))
    assert any("maximum contact pressure" in w for w in heavy.warnings)
    assert heavy.to_dict()["warnings"] == list(heavy.warnings)
    with pytest.raises(ValidityError, match="most loaded ball"):
        solve_equilibrium(c, ExternalLoad(fz=-1e7))


def test_far_too_many_balls_are_refused_before_the_work(monkeypatch):
    from lmguide.budget import SizeError

    import dataclasses

    monkeypatch.setattr("lmguide.budget.memory_limit_bytes", lambda: 1e9)
    c = _case()
    # a case built in code is not bounded by the case file's rows[].balls: the estimate still refuses it
    big = dataclasses.replace(c, rows=tuple(dataclasses.replace(r, balls=250_000, load_zone_length=250_000 * 5e-3)
                                            for r in c.rows))  # a million balls: about 1.5 GB at 1.5 kB per ball
    monkeypatch.setattr("lmguide.ballset.equilibrium.ball_set", lambda *a: pytest.fail("built the balls"))
    with pytest.raises(SizeError, match="1000000 balls.*rows"):
        solve_equilibrium(big)


def test_a_row_set_just_inside_the_memory_is_solved(monkeypatch):
    from lmguide.ballset.layout import estimate_equilibrium

    c = _case(balls=1000)  # the case file's largest row
    monkeypatch.setattr("lmguide.budget.memory_limit_bytes", lambda: 1.05 * estimate_equilibrium(c).memory_bytes)
    assert solve_equilibrium(c).balls.position_m.shape == (4000, 3)


def _opposed_pair_on_one_line():
    """Two rows at y = +-10 mm on one height, squeezing the block sideways (contact angle 0)."""
    rows = [{"name": n, "y": y, "z": "-20 mm", "contact_angle": "0 deg", "direction": d, "balls": 10,
             "ball_pitch": "5 mm"} for n, y, d in (("right", "10 mm", "+y"), ("left", "-10 mm", "-y"))]
    return case_from_dict({
        "name": "opposed-pair", "contact_law": "hertz", "ball": {"diameter": "4 mm"},
        "rail": {"conformity": 0.52}, "block": {"conformity": 0.52}, "preload": {"interference": "5 um"},
        "body": {"mass": "2 kg", "jx": 1e-3, "jy": 2e-3, "jz": 2.5e-3}, "rows": rows})


def test_two_opposed_rows_on_one_line_are_held_by_the_contact_angle_term_alone_and_say_so():
    """No normal resists z, pitching or the tilt about the rows' line: the equilibrium names them, and the
    rigid modes in them are flagged. The bouncing mode is then the closed form of the P/|A| term,
    k_z = n P / |A| with |A| = (f_r + f_b - 1) D + delta, and each ball's ratio P/(|A| k) is 2 delta/(3|A|)."""
    c = _opposed_pair_on_one_line()
    eq = solve_equilibrium(c)
    (w,) = eq.warnings
    assert w.startswith("no ball's contact normal resists +z, +ry, +rx with -y")
    delta, dist = 5e-6, (0.52 + 0.52 - 1.0) * 4e-3 + 5e-6
    assert f"{2 * delta / (3 * dist):.2g} of each ball's normal stiffness" in w
    modes = rigid_modes(c, eq)
    p = eq.balls.load_n
    f_bounce = math.sqrt(20 * p.mean() / dist / 2.0) / (2 * math.pi)
    i = modes.mode_names.index("bouncing")
    assert modes.freq_hz[i] == pytest.approx(f_bounce, rel=1e-9)
    (note,) = [n for n in modes.notes if "turning of the contact angles" in n]
    assert f"{modes.freq_hz[i]:.4g} Hz" in note
    assert f"{modes.freq_hz[modes.mode_names.index('yawing')]:.4g} Hz" not in note  # yaw is held by the normals


def test_a_guide_whose_rows_oppose_every_direction_has_no_contact_angle_note():
    c = _case(beta_deg=45.0)
    modes = rigid_modes(c)
    assert not any("turning of the contact angles" in n for n in modes.notes)


def _layouts():
    """Row sets of the tests above and others: held ones, ones held only under some loads, mechanisms."""
    yield "paper", _case()
    yield "paper, no preload, 30 deg", _case(beta_deg=30.0, interference="0 um")
    yield "two rows pushing up", two_row_case()
    yield "upper rows only", _case(lambda d: d.update(rows=d["rows"][:2]))
    yield "three rows", _case(lambda d: d.update(rows=d["rows"][:3]))
    yield "lower rows only", _case(lambda d: d.update(rows=d["rows"][2:]))
    yield "asymmetric", _case(c1="4 mm", c2="11 mm", zu="-18 mm", zl="-29 mm", beta_deg=40.0)


def test_positive_weights_are_a_proof_that_the_programme_confirms():
    """Where the weights prove the row set held, HiGHS's programme finds no direction off every ball
    (t <= 1e-9); the weights prove it for the held symmetric guides, so the programme is skipped there."""
    from lmguide.ballset import ball_set
    from lmguide.ballset import support

    rng = np.random.default_rng(7)
    proved = {}
    for name, c in _layouts():
        balls = support._row_ends(ball_set(c))
        L = support._scale(ball_set(c))
        g = support._opening_matrix(balls, L)
        loads = [np.zeros(5)] + [rng.normal(size=5) * rng.choice([1e-3, 1.0, 1e3]) for _ in range(12)]
        loads += [np.array([0.0, -300.0, 0, 0, 0]), np.array([0.0, 300.0, 0, 0, 0])]
        for f in loads:
            held = support._held_by_weights(g, f)
            res = support._off_every_ball(g, f)
            assert res.status == 0
            if held:
                assert -res.fun <= 1e-9, (name, f, -res.fun)
            proved.setdefault(name, []).append(held)
    assert all(proved["paper"]) and all(proved["asymmetric"])
    assert not any(proved["upper rows only"][:1])  # rows that only push up, no load: a mechanism
