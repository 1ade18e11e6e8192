"""Benchmark: the full virtual modal test of yi2007 (the paper's 640 s sweep, 4 corner sensors x 3 axes).

Run with ``python benchmarks/bench_virtual_test.py`` (add ``--quick`` for an 80 s sweep). It pins the
numerical libraries to one thread, then prints, per shaker direction and in total:

- the time to simulate the records and the samples per second (samples of the 12-channel record;
  the modal responses to the sweep, shared by the three directions, are computed with the first),
- the time of the FRF estimation (H1, H2, coherence; whole-record DFT in 1 Hz bands, as
  ``run_virtual_test``) and of the LSCF/LSFD extraction, and how far the identified frequencies are
  from the model's own,
- the same simulation by a baseline in the same process: scipy's ``dlsim`` on the FOH-discretised
  state-space model of the same modes (a per-sample Python loop), timed on a shorter piece of the
  sweep and reported as samples per second, with the speed ratio.
"""

from __future__ import annotations

import os
import sys

for _v in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS", "NUMBA_NUM_THREADS"):
    os.environ.setdefault(_v, "1")

import time  # noqa: E402

import numpy as np  # noqa: E402


def main(quick: bool = False) -> None:
    import scipy.signal as ss

    from lmguide.experiments.modal_testing.ema import extract_modes
    from lmguide.experiments.modal_testing.frf import estimate_frf
    from lmguide.experiments.modal_testing.setup import SweptSine, setup_from_case
    from lmguide.experiments.modal_testing.shape_naming import channel_matrix
    from lmguide.experiments.modal_testing.virtual import (_channels, _linear_modes, _tail_s, simulate_test,
                                                          simulate_tests)
    from lmguide.modal.rigid import rigid_modes
    from lmguide.parameters import get_case

    case = get_case("yi2007")
    modal = rigid_modes(case)
    rate = 40.0 if quick else 5.0
    setup = setup_from_case(case, sweep=SweptSine(1.0, 0.0, 3200.0, rate))
    n = int(round((setup.sweep.duration_s + _tail_s(setup)) * setup.sample_rate_hz))
    print(f"virtual test of yi2007: sweep 0-3200 Hz at {rate:g} Hz/s = {setup.sweep.duration_s:g} s "
          f"+ {_tail_s(setup):g} s of silence, "
          f"{setup.sample_rate_hz:g} Hz sampling, {n} samples x {3 * len(setup.sensors)} channels, one thread")
    total = {"sim": 0.0, "frf": 0.0, "ema": 0.0}
    records = simulate_tests(modal, case.body.mass, setup, ("x", "y", "z"), tail_s=_tail_s(setup))
    for d in ("x", "y", "z"):
        t0 = time.perf_counter()
        rec = next(records)
        t1 = time.perf_counter()
        frf = estimate_frf(rec, f_max_hz=3200.0, resolution_hz=1.0, averaging="frequency")
        t2 = time.perf_counter()
        modes = extract_modes(frf, 10.0, float(frf.freq_hz[-1]), max_order=25)
        t3 = time.perf_counter()
        ref = np.concatenate([[setup.x_mode_freq_hz], modal.freq_hz])
        dev = max(float(np.min(np.abs(f / ref - 1))) for f in modes.freq_hz)
        total["sim"] += t1 - t0
        total["frf"] += t2 - t1
        total["ema"] += t3 - t2
        print(f"  shaker {d}: simulate {t1 - t0:6.2f} s ({rec.n_samples / (t1 - t0):.3g} samples/s), "
              f"FRF {t2 - t1:5.2f} s, LSCF/LSFD {t3 - t2:5.2f} s, modes {np.round(modes.freq_hz, 1).tolist()} "
              f"(largest difference to the model {100 * dev:.4f} %)")
        del rec
    all_s = sum(total.values())
    print(f"  total for x, y, z: {all_s:.2f} s (simulate {total['sim']:.2f} s, FRF {total['frf']:.2f} s, "
          f"LSCF/LSFD {total['ema']:.2f} s); one direction on average {all_s / 3:.2f} s")
    # baseline: scipy dlsim (per-sample loop) on the same modes, FOH, for the z shaker, 2 s of the sweep
    shapes, omega, zeta = _linear_modes(modal, setup, case.body.mass, True)
    m = omega.size
    A = np.zeros((2 * m, 2 * m))
    A[:m, m:] = np.eye(m)
    A[m:, :m] = -np.diag(omega ** 2)
    A[m:, m:] = -np.diag(2 * zeta * omega)
    p = np.asarray(setup.excitation["z"])
    Q = np.concatenate([[0, 0, 1.0], np.cross(p, [0, 0, 1.0])])
    B = np.concatenate([np.zeros(m), shapes.T @ Q])[:, None]
    G = channel_matrix(_channels(setup.sensors), setup.sensors) @ shapes
    Cm = G @ A[m:, :]
    D = G @ B[m:, :]
    nb = int(2.0 * setup.sample_rate_hz)
    t = np.arange(nb) / setup.sample_rate_hz
    sysd = ss.cont2discrete((A, B, Cm, D), 1 / setup.sample_rate_hz, method="foh")
    t0 = time.perf_counter()
    ss.dlsim(sysd, setup.sweep.value(t), t=t)
    tb = time.perf_counter() - t0
    t0 = time.perf_counter()
    simulate_test(modal, case.body.mass, setup, "z")
    tz = time.perf_counter() - t0
    base_rate = nb / tb
    ours = n / tz
    print(f"  baseline scipy dlsim (FOH state space, 12 outputs): {base_rate:.3g} samples/s on {nb} samples; "
          f"lmguide {ours:.3g} samples/s: {ours / base_rate:.1f} x faster; the baseline would need "
          f"{n / base_rate:.1f} s for one direction")


if __name__ == "__main__":
    main(quick="--quick" in sys.argv)
