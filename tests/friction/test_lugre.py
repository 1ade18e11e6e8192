"""LuGre against Canudas de Wit et al. (1995) with their Table I parameters, and against solve_ivp."""

import math

import numpy as np
import pytest

import lmguide.friction as F
from lmguide.friction.lugre import lugre_step
from lmguide.friction.ode import reference_solution

TABLE_I = F.LuGre()  # defaults are Table I


def test_defaults_are_table_i():
    for k, v in F.CANUDAS_1995_TABLE_I.items():
        assert getattr(TABLE_I, k) == v


@pytest.mark.parametrize("v", [1e-4, 5e-4, 1e-3, 3e-3, 1e-2, -2e-3])
def test_steady_state_is_the_stribeck_curve(v):
    # Canudas de Wit 1995, Eq. (5): F_ss = g(v) sgn(v) + sigma2 v
    t_end = 40 * 1.5e-5 / abs(v)   # 40 relaxation lengths g/sigma0
    res = F.simulate(TABLE_I, t_end, t_end / 4000, disp=F.Ramp(v))
    g = 1.0 + 0.5 * math.exp(-(v / 1e-3) ** 2)
    assert res.friction_force_n[-1] == pytest.approx(math.copysign(g, v) + 0.4 * v, rel=1e-9)


def test_presliding_bristle_bounded_by_fs_over_sigma0():
    # Property 1 of Canudas de Wit 1995: |z(0)| <= Fs/sigma0 implies |z(t)| <= Fs/sigma0
    rng = np.random.default_rng(0)
    p = TABLE_I.params()
    s = np.zeros(1)
    out = np.zeros(1)
    zmax = 0.0
    for dx in rng.normal(0, 5e-6, 20000):
        lugre_step(p, s, dx, 1e-3 * rng.uniform(0.01, 10), dx / 1e-3, out)
        s[:] = out
        zmax = max(zmax, abs(s[0]))
    assert zmax <= 1.5 / 1e5 * (1 + 1e-12)
    assert zmax > 0.5 * 1.5 / 1e5


def test_stick_slip_with_a_spring_driven_mass():
    # Canudas de Wit 1995, Sec. V: m = 1 kg pulled through k = 2 N/m at 0.1 m/s shows stick-slip
    car = F.Carriage(1.0, 2.0, 0.0)
    res = F.simulate(TABLE_I, 25.0, 1e-3, carriage=car, drive_disp=F.Ramp(0.1))
    v = res.vel_m_s[res.t_s > 5]
    assert v.max() > 0.15             # slip phases faster than the drive
    assert np.mean(np.abs(v) < 1e-3) > 0.2   # long stick phases
    t = np.linspace(0, 25.0, 2501)
    x, vr, _ = reference_solution(TABLE_I, t, carriage=car, drive_disp=F.Ramp(0.1), method="LSODA",
                                  rtol=1e-10, atol=1e-12)
    xi = np.interp(t, res.t_s, res.disp_m)
    assert np.max(np.abs(xi - x)) < 2e-3 * np.ptp(x)


def test_linearised_presliding_frequency():
    # small motion: m x'' + (sigma1 + sigma2) x' + sigma0 x = 0 -> omega_d = sqrt(s0/m) sqrt(1 - zeta^2)
    model = F.LuGre(bristle_damping_n_s_per_m=5.0, viscous_n_s_per_m=0.0)
    res = F.simulate(model, 0.2, 2e-6, carriage=F.Carriage(1.0), force=F.Sine(0.0, 1.0), v0_m_s=1e-5)
    x = res.disp_m - np.mean(res.disp_m)
    up = np.nonzero((x[:-1] < 0) & (x[1:] >= 0))[0]
    tz = res.t_s[up] - x[up] * (res.t_s[up + 1] - res.t_s[up]) / (x[up + 1] - x[up])
    wd = 2 * math.pi / np.mean(np.diff(tz))
    zeta = 5.0 / (2 * math.sqrt(1e5))
    assert wd == pytest.approx(math.sqrt(1e5) * math.sqrt(1 - zeta ** 2), rel=2e-3)


def test_against_solve_ivp_and_second_order_convergence():
    car = F.Carriage(1.0)
    drive = F.Sine(1.2, 2.0)
    ref_t = np.linspace(0, 1.0, 1001)
    x, _, _ = reference_solution(TABLE_I, ref_t, carriage=car, force=drive, method="Radau", rtol=1e-11, atol=1e-15)
    errs = []
    for dt in (2e-4, 1e-4, 5e-5):
        r = F.simulate(TABLE_I, 1.0, dt, carriage=car, force=drive)
        errs.append(np.max(np.abs(np.interp(ref_t, r.t_s, r.disp_m) - x)))
    assert errs[-1] < 1e-6 * np.ptp(x)
    rates = np.log2(np.array(errs[:-1]) / np.array(errs[1:]))
    assert np.all(rates > 1.7)
