"""Newton iteration for the block equilibrium with numpy, no compiler: one block, a few dozen balls.

The equations and the iteration of the compiled Newton (:mod:`lmguide.ballset.batch`, on one block
:func:`lmguide.ballset.kernel.newton_equilibrium`): every per-ball quantity comes from the one contact
law of :mod:`lmguide.ballset.forces`, evaluated elementwise on the balls' arrays, the balls out of
contact are left out, and the sums over the balls are running sums in ball order (``np.cumsum``, the
compiled per-ball loop's ``+=``). A solve takes about a millisecond and needs no compile, so a single
equilibrium (a command, a modal model) never waits for a compiler; the compiled batch solver serves
the studies that solve thousands at once. Tests check that both take the same iterations to the same
displacement (1e-12 relative).
"""

from __future__ import annotations

import numpy as np

from .forces import contact_law, contact_tangent

__all__ = ["newton_equilibrium", "step_at_rounding", "UNRESOLVED"]

# lever rows over (y, z, rx, ry, rz): gy = [1, 0, -pz, 0, px], gz = [0, 1, py, -px, 0]
_ONE, _ZERO = 1.0, 0.0


class _Balls:
    """The balls' arrays, and the lever rows gy, gz of each (n, 5)."""

    def __init__(self, pos, n0, q0, s):
        pos = np.asarray(pos, dtype=float)
        self.px, self.py, self.pz = pos[:, 0].copy(), pos[:, 1].copy(), pos[:, 2].copy()
        self.n0y, self.n0z = np.asarray(n0, dtype=float)[:, 0].copy(), np.asarray(n0, dtype=float)[:, 1].copy()
        self.sq0 = s + np.asarray(q0, dtype=float)
        n = pos.shape[0]
        one, zero = np.full(n, _ONE), np.full(n, _ZERO)
        self.gy = np.stack([one, zero, -self.pz, zero, self.px], axis=1)
        self.gz = np.stack([zero, one, self.py, -self.px, zero], axis=1)


def _evaluate(q, b: _Balls, s, C, f_ext):
    """Residual (6), energy and the 5x5 tangent at block displacement q (as the kernel's ``_evaluate``)."""
    wy = q[1] - b.pz * q[3] + b.px * q[5]
    wz = q[2] + b.py * q[3] - b.px * q[4]
    dist, ny, nz, _, p, k, e = contact_law(wy - b.sq0 * b.n0y, wz - b.sq0 * b.n0z, b.n0y, b.n0z, s, C)
    on = p > 0.0
    res = np.zeros(6)
    K = np.zeros((5, 5))
    energy = 0.0
    if on.any():
        px, py, pz = b.px[on], b.py[on], b.pz[on]
        ny, nz, dist, p, k, e = ny[on], nz[on], dist[on], p[on], k[on], e[on]
        fy, fz = p * ny, p * nz
        tyy, tzz, tyz = contact_tangent(p, k, ny, nz, dist)
        gy, gz = b.gy[on], b.gz[on]
        ta_y = tyy[:, None] * gy + tyz[:, None] * gz
        ta_z = tyz[:, None] * gy + tzz[:, None] * gz
        terms = np.empty((len(p), 31))
        terms[:, 0] = e
        terms[:, 1] = fy
        terms[:, 2] = fz
        terms[:, 3] = -pz * fy + py * fz
        terms[:, 4] = -px * fz
        terms[:, 5] = px * fy
        terms[:, 6:] = (ta_y[:, :, None] * gy[:, None, :] + ta_z[:, :, None] * gz[:, None, :]).reshape(-1, 25)
        sums = np.cumsum(terms, axis=0)[-1]  # running sums in ball order, as the kernel's loop
        energy = float(sums[0])
        res[1:] = sums[1:6]
        K = sums[6:].reshape(5, 5).copy()
    for j in range(6):
        res[j] += f_ext[j]
        energy -= f_ext[j] * q[j]
    return res, energy, K


def _trace(A) -> float:
    t = 0.0
    for a in range(5):
        t += A[a, a]
    return t


def _norm(v) -> float:
    acc = 0.0
    for x in v:
        acc += x * x
    return float(np.sqrt(acc))


#: Imbalance, relative to the solve's force scale, above which a solve that ended at rounding
#: (:func:`_below_rounding`) is not an equilibrium: the load is too small for the balls to resolve.
UNRESOLVED = 1e-4


def _rounding_scale(pos, s) -> tuple[float, float]:
    """(lever, floor) of :func:`_below_rounding` for balls at ``pos`` (n, 3) with groove-centre distances ``s``:
    the farthest ball coordinate [m] and 64 roundings of the largest groove-centre distance [m]."""
    lever = float(np.max(np.abs(pos))) if np.size(pos) else 0.0
    return lever, 64.0 * np.finfo(float).eps * float(np.max(s))


def _below_rounding(step, lever, floor, K, trace_ref) -> bool:
    """Whether the Newton step of the tangent ``K`` moves every ball by less than ``floor``, the rounding of its
    position (``lever``, ``floor``: :func:`_rounding_scale`).

    Below it the residual is rounding, not imbalance: under a load of nanonewtons without preload the
    balls' approaches are picometres or less, and the relative rounding of ``distance - s`` exceeds any
    relative force tolerance. The step (y, z in m, rotations in rad) is measured at the farthest ball
    (:func:`step_at_rounding`)."""
    moved = max(abs(step[0]), abs(step[1]), lever * max(abs(step[2]), abs(step[3]), abs(step[4])))
    if moved > floor:  # most steps: the damping of step_at_rounding only lengthens it
        return False
    return step_at_rounding(moved, floor, _trace(K), trace_ref)


def step_at_rounding(moved, floor, trace_k, trace_ref) -> bool:
    """Whether a Newton step that moves the balls by at most ``moved`` [m] is below the rounding ``floor`` [m]
    of their positions, for a tangent of trace ``trace_k`` and a reference stiffness of trace ``trace_ref``.

    A step damped by the reference stiffness (``trace_ref`` above 1000 traces of the tangent: 1e-3 of it is
    added to the tangent) counts as long as the undamped step, by the ratio of the traces."""
    if moved > floor or not trace_k > 0.0:
        return False
    damping = 1.0 + 1e-3 * trace_ref / trace_k if trace_ref > 1e3 * trace_k else 1.0
    return damping * moved <= floor


def newton_equilibrium(pos, n0, q0, s, C, f_ext, K_ref, tol_abs, max_iter, runaway):
    """Newton with energy backtracking. Returns (q, iterations, status, residual norm).

    status: 0 converged (imbalance within ``tol_abs``, or a step below rounding: :func:`_below_rounding`),
    1 iteration limit, 2 runaway (no ball left to carry the load).
    Arguments as :func:`lmguide.ballset.kernel.newton_equilibrium` (arrays over the balls; ``s`` and
    ``C`` scalars, or one value per ball as :func:`lmguide.ballset.batch.solve_equilibrium_batch` takes them)."""
    s = float(s) if np.ndim(s) == 0 else np.asarray(s, dtype=float)
    C = float(C) if np.ndim(C) == 0 else np.asarray(C, dtype=float)
    b = _Balls(pos, n0, q0, s)
    f_ext = np.asarray(f_ext, dtype=float)
    K_ref = np.asarray(K_ref, dtype=float)
    q = np.zeros(6)
    res, u0, K = _evaluate(q, b, s, C, f_ext)
    trace_ref = _trace(K_ref)
    lever, floor = _rounding_scale(pos, s)
    res_norm = 0.0
    for it in range(1, max_iter + 1):
        r5 = res[1:]
        res_norm = _norm(r5)
        if res_norm <= tol_abs:
            return q, it, 0, res_norm
        A = K.copy()
        if trace_ref > 1e3 * _trace(A):
            A += 1e-3 * K_ref
        reg = 1e-12 * max(_trace(A), trace_ref) / 5.0
        for a in range(5):
            A[a, a] += reg
        step = np.linalg.solve(A, r5)
        if _below_rounding(step, lever, floor, K, trace_ref):
            return q, it, 0, res_norm
        slope = 0.0
        for a in range(5):
            slope += r5[a] * step[a]
        slope = -slope
        t = 1.0
        while True:
            trial = q.copy()
            trial[1:] += t * step
            res_t, u_t, Kt = _evaluate(trial, b, s, C, f_ext)
            if u_t <= u0 + 1e-4 * t * slope or t < 1e-10 or _norm(res_t[1:]) < 0.5 * res_norm:
                break
            t *= 0.5
        q, res, u0, K = trial, res_t, u_t, Kt
        if max(abs(q[1]), abs(q[2])) > runaway:
            return q, it, 2, res_norm
    return q, max_iter, 1, res_norm
