"""The solid model end to end: rigid limit against the rigid-body model, free x, flexibility."""

import dataclasses

import numpy as np
import pytest

from lmguide.ballset import solve_equilibrium
from lmguide.case.model import RigidBody
from lmguide.errors import InputError
from lmguide.modal.rigid import rigid_modes
from lmguide.modal.solid import settings_from_case, solid_modes
from lmguide.parameters import get_case

from .helpers import geometry_mass_properties, stiff


@pytest.fixture(scope="module")
def case():
    return get_case("yi2007")


@pytest.fixture(scope="module")
def eq(case):
    return solve_equilibrium(case)


def _stiffened(case, eq, springs, factor):
    """The shipped geometry with its blocks ``factor`` times stiffer, centred on the case origin."""
    s = settings_from_case(case)
    g = s.geometry
    g = dataclasses.replace(g, block_material=stiff(g.block_material, factor),
                            steel_material=stiff(g.steel_material, factor))
    s = s.replace(geometry=g, mesh_size_m=0.012, corner_mesh_size_m=0.012, underside_z_m=None, centre_mesh=True,
                  n_modes=8, springs=springs)
    return s, solid_modes(case, eq, s)


def _rigid_reference(case, eq, s):
    mass, _, J = geometry_mass_properties(s.geometry)  # box formulas, not the mesh
    body_case = dataclasses.replace(case, body=RigidBody(mass, tuple(map(tuple, J))))
    return rigid_modes(body_case, eq, springs=s.springs), mass, J  # the same spring model


@pytest.fixture(scope="module", params=["normal", "tangent"])
def rigid_limit(case, eq, request):
    """The shipped geometry with its blocks 10^4 times stiffer, centred on the case origin."""
    return _stiffened(case, eq, request.param, 1e4)


def test_rigid_limit_matches_the_rigid_body_model(case, eq, rigid_limit):
    # what is left at 10^4 is the blocks' compliance, of order 1e-6 in frequency (largest for yawing,
    # 4e-6): 2e-5 leaves room for that and nothing for a patch or coupling error of 1e-4 in stiffness
    s, res = rigid_limit
    ref, mass, J = _rigid_reference(case, eq, s)
    for f_ref, n in zip(ref.freq_hz, ref.names):
        assert res.frequency_of(n.name) == pytest.approx(f_ref, rel=2e-5), n.name
        assert res.frequency_of(n.name) <= f_ref * (1 + 1e-9), n.name  # Rayleigh: any flexibility lowers it
    assert res.mass_kg == pytest.approx(mass, rel=1e-10)
    np.testing.assert_allclose(res.inertia_kg_m2, J, rtol=1e-9, atol=1e-12)


def test_rigid_limit_difference_is_the_blocks_compliance(case, eq, rigid_limit):
    # the remaining difference is the blocks' compliance, which goes as 1/E: 10 times softer blocks
    # (10^3) leave about 10 times the difference; a fixed offset (a coupling or patch error) would not scale
    s, res4 = rigid_limit
    _, res3 = _stiffened(case, eq, s.springs, 1e3)
    ref, _, _ = _rigid_reference(case, eq, s)
    for f_ref, n in zip(ref.freq_hz, ref.names):
        d3 = 1 - res3.frequency_of(n.name) / f_ref
        d4 = 1 - res4.frequency_of(n.name) / f_ref
        assert d4 > 0 and 3 < d3 / d4 < 30, (n.name, d3, d4)


def test_free_motion_in_x_still_solves_and_is_named_translation(rigid_limit):
    _, res = rigid_limit
    assert res.free[0] and res.freq_hz[0] < 1e-3 * res.freq_hz[1]  # zero up to round-off
    assert res.mode_names[0] == "translation"
    assert not any(res.free[1:])


def test_block_flexibility_can_only_lower_each_frequency(case, eq, rigid_limit):
    s, stiff_res = rigid_limit
    soft = solid_modes(case, eq, s.replace(geometry=settings_from_case(case).geometry))
    assert (soft.freq_hz[1:] <= stiff_res.freq_hz[1:] * (1 + 1e-9)).all()  # Rayleigh: K_soft <= K_stiff
    assert soft.freq_hz[5] < 0.99 * stiff_res.freq_hz[5]  # and it does lower them (high rolling)


def test_modes_above_the_five_rigid_ones_are_flagged_flexible(case, eq):
    res = solid_modes(case, eq, mesh_size_m=0.012, corner_mesh_size_m=0.012, n_modes=8)
    assert not any(res.flexible[:6])
    assert all(res.flexible[6:])
    assert set(res.mode_names[1:6]) == {"rolling", "yawing", "pitching", "bouncing", "high_rolling"}
    # a flexible mode's rigid-body remainder is tiny and names nothing: it is called "flexible"
    assert all(r < 1e-2 for r in res.rigidity[6:])
    assert res.mode_names[6:] == ("flexible",) * 2


def test_rows_far_from_the_raceways_are_refused(case, eq):
    s = settings_from_case(case)
    with pytest.raises(InputError, match="does not fit the case's rows"):
        solid_modes(case, eq, s.replace(underside_z_m=s.underside_z_m - 0.05, mesh_size_m=0.012,
                                         corner_mesh_size_m=0.012))


def test_coarse_mesh_is_warned(case, eq):
    res = solid_modes(case, eq, mesh_size_m=0.02, corner_mesh_size_m=0.02, n_modes=10)
    assert any("coarse" in w for w in res.warnings)
    res = solid_modes(case, eq, mesh_size_m=0.02, corner_mesh_size_m=0.02, n_modes=40)
    assert any("far too coarse for 40 modes" in w for w in res.warnings)


def test_elastic_rail_can_only_lower_each_frequency(case, eq):
    """A rigid rail is the elastic rail with its nodes held: constraints raise eigenvalues."""
    from lmguide.case.model import STEEL
    from lmguide.modal.solid.geometry import RailGeometry

    s = settings_from_case(case).replace(mesh_size_m=0.012, corner_mesh_size_m=0.012, n_modes=6)
    rigid_rail = solid_modes(case, eq, s)
    g = dataclasses.replace(s.geometry, rail=RailGeometry(0.15, 0.018, 0.001, STEEL))
    elastic = solid_modes(case, eq, s.replace(geometry=g))
    assert elastic.n_dof > rigid_rail.n_dof
    assert (elastic.freq_hz[1:] <= rigid_rail.freq_hz[1:] * (1 + 1e-9)).all()
    assert elastic.mode_names[1:] == rigid_rail.mode_names[1:]
    assert "elastic rail" in " ".join(elastic.notes)


@pytest.mark.parametrize("element,corner", [("hex8", None), ("hex20", None), ("hex8", 0.004), ("hex20", 0.006)])
def test_size_estimate_counts_the_dof_of_the_mesh_it_describes(case, eq, element, corner):
    from lmguide.modal.solid.model import build_model
    from lmguide.modal.solid.size import estimate_solid

    s = settings_from_case(case).replace(mesh_size_m=0.012 if corner is None else 0.024, element=element,
                                         corner_mesh_size_m=corner if corner is not None else 0.012)
    model = build_model(case, eq, s)
    est = estimate_solid(s)
    n_est = float(est.what.split("about ")[1].split(" dof")[0])
    # the grid lines' count (faces shared by the boxes counted once), written to 3 significant digits
    assert n_est == pytest.approx(model.assembled.n_dof, rel=5e-3)


def test_a_mesh_beyond_the_memory_is_refused_before_meshing_and_one_just_inside_runs(case, eq, monkeypatch):
    from lmguide.budget import SizeError
    from lmguide.modal.solid.size import estimate_solid

    s = settings_from_case(case).replace(mesh_size_m=0.012, corner_mesh_size_m=0.012, n_modes=4)
    need = estimate_solid(s).memory_bytes
    monkeypatch.setattr("lmguide.budget.memory_limit_bytes", lambda: 1.05 * need)
    assert solid_modes(case, eq, s).n_dof > 0
    monkeypatch.setattr("lmguide.budget.memory_limit_bytes", lambda: 0.95 * need)
    monkeypatch.setattr("lmguide.modal.solid.model.structured_mesh", lambda *a, **k: pytest.fail("meshed"))
    with pytest.raises(SizeError, match="dof.*mesh-size"):
        solid_modes(case, eq, s)
