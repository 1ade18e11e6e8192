"""Axis statics against the single-carriage model, hand solutions of a symmetric table, and bad input."""

import sys
from pathlib import Path

import numpy as np
import pytest

sys.path.insert(0, str(Path(__file__).resolve().parent))
sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from axis_cases import axis_dict, carriage_dict, load  # noqa: E402
from casefactory import paper_layout_dict  # noqa: E402

from lmguide.assembly import axis_from_case, lever_to_point, solve_axis, solve_axis_load  # noqa: E402
from lmguide.ballset import solve_equilibrium  # noqa: E402
from lmguide.case import case_from_dict  # noqa: E402
from lmguide.errors import CaseError, InputError  # noqa: E402


@pytest.mark.parametrize("loads", [{}, {"fz": "-300 N", "fy": "100 N", "mx": "2 N*m", "my": "-3 N*m", "mz": "1 N*m"}])
def test_one_carriage_is_the_single_carriage_model(loads):
    d = paper_layout_dict(interference="4 um")
    d["load"] = loads
    case = case_from_dict(d)
    eq = solve_equilibrium(case, tol=1e-14)
    st = solve_axis(axis_from_case(case))
    scale = np.abs(eq.stiffness_matrix).max()
    assert np.abs(st.stiffness_matrix - eq.stiffness_matrix).max() <= 1e-10 * scale
    assert np.abs(st.normal_stiffness_matrix - eq.normal_stiffness_matrix).max() <= 1e-10 * scale
    np.testing.assert_allclose(st.balls.load_n, eq.balls.load_n, rtol=1e-10, atol=1e-10 * eq.balls.load_n.max())
    np.testing.assert_allclose(st.displacement, eq.displacement, rtol=1e-10,
                               atol=1e-10 * max(np.abs(eq.displacement).max(), 1e-12))
    np.testing.assert_allclose(st.balls.contact_angle_rad, eq.balls.contact_angle_rad, rtol=1e-10)
    # the carriage carries the whole load
    c = st.carriages[0]
    np.testing.assert_allclose(c.components, [case.load.fy, case.load.fz, case.load.mx, case.load.my, case.load.mz],
                               atol=1e-8 * max(1.0, np.abs(case.load.vector).max()))


def _single_stiffness():
    """The carriage's 6x6 stiffness at its own reference point, from the single-carriage model."""
    return solve_equilibrium(case_from_dict(carriage_dict()), tol=1e-14).stiffness_matrix


def test_symmetric_table_stiffness_is_the_hand_sum():
    K1 = _single_stiffness()
    axis = axis_from_case(load(axis_dict()))
    st = solve_axis(axis)  # preload only: every carriage stays at its own preload state
    K = st.stiffness_matrix
    xs, ys = np.array([-0.1, 0.1, -0.1, 0.1]), np.array([-0.15, -0.15, 0.15, 0.15])
    kz, ky = K1[2, 2], K1[1, 1]
    assert K[2, 2] == pytest.approx(4 * kz, rel=1e-9)
    assert K[1, 1] == pytest.approx(4 * ky, rel=1e-9)
    assert K[4, 4] == pytest.approx(np.sum(kz * xs**2) + 4 * K1[4, 4], rel=1e-9)  # pitch
    assert K[3, 3] == pytest.approx(np.sum(kz * ys**2) + 4 * K1[3, 3], rel=1e-9)  # roll
    assert K[5, 5] == pytest.approx(np.sum(ky * xs**2) + 4 * K1[5, 5], rel=1e-9)  # yaw
    # the whole matrix: sum of T^T K1 T over the carriages, T the rigid-body transfer from the table's
    # reference point to a carriage at r (small rotations: u_c = u + theta x r = u - [r]x theta)
    def transfer(r):
        rx = np.array([[0.0, -r[2], r[1]], [r[2], 0.0, -r[0]], [-r[1], r[0], 0.0]])  # [r]x v = r x v
        return np.block([[np.eye(3), -rx], [np.zeros((3, 3)), np.eye(3)]])

    hand = sum(transfer([x, y, 0.0]).T @ K1 @ transfer([x, y, 0.0]) for x, y in zip(xs, ys))
    # and lmguide's own transfer is this one, for a point off the table's plane too
    np.testing.assert_allclose(lever_to_point([0.1, -0.15, 0.04]), transfer([0.1, -0.15, 0.04]), rtol=0, atol=1e-15)
    assert np.abs(K - hand).max() <= 1e-9 * np.abs(hand).max()
    np.testing.assert_allclose([c.components for c in st.carriages], 0.0, atol=1e-6)


def test_eccentric_load_shares_by_hand():
    """Small vertical load P at (ex, ey): linear shares from the 4 carriage stiffnesses."""
    K1 = _single_stiffness()
    P, ex, ey = 2.0, 0.06, 0.04  # N, m: far inside the linear range of a 5 um preload
    d = axis_dict(points={"tool": [f"{ex} m", f"{ey} m", "0 m"]},
                  load_cases=[{"name": "ecc", "forces": [{"point": "tool", "force": ["0 N", "0 N", f"{-P} N"]}]}])
    st = solve_axis(axis_from_case(load(d)))
    kz = K1[2, 2]
    xs, ys = np.array([-0.1, 0.1, -0.1, 0.1]), np.array([-0.15, -0.15, 0.15, 0.15])
    w = -P / (4 * kz)
    ry = P * ex / (np.sum(kz * xs**2) + 4 * K1[4, 4])
    # (y, rx) pair under Mx = -P ey, solved by Cramer's rule
    a, b, e = 4 * K1[1, 1], 4 * K1[1, 3], np.sum(kz * ys**2) + 4 * K1[3, 3]
    rx = a * (-P * ey) / (a * e - b * b)
    fz_hand = kz * (w + ys * rx - xs * ry)
    fz = np.array([c.fz_n for c in st.carriages])
    np.testing.assert_allclose(fz, fz_hand, rtol=2e-3)
    assert fz.sum() == pytest.approx(-P, rel=1e-9)
    # tool-point deflection equals the compliance times the load (linear range)
    u_tool = st.deflection_at("tool")
    free = solve_axis_load(axis_from_case(load(d)), np.zeros(6))
    np.testing.assert_allclose(free.displacement, st.preload_displacement, rtol=1e-12)
    np.testing.assert_allclose(u_tool, free.deflection_under("tool", (0, 0, -P)), rtol=2e-3,
                               atol=2e-3 * np.abs(u_tool).max())


def test_carriage_loads_balance_the_load_with_lift_off():
    d = axis_dict(points={"tool": ["50 mm", "30 mm", "120 mm"]},
                  load_cases=[{"name": "cut", "gravity": [0, 0, -9.81],
                               "forces": [{"point": "tool", "force": ["0 N", "-400 N", "-1500 N"],
                                           "moment": ["0 N*m", "0 N*m", "5 N*m"]}]}])
    axis = axis_from_case(load(d))
    st = solve_axis(axis, "cut")
    f = st.load
    c0 = st.reference_point_m
    total = np.zeros(6)
    for c in st.carriages:
        F = np.array([0.0, c.fy_n, c.fz_n])
        M = np.array([c.mx_nm, c.my_nm, c.mz_nm]) + np.cross(np.asarray(c.origin_m) - c0, F)
        total += np.concatenate([F, M])
    np.testing.assert_allclose(total[1:], f[1:], atol=1e-7 * np.abs(f).max())
    assert st.balls.load_n[st.most_loaded_ball] == st.balls.load_n.max()
    assert np.all(st.rail_pressure_pa >= 0) and np.all(np.isfinite(st.block_pressure_pa))
    # the tool deflection follows from the table motion at the mass centre
    r = np.array([0.05, 0.03, 0.12]) - c0
    u = st.displacement
    np.testing.assert_allclose(st.displacement_at("tool")[:3], u[:3] + np.cross(u[3:], r), rtol=1e-12)


def test_stiffness_transform_round_trip():
    st = solve_axis(axis_from_case(load(axis_dict(drive={"position": ["0 mm", "0 mm", "-30 mm"],
                                                             "stiffness": "200 N/um"}))))
    p = [0.05, 0.02, 0.1]
    C = st.compliance_at(p)
    K = st.stiffness_at(p)
    np.testing.assert_allclose(C @ K, np.eye(6), atol=1e-8)


def test_drive_carries_the_axial_load():
    d = axis_dict(drive={"position": ["0 mm", "0 mm", "-30 mm"], "stiffness": "200 N/um"},
                  points={"tool": ["0 mm", "0 mm", "100 mm"]},
                  load_cases=[{"name": "feed", "forces": [{"point": "tool", "force": ["500 N", "0 N", "0 N"]}]}])
    st = solve_axis(axis_from_case(load(d)))
    assert st.drive_force_n == pytest.approx(-500.0, rel=1e-9)
    # the carriages carry the moment 500 N x 130 mm about the drive line as a pitch couple
    my = sum(c.my_nm for c in st.carriages) + sum(-(c.origin_m[0] - st.reference_point_m[0]) * c.fz_n
                                                  for c in st.carriages)
    assert my == pytest.approx(500.0 * 0.13, rel=1e-6)


def test_x_free_without_drive_is_allowed_but_an_x_load_is_refused():
    d = axis_dict(points={"tool": ["0 mm", "0 mm", "100 mm"]},
                  load_cases=[{"name": "feed", "forces": [{"point": "tool", "force": ["0 N", "0 N", "-500 N"]}]}])
    axis = axis_from_case(load(d))
    assert solve_axis_load(axis, np.zeros(6)).displacement[0] == 0.0
    with pytest.raises(InputError, match="axis.drive"):  # an x load given to the solve itself
        solve_axis_load(axis, [500.0, 0, 0, 0, 0, 0])
    # a load case with an x load is refused when it is solved, naming the force that gives it
    d["axis"]["load_cases"][0]["forces"][0]["force"] = ["500 N", "0 N", "0 N"]
    axis = axis_from_case(load(d))
    with pytest.raises(CaseError, match=r"^axis\.load_cases\[0\]\.forces\[0\]\.force: .*500 N.*axis\.drive"):
        solve_axis(axis, "feed")


def test_carriage_off_its_rail_is_refused():
    with pytest.raises(CaseError, match=r"axis.carriages\[1\].x.*beyond rail"):
        axis_from_case(load(axis_dict(xs=("0 mm", "280 mm"))))


def test_overlapping_carriages_are_refused():
    with pytest.raises(CaseError, match="overlaps carriage"):
        axis_from_case(load(axis_dict(xs=("0 mm", "30 mm"))))


def test_unsupported_lateral_direction_is_refused():
    d = axis_dict()
    for r in d["rows"]:
        r["contact_angle"], r["direction"] = 90, "+z"
    with pytest.raises(CaseError, match="lateral"):
        axis_from_case(load(d)) and solve_axis(axis_from_case(load(d)))


def test_missing_load_point_and_unknown_rail_are_refused_at_load():
    d = axis_dict(points={"tool": ["0 mm", "0 mm", "1 mm"]},
                  load_cases=[{"name": "x", "forces": [{"point": "toool", "force": ["0 N", "0 N", "-1 N"]}]}])
    with pytest.raises(InputError, match=r"forces\[0\].point.*tool"):
        load(d)
    d = axis_dict()
    d["axis"]["carriages"][0]["rail"] = "r7"
    with pytest.raises(InputError, match="rail"):
        load(d)


def test_carriage_types_are_read_like_the_top_level():
    d = axis_dict()
    other = carriage_dict(interference="8 um")
    del other["name"]
    d["axis"]["carriage_types"] = {"stiff": other}
    d["axis"]["carriages"][0]["type"] = "stiff"
    axis = axis_from_case(load(d))
    assert axis.carriage_types["stiff"].preload.interference == pytest.approx(8e-6)
    bad = carriage_dict()
    bad["ball"] = {"diameter": "-4 mm"}
    d["axis"]["carriage_types"] = {"stiff": bad}
    with pytest.raises(CaseError, match=r"axis.carriage_types.stiff.ball.diameter"):
        load(d)


def test_carriage_types_see_the_files_named_materials():
    d = axis_dict()
    d["materials"] = {"ceramic": {"youngs_modulus": "310 GPa", "poisson_ratio": 0.26, "density": "3200 kg/m^3"}}
    other = carriage_dict()
    other["ball"]["material"] = "ceramic"
    d["axis"]["carriage_types"] = {"hybrid": other}
    d["axis"]["carriages"][0]["type"] = "hybrid"
    axis = axis_from_case(load(d))
    assert axis.carriage_types["hybrid"].ball_material.youngs_modulus == pytest.approx(310e9)
    own = {"ceramic": {"youngs_modulus": "300 GPa", "poisson_ratio": 0.26, "density": "3200 kg/m^3"}}
    d["axis"]["carriage_types"]["hybrid"] = {**other, "materials": own}  # the type's own table wins
    assert axis_from_case(load(d)).carriage_types["hybrid"].ball_material.youngs_modulus == pytest.approx(300e9)
    assert "ceramic" in d["axis"]["carriage_types"]["hybrid"]["materials"] and "materials" not in other
    other["ball"]["material"] = "ceramc"
    d["axis"]["carriage_types"] = {"hybrid": other}
    with pytest.raises(InputError, match=r"axis.carriage_types.hybrid.ball.material.*ceramic"):
        load(d)


def test_linear_springs_are_the_small_load_limit_of_the_statics():
    from lmguide.assembly.linear import linear_response, linear_springs

    d = axis_dict(drive={"position": ["0 mm", "0 mm", "-30 mm"], "stiffness": "200 N/um"},
                  points={"tool": ["50 mm", "30 mm", "120 mm"]},
                  load_cases=[{"name": "cut", "forces": [{"point": "tool", "force": ["3 N", "-4 N", "-5 N"]}]}])
    axis = axis_from_case(load(d))
    st = solve_axis(axis, "cut")
    u, loads = linear_response(axis, linear_springs(axis), st.load)
    full = np.array([c.components for c in st.carriages])
    # normal springs only: the contact-angle term is of the order of P/(k |A|), small at preload
    np.testing.assert_allclose(loads, full, rtol=0.05, atol=0.05 * np.abs(full).max())
    np.testing.assert_allclose(loads.sum(axis=0)[:2], st.load[1:3], rtol=1e-9)
