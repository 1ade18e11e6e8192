"""The solid table of an axis: couplings, the stiff-table limit, and bad input.

References, none of them lmguide's own solid-table output:
- the rigid fit against numpy's least squares on the same points;
- the rigid table (:mod:`lmguide.assembly.statics`, :mod:`lmguide.modal.axis`), which a table made
  stiffer and stiffer must approach, with a difference falling as 1/E (the table's compliance);
- a plate's bending, which the solid table must add: more compliance at the tool than the rigid table.
"""

import dataclasses

import numpy as np
import pytest

from lmguide.assembly import axis_from_case, solve_axis
from lmguide.case.model import Material
from lmguide.errors import CaseError, InputError
from lmguide.modal.axis import axis_modes
from lmguide.modal.solid.table import (TableSettings, build_solid_table, rigid_fit_rows, solid_table_modes,
                                       solve_solid_table, table_settings)
from lmguide.parameters import get_case

def _case():
    return get_case("axis_machine_table")


def _settings(E=110e9, **kw):
    mat = Material(name="test", youngs_modulus=E, poisson_ratio=0.26, density=7200.0)
    return TableSettings(kw.pop("mesh_size_m", 0.04), mat, 0.084, 0.048, point_radius_m=0.06, **kw)


def test_rigid_fit_rows_equal_least_squares():
    rng = np.random.default_rng(3)
    p = rng.normal(size=(12, 3))
    w = rng.uniform(0.5, 2.0, 12)
    at = np.array([0.3, -0.2, 1.1])
    u = rng.normal(size=(12, 3))
    got = rigid_fit_rows(p, w, at) @ u.ravel()
    # weighted least squares of u_i = t + theta x (p_i - at), solved independently
    rows, rhs, wts = [], [], []
    for pi, ui, wi in zip(p, u, w):
        r = pi - at
        R = np.array([[0, r[2], -r[1]], [-r[2], 0, r[0]], [r[1], -r[0], 0]])  # theta x r = R theta
        rows.append(np.hstack([np.eye(3), R]))
        rhs.append(ui)
        wts.append(np.full(3, np.sqrt(wi)))
    A = np.vstack(rows) * np.concatenate(wts)[:, None]
    b = np.concatenate(rhs) * np.concatenate(wts)
    ref = np.linalg.lstsq(A, b, rcond=None)[0]
    assert np.allclose(got, ref, rtol=1e-12, atol=1e-12)


def test_rigid_fit_rows_are_exact_for_rigid_motion():
    rng = np.random.default_rng(4)
    p = rng.normal(size=(9, 3))
    t, th = rng.normal(size=3), rng.normal(size=3) * 1e-3
    at = np.array([1.0, 2.0, -0.5])
    u = t[None, :] + np.cross(th[None, :], p - at[None, :])
    got = rigid_fit_rows(p, np.ones(9), at) @ u.ravel()
    assert np.allclose(got, np.concatenate([t, th]), atol=1e-14)


@pytest.fixture(scope="module")
def stiff():
    """The shipped machine table at 1e2 and 1e4 times cast iron's Young's modulus, and the rigid table."""
    c = _case()
    ax = axis_from_case(c)
    out = {"axis": ax, "rigid": solve_axis(ax, "milling")}
    for k in (1e2, 1e4):
        tb = build_solid_table(ax, c, _settings(110e9 * k))
        st = solve_solid_table(ax, c, "milling", table=tb)
        out[k] = (st, solid_table_modes(ax, c, st, table=tb))
    return out


def test_a_stiff_table_approaches_the_rigid_table(stiff):
    rig = stiff["rigid"]
    modes_rigid = axis_modes(stiff["axis"], rig)
    err = {}
    for k in (1e2, 1e4):
        st, md = stiff[k]
        fz = np.array([c.fz_n for c in st.carriages])
        fz_r = np.array([c.fz_n for c in rig.carriages])
        c_tool = np.diag(st.compliance_at("tool"))[1:3]
        c_rig = np.diag(rig.compliance_at("tool"))[1:3]
        rigid_like = [f for f, n in zip(md.freq_hz, md.mode_names) if n != "flexible"]
        err[k] = (np.abs(fz - fz_r).max() / np.abs(fz_r).max(), np.abs(c_tool / c_rig - 1).max(),
                  np.abs(np.array(rigid_like[:6]) / modes_rigid.freq_hz - 1).max())
    assert all(e < 1e-3 for e in err[1e4]), err
    # the difference is the table's compliance: 100 times stiffer, about 100 times smaller
    for a, b in zip(err[1e2], err[1e4]):
        assert 30 < a / b < 300, err
    st, md = stiff[1e4]
    assert md.mode_names[:6] == modes_rigid.mode_names


def test_the_table_adds_compliance_and_lowers_the_modes():
    c = _case()
    ax = axis_from_case(c)
    rig = solve_axis(ax, "milling")
    tb = build_solid_table(ax, c, _settings())
    st = solve_solid_table(ax, c, "milling", table=tb)
    share = st.table_share("tool")
    assert np.all(share[1:] > 0.05) and np.all(share < 1)
    assert np.all(np.diag(st.compliance_at("tool"))[1:3] > np.diag(rig.compliance_at("tool"))[1:3])
    # the carriages still carry the whole load: their forces balance the table's weight and the cut
    fz = sum(cl.fz_n for cl in st.carriages)
    assert fz == pytest.approx(sum(cl.fz_n for cl in rig.carriages), rel=1e-8)
    md = solid_table_modes(ax, c, st, table=tb)
    rm = axis_modes(ax, rig)
    for name in ("yawing", "pitching", "rolling"):
        f_solid = md.freq_hz[md.mode_names.index(name)]
        assert f_solid < rm.freq_hz[rm.mode_names.index(name)]
    # the meshed table weighs what its box does: 0.6 x 0.4 x 0.06 m of 7200 kg/m^3
    assert tb.mass_kg == pytest.approx(0.6 * 0.4 * 0.06 * 7200, rel=1e-12)


def test_settings_are_read_from_the_case():
    s = table_settings(_case())
    assert s.mesh_size_m == pytest.approx(0.02)
    assert s.material.youngs_modulus == pytest.approx(110e9)
    assert s.carriage_length_m == pytest.approx(0.084)


def test_missing_section_is_refused_by_name():
    c = _case()
    c2 = dataclasses.replace(c, sections={**c.sections, "axis": {**c.sections["axis"], "solid_table": None}})
    with pytest.raises(InputError, match="axis.solid_table"):
        table_settings(c2)


def _beam_axis(stiffen=1.0):
    """The shipped axis with both rails as beams on their bolts, the rails' sections and bolts ``stiffen``
    times the case's."""
    ax = axis_from_case(_case())
    rails = []
    for r in ax.rails:
        rails.append(dataclasses.replace(
            r, model="beam", area_m2=0.44e-3 * stiffen, iy_m4=1.7e-8 * stiffen, iz_m4=1.9e-8 * stiffen,
            j_m4=2.5e-8 * stiffen, bolt_pitch_m=0.06, bolt_normal_n_per_m=1.5e9 * stiffen,
            bolt_shear_n_per_m=3e8 * stiffen, bolt_rotational_nm_per_rad=1e5 * stiffen))
    return dataclasses.replace(ax, rails=tuple(rails))


def _errors(st, rig, md, rm, n_table=6):
    """Largest relative differences of carriage loads, tool compliance (y, z) and the first table modes."""
    fz = np.array([c.fz_n for c in st.carriages])
    fz_r = np.array([c.fz_n for c in rig.carriages])
    c_tool = np.diag(st.compliance_at("tool"))[1:3]
    c_rig = np.diag(rig.compliance_at("tool"))[1:3]
    f = np.array([f for f, n in zip(md.freq_hz, md.mode_names) if n != "flexible"][:n_table])
    f_r = np.asarray(rm.freq_hz)[:n_table]
    return np.abs(fz - fz_r).max() / np.abs(fz_r).max(), np.abs(c_tool / c_rig - 1).max(), np.abs(f / f_r - 1).max()


def test_a_stiff_table_on_beam_rails_approaches_the_rigid_table_on_them():
    """The reference: the rigid table on the same beam rails (lmguide.assembly.elastic, itself checked
    against Hetenyi's beam on an elastic foundation), statics and modes with the rails in the
    eigenproblem; the difference falls as 1/E."""
    c = _case()
    ax = _beam_axis()
    rig = solve_axis(ax, "milling")
    rm = axis_modes(ax, rig, n_modes=8)
    err = {}
    for k in (1e2, 1e4):
        tb = build_solid_table(ax, c, _settings(110e9 * k, n_modes=8))
        st = solve_solid_table(ax, c, "milling", table=tb)
        md = solid_table_modes(ax, c, st, table=tb)
        err[k] = _errors(st, rig, md, rm, 8)
        assert st.statics.rails is not None
        if k == 1e4:
            assert md.mode_names[:8] == rm.mode_names[:8]
            assert "rail" in md.mode_names
    assert all(e < 1e-3 for e in err[1e4]), err
    for a, b in zip(err[1e2], err[1e4]):
        assert 30 < a / b < 300, err


def test_stiff_beam_rails_approach_rigid_rails_under_the_solid_table():
    """The same solid table on rigid rails (the condensed Newton without rails) is the limit of beam rails
    whose sections and bolts grow; the rails' part of the compliance falls as 1/stiffness."""
    c = _case()
    ax_rigid = axis_from_case(c)
    tb = build_solid_table(ax_rigid, c, _settings())
    ref = solve_solid_table(ax_rigid, c, "milling", table=tb)
    err = []
    for k in (1e2, 1e4):
        ax = _beam_axis(k)
        st = solve_solid_table(ax, c, "milling", table=build_solid_table(ax, c, _settings()))
        fz = np.array([cl.fz_n for cl in st.carriages])
        fz_r = np.array([cl.fz_n for cl in ref.carriages])
        err.append((np.abs(fz - fz_r).max() / np.abs(fz_r).max(),
                    np.abs(np.diag(st.compliance_at("tool"))[1:] / np.diag(ref.compliance_at("tool"))[1:] - 1).max()))
    assert all(e < 2e-3 for e in err[1]), err
    for a, b in zip(*err):
        assert 30 < a / b < 300, err


def test_beam_rails_add_compliance_under_the_solid_table():
    c = _case()
    ax = _beam_axis()
    tb = build_solid_table(ax, c, _settings())
    st = solve_solid_table(ax, c, "milling", table=tb)
    ref = solve_solid_table(axis_from_case(c), c, "milling", table=tb)
    assert np.all(np.diag(st.compliance_at("tool"))[1:3] > np.diag(ref.compliance_at("tool"))[1:3])
    assert sum(cl.fz_n for cl in st.carriages) == pytest.approx(sum(cl.fz_n for cl in ref.carriages), rel=1e-8)
    assert any("beams on bolt springs" in n for n in st.notes)


def test_a_carriage_beyond_the_table_is_refused():
    c = _case()
    ax = axis_from_case(c)
    far = dataclasses.replace(ax, carriages=(dataclasses.replace(ax.carriages[0], x_m=0.34),) + ax.carriages[1:])
    with pytest.raises(CaseError, match="mounting face"):
        build_solid_table(far, c, _settings())


@pytest.mark.skipif(__import__("lmguide.modal.solid.calculix", fromlist=["x"]).ccx_executable() is None,
                    reason="CalculiX 'ccx' is not installed (apt-get install calculix-ccx)")
def test_calculix_gives_the_same_table_modes(tmp_path):
    from lmguide.assembly.statics import prepare
    from lmguide.modal.solid.calculix import read_frequencies, run_ccx
    from lmguide.modal.solid.calculix_table import write_table_deck

    c = _case()
    ax = axis_from_case(c)
    light = {n: dataclasses.replace(t, body=dataclasses.replace(t.body, mass=t.body.mass * 1e-9, inertia=tuple(
        tuple(v * 1e-9 for v in r) for r in t.body.inertia))) for n, t in ax.carriage_types.items()}
    ax = dataclasses.replace(ax, carriage_types=light)  # the deck has no carriage masses (calculix_table)
    tb = build_solid_table(ax, c, _settings(n_modes=10))
    st = solve_solid_table(ax, c, "milling", table=tb)
    ours = solid_table_modes(ax, c, st, table=tb)
    deck = write_table_deck(tmp_path / "table.inp", ax, prepare(ax), tb, st.carriage_motion, 10)
    theirs = read_frequencies(run_ccx(deck))
    assert np.abs(theirs[:10] / ours.freq_hz - 1).max() < 1e-6, (theirs[:10], ours.freq_hz)


def test_the_solid_tables_modes_carry_the_balls_validity_warnings():
    # a cut of 200 kN presses the most loaded balls past the 4.2 GPa soft pressure limit: the solid table's
    # modes at that load say so, as the rigid table's statics do
    import tomllib

    from lmguide.case import case_from_dict
    from lmguide.parameters import case_path

    data = tomllib.loads(case_path("axis_machine_table").read_text(encoding="utf-8"))
    milling = next(lc for lc in data["axis"]["load_cases"] if lc["name"] == "milling")
    milling["forces"][0]["force"]["value"][2] = "-2e5 N"
    c = case_from_dict(data)
    ax = axis_from_case(c)
    rigid_warnings = solve_axis(ax, "milling").warnings
    assert any("pressure" in w for w in rigid_warnings)
    tb = build_solid_table(ax, c, _settings())
    md = solid_table_modes(ax, c, solve_solid_table(ax, c, "milling", table=tb), table=tb)
    assert any("pressure" in w and "carriage" in w for w in md.warnings)


@pytest.mark.parametrize("f", [1.0, 1e-6])
def test_a_stiff_table_without_preload_approaches_the_rigid_table(f):
    # without preload the carriages' balls are slack at the nominal position: the condensation's springs
    # take the balls' reference stiffness there (lmguide.modal.solid.table._condensation_springs), and the
    # iteration ends at the rounding of the ball positions at a tiny load (lmguide.assembly.rounding)
    import copy
    import tomllib

    from lmguide.case import case_from_dict
    from lmguide.parameters import case_path

    data = tomllib.loads(case_path("axis_machine_table").read_text(encoding="utf-8"))
    data["preload"]["interference"] = "0 um"
    data["axis"]["load_cases"] = [{"name": "push", "forces": [{"point": "tool",
                                                               "force": ["0 N", f"{0.3 * f} N", f"{-f} N"]}]}]
    c = case_from_dict(copy.deepcopy(data))
    ax = axis_from_case(c)
    rig = solve_axis(ax, "push")
    st = solve_solid_table(ax, c, "push", table=build_solid_table(ax, c, _settings(110e9 * 1e4)))
    fz = np.array([k.fz_n for k in st.carriages])
    fz_r = np.array([k.fz_n for k in rig.carriages])
    assert np.abs(fz - fz_r).max() <= 1e-3 * np.abs(fz_r).max()
    d, d_r = st.deflection_at("tool")[1:3], rig.deflection_at("tool")[1:3]
    assert np.abs(d - d_r).max() <= 1e-3 * np.abs(d_r).max()
