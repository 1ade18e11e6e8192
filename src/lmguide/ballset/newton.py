"""Newton iteration for the block equilibrium in plain Python: one block, a few dozen balls.

The same equations and the same operations in the same order as the compiled kernel
(:mod:`lmguide.ballset.kernel`), evaluated with Python floats per ball. One solve takes a few
milliseconds, far less than compiling the kernel, so a single equilibrium (a command, a modal
model) never waits for a compiler; the compiled batch solver (:mod:`lmguide.ballset.batch`) serves
the studies that solve thousands. Tests check that both give the same displacement to 1e-12.
"""

from __future__ import annotations

import math

import numpy as np

__all__ = ["newton_equilibrium"]


def _evaluate(q, balls, s, C, f_ext, with_k):
    """Residual (6), energy and (optionally) the 5x5 tangent at block displacement q.

    ``balls`` is a list of (px, py, pz, n0y, n0z, q0) tuples; ``q`` and ``f_ext`` are lists of six."""
    r0 = r1 = r2 = r3 = r4 = r5 = 0.0
    energy = 0.0
    K = [[0.0] * 5 for _ in range(5)] if with_k else None
    q1, q2, q3, q4, q5 = q[1], q[2], q[3], q[4], q[5]
    for px, py, pz, n0y, n0z, q0 in balls:
        wy = q1 - pz * q3 + px * q5
        wz = q2 + py * q3 - px * q4
        ay = wy - (s + q0) * n0y
        az = wz - (s + q0) * n0z
        dist = math.sqrt(ay * ay + az * az)
        ny, nz = -ay / dist, -az / dist
        approach = dist - s
        if ny * n0y + nz * n0z <= 0.0 or approach <= 0.0:
            continue
        root = math.sqrt(approach)
        p = C * approach * root
        k = 1.5 * C * root
        energy += 0.4 * C * approach * approach * root
        fy, fz = p * ny, p * nz
        # G rows: gy = [0,1,0,-pz,0,px], gz = [0,0,1,py,-px,0]
        r1 += fy
        r2 += fz
        r3 += -pz * fy + py * fz
        r4 += -px * fz
        r5 += px * fy
        if with_k:
            g = p / dist
            tyy = k * ny * ny + g * (1.0 - ny * ny)
            tzz = k * nz * nz + g * (1.0 - nz * nz)
            tyz = (k - g) * ny * nz
            gy = (1.0, 0.0, -pz, 0.0, px)  # over (y, z, rx, ry, rz)
            gz = (0.0, 1.0, py, -px, 0.0)
            for a in range(5):
                ta_y = tyy * gy[a] + tyz * gz[a]
                ta_z = tyz * gy[a] + tzz * gz[a]
                row = K[a]
                for b in range(5):
                    row[b] += ta_y * gy[b] + ta_z * gz[b]
    res = [r0, r1, r2, r3, r4, r5]
    for j in range(6):
        res[j] += f_ext[j]
        energy -= f_ext[j] * q[j]
    return res, energy, K


def _trace(A):
    t = 0.0
    for a in range(5):
        t += A[a][a]
    return t


def _norm(v):
    acc = 0.0
    for x in v:
        acc += x * x
    return math.sqrt(acc)


def newton_equilibrium(pos, n0, q0, s, C, f_ext, K_ref, tol_abs, max_iter, runaway):
    """Newton with energy backtracking. Returns (q, iterations, status, residual norm).

    status: 0 converged, 1 iteration limit, 2 runaway (no ball left to carry the load).
    Arguments as :func:`lmguide.ballset.kernel.newton_equilibrium` (arrays over the balls; ``s`` and
    ``C`` scalars)."""
    balls = [(float(p[0]), float(p[1]), float(p[2]), float(n[0]), float(n[1]), float(i0))
             for p, n, i0 in zip(np.asarray(pos).tolist(), np.asarray(n0).tolist(), np.asarray(q0).tolist())]
    s, C = float(s), float(C)
    f_ext = [float(x) for x in f_ext]
    K_ref = np.asarray(K_ref, dtype=float).tolist()
    q = [0.0] * 6
    res, u0, K = _evaluate(q, balls, s, C, f_ext, True)
    trace_ref = _trace(K_ref)
    res_norm = 0.0
    for it in range(1, max_iter + 1):
        r5 = res[1:]
        res_norm = _norm(r5)
        if res_norm <= tol_abs:
            return np.array(q), it, 0, res_norm
        A = [row[:] for row in K]
        if trace_ref > 1e3 * _trace(A):
            A = [[A[a][b] + 1e-3 * K_ref[a][b] for b in range(5)] for a in range(5)]
        reg = 1e-12 * max(_trace(A), trace_ref) / 5.0
        for a in range(5):
            A[a][a] += reg
        step = _solve(A, r5)
        slope = 0.0
        for a in range(5):
            slope += r5[a] * step[a]
        slope = -slope
        t = 1.0
        while True:
            trial = q[:1] + [q[a + 1] + t * step[a] for a in range(5)]
            res_t, u_t, Kt = _evaluate(trial, balls, s, C, f_ext, True)
            if u_t <= u0 + 1e-4 * t * slope or t < 1e-10 or _norm(res_t[1:]) < 0.5 * res_norm:
                break
            t *= 0.5
        q, res, u0, K = trial, res_t, u_t, Kt
        if max(abs(q[1]), abs(q[2])) > runaway:
            return np.array(q), it, 2, res_norm
    return np.array(q), max_iter, 1, res_norm


def _solve(A, b):
    """The 5x5 Newton step, by LAPACK's gesv as in the compiled kernel."""
    return np.linalg.solve(np.array(A), np.array(b)).tolist()
