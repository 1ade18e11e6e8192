"""Assembly by distinct brick shapes against scikit-fem's own assembly of every element."""

import dataclasses

import numpy as np
import pytest

from lmguide.modal.solid import assembly
from lmguide.modal.solid.mesh import structured_mesh

from .helpers import SMALL


def _both(mesh, element, monkeypatch):
    shared = assembly.assemble(mesh, element)
    with monkeypatch.context() as m:
        m.setattr(assembly, "_same_shape_groups", lambda *a: None)  # scikit-fem, element by element
        each = assembly.assemble(mesh, element)
    return shared, each


@pytest.mark.parametrize("element", ["hex8", "hex20"])
def test_matrices_from_shared_element_matrices_equal_those_of_every_element(element, monkeypatch):
    mesh = structured_mesh(SMALL, 0.006, 1)
    shape_groups = assembly._same_shape_groups(assembly.skfem_mesh(mesh), np.asarray(mesh.body))
    assert shape_groups is not None and len(shape_groups[0]) < mesh.n_elements / 8  # the path under test ran
    shared, each = _both(mesh, element, monkeypatch)
    for a, b in ((shared.K, each.K), (shared.M, each.M)):
        assert abs(a - b).max() <= 1e-13 * abs(b).max()
    np.testing.assert_array_equal(shared.node_dofs, each.node_dofs)
    np.testing.assert_array_equal(shared.dof_xyz, each.dof_xyz)


def test_a_mesh_of_all_different_bricks_is_assembled_element_by_element():
    mesh = structured_mesh(SMALL, 0.006, 1)
    rng = np.random.default_rng(1)
    moved = mesh.points_m + rng.uniform(-2e-4, 2e-4, mesh.points_m.shape)  # every brick its own shape
    m = assembly.skfem_mesh(dataclasses.replace(mesh, points_m=moved))
    assert assembly._same_shape_groups(m, np.asarray(mesh.body)) is None
