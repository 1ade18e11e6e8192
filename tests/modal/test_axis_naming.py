"""An axis's table modes are named together, each name once.

References: a made-up table (mass and stiffness matrices built from chosen mode shapes) and a brute
force over every pairing of its modes with the names, not lmguide's own naming.
"""

import itertools
import sys
from pathlib import Path
from types import SimpleNamespace

import numpy as np
import pytest
from scipy.spatial.transform import Rotation

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "assembly"))
sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from axis_cases import axis_dict, load  # noqa: E402

from lmguide.assembly import axis_from_case, solve_axis  # noqa: E402
from lmguide.modal.axis import (AXIS_MODE_DIRECTIONS, AXIS_MODE_NAMES, PARTIAL_SET_MIN_RATIO,  # noqa: E402
                                axis_modes, name_axis_mode, name_axis_modes)
from lmguide.modal.naming import unique_names  # noqa: E402

Y, RX, RZ = 1, 3, 5


def _made_up_table():
    """A table whose mass-normalised modes have chosen kinetic-energy shares.

    With ``M = diag(m, m, m, Jx, Jy, Jz)`` and an orthogonal ``U``, ``K = M^1/2 U diag(w^2) U^T M^1/2``
    has the modes ``v = M^-1/2 U`` and frequencies ``w``, and mode j's share in coordinate i is
    ``U[i, j]^2``. The y, rx, rz block of ``U`` is a rotation (Euler angles 10, 40, 50 deg about
    x, y, z) that gives the two lowest modes, at 100 and 200 Hz, a y + rx share above their rz share
    and more rx than y: the largest-share rule calls both "rolling". x, z and ry are pure modes.
    """
    mass = np.array([50.0, 50.0, 50.0, 2.0, 3.0, 4.0])
    U = np.zeros((6, 6))
    block = Rotation.from_euler("xyz", [10, 40, 50], degrees=True).as_matrix()
    U[np.ix_([Y, RX, RZ], [0, 1, 2])] = block
    U[:, 3:] = np.eye(6)[:, [0, 2, 4]]  # x, z, ry
    w = 2 * np.pi * np.array([100.0, 200.0, 300.0, 400.0, 500.0, 600.0])
    S = np.diag(np.sqrt(mass))
    K = S @ U @ np.diag(w**2) @ U.T @ S
    M = np.diag(mass)
    axis = SimpleNamespace(mass_matrix=M, carriages=(None,), rails=(SimpleNamespace(model="rigid"),),
                           drive=object())
    statics = SimpleNamespace(rails=None, stiffness_matrix=K, normal_stiffness_matrix=K, active=np.arange(6),
                              balls=SimpleNamespace(in_contact=np.ones(4, bool), row=np.zeros(4)), load_case="made up")
    return axis, statics, U**2


def _best_pairing(shares):
    """The names, mode by mode, of the pairing with the largest sum of shares, by trying every one."""
    cols = [AXIS_MODE_DIRECTIONS[n] for n in AXIS_MODE_NAMES]
    best = max(itertools.permutations(range(len(cols))),
               key=lambda p: sum(shares[i, cols[j]] for i, j in enumerate(p)))
    return tuple(AXIS_MODE_NAMES[j] for j in best)


def test_two_lowest_modes_that_the_largest_share_calls_rolling_get_one_name_each():
    axis, statics, P = _made_up_table()
    res = axis_modes(axis, statics)
    np.testing.assert_allclose(res.freq_hz, [100, 200, 300, 400, 500, 600], rtol=1e-9)
    # the premise: one mode at a time, both lowest modes are "rolling"
    assert [name_axis_mode(res.shapes[:, i], axis.mass_matrix).name for i in (0, 1)] == ["rolling", "rolling"]
    assert sorted(res.mode_names) == sorted(AXIS_MODE_NAMES)
    shares = np.array([n.energy_fractions for n in res.names])
    np.testing.assert_allclose(shares, P.T, atol=1e-9)  # the shares the table was built with
    assert res.mode_names == _best_pairing(P.T)
    assert res.mode_names[:3] == ("rolling", "lateral", "yawing")
    for n in res.names:
        assert n.purity == pytest.approx(n.energy_fractions[AXIS_MODE_DIRECTIONS[n.name]])


def test_the_axis_modes_of_a_real_table_are_the_best_pairing_and_use_each_name_once():
    # 2 x 2 carriages with the table's mass centre above and beside the carriages: y, rx and rz couple
    d = axis_dict(table_centre=("40 mm", "60 mm", "120 mm"),
                  drive={"position": ["0 mm", "0 mm", "0 mm"], "stiffness": "100 N/um"})
    axis = axis_from_case(load(d))
    res = axis_modes(axis, solve_axis(axis))
    shares = np.array([n.energy_fractions for n in res.names])
    assert res.mode_names == _best_pairing(shares)
    assert len(set(res.mode_names)) == 6


def test_without_a_drive_translation_is_not_used():
    axis = axis_from_case(load(axis_dict(table_centre=("40 mm", "60 mm", "120 mm"))))
    res = axis_modes(axis, solve_axis(axis))
    assert sorted(res.mode_names) == sorted(n for n in AXIS_MODE_NAMES if n != "translation")


def test_unique_names_is_the_best_assignment_and_numbers_the_modes_left_over():
    rng = np.random.default_rng(7)
    names = ("a", "b", "c")
    for _ in range(20):
        S = rng.uniform(size=(3, 3))
        best = max(itertools.permutations(range(3)), key=lambda p: sum(S[i, j] for i, j in enumerate(p)))
        assert unique_names(S, names) == tuple(names[j] for j in best)
    # five modes, three names: the two left over are named after their largest share and numbered
    S = np.array([[0.9, 0.1, 0.0], [0.8, 0.2, 0.0], [0.1, 0.9, 0.0], [0.0, 0.1, 0.9], [0.7, 0.3, 0.0]])
    assert unique_names(S, names) == ("a", "a_2", "b", "c", "a_3")


def test_name_axis_modes_weights_a_mode_by_its_rigid_share_and_numbers_a_second():
    # two modes of the same shape, outside a full set: the more rigid one is "bouncing", the other is
    # numbered rather than given a name of a direction it does not move in
    shape = np.array([0.0, 0.0, 1.0, 0.0, 0.0, 0.1])
    M = np.diag([10.0, 10.0, 10.0, 1.0, 1.0, 1.0])
    got = name_axis_modes(np.column_stack([shape, shape]), M, weights=[0.6, 0.9], min_ratio=PARTIAL_SET_MIN_RATIO)
    assert [n.name for n in got] == ["bouncing_2", "bouncing"]
    # a full set (min_ratio 0) pairs every mode: the other gets the free name of its larger share
    got = name_axis_modes(np.column_stack([shape, shape]), M, weights=[0.6, 0.9])
    assert [n.name for n in got] == ["yawing", "bouncing"]


def test_unique_names_pairs_a_mode_only_with_a_large_enough_share():
    S = np.array([[0.8, 0.2], [0.7, 0.05]])
    assert unique_names(S, ("a", "b")) == ("b", "a")  # the largest sum, 0.9
    assert unique_names(S, ("a", "b"), min_ratio=0.5) == ("a", "a_2")  # 0.2 < 0.4: no "b" for the first
