"""A mass far too small for its inertia (a mass in g meant as kg) is warned of, by field and value."""

import math

import pytest
from casefactory import paper_layout_dict

from lmguide.case import case_from_dict
from lmguide.case.validate import GYRATION_RATIO, case_warnings, gyration_warnings, row_span_warnings

#: The extent of the paper layout's rows, by hand: load zones 13 x 5 mm long, y from -9 to 9 mm, z -25 to -20 mm.
EXTENT_M = math.sqrt(0.065 ** 2 + 0.018 ** 2 + 0.005 ** 2)
JY = 5e-3  # the layout's largest moment [kg m^2]


def _with_mass(mass: str):
    d = paper_layout_dict()
    d["body"]["mass"] = mass
    return case_from_dict(d)


def test_a_mass_in_grams_is_warned_of_with_fields_values_and_the_likely_slip():
    case = _with_mass("2.5 g")  # meant as 2.5 kg
    (w,) = gyration_warnings(case)
    radius = math.sqrt(JY / 2.5e-3)
    assert "body.mass 0.0025 kg" in w and "body.jy" in w and f"{JY:.6g} kg*m^2" in w
    assert f"{radius:.4g} m" in w and f"{radius / EXTENT_M:.3g} times" in w and f"{EXTENT_M * 1e3:.4g} mm" in w
    assert "assumed" in w and "a mass in g meant as kg" in w
    assert case_warnings(case) == row_span_warnings(case) + (w,)


def test_a_payload_with_the_layouts_own_mass_is_not_warned_of():
    assert gyration_warnings(case_from_dict(paper_layout_dict())) == ()  # radius 45 mm on 68 mm of rows


@pytest.mark.parametrize("ratio, warned", [(GYRATION_RATIO * 1.01, True), (GYRATION_RATIO * 0.99, False)])
def test_the_bound_is_the_ratio_of_radius_of_gyration_to_the_rows_extent(ratio, warned):
    mass = JY / (ratio * EXTENT_M) ** 2  # sqrt(jy / m) = ratio x extent
    assert bool(gyration_warnings(_with_mass(f"{mass!r} kg"))) is warned


def test_a_body_of_boxes_is_not_checked():
    d = paper_layout_dict()
    # a 4 m long, light beam of boxes: its inertia is that of its boxes, whatever its reach
    d["body"] = {"boxes": [{"size": ["4 m", "10 mm", "10 mm"], "density": "10 kg/m^3"}]}
    case = case_from_dict(d)
    assert math.sqrt(case.body.inertia_matrix[2, 2] / case.body.mass) > GYRATION_RATIO * EXTENT_M
    assert gyration_warnings(case) == ()
