"""Do the meshed blocks have the case's ``[body]``, the meshed table the ``[axis.table]``? Mass, mass centre
and inertia compared.

The rigid model (FEM I) takes the body of the case's ``[body]``: its mass, its inertia about its mass
centre, and that mass centre at the case's origin, from which the rows are measured. The solid model
(FEM II) takes the body its mesh has. Only where the two bodies are the same is the rigid model the
solid model restricted to the blocks' rigid motions, so that each solid frequency lies at or below the
rigid one of the same order (Rayleigh-Ritz, Poincare separation) and the difference is the blocks'
flexibility. Where they differ, the difference also holds the change of body.

The comparison is made on the 6x6 rigid-body mass matrices about the case's origin, each entry scaled
by the case's diagonal, ``E_ij = (M_mesh - M_case)_ij / sqrt(M_case,ii M_case,jj)``, which makes it free
of units:

- the mass: ``E_xx = m_mesh / m_case - 1``;
- the mass centre ``c`` (where the case has 0): the translation-rotation entries ``m_mesh c_l /
  sqrt(m_case J_kk)``, about ``c_l / r_k``, the offset over the case's radius of gyration about the
  other axis ``r_k = sqrt(J_kk / m)``: it moves the rows' lever arms about the mass centre;
- the inertia, about each body's own mass centre: ``(J_mesh - J_case)_ij / sqrt(J_ii J_jj)``.

Each beyond :data:`BODY_TOLERANCE` gives a warning. The solid table (:mod:`.table`) is compared with
``[axis.table]`` the same way, about the mass centre that ``[axis.table]`` gives (:func:`table_mismatch_warnings`).
"""

from __future__ import annotations

import numpy as np

__all__ = ["BODY_TOLERANCE", "TABLE_MASS_TOLERANCE", "body_mismatch_warnings", "table_mismatch_warnings"]

#: Largest scaled difference of the meshed body from the case's [body] that passes without a warning.
BODY_TOLERANCE = 0.05

#: Largest relative difference of the meshed table's mass from [axis.table]'s that passes without a warning
#: (assumed: the table's mass sets the carriages' gravity and inertia loads directly).
TABLE_MASS_TOLERANCE = 0.005

_AXES = "xyz"
_EFFECT = ("the solid and rigid models then describe different bodies, so their rigid-like frequencies differ by "
           "more than the blocks' flexibility and a solid frequency may lie above the rigid one")


def _worst_differences(mass_kg: float, centre_m, inertia_kg_m2, body):
    """The scaled differences of the module docstring: the mass's, the worst mass-centre entry ``(e, j, k)``
    (offset along j seen by rotation k) and the worst inertia entry ``(e, i, k)``."""
    m0, J0 = float(body.mass), body.inertia_matrix
    c = np.asarray(centre_m, dtype=float)
    J = np.asarray(inertia_kg_m2, dtype=float)
    d = np.sqrt(np.clip(np.diag(J0), 0.0, None))
    # translation l, rotation k (k != l): the entry is m c_j for the third axis j, over sqrt(m0 J0_kk)
    centre = (0.0, 0, 0)
    for k in range(3):
        for j in range(3):
            if j != k and d[k] > 0:
                e = mass_kg * abs(c[j]) / np.sqrt(m0) / d[k]
                if e > centre[0]:
                    centre = (e, j, k)
    scale = np.outer(d, d)
    with np.errstate(divide="ignore", invalid="ignore"):
        rel = np.where(scale > 0, np.abs(J - J0) / scale, 0.0)
    i, k = np.unravel_index(int(np.argmax(rel)), rel.shape)
    return mass_kg / m0 - 1, centre, (float(rel[i, k]), int(i), int(k)), d / np.sqrt(m0)


def _inertia_text(subject: str, section: str, J, J0, rel: float, i: int, k: int, tolerance: float, effect: str) -> str:
    name = f"J{_AXES[i]}{_AXES[k]}" if i != k else f"J{_AXES[i]}"
    diag = ", ".join(f"J{a} {J[n, n]:.4g} ({J0[n, n]:.4g})" for n, a in enumerate(_AXES))
    return (f"{subject} differs from the case's {section}: {diag} kg m^2 "
            f"(the case's in brackets); {name} differs by {100 * rel:.0f} % of the case's "
            f"diagonal (tolerance {100 * tolerance:g} %): {effect}")


def body_mismatch_warnings(mass_kg: float, centre_m, inertia_kg_m2, body, tolerance: float = BODY_TOLERANCE,
                           what: str = "meshed blocks", file_origin_m=(0.0, 0.0, 0.0)) -> list[str]:
    """Warnings where the meshed body differs from the case's ``body`` beyond ``tolerance``.

    Parameters
    ----------
    mass_kg, centre_m, inertia_kg_m2 : the meshed body's mass [kg], mass centre in the case frame [m] and
        3x3 inertia about that centre [kg m^2]
    body : the case's :class:`~lmguide.case.RigidBody` (its mass centre is the case's origin)
    tolerance : largest scaled difference allowed (see the module docstring)
    what : how the meshed body is named in the warnings
    file_origin_m : the case's origin in the case file's frame [m] (``Case.file_mass_centre``), to give the
        meshed body's mass centre in the file's frame too
    """
    m0 = float(body.mass)
    c = np.asarray(centre_m, dtype=float)
    mass_rel, (e, j, k), (rel, i, ki), gyration = _worst_differences(mass_kg, c, inertia_kg_m2, body)
    out = []
    if abs(mass_rel) > tolerance:
        out.append(f"{what} weigh {mass_kg:.4g} kg but the case's [body] has {m0:.4g} kg "
                   f"({100 * mass_rel:+.1f} %, tolerance {100 * tolerance:g} %): {_EFFECT}")
    if e > tolerance:
        r = gyration[k]
        shown = np.where(np.abs(c) > 1e-9 * np.abs(c).max(), c, 0.0)  # round-off of the mesh's sums as 0
        at = ", ".join(f"{v * 1e3:.4g}" for v in shown)
        in_file = ", ".join(f"{v * 1e3:.4g} mm" for v in shown + np.asarray(file_origin_m, dtype=float))
        out.append(f"the {what}' mass centre lies at ({at}) mm in the case frame, where the case's [body] puts it "
                   f"at the origin (the rigid model's mass centre, from which the rows are measured): its "
                   f"{_AXES[j]} offset {abs(c[j]) * 1e3:.3g} mm is {100 * e:.0f} % of the body's radius of gyration "
                   f"about {_AXES[k]} ({r * 1e3:.3g} mm; tolerance {100 * tolerance:g} %), so the rows' lever arms "
                   f"about the mass centre differ between the two models: {_EFFECT} (to compare like with like, "
                   f"give [body] the meshed blocks' mass centre, mass_centre = [{in_file}] in the file's frame, and keep the "
                   "[solid] geometry where it is: underside_z and a mesh file's coordinates are measured from the "
                   "mass centre)")
    if rel > tolerance:
        out.append(_inertia_text(f"the {what}' inertia about their mass centre", "[body]",
                                 np.asarray(inertia_kg_m2, dtype=float), body.inertia_matrix, rel, i, ki, tolerance,
                                 _EFFECT))
    return out


_TABLE_EFFECT = ("the solid and rigid tables then differ as bodies, not only in the table's flexibility: the carriage "
                 "loads under gravity and inertia, and the rigid-like frequencies, differ by more than the table's "
                 "flexibility explains")


def table_mismatch_warnings(mass_kg: float, centre_m, inertia_kg_m2, table, table_centre_m,
                            tolerance: float = BODY_TOLERANCE,
                            mass_tolerance: float = TABLE_MASS_TOLERANCE) -> list[str]:
    """Warnings where the meshed table differs from the case's ``[axis.table]`` (``table``, its mass centre at
    ``table_centre_m`` in the axis frame) beyond ``tolerance`` (its mass beyond ``mass_tolerance``), on the scaled
    differences of the module docstring.

    Parameters
    ----------
    mass_kg, centre_m, inertia_kg_m2 : the meshed table's mass [kg], mass centre in the axis frame [m] and
        3x3 inertia about that centre [kg m^2]
    """
    m0 = float(table.mass)
    at = np.asarray(centre_m, dtype=float)
    c = at - np.asarray(table_centre_m, dtype=float)
    mass_rel, (e, j, k), (rel, i, ki), gyration = _worst_differences(mass_kg, c, inertia_kg_m2, table)
    out = []
    if abs(mass_rel) > mass_tolerance:
        out.append(f"the meshed table weighs {mass_kg:.4g} kg but [axis.table] gives {m0:.4g} kg "
                   f"({100 * mass_rel:+.1f} %, tolerance {100 * mass_tolerance:g} %): {_TABLE_EFFECT}")
    if e > tolerance:
        fmt = (lambda v: ", ".join(f"{x * 1e3:.4g} mm" for x in v))
        given = fmt(np.asarray(table_centre_m, dtype=float))
        out.append(f"the meshed table's mass centre lies at ({fmt(at)}) in the axis frame, where [axis.table] puts it "
                   f"at ({given}): its {_AXES[j]} offset {abs(c[j]) * 1e3:.3g} mm is {100 * e:.0f} % of the table's "
                   f"radius of gyration about {_AXES[k]} ({gyration[k] * 1e3:.3g} mm; "
                   f"tolerance {100 * tolerance:g} %): {_TABLE_EFFECT} (to compare like with like, give [axis.table] "
                   f"mass_centre = [{fmt(at)}], or boxes that match it)")
    if rel > tolerance:
        out.append(_inertia_text("the meshed table's inertia about its mass centre", "[axis.table]",
                                 np.asarray(inertia_kg_m2, dtype=float), table.inertia_matrix, rel, i, ki, tolerance,
                                 _TABLE_EFFECT))
    return out
