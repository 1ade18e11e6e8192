"""A rail as an elastic beam on bolt springs.

The rail is a straight beam along x whose axis (the section's shear centre, taken at the centroid)
lies ``centroid_depth`` below the carriages' reference line. Each node has five coordinates
``(v, w, tx, v', w')``: lateral and vertical displacement, twist about x, and the slopes
``dv/dx``, ``dw/dx`` (axial motion is left out: the balls pass no x force). Elements are
Timoshenko beams in both bending planes (cubic Hermite shape functions with the shear parameter
``phi = 12 E I / (kappa G A L^2)``, kappa = 5/6 for a compact section; Przemieniecki, *Theory of
Matrix Structural Analysis*, 1968, Sec. 5.6) and linear in twist (``G J / L``). Every bolt is a set of
springs at its node: normal (w), shear (v) and rotational (tx); the base is rigid. Nodes sit at the
rail ends, the bolts and every ball's x, so the balls act on the rail at their own positions.

A point of the rail section at ``(y, z)`` moves by ``dy = v - tx (z - z_a)``, ``dz = w + tx (y - y_a)``
(small twist about the axis at ``(y_a, z_a)``); that is how a ball's rail-side groove moves.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import scipy.sparse as sp

from ..errors import CaseError
from .description import Rail

__all__ = ["RailBeam", "rail_beam", "groove_motion_map", "bolt_positions", "estimate_rails", "estimate_axis_rails",
           "NODE_DOFS"]

#: The coordinates of each node, in order.
NODE_DOFS = ("v", "w", "tx", "dv/dx", "dw/dx")
SHEAR_COEFFICIENT = 5.0 / 6.0


@dataclass(frozen=True)
class RailBeam:
    """One rail's beam model.

    Attributes
    ----------
    rail : the rail
    nodes_x : (m,) node positions [m]
    axis_y_m, axis_z_m : position of the beam axis [m]
    bolt_x : x of every bolt [m]
    stiffness : (5m, 5m) sparse stiffness, beam plus bolt springs [N/m, N, N m]
    mass : (5m, 5m) sparse consistent mass of the rail [kg, kg m, kg m^2]
    """

    rail: Rail
    nodes_x: np.ndarray
    axis_y_m: float
    axis_z_m: float
    bolt_x: np.ndarray
    stiffness: sp.csr_matrix
    mass: sp.csr_matrix

    @property
    def n_dof(self) -> int:
        return 5 * len(self.nodes_x)

    def __repr__(self) -> str:
        return (f"RailBeam({self.rail.name!r}: {len(self.nodes_x)} nodes, {len(self.bolt_x)} bolts at "
                f"{self.rail.bolt_pitch_m * 1e3:.4g} mm)")


def bolt_positions(rail: Rail, field: str = "bolt_pitch") -> np.ndarray:
    """x of the bolts: every ``bolt_pitch`` from half a pitch after the rail's first end [m].

    A case file's rails are refused a pitch longer than the rail when read (``axis.rails[i].bolt_pitch``);
    ``field`` names the pitch of a rail built otherwise.
    """
    p = rail.bolt_pitch_m
    n = int(np.floor(rail.length_m / p + 1e-9))
    if n < 1:
        raise CaseError(f"got {p * 1e3:.6g} mm; expected at most the rail's length ({rail.length_m * 1e3:.6g} mm): "
                        f"rail {rail.name!r} holds no bolt at this pitch", field)
    first = rail.x_start_m + (rail.length_m - (n - 1) * p) / 2
    return first + p * np.arange(n)


#: Memory [B] and time [s] of the elastic-rail statics and modes per rail coordinate, measured here with two
#: 1 m rails bolted every 0.03 mm (335,000 coordinates: 0.63 GB peak, 17 s, sparse solves and Lanczos modes).
BYTES_PER_RAIL_DOF = 2000.0
SECONDS_PER_RAIL_DOF = 5e-5


def estimate_rails(rails, balls_per_rail):
    """The cost of the elastic rails ``rails`` (``model = "beam"``) with ``balls_per_rail[i]`` ball positions on
    rail ``i`` (an :class:`~lmguide.budget.Estimate` naming the finest bolt pitch): a node per bolt and per
    ball, five coordinates each."""
    from ..budget import Estimate

    n = [5 * (int(np.floor(r.length_m / r.bolt_pitch_m + 1e-9)) + int(b) + 2) for r, b in zip(rails, balls_per_rail)]
    return Estimate(f"elastic rails of {sum(n):,} coordinates", BYTES_PER_RAIL_DOF * sum(n),
                    SECONDS_PER_RAIL_DOF * sum(n),
                    "the bolt pitch: a larger one (one rail node per bolt)",
                    basis="measured per rail coordinate, see lmguide.assembly.rail.BYTES_PER_RAIL_DOF")


def estimate_axis_rails(axis):
    """:func:`estimate_rails` of the elastic rails of ``axis`` (a node per bolt and per ball of the carriages on
    each) with the field of the finest bolt pitch, ``axis.rails[i].bolt_pitch``; ``None`` where every rail is
    rigid. No matrix is built: this is the size check a solve makes before its work."""
    beam = [(i, r) for i, r in enumerate(axis.rails) if r.model == "beam"]
    if not beam:
        return None
    balls = [sum(sum(len(row.ball_x) for row in axis.carriage_type(c).rows) for c in axis.carriages
                 if c.rail == r.name) for _, r in beam]
    finest = min(beam, key=lambda ir: ir[1].bolt_pitch_m)[0]
    return estimate_rails([r for _, r in beam], balls), f"axis.rails[{finest}].bolt_pitch"


def _bending(EI: float, phi: float, L: float) -> np.ndarray:
    """Timoshenko bending stiffness on (w_a, w'_a, w_b, w'_b)."""
    c = EI / ((1 + phi) * L**3)
    return c * np.array([[12, 6 * L, -12, 6 * L],
                         [6 * L, (4 + phi) * L**2, -6 * L, (2 - phi) * L**2],
                         [-12, -6 * L, 12, -6 * L],
                         [6 * L, (2 - phi) * L**2, -6 * L, (4 + phi) * L**2]])


def _bending_mass(m_per_l: float, L: float) -> np.ndarray:
    """Consistent mass (Euler-Bernoulli) on (w_a, w'_a, w_b, w'_b)."""
    return m_per_l * L / 420 * np.array([[156, 22 * L, 54, -13 * L],
                                         [22 * L, 4 * L**2, 13 * L, -3 * L**2],
                                         [54, 13 * L, 156, -22 * L],
                                         [-13 * L, -3 * L**2, -22 * L, 4 * L**2]])


def rail_beam(rail: Rail, load_x=()) -> RailBeam:
    """The beam model of ``rail``, with nodes also at every x in ``load_x`` (the balls) [m]."""
    E, nu, rho = rail.material.youngs_modulus, rail.material.poisson_ratio, rail.material.density
    G = E / (2 * (1 + nu))
    A, Iy, Iz, J = rail.area_m2, rail.iy_m4, rail.iz_m4, rail.j_m4
    bolts = bolt_positions(rail)
    xs = np.concatenate([[rail.x_start_m, rail.x_end_m], bolts, np.asarray(load_x, dtype=float)])
    xs = np.sort(xs)
    keep = np.concatenate([[True], np.diff(xs) > 1e-9])
    xs = xs[keep]
    n = len(xs)
    rows, cols, kv, mv = [], [], [], []

    def add(idx, k, m):
        ii, jj = np.meshgrid(idx, idx, indexing="ij")
        rows.append(ii.ravel())
        cols.append(jj.ravel())
        kv.append(k.ravel())
        mv.append(m.ravel())

    for e in range(n - 1):
        L = xs[e + 1] - xs[e]
        a, b = 5 * e, 5 * (e + 1)
        mpl = rho * A
        # vertical plane (w, w'): bending about y; lateral plane (v, v'): bending about z
        for (d, s), I in (((1, 4), Iy), ((0, 3), Iz)):
            phi = 12 * E * I / (SHEAR_COEFFICIENT * G * A * L**2)
            add(np.array([a + d, a + s, b + d, b + s]), _bending(E * I, phi, L), _bending_mass(mpl, L))
        kt = G * J / L
        jp = rho * (Iy + Iz) * L / 6
        add(np.array([a + 2, b + 2]), kt * np.array([[1.0, -1.0], [-1.0, 1.0]]), jp * np.array([[2.0, 1.0], [1.0, 2.0]]))
    for x in bolts:
        i = int(np.argmin(np.abs(xs - x)))
        for d, k in ((0, rail.bolt_shear_n_per_m), (1, rail.bolt_normal_n_per_m), (2, rail.bolt_rotational_nm_per_rad)):
            add(np.array([5 * i + d]), np.array([[k]]), np.array([[0.0]]))
    r, c = np.concatenate(rows), np.concatenate(cols)
    K = sp.csr_matrix((np.concatenate(kv), (r, c)), shape=(5 * n, 5 * n))
    M = sp.csr_matrix((np.concatenate(mv), (r, c)), shape=(5 * n, 5 * n))
    return RailBeam(rail, xs, rail.y_m, rail.z_m - rail.centroid_depth_m, bolts, K, M)


def groove_motion_map(beam: RailBeam, points: np.ndarray) -> sp.csr_matrix:
    """(2 k, 5 m) sparse map from the beam's coordinates to the (y, z) motion of ``points`` (k, 3) [m].

    Rows 2i and 2i+1 are point i's dy and dz. Bending uses the cubic Hermite functions of the element
    holding the point (exact at nodes), twist the linear ones.
    """
    xs = beam.nodes_x
    rows, cols, vals = [], [], []
    for i, (x, y, z) in enumerate(np.asarray(points, dtype=float)):
        if x < xs[0] - 1e-9 or x > xs[-1] + 1e-9:
            raise CaseError(f"a ball at x = {x * 1e3:.6g} mm lies beyond rail {beam.rail.name!r}", "axis.carriages")
        e = int(np.clip(np.searchsorted(xs, x) - 1, 0, len(xs) - 2))
        L = xs[e + 1] - xs[e]
        s = (x - xs[e]) / L
        h = (1 - 3 * s**2 + 2 * s**3, L * (s - 2 * s**2 + s**3), 3 * s**2 - 2 * s**3, L * (-s**2 + s**3))
        a, b = 5 * e, 5 * (e + 1)
        ry, rz = y - beam.axis_y_m, z - beam.axis_z_m
        for row, (d, slope, twist) in ((2 * i, (0, 3, -rz)), (2 * i + 1, (1, 4, ry))):
            for node, (hv, hs) in ((a, (h[0], h[1])), (b, (h[2], h[3]))):
                rows += [row, row]
                cols += [node + d, node + slope]
                vals += [hv, hs]
            for node, lin in ((a, 1 - s), (b, s)):
                rows.append(row)
                cols.append(node + 2)
                vals.append(twist * lin)
    k = len(points)
    return sp.csr_matrix((vals, (rows, cols)), shape=(2 * k, beam.n_dof))
