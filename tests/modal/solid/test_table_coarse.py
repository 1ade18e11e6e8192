"""The solid table warns of a box with fewer than two 8-node bricks through its thinnest dimension.

References: the brick counts follow from the box sizes and the mesh size by hand (a 60 mm plate meshed
at 80 mm has one brick through it, at 30 mm two), not from lmguide's own output.
"""

import numpy as np

from lmguide.assembly import axis_from_case
from lmguide.case.model import Material
from lmguide.modal.solid.geometry import Box
from lmguide.modal.solid.table import (TableSettings, build_solid_table, coarse_table_warnings, solid_table_modes,
                                       solve_solid_table)
from lmguide.parameters import get_case

MAT = Material(name="test", youngs_modulus=110e9, poisson_ratio=0.26, density=7200.0)


def _settings(h, element="hex8"):
    return TableSettings(h, MAT, 0.084, 0.048, point_radius_m=0.06, element=element)


def test_one_hex8_brick_through_a_plate_is_warned_two_are_not():
    plate = Box(-0.3, 0.3, -0.2, 0.2, 0.0, 0.06)  # 60 mm thick
    tower = Box(-0.1, 0.1, -0.1, 0.1, 0.06, 0.36)  # 200 mm across
    (w,) = coarse_table_warnings([plate, tower], _settings(0.08))
    assert w.startswith("axis.table.boxes[0]: 1 hex8 brick through") and "60 mm along z" in w
    assert "shear locking" in w and "at most 30 mm" in w and 'element = "hex20"' in w
    assert coarse_table_warnings([plate, tower], _settings(0.03)) == []
    # a 20-node brick bends within one element
    assert coarse_table_warnings([plate, tower], _settings(0.08, "hex20")) == []
    # the tower alone: its 200 mm take ceil(200 / 150) = 2 bricks at 150 mm (not warned), one at 250 mm
    assert coarse_table_warnings([tower], _settings(0.15)) == []
    assert len(coarse_table_warnings([tower], _settings(0.25))) == 1


def test_the_statics_and_the_modes_of_a_coarse_table_carry_the_warning():
    c = get_case("axis_machine_table")  # a 600 x 400 x 60 mm plate
    ax = axis_from_case(c)
    tb = build_solid_table(ax, c, _settings(0.08))
    # the mesh itself: one brick through the plate's 60 mm
    zs = np.unique(np.round(tb.mesh.points_m[:, 2], 9))
    assert len(zs) == 2
    st = solve_solid_table(ax, c, "milling", table=tb)
    assert sum("hex8 brick through" in w for w in st.statics.warnings) == 1
    md = solid_table_modes(ax, c, st, table=tb)
    assert sum("hex8 brick through" in w for w in md.warnings) == 1
    fine = solve_solid_table(ax, c, "milling", table=build_solid_table(ax, c, _settings(0.03)))
    assert not any("hex8 brick through" in w for w in fine.statics.warnings)
