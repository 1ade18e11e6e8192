"""Size before work for the solid models: the table's mesh is estimated from its grid lines and refused,
before any meshing, where it would not fit, naming the setting and the smallest mesh size allowed; the
carriage's refusal names the setting that makes the mesh too large; settings and options are named in
the solid models' errors; modes cut to what the mesh allows are said to be. A convergence study is
estimated mesh by mesh (dof counted by hand) and refused, before any solving, past the machine's memory
or time limit, naming the smallest base mesh size that fits."""

import dataclasses
import math
import re

import numpy as np
import pytest

import lmguide.ballset
import lmguide.budget
from lmguide.assembly import axis_from_case
from lmguide.budget import SizeError
from lmguide.case.model import Material
from lmguide.cli.main import run
from lmguide.errors import CaseError, SolverError
from lmguide.modal.solid.eigen import modes_to_compute, needs_package
from lmguide.modal.solid.geometry import Box
from lmguide.modal.solid.settings import settings_from_case
from lmguide.modal.solid.size import check_solid, estimate_solid
from lmguide.modal.solid.table import (TableSettings, build_solid_table, check_table_size, estimate_table,
                                       solve_solid_table)
from lmguide.parameters import case_path, get_case

PLATE = Box(-0.3, 0.3, -0.2, 0.2, 0.04, 0.1)  # 600 x 400 x 60 mm


def _limit(monkeypatch, nbytes):
    monkeypatch.setattr(lmguide.budget, "memory_limit_bytes", lambda: float(nbytes))


@pytest.mark.parametrize("h", [0.02, 0.007, 0.05])
def test_the_table_estimate_counts_the_nodes_of_a_structured_box_mesh(h):
    n = [math.ceil(round(d / h, 9)) for d in (0.6, 0.4, 0.06)]
    vertices = (n[0] + 1) * (n[1] + 1) * (n[2] + 1)
    edges = (n[0] * (n[1] + 1) * (n[2] + 1) + (n[0] + 1) * n[1] * (n[2] + 1) + (n[0] + 1) * (n[1] + 1) * n[2])
    for element, nodes in (("hex8", vertices), ("hex20", vertices + edges)):
        est = estimate_table([PLATE], h, element)
        assert f"{3 * nodes:.3g} dof" in est.what
        assert est.memory_bytes == pytest.approx(lmguide.modal.solid.size.DOF_BYTES * 3 * nodes)
        assert "per dof" in est.basis and "SuperLU" in est.basis


def test_break_lines_on_the_grid_add_no_nodes_and_others_do():
    on_grid = {0: np.array([-0.1, 0.1]), 1: np.array([0.0])}
    off_grid = {0: np.array([-0.11])}
    base = estimate_table([PLATE], 0.02, "hex8").memory_bytes
    assert estimate_table([PLATE], 0.02, "hex8", on_grid).memory_bytes == pytest.approx(base)
    assert estimate_table([PLATE], 0.02, "hex8", off_grid).memory_bytes > base


def test_a_table_mesh_too_large_is_refused_naming_the_field_and_the_smallest_mesh_size(monkeypatch):
    _limit(monkeypatch, 2 * estimate_table([PLATE], 0.02, "hex8").memory_bytes)
    check_table_size([PLATE], 0.02, "hex8")  # fits
    with pytest.raises(SizeError) as exc:
        check_table_size([PLATE], 0.002, "hex8")
    msg = str(exc.value)
    assert exc.value.field == "axis.solid_table.mesh_size" and msg.startswith("axis.solid_table.mesh_size: ")
    assert "more than" in msg and "allowed" in msg and "per dof" in msg
    least = float(re.search(r"at least ([0-9.]+) mm", msg).group(1)) * 1e-3
    limit = lmguide.budget.memory_limit_bytes()
    assert estimate_table([PLATE], least, "hex8").memory_bytes <= limit   # the size named fits
    assert estimate_table([PLATE], 0.98 * least, "hex8").memory_bytes > limit  # and is about the smallest that does
    assert 0.002 < least < 0.02


def test_quadratic_bricks_refused_also_suggest_linear_ones(monkeypatch):
    _limit(monkeypatch, 2 * estimate_table([PLATE], 0.02, "hex8").memory_bytes)
    with pytest.raises(SizeError, match="element = 'hex8'"):
        check_table_size([PLATE], 0.01, "hex20", field="mesh_size_m")


def _case():
    return get_case("axis_machine_table")


def _settings(**kw):
    mat = Material(name="test", youngs_modulus=110e9, poisson_ratio=0.26, density=7200.0)
    return TableSettings(kw.pop("mesh_size_m", 0.04), mat, kw.pop("L", 0.084), kw.pop("W", 0.048),
                         point_radius_m=0.06, **kw)


def test_the_solid_table_is_refused_before_meshing(monkeypatch):
    import lmguide.modal.solid.table as table

    def no_meshing(*a, **k):
        raise AssertionError("meshed before the size check")

    monkeypatch.setattr(table, "boxes_mesh", no_meshing)
    _limit(monkeypatch, 2**30)
    c = _case()
    ax = axis_from_case(c)
    with pytest.raises(SizeError) as exc:
        build_solid_table(ax, c, mesh_size_m=1e-3)
    assert exc.value.field == "mesh_size_m"  # the library's parameter, as given
    with pytest.raises(SizeError) as exc:
        build_solid_table(ax, c, _settings(mesh_size_m=1e-3))
    assert exc.value.field == "axis.solid_table.mesh_size"


def _write_case(tmp_path, old, new):
    text = case_path("axis_machine_table").read_text(encoding="utf-8")
    assert old in text
    path = tmp_path / "axis.toml"
    path.write_text(text.replace(old, new), encoding="utf-8")
    return str(path)


def test_a_fine_table_mesh_in_the_case_is_refused_on_the_command_line(tmp_path, capsys, monkeypatch):
    _limit(monkeypatch, 2**30)
    path = _write_case(tmp_path, 'mesh_size = { value = "20 mm"', 'mesh_size = { value = "0.5 mm"')
    code = run(["equilibrium", path, "--solid-table"])
    err = capsys.readouterr().err
    assert code == 2
    assert err.startswith("error: axis.solid_table.mesh_size: ") and "at least" in err and "Traceback" not in err


def test_a_fine_table_mesh_option_is_refused_with_the_smallest_size(capsys, monkeypatch):
    _limit(monkeypatch, 2**30)
    code = run(["modal", "axis_machine_table", "--model", "solid", "--mesh-size", "1 mm", "--n-modes", "3"])
    err = capsys.readouterr().err
    assert code == 2
    assert err.startswith("error: ") and "at least" in err and "mm" in err and "Traceback" not in err
    assert "axis.solid_table.mesh_size" not in err  # the case's value was not the one too small


@pytest.mark.parametrize("L, W, field", [(5.0, 0.048, "axis.solid_table.carriage_length"),
                                         (0.084, 3.0, "axis.solid_table.carriage_width")])
def test_a_mounting_face_larger_than_the_table_names_the_dimension_given(L, W, field):
    c = _case()
    with pytest.raises(CaseError) as exc:
        build_solid_table(axis_from_case(c), c, _settings(L=L, W=W))
    assert exc.value.field == field


@pytest.mark.skipif(not [n for n in ("cholmod", "pardiso") if needs_package(n)],
                    reason="every factorization's package is installed here")
def test_an_unavailable_factorization_names_the_solid_tables_field():
    name = next(n for n in ("cholmod", "pardiso") if needs_package(n))
    c = _case()
    with pytest.raises(SolverError) as exc:
        solve_solid_table(axis_from_case(c), c, table=build_solid_table(axis_from_case(c), c,
                                                                        _settings(factorization=name)))
    assert str(exc.value).startswith("axis.solid_table.factorization: ")


def test_the_carriage_refusal_names_the_corner_mesh_size_when_the_grading_makes_it_too_large(monkeypatch):
    s = settings_from_case(get_case("yi2007"))
    uniform = dataclasses.replace(s, corner_mesh_size_m=None)
    graded = dataclasses.replace(s, corner_mesh_size_m=1e-6)
    _limit(monkeypatch, 2 * estimate_solid(uniform).memory_bytes)
    assert estimate_solid(graded).memory_bytes > lmguide.budget.memory_limit_bytes()
    check_solid(uniform)
    with pytest.raises(SizeError) as exc:
        check_solid(graded)
    assert exc.value.field == "solid.corner_mesh_size" and "corner" in str(exc.value)
    with pytest.raises(SizeError) as exc:
        check_solid(dataclasses.replace(uniform, mesh_size_m=s.mesh_size_m / 20))
    assert exc.value.field == "solid.mesh_size"


@pytest.mark.parametrize("args, option", [(["--corner-mesh-size", "0.001 mm"], "--corner-mesh-size"),
                                          (["--mesh-size", "0.1 mm"], "--mesh-size"),
                                          (["--mesh-size", "10 m"], "--mesh-size")])
def test_the_carriage_solid_model_names_the_option_given(args, option, capsys, monkeypatch):
    s = settings_from_case(get_case("yi2007"))
    _limit(monkeypatch, 2 * estimate_solid(dataclasses.replace(s, corner_mesh_size_m=None)).memory_bytes)
    code = run(["modal", "yi2007", "--model", "solid", *args])
    err = capsys.readouterr().err
    assert code == 2
    assert err.startswith(f"error: {option}: ") and "solid.mesh_size:" not in err and "Traceback" not in err
    assert len(err.strip().splitlines()) == 1


def test_modes_to_compute_says_when_the_mesh_allows_fewer_than_asked():
    assert modes_to_compute(10, 100) == (10, [])
    n, warnings = modes_to_compute(200, 150)
    assert n == 148 and len(warnings) == 1 and "200 modes asked for" in warnings[0] and "148" in warnings[0]


def test_modes_cut_to_the_mesh_are_warned_on_stderr_and_in_json(capsys):
    import json

    code = run(["modal", "yi2007", "--model", "solid", "--mesh-size", "100 mm", "--corner-mesh-size", "100 mm",
                "--n-modes", "200", "--json"])
    cap = capsys.readouterr()
    assert code == 0
    r = json.loads(cap.out)["result"]
    assert len(r["freq_hz"]) < 200
    assert any("200 modes asked for" in w and f"only {len(r['freq_hz'])} computed" in w for w in r["warnings"])
    assert "warning: 200 modes asked for" in cap.err


def test_the_progress_display_leaves_nothing_on_a_standard_error_that_is_not_a_terminal(capsys):
    from lmguide.cli.solid import _progress

    with _progress() as prog:
        task = prog.add_task("meshing", total=None)
        prog.update(task, description="assembly")
    assert capsys.readouterr().err == ""


def test_a_refused_solid_run_starts_standard_error_with_its_message(capsys):
    code = run(["modal", "yi2007", "--model", "solid", "--mesh-size", "10 m"])
    assert code == 2
    assert capsys.readouterr().err.startswith("error: ")


# --- the convergence study: estimated before any solving, refused past the machine ---

def _saddle_settings(h):
    """yi2007's settings on a saddle whose every face lies on a uniform grid of ``h`` = 10 mm: LM block
    120 x 60 x 40 mm with a 20 x 20 mm channel, payload 160 x 100 x 40 mm on top; a uniform grid."""
    from lmguide.modal.solid.geometry import BlockGeometry

    s = settings_from_case(get_case("yi2007"))
    g = s.geometry
    geometry = BlockGeometry(0.12, 0.06, 0.04, 0.02, 0.02, 0.16, 0.10, 0.04, g.block_material, g.steel_material)
    return s.replace(geometry=geometry, mesh_size_m=h, corner_mesh_size_m=None)


def _grid_entities(nx, ny, nz):
    """Vertices and edges of a box of nx x ny x nz bricks, and those of its top face (nx x ny)."""
    v = (nx + 1) * (ny + 1) * (nz + 1)
    e = nx * (ny + 1) * (nz + 1) + (nx + 1) * ny * (nz + 1) + (nx + 1) * (ny + 1) * nz
    return v, e, (nx + 1) * (ny + 1), nx * (ny + 1) + (nx + 1) * ny


def _hand_count(r):
    """Vertices and edges of the saddle of :func:`_saddle_settings` refined r times: the payload, the bridge
    under it and the two legs under the bridge (in bricks of 10 mm / r), each face shared with the box above
    counted once."""
    total_v = total_e = 0
    for (nx, ny, nz), shares_top in (((16, 10, 4), False), ((12, 6, 2), True), ((12, 2, 2), True),
                                     ((12, 2, 2), True)):
        v, e, v_top, e_top = _grid_entities(r * nx, r * ny, r * nz)
        total_v += v - (v_top if shares_top else 0)
        total_e += e - (e_top if shares_top else 0)
    return total_v, total_e


def test_the_convergence_estimate_counts_the_dof_of_each_nested_mesh_by_hand():
    from lmguide.modal.solid.convergence import estimate_convergence

    est = estimate_convergence(_saddle_settings(0.01), (1, 2, 4), cross_check="hex20")
    expected = [3 * _hand_count(r)[0] for r in (1, 2, 4)] + [3 * sum(_hand_count(2))]
    assert [m.n_dof for m in est.meshes] == expected
    assert [(m.element, m.refinement, m.cross_check) for m in est.meshes] == [
        ("hex8", 1, False), ("hex8", 2, False), ("hex8", 4, False), ("hex20", 2, True)]
    assert [m.mesh_size_m for m in est.meshes] == pytest.approx([0.01, 0.005, 0.0025, 0.005])
    assert est.memory_bytes == pytest.approx(lmguide.modal.solid.size.DOF_BYTES * expected[2])  # the largest
    summary = est.summary()
    assert " / ".join(f"{n:,}" for n in expected[:3]) in summary and f"{expected[3]:,}" in summary


def test_the_estimate_counts_the_nodes_of_the_built_mesh_where_boxes_share_faces():
    # a graded grid whose lines do not fall on round values: the count of the grid lines alone against the
    # nodes the mesher keeps (the boxes share faces: each shared node once)
    from lmguide.modal.solid.mesh import structured_mesh
    from lmguide.modal.solid.size import dof_count

    s = settings_from_case(get_case("yi2007"))
    for element, r in (("hex8", 1), ("hex8", 2), ("hex20", 1)):
        t = s.replace(mesh_size_m=0.03, mesh_refinement=r, corner_mesh_size_m=0.008, element=element)
        mesh = structured_mesh(t.geometry, t.mesh_size_m, r, corner_size=t.corner_mesh_size_m, growth=t.mesh_growth)
        edges = set()
        for h in mesh.hexes:  # the 12 edges of each brick (VTK order), each once
            for a, b in ((0, 1), (1, 2), (2, 3), (3, 0), (4, 5), (5, 6), (6, 7), (7, 4), (0, 4), (1, 5), (2, 6),
                         (3, 7)):
                edges.add((min(h[a], h[b]), max(h[a], h[b])))
        nodes = mesh.n_nodes + (len(edges) if element == "hex20" else 0)
        assert dof_count(t)[0] == 3 * nodes


def test_the_time_estimate_is_a_range_growing_at_least_as_the_dof_count():
    from lmguide.modal.solid.size import SECONDS_PER_DOF, solve_seconds

    for element, (low, high, n_ref) in SECONDS_PER_DOF.items():
        lo, hi = solve_seconds(n_ref, element)
        assert lo == pytest.approx(low * n_ref) and hi == pytest.approx(high * n_ref) and lo < hi
        lo4, hi4 = solve_seconds(4 * n_ref, element)
        assert lo4 == pytest.approx(4 * lo) and hi4 == pytest.approx(16 * hi)  # the square above n_ref


def test_a_convergence_study_past_the_memory_is_refused_before_solving_naming_the_base_size(monkeypatch):
    import lmguide.modal.solid.convergence as conv

    def no_solving(*a, **k):
        raise AssertionError("solved before the size check")

    monkeypatch.setattr(conv, "solid_modes", no_solving)
    monkeypatch.setattr(lmguide.ballset, "solve_equilibrium", no_solving)
    s = _saddle_settings(0.01)
    args = ((1, 2, 4), "hex20")
    coarse = conv.estimate_convergence(s.replace(mesh_size_m=0.02), *args)
    _limit(monkeypatch, 1.5 * coarse.memory_bytes)
    with pytest.raises(SizeError) as exc:
        conv.convergence_study(get_case("yi2007"), settings=s, cross_check="hex20")
    msg = str(exc.value)
    assert exc.value.field == "solid.mesh_size" and msg.startswith("solid.mesh_size: ")
    assert "largest mesh" in msg and "refinement 4" in msg and "memory" in msg and "--mesh-size" in msg
    least = float(re.search(r"at least ([0-9.]+) mm", msg).group(1)) * 1e-3
    limit = lmguide.budget.memory_limit_bytes()
    assert conv.estimate_convergence(s.replace(mesh_size_m=least), *args).memory_bytes <= limit  # fits
    assert conv.estimate_convergence(s.replace(mesh_size_m=0.98 * least), *args).memory_bytes > limit  # barely
    assert 0.01 < least <= 0.02
    conv.check_convergence(s.replace(mesh_size_m=0.02), *args)  # what fits is not refused


def test_a_convergence_study_past_the_time_limit_is_refused_naming_the_base_size(monkeypatch):
    import lmguide.modal.solid.convergence as conv

    s = _saddle_settings(0.01)
    args = ((1, 2, 4), "hex20")
    low = conv.estimate_convergence(s, *args).seconds[0]
    monkeypatch.setenv("LMGUIDE_TIME_LIMIT_S", str(0.5 * low))
    with pytest.raises(SizeError) as exc:
        conv.check_convergence(s, *args)
    msg = str(exc.value)
    assert exc.value.field == "solid.mesh_size" and "would take" in msg and "LMGUIDE_TIME_LIMIT_S" in msg
    least = float(re.search(r"at least ([0-9.]+) mm", msg).group(1)) * 1e-3
    assert conv.estimate_convergence(s.replace(mesh_size_m=least), *args).seconds[0] <= 0.5 * low
    assert least > 0.01


def test_a_convergence_study_too_large_by_its_grading_names_the_corner_mesh_size(monkeypatch):
    import lmguide.modal.solid.convergence as conv

    s = settings_from_case(get_case("yi2007"))
    uniform = s.replace(mesh_size_m=0.024, corner_mesh_size_m=None)
    _limit(monkeypatch, 2 * conv.estimate_convergence(uniform).memory_bytes)
    with pytest.raises(SizeError) as exc:
        conv.check_convergence(s.replace(mesh_size_m=0.024, corner_mesh_size_m=2e-5))
    assert exc.value.field == "solid.corner_mesh_size" and "corner" in str(exc.value)


def test_a_refused_convergence_study_names_the_option_given_on_the_command_line(capsys, monkeypatch):
    import lmguide.modal.solid.convergence as conv

    s = settings_from_case(get_case("yi2007")).replace(mesh_size_m=0.048, corner_mesh_size_m=None)
    _limit(monkeypatch, 1.5 * conv.estimate_convergence(s, cross_check="hex20").memory_bytes)
    code = run(["modal", "yi2007", "--model", "solid", "--convergence", "--mesh-size", "24 mm",
                "--corner-mesh-size", "24 mm"])
    err = capsys.readouterr().err
    assert code == 2
    assert err.startswith("error: --mesh-size: ") and "at least" in err and "Traceback" not in err
    assert "convergence: " not in err  # refused before the estimate line and any mesh
    assert len(err.strip().splitlines()) == 1
