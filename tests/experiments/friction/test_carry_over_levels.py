"""The carry-over test tells records apart by what they measure (force amplitude, frequency), not by name."""

import dataclasses

import numpy as np
import pytest

from lmguide.errors import InputError
from lmguide.experiments.friction.carry_over import carry_over, measured_breakaway, record_frequency_hz
from lmguide.experiments.friction.records import Record
from lmguide.parameters.friction_synthetic import load_records


def test_frequency_from_the_force_crossings_of_a_noisy_sine():
    rng = np.random.default_rng(1)
    t = np.linspace(0.0, 7.3, 4001)
    f = 0.8 * np.sin(2 * np.pi * 0.37 * t + 0.4) + 0.02 * rng.normal(size=t.size)
    rec = Record(t, f, np.zeros_like(t), "anything")
    assert record_frequency_hz(rec) == pytest.approx(0.37, rel=2e-3)
    with pytest.raises(InputError, match="less than one cycle"):
        record_frequency_hz(Record(t[:300], f[:300], np.zeros(300), "short"))


def test_renamed_records_give_the_same_comparison():
    recs = load_records(freq_hz=0.5)
    renamed = [dataclasses.replace(r, label=f"run{i:02d}") for i, r in enumerate(recs[::-1])]
    a = carry_over(recs, 0.5, breakaway_force_n=4.2)
    b = carry_over(renamed, 0.5, breakaway_force_n=4.2)
    by_amp = lambda co, k: dict(zip(np.round(co.force_amplitudes_n, 3), co.rel_residual[k]))  # noqa: E731
    for k in a.fits:
        assert by_amp(a, k) == pytest.approx(by_amp(b, k), rel=1e-9)
    assert b.fit_level_n == pytest.approx(0.5, rel=0.02)


def test_break_away_is_measured_between_the_last_held_and_the_first_slid_level():
    est, held, slid = measured_breakaway(load_records(freq_hz=0.5))
    # the synthetic contact is built to break away near 4.2 N (its README); its records are 4 and 4.5 N
    assert held == pytest.approx(4.0, rel=1e-2) and slid == pytest.approx(4.5, rel=1e-2)
    assert held < est < slid


def test_no_slid_record_and_a_missing_level_are_refused_by_name():
    pre = [r for r in load_records(freq_hz=0.5) if "4.5N" not in r.label]
    with pytest.raises(InputError, match="--breakaway"):
        carry_over(pre)
    with pytest.raises(InputError, match="--fit-level") as exc:
        carry_over(pre, 0.7, breakaway_force_n=4.2)
    assert "0.2" in str(exc.value) and "4 N" in str(exc.value)
