"""Modes of an axis's rigid table on the balls of all its carriages (and its drive).

``K v = w^2 M v`` with ``M`` the mass matrix of table plus carriages about their mass centre
(:attr:`lmguide.assembly.Axis.mass_matrix`) and ``K`` the tangent stiffness of every ball of every
carriage at the load case's equilibrium, plus the drive's axial spring (x is left out without a
drive).

Names. Each name stands for one direction of the table at its mass centre: translation (x, on the
drive), lateral (y), bouncing (z), rolling (rx), pitching (ry), yawing (rz). A mode's kinetic-energy
share in each direction is ``q_i (M q)_i / q^T M q`` (:func:`lmguide.modal.naming.name_mode`), and the
modes of one result are named together (:func:`name_axis_modes`): one to one, the pairing of modes and
names with the largest sum of shares (:func:`lmguide.modal.naming.unique_names`), so that a name means
one mode in every design of a study. The pairing assumes that the rigid-table modes together span the
directions; a mode that mixes several directions gets the name of the direction it carries more of than
the other modes do, and its purity (its share in that direction) says how mixed it is. Where a model has
more rigid-like modes than names (elastic rails, the solid table), the ones left over are named after
their largest share and numbered: ``lateral_2``. There the modes need not be a full set, so a mode is
paired only with a direction holding at least half its largest share (:data:`PARTIAL_SET_MIN_RATIO`),
else numbered too, and a name can be missing.
"""

from __future__ import annotations

import dataclasses

import numpy as np

from ..assembly import Axis, AxisStatics, solve_axis
from ..errors import unknown_name
from .naming import ModeName, name_mode, unique_names
from .result import ModalResult, solve_rigid_eigen

__all__ = ["axis_modes", "AXIS_MODE_NAMES", "AXIS_MODE_DIRECTIONS", "PARTIAL_SET_MIN_RATIO", "name_axis_mode",
           "name_axis_modes"]

#: Names of the rigid-table modes of an axis.
AXIS_MODE_NAMES = ("translation", "lateral", "rolling", "yawing", "pitching", "bouncing")
#: How the names are given, in the results' notes.
NAMING_NOTE = ("names: each once, modes and directions paired to give the largest sum of kinetic-energy shares "
               "(purity: the mode's share in its name's direction; a low purity is a mixed mode)")
#: The coordinate of (x, y, z, rx, ry, rz) at the mass centre that each name stands for.
AXIS_MODE_DIRECTIONS = {"translation": 0, "lateral": 1, "bouncing": 2, "rolling": 3, "pitching": 4, "yawing": 5}


def name_axis_mode(shape, mass_matrix):
    """The :class:`~lmguide.modal.naming.ModeName` of one rigid-table shape by its largest share, with
    the y-rx pair named ``lateral`` or ``rolling`` by the larger energy share. Two modes of one model
    can get the same name this way: name a model's modes together with :func:`name_axis_modes`."""
    n = name_mode(shape, mass_matrix)
    if n.name in ("rolling", "high_rolling"):
        f = n.energy_fractions
        n = dataclasses.replace(n, name="lateral" if f[1] >= f[3] else "rolling")
    return n


#: Where the table's modes are not a full set of six (beside elastic rails, on the solid table), a mode is
#: paired only with a name whose direction holds at least this fraction of its largest share: a mode is
#: not named for a direction it hardly moves in because its own is taken.
PARTIAL_SET_MIN_RATIO = 0.5


def name_axis_modes(shapes, mass_matrix, weights=None, directions=range(6),
                    min_ratio: float = 0.0) -> tuple[ModeName, ...]:
    """Name the rigid-table modes of one model, each of :data:`AXIS_MODE_NAMES` used once at most.

    Modes and names are paired one to one so that the sum of the modes' kinetic-energy shares in the
    names' directions is largest (:func:`lmguide.modal.naming.unique_names`; see the module doc for
    what that assumes). A mode left unpaired (more modes than names, or none of its allowed names free)
    is named after its largest share and numbered (``pitching_2``).

    Parameters
    ----------
    shapes : (6, n) shapes (x, y, z, rx, ry, rz) at the mass centre of ``mass_matrix``
    mass_matrix : 6x6 rigid-body mass matrix about the mass centre
    weights : (n,) share of each mode's whole kinetic energy that its rigid-table part carries (the
        solid table's rigidity, the table's share beside elastic rails); default 1
    directions : the coordinates that can move (x only with a drive); names of the others are not used
    min_ratio : a mode is paired only with a name whose share is at least this fraction of its largest
        (0 for a full set of rigid-table modes: every mode paired; :data:`PARTIAL_SET_MIN_RATIO` otherwise)

    Returns
    -------
    one :class:`~lmguide.modal.naming.ModeName` per shape, its purity the share in its name's direction
    """
    shapes = np.asarray(shapes, dtype=float).reshape(6, -1)
    base = [name_mode(shapes[:, i], mass_matrix) for i in range(shapes.shape[1])]
    frac = np.array([b.energy_fractions for b in base]).reshape(-1, 6)
    w = np.ones(len(base)) if weights is None else np.asarray(weights, dtype=float)
    keep = set(int(d) for d in directions)
    names = tuple(n for n in AXIS_MODE_NAMES if AXIS_MODE_DIRECTIONS[n] in keep)
    cols = [AXIS_MODE_DIRECTIONS[n] for n in names]
    given = unique_names(frac[:, cols] * w[:, None], names, min_ratio)
    return tuple(dataclasses.replace(b, name=g, purity=float(frac[i, AXIS_MODE_DIRECTIONS[g.split("_")[0]]]))
                 for i, (b, g) in enumerate(zip(base, given)))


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
    names = name_axis_modes(shapes, M, directions=st.active)
    n_on = int(st.balls.in_contact.sum())
    notes = [f"{len(axis.carriages)} carriages, {n_on} of {len(st.balls.row)} balls in contact "
             f"(load case {st.load_case!r})",
             "rigid rails on a rigid base" if all(r.model == "rigid" for r in axis.rails) else
             "rails taken as rigid in this model", NAMING_NOTE]
    if axis.drive is None:
        notes.append("x is free (no drive): its mode is governed by friction")
    return ModalResult("axis_rigid", np.asarray(freq), tuple(n.name for n in names), shapes, names, M, K,
                       form=f"rigid table on every ball of every carriage ({springs} springs)"
                            + (" and the drive's axial spring" if axis.drive is not None else ""),
                       notes=tuple(notes), spring_model=springs)


#: Above this many coordinates (table and rails) the rails' modes are found by sparse shift-invert Lanczos,
#: below it by the dense generalized eigenproblem. The two agree to 1e-6 in frequency on the bolts every 60 mm
#: (tested); with finer pitches the dense solve loses digits to the stiff bolts (at 2 mm its residual
#: ||K v - w^2 M v|| / ||K v|| is 2e-5 against Lanczos's 6e-13), so it is kept for small models only.
DENSE_EIGEN_MAX_DOF = 600


def _elastic_eigen(K_uu, K_ur, K_rr, M_uu, M_rr, m: int):
    """The ``m`` lowest (omega^2, shapes) of the table-and-rails system; dense up to
    :data:`DENSE_EIGEN_MAX_DOF` coordinates, else ARPACK's shift-invert Lanczos (scipy ``eigsh``) at a shift of -(2 pi 1 Hz)^2, below
    the free motions (x without a drive) so that the shifted matrix is regular."""
    import scipy.sparse as sp

    n = K_uu.shape[0] + K_rr.shape[0]
    if n <= DENSE_EIGEN_MAX_DOF:
        from scipy.linalg import eigh

        K = np.block([[K_uu, K_ur], [K_ur.T, K_rr.toarray()]])
        M = np.zeros_like(K)
        M[:len(K_uu), :len(K_uu)] = M_uu
        M[len(K_uu):, len(K_uu):] = M_rr.toarray()
        return eigh(K, M, subset_by_index=(0, m - 1))
    from scipy.sparse.linalg import eigsh

    K = sp.bmat([[sp.csr_matrix(K_uu), sp.csr_matrix(K_ur)], [sp.csr_matrix(K_ur.T), K_rr]], format="csc")
    M = sp.block_diag([sp.csr_matrix(M_uu), M_rr], format="csc")
    w2, v = eigsh(K, k=m, M=M, sigma=-(2 * np.pi) ** 2, which="LM")
    order = np.argsort(w2)
    return w2[order], v[:, order]


def _elastic_modes(axis: Axis, st: AxisStatics, n_modes: int) -> ModalResult:
    """Modes of the rigid table on the balls and the elastic rails (generalized eigenproblem)."""
    rs = st.rails
    a = st.active
    na = len(a)
    Mt = axis.mass_matrix
    m = min(n_modes, na + rs.k_rr.shape[0] - 1)
    w2, v = _elastic_eigen(rs.k_uu[np.ix_(a, a)], rs.k_ur[a], rs.k_rr, Mt[np.ix_(a, a)], rs.support.mass, m)
    freq = np.sqrt(np.clip(w2, 0.0, None)) / (2 * np.pi)
    shapes = np.zeros((6, m))
    shapes[a] = v[:na]
    M_table = Mt[np.ix_(a, a)]
    table = [float(v[:na, i] @ M_table @ v[:na, i]) for i in range(m)]
    on_table = [i for i in range(m) if table[i] >= 0.5]
    named = dict(zip(on_table, name_axis_modes(shapes[:, on_table], Mt, [table[i] for i in on_table], a,
                                               PARTIAL_SET_MIN_RATIO)))
    names = []
    for i in range(m):
        if i in named:
            names.append(named[i])
        else:
            n = name_mode(shapes[:, i], Mt) if np.any(shapes[:, i]) else None
            fr = n.energy_fractions if n is not None else (0.0,) * 6
            names.append(dataclasses.replace(n, name="rail", purity=1 - table[i]) if n is not None else
                         ModeName("rail", 1 - table[i], fr))
    beams = ", ".join(repr(b) for b in rs.support.beams)
    return ModalResult("axis_elastic_rails", freq, tuple(n.name for n in names), shapes, tuple(names), Mt,
                       st.stiffness_matrix,
                       form="rigid table on every ball of every carriage, rails as beams on bolt springs"
                            + (" and the drive's axial spring" if axis.drive is not None else ""),
                       notes=(f"{len(axis.carriages)} carriages, load case {st.load_case!r}; {beams}",
                              f"lowest {m} modes; 'rail': most kinetic energy in the rails; shapes: the table's part",
                              NAMING_NOTE + "; a table mode is paired only with a direction holding half its "
                              "largest share or more, else numbered (lateral_2)",
                              *(("x is free (no drive): its mode is governed by friction",) if axis.drive is None
                                else ())), spring_model="tangent")
