"""Size before work: the dof count, memory and run time of a solid model, from its settings alone.

The structured mesh (:mod:`.mesh`) lays one tensor grid over the boxes of the geometry, whose intervals
are at most ``mesh_size / mesh_refinement`` long, and keeps the cells inside a box. The count of its
cells, vertices, edges and faces follows from the 1-D grid lines alone: a vertex (edge, face) belongs to
the mesh where one of the cells around it does, so the count is exact without building the mesh (where
the grid has more than :data:`EXACT_MAX_CELLS` cells, each box is counted on its own instead and the
nodes on faces shared by two boxes twice: a few per cent too many, for meshes far too large anyway).
8-node bricks have a node per vertex, 20-node bricks one more per edge, 27-node bricks one more per
edge, face and cell; each node carries 3 dof.

Memory: :data:`DOF_BYTES` per dof, calibrated on the one measured run (README, docs/solid-model.md):
121,284 dof of 8-node bricks took a peak of 2928 MiB with SuperLU and nested dissection, i.e. 25.3 kB
per dof. The factor's fill of a 3-D grid grows faster than the dof count (as n^(4/3) under nested
dissection, George 1973), and quadratic bricks couple more dof per row, so the linear figure is a
lower bound for larger or quadratic meshes: it refuses only what certainly does not fit.

Time: a range (:func:`solve_seconds`) from :data:`SECONDS_PER_DOF`, the wall times per dof of whole
solutions (meshing, assembly and the eigen-solution) measured on meshes up to ``n_ref`` dof: the low end
grows as the dof count ``n``, ``c_low n``; the high end as ``c_high n max(1, n / n_ref)``, the growth of
a direct factorization's operation count on a 3-D grid under nested dissection (``n^2``; George, SIAM J.
Numer. Anal. 10, 1973). The per-dof cost does not fall as a mesh grows, so a run of this machine rarely
takes less than the low end; the high end is an estimate from the slowest runs measured, not a bound.
"""

from __future__ import annotations

import dataclasses

import numpy as np

from .mesh import DEFAULT_GROWTH, graded_edges, grid_lines

__all__ = ["estimate_solid", "check_solid", "dof_count", "mesh_counts", "boxes_counts", "node_count", "solve_seconds",
           "DOF_BYTES", "MEMORY_BASIS", "SECONDS_PER_DOF", "EXACT_MAX_CELLS"]

#: Peak memory per dof of the solve [B]: 2928 MiB / 121,284 dof, SuperLU (measured, see above).
DOF_BYTES = 2928 * 2**20 / 121_284

#: Wall time per dof of one solution [s] at the low and the high end, and the dof count ``n_ref`` of the
#: largest mesh timed, by element. Measured on this project's 2-core machine while other jobs shared it
#: (load average 2 to 10), on the s30 carriage of review 8 (size 30, 8 modes, tangent springs, factorization
#: auto: PARDISO and ARPACK shift-invert below 100,000 dof), meshing, assembly and solution of one
#: ``solid_modes`` call together (its wall time, after the imports and the equilibrium): hex8 meshes of
#: 1,152 to 48,951 dof took 0.09 ms per dof at the fastest (33,249 dof, load 2.4, two threads) to 0.47 ms
#: at the slowest (14,256 dof, load 8); hex20 meshes of 4,035 to 53,931 dof 0.16 ms (4,035 dof) to 0.68 ms
#: (26,319 dof, load 10). The low end takes the fastest figure, the high end the slowest, growing as
#: ``n / n_ref`` above ``n_ref``. Checked on the same machine: the whole ``--convergence`` command on a
#: 20 mm base grid (57,180 hex8 and 26,319 hex20 dof) took 12.8 s with its start-up (range 9.3 to 45 s);
#: the refinement-4 hex8 mesh of a 10 mm base, 244,167 dof (LOBPCG), 365 s at the lowest priority under
#: load 5 to 10 (22 to 572 s); docs/solid-model.md's yi2007 meshes of 166,311 hex8 dof 134 s (15 to 265 s)
#: and 87,363 hex20 dof 62 s (14 to 96 s). hex27 is not measured: it takes the hex20 figures, which its
#: denser rows exceed.
SECONDS_PER_DOF = {"hex8": (0.09e-3, 0.47e-3, 48_951), "hex20": (0.16e-3, 0.68e-3, 53_931),
                   "hex27": (0.16e-3, 0.68e-3, 53_931)}

#: Largest tensor grid (cells, kept or not) counted exactly; beyond it each box is counted on its own.
EXACT_MAX_CELLS = 20_000_000


def solve_seconds(n_dof: int, element: str) -> tuple[float, float]:
    """Low and high end of the wall time of one solution of ``n_dof`` dof of ``element`` bricks [s] (see
    the module docstring)."""
    low, high, n_ref = SECONDS_PER_DOF[element]
    return low * n_dof, high * n_dof * max(1.0, n_dof / n_ref)


def _union_counts(lines, boxes) -> dict | None:
    """Cells, vertices, edges and faces of the mesh of the grid ``lines`` kept in the union of ``boxes``, each
    shared vertex, edge and face once (``None`` where the grid has more than :data:`EXACT_MAX_CELLS` cells)."""
    mids = [(g[:-1] + g[1:]) / 2 for g in lines]
    shape = tuple(len(m) for m in mids)
    if int(np.prod(shape, dtype=np.int64)) > EXACT_MAX_CELLS:
        return None
    cells = np.zeros(shape, bool)
    for b in boxes:  # the cell centres inside a box (Box.contains, one axis at a time)
        inside = [(m > lo) & (m < hi) for m, (lo, hi) in zip(mids, ((b.x0, b.x1), (b.y0, b.y1), (b.z0, b.z1)))]
        cells |= inside[0][:, None, None] & inside[1][None, :, None] & inside[2][None, None, :]
    padded = np.pad(cells, 1)

    def kept(around):
        # entities at grid index (i, j, k) whose cells span i-1..i along each axis in ``around`` (a vertex:
        # all three; an x-edge: y and z; an x-face: x only), kept where one of those cells is
        size = [n + 1 if a else n for n, a in zip(shape, around)]
        out = np.zeros(size, bool)
        for di in ((0, 1) if around[0] else (1,)):
            for dj in ((0, 1) if around[1] else (1,)):
                for dk in ((0, 1) if around[2] else (1,)):
                    out |= padded[di:di + size[0], dj:dj + size[1], dk:dk + size[2]]
        return int(np.count_nonzero(out))

    return {"cells": int(np.count_nonzero(cells)), "vertices": kept((1, 1, 1)),
            "edges": kept((0, 1, 1)) + kept((1, 0, 1)) + kept((1, 1, 0)),
            "faces": kept((1, 0, 0)) + kept((0, 1, 0)) + kept((0, 0, 1))}


def _box_counts(lines, box) -> dict:
    """Cells, vertices, edges and faces of the grid ``lines`` (x, y, z grid coordinates) in ``box``."""
    n = []
    for g, (a, b) in zip(lines, ((box.x0, box.x1), (box.y0, box.y1), (box.z0, box.z1))):
        n.append(int(np.count_nonzero((g > a + 1e-12) & (g <= b + 1e-12))))  # intervals in [a, b]
    nx, ny, nz = n
    v = (nx + 1) * (ny + 1) * (nz + 1)
    e = nx * (ny + 1) * (nz + 1) + (nx + 1) * ny * (nz + 1) + (nx + 1) * (ny + 1) * nz
    f = nx * ny * (nz + 1) + nx * (ny + 1) * nz + (nx + 1) * ny * nz
    return {"cells": nx * ny * nz, "vertices": v, "edges": e, "faces": f}


def mesh_counts(geometry, mesh_size_m: float, refinement: int = 1, corner_size_m: float | None = None,
                growth: float = DEFAULT_GROWTH) -> dict:
    """Cells, vertices, edges and faces of the structured mesh of ``geometry`` (see module docstring)."""
    groups = [(list(geometry.lm_block_boxes) + [geometry.steel_box], graded_edges(geometry))]
    if geometry.rail_box is not None:
        groups.append(([geometry.rail_box], ((), (), ())))
    total = {"cells": 0, "vertices": 0, "edges": 0, "faces": 0}
    for boxes, singular in groups:
        lines = grid_lines(boxes, mesh_size_m, refinement, singular=singular, h_edge=corner_size_m, growth=growth)
        exact = _union_counts(lines, boxes)
        for part in ([exact] if exact is not None else [_box_counts(lines, b) for b in boxes]):
            for k, v in part.items():
                total[k] += v
    return total


def boxes_counts(boxes, mesh_size_m: float, breaks=None) -> dict:
    """Cells, vertices, edges and faces of :func:`.mesh.boxes_mesh`'s grid of ``boxes`` (a table's), each box
    counted on its own (see module docstring)."""
    lines = grid_lines(boxes, mesh_size_m, 1, breaks)
    total = {"cells": 0, "vertices": 0, "edges": 0, "faces": 0}
    for b in boxes:
        for k, v in _box_counts(lines, b).items():
            total[k] += v
    return total


def node_count(counts: dict, element: str) -> int:
    """Nodes of a mesh of ``element`` bricks with the grid ``counts`` (:func:`mesh_counts`)."""
    c = counts
    return c["vertices"] + {"hex8": 0, "hex20": c["edges"], "hex27": c["edges"] + c["faces"] + c["cells"]}[element]


#: How :data:`DOF_BYTES` was measured, for the messages.
MEMORY_BASIS = f"{DOF_BYTES / 1e3:.3g} kB per dof, measured with SuperLU on 121,284 dof"


def dof_count(settings) -> tuple[int, int] | None:
    """Dof and elements of the parametric solid model the settings describe (:func:`mesh_counts`), or
    ``None`` for a mesh file."""
    g = settings.geometry
    if settings.mesh_file is not None or g is None:
        return None
    c = mesh_counts(g, settings.mesh_size_m, settings.mesh_refinement, settings.corner_mesh_size_m,
                    settings.mesh_growth)
    return 3 * node_count(c, settings.element), c["cells"]


def estimate_solid(settings):
    """Dof count and memory of the solid model the settings describe, or ``None`` for a mesh file."""
    from ...budget import Estimate

    counted = dof_count(settings)
    if counted is None:
        return None
    n_dof, cells = counted
    h = settings.mesh_size_m / settings.mesh_refinement
    return Estimate(f"a solid model of about {n_dof:.3g} dof ({settings.element}, {cells:.3g} elements of at "
                    f"most {h * 1e3:.3g} mm)", DOF_BYTES * n_dof, 0.0,
                    "the mesh size (--mesh-size, [solid] mesh_size or mesh_refinement: larger elements) or the "
                    "element order (--order 1)", MEMORY_BASIS)


def check_solid(settings, *, refinement_is_a_setting: bool = True) -> None:
    """Refuse (:func:`lmguide.budget.check_estimate`) a solid model too large for this machine, naming the
    setting that makes it so: ``solid.corner_mesh_size`` where the same mesh without its grading would fit,
    ``solid.mesh_refinement`` where the unrefined base grid would (``refinement_is_a_setting``: the refinement
    is the user's, not a convergence study's), else ``solid.mesh_size``."""
    from ...budget import check_estimate, memory_limit_bytes

    est = estimate_solid(settings)
    if est is None:
        return
    limit = memory_limit_bytes()

    def fits(**changes) -> bool:
        return estimate_solid(dataclasses.replace(settings, **changes)).memory_bytes <= limit

    field = "solid.mesh_size"
    if est.memory_bytes > limit:
        c = settings.corner_mesh_size_m
        if c is not None and c < settings.mesh_size_m and fits(corner_mesh_size_m=None):
            field = "solid.corner_mesh_size"
            est = dataclasses.replace(est, setting="the corner mesh size (--corner-mesh-size or [solid] "
                                      "corner_mesh_size: larger elements at the re-entrant edges), or leave it out "
                                      "for a uniform grid")
        elif refinement_is_a_setting and settings.mesh_refinement > 1 and fits(mesh_refinement=1):
            field = "solid.mesh_refinement"
    check_estimate(est, field)
