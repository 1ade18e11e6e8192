"""Checks that a case is physically meaningful; each failure names the field and what is allowed."""

from __future__ import annotations

import math

import numpy as np

from .registry import CONTACT_LAWS
from ..errors import CaseError

__all__ = ["validate_case", "validate_inertia", "row_span_warnings", "ROW_SPAN_M", "gyration_warnings",
           "GYRATION_RATIO", "case_warnings", "rows_extent", "BOX_BODY_SOURCE"]


#: Span of a carriage's rows [m] beyond which a case is warned of: assumed, twice the width of the widest
#: catalogue profile rail carriages (about 0.25 m for size 100 roller guides); a row set wider than this is
#: more likely a length given in m for mm than a carriage.
ROW_SPAN_M = 0.5


def row_span_warnings(case) -> tuple[str, ...]:
    """A warning where the rows of ``case`` lie farther apart laterally or vertically than :data:`ROW_SPAN_M`."""
    out = []
    for axis, name in ((0, "y"), (1, "z")):
        pos = [(row.y, row.z)[axis] + case.file_mass_centre[axis + 1] for row in case.rows]
        if len(pos) < 2 or max(pos) - min(pos) <= ROW_SPAN_M:
            continue
        hi, lo = int(np.argmax(pos)), int(np.argmin(pos))
        out.append(f"the rows span {max(pos) - min(pos):.4g} m in {name} (rows[{hi}].{name} {pos[hi] * 1e3:.6g} mm, "
                   f"rows[{lo}].{name} {pos[lo] * 1e3:.6g} mm): a carriage's rows lie within a few hundred mm of "
                   f"each other (warned above {ROW_SPAN_M:g} m, assumed); check the units (a length in m meant as mm?)")
    return tuple(out)


#: The source the case reader gives a body's mass, inertia and mass centre computed from its ``[[body.boxes]]``.
BOX_BODY_SOURCE = "derived: from the boxes' sizes and densities"

#: Ratio of a body's radius of gyration to the extent of its rows beyond which a case is warned of: assumed. A
#: payload may well outreach its carriage, but a radius of gyration ten times the rows' extent (1.2 m on a size-30
#: block whose rows span 120 mm: a uniform beam 4 m long on one carriage) is more likely a mass in g meant as kg
#: (a factor sqrt(1000), about 32, on the radius) or an inertia in the wrong unit than a carriage's payload.
GYRATION_RATIO = 10.0


def rows_extent(case) -> float:
    """Diagonal [m] of the box that holds every row's load zone (x, y, z); at least the ball diameter."""
    lo, hi = np.full(3, np.inf), np.full(3, -np.inf)
    for row in case.rows:
        for x in (row.x_offset - row.load_zone_length / 2, row.x_offset + row.load_zone_length / 2):
            p = np.array([x, row.y, row.z])
            lo, hi = np.minimum(lo, p), np.maximum(hi, p)
    return max(float(np.linalg.norm(hi - lo)) if case.rows else 0.0, case.ball_diameter)


def gyration_warnings(case) -> tuple[str, ...]:
    """A warning where a radius of gyration sqrt(J / m) of the body of ``case`` about its mass centre exceeds
    :data:`GYRATION_RATIO` times the rows' extent (:func:`rows_extent`); none for a body of boxes, whose mass and
    inertia are those of its boxes."""
    if case.sources.get("body.mass") == BOX_BODY_SOURCE:
        return ()
    m, J = case.body.mass, case.body.inertia_matrix
    extent = rows_extent(case)
    radii = [math.sqrt(max(J[i, i], 0.0) / m) for i in range(3)]
    i = int(np.argmax(radii))
    if not radii[i] > GYRATION_RATIO * extent:
        return ()
    a = "xyz"[i]
    return (f"body.mass {m:.6g} kg and the moment of inertia about {a} (body.j{a} or body.inertia) "
            f"{J[i, i]:.6g} kg*m^2 give a radius of gyration sqrt(J/m) = {radii[i]:.4g} m, "
            f"{radii[i] / extent:.3g} times the extent of the rows ({extent * 1e3:.4g} mm, the diagonal of their "
            f"load zones; warned above {GYRATION_RATIO:g} times, assumed): check the units (a mass in g meant as "
            "kg? an inertia in kg*m^2 meant as kg*cm^2?)",)


def case_warnings(case) -> tuple[str, ...]:
    """Every plausibility warning of ``case``: :func:`row_span_warnings` and :func:`gyration_warnings`."""
    return row_span_warnings(case) + gyration_warnings(case)


def validate_inertia(inertia, field: str = "body.inertia") -> None:
    """Symmetric, positive definite and satisfying the triangle inequalities of a real body."""
    J = np.asarray(inertia, dtype=float)
    if J.shape != (3, 3) or not np.all(np.isfinite(J)):
        raise CaseError(f"got {J.tolist()}; expected a finite 3x3 tensor [kg m^2]", field)
    if not np.allclose(J, J.T, rtol=1e-9, atol=1e-15 * max(1.0, np.abs(J).max())):
        raise CaseError(f"got {J.tolist()}; expected a symmetric tensor", field)
    w = np.linalg.eigvalsh(J)
    if w[0] <= 0:
        raise CaseError(f"principal moments {w.tolist()} kg m^2; expected all positive "
                        "(a positive definite inertia tensor)", field)
    if w[0] + w[1] < w[2] * (1 - 1e-9):
        raise CaseError(f"principal moments {w.tolist()} kg m^2 violate J1 + J2 >= J3; "
                        "no real body has this inertia", field)


def validate_case(case) -> None:
    """Raise :class:`CaseError` for the first invalid value of ``case``."""
    CONTACT_LAWS.entry(case.contact_law, "contact_law")
    if not case.ball_diameter > 0:
        raise CaseError(f"got {case.ball_diameter!r} m; expected a positive diameter", "ball.diameter")
    for side, radius in (("rail", case.rail_groove_radius), ("block", case.block_groove_radius)):
        f = radius / case.ball_diameter
        if not f > 0.5:
            raise CaseError(
                f"groove radius {radius * 1e3:.6g} mm is not larger than the ball radius "
                f"{case.ball_diameter * 500:.6g} mm (conformity {f:.4g}); expected a conformity above 0.5 "
                "(typically 0.51 to 0.54)", f"{side}.groove_radius")
        if f > 5:
            raise CaseError(f"conformity {f:.4g}; expected at most 5 (an almost flat groove)", f"{side}.conformity")
    for side in ("ball", "rail", "block"):
        m = getattr(case, f"{side}_material")
        if not m.youngs_modulus > 0:
            raise CaseError(f"got {m.youngs_modulus!r} Pa; expected a positive modulus", f"materials.{m.name}.youngs_modulus")
        if not -1 < m.poisson_ratio < 0.5:
            raise CaseError(f"got {m.poisson_ratio!r}; expected -1 < nu < 0.5", f"materials.{m.name}.poisson_ratio")
        if not m.density > 0:
            raise CaseError(f"got {m.density!r} kg/m^3; expected a positive density", f"materials.{m.name}.density")
    if not case.rows:
        raise CaseError("no rows given; expected at least one [[rows]] table", "rows")
    for i, row in enumerate(case.rows):
        where = f"rows[{i}]"
        if not 0 <= row.contact_angle <= math.pi / 2 + 1e-12:
            raise CaseError(f"got {math.degrees(row.contact_angle):.6g} deg; expected 0 to 90 deg "
                            "from the lateral axis", f"{where}.contact_angle")
        if abs(math.hypot(*row.normal) - 1) > 1e-9:
            raise CaseError(f"normal {row.normal} is not a unit vector", f"{where}.direction")
        if not (isinstance(row.balls, int) and row.balls >= 1):
            raise CaseError(f"got {row.balls!r}; expected a whole number of balls >= 1", f"{where}.balls")
        if row.balls > 1 and not row.load_zone_length > 0:
            raise CaseError(f"got {row.load_zone_length!r} m; expected a positive length", f"{where}.load_zone_length")
        if row.balls > 1 and row.ball_pitch < case.ball_diameter * (1 - 1e-9):
            raise CaseError(f"ball pitch {row.ball_pitch * 1e3:.5g} mm is smaller than the ball diameter "
                            f"{case.ball_diameter * 1e3:.5g} mm; balls would overlap", f"{where}.ball_pitch")
        if not math.isfinite(row.interference) or abs(row.interference) > 0.1 * case.ball_diameter:
            # a row that takes the case's [preload] is reported there, where the user wrote the value
            own = row.interference != case.preload.interference
            name = "interference" if own else case.preload.given_as
            value = -row.interference if name == "clearance" else row.interference
            raise CaseError(f"got {value!r} m; expected |{name}| below 10 % of the ball diameter",
                            f"{where}.interference" if own else f"preload.{name}")
    if not case.body.mass > 0:
        raise CaseError(f"got {case.body.mass!r} kg; expected a positive mass", "body.mass")
    validate_inertia(case.body.inertia)
    if not case.contact_stiffness_factor > 0:
        raise CaseError(f"got {case.contact_stiffness_factor!r}; expected a positive factor", "contact_stiffness_factor")
    if not np.all(np.isfinite(case.load.vector)):
        raise CaseError("load components must be finite", "load")
