"""Rating life, hours, duty-cycle mean load and the reliability factor, against the catalogues' own formulas."""

import math

import pytest

from lmguide.case import ExternalLoad
from lmguide.errors import InputError
from lmguide.ratings import (A1_TABLE, A1_TABLES, LoadRatings, Motion, life_hours, mean_load, rating_life_m,
                             reliability_factor, vendor_loads)


def test_schneeberger_life_formula_with_probability_factor():
    # Schneeberger MINIRAIL catalogue, Sec. 17.2.1 (haberkorn.cz/.../se-linearni_vedeni_schneberger_minirail,
    # p. 86): L = a (C_eff / P)^3 10^5 m; a = 0.62 for 95 %, 0.21 for 99 %.
    # Hand: C = 2.0 kN, P = 0.5 kN -> (4)^3 * 100 km = 6400 km; at 95 %: 3968 km; at 99 %: 1344 km.
    assert rating_life_m(2000.0, 500.0, 100e3) == pytest.approx(6400e3)
    assert rating_life_m(2000.0, 500.0, 100e3, a1=reliability_factor(0.95)) == pytest.approx(3968e3)
    assert rating_life_m(2000.0, 500.0, 100e3, a1=reliability_factor(0.99)) == pytest.approx(1344e3)


def test_a1_table_is_the_catalogues():
    # the same six values the Schneeberger catalogue prints (Sec. 17.2.1)
    assert A1_TABLE == {0.90: 1.0, 0.95: 0.62, 0.96: 0.53, 0.97: 0.44, 0.98: 0.33, 0.99: 0.21}
    # and they are the two-parameter Weibull of slope 3/2 (ISO 281:1990's basis) to two digits:
    # a1 = (ln(1/S) / ln(1/0.9))^(2/3)
    for s, a1 in A1_TABLE.items():
        assert a1 == pytest.approx((math.log(1 / s) / math.log(1 / 0.9)) ** (2 / 3), abs=0.005)



def test_three_parameter_a1_table_is_iso_281_2007s():
    # ISO 281:2007 Table 1 (0.64, 0.55, 0.47, 0.37, 0.25) is the three-parameter Weibull of ISO/TR 1281-2
    # with a failure-free life of 0.05 L10: a1 = 0.95 (ln(1/S) / ln(1/0.9))^(2/3) + 0.05, to two digits
    table = A1_TABLES["three-parameter"]
    assert sorted(table) == sorted(A1_TABLE)
    for s, a1 in table.items():
        assert a1 == pytest.approx(0.95 * (math.log(1 / s) / math.log(1 / 0.9)) ** (2 / 3) + 0.05, abs=0.005)
    assert reliability_factor(0.95, table="three-parameter") == 0.64
    with pytest.raises(InputError, match=r"a1_table.*two-parameter"):
        reliability_factor(0.95, table="iso")
    with pytest.raises(InputError, match=r"reliability.*95 %"):
        reliability_factor(0.93)


def test_hours_from_stroke_and_cycles_as_schneeberger():
    # Sec. 17.2.2: L_h = L / (2 s n 60); hand: 6400 km, s = 0.25 m, n = 20 /min -> 6400e3 / 600 = 10667 h
    assert life_hours(6400e3, Motion(stroke_m=0.25, cycles_per_minute=20)) == pytest.approx(6400e3 / 600)
    # or from the mean speed: L_h = L / (60 v_m), v_m in m/min: 0.5 m/s = 30 m/min -> 6400e3 / 1800 h
    assert life_hours(6400e3, Motion(speed_m_per_s=0.5)) == pytest.approx(6400e3 / 1800)
    assert life_hours(None, Motion(speed_m_per_s=0.5)) is None
    assert life_hours(6400e3, None) is None


def test_load_factor_divides_c():
    # THK: L = (fH fT fC / fW * C / Pc)^3 * 50 km; with fw = 1.5 the life falls by 1.5^3 = 3.375
    assert rating_life_m(20e3, 5e3, 50e3, fw=1.5) == pytest.approx(64 * 50e3 / 3.375)
    with pytest.raises(InputError, match="fw"):
        rating_life_m(20e3, 5e3, 50e3, fw=0.8)


def test_zero_load_is_unlimited_not_inf():
    assert rating_life_m(20e3, 0.0, 50e3) is None


def test_duty_cycle_cube_mean_by_hand():
    # Rexroth / catalogues: P_m = (sum q_i P_i^3)^(1/3); hand: 2 kN for 60 %, 1 kN for 40 % -> (4.8 + 0.4)^(1/3) kN
    assert mean_load([2000.0, 1000.0], [0.6, 0.4]) == pytest.approx(1000.0 * 5.2 ** (1 / 3))
    # Miner: the mean load gives the life whose inverse is the share-weighted sum of the inverse lives
    c, lb = 20e3, 50e3
    miner = 1 / (0.6 / rating_life_m(c, 2000.0, lb) + 0.4 / rating_life_m(c, 1000.0, lb))
    assert rating_life_m(c, mean_load([2000.0, 1000.0], [0.6, 0.4]), lb) == pytest.approx(miner)


@pytest.mark.parametrize("shares", [[0.6, 0.5], [0.3, 0.3], [1.2, -0.2]])
def test_shares_must_add_to_one(shares):
    with pytest.raises(InputError, match="shares"):
        mean_load([1.0, 2.0], shares)


def test_static_safety_worked_example_tea():
    # Technische Antriebselemente, "Linear Guide Sizing" (technische-antriebselemente.de/en/tools/
    # linear-guide-sizing): C0 = 28.6 kN, F = 8 kN, load factor 1.5 -> S0 = 28.6 / (8 * 1.5) = 2.38
    r = LoadRatings(dynamic_n=20e3, static_n=28.6e3)
    fs = vendor_loads(r, ExternalLoad(fz=-8e3 * 1.5)).static_safety
    assert round(fs, 2) == 2.38


def test_vendor_combined_load_by_hand():
    # P = |Fy| + |Fz| + C |Mx|/MC + C |My|/MA + C |Mz|/MB and P0 likewise with C0 and the static ratings
    r = LoadRatings(30e3, 40e3, static_moments_nm=(400.0, 410.0, 500.0), dynamic_moments_nm=(300.0, 310.0, 380.0))
    v = vendor_loads(r, ExternalLoad(fy=100.0, fz=-1000.0, mx=5.0, my=-6.0, mz=7.0))
    assert v.dynamic_n == pytest.approx(1100 + 30e3 * (5 / 380 + 6 / 300 + 7 / 310))
    assert v.static_n == pytest.approx(1100 + 40e3 * (5 / 500 + 6 / 400 + 7 / 410))
    assert v.static_safety == pytest.approx(40e3 / v.static_n)
    assert v.notes == ()


def test_vendor_derives_a_missing_dynamic_moment_rating_and_says_so():
    r = LoadRatings(30e3, 40e3, static_moments_nm=(400.0, None, None))
    v = vendor_loads(r, ExternalLoad(my=10.0))
    assert v.dynamic_n == pytest.approx(30e3 * 10 / (400 * 30 / 40))
    assert v.derived[0].formula == "MA0 C / C0" and "MA0 C / C0" in v.notes[0]
    with pytest.raises(InputError, match="static_rolling_moment"):
        vendor_loads(r, ExternalLoad(mx=1.0))


def test_motion_needs_stroke_and_cycles_together():
    with pytest.raises(InputError, match="together"):
        Motion(stroke_m=0.2)
    with pytest.raises(InputError, match="not both"):
        Motion(stroke_m=0.2, cycles_per_minute=3, speed_m_per_s=1.0)
