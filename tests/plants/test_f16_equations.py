"""F-16 model against independent answers: the rigid-body equations rebuilt with numpy
from the model's own forces and moments (rotation matrices, Newton-Euler in body axes,
finite differences of V, alpha, beta), the damping build-up, the table lookup between
and beyond nodes, and the compiled model against its plain-Python path.

The check values of the book (S&L Table 3.5-2) are in test_f16_model.py, the tables'
node values in test_f16_tables.py.
"""
import json
import math
import os
import subprocess
import sys

import numpy as np
import pytest

from neuroadapt.compiled import ENABLED as NUMBA_ENABLED
from neuroadapt.plants.f16 import data as d
from neuroadapt.plants.f16 import model as m
from neuroadapt.plants.f16.plant import F16Plant

D = math.radians


def _cases(n, seed=11):
    """States, controls and winds inside the tables (alpha -5..40 deg, |beta| < 25 deg),
    low and high, with and without wind; every third in the ground-effect band."""
    rng = np.random.default_rng(seed)
    out = []
    for k in range(n):
        x = [rng.uniform(60.0, 250.0), D(rng.uniform(-5, 40)), D(rng.uniform(-25, 25)),
             rng.uniform(-1.0, 1.0), rng.uniform(-0.7, 0.7), rng.uniform(-3.0, 3.0),
             rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1e3, 1e3),
             rng.uniform(-1e3, 1e3), rng.uniform(0.5, 8.0) if k % 3 == 0 else rng.uniform(20, 9000),
             rng.uniform(0, 6e4)]
        u = [rng.uniform(0, 1), D(rng.uniform(-20, 20)), D(rng.uniform(-20, 20)),
             D(rng.uniform(-20, 20)), D(rng.uniform(-20, 20)), D(rng.uniform(-25, 25))]
        w = [0.0, 0.0, 0.0] if k % 2 else rng.uniform(-12, 12, 3).tolist()
        out.append((x, u, w))
    return out


def _c_bn(phi, theta, psi):
    """Body-from-NED rotation of the 3-2-1 Euler angles (product of elementary rotations)."""
    def rx(a):
        return np.array([[1, 0, 0], [0, math.cos(a), math.sin(a)], [0, -math.sin(a), math.cos(a)]])

    def ry(a):
        return np.array([[math.cos(a), 0, -math.sin(a)], [0, 1, 0], [math.sin(a), 0, math.cos(a)]])

    def rz(a):
        return np.array([[math.cos(a), math.sin(a), 0], [-math.sin(a), math.cos(a), 0], [0, 0, 1]])
    return rx(phi) @ ry(theta) @ rz(psi)


def _angles(v):
    """(V, alpha, beta) of a body-axis velocity."""
    V = np.linalg.norm(v)
    return np.array([V, math.atan2(v[2], v[0]), math.asin(v[1] / V)])


@pytest.mark.parametrize("case", range(30))
def test_rigid_body_equations_newton_euler(case):
    """x_dot equals Newton-Euler in body axes with the model's own coefficients: forces
    qbar S C + thrust + gravity, moments qbar S (b Cl, cbar Cm, b Cn), inertia tensor
    with Ixz and the engine momentum, Euler kinematics from the body rates, navigation
    from C_bn^T v, and (V, alpha, beta)_dot by a central difference of their definitions."""
    p = m.F16Params()
    x, u, w = _cases(30)[case]
    xdot, ex = m.evaluate(x, u, w, p)
    V, al, be, ph, th, ps, P, Q, R = x[:9]
    v = V * np.array([math.cos(al) * math.cos(be), math.sin(be), math.sin(al) * math.cos(be)])
    C = _c_bn(ph, th, ps)
    np.testing.assert_allclose(np.reshape(ex[6], (3, 3)), C, atol=1e-15)
    cx, cy, cz, cl, cm, cn = ex[8]
    qs = ex[3] * d.S_M2
    g_body = C @ np.array([0.0, 0.0, d.G_MPS2])
    omega = np.array([P, Q, R])
    F = qs * np.array([cx, cy, cz]) + np.array([x[12], 0.0, 0.0])
    vdot = F / d.MASS_KG + g_body - np.cross(omega, v)
    h = 1e-6
    rate = (_angles(v + h * vdot) - _angles(v - h * vdot)) / (2 * h)
    np.testing.assert_allclose(xdot[0:3], rate, rtol=1e-7, atol=1e-9)
    # Euler kinematics: omega = E(phi, theta) [phi_dot, theta_dot, psi_dot]
    E = np.array([[1, 0, -math.sin(th)],
                  [0, math.cos(ph), math.sin(ph) * math.cos(th)],
                  [0, -math.sin(ph), math.cos(ph) * math.cos(th)]])
    np.testing.assert_allclose(xdot[3:6], np.linalg.solve(E, omega), rtol=1e-10, atol=1e-12)
    # moments: I omega_dot + omega x (I omega + h_engine) = M
    inertia = np.array([[d.IXX, 0, -d.IXZ], [0, d.IYY, 0], [-d.IXZ, 0, d.IZZ]])
    M = qs * np.array([d.B_M * cl, d.CBAR_M * cm, d.B_M * cn])
    hvec = inertia @ omega + np.array([p.engine_momentum, 0.0, 0.0])
    np.testing.assert_allclose(xdot[6:9], np.linalg.solve(inertia, M - np.cross(omega, hvec)),
                               rtol=1e-10, atol=1e-12)
    # navigation: NED velocity = C_bn^T v (inertial), h up
    ned = C.T @ v
    np.testing.assert_allclose(xdot[9:12], [ned[0], ned[1], -ned[2]], rtol=1e-12, atol=1e-9)
    # air data: the air-relative velocity is v - C_bn wind
    va = _angles(v - C @ np.asarray(w))
    np.testing.assert_allclose(ex[:3], va, rtol=1e-12, atol=1e-14)
    assert ex[5] == pytest.approx(-qs * cz / (d.MASS_KG * d.G_MPS2), rel=1e-12)


def test_damping_build_up_by_finite_differences():
    """dC/d(normalised rate) of the coefficients equals the DAMP table at alpha (S&L F16:
    CQ = cbar q / 2V, B2V = b / 2V), and the c.g. transfer: Cm moves by CZ (XCGR - XCG)."""
    p = m.F16Params(ground_effect=False)
    a_deg = 12.5
    x = [90.0, D(a_deg), D(2.0), 0.0, 0.1, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 900.0, 1e4]
    u = [0.3, D(-2), D(-2), 0.0, 0.0, 0.0]
    V = x[0]

    def dc(k, scale):
        hi, lo = list(x), list(x)
        hi[k], lo[k] = 0.01, -0.01
        return (np.array(m.coefficients(hi, u, [0, 0, 0], p))
                - np.array(m.coefficients(lo, u, [0, 0, 0], p))) / (0.02 * scale)

    damp = {n: m.lookup("DAMP", a_deg, i) for i, n in enumerate(d.DAMP_NAMES)}
    dq = dc(7, d.CBAR_M / (2 * V))
    assert dq[0] == pytest.approx(damp["CXq"], rel=1e-9)
    assert dq[2] == pytest.approx(damp["CZq"], rel=1e-9)
    assert dq[4] == pytest.approx(damp["Cmq"] + damp["CZq"] * (d.XCG_REF - p.xcg), rel=1e-9)
    dp = dc(6, d.B_M / (2 * V))
    assert dp[1] == pytest.approx(damp["CYp"], rel=1e-9)
    assert dp[3] == pytest.approx(damp["Clp"], rel=1e-9)
    dr = dc(8, d.B_M / (2 * V))
    assert dr[1] == pytest.approx(damp["CYr"], rel=1e-9)
    assert dr[3] == pytest.approx(damp["Clr"], rel=1e-9)
    # c.g. transfer: Cm(xcg) - Cm(XCGR) = CZ (XCGR - xcg), Cn: -CY (XCGR - xcg) cbar / b
    ref = m.coefficients(x, u, [0, 0, 0], m.F16Params(ground_effect=False, xcg=d.XCG_REF))
    c = m.coefficients(x, u, [0, 0, 0], p)
    assert c[4] - ref[4] == pytest.approx(c[2] * (d.XCG_REF - p.xcg), rel=1e-9)
    assert c[5] - ref[5] == pytest.approx(-c[1] * (d.XCG_REF - p.xcg) * d.CBAR_M / d.B_M,
                                          rel=1e-9)


@pytest.mark.parametrize("name", ["CX", "CM", "DLDA", "DNDR", "THRUST_MIL"])
def test_lookup_linear_in_each_cell_and_beyond_the_ends(name):
    """The lookup is affine along each axis inside a cell and continues the end cells'
    lines outside the grid (analytic: three collinear points, and the slope of the end
    interval beyond it)."""
    grids = {"CX": (d.ALPHA_DEG, d.EL_DEG), "CM": (d.ALPHA_DEG, d.EL_DEG),
             "DLDA": (d.ALPHA_DEG, d.BETA_DEG), "DNDR": (d.ALPHA_DEG, d.BETA_DEG),
             "THRUST_MIL": (d.ALT_FT, d.MACH)}[name]
    g0, g1 = grids
    rng = np.random.default_rng(5)
    for _ in range(20):
        i = rng.integers(0, len(g0) - 1)
        b = rng.uniform(g1[0], g1[-1])
        a0, a1 = g0[i], g0[i + 1]
        f = rng.uniform(0.05, 0.95)
        mid = m.lookup(name, a0 + f * (a1 - a0), b)
        ends = (1 - f) * m.lookup(name, a0, b) + f * m.lookup(name, a1, b)
        assert mid == pytest.approx(ends, rel=1e-12, abs=1e-12)
    # beyond the last node: the last interval's line
    b = 0.5 * (g1[0] + g1[1])
    step = g0[-1] - g0[-2]
    slope = (m.lookup(name, g0[-1], b) - m.lookup(name, g0[-2], b)) / step
    beyond = m.lookup(name, g0[-1] + 0.7 * step, b)
    assert beyond == pytest.approx(m.lookup(name, g0[-1], b) + 0.7 * step * slope,
                                   rel=1e-12, abs=1e-12)


def test_vector_follows_a_changed_field():
    """The parameters the compiled model reads follow a field changed on the same object."""
    p = m.F16Params()
    x, u, w = _cases(1)[0]
    x[11] = 3.0                                     # ground effect: the Oswald term
    u[1] += 0.05                                    # differential elevator
    before = m.evaluate(x, u, w, p)
    p.diff_elevator_roll_fraction = 0.4
    p.oswald_efficiency = 0.5
    after = m.evaluate(x, u, w, p)
    fresh = m.evaluate(x, u, w, m.F16Params(diff_elevator_roll_fraction=0.4,
                                            oswald_efficiency=0.5))
    assert after[0][6] != before[0][6]
    assert after == fresh


def test_evaluate_array_is_evaluate():
    p = m.F16Params()
    for x, u, w in _cases(5):
        out = m.evaluate_array(np.array(x), np.array(u), np.array(w), p.vector())
        xdot, ex = m.evaluate(x, u, w, p)
        assert out[m.OUT_XDOT].tolist() == xdot
        assert (out[m.OUT_VA], out[m.OUT_ALPHA_A], out[m.OUT_BETA_A], out[m.OUT_QBAR],
                out[m.OUT_MACH], out[m.OUT_NZ]) == ex[:6]
        assert tuple(out[m.OUT_COEF]) == ex[8]
        assert m.derivatives(x, u, w, p).tolist() == xdot


def test_bad_shapes_name_the_argument():
    with pytest.raises(ValueError, match="^x: "):
        m.evaluate([1.0] * 12, [0.0] * 6, [0.0] * 3, m.F16Params())
    with pytest.raises(ValueError, match="^wind_ned: "):
        m.derivatives(np.ones(13), np.zeros(6), np.zeros(2), m.F16Params())


def test_plant_checks_its_parameters():
    with pytest.raises(ValueError, match=r"^F16Params\.xcg: "):
        F16Plant(m.F16Params(xcg=0.9))
    with pytest.raises(ValueError, match=r"^F16Params\.engine_tau_s: "):
        F16Plant(m.F16Params(engine_tau_s=-1.0))
    p = m.F16Params()
    plant = F16Plant(p)
    p.xcg = 0.5                                       # a later edit does not reach the plant
    assert plant.params.xcg == 0.335


_PLAIN = r'''
import json, sys
import numpy as np
from neuroadapt.compiled import ENABLED
from neuroadapt.plants.f16 import model as m
cases = json.loads(sys.stdin.read())
out = [m.evaluate_array(np.array(x), np.array(u), np.array(w), m.F16Params(**p).vector()).tolist()
       for x, u, w, p in cases]
out.append([m.thrust_command(0.3 + 0.1 * k, 300.0 * k, 0.1 * k) for k in range(7)])
print(json.dumps({"enabled": ENABLED, "out": out}))
'''


@pytest.mark.skipif(not NUMBA_ENABLED, reason="numba not installed: only the plain path exists")
def test_plain_python_path_gives_the_compiled_numbers():
    """NEUROADAPT_NO_NUMBA=1 in a fresh interpreter (the plain-Python functions) gives the
    numbers of the compiled functions of this process, to the last bit or 1e-13."""
    params = [{}, {"xcg": 0.4, "ground_effect": False}, {"ground_altitude_m": 3.0}]
    cases = [(x, u, w, params[k % 3]) for k, (x, u, w) in enumerate(_cases(60, seed=3))]
    env = dict(os.environ, NEUROADAPT_NO_NUMBA="1")
    res = subprocess.run([sys.executable, "-c", _PLAIN], input=json.dumps(cases), env=env,
                         capture_output=True, text=True, check=True)
    plain = json.loads(res.stdout)
    assert plain["enabled"] is False
    compiled = [m.evaluate_array(np.array(x), np.array(u), np.array(w),
                                 m.F16Params(**p).vector()).tolist() for x, u, w, p in cases]
    compiled.append([m.thrust_command(0.3 + 0.1 * k, 300.0 * k, 0.1 * k) for k in range(7)])
    np.testing.assert_allclose(np.array(plain["out"][:-1]), np.array(compiled[:-1]),
                               rtol=1e-13, atol=0)
    np.testing.assert_allclose(plain["out"][-1], compiled[-1], rtol=1e-13, atol=0)
