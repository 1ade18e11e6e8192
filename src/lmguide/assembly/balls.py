"""Every ball of every carriage of an axis, placed in the table's frame, grouped by carriage type.

The balls of one carriage type share their contact law, so the carriages of a type form one
:class:`~lmguide.ballset.BallSet` whose positions are measured from the axis's mass centre; the
forces and tangents then come from :mod:`lmguide.ballset.forces` unchanged. Balls are numbered
carriage by carriage, row by row (the order of each type's ``ball_set``).
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass

import numpy as np

from ..ballset import BallSet, ball_contacts, ball_set
from ..ballset.forces import tangent_stiffness
from ..contact import BallContacts
from ..errors import CaseError
from .description import Axis, lever_to_point

__all__ = ["BallGroup", "AxisBalls", "axis_balls", "reference_stiffness"]

DOF_NAMES = ("x", "y", "z", "rx", "ry", "rz")


@dataclass(frozen=True)
class BallGroup:
    """The balls of all carriages of one type.

    Attributes
    ----------
    type_name : the carriage type
    balls : their BallSet, positions from the axis's mass centre [m]
    lever : (n, 2, 6) map from the table's motion to each ball's (y, z) motion
    index : (n,) position of each ball in the axis's ball numbering
    contacts : the rail-side and block-side contacts of one ball of the type
    reference_stiffness : (6, 6) every ball as a spring ``k_ref n0 n0^T`` at a small reference
        approach (1e-4 D): the geometric support the balls give, used to regularise Newton and to
        find unsupported directions
    """

    type_name: str
    balls: BallSet
    lever: np.ndarray
    index: np.ndarray
    contacts: BallContacts
    reference_stiffness: np.ndarray


@dataclass(frozen=True)
class AxisBalls:
    """All balls of an axis, ready for the statics.

    Attributes
    ----------
    groups : one :class:`BallGroup` per carriage type
    n_balls : number of balls
    carriage : (n,) carriage index of each ball
    starts : (m,) index of each carriage's first ball
    counts : (m,) number of balls of each carriage
    origins_m : (m, 3) each carriage's reference point in the axis frame [m]
    carriage_levers : (m, 6, 6) map from the table's motion to its motion at each carriage's reference point
    row : (n,) row index of each ball within its carriage type
    position_m : (n, 3) ball centres in the axis frame [m]
    reference_point_m : the axis's mass centre, reference of the table's coordinates [m]
    drive_stiffness : (6, 6) stiffness of the drive at the reference point (zero when x is free)
    active : the table coordinates the supports determine (x only with a drive)
    preload_displacement : (6,) the table's motion under the preload alone (rows that do not
        balance at the nominal position shift it), set by :func:`lmguide.assembly.statics.prepare`
    rails : the elastic rails (:class:`lmguide.assembly.elastic.RailSupport`), None when all are rigid
    preload_rail_displacement : the rails' coordinates under the preload alone
    free_motions : the balls' gap openings on the motions the drive leaves free, that basis, the coordinates'
        scales and a motion that opens every gap (None where the rows push against each other), set by
        :func:`lmguide.assembly.statics.prepare` (:func:`lmguide.assembly.statics._free_motions`): they depend
        on the geometry alone, not on the load
    """

    groups: tuple[BallGroup, ...]
    n_balls: int
    carriage: np.ndarray
    starts: np.ndarray
    counts: np.ndarray
    origins_m: np.ndarray
    carriage_levers: np.ndarray
    row: np.ndarray
    position_m: np.ndarray
    reference_point_m: np.ndarray
    drive_stiffness: np.ndarray
    active: np.ndarray
    preload_displacement: np.ndarray | None = None
    rails: object | None = None
    preload_rail_displacement: np.ndarray | None = None
    free_motions: tuple | None = None


def reference_stiffness(balls: BallSet, lever: np.ndarray, ball_diameter: float) -> np.ndarray:
    """``sum G^T (k_ref n0 n0^T) G`` over ``balls`` with the levers ``lever`` (n, 2, d): every ball a spring
    along its nominal normal at the small reference approach 1e-4 D (:attr:`BallGroup.reference_stiffness`)."""
    k_ref = np.broadcast_to(1.5 * balls.coefficient * np.sqrt(1e-4 * ball_diameter), (len(lever),))
    n0 = balls.normal0
    return tangent_stiffness(lever, k_ref[:, None, None] * (n0[:, :, None] * n0[:, None, :]))


def _unsupported(K: np.ndarray, active: np.ndarray, size: float) -> str | None:
    """Name of a table direction the stiffness ``K`` leaves free, or None."""
    s = np.array([1.0, 1.0, 1.0, 1 / size, 1 / size, 1 / size])[active]
    A = K[np.ix_(active, active)] * np.outer(s, s)
    w, v = np.linalg.eigh(A)
    if w[0] > 1e-9 * w[-1]:
        return None
    comp = np.zeros(6)
    comp[active] = np.abs(v[:, 0])
    return DOF_NAMES[int(np.argmax(comp))]


def axis_balls(axis: Axis) -> AxisBalls:
    """Place every ball of ``axis`` in the table's frame.

    Raises
    ------
    CaseError
        If the carriages leave a direction of the table other than x unsupported (x is free
        without a drive and taken by the drive's spring with one).
    """
    c = axis.mass_centre_m
    per_type: dict[str, list[int]] = {}
    for i, car in enumerate(axis.carriages):
        per_type.setdefault(car.type_name, []).append(i)
    base = {name: ball_set(axis.carriage_types[name]) for name in per_type}
    # numbering: carriage by carriage
    counts = [base[car.type_name].n for car in axis.carriages]
    starts = np.concatenate([[0], np.cumsum(counts)])
    n = int(starts[-1])
    carriage = np.repeat(np.arange(len(axis.carriages)), counts)
    row = np.zeros(n, dtype=int)
    position = np.zeros((n, 3))
    groups = []
    for name, idx in per_type.items():
        b = base[name]
        case = axis.carriage_types[name]
        offsets = [axis.carriage_origin(i) - c for i in idx]
        pos = np.vstack([b.position_m + o for o in offsets])
        index = np.concatenate([np.arange(starts[i], starts[i + 1]) for i in idx])
        bs = dataclasses.replace(b, position_m=pos, normal0=np.tile(b.normal0, (len(idx), 1)),
                                 interference_m=np.tile(b.interference_m, len(idx)), row=np.tile(b.row, len(idx)))
        G = bs.lever()
        groups.append(BallGroup(name, bs, G, index, ball_contacts(case), reference_stiffness(bs, G, case.ball_diameter)))
        row[index] = bs.row
        position[index] = pos + c
    Kd = np.zeros((6, 6))
    if axis.drive is not None:
        g = lever_to_point(np.asarray(axis.drive.position_m) - c)[0]
        Kd = axis.drive.stiffness_n_per_m * np.outer(g, g)
    active = np.arange(6) if axis.drive is not None else np.arange(1, 6)
    K_ref = sum(g.reference_stiffness for g in groups) + Kd
    size = max(float(np.ptp(position, axis=0).max()), 1e-3)
    free = _unsupported(K_ref, active, size)
    if free is not None:
        what = {"y": "lateral (y) motion", "z": "vertical (z) motion", "rx": "rolling (rotation about x)",
                "ry": "pitching (rotation about y)", "rz": "yawing (rotation about z)",
                "x": "motion along x"}[free]
        raise CaseError(
            f"the carriages leave the table's {what} unsupported: no set of balls resists it "
            f"({len(axis.carriages)} carriages on {len(axis.rails)} rails); only x may be free (without a drive). "
            "Add rows whose contact normals resist it, or carriages placed apart in the direction needed",
            "axis.carriages")
    origins = np.array([axis.carriage_origin(i) for i in range(len(axis.carriages))])
    levers = np.array([lever_to_point(o - c) for o in origins])
    return AxisBalls(tuple(groups), n, carriage, starts[:-1], np.asarray(counts), origins, levers, row, position, c, Kd, active)
