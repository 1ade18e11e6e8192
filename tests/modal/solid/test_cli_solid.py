"""``lmguide modal CASE --model solid``: JSON, tables, VTU output, convergence, bad input."""

import json

import meshio
import pytest

from lmguide.cli.main import run


def _json(capsys, *args):
    code = run(["modal", "yi2007", "--model", "solid", "--json", *args])
    out = capsys.readouterr().out
    assert code == 0
    return json.loads(out)


def test_json_has_frequencies_names_flags_and_solver(capsys):
    data = _json(capsys, "--mesh-size", "12 mm", "--corner-mesh-size", "12 mm", "--n-modes", "7")
    r = data["result"]
    assert len(r["freq_hz"]) == 7 and r["mode_names"][0] == "translation"
    assert r["free"][0] and r["flexible"][6] and not any(r["flexible"][:6])
    assert "sigma" in r["solver"] and r["factorization"] in ("superlu", "cholmod", "pardiso")
    assert r["element"] == "hex8"


def test_order_2_uses_20_node_bricks(capsys):
    r = _json(capsys, "--mesh-size", "20 mm", "--corner-mesh-size", "20 mm", "--order", "2", "--n-modes", "6")["result"]
    assert r["element"] == "hex20"


def test_convergence_prints_nested_meshes_their_errors_and_the_cross_check(capsys):
    code = run(["modal", "yi2007", "--model", "solid", "--mesh-size", "48 mm", "--corner-mesh-size", "48 mm",
                "--convergence", "--n-modes", "6"])
    out = capsys.readouterr().out
    assert code == 0
    assert "mesh convergence" in out and "48" in out and "24" in out and "12" in out
    assert "Richardson" in out and "hex20" in out
    assert "refinement is monotone" in out and "estimated error of the finest mesh" in out


def test_convergence_json_has_each_mesh_and_the_estimate(capsys):
    c = _json(capsys, "--mesh-size", "48 mm", "--corner-mesh-size", "24 mm", "--convergence", "--n-modes", "6")
    c = c["convergence"]
    assert c["corner_mesh_size_m"] == pytest.approx(0.024)  # graded toward the re-entrant edges
    assert all(u is None or u <= c["max_order"] for u in c["extrapolation_order"])
    assert c["mesh_size_m"] == pytest.approx([0.048, 0.024, 0.012])
    assert c["refinements"] == [1, 2, 4]
    assert len(c["freq_hz"]) == 3 and c["change_pct"][0][0] is None
    f = c["freq_hz"]
    assert c["change_pct"][2][0] == pytest.approx(100 * (f[2][0] / f[1][0] - 1))
    assert c["monotone"] is True
    assert c["cross_check"]["element"] == "hex20"
    assert len(c["extrapolated_hz"]) == len(c["mode_names"])


def test_convergence_says_its_estimate_and_each_mesh_on_a_standard_error_that_is_not_a_terminal(capsys):
    # capsys's standard error is no terminal, as a file or a pipe: plain lines, no live display
    code = run(["modal", "yi2007", "--model", "solid", "--json", "--mesh-size", "48 mm", "--corner-mesh-size",
                "48 mm", "--convergence", "--n-modes", "6"])
    cap = capsys.readouterr()
    assert code == 0
    c = json.loads(cap.out)["convergence"]
    lines = [line for line in cap.err.splitlines() if line.startswith("convergence: ")]
    assert "\x1b" not in cap.err and "\r" not in cap.err  # no terminal control codes
    assert len(lines) == 1 + 4 + 1  # the estimate, one line as each mesh starts, one at the end
    n = c["n_dof"] + [c["cross_check"]["n_dof"]]  # the meshes as built
    assert lines[0].startswith(f"convergence: meshes of {n[0]:,} / {n[1]:,} / {n[2]:,} dof (hex8) and a hex20 "
                               f"cross-check of {n[3]:,} dof; the largest needs")
    assert " to " in lines[0] and "memory" in lines[0]  # a time range and the memory
    for k in range(4):
        assert lines[1 + k].startswith(f"convergence: mesh {k + 1}/4 (") and f"{n[k]:,} dof" in lines[1 + k]
    assert "cross-check" in lines[4] and "took" in lines[5]
    assert [m["n_dof"] for m in c["estimate"]["meshes"]] == n


def test_springs_choice_is_shown_and_applies_to_the_solid_model(capsys):
    d = _json(capsys, "--mesh-size", "24 mm", "--corner-mesh-size", "24 mm", "--n-modes", "6", "--springs", "normal")
    assert d["springs"] == "normal" and d["result"]["spring_model"] == "normal"
    d = _json(capsys, "--mesh-size", "24 mm", "--corner-mesh-size", "24 mm", "--n-modes", "6")
    assert d["springs"] == "tangent"  # the default, as for the rigid model


def test_vtu_is_written_and_not_overwritten_without_force(tmp_path, capsys):
    out = tmp_path / "modes.vtu"
    code = run(["modal", "yi2007", "--model", "solid", "--mesh-size", "12 mm", "--corner-mesh-size", "12 mm",
                "--n-modes", "6", "--vtu", str(out)])
    capsys.readouterr()
    assert code == 0
    m = meshio.read(out)
    assert len(m.point_data) == 6 and any("rolling" in k for k in m.point_data)
    before = out.read_bytes()
    code = run(["modal", "yi2007", "--model", "solid", "--mesh-size", "12 mm", "--corner-mesh-size", "12 mm",
                "--vtu", str(out)])
    err = capsys.readouterr().err
    assert code == 2 and "--force" in err and out.read_bytes() == before
    code = run(["modal", "yi2007", "--model", "solid", "--mesh-size", "12 mm", "--corner-mesh-size", "12 mm",
                "--n-modes", "6", "--vtu", str(out), "--force"])
    assert code == 0
    assert [p.name for p in tmp_path.iterdir()] == ["modes.vtu"]  # no temporary file left


@pytest.mark.parametrize("args,message", [
    (["--mesh-size", "-3 mm"], "--mesh-size"),
    (["--mesh-size", "0 mm"], "--mesh-size"),
    (["--mesh-size", "3 kg"], "not a length"),
    (["--order", "3"], "--order"),
    (["--vtu", "modes.txt"], ".vtu"),
    (["--mesh-size", "0.4 mm", "--vtu", "modes.vtu"], "dof"),  # some 4e7 dof, 1 TB: refused before meshing
    (["--corner-mesh-size", "0 mm"], "--corner-mesh-size"),
    (["--corner-mesh-size", "2 s"], "not a length"),
])
def test_bad_input_ends_in_one_message_and_exit_2(args, message, capsys, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    code = run(["modal", "yi2007", "--model", "solid", *args])
    cap = capsys.readouterr()
    assert code == 2
    assert message in cap.err and "Traceback" not in cap.err
    assert list(tmp_path.iterdir()) == []


def test_case_without_solid_section_is_refused_saying_what_to_add(tmp_path, capsys):
    from lmguide.parameters import case_path

    text = case_path("yi2007").read_text()
    (tmp_path / "plain.toml").write_text(text[:text.index("[solid]")])
    code = run(["modal", str(tmp_path / "plain.toml"), "--model", "solid"])
    err = capsys.readouterr().err
    assert code == 2 and "[solid.lm_block]" in err and "mesh_file" in err
