"""SSRC / MSRC allocation (paper 000 Sec. II.F): matrices, what the plant sees, ports."""
import numpy as np
import pytest

from neuroadapt.plants.f16 import model as m
from neuroadapt.systems.landing.allocation import (EQUIVALENT, Allocation, allocation_matrix,
                                                   output_names)


def test_ssrc_gives_plant_the_commanded_sl_surfaces():
    """el_l = el_r = de, ail_r = da, ail_l = -da: the plant's S&L aileron
    (ail_r - ail_l)/2 is da and its S&L elevator (el_l + el_r)/2 is de, with no
    differential tail."""
    da, de, dr = 0.05, -0.02, 0.03
    s = allocation_matrix("ssrc") @ [da, de, dr]
    el_l, el_r, ail_l, ail_r, rdr = s
    assert (el_l, el_r, ail_l, ail_r, rdr) == pytest.approx((de, de, -da, da, dr))
    assert EQUIVALENT @ np.asarray(s, float) == pytest.approx([da, de, dr])
    # through the plant: same coefficients as the book's single surfaces
    x = np.zeros(13)
    x[0], x[1], x[11] = 83.0, 0.2, 600.0
    p = m.F16Params()
    split = m.coefficients(x, [0.2, *s], [0, 0, 0], p)
    book = m.coefficients(x, [0.2, de, de, -da, da, dr], [0, 0, 0], p)
    assert split == pytest.approx(book)


def test_msrc_is_the_r8_permutation():
    M = allocation_matrix("msrc")
    assert sorted(M.sum(axis=0)) == [1.0] * 5 and sorted(M.sum(axis=1)) == [1.0] * 5
    cmd = np.array([1.0, 2.0, 3.0, 4.0, 5.0])          # [ail_l, ail_r, el_l, el_r, rdr]
    assert M @ cmd == pytest.approx([3.0, 4.0, 1.0, 2.0, 5.0])   # [el_l, el_r, ail_l, ail_r, rdr]
    assert output_names("msrc") == ("ail_l", "ail_r", "el_l", "el_r", "rdr")
    assert EQUIVALENT @ (allocation_matrix("ssrc")) == pytest.approx(np.eye(3))


def test_ports():
    a = Allocation("ssrc")
    assert a.get_input_port().size() == 3 and a.get_output_port().size() == 5
    ctx = a.CreateDefaultContext()
    a.get_input_port().FixValue(ctx, [0.1, 0.2, 0.3])
    assert a.get_output_port().Eval(ctx) == pytest.approx([0.2, 0.2, -0.1, 0.1, 0.3])
    assert Allocation("msrc").get_input_port().size() == 5


def test_bad_kind():
    with pytest.raises(ValueError, match="allocation"):
        allocation_matrix("triple")
