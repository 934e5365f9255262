"""Trim against the published Stevens & Lewis trim data (Sec. 3.6), the approach trims and
the level trim with stuck surfaces against the landing spec's table (section 4)."""
import math

import numpy as np
import pytest

from neuroadapt.plants.f16 import data as d
from neuroadapt.plants.f16 import model as m
from neuroadapt.plants.f16 import trim as tr

FT = d.FT
V502 = 502 * FT


def _p(xcg):
    return m.F16Params(xcg=xcg, ground_effect=False)


# S&L: VT = 502 ft/s, h = 0, level: (xcg, throttle, elevator deg, alpha rad)
LEVEL_ROWS = [(0.35, 0.1385, -0.7588, 0.03691),
              (0.30, 0.1485, -1.931, 0.03936),
              (0.38, 0.1325, -0.0559, 0.03544)]


def _digits(published: str) -> float:
    """Half a unit of the last printed digit."""
    dec = len(published.split(".")[1]) if "." in published else 0
    return 0.5 * 10.0 ** (-dec)


@pytest.mark.parametrize("xcg,thtl,el_deg,alpha", LEVEL_ROWS)
def test_level_trim_matches_published_rows(xcg, thtl, el_deg, alpha):
    r = tr.trim_level(V502, 0.0, _p(xcg))
    assert r.residual_norm < 1e-8
    assert r.controls[0] == pytest.approx(thtl, abs=_digits(repr(thtl)))
    assert math.degrees(r.controls[1]) == pytest.approx(el_deg, abs=_digits(repr(el_deg)))
    assert r.state[1] == pytest.approx(alpha, abs=_digits(repr(alpha)))
    assert r.state[4] == pytest.approx(r.state[1], abs=1e-12)   # theta = alpha (gamma 0)
    assert abs(r.state[2]) < 1e-9 and abs(r.controls[4]) < 1e-9 and abs(r.controls[5]) < 1e-9
    np.testing.assert_allclose(r.controls[1], r.controls[2])     # symmetric split


def test_coordinated_turn_matches_published_row():
    # S&L: 502 ft/s, h = 0, psi_dot = 0.3 rad/s, xcg = 0.3
    r = tr.trim(V502, 0.0, _p(0.30), turn_rate=0.3)
    s, c = r.state, r.controls
    assert r.residual_norm < 1e-8
    assert s[1] == pytest.approx(0.2485, abs=5e-5)
    assert s[3] == pytest.approx(1.367, abs=5e-4)
    assert s[4] == pytest.approx(0.05185, abs=5e-6)
    assert s[6] == pytest.approx(-0.0155, abs=5e-5)
    assert s[7] == pytest.approx(0.2934, abs=5e-5)
    assert s[8] == pytest.approx(0.06071, abs=5e-6)
    assert c[0] == pytest.approx(0.8499, abs=5e-5)
    assert math.degrees(c[1]) == pytest.approx(-6.256, abs=5e-4)
    # lateral trim (tiny): aileron 0.0935 vs 0.09891 deg, rudder -0.4211 vs -0.4218 deg
    assert math.degrees(c[4]) == pytest.approx(0.09891, abs=0.01)
    assert math.degrees(c[5]) == pytest.approx(-0.4218, abs=0.002)


def test_pullup_matches_published_row():
    # S&L: 502 ft/s, h = 0, pull-up q = 0.3 rad/s, xcg = 0.3 (throttle above 1: no envelope check)
    r = tr.trim(V502, 0.0, _p(0.30), pullup_rate=0.3, check_envelope=False)
    assert r.residual_norm < 1e-8
    assert r.state[1] == pytest.approx(0.3006, abs=5e-5)
    assert r.controls[0] == pytest.approx(1.023, abs=5e-4)
    assert math.degrees(r.controls[1]) == pytest.approx(-7.082, abs=5e-4)
    assert math.degrees(r.controls[5]) == pytest.approx(0.01655, rel=2e-3)
    with pytest.raises(ValueError, match="throttle"):
        tr.trim(V502, 0.0, _p(0.30), pullup_rate=0.3)


def test_approach_trims():
    p = m.F16Params()
    level = tr.trim_level(83.0, 600.0, p)
    turn = tr.trim_turn(83.0, 600.0, math.radians(40), p)
    glide3 = tr.trim_descent(83.0, 600.0, math.radians(-3), p)
    glide6 = tr.trim_descent(83.0, 600.0, math.radians(-6), p)
    for r in (level, turn, glide3, glide6):
        assert r.residual_norm < 1e-8
        assert np.max(np.abs(r.xdot[[0, 1, 2, 3, 4, 6, 7, 8, 12]])) < 1e-8
    assert turn.state[3] == pytest.approx(math.radians(40), abs=1e-9)
    # S&L coordination (beta ~ 0): tan(phi) ~ psi_dot V cos... / (g cos(alpha))
    assert turn.turn_rate == pytest.approx(
        d.G_MPS2 * math.tan(math.radians(40)) * math.cos(turn.state[1]) / 83.0, rel=0.02)
    for r, g in ((glide3, -3), (glide6, -6)):
        assert r.xdot[11] == pytest.approx(83.0 * math.sin(math.radians(g)), rel=1e-9)
    assert glide6.controls[0] < glide3.controls[0] < level.controls[0]


def test_out_of_envelope_raises():
    with pytest.raises(ValueError, match="out of envelope|did not converge"):
        tr.trim_level(35.0, 600.0, m.F16Params())
    with pytest.raises(ValueError, match="bank"):
        tr.trim(83.0, 600.0, m.F16Params(), turn_rate=0.1, bank=0.3)


# (allocation freedoms of the landing: SSRC pairs, MSRC every surface; surfaces 0..4 =
# el_l, el_r, ail_l, ail_r, rdr)
SSRC = [[(0, 1.0), (1, 1.0)], [(2, -1.0), (3, 1.0)], [(4, 1.0)]]
MSRC = [[(i, 1.0)] for i in range(5)]
R = math.radians


def _fixed(k, stuck, groups, min_norm=False):
    p = m.F16Params(diff_elevator_roll_fraction=k)
    r = tr.trim_fixed_surfaces(83.0, 600.0, p, stuck, groups, min_norm=min_norm)
    return r, {i: math.degrees(r.controls[1 + i]) for i in r.free}


def test_fixed_surface_trim_matches_spec_table():
    """docs/landing-spec.md section 4 table (two decimals)."""
    r, free = _fixed(0.17, {0: R(-8.0), 2: R(8.0)}, SSRC)
    assert r.feasible and r.free == (1, 3, 4)
    assert free[1] == pytest.approx(5.22, abs=0.01)       # el_r
    assert free[3] == pytest.approx(1.37, abs=0.01)       # ail_r
    assert free[4] == pytest.approx(0.62, abs=0.01)       # rdr
    assert math.degrees(r.beta) == pytest.approx(-0.08, abs=0.01)
    r, free = _fixed(0.36, {0: R(-8.0), 2: R(8.0)}, SSRC)
    assert free[3] == pytest.approx(-6.03, abs=0.01) and free[4] == pytest.approx(1.32, abs=0.01)
    r, free = _fixed(0.36, {2: R(8.0), 3: R(-10.0)}, MSRC, min_norm=True)
    assert r.feasible
    assert free[0] == pytest.approx(-9.87, abs=0.01) and free[1] == pytest.approx(7.09, abs=0.01)
    assert free[4] == pytest.approx(1.69, abs=0.01)
    r, free = _fixed(0.36, {2: R(8.0), 3: R(-10.0)}, SSRC)
    assert not r.feasible and r.residual < 1e-4           # a trim, but the rudder is at 35 deg
    assert free[4] > 25.0 and not r.within_limits


def test_fixed_surface_trim_keeps_the_stuck_surfaces_and_the_pairs():
    """The stuck surfaces stay where they are; SSRC moves a healthy pair member with the
    pair's sign; without failures it is the symmetric level trim."""
    p = m.F16Params(diff_elevator_roll_fraction=0.36)
    r = tr.trim_fixed_surfaces(83.0, 600.0, p, {0: R(-8.0), 2: R(8.0)}, SSRC)
    assert r.residual < 1e-6
    assert r.controls[1] == R(-8.0) and r.controls[3] == R(8.0)
    r = tr.trim_fixed_surfaces(83.0, 600.0, p, {}, SSRC)
    level = tr.trim_level(83.0, 600.0, p)
    assert r.controls[1] == pytest.approx(level.controls[1], abs=1e-6)
    assert r.controls[1] == r.controls[2] and r.controls[3] == -r.controls[4]
    assert r.phi == 0.0 and r.free == (0, 1, 2, 3, 4)          # three freedoms: wings level
