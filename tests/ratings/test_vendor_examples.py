"""lmguide's vendor-way L10 and fs against worked examples printed in vendor catalogues.

Each example gives the load on every carriage (block) of its table, and the catalogue's equivalent
loads, static safety, mean load and nominal life. The test feeds the catalogue's block loads to
lmguide as a duty cycle of one carriage (its load cases travelled in the catalogue's shares of the
distance) and asserts lmguide's vendor-way results equal the printed ones within the printing's
rounding. The carriage geometry (the size-25 test carriage) only feeds the ball-load method, which the
catalogues do not have; its results are not asserted here.
"""

import math

import numpy as np
import pytest
from scipy.optimize import fsolve

from lmguide.case import ExternalLoad
from lmguide.ratings import LoadRatings, duty_from_dict, rating_life_m, single_carriage_life, vendor_loads

from contact.handcontact import ball_coefficient
from ratings.ratingcases import size25


def _duty(phases, fw):
    """Duty of one block: phases (name, radial load [N], lateral load [N], travel [mm]); radial > 0 presses
    the block onto the rail (lmguide: fz < 0)."""
    total = sum(s for *_, s in phases)
    return duty_from_dict({"fw": fw, "load_cases": [
        {"name": n, "fz": f"{-p} N", "fy": f"{pt} N", "share": s / total} for n, p, pt, s in phases]})


# THK General Catalog, A "Technical Descriptions of the Products", Point of Selection, "Example of
# Calculating the Nominal Life (1) - with Horizontal Mount and High-speed Acceleration", pp. A-103 to
# model HSR35LA2SS+2500LP, m1 = 800 kg, m2 = 500 kg, V = 0.5 m/s, t1/t2/t3 = 0.05/2.8/0.15 s, stroke
# 1450 mm (S1 = 12.5 mm accelerating, S2 = 1400 mm uniform, S3 = 37.5 mm decelerating, each way).
# Printed loads on blocks No. 1 to 4 [N] (radial P, lateral Pt) in each phase:
THK1_RADIAL = {"uniform": (2891, 4459, 3479, 1911),
               "left accel": (-275.6, 7625.6, 6645.6, -1255.6), "left decel": (3946.6, 3403.4, 2423.4, 2966.6),
               "right accel": (6057.6, 1292.4, 312.4, 5077.6), "right decel": (1835.4, 5514.6, 4534.6, 855.4)}
THK1_LATERAL = {"uniform": (0, 0, 0, 0),
                "left accel": (-333.3, 333.3, 333.3, -333.3), "left decel": (111.1, -111.1, -111.1, 111.1),
                "right accel": (333.3, -333.3, -333.3, 333.3), "right decel": (-111.1, 111.1, 111.1, -111.1)}
THK1_TRAVEL = (("left accel", 12.5), ("uniform", 1400), ("left decel", 37.5),
               ("right accel", 12.5), ("uniform", 1400), ("right decel", 37.5))
# printed results: combined loads PE of block 2 accelerating leftwards, mean loads Pm, fw = 1.5
THK1_PE_LEFT_ACCEL = (608.9, 7958.9, 6978.9, 1588.9)
THK1_MEAN = (2940.1, 4492.2, 3520.4, 1985.5)
# (C, C0) of the edition and its printed fs and L1..L4 [km]: the English General Catalog (A-103, A-106,
# A-107) and THK's Russian general catalogue of the same example with newer ratings (B1-77 to B1-81)
THK1_EDITIONS = {"english": ((50.2e3, 81.4e3), 10.2, (73700, 20600, 43000, 239000)),
                 "russian": ((65.0e3, 91.7e3), 11.5, (160000, 44800, 93200, 519700))}


@pytest.mark.parametrize("edition", sorted(THK1_EDITIONS))
def test_thk_horizontal_mount_with_acceleration(edition):
    (c, c0), fs_printed, lives = THK1_EDITIONS[edition]
    ratings = LoadRatings(c, c0, 50e3, sources={"dynamic_load_rating": f"catalogue: THK HSR35LA ({edition})"})
    case = size25()
    results = []
    for block in range(4):
        phases = [(f"{name} {k}", THK1_RADIAL[name][block], THK1_LATERAL[name][block], s)
                  for k, (name, s) in enumerate(THK1_TRAVEL)]
        life = single_carriage_life(case, _duty(phases, fw=1.5), ratings)
        results.append(life)
        # PE = |P| + |Pt| is lmguide's vendor load of a force-only case
        assert life.cases[0].vendor.dynamic_n == pytest.approx(THK1_PE_LEFT_ACCEL[block], abs=0.05)
        # Pm = (sum PE^3 S / (2 lS))^(1/3), printed to 0.1 N from loads printed to 0.1 N
        assert life.vendor_equivalent_n == pytest.approx(THK1_MEAN[block], abs=0.15)
        # L = (C / (fw Pm))^3 x 50 km; THK prints three significant figures, after rounding C/(fw Pm) to two
        # decimals (20,674 km printed as 20,600 in the English edition): within 0.5 %
        assert life.vendor_life_m / 1e3 == pytest.approx(lives[block], rel=0.005)
    # fs: the largest load is block 2's leftward acceleration, fs = C0 / PE = 10.2 (11.5), to three digits
    assert round(min(r.vendor_static_safety for r in results), 1) == fs_printed
    assert min(results, key=lambda r: r.vendor_life_m).cases[0].name == "left accel 0"


# THK General Catalog, "Example of Calculating the Nominal Life (2) - with Vertical Mount":
# HSR25CA2SS+1500L, C = 19.9 kN, C0 = 34.4 kN, ascent with m0 + m1 + m2, descent without m0, each over the
# 1000 mm stroke; every block: ascent P = 1355.6 N, Pt = 375.7 N; descent P = 898.3 N, Pt = 245 N;
# printed: PE = 1731.3 / 1143.3 N, fs = 19.9, Pm = 1495.1 N, fw = 1.2, L = 68,200 km. The Russian edition
# (B1-82 to B1-84) rates the model C = 27.6 kN, C0 = 36.4 kN: fs = 21.0, L = 182,000 km.
@pytest.mark.parametrize("c, c0, fs_printed, life_km", [(19.9e3, 34.4e3, 19.9, 68200), (27.6e3, 36.4e3, 21.0, 182000)])
def test_thk_vertical_mount(c, c0, fs_printed, life_km):
    life = single_carriage_life(size25(), _duty([("ascent", 1355.6, 375.7, 1000), ("descent", 898.3, 245, 1000)],
                                                fw=1.2), LoadRatings(c, c0, 50e3))
    assert [lc.vendor.dynamic_n for lc in life.cases] == pytest.approx([1731.3, 1143.3], abs=0.05)
    assert round(life.vendor_static_safety, 1) == fs_printed
    assert life.vendor_equivalent_n == pytest.approx(1495.1, abs=0.1)
    assert life.vendor_life_m / 1e3 == pytest.approx(life_km, rel=0.005)


def test_thk_equivalent_load_of_a_moment_on_one_block():
    # THK General Catalog: with moments on one block, P = mg + K_AR1 mg l1 + K_CR mg l2 with the
    # equivalent factors K = C0 / M0; example SSR20XV1, m = 10 kg at l1 = 200 mm along the rail
    # and l2 = 100 mm across it: P1 = 98 + 0.275 x 98 x 200 + 0.129 x 98 x 100 = 6752 N (the load position
    # No. 1, where every term presses the block radially). lmguide's vendor load with the block's catalogue
    # ratings (B-19: C = 13.4 kN, C0 = 14.4 kN, MA0 = 0.0523 kN m, MC0 = 0.111 kN m for 1 block):
    r = LoadRatings(13.4e3, 14.4e3, 50e3, static_moments_nm=(52.3, 32.6, 111.0))
    mg = 10 * 9.8
    v = vendor_loads(r, ExternalLoad(fz=-mg, my=mg * 0.200, mx=mg * 0.100))
    # K_AR1 = 14.4 / 0.0523 = 275.3 /m and K_CR = 129.7 /m; THK's table rounds them to 0.275 and 0.129 /mm,
    # which gives 6752 N: lmguide's exact ratios are 0.2 % above
    assert v.static_n == pytest.approx(6752, rel=0.003)
    assert v.static_n == pytest.approx(mg + 14.4e3 / 52.3 * mg * 0.2 + 14.4e3 / 111.0 * mg * 0.1, rel=1e-12)
    # with THK's rounded factors as the ratings (M0 = C0 / K) lmguide prints THK's number
    rk = LoadRatings(13.4e3, 14.4e3, 50e3, static_moments_nm=(14.4e3 / 275.0, None, 14.4e3 / 129.0))
    assert round(vendor_loads(rk, ExternalLoad(fz=-mg, my=mg * 0.2, mx=mg * 0.1)).static_n) == 6752
    # no dynamic moment ratings in the catalogue: lmguide takes M = M0 C / C0 and says so, so P = P0
    assert v.dynamic_n == pytest.approx(v.static_n, rel=1e-12) and "0 C / C0" in v.notes[0]


def test_hiwin_service_life_example():
    # HIWIN Linear Guideway Technical Information G99TE20-1808, 1-5-4 "Calculation Example for Service Life",
    # Table 1-6 (p. 9): HGH30CA, C = 38.74 kN, C0 = 52.19 kN, preload Z0, d = 600 mm, c = 400 mm, h = 200 mm,
    # l = 250 mm, W = 15 kN, F = 1 kN, normal load: P1..P4 = -W h / (2d) + F l / (2d) = 2.29 kN on every block,
    # L = (fh ft C / (fw Pc))^3 x 50 km = (1 x 1 x 38.74 / (2 x 2.29))^3 x 50 = 30,258 km (fw = 2.0).
    assert abs(-15e3 * 200 / 1200 + 1e3 * 250 / 1200) == pytest.approx(2.29e3, abs=5)  # the printed load
    life = single_carriage_life(size25(), duty_from_dict({"fw": 2.0, "load_cases": [
        {"name": "all travel", "fz": "-2.29 kN", "share": 1.0}]}), LoadRatings(38.74e3, 52.19e3, 50e3))
    assert life.vendor_equivalent_n == pytest.approx(2290.0)
    assert life.vendor_life_m / 1e3 == pytest.approx(30258, abs=1)


def test_iko_life_calculation_example_ball_and_roller():
    # IKO General Catalog CAT-1579E, p. I-21, "Life calculation example", 10,000 N on each model:
    # ball MHG45 (C = 95,200 N): L = 50 (C/P)^3 ~ 43,000 km; roller MXG45 (C = 124,000 N):
    # L = 50 (C/P)^(10/3) ~ 220,000 km (IKO rates rollers for 50 km too).
    ball = LoadRatings(95.2e3, 114e3, 50e3)
    roller = LoadRatings(124e3, 223e3, 50e3, "roller")
    lb = rating_life_m(ball.dynamic_n, 10e3, ball.basis_m, ball.exponent)
    lr = rating_life_m(roller.dynamic_n, 10e3, roller.basis_m, roller.exponent)
    assert round(lb / 1e6) * 1e3 == 43000  # printed to two significant figures
    assert round(lr / 1e7) * 1e4 == 220000


def _thk1_axis(interference):
    """THK's example (1) as an lmguide axis: two rigid rails 400 mm apart, blocks 600 mm apart along them,
    m1 = 800 kg at (120, 50) mm and 350 mm above the ball screw, m2 = 500 kg at the centre 200 mm above it
    (as 0.1 m cubes), carriages of the axis example's size-25 type (their own mass made negligible)."""
    import tomllib

    from lmguide.case import case_from_dict
    from lmguide.parameters import case_path

    d = tomllib.loads(case_path("axis_machine_table").read_text(encoding="utf-8"))
    d["body"] = {"mass": "1 g", "jx": 1e-9, "jy": 1e-9, "jz": 1e-9}
    d["preload"] = {"interference": interference}
    d["ratings"] = {"dynamic_load_rating": "50.2 kN", "basis": "50 km", "static_load_rating": "81.4 kN"}
    ax = d["axis"]
    ax["rails"] = [{"name": n, "y": y, "z": "27 mm", "length": "2500 mm", "model": "rigid"}
                   for n, y in (("right", "200 mm"), ("left", "-200 mm"))]
    # THK's block numbers: No. 1 far from m1 along the rail and on its side across, then round the table
    ax["carriages"] = [{"name": n, "rail": r, "x": x} for n, r, x in (("No1", "right", "-300 mm"), ("No2", "right", "300 mm"),
                                                                       ("No3", "left", "300 mm"), ("No4", "left", "-300 mm"))]
    ax["table"] = {"boxes": [{"size": ["100 mm"] * 3, "centre": ["120 mm", "50 mm", "350 mm"], "density": "800000 kg/m^3"},
                             {"size": ["100 mm"] * 3, "centre": ["0 mm", "0 mm", "200 mm"], "density": "500000 kg/m^3"}]}
    ax["drive"] = {"position": ["0 mm", "0 mm", "0 mm"], "stiffness": "250 N/um"}
    ax.pop("points", None)
    ax["load_cases"] = [{"name": "uniform", "gravity": [0, 0, -9.8]},
                        {"name": "left accel", "gravity": [0, 0, -9.8], "acceleration": [-10, 0, 0]}]
    return case_from_dict(d)


def test_thk_block_loads_from_lmguides_axis_solution():
    # THK's block loads split the table's forces over the four blocks as a statically determinate
    # rigid table whose blocks carry no moment. lmguide solves the table on every ball (statically
    # indeterminate). With a heavy preload the ball springs are nearly linear and equal, so the split must
    # be THK's, up to what the carriages' own pitching stiffness carries (about 4 N m each here, 15 N of
    # block load); without preload the Hertz springs stiffen with load and shift about 1.5 % of the load
    # between the diagonal pairs.
    from lmguide.assembly import axis_from_case, solve_axis

    radial = {"uniform": THK1_RADIAL["uniform"], "left accel": THK1_RADIAL["left accel"]}
    lateral = {"uniform": THK1_LATERAL["uniform"], "left accel": THK1_LATERAL["left accel"]}
    axis = axis_from_case(_thk1_axis("15 um"))
    for lc in ("uniform", "left accel"):
        st = solve_axis(axis, lc)
        fz = [c.fz_n for c in st.carriages]
        assert sum(fz) == pytest.approx(-(1300 + 4e-3) * 9.8, rel=1e-9)  # table masses and the four 1 g carriages
        assert fz == pytest.approx([-p for p in radial[lc]], abs=20)
        assert [abs(c.fy_n) for c in st.carriages] == pytest.approx([abs(p) for p in lateral[lc]], abs=3)
    soft = solve_axis(axis_from_case(_thk1_axis("0 um")), "uniform")
    fz = np.array([-c.fz_n for c in soft.carriages])
    hand = _thk1_rigid_table_by_hand()
    np.testing.assert_allclose(fz, hand, rtol=1e-3)
    twist = (fz[1] + fz[3] - fz[0] - fz[2]) / 4
    assert twist == pytest.approx((hand[1] + hand[3] - hand[0] - hand[2]) / 4, rel=0.01)  # about 46.5 N; THK's 0


def _thk1_rigid_table_by_hand():
    """Block loads [N] of THK's example 1 without preload: a rigid table on the upper balls, by hand.

    The 1300 kg of the two boxes at (120, 50) mm and (0, 0) (mass centre (73.8, 30.8) mm) on the four
    carriages at x = -+300 mm, y = +-200 mm, each two 45 deg upper rows of 12 balls (pitch 5.2 mm, rows at
    +-7 mm); the lower rows carry nothing without preload. The table sinks by w and tilts by (a, b), a ball
    at (X, Y) by d = w + a X + b Y; its groove centres part to |A|^2 = s^2 + 2 s d sin 45 + d^2
    (s = 0.05 D), its load is C (|A| - s)^(3/2) with C the series Hertz coefficient (handcontact), pushing
    up by (s sin 45 + d) / |A| of it. Force and the two moment balances give (w, a, b). Each carriage's own
    pitching and rolling moment follows from its balls' spread in x and y; the lateral forces, about 0.02 N,
    are left out.
    """
    D = 4.7625e-3
    C, s, sa = ball_coefficient(D, 0.52, 0.53), 0.05 * D, math.sin(math.radians(45.0))
    xc, yc = np.array([-0.3, 0.3, 0.3, -0.3]), np.array([0.2, 0.2, -0.2, -0.2])  # No1 .. No4
    W, x_m, y_m = 1300 * 9.8, 800 * 0.12 / 1300, 800 * 0.05 / 1300
    xb = (np.arange(12) - 5.5) * 5.2e-3
    X = np.concatenate([x + xb for x in xc for _ in (1, 2)])
    Y = np.concatenate([np.full(12, y + dy) for y in yc for dy in (0.007, -0.007)])

    def loads(p):
        d = p[0] + p[1] * X + p[2] * Y
        dist = np.sqrt(s * s + 2 * s * d * sa + d * d)
        return C * np.maximum(dist - s, 0.0) ** 1.5 * (s * sa + d) / dist

    def balance(p):
        f = loads(p)
        return [f.sum() / W - 1, (f * X).sum() / W - x_m, (f * Y).sum() / W - y_m]

    f = loads(fsolve(balance, [5e-6, 0.0, 0.0], xtol=1e-14))
    return f.reshape(4, 24).sum(axis=1)
