"""NDI baseline inverses (spec section 7): each reproduces its target through the
forward model to 1e-6; the bank-angle formula against the plant's wind axes; ports."""

import numpy as np
import pytest

from neuroadapt.diagrams import landing as L
from neuroadapt.plants.f16 import model as m
from neuroadapt.systems.landing.allocation import allocation_matrix
from neuroadapt.systems.landing.ndi import (LandingNdiParams, NdiK1Stage, NdiK2Stage, NdiK3Stage,
                                            bank_angle)


@pytest.fixture(scope="module")
def setup():
    cfg = L.Config()
    tr = L.start_trim(cfg)
    cm = L.controller_model(cfg.plant)
    x = np.array(tr.state, float)
    x[3], x[6], x[7], x[8] = 0.1, 0.02, 0.01, -0.01       # banked, rotating
    wa = [0.0, 0.0, 0.0, x[0], x[1], x[2]]
    surf = (allocation_matrix("ssrc") @ [0.0, tr.controls[1], 0.0]).tolist()
    return cfg, tr, cm, x.tolist(), wa, surf


def _stage(kind, cm, allocation="ssrc", iters=12):
    n = 5 if (kind == "nn1" and allocation == "msrc") else 3
    p = LandingNdiParams(command_min=[-1e9] * n, command_max=[1e9] * n,
                         initial_solution=[0.0] * n, newton_iterations=iters)
    if kind == "nn1":
        return NdiK1Stage(p, cm, allocation)
    return {"nn2": NdiK2Stage, "nn3": NdiK3Stage}[kind](p, cm)


@pytest.mark.parametrize("allocation", ["ssrc", "msrc"])
def test_k1_reproduces_body_accelerations(setup, allocation):
    cfg, tr, cm, x, wa, surf = setup
    s = _stage("nn1", cm, allocation)
    target = np.array([0.3, -0.2, 0.05])
    z0 = np.zeros(s.n_out)
    sol = s.solve(x, wa, target, surf, tr.controls[0], z0)
    got = s.k1_rates(s.air_state(x, wa), tr.controls[0], sol)
    assert got == pytest.approx(target, abs=1e-6)
    if allocation == "msrc":
        # minimum norm: no component in the null space of the (local) Jacobian
        J = np.empty((3, 5))
        for i in range(5):
            d = np.zeros(5)
            d[i] = 1e-5
            J[:, i] = (np.array(s.k1_rates(s.air_state(x, wa), tr.controls[0], sol + d))
                       - np.array(s.k1_rates(s.air_state(x, wa), tr.controls[0], sol - d))) / 2e-5
        N = np.eye(5) - np.linalg.pinv(J) @ J
        assert np.linalg.norm(N @ sol) < 1e-3 * np.linalg.norm(sol)


def test_k2_reproduces_wind_axes_rates(setup):
    cfg, tr, cm, x, wa, surf = setup
    s = _stage("nn2", cm)
    target = np.array([0.1, -0.02, 0.01])
    u = [tr.controls[0]] + surf
    sol = s.solve(x, wa, target, surf, tr.controls[0], np.array([0.0, 0.0, 0.0]))
    assert s.k2_rates(s.air_state(x, wa), u, sol) == pytest.approx(target, abs=1e-6)


def test_k3_reproduces_flight_path_rates(setup):
    cfg, tr, cm, x, wa, surf = setup
    s = _stage("nn3", cm)
    target = np.array([0.05, 0.02, -0.3])
    u = [tr.controls[0]] + surf
    from neuroadapt.systems.landing.guidance import kinematics
    gamma = kinematics(x)[5]
    sol = s.solve(x, wa, target, surf, tr.controls[0], np.array([0.0, x[1], 12000.0]))
    assert s.k3_rates(s.air_state(x, wa), u, gamma, sol) == pytest.approx(target, abs=1e-6)
    # level, unbanked trim: zero rates need mu = 0 and the trim alpha and thrust
    xt = list(tr.state)
    s0 = s.solve(xt, [0, 0, 0, xt[0], xt[1], xt[2]], np.zeros(3), surf, tr.controls[0],
                 np.array([0.0, 0.2, 12000.0]))
    assert s0 == pytest.approx([0.0, tr.state[1], tr.state[12]], abs=1e-6 * 12000)


def test_k3_force_equations_match_plant(setup):
    """With the plant's own state (zero wind), k3_rates at (mu, alpha, T) of the state
    equals the plant's V_dot and the flight-path rates from the kinematics."""
    cfg, tr, cm, x, wa, surf = setup
    s = _stage("nn3", cm)
    xs = list(x)
    xs[12] = 13000.0
    u = [tr.controls[0]] + surf
    from neuroadapt.systems.landing.guidance import kinematics
    gamma = kinematics(xs)[5]
    mu = bank_angle(xs[1], xs[2], xs[3], xs[4])
    got = s.k3_rates(xs, u, gamma, [mu, xs[1], xs[12]])
    xd = m.derivatives(xs, u, [0, 0, 0], cfg.plant)
    assert got[2] == pytest.approx(xd[0], rel=1e-9)       # V_dot
    # gamma_dot and chi_dot by differencing the kinematics along x_dot
    e = 1e-6
    xp = (np.array(xs) + e * xd).tolist()
    xm = (np.array(xs) - e * xd).tolist()
    gd = (kinematics(xp)[5] - kinematics(xm)[5]) / (2 * e)
    cd = (kinematics(xp)[4] - kinematics(xm)[4]) / (2 * e)
    assert got[1] == pytest.approx(gd, abs=1e-6)
    assert got[0] == pytest.approx(cd, abs=1e-6)


def test_bank_angle_matches_plant_wind_axes(setup):
    cfg, tr, cm, x, wa, surf = setup
    ex = m.evaluate(x, [tr.controls[0]] + surf, [0, 0, 0], cfg.plant)[1]
    mu = m.wind_axes(ex[1], ex[2], x[3], x[4], np.array(ex[6]), np.array(ex[7]),
                     np.zeros(3))[0]
    assert bank_angle(x[1], x[2], x[3], x[4]) == pytest.approx(mu, abs=1e-12)


def test_throttle_inverse(setup):
    cfg, tr, cm, x, wa, surf = setup
    s = _stage("nn3", cm)
    mach = 0.25
    T = m.thrust_command(0.3, 600.0, mach)
    assert s.throttle_for(T, 600.0, mach) == pytest.approx(0.3, abs=1e-7)
    assert s.throttle_for(-1e9, 600.0, mach) == 0.0 and s.throttle_for(1e9, 600.0, mach) == 1.0


def test_ports(setup):
    cfg, tr, cm, *_ = setup
    s = _stage("nn1", cm, "msrc")
    for name, size in (("state", 13), ("wind_axes", 6), ("flight_data", 3), ("desired", 3),
                       ("surfaces_delayed", 5), ("throttle_delayed", 1)):
        assert s.GetInputPort(name).size() == size
    assert s.GetOutputPort("command").size() == 5
    assert s.GetOutputPort("diagnostics").size() == 16
    with pytest.raises(ValueError, match="Gamma"):
        NdiK2Stage(LandingNdiParams(Gamma=[1.0, -1.0, 1.0]), cm)
    with pytest.raises(ValueError, match="initial_solution: must have 5 entries for allocation msrc"):
        NdiK1Stage(LandingNdiParams(), cm, "msrc")
    for cls, stage in ((NdiK3Stage, 3), (NdiK2Stage, 2)):
        assert cls(LandingNdiParams(), cm).stage == stage


def test_newton_solves_an_affine_map_in_one_step():
    """Central differences are exact on an affine map, so one chord step lands on the
    solution; the Jacobian's 2n + 1 points come in one stacked call."""
    from neuroadapt.systems.landing.ndi import newton
    A = np.array([[2.0, 0.5, 0.0], [0.0, 1.0, -1.0], [0.3, 0.0, 4.0]])
    b = np.array([1.0, -2.0, 0.5])
    calls = []

    def f(z):
        calls.append(len(z))
        return np.asarray(z) @ A.T + b
    target = np.array([0.2, 0.1, -0.3])
    z = newton(f, [0.1, 0.2, 0.3], target, 1, 1e-5)
    np.testing.assert_allclose(z, np.linalg.solve(A, target - b), rtol=1e-9)
    assert calls == [7]


@pytest.mark.parametrize("kind", ["nn1", "nn2", "nn3"])
def test_stacked_rates_equal_the_single_point_rates(setup, kind):
    """Each row of a stage's stacked rates is that stage's rates at the row's point."""
    cfg, tr, cm, x, wa, surf = setup
    s = _stage(kind, cm)
    xa = s.air_state(x, wa)
    u = [tr.controls[0]] + surf
    pts = np.array([[0.01, 0.02, -0.01], [0.1, x[1], 12000.0], [-0.05, 0.2, 9000.0]])
    if kind == "nn1":
        many, one = s.k1_rates_many(xa, tr.controls[0], pts), \
            [s.k1_rates(xa, tr.controls[0], p) for p in pts]
    elif kind == "nn2":
        many, one = s.k2_rates_many(xa, u, pts), [s.k2_rates(xa, u, p) for p in pts]
    else:
        many, one = s.k3_rates_many(xa, u, 0.01, pts), [s.k3_rates(xa, u, 0.01, p) for p in pts]
    np.testing.assert_array_equal(np.asarray(many, float), np.asarray(one, float))


def test_compiled_laws_equal_their_python_functions():
    """bank_angle_steps and wind_axes_force_rates compiled (numba) and as plain Python."""
    from neuroadapt.systems.landing import ndi
    rng = np.random.default_rng(2)
    x, xd = rng.uniform(-0.5, 0.5, (4, 13)), rng.uniform(-1, 1, (4, 13))
    z = np.column_stack([rng.uniform(-1, 1, 4), rng.uniform(0, 0.3, 4), rng.uniform(0, 2e4, 4)])
    qbar, coef = rng.uniform(3e3, 5e3, 4), rng.uniform(-1, 1, (4, 6))
    for f, args in ((ndi.bank_angle_steps, (x, xd, 1e-4)),
                    (ndi.wind_axes_force_rates, (z, 80.0, 0.01, qbar, coef, -0.05, 9000.0,
                                                 9.8, 27.9))):
        plain = getattr(f, "py_func", f)
        np.testing.assert_allclose(f(*args), plain(*args), rtol=1e-14, atol=0)
