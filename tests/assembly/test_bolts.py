"""The VDI 2230 estimate of a rail bolt's joint stiffness, against an independent integration of the
deformation cone and hand sums with tabulated thread dimensions."""

import math

import pytest
from scipy.integrate import quad

from lmguide.assembly.bolts import BOLT_SIZES, bolted_joint_stiffness
from lmguide.errors import LmguideError

E = 210e9



#: The shipped axis's rail model line (both rails), replaced to make them beams.
RIGID = 'model = { value = "rigid", source = "assumed: rigid rails; model = \\"beam\\" uses the section and bolts below" }'

def _cone_then_sleeve(d_w, d_h, l_k, d_a, tan_phi):
    """delta_P of a clamped part whose load-carrying area widens as a cone from the head (radius d_w/2
    + z tan phi) until it meets the outer diameter d_a, then stays a sleeve: dz / (E pi (r^2 - a^2))."""
    a = d_h / 2

    def area(z):
        r = min(d_w / 2 + z * tan_phi, d_a / 2)
        return math.pi * (r * r - a * a)

    z_meet = (d_a - d_w) / (2 * tan_phi)
    points = [z_meet] if 0 < z_meet < l_k else None
    return quad(lambda z: 1 / (E * area(z)), 0, l_k, points=points, epsabs=0, epsrel=1e-12)[0]


@pytest.mark.parametrize("bolt,l_k,d_a", [("M6", 9e-3, 60e-3), ("M6", 9e-3, 16e-3), ("M8", 12e-3, 40e-3),
                                          ("M4", 6e-3, 9e-3)])
def test_clamped_part_resilience_is_the_integral_over_its_cone(bolt, l_k, d_a):
    j = bolted_joint_stiffness(bolt, l_k, d_a, e_bolt_pa=E, e_rail_pa=E, e_base_pa=E)
    b = BOLT_SIZES[bolt]
    if j.form == "sleeve":
        t = 1.0  # no cone: the integral does not depend on it
    else:
        t = 0.348 + 0.013 * math.log(l_k / b.head_m) + 0.193 * math.log(d_a / b.head_m)  # VDI 2230-1, ESV
        assert j.tan_phi == pytest.approx(t, rel=1e-12)
    assert j.part_resilience_m_per_n == pytest.approx(_cone_then_sleeve(b.head_m, b.hole_m, l_k, d_a, t), rel=1e-9)


def test_the_three_forms_of_the_clamped_part_occur():
    forms = {bolted_joint_stiffness("M6", 9e-3, d, e_bolt_pa=E, e_rail_pa=E, e_base_pa=E).form
             for d in (9e-3, 16e-3, 60e-3)}
    assert forms == {"sleeve", "cone and sleeve", "cone"}


def test_bolt_resilience_by_hand_with_the_tabulated_minor_diameter():
    # M6x1: d3 = 4.773 mm (ISO 724 table); socket head 0.4 d, free thread over l_K, engaged thread 0.5 d in
    # the bolt and 0.33 d in the tapped base (VDI 2230-1, ESV)
    d, d3, l_k = 6e-3, 4.773e-3, 9e-3
    a_n, a_3 = math.pi * d * d / 4, math.pi * d3 * d3 / 4
    hand = 0.4 * d / (E * a_n) + l_k / (E * a_3) + 0.5 * d / (E * a_3) + 0.33 * d / (E * a_n)
    j = bolted_joint_stiffness("M6", l_k, 23e-3, e_bolt_pa=E, e_rail_pa=E, e_base_pa=E)
    assert j.bolt_resilience_m_per_n == pytest.approx(hand, rel=2e-4)   # d3 from d - 1.22687 P: 4.7731 mm
    assert j.stiffness_n_per_m == pytest.approx(1 / j.bolt_resilience_m_per_n + 1 / j.part_resilience_m_per_n)
    # a softer base (cast iron, 110 GPa) only softens the tapped thread's share
    soft = bolted_joint_stiffness("M6", l_k, 23e-3, e_bolt_pa=E, e_rail_pa=E, e_base_pa=110e9)
    assert soft.bolt_resilience_m_per_n - j.bolt_resilience_m_per_n == pytest.approx(
        0.33 * d / a_n * (1 / 110e9 - 1 / E), rel=1e-9)


@pytest.mark.parametrize("args,field", [(("M7", 9e-3, 23e-3), "bolt_size"), (("M6", 0.5e-3, 23e-3), "bolt_clamp_length"),
                                        (("M6", 9e-3, 5e-3), "foot_width")])
def test_bad_bolt_inputs_are_refused_by_name(args, field):
    with pytest.raises(LmguideError, match=field):
        bolted_joint_stiffness(*args, e_bolt_pa=E, e_rail_pa=E, e_base_pa=E, field="axis.rails[0].bolt_size")


def test_a_clamped_part_narrower_than_the_hole_is_named_by_the_field_it_came_from():
    # D_A is the foot width or the bolt pitch where smaller: the refusal names the one given
    m8_hole = 9e-3  # ISO 273, medium series
    for outer, field in ((None, "foot_width"), ("axis.rails[0].bolt_pitch", "bolt_pitch")):
        with pytest.raises(LmguideError, match=rf"^axis\.rails\[0\]\.{field}: got 8 mm; .*\(9 mm"):
            bolted_joint_stiffness("M8", 12e-3, m8_hole - 1e-3, e_bolt_pa=E, e_rail_pa=E, e_base_pa=E,
                                   field="axis.rails[0].bolt_size", outer_field=outer)


def _axis_text(rail_bolts: str) -> str:
    from importlib import resources

    text = (resources.files("lmguide.parameters") / "axis_machine_table.toml").read_text(encoding="utf-8")
    text = text.replace(RIGID, 'model = "beam"')
    for old in ('bolt_normal_stiffness = { value = "1.5e9 N/m", source = "assumed: M6 bolt and the clamped rail foot '
                'over one pitch, order of VDI 2230 estimates" }', 'bolt_normal_stiffness = { value = "1.5e9 N/m", '
                'source = "assumed" }'):
        assert old in text
        text = text.replace(old, rail_bolts)
    return text


def test_an_axis_case_with_bolts_instead_of_a_stiffness_uses_the_estimate(tmp_path):
    from lmguide.assembly import axis_from_case
    from lmguide.case import load_case

    p = tmp_path / "axis.toml"
    p.write_text(_axis_text('bolt_size = "M6"\nbolt_clamp_length = "9 mm"\nfoot_width = "23 mm"'), encoding="utf-8")
    axis = axis_from_case(load_case(p))
    steel = 206e9  # lmguide's built-in steel
    hand = bolted_joint_stiffness("M6", 9e-3, 23e-3, e_bolt_pa=steel, e_rail_pa=steel, e_base_pa=steel)
    for r in axis.rails:
        assert r.bolt_normal_n_per_m == pytest.approx(hand.stiffness_n_per_m, rel=1e-12)
        assert "VDI 2230" in r.bolt_joint.source and "estimated" in r.bolt_joint.source


@pytest.mark.parametrize("bolts,field", [
    ('bolt_size = "M6"\nbolt_clamp_length = "9 mm"', "foot_width"),
    ('bolt_size = "M6"\nbolt_clamp_length = "9 mm"\nfoot_width = "23 mm"\nbolt_normal_stiffness = "1e9 N/m"',
     "bolt_size"),
    ('bolt_size = "M66"\nbolt_clamp_length = "9 mm"\nfoot_width = "23 mm"', "bolt_size"),
    ('', "bolt_normal_stiffness"),
])
def test_incomplete_or_double_bolt_data_is_refused(tmp_path, bolts, field):
    from lmguide.assembly import axis_from_case
    from lmguide.case import load_case
    from lmguide.errors import LmguideError

    p = tmp_path / "axis.toml"
    p.write_text(_axis_text(bolts), encoding="utf-8")
    with pytest.raises(LmguideError, match=rf"axis\.rails\[0\]\.{field}"):
        axis_from_case(load_case(p))
