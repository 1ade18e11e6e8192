"""Modes of an axis's rigid table on the balls of all its carriages (and its drive).

``K v = w^2 M v`` with ``M`` the mass matrix of table plus carriages about their mass centre
(:attr:`lmguide.assembly.Axis.mass_matrix`) and ``K`` the tangent stiffness of every ball of every
carriage at the load case's equilibrium, plus the drive's axial spring (x is left out without a
drive). A mode is named from its kinetic-energy shares (:func:`lmguide.modal.naming.name_mode`):
bouncing (z), pitching (ry), yawing (rz), translation (x, on the drive), and the y-rx pair
split by which of the two carries more energy: ``lateral`` (y) or ``rolling`` (rx).
"""

from __future__ import annotations

import dataclasses

import numpy as np

from ..assembly import Axis, AxisStatics, solve_axis
from ..errors import unknown_name
from .naming import ModeName, name_mode
from .result import ModalResult, solve_rigid_eigen

__all__ = ["axis_modes", "AXIS_MODE_NAMES", "name_axis_mode"]

#: Names of the rigid-table modes of an axis.
AXIS_MODE_NAMES = ("translation", "lateral", "rolling", "yawing", "pitching", "bouncing")


def name_axis_mode(shape, mass_matrix):
    """The :class:`~lmguide.modal.naming.ModeName` of a rigid-table shape, with the y-rx pair named
    ``lateral`` or ``rolling`` by the larger energy share."""
    n = name_mode(shape, mass_matrix)
    if n.name in ("rolling", "high_rolling"):
        f = n.energy_fractions
        n = dataclasses.replace(n, name="lateral" if f[1] >= f[3] else "rolling")
    return n


def axis_modes(axis: Axis, statics: AxisStatics | None = None, springs: str = "tangent",
               n_modes: int = 12) -> ModalResult:
    """Frequencies and named shapes of the rigid table of ``axis`` at ``statics`` (default: its first
    load case, or the preload alone where it has none).

    With elastic rails the rails' beam coordinates and their consistent mass join the eigenproblem;
    the lowest ``n_modes`` are returned, a mode whose kinetic energy lies mostly in the rails named
    ``rail``. Shapes are the table's part (x, y, z, rx, ry, rz), normalised with the full mass matrix.

    Parameters
    ----------
    springs : "tangent" (each ball's full tangent stiffness, with the contact-angle change) or
        "normal" (linear springs along the contact normals; rigid rails only)
    """
    if springs not in ("tangent", "normal"):
        raise unknown_name("spring model", springs, ("tangent", "normal"), "springs")
    st = solve_axis(axis) if statics is None else statics
    if st.rails is not None:
        if springs != "tangent":
            raise unknown_name("spring model with elastic rails", springs, ("tangent",), "springs")
        return _elastic_modes(axis, st, n_modes)
    M = axis.mass_matrix
    K = st.stiffness_matrix if springs == "tangent" else st.normal_stiffness_matrix
    freq, shapes = solve_rigid_eigen(M, K, st.active)
    names = tuple(name_axis_mode(shapes[:, i], M) for i in range(shapes.shape[1]))
    n_on = int(st.balls.in_contact.sum())
    notes = [f"{len(axis.carriages)} carriages, {n_on} of {len(st.balls.row)} balls in contact "
             f"(load case {st.load_case!r})",
             "rigid rails on a rigid base" if all(r.model == "rigid" for r in axis.rails) else
             "rails taken as rigid in this model"]
    if axis.drive is None:
        notes.append("x is free (no drive): its mode is governed by friction")
    return ModalResult("axis_rigid", np.asarray(freq), tuple(n.name for n in names), shapes, names, M, K,
                       form=f"rigid table on every ball of every carriage ({springs} springs)"
                            + (" and the drive's axial spring" if axis.drive is not None else ""),
                       notes=tuple(notes), spring_model=springs)


def _elastic_modes(axis: Axis, st: AxisStatics, n_modes: int) -> ModalResult:
    """Modes of the rigid table on the balls and the elastic rails (dense generalized eigenproblem)."""
    from scipy.linalg import eigh

    rs = st.rails
    a = st.active
    na = len(a)
    Mt = axis.mass_matrix
    K = np.block([[rs.k_uu[np.ix_(a, a)], rs.k_ur[a]], [rs.k_ur[a].T, rs.k_rr.toarray()]])
    M = np.zeros_like(K)
    M[:na, :na] = Mt[np.ix_(a, a)]
    M[na:, na:] = rs.support.mass.toarray()
    m = min(n_modes, K.shape[0])
    w2, v = eigh(K, M, subset_by_index=(0, m - 1))
    freq = np.sqrt(np.clip(w2, 0.0, None)) / (2 * np.pi)
    shapes = np.zeros((6, m))
    shapes[a] = v[:na]
    names = []
    for i in range(m):
        table_share = float(v[:na, i] @ M[:na, :na] @ v[:na, i])
        if table_share >= 0.5:
            names.append(name_axis_mode(shapes[:, i], Mt))
        else:
            n = name_mode(shapes[:, i], Mt) if np.any(shapes[:, i]) else None
            fr = n.energy_fractions if n is not None else (0.0,) * 6
            names.append(dataclasses.replace(n, name="rail", purity=1 - table_share) if n is not None else
                         ModeName("rail", 1 - table_share, fr))
    beams = ", ".join(repr(b) for b in rs.support.beams)
    return ModalResult("axis_elastic_rails", freq, tuple(n.name for n in names), shapes, tuple(names), Mt,
                       st.stiffness_matrix,
                       form="rigid table on every ball of every carriage, rails as beams on bolt springs"
                            + (" and the drive's axial spring" if axis.drive is not None else ""),
                       notes=(f"{len(axis.carriages)} carriages, load case {st.load_case!r}; {beams}",
                              f"lowest {m} modes; 'rail': most kinetic energy in the rails; shapes: the table's part",
                              *(("x is free (no drive): its mode is governed by friction",) if axis.drive is None
                                else ())), spring_model="tangent")
