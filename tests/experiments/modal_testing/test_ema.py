import numpy as np
import pytest

from lmguide.errors import InputError
from lmguide.experiments.modal_testing.ema import extract_modes
from lmguide.experiments.modal_testing.frf import estimate_frf


@pytest.fixture(scope="module")
def frf(three_dof_records):
    return estimate_frf(three_dof_records, f_max_hz=400, resolution_hz=0.25, overlap=0.0)


def test_lscf_recovers_frequencies_within_0p1_pct_and_damping_within_5_pct(three_dof, frf):
    modes = extract_modes(frf, 5, 400, max_order=30)
    assert len(modes.freq_hz) == 3
    assert np.all(np.abs(modes.freq_hz / three_dof.freq_hz - 1) < 1e-3)
    assert np.all(np.abs(modes.damping_ratio / three_dof.zeta - 1) < 0.05)


def test_lsfd_shapes_match_the_eigenvectors(three_dof, frf):
    modes = extract_modes(frf, 5, 400, max_order=30)
    phi = modes.real_shapes()
    for k in range(3):
        v = three_dof.shapes[:, k]
        mac = (phi[:, k] @ v) ** 2 / ((phi[:, k] @ phi[:, k]) * (v @ v))
        assert mac > 0.999


def test_stabilization_has_every_order_and_marks_stable_poles(frf):
    modes = extract_modes(frf, 5, 400, max_order=20)
    st = modes.stabilization
    assert set(np.unique(st.order)) <= set(range(2, 41, 2))
    assert np.any(st.status == 2)
    assert np.all(modes.n_stable >= 6)


def test_band_outside_the_frfs_is_refused(frf):
    with pytest.raises(InputError, match="band 5..900 Hz"):
        extract_modes(frf, 5, 900)


def test_an_uneven_frequency_axis_built_in_python_is_refused(frf):
    # LSCF models equally spaced lines; the file readers check their axes, and so does extract_modes for an FRF
    # built from arrays: here one line dropped from the middle
    from lmguide.errors import DataError
    from lmguide.experiments.modal_testing.frf import make_frf

    keep = np.ones(frf.freq_hz.size, dtype=bool)
    keep[frf.freq_hz.size // 2] = False
    uneven = make_frf(frf.freq_hz[keep], frf.h1[:, keep], frf.channels, frf.form, source="hand-made arrays")
    with pytest.raises(DataError, match="hand-made arrays: frequency axis is not equally spaced.*missing or repeated"):
        extract_modes(uneven, 5, 400, max_order=30)
