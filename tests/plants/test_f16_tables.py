"""F-16 tables: node values, linear interpolation, book extrapolation, engine tables.

Published values: Stevens & Lewis, Aircraft Control and Simulation, 2nd ed.,
Appendix A (DATA statements of CX, CZ, CM, CL, CN, DLDA, DLDR, DNDA, DNDR,
DAMP, THRUST).
"""
import itertools
import math

import numpy as np
import pytest

from neuroadapt.plants.f16 import data as d
from neuroadapt.plants.f16 import model as m

ALPHA = d.ALPHA_DEG
TWO_D = {  # name -> (table, second breakpoints)
    "CX": (d.CX, d.EL_DEG), "CM": (d.CM, d.EL_DEG),
    "CL": (d.CL, d.BETA_ABS_DEG), "CN": (d.CN, d.BETA_ABS_DEG),
    "DLDA": (d.DLDA, d.BETA_DEG), "DLDR": (d.DLDR, d.BETA_DEG),
    "DNDA": (d.DNDA, d.BETA_DEG), "DNDR": (d.DNDR, d.BETA_DEG),
}


def test_shapes_and_spot_values_from_the_book():
    assert d.CX.shape == (12, 5) and d.CM.shape == (12, 5)
    assert d.CL.shape == d.CN.shape == d.DLDA.shape == (12, 7)
    assert d.DAMP.shape == (12, 9) and d.CZ0.shape == (12,)
    assert d.THRUST_IDLE_LBF.shape == d.THRUST_MIL_LBF.shape == d.THRUST_MAX_LBF.shape == (6, 6)
    # first/last entries of each DATA statement as printed
    assert (d.CX[0, 0], d.CX[-1, -1]) == (-.099, .040)
    assert (d.CM[0, 0], d.CM[-1, -1]) == (.205, -.005)
    assert (d.CZ0[0], d.CZ0[-1]) == (.770, -2.229)
    assert (d.CL[0, 1], d.CL[-1, -1]) == (-.001, -.076)
    assert (d.CN[0, 1], d.CN[-1, -1]) == (.018, -.001)
    assert (d.DLDA[0, 0], d.DLDA[-1, -1]) == (-.041, -.008)
    assert (d.DLDR[0, 0], d.DLDR[-1, -1]) == (.005, .000)
    assert (d.DNDA[0, 0], d.DNDA[-1, -1]) == (.001, .001)
    assert (d.DNDR[0, 0], d.DNDR[-1, -1]) == (-.018, -.010)
    assert (d.DAMP[0, 0], d.DAMP[-1, 8]) == (-.267, .150)
    assert d.DAMP[3, 3] == -31.4 and d.DAMP[4, 6] == -6.11     # CZq, Cmq at 5, 10 deg
    # thrust: A(ALT, MACH); sea level static idle/mil/max
    assert d.THRUST_IDLE_LBF[0, 0] == 1060. and d.THRUST_MIL_LBF[0, 0] == 12680.
    assert d.THRUST_MAX_LBF[0, 0] == 20000. and d.THRUST_MAX_LBF[5, 5] == 5057.
    assert d.THRUST_MIL_LBF[1, 0] == 9150. and d.THRUST_MIL_LBF[0, 1] == 12680.
    assert d.THRUST_IDLE_LBF[5, 0] == 1860. and d.THRUST_IDLE_LBF[0, 5] == -3600.


@pytest.mark.parametrize("name", sorted(TWO_D))
def test_nodes_reproduced_exactly(name):
    table, second = TWO_D[name]
    for (i, a), (j, b) in itertools.product(enumerate(ALPHA), enumerate(second)):
        assert m.lookup(name, a, b) == table[i, j], (name, a, b)


def test_one_d_nodes_exact():
    for i, a in enumerate(ALPHA):
        assert m.lookup("CZ0", a) == d.CZ0[i]
        for k in range(9):
            assert m.lookup("DAMP", a, k) == d.DAMP[i, k]


@pytest.mark.parametrize("name", sorted(TWO_D))
def test_bilinear_between_nodes(name):
    table, second = TWO_D[name]
    rng = np.random.default_rng(3)
    for _ in range(50):
        i = rng.integers(0, 11)
        j = rng.integers(0, len(second) - 1)
        fa, fb = rng.random(2)
        a = ALPHA[i] + fa * (ALPHA[i + 1] - ALPHA[i])
        b = second[j] + fb * (second[j + 1] - second[j])
        expect = ((1 - fa) * (1 - fb) * table[i, j] + fa * (1 - fb) * table[i + 1, j]
                  + (1 - fa) * fb * table[i, j + 1] + fa * fb * table[i + 1, j + 1])
        assert m.lookup(name, a, b) == pytest.approx(expect, abs=1e-14)


def test_odd_in_beta_and_book_extrapolation():
    assert m.lookup("CL", 12.0, -7.0) == -m.lookup("CL", 12.0, 7.0)
    assert m.lookup("CN", 33.0, -22.0) == -m.lookup("CN", 33.0, 22.0)
    # S&L index clamp: outside -10..45 the end interval is extended linearly
    lo = d.CZ0[0] + (-12.0 + 10.0) / 5.0 * (d.CZ0[1] - d.CZ0[0])
    assert m.lookup("CZ0", -12.0) == pytest.approx(lo, abs=1e-14)
    hi = d.CZ0[10] + (47.0 - 40.0) / 5.0 * (d.CZ0[11] - d.CZ0[10])
    assert m.lookup("CZ0", 47.0) == pytest.approx(hi, abs=1e-14)
    # elevator beyond +-24 deg: extrapolated from the end interval (book)
    e = d.CX[2, 4] + (25.0 - 24.0) / 12.0 * (d.CX[2, 4] - d.CX[2, 3])
    assert m.lookup("CX", 0.0, 25.0) == pytest.approx(e, abs=1e-14)


def test_thrust_tables_and_tgear():
    for (i, h), (j, mach) in itertools.product(enumerate(d.ALT_FT), enumerate(d.MACH)):
        assert m.lookup("THRUST_IDLE", h, mach) == d.THRUST_IDLE_LBF[i, j]
        assert m.lookup("THRUST_MIL", h, mach) == d.THRUST_MIL_LBF[i, j]
        assert m.lookup("THRUST_MAX", h, mach) == d.THRUST_MAX_LBF[i, j]
    assert m.table_thrust_lbf(0.0, 0.0, 0.0) == 1060.0
    assert m.table_thrust_lbf(50.0, 0.0, 0.0) == 12680.0
    assert m.table_thrust_lbf(100.0, 0.0, 0.0) == 20000.0
    assert m.table_thrust_lbf(25.0, 5000.0, 0.1) == pytest.approx(
        0.5 * (m.lookup("THRUST_IDLE", 5000.0, 0.1) + m.lookup("THRUST_MIL", 5000.0, 0.1)))
    assert m.tgear(0.77) == pytest.approx(50.0, abs=0.01)
    assert m.tgear(1.0) == pytest.approx(100.0)
    assert m.tgear(0.5) == pytest.approx(32.47)
    # SI thrust command
    assert m.thrust_command(1.0, 0.0, 0.0) == pytest.approx(20000.0 * d.LBF)


def test_atmosphere_sea_level():
    from neuroadapt.plants.f16.atmosphere import adc
    rho, mach, qbar, ps = adc(0.0, 100.0)
    assert rho == pytest.approx(2.377e-3 * d.SLUG_FT3)
    assert mach == pytest.approx(100.0 / (math.sqrt(1.4 * 1716.3 * 519.0) * d.FT))
    assert qbar == pytest.approx(0.5 * rho * 1e4)
    assert ps == pytest.approx(1715.0 * 2.377e-3 * 519.0 * d.PSF)
