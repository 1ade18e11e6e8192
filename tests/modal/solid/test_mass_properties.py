"""The meshed blocks against the case's [body]: mass, mass centre and inertia compared, with a warning beyond
the tolerance; with the same body, each solid frequency lies at or below the rigid model's (Rayleigh-Ritz)."""

import math
import tomllib

import numpy as np
import pytest

from lmguide.case.loader import case_from_dict
from lmguide.case.model import RigidBody
from lmguide.modal.rigid import rigid_modes
from lmguide.modal.solid import settings_from_case, solid_modes
from lmguide.modal.solid.mass_check import body_mismatch_warnings

from .helpers import geometry_mass_properties

BODY = RigidBody(2.0, ((0.02, 0.0, 0.0), (0.0, 0.03, 0.0), (0.0, 0.0, 0.04)))


def test_the_same_body_passes():
    assert body_mismatch_warnings(2.0, np.zeros(3), BODY.inertia_matrix, BODY) == []


@pytest.mark.parametrize("dz, warned", [(0.004, False), (0.006, True)])
def test_a_mass_centre_offset_is_measured_against_the_radius_of_gyration(dz, warned):
    # the coupling entry m c_z / sqrt(m J_xx) of the mass matrix about the case's origin: c_z / r_x with
    # r_x = sqrt(J_xx / m) = 100 mm, the smallest radius of gyration (so the worst entry)
    w = body_mismatch_warnings(2.0, np.array([0.0, 0.0, dz]), BODY.inertia_matrix, BODY)
    assert bool(w) == warned
    if warned:
        (text,) = w
        ratio = dz / math.sqrt(0.02 / 2.0)
        assert f"{100 * ratio:.0f} % of the body's radius of gyration about x" in text
        assert "mass centre" in text and "a solid frequency may lie above the rigid one" in text


@pytest.mark.parametrize("factor, warned", [(1.03, False), (1.10, True)])
def test_an_inertia_differing_from_the_body_is_warned(factor, warned):
    J = BODY.inertia_matrix.copy()
    J[1, 1] *= factor
    w = body_mismatch_warnings(2.0, np.zeros(3), J, BODY)
    assert bool(w) == warned
    if warned:
        assert "inertia" in w[0] and f"Jy differs by {100 * (factor - 1):.0f} %" in w[0]


def test_a_mass_differing_from_the_body_is_warned():
    (text,) = body_mismatch_warnings(2.2, np.zeros(3), BODY.inertia_matrix, BODY)
    assert "weigh 2.2 kg" in text and "+10.0 %" in text


CASE = """
name = "offset"
[ball]
diameter = "6.35 mm"
[rail]
conformity = 0.52
[block]
conformity = 0.53
[preload]
interference = "3 um"
[body]
mass = "38 kg"
jx = "0.294 kg*m^2"
jy = "0.294 kg*m^2"
jz = "0.570 kg*m^2"
{mass_centre}
[[rows]]
name = "UR"
y = "10 mm"
z = "-12 mm"
contact_angle = "45 deg"
direction = "+y+z"
balls = 16
ball_pitch = "7.0 mm"
[[rows]]
name = "UL"
y = "-10 mm"
z = "-12 mm"
contact_angle = "45 deg"
direction = "-y+z"
balls = 16
ball_pitch = "7.0 mm"
[[rows]]
name = "LR"
y = "14 mm"
z = "-20 mm"
contact_angle = "45 deg"
direction = "+y-z"
balls = 16
ball_pitch = "7.0 mm"
[[rows]]
name = "LL"
y = "-14 mm"
z = "-20 mm"
contact_angle = "45 deg"
direction = "-y-z"
balls = 16
ball_pitch = "7.0 mm"
[solid]
element = "hex8"
mesh_size = "15 mm"
n_modes = 6
underside_z = "{underside} mm"
[solid.lm_block]
length = "110 mm"
width = "70 mm"
height = "30 mm"
channel_width = "28.6 mm"
channel_depth = "17 mm"
[solid.steel_block]
length = "300 mm"
width = "300 mm"
height = "53 mm"
"""


def _case(mass_centre_mm: float | None, underside_mm: float):
    mc = "" if mass_centre_mm is None else f'mass_centre = ["0 mm", "0 mm", "{mass_centre_mm!r} mm"]'
    return case_from_dict(tomllib.loads(CASE.format(mass_centre=mc, underside=underside_mm)))


@pytest.fixture(scope="module")
def offset():
    """A block and payload whose mass centre lies about 30 mm above the [body]'s (the rows' origin)."""
    case = _case(None, -25.0)
    return case, solid_modes(case)


def test_the_meshed_mass_centre_is_the_boxes_and_its_offset_is_warned(offset):
    case, res = offset
    m, c_local, _ = geometry_mass_properties(settings_from_case(case).geometry)  # box formulas, not the mesh
    c = c_local + np.array([0.0, 0.0, -0.025])  # the LM block's underside placed at z = -25 mm
    np.testing.assert_allclose(res.mass_centre_m, c, atol=1e-9)
    assert c[2] > 0.02
    (text,) = [w for w in res.warnings if "mass centre" in w]
    assert f"{c[2] * 1e3:.4g}" in text and "about x" in text


def test_with_the_meshed_body_given_to_body_no_warning_and_solid_below_rigid(offset):
    _, res = offset
    cz = float(res.mass_centre_m[2]) * 1e3
    # the same blocks at the same place: [body]'s mass centre moved onto them, the underside (measured
    # from the mass centre) by as much the other way
    same = _case(cz, -25.0 - cz)
    same = same.replace(body=RigidBody(res.mass_kg, tuple(map(tuple, res.inertia_kg_m2))))
    solid = solid_modes(same)
    assert not [w for w in solid.warnings if "mass centre" in w or "inertia" in w or "weigh" in w]
    np.testing.assert_allclose(solid.mass_centre_m, 0.0, atol=1e-9)
    rigid = rigid_modes(same)
    s = np.sort(solid.freq_hz[~np.asarray(solid.free)])[:5]
    r = np.sort(rigid.freq_hz[rigid.freq_hz > 1.0])[:5]
    assert (s <= r * (1 + 1e-9)).all(), (s, r)


def test_the_meshed_table_is_compared_with_axis_table_by_hand():
    # a 100 kg plate, 0.6 x 0.4 x 0.06 m: J = m (b^2 + c^2) / 12 about each axis (by hand, not lmguide's)
    from lmguide.case.model import RigidBody
    from lmguide.modal.solid.mass_check import table_mismatch_warnings

    m, a, b, c = 100.0, 0.6, 0.4, 0.06
    J = np.diag([m * (b * b + c * c) / 12, m * (a * a + c * c) / 12, m * (a * a + b * b) / 12])
    table = RigidBody(m, tuple(map(tuple, J)))
    at = np.array([0.0, 0.0, 0.07])
    assert table_mismatch_warnings(m, at, J, table, at) == []
    # 30 mm along x: seen by the rotations about y and z, worst about y (radius of gyration sqrt(Jy / m) = 174 mm,
    # 17 % > 5 %; about z 208 mm)
    (centre,) = table_mismatch_warnings(m, at + [0.03, 0, 0], J, table, at)
    r_y = np.sqrt(J[1, 1] / m)
    assert f"x offset 30 mm is {100 * 0.03 / r_y:.0f} % of the table's radius of gyration about y" in centre
    assert "mass_centre = [30 mm, 0 mm, 70 mm]" in centre
    # along z, 3 mm: about x (r = 116 mm) 2.6 %, within the 5 % tolerance
    assert table_mismatch_warnings(m, at + [0, 0, 0.003], J, table, at) == []
    (mass,) = table_mismatch_warnings(1.01 * m, at, J * 1.01, table, at)  # 1 % > 0.5 %; inertia 1 % < 5 %
    assert "weighs 101 kg but [axis.table] gives 100 kg" in mass
    (inertia,) = table_mismatch_warnings(m, at, J * np.diag([1.0, 1.0, 1.2]), table, at)
    assert "Jz differs by 20 %" in inertia


def test_a_solid_table_of_another_density_than_its_boxes_is_warned_of():
    # the shipped table's boxes are 7200 kg/m^3 ([axis.table]); a solid table of 7900 kg/m^3 weighs 9.7 % more
    from lmguide.assembly import axis_from_case
    from lmguide.case.model import Material
    from lmguide.modal.solid.table import TableSettings, build_solid_table, solve_solid_table
    from lmguide.parameters import get_case

    c = get_case("axis_machine_table")
    ax = axis_from_case(c)
    same = build_solid_table(ax, c, TableSettings(0.04, Material("cast", 110e9, 0.26, 7200.0), 0.084, 0.048,
                                                  point_radius_m=0.06))
    assert not any("meshed table" in w for w in solve_solid_table(ax, c, "milling", table=same).statics.warnings)
    heavy = build_solid_table(ax, c, TableSettings(0.04, Material("steel", 206e9, 0.3, 7900.0), 0.084, 0.048,
                                                   point_radius_m=0.06))
    warnings = solve_solid_table(ax, c, "milling", table=heavy).statics.warnings
    assert any(f"({100 * (7900 / 7200 - 1):+.1f} %, tolerance 0.5 %)" in w for w in warnings)
