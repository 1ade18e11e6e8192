"""What the report says about an axis case, the point stiffness it shows, the study's base case and limits, and
the labels of its figures: each against a reference computed here (numpy, scipy, a hand case)."""

from __future__ import annotations

import html as htmllib
import math
import re
import shutil

import numpy as np
import pytest
import scipy.linalg

from lmguide.case import load_case
from lmguide.parameters import case_path, get_case
from lmguide.report import build_report
from lmguide.report.context import ReportContext


def _section(page, key):
    return re.search(rf'<section id="{key}".*?</section>', page, re.S).group(0)


def _rows(section_html, caption):
    table = re.search(rf"{re.escape(htmllib.escape(caption))}.*?</table>", section_html, re.S).group(0)
    return [[htmllib.unescape(c) for c in re.findall(r"<td[^>]*>(.*?)</td>", r)]
            for r in re.findall(r"<tr>(.*?)</tr>", table, re.S)[1:]]


def _text(section_html):
    return htmllib.unescape(re.sub(r"<[^>]+>", " ", re.sub(r"<script.*?</script>", "", section_html, flags=re.S)))


@pytest.fixture(scope="module")
def axis_page():
    return build_report(get_case("axis_machine_table")).html


def _skew(r):
    """[r]x: skew(r) @ v = r x v."""
    return np.array([[0.0, -r[2], r[1]], [r[2], 0.0, -r[0]], [-r[1], r[0], 0.0]])


def test_point_stiffness_is_the_inverse_of_the_points_direct_compliance(axis_page):
    from lmguide.assembly import axis_from_case, solve_axis

    axis = axis_from_case(get_case("axis_machine_table"))
    rows = _rows(_section(axis_page, "axis"), "direct stiffness at the named points")
    assert rows
    softer = []
    for lc in axis.load_cases:
        st = solve_axis(axis, lc.name)
        a = st.active
        C = np.zeros((6, 6))
        C[np.ix_(a, a)] = np.linalg.inv(st.stiffness_matrix[np.ix_(a, a)])
        for p in sorted(axis.points_m):
            # a small rotation theta moves the point r from the mass centre by theta x r = -[r]x theta
            r = np.asarray(axis.points_m[p]) - np.asarray(st.reference_point_m)
            T = np.eye(6)
            T[:3, 3:] = -_skew(r)
            Cp = T @ C @ T.T
            row = next(x for x in rows if x[0] == lc.name and x[1] == p)
            for j, col in ((1, 6), (2, 7)):  # y and z
                assert float(row[col]) == pytest.approx(1e-6 / Cp[j, j], rel=1e-3)
                # not the stiffness matrix's diagonal at the point, which overstates it where the force turns the table
                Kp = np.linalg.inv(T.T) @ st.stiffness_matrix @ np.linalg.inv(T)
                assert float(row[col]) <= 1.001e-6 * Kp[j, j]
                softer.append(float(row[col]) < 0.9e-6 * Kp[j, j])
    assert any(softer)


def test_axis_statics_and_modal_say_they_are_one_carriage_and_give_the_machines_modes(axis_page):
    from lmguide.assembly import axis_from_case, solve_axis

    statics, modal = _text(_section(axis_page, "statics")), _text(_section(axis_page, "modal"))
    for t in (statics, modal):
        assert "this section is NOT the machine" in t and "alone" in t and "Axis section" in t
    assert "One carriage of type 'default' alone" in modal
    # the machine's modes: the generalized eigenproblem K v = w^2 M v of the table, solved here by scipy
    axis = axis_from_case(get_case("axis_machine_table"))
    st = solve_axis(axis, axis.load_cases[0].name)
    a = st.active
    w2 = scipy.linalg.eigh(st.stiffness_matrix[np.ix_(a, a)], axis.mass_matrix[np.ix_(a, a)], eigvals_only=True)
    ref = np.sqrt(np.clip(w2, 0, None)) / (2 * np.pi)
    shown = [float(r[2]) for r in _rows(_section(axis_page, "modal"), "The machine's modes")]
    assert shown == pytest.approx(np.sort(ref)[:len(shown)], rel=1e-3)
    assert "The machine's modes" in _text(_section(axis_page, "axis"))


def test_a_single_carriage_case_has_no_axis_note(own_case):
    _, _, rep = own_case
    assert "NOT the machine" not in rep.html


# a symmetric four-row 45 deg carriage (every row alike): at zero load every ball carries the same Q
_HAND = """
name = "hand45"
[ball]
diameter = "6.35 mm"
[rail]
conformity = 0.52
[block]
conformity = 0.53
[preload]
interference = "3 um"
[body]
mass = "10 kg"
jx = "0.05 kg*m^2"
jy = "0.08 kg*m^2"
jz = "0.1 kg*m^2"
[[rows]]
y = "10 mm"
z = "-8 mm"
contact_angle = "45 deg"
direction = "+y+z"
balls = 12
ball_pitch = "7 mm"
[[rows]]
y = "-10 mm"
z = "-8 mm"
contact_angle = "45 deg"
direction = "-y+z"
balls = 12
ball_pitch = "7 mm"
[[rows]]
y = "10 mm"
z = "-16 mm"
contact_angle = "45 deg"
direction = "+y-z"
balls = 12
ball_pitch = "7 mm"
[[rows]]
y = "-10 mm"
z = "-16 mm"
contact_angle = "45 deg"
direction = "-y-z"
balls = 12
ball_pitch = "7 mm"
"""


def test_the_sweeps_load_scale_is_not_called_the_preload_force(tmp_path):
    p = tmp_path / "hand45.toml"
    p.write_text(_HAND, encoding="utf-8")
    text = _text(_section(build_report(load_case(p)).html, "statics"))
    m = re.search(r"from -(\S+) N to \+(\S+) N, a load scale: the sum of the 48 balls' normal loads at zero external "
                  r"load \(not the carriage's preload force F_pre = (\S+) N", text)
    assert m, text
    total, f_pre = float(m.group(2)), float(m.group(3))
    # every ball carries Q: the sum is 48 Q, the two rows pressed downwards push with 24 Q sin 45 deg
    assert f_pre / total == pytest.approx(math.sin(math.radians(45)) / 2, rel=1e-3)


def test_inline_materials_show_their_constants(tmp_path):
    p = tmp_path / "inline.toml"
    p.write_text(_HAND.replace('[rail]\nconformity = 0.52',
                               '[rail]\nconformity = 0.52\nmaterial = { youngs_modulus = "2.1e11 Pa", '
                               'poisson_ratio = 0.29, density = "7800 kg/m^3" }'), encoding="utf-8")
    rows = _rows(_section(build_report(load_case(p)).html, "case"), "Case values")
    rail = next(r for r in rows if r[0] == "rail.material")
    assert rail[1] == "inline: E 210 GPa, nu 0.29, density 7800 kg/m^3"
    block = next(r for r in rows if r[0] == "block.material")
    assert block[1].startswith("steel: E ")


def test_the_reports_newton_iterations_are_the_equilibrium_commands(tmp_path, capsys):
    from lmguide.cli.main import run

    p = tmp_path / "hand45.toml"
    p.write_text(_HAND + '[load]\nfz = "-500 N"\nmx = "3 N*m"\n', encoding="utf-8")
    assert run(["equilibrium", str(p)]) == 0
    cli = int(re.search(r"(\d+) Newton iterations", capsys.readouterr().out).group(1))
    rep = int(re.search(r"\((\d+) Newton iterations?,", _text(_section(build_report(load_case(p)).html,
                                                                        "statics"))).group(1))
    assert rep == cli


# --- the study section ---------------------------------------------------------------------------------


def _run_study(folder, case_file: str):
    """A two-design grid study of ``case_file`` run in ``folder`` (the working folder), its store runs/s."""
    from lmguide.studies.engine import run_study
    from lmguide.studies.spec import read_study

    (folder / "runs").mkdir()
    spec = folder / "study.toml"
    spec.write_text(f'[study]\ncase = "{case_file}"\nmethod = "grid"\noutputs = ["frequencies"]\nstore = "runs/s"\n'
                    '[[parameters]]\npath = "preload.interference"\nvalues = ["3 um", "4 um"]\n'
                    '[[limits]]\noutput = "freq_rolling_hz"\nmax = 1e6\n', encoding="utf-8")
    run_study(read_study(spec.relative_to(folder)))
    return folder / "runs" / "s"


def test_the_study_base_case_is_compared_by_content_not_by_name(tmp_path, monkeypatch):
    ran = tmp_path / "ran"
    ran.mkdir()
    shutil.copy(str(case_path("yi2007")), ran / "base.toml")
    monkeypatch.chdir(ran)
    store = _run_study(ran, "base.toml")  # the manifest names the case 'base.toml', the case is named 'yi2007'
    elsewhere = tmp_path / "elsewhere"
    elsewhere.mkdir()
    monkeypatch.chdir(elsewhere)  # the report is made from another folder
    same = _text(_section(build_report(load_case(ran / "base.toml"), study=store).html, "study"))
    assert "Study 'study' of base case 'base.toml'" in same
    assert "is not this report's case" not in same and "was not found" not in same
    # the same content under another file name is the same case
    shutil.copy(ran / "base.toml", elsewhere / "copy.toml")
    copy = _text(_section(build_report(load_case(elsewhere / "copy.toml"), study=store).html, "study"))
    assert "is not this report's case" not in copy and "was not found" not in copy
    # another preload is another case, named by the field that differs
    other = elsewhere / "other.toml"
    text = (ran / "base.toml").read_text(encoding="utf-8")
    m = re.search(r'(interference\s*=\s*)(\{[^}\n]*\}|"[^"\n]*")', text)
    other.write_text(text[:m.start()] + 'interference = "5 um"' + text[m.end():], encoding="utf-8")
    note = _text(_section(build_report(load_case(other), study=store).html, "study"))
    assert "The study's base case 'base.toml' (as read now) is not this report's case" in note
    assert "preload.interference" in note
    # limits read as inequalities, in the output's unit
    assert "freq_rolling_hz <= 1e+06 Hz" in note and "None" not in note


def test_limits_and_engineering_units():
    from lmguide.report.sections.study import _limit_text, display_unit

    assert _limit_text({"output": "freq_rolling_hz", "minimum": 50.0, "maximum": None}, "Hz") == \
        "freq_rolling_hz >= 50 Hz"
    assert _limit_text({"output": "max_contact_pressure_pa", "minimum": None, "maximum": 4.2e9}, "Pa") == \
        "max_contact_pressure_pa <= 4.2 GPa"
    assert _limit_text({"output": "k_z_z", "minimum": 2e8, "maximum": 9e8}, "N/m") == "200 N/um <= k_z_z <= 900 N/um"
    assert display_unit("Pa", 1.2e9) == (1e9, "GPa") and display_unit("Pa", 8e8) == (1e6, "MPa")
    assert display_unit("N/m", 4e8) == (1e6, "N/um") and display_unit("m/N", 4.6e-10) == (1e-9, "um/kN")
    assert display_unit("Hz", 600.0) == (1.0, "Hz")


# --- figures --------------------------------------------------------------------------------------------


def test_solid_mode_names_are_not_doubled_and_every_flexible_mode_is_kept():
    from lmguide.report.animation import surface_animation
    from lmguide.report.sections.modal import solid_rows

    rows = solid_rows(["x", "rolling", "flexible", "bouncing", "flexible"], [0.0, 50.0, 900.0, 950.0, 1200.0],
                      [False, False, True, True, True], [True, False, False, False, False])
    assert rows == {"rolling": 50.0, "flexible 1": 900.0, "bouncing (flexible)": 950.0, "flexible 2": 1200.0}
    pts = np.array([[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0], [0, 0, 1], [1, 0, 1], [1, 1, 1], [0, 1, 1]], float)
    fig = surface_animation(pts, np.arange(8)[None, :], np.ones((8, 3, 2)), [900.0, 950.0], ["flexible", "bouncing"],
                            [True, True], title="t", n_phases=4)
    labels = [b.label for b in fig.layout.updatemenus[0].buttons]
    assert labels[:2] == ["1: flexible 900.0 Hz", "2: bouncing (flexible) 950.0 Hz"]


def test_the_life_chart_starts_below_the_shortest_life():
    from lmguide.report.page import Figure
    from lmguide.report.sections.ratings import render

    fig = next(i.figure for i in render(ReportContext(get_case("axis_machine_table"))).items if isinstance(i, Figure))
    lives = [v for t in fig.data for v in t.y if v is not None]
    lo, hi = fig.layout.yaxis.range
    assert lo <= math.log10(min(lives)) - 1 and hi > math.log10(max(lives))


def test_every_friction_loop_can_be_seen_alone(friction_case_file):
    from lmguide.report.page import Figure
    from lmguide.friction.levels import BREAKAWAY_SHARES as FORCE_SHARES
    from lmguide.report.sections.friction import render

    fig = next(i.figure for i in render(ReportContext(load_case(friction_case_file))).items if isinstance(i, Figure))
    amps = [float(t.name.split("=")[1].split()[0]) for t in fig.data]
    assert len(amps) == len(FORCE_SHARES) and amps == sorted(amps, reverse=True)  # the smallest drawn last, on top
    buttons = fig.layout.updatemenus[0].buttons
    assert len(buttons) == len(amps) + 1
    for b in buttons[1:]:
        assert sum(b.args[0]["visible"]) == 1 and b.args[1]["xaxis.autorange"]
    assert len({t.line.color for t in fig.data}) == len(amps)


@pytest.mark.parametrize("lo,hi,n", [(-45.0, 45.0, 2), (-20.0, 25.0, 2), (-330.0, 330.0, 7), (-8.0, 31.0, 3),
                                     (0.0, 1.0, 2)])
def test_3d_tick_steps_give_a_few_round_labels(lo, hi, n):
    from lmguide.report.figures import _tick_step

    step = _tick_step(lo, hi, n)
    labels = math.floor(hi / step) - math.ceil(lo / step) + 1
    mantissa = step / 10 ** math.floor(math.log10(step))
    assert 2 <= labels <= 2 * n + 1 and any(math.isclose(mantissa, m) for m in (1.0, 2.0, 2.5, 5.0))


def test_the_axis_section_animates_the_machines_modes_on_its_table_and_carriages():
    from lmguide.assembly import axis_from_case
    from lmguide.case.sections.axis import read_table_boxes
    from lmguide.report.page import Figure
    from lmguide.report.sections.axis import render

    case = get_case("axis_machine_table")
    ctx = ReportContext(case)
    figs = [i.figure for i in render(ctx).items if isinstance(i, Figure) and i.figure.frames]
    assert len(figs) == 1
    modes = ctx.axis_modes
    assert len(figs[0].frames) == 16 * len(modes.freq_hz)  # every mode, 16 phases each
    geo = ctx.axis_geometry
    axis = axis_from_case(case)
    # the table box where the file puts it, in the frame of the moving mass centre
    (centre, size), = read_table_boxes(case.sections["axis"])
    table = next(b for b in geo.boxes if b.name.startswith("table box"))
    c = np.asarray(axis.mass_centre_m)
    np.testing.assert_allclose(np.add(table.lo, table.hi) / 2, np.asarray(centre) - c, atol=1e-12)
    np.testing.assert_allclose(np.subtract(table.hi, table.lo), size, atol=1e-12)
    # one colour group per carriage, the rails fixed
    assert sorted(set(geo.ball_row.tolist())) == list(range(len(axis.carriages)))
    assert [b.moving for b in geo.boxes if b.name.startswith("rail")] == [False] * len(axis.rails)


def test_a_limit_is_written_in_the_unit_of_its_outputs_distribution_row(tmp_path, monkeypatch):
    """The pressure's distribution row is in MPa (its median is under 1 GPa): its 1.2 GPa limit reads 1200 MPa
    there too, also where the study gives that limit twice (one entry in the analysis)."""
    from lmguide.report.sections.study import render as study_section
    from lmguide.studies.engine import run_study
    from lmguide.studies.spec import read_study

    monkeypatch.chdir(tmp_path)
    spec = tmp_path / "study.toml"
    spec.write_text('[study]\ncase = "yi2007"\nmethod = "grid"\noutputs = ["max_contact_pressure_pa"]\nstore = "s"\n'
                    '[[parameters]]\npath = "preload.interference"\nvalues = ["3 um", "4 um"]\n'
                    '[[limits]]\noutput = "max_contact_pressure_pa"\nmax = 1.2e9\n'
                    '[[limits]]\noutput = "max_contact_pressure_pa"\nmax = 1.2e9\n', encoding="utf-8")
    run_study(read_study(spec.relative_to(tmp_path)))
    from lmguide.report.context import ReportOptions
    from lmguide.report.page import Table

    items = study_section(ReportContext(get_case("yi2007"), ReportOptions(study=tmp_path / "s"))).items
    dist = next(i for i in items if isinstance(i, Table) and i.caption.startswith("Distribution"))
    row = next(r for r in dist.rows if r[0] == "max_contact_pressure_pa")
    assert row[1] == "MPa" and 1 <= float(row[6]) < 1000  # the median, in MPa
    limits = next(i for i in items if isinstance(i, Table) and i.caption.startswith("The study's limits"))
    assert [r[0] for r in limits.rows] == ["max_contact_pressure_pa <= 1200 MPa"]
