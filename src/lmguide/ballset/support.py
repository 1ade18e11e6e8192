"""Whether a set of rows can hold the block at all, and which directions it leaves free.

Each ball can only push the block, along its contact normal ``n`` (the force on the block), and, once
loaded, resists motion across ``n`` through the turning of its contact angle (the ``P/|A|`` term of
:mod:`lmguide.ballset.forces`). Moving the block by ``q`` (y, z, rx, ry, rz) moves ball i's block
groove by ``w_i = G_i q`` (the lever map of :meth:`BallSet.lever`) and opens its gap by
``g_i = n_i . w_i`` (a positive g lifts the ball off). Two things make a row set a mechanism whatever
the preload and load:

- **no ball is moved at all**: ``w_i = 0`` for every ball, a null vector of the stacked ``G_i`` (one
  row only: rotation about the row's line; every ball on one line x = const: pitching and yawing);
  found from the singular values;
- **the block can leave every ball**: a direction with ``g_i > 0`` for every ball in which the
  external load does no work (all rows pushing the block up, with no load pressing it down). Found by
  the linear programme ``max t  s.t.  g_i(q) >= t,  F . q = 0,  |q_j| <= 1`` (scipy's HiGHS): ``t > 0``
  means such a direction exists. Where positive ball weights balance the openings (Gordan's
  alternative, :func:`_held_by_weights`) no such direction exists, and the programme is not run.
- a load that pulls the block off every ball (:func:`pulled_off_every_ball`): a motion that opens every gap
  strictly while the load does work along it, which no preload resists (the balls only push), whatever the
  load's size; the equilibrium solve reports it before iterating (a tiny such load would otherwise creep away
  from the balls by tiny steps). A motion that only keeps some gaps (balls moved across their normals) is
  left to the solve: the turning of their contact angles may carry the load.

Rotations are scaled by the rms distance ``L`` of the balls from the mass centre so that the five
coordinates compare (``L rx`` is a length; a moment ``M`` enters as ``M / L``).
A third test runs on the solved equilibrium (:func:`unsupported_directions`): generalized eigenvalues
of the loaded tangent stiffness against the tangent stiffness the same balls would have at a small
reference approach; a ratio below :data:`FREE_STIFFNESS_RATIO` is a direction the loaded balls do not
hold (two rows that only squeeze the block sideways hold it vertically through the contact-angle term
alone, and not at all once the preload is gone).
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np

from ..errors import InputError
from .layout import lever_map

__all__ = ["MechanismError", "check_row_set", "pulled_off_every_ball", "unopposed_direction", "pulling_direction",
           "opening_direction", "unsupported_directions", "direction_text",
           "FREE_STIFFNESS_RATIO"]

#: Names of the five elastic coordinates in words.
DIRECTION_WORDS = {"y": "y (lateral)", "z": "z (vertical)", "rx": "rx (rolling, about the rail axis)",
                   "ry": "ry (pitching, about the lateral axis)", "rz": "rz (yawing, about the vertical axis)"}
_NAMES = ("y", "z", "rx", "ry", "rz")
#: Loaded-to-reference stiffness ratio under which a direction counts as not held.
FREE_STIFFNESS_RATIO = 1e-6
_RANK_TOL = 1e-9


class MechanismError(InputError):
    """The rows cannot hold the block: it is a mechanism in ``directions`` (names of coordinates)."""

    def __init__(self, message: str, directions: tuple[str, ...]):
        self.directions = tuple(directions)
        super().__init__(message, "rows")


def _scale(balls) -> float:
    return rms_radius(balls.position_m)


def rms_radius(position_m) -> float:
    """The rms distance of balls at ``position_m`` (n, 3) from the mass centre [m] (at least 1 nm): the length
    by which rotations are scaled to compare with translations."""
    p = np.asarray(position_m, dtype=float)
    return float(max(np.sqrt(np.mean(np.sum(p * p, axis=1))), 1e-9))


def _opening_matrix(balls, L: float) -> np.ndarray:
    """(n, 5) rows g_i over (y, z, L rx, L ry, L rz)."""
    return opening_matrix(balls.position_m, balls.normal0, L)


def opening_matrix(position_m, normal0, L: float) -> np.ndarray:
    """(n, 5) gap openings ``g_i`` of balls at ``position_m`` (n, 3) with nominal normals ``normal0`` (n, 2) per
    unit block motion over (y, z, L rx, L ry, L rz)."""
    G = lever_map(position_m)[:, :, 1:]  # (n, 2, 5) over y z rx ry rz
    g = np.einsum("nk,nkj->nj", np.asarray(normal0, dtype=float), G)
    g[:, 2:] /= L
    return g


def direction_text(vector, share: float = 0.15, names=_NAMES) -> str:
    """A 5-vector (y, z, L rx, L ry, L rz) in words (or one over ``names``): its coordinates with a share above
    ``share``, signed."""
    v = np.asarray(vector, dtype=float)
    w = v * v / max(float(np.sum(v * v)), 1e-300)
    order = np.argsort(w)[::-1]
    parts = [f"{'+' if v[j] > 0 else '-'}{names[j]}" for j in order if w[j] >= share]
    return " with ".join(parts) if parts else "-"


def _dominant(vector) -> tuple[str, ...]:
    v = np.asarray(vector, dtype=float)
    w = v * v / max(float(np.sum(v * v)), 1e-300)
    return tuple(_NAMES[j] for j in np.argsort(w)[::-1] if w[j] >= 0.15)


def _row_ends(balls):
    """The first and last ball of each row: a row's balls share y, z and normal, so the lever map and the
    gap openings are affine in x, and the two ends span (and bound) what all of the row's balls do."""
    from dataclasses import replace

    keep = []
    for r in np.unique(balls.row):
        idx = np.flatnonzero(balls.row == r)
        x = balls.position_m[idx, 0]
        keep.extend(sorted({int(idx[np.argmin(x)]), int(idx[np.argmax(x)])}))
    keep = np.asarray(keep)
    return replace(balls, position_m=balls.position_m[keep], normal0=balls.normal0[keep],
                   interference_m=balls.interference_m[keep], row=balls.row[keep])


class RowSet(NamedTuple):
    """What :func:`check_row_set` found: the gap openings ``g`` of the rows' end balls (rows over y, z, L rx,
    L ry, L rz), for :func:`unopposed_direction` and :func:`pulled_off_every_ball`, and whether weights proved
    the rows to push against each other (True: no motion opens every gap; False: not proven either way)."""

    openings: np.ndarray
    opposed: bool


def check_row_set(balls, load_vector) -> RowSet:
    """Raise :class:`MechanismError` if the balls cannot hold the block under ``load_vector`` (6, SI).

    See the module docstring for the two tests. Rows whose pushes balance with positive weights
    (:func:`_held_by_weights` without a load) pass the second test under every load: the same weights balance
    the openings' part across any load direction.
    """
    n_balls, L = balls.n, _scale(balls)
    balls = _row_ends(balls)
    g = _opening_matrix(balls, L)
    w = balls.lever()[:, :, 1:].reshape(-1, 5).copy()
    w[:, 2:] /= L
    _, sv, vt = np.linalg.svd(w, full_matrices=w.shape[0] < 5)  # vt is 5 x 5 either way
    sv = np.concatenate([sv, np.zeros(5 - len(sv))])
    free = [vt[j] for j in range(5) if sv[j] <= _RANK_TOL * max(sv[0], 1e-300)]
    if free:
        names = tuple(dict.fromkeys(n for v in free for n in _dominant(v)))
        raise MechanismError(
            f"the {n_balls} balls of these rows cannot hold the block: no ball is moved (so none resists) "
            f"in {len(free)} direction(s), {', '.join(direction_text(v).lstrip('+-') for v in free)} "
            f"({'; '.join(DIRECTION_WORDS[n] for n in names)}); add rows or balls that oppose it "
            "(a guide needs rows on both sides and balls spread along x)", names)
    if _held_by_weights(g, np.zeros(5)):
        return RowSet(g, True)
    f = np.asarray(load_vector, dtype=float)[1:].copy()
    f[2:] /= L
    if np.any(f):  # only the load's direction counts: scaled by a power of two (exact) so that no square overflows
        f = np.ldexp(f, -int(np.frexp(np.abs(f).max())[1]))
    if _held_by_weights(g, f):
        return RowSet(g, False)
    fn = float(np.linalg.norm(f))
    res = _off_every_ball(g, f)
    if res.status == 0 and -res.fun > 1e-9:
        d = _least_motion(g, f / fn if fn > 0 else None)
        if d is None:
            d = res.x[:5]
        names = _dominant(d)
        raise MechanismError(
            f"the rows cannot hold the block: moving it along {direction_text(d)} "
            f"({'; '.join(DIRECTION_WORDS[n] for n in names)}) lifts it off every ball, and the load does "
            "not press it back; the balls only push, so rows must push from opposite sides (or a load must "
            "press the block onto them)", names)
    return RowSet(g, False)


def pulled_off_every_ball(balls, load_vector, g=None):
    """The direction (a 5-vector over y, z, L rx, L ry, L rz) along which the load ``load_vector`` (6, SI) pulls
    the block off every ball, or None where the balls can carry it (``g``: :func:`check_row_set`'s openings;
    :func:`pulling_direction`)."""
    f = np.asarray(load_vector, dtype=float)[1:].copy()
    if not np.any(f):
        return None
    L = _scale(balls)
    g = _opening_matrix(_row_ends(balls), L) if g is None else g
    f[2:] /= L
    return pulling_direction(g, f)


def pulling_direction(g, f):
    """The direction ``q`` along which the load ``f`` pulls a body off every ball of gap openings ``g`` (rows
    ``g_i``: ball i's gap opens by ``g_i q``; coordinates scaled alike), or None where it does not.

    Refused is a load with a motion ``q`` that opens every gap strictly, ``g_i q > 0``, while the load does work
    along it, ``f . q > 0``: the balls only push, so none pushes back along ``q`` and no preload holds the body.
    Where a motion only keeps some gaps as they are (``g_i q = 0``, a ball moved across its normal), the turning
    of that ball's contact angle may still carry the load (the ``P/|A|`` term), so that is left to the solve.
    By Farkas' lemma no such ``q`` exists where ``f`` lies in the cone of the balls' pushes
    (``f = -sum lambda_i g_i``, ``lambda_i >= 0``), which a non-negative least-squares fit (Lawson and Hanson
    1974) proves at once for most loads; otherwise the linear programme ``max t  s.t.  g_i q >= t, f . q >= t,
    |q_j| <= 1`` (HiGHS) decides: ``t > 0`` gives the direction. No direction opens every gap strictly
    (:func:`opening_direction` None) where the rows push against each other, and then nothing is refused:
    callers that know it (the solves) skip the test there."""
    f = np.asarray(f, dtype=float)
    if not np.any(f):
        return None
    from scipy.optimize import linprog, nnls

    f = np.ldexp(f, -int(np.frexp(np.abs(f).max())[1]))  # only the direction counts (exact scaling)
    fn = float(np.linalg.norm(f))
    try:
        _, resid = nnls(-g.T, f, maxiter=50 * g.shape[0])
        if resid <= 1e-9 * fn:
            return None
    except RuntimeError:  # nnls's iteration limit: the programme below decides
        pass
    u = f / fn
    if np.all(g @ u > 1e-9 * np.abs(g).max()):  # the load's own direction, where it opens every gap
        return u
    n, d = g.shape
    c = np.zeros(d + 1)
    c[d] = -1.0
    a_ub = np.vstack([np.hstack([-g, np.ones((n, 1))]), np.append(-u, 1.0)[None, :]])
    res = linprog(c, A_ub=a_ub, b_ub=np.zeros(n + 1), bounds=[(-1, 1)] * d + [(None, 1)], method="highs")
    if res.status != 0 or -res.fun <= 1e-9:
        return None
    return res.x[:d]


def unopposed_direction(balls, g=None):
    """A direction (5-vector over y, z, L rx, L ry, L rz) that opens every ball's gap, or None where the rows push
    against each other (:func:`opening_direction`; ``g``: :func:`check_row_set`'s openings)."""
    return opening_direction(_opening_matrix(_row_ends(balls), _scale(balls)) if g is None else g)


def opening_direction(g):
    """A direction ``q`` that opens every gap of the openings ``g`` (``g_i q > 0``), or None where the balls push
    against each other: with none, an interference preloads nothing (no ball pushes back against another), and
    without a load the body would rise off the balls. Gordan's alternative (:func:`_held_by_weights` first, the
    linear programme of :func:`_off_every_ball` without a load only where it finds no proof)."""
    d = g.shape[1]
    zero = np.zeros(d)
    if _held_by_weights(g, zero):
        return None
    for e in np.vstack([np.eye(d), -np.eye(d)]):  # a single coordinate, where one does it, reads best
        if np.all(g @ e > 1e-9 * np.abs(g).max()):
            return e
    res = _off_every_ball(g, zero)
    if res.status == 0 and -res.fun > 1e-9:
        return res.x[:d]
    return None


def _off_every_ball(g, f):
    """The linear programme ``max t  s.t.  g_i q >= t,  f . q = 0,  |q_j| <= 1`` (scipy's HiGHS result)."""
    from scipy.optimize import linprog

    d = g.shape[1]
    # variables (q1..qd, t): maximise t
    c = np.zeros(d + 1)
    c[d] = -1.0
    a_ub = np.hstack([-g, np.ones((g.shape[0], 1))])  # t - g_i q <= 0
    b_ub = np.zeros(g.shape[0])
    fn = float(np.linalg.norm(f))
    # F . q = 0: the load neither presses the block back nor pulls it away (a load that pulls it off
    # every ball is the equilibrium solve's to report: it says "lifts off every ball")
    a_eq = np.append(f / fn, 0.0)[None, :] if fn > 0 else None
    b_eq = np.zeros(1) if fn > 0 else None
    return linprog(c, A_ub=a_ub, b_ub=b_ub, A_eq=a_eq, b_eq=b_eq, bounds=[(-1, 1)] * d + [(None, 1)],
                   method="highs")


#: Bound on the linear programme's ``t`` that :func:`_held_by_weights` must prove (the programme's own
#: threshold for a direction off every ball is 1e-9).
_HELD_MARGIN = 1e-10


def _held_by_weights(g, f) -> bool:
    """True if weights prove that no direction with ``f . q = 0`` opens every gap, without the programme.

    Gordan's alternative: if ``lambda >= 0`` with ``sum lambda = 1`` makes ``r = P sum lambda_i g_i`` zero
    (``P`` the projection orthogonal to ``f``), then for every ``q`` with ``f . q = 0`` and ``|q_j| <= 1``,
    ``min_i g_i q <= sum lambda_i g_i q = r . q <= |r| sqrt(5)``, so the programme's ``t`` cannot exceed
    ``|r| sqrt(5)``. The weights tried are the equal weights moved by the least correction that zeroes
    ``r`` (a least-norm solve); rows pushing from opposite sides give all-positive weights at once.
    False means no proof: the programme decides (a mechanism, or a layout these weights do not cover).
    """
    n, d = g.shape
    fn = float(np.linalg.norm(f))
    P = np.eye(d) - np.outer(f, f) / fn**2 if fn > 0 else np.eye(d)
    gp = g @ P
    A = np.vstack([gp.T, np.ones((1, n))])
    b = np.zeros(d + 1)
    b[d] = 1.0
    lam0 = np.full(n, 1.0 / n)
    lam = lam0 - np.linalg.pinv(A) @ (A @ lam0 - b)
    if not np.all(lam >= 0.0) or abs(lam.sum() - 1.0) > 1e-12:
        return False
    r = P @ (g.T @ lam)
    return bool(np.linalg.norm(r) * np.sqrt(float(d)) < _HELD_MARGIN)


def _least_motion(g, f_unit):
    """The smallest q (2-norm) with ``g q >= 1`` (and ``f . q = 0``): the most direct way off every ball.

    Least-distance programming by NNLS (Lawson and Hanson, Solving Least Squares Problems, 1974, Ch. 23):
    with ``E = [A^T; h^T]``, ``min |E u - e_last|`` over ``u >= 0`` gives ``x = -r[:-1] / r[-1]``.
    """
    from scipy.optimize import nnls

    a, h = g, np.ones(len(g))
    if f_unit is not None:
        a = np.vstack([a, f_unit, -f_unit])
        h = np.concatenate([h, [0.0, 0.0]])
    e = np.vstack([a.T, h[None, :]])
    target = np.zeros(e.shape[0])
    target[-1] = 1.0
    u, _ = nnls(e, target, maxiter=50 * e.shape[1])
    r = e @ u - target
    if abs(r[-1]) < 1e-12:
        return None
    return -r[:-1] / r[-1]


def unsupported_directions(K5, K5_ref) -> list[np.ndarray]:
    """Directions (5-vectors over y z rx ry rz) where the loaded stiffness ``K5`` is below
    :data:`FREE_STIFFNESS_RATIO` of the reference ``K5_ref`` (both symmetric, ``K5_ref`` definite)."""
    from scipy.linalg import eigh

    w, v = eigh(0.5 * (K5 + K5.T), 0.5 * (K5_ref + K5_ref.T))
    return [v[:, j] / np.linalg.norm(v[:, j]) for j in range(5) if w[j] < FREE_STIFFNESS_RATIO]
