"""Linear models of the F-16 (plants/f16/linearize.py): Jacobians and short-period model
against the nonlinear model, the stability and control derivatives at the approach trim
against the landing spec's check values, and the NN1 inversion term."""
import numpy as np
import pytest

from neuroadapt.plants.f16 import linearize as lin
from neuroadapt.plants.f16 import model as m
from neuroadapt.plants.f16 import trim as tr

# docs/landing-spec.md: derivatives at the start trim (83 m/s, 600 m, xcg 0.335), 3-4 digits
SPEC = {"Clda": -0.1375, "Cmde": -0.5792, "Cndr": -0.0855, "Cma": 0.1479, "Cmq": -6.715,
        "Clp": -0.381, "Cnr": -0.397, "Clb": -0.201, "Cnb": 0.221}


@pytest.fixture(scope="module")
def approach():
    p = m.F16Params()
    return p, tr.trim_level(83.0, 600.0, p)


def test_coefficient_derivatives_match_spec(approach):
    p, r = approach
    dv = lin.coefficient_derivatives(r, p)
    for k, v in SPEC.items():
        assert dv[k] == pytest.approx(v, rel=3e-3), k
    assert dv["qbar"] == pytest.approx(3983.0, rel=1e-3)
    assert dv["V"] == pytest.approx(83.0)


def test_pitch_inversion_term_gives_the_pseudo_control(approach):
    """I_yy v2/(qbar S cbar C_mde) of elevator (both surfaces) changes q_dot by v2."""
    p, r = approach
    dv = lin.coefficient_derivatives(r, p)
    terms = lin.nn1_terms(dv)
    assert len(terms) == 9
    v2 = 0.02
    de = terms[1] * v2 / dv["qbar"]
    u = np.array(r.controls, float)
    u[1] += de
    u[2] += de
    qdot = m.derivatives(r.state, u, [0, 0, 0], p)[7]
    assert qdot == pytest.approx(v2, rel=0.02)
    # -C_ma/C_mde alpha: the elevator that cancels an alpha perturbation's pitching moment
    assert terms[3] == pytest.approx(-SPEC["Cma"] / SPEC["Cmde"], rel=5e-3)


def test_linearisation_and_short_period():
    p = m.F16Params()
    r = tr.trim_level(83.0, 600.0, p)
    lm = lin.linearize(r, p)
    # first-order prediction of a small perturbation
    rng = np.random.default_rng(0)
    dx = rng.normal(size=13) * np.r_[1e-2, 1e-4, 1e-4, 1e-4, 1e-4, 1e-4, 1e-4, 1e-4, 1e-4,
                                     0.1, 0.1, 0.1, 1.0]
    du = rng.normal(size=6) * 1e-4
    f0 = m.derivatives(r.state, r.controls, np.zeros(3), p)
    f1 = m.derivatives(r.state + dx, r.controls + du, np.zeros(3), p)
    np.testing.assert_allclose(f1 - f0, lm.A @ dx + lm.B @ du, atol=1e-6)
    # independent central differences with another step
    A2, B2, _ = lin.jacobians(r.state, r.controls, np.zeros(3), p, rel_step=1e-5)
    np.testing.assert_allclose(lm.A, A2, atol=1e-5)
    np.testing.assert_allclose(lm.B, B2, atol=1e-5)
    A, B = lm.short_period()
    np.testing.assert_array_equal(A, lm.A[np.ix_([1, 7], [1, 7])])
    np.testing.assert_allclose(B[:, 0], B[:, 1], rtol=1e-6)     # identical elevators
    ev = np.sort(np.linalg.eigvals(A).real)
    assert -1.7 < ev[0] < -1.3 and 0.15 < ev[1] < 0.25          # paper: -1.50, +0.20
    assert np.sign(A[1, 0]) == np.sign(lin.PAPER_A[1, 0])
