"""ABNC+ sink-rate flare (systems/landing/flare.py): the law's constants, and the two
analytic statements of its docstring checked on the ODE of a first-order flight-path
loop T_L h_ddot + h_dot = h_dot_c (independent RK4 integration here)."""
import math

import pytest

from neuroadapt.systems.landing.flare import (SinkRateFlare, exponential_flare,
                                              flare_climb_rate, flare_constants)

H_F, H_TD, GLIDE_SINK = 9.0, 1.5, 83.0 * math.sin(math.radians(3.0))


def _fly(sink, lead_law, lag, h0=H_F, hd0=-GLIDE_SINK, dt=1e-3):
    """Integrate T h_ddot + h_dot = h_dot_c(h, h_dot) until h = h_TD; returns
    (time, h_dot) at touchdown and the largest |h - exponential| on the way."""
    tau, h_a = flare_constants(H_F, H_TD, GLIDE_SINK, sink)

    def f(h, hd):
        return hd, (flare_climb_rate(h, hd, tau, h_a, lead_law) - hd) / lag

    t, h, hd, dev = 0.0, h0, hd0, 0.0
    while h > H_TD:
        k1 = f(h, hd)
        k2 = f(h + dt / 2 * k1[0], hd + dt / 2 * k1[1])
        k3 = f(h + dt / 2 * k2[0], hd + dt / 2 * k2[1])
        k4 = f(h + dt * k3[0], hd + dt * k3[1])
        h_new = h + dt / 6 * (k1[0] + 2 * k2[0] + 2 * k3[0] + k4[0])
        hd_new = hd + dt / 6 * (k1[1] + 2 * k2[1] + 2 * k3[1] + k4[1])
        if h_new <= H_TD:                      # interpolate the crossing
            s = (h - H_TD) / (h - h_new)
            return t + s * dt, hd + s * (hd_new - hd), dev
        t, h, hd = t + dt, h_new, hd_new
        dev = max(dev, abs(h - exponential_flare(t, H_F, tau, h_a)[0]))
        if t > 60.0:
            raise AssertionError("no touchdown")


def test_constants_meet_entry_and_touchdown():
    tau, h_a = flare_constants(H_F, H_TD, GLIDE_SINK, 0.7)
    assert tau == pytest.approx((H_F - H_TD) / (GLIDE_SINK - 0.7))
    assert h_a == pytest.approx(H_TD - 0.7 * tau)
    # the exponential leaves the glide with the glide's sink rate ...
    assert exponential_flare(0.0, H_F, tau, h_a) == pytest.approx((H_F, -GLIDE_SINK))
    # ... and reaches h_TD with the target sink rate
    t_td = tau * math.log((H_F - h_a) / (H_TD - h_a))
    h, hd = exponential_flare(t_td, H_F, tau, h_a)
    assert h == pytest.approx(H_TD) and hd == pytest.approx(-0.7)


@pytest.mark.parametrize("lag", [0.3, 0.7, 1.2])
def test_lead_equal_to_the_loop_lag_flies_the_exponential(lag):
    """With T_L = the loop's time constant the designed exponential is a mode and the
    steady glide at the trigger lies on it: touchdown at the design time, sink 0.7."""
    tau, h_a = flare_constants(H_F, H_TD, GLIDE_SINK, 0.7)
    t_design = tau * math.log((H_F - h_a) / (H_TD - h_a))
    t, hd, dev = _fly(0.7, lead_law=lag, lag=lag)
    assert t == pytest.approx(t_design, abs=2e-3)
    assert hd == pytest.approx(-0.7, abs=1e-3)
    assert dev < 1e-3


def test_without_the_lead_the_loop_lags_and_lands_harder():
    """T_L = 0 in the law behind a 0.7 s loop: not the exponential, and a different sink."""
    _t, hd, dev = _fly(0.7, lead_law=0.0, lag=0.7)
    assert dev > 0.1
    assert abs(hd + 0.7) > 0.05


def test_height_error_at_entry_decays():
    """1 m above the glide at the trigger: the law feeds the height back, and the
    touchdown sink stays within 0.1 m/s of the target (the time law carries it)."""
    _t, hd, _dev = _fly(0.7, lead_law=0.7, lag=0.7, h0=H_F + 1.0)
    assert hd == pytest.approx(-0.7, abs=0.1)


def test_bad_values_name_the_field():
    with pytest.raises(ValueError, match="sink_mps"):
        SinkRateFlare(sink_mps=0.0).check()
    with pytest.raises(ValueError, match="lead_s"):
        SinkRateFlare(lead_s=-1.0).check()
    with pytest.raises(ValueError, match="sink_mps"):
        flare_constants(H_F, H_TD, 0.5, 0.7)
