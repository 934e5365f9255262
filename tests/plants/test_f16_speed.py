"""Speed-only changes of the F-16 plant are bit-identical: the reference implementation.

``reference_evaluate`` below is ``plants/f16/model.evaluate`` as it was before the
speed work (commit 19dbe93), copied verbatim: plain per-table lookups
(``_ia``, ``_i1``, ``_lin``, ``_bil``), the engine through ``tgear`` and
``table_thrust_lbf``, the air data through ``atmosphere.adc``.  ``ReferencePlant``
is the LeafSystem of that commit (one cached evaluation per context, read by the
derivatives and by every output port).  The tests compare the fast code with these
with ``==`` on every float (no tolerance): over random states, controls and winds
covering every table's interior, nodes and extrapolation, both signs of beta, the
ground-effect band and both thrust branches; and over a closed Simulator run of the
plant with Drake's fixed-step RK3, the landing's integrator.
"""
import math

import numpy as np
import pytest
from pydrake.common.value import AbstractValue
from pydrake.systems.analysis import Simulator
from pydrake.systems.framework import BasicVector, DiagramBuilder, LeafSystem, ValueProducer

from neuroadapt.plants.f16 import data as d
from neuroadapt.plants.f16 import model as m
from neuroadapt.plants.f16 import trim as tr
from neuroadapt.plants.f16.atmosphere import adc as _adc
from neuroadapt.plants.f16.plant import F16Plant

# ---------------------------------------------------------------------------
# The reference (verbatim copy of the straightforward code; do not optimise)
# ---------------------------------------------------------------------------
_R2D = 180.0 / math.pi


def _tl(table) -> list:
    return np.asarray(table, dtype=float).tolist()


_DAMP = _tl(d.DAMP.T)
_CX, _CM = _tl(d.CX), _tl(d.CM)
_CZ0 = _tl(d.CZ0)
_CL, _CN = _tl(d.CL), _tl(d.CN)
_DLDA, _DLDR, _DNDA, _DNDR = _tl(d.DLDA), _tl(d.DLDR), _tl(d.DNDA), _tl(d.DNDR)
_TIDL, _TMIL, _TMAX = _tl(d.THRUST_IDLE_LBF), _tl(d.THRUST_MIL_LBF), _tl(d.THRUST_MAX_LBF)
_LBF = d.LBF
_FT = d.FT
_MASS = d.MASS_KG
_G = d.G_MPS2
_S, _B, _CBAR = d.S_M2, d.B_M, d.CBAR_M
_IXX, _IYY, _IZZ, _IXZ = d.IXX, d.IYY, d.IZZ, d.IXZ
_XCGR = d.XCG_REF
_CZ_EL = d.CZ_EL_PER_DEG
_CZB = d.CZ_BETA_DEG_SCALE


def _ia(alpha_deg: float):
    """Alpha index and fraction on -10:5:45 deg."""
    s = (alpha_deg + 10.0) / 5.0
    i = math.floor(s + 1e-12)       # a node within rounding error is the node itself
    if s - i < 1e-12:
        s = float(i)
    if i < 0:
        i = 0
    elif i > 10:
        i = 10
    return i, s - i


def _i1(s: float, n: int):
    """Index and fraction of a normalised coordinate s on 0..n-1."""
    i = math.floor(s + 1e-12)       # a node within rounding error is the node itself
    if s - i < 1e-12:
        s = float(i)
    if i < 0:
        i = 0
    elif i > n - 2:
        i = n - 2
    return i, s - i


def _lin(t, i, f):
    # (1-f) a + f b: exact at both nodes (f = 0 and f = 1)
    return (1.0 - f) * t[i] + f * t[i + 1]


def _bil(t, i, fi, j, fj):
    r0 = t[i]
    r1 = t[i + 1]
    gi = 1.0 - fi
    v0 = gi * r0[j] + fi * r1[j]
    v1 = gi * r0[j + 1] + fi * r1[j + 1]
    return (1.0 - fj) * v0 + fj * v1



def tgear(throttle: float) -> float:
    """Power-level command [percent] from throttle (S&L TGEAR)."""
    if throttle <= d.TGEAR_BREAK:
        return d.TGEAR_LOW_SLOPE * throttle
    return d.TGEAR_HIGH_SLOPE * throttle + d.TGEAR_HIGH_OFFSET


def table_thrust_lbf(power: float, alt_ft: float, mach: float) -> float:
    """S&L THRUST(POW, ALT, RMACH) [lbf]: idle/mil/max tables blended by power level."""
    i, f = _i1(alt_ft / 10000.0, 6)
    j, g = _i1(mach / 0.2, 6)
    tmil = _bil(_TMIL, i, f, j, g)
    if power < 50.0:
        tidl = _bil(_TIDL, i, f, j, g)
        return tidl + (tmil - tidl) * power * 0.02
    tmax = _bil(_TMAX, i, f, j, g)
    return tmil + (tmax - tmil) * (power - 50.0) * 0.02



def reference_evaluate(x, u, wind_ned, params):
    """State derivative and the air data behind it.

    Parameters
    ----------
    x : sequence of 13 floats
        State (module docstring), SI.
    u : sequence of 6 floats
        Controls (module docstring), throttle [-] and surfaces [rad].
    wind_ned : sequence of 3 floats
        Wind velocity (air mass relative to the ground) in north-east-down axes [m/s].
    params : F16Params

    Returns
    -------
    xdot : list of 13 floats
        Time derivative of ``x`` (S&L F16 subroutine, Appendix A, in SI).
    extras : tuple
        (airspeed m/s, alpha_air rad, beta_air rad, qbar Pa, mach, n_z [-],
        C_bn rows (tuple of 9: body-from-NED direction cosines), u, v, w inertial m/s)
    """
    (vt, alpha, beta, phi, theta, psi, p, q, r, _n, _e, h, thrust) = x
    thtl, el_l, el_r, ail_l, ail_r, rdr = u
    wn, we, wd = wind_ned
    c = m._constants(params)

    # --- body axis inertial velocity (S&L F16: U, V, W)
    ca, sa = math.cos(alpha), math.sin(alpha)
    cb, sb = math.cos(beta), math.sin(beta)
    uu = vt * ca * cb
    vv = vt * sb
    ww = vt * sa * cb

    cph, sph = math.cos(phi), math.sin(phi)
    cth, sth = math.cos(theta), math.sin(theta)
    cps, sps = math.cos(psi), math.sin(psi)
    # direction cosines body <- NED (rows: body x, y, z)
    s1 = cth * cps
    s2 = cth * sps
    t1 = sph * cps
    t2 = cph * sth
    t3 = sph * sps
    s3 = t1 * sth - cph * sps
    s4 = t3 * sth + cph * cps
    s5 = sph * cth
    s6 = t2 * cps + t3
    s7 = t2 * sps - t1
    s8 = cph * cth

    # --- air-relative velocity
    if wn == 0.0 and we == 0.0 and wd == 0.0:
        ua, va, wa = uu, vv, ww
        vta, alfa, bta = vt, alpha, beta
        caa, saa = ca, sa
    else:
        ua = uu - (s1 * wn + s2 * we - sth * wd)
        va = vv - (s3 * wn + s4 * we + s5 * wd)
        wa = ww - (s6 * wn + s7 * we + s8 * wd)
        vta = math.sqrt(ua * ua + va * va + wa * wa)
        alfa = math.atan2(wa, ua)
        bta = math.asin(va / vta)
        den = math.hypot(ua, wa)
        caa, saa = ua / den, wa / den

    rho, mach, qbar, _ps = _adc(h, vta)

    # --- aerodynamic coefficients (S&L F16 + CX..DNDR, DAMP), degrees inside
    a_deg = alfa * _R2D
    b_deg = bta * _R2D
    el_deg = 0.5 * (el_l + el_r) * _R2D
    ail_deg = 0.5 * (ail_r - ail_l) * _R2D
    rdr_deg = rdr * _R2D

    ia, fa = _ia(a_deg)
    je, ge = _i1((el_deg + 24.0) / 12.0, 5)
    jb, gb = _i1(abs(b_deg) / 5.0, 7)
    jd, gd = _i1((b_deg + 30.0) / 10.0, 7)

    cxt = _bil(_CX, ia, fa, je, ge)
    cyt = -0.02 * b_deg + 0.021 * (ail_deg / 20.0) + 0.086 * (rdr_deg / 30.0)
    czt = _lin(_CZ0, ia, fa) * (1.0 - (b_deg / _CZB) ** 2) + _CZ_EL * el_deg
    dail = ail_deg / 20.0
    drdr = rdr_deg / 30.0
    sgn = 1.0 if b_deg >= 0.0 else -1.0
    clt = (sgn * _bil(_CL, ia, fa, jb, gb) + _bil(_DLDA, ia, fa, jd, gd) * dail
           + _bil(_DLDR, ia, fa, jd, gd) * drdr)
    cmt = _bil(_CM, ia, fa, je, ge)
    cnt = (sgn * _bil(_CN, ia, fa, jb, gb) + _bil(_DNDA, ia, fa, jd, gd) * dail
           + _bil(_DNDR, ia, fa, jd, gd) * drdr)

    dmp = _DAMP
    tvt = 0.5 / vta
    b2v = _B * tvt
    cq = _CBAR * q * tvt
    cxt += cq * _lin(dmp[0], ia, fa)
    cyt += b2v * (_lin(dmp[1], ia, fa) * r + _lin(dmp[2], ia, fa) * p)
    czt += cq * _lin(dmp[3], ia, fa)
    clt += b2v * (_lin(dmp[4], ia, fa) * r + _lin(dmp[5], ia, fa) * p)
    dx = _XCGR - params.xcg
    cmt += cq * _lin(dmp[6], ia, fa) + czt * dx
    cnt += b2v * (_lin(dmp[7], ia, fa) * r + _lin(dmp[8], ia, fa) * p) - cyt * dx * _CBAR / _B

    # --- split-surface extension: differential elevator rolling moment
    clt += c[5] * (el_l - el_r)

    # --- ground effect (below one span; no pitching-moment change)
    if params.ground_effect:
        hagl = h - params.ground_altitude_m
        if hagl < _B:
            hb = hagl / _B if hagl > 0.0 else 0.0
            cl_w = -czt * caa + cxt * saa
            dcl = params.ground_effect_lift_gain * (1.0 - hb) ** 2 * cl_w
            dcd = -(c[6] - m._mccormick(hb)) * cl_w * cl_w * c[7]
            cxt += dcl * saa - dcd * caa
            czt += -dcl * caa - dcd * saa

    # --- force equations (S&L F16), inertial velocity, gravity in body axes
    qs = qbar * _S
    rm = 1.0 / _MASS
    ax = qs * cxt * rm
    ay = qs * cyt * rm
    az = qs * czt * rm
    gcth = _G * cth
    udot = r * vv - q * ww - _G * sth + ax + thrust * rm
    vdot = p * ww - r * uu + gcth * sph + ay
    wdot = q * uu - p * vv + gcth * cph + az
    dum = uu * uu + ww * ww
    vtdot = (uu * udot + vv * vdot + ww * wdot) / vt
    alphadot = (uu * wdot - ww * udot) / dum
    betadot = (vt * vdot - vv * vtdot) * cb / dum

    # --- kinematics
    qsph = q * sph
    psidot = (qsph + r * cph) / cth
    phidot = p + sth * psidot
    thetadot = q * cph - r * sph

    # --- moments (S&L F16, with engine angular momentum HX)
    roll = qs * _B * clt
    pitch = qs * _CBAR * cmt
    yaw = qs * _B * cnt
    hx = params.engine_momentum
    pq = p * q
    qr = q * r
    qhx = q * hx
    xpq, gam, xqr, zpq, ypr = c[0], c[1], c[2], c[3], c[4]
    pdot = (xpq * pq - xqr * qr + _IZZ * roll + _IXZ * (yaw + qhx)) / gam
    qdot = (ypr * p * r - _IXZ * (p * p - r * r) + pitch - r * hx) / _IYY
    rdot = (zpq * pq - xpq * qr + _IXZ * roll + _IXX * (yaw + qhx)) / gam

    # --- navigation (inertial velocity)
    ndot = uu * s1 + vv * s3 + ww * s6
    edot = uu * s2 + vv * s4 + ww * s7
    hdot = uu * sth - vv * s5 - ww * s8

    # --- engine: first-order lag to the S&L table thrust at the throttle
    tcmd = table_thrust_lbf(tgear(thtl), h / _FT, mach) * _LBF
    thrustdot = (tcmd - thrust) / params.engine_tau_s

    xdot = [vtdot, alphadot, betadot, phidot, thetadot, psidot, pdot, qdot, rdot,
            ndot, edot, hdot, thrustdot]
    nz = -az / _G
    extras = (vta, alfa, bta, qbar, mach, nz, (s1, s2, -sth, s3, s4, s5, s6, s7, s8),
              (uu, vv, ww), (cxt, cyt, czt, clt, cmt, cnt))
    return xdot, extras



class ReferencePlant(LeafSystem):
    """``F16Plant`` as it was (commit 19dbe93): one cached evaluation per context."""

    def __init__(self, params, x0):
        super().__init__()
        self.params = params
        self.DeclareContinuousState(BasicVector(np.asarray(x0, float)))
        self._u_port = self.DeclareVectorInputPort("controls", 6)
        self._w_port = self.DeclareVectorInputPort("wind_ned", 3)
        xc = {self.xc_ticket()}
        self._eval_cache = self.DeclareCacheEntry(
            "model_evaluation",
            ValueProducer(allocate=AbstractValue.Make((None,)).Clone, calc=self._calc_model),
            prerequisites_of_calc={self.xc_ticket(), self._u_port.ticket(),
                                   self._w_port.ticket()})
        ev = {self._eval_cache.ticket()}
        self.DeclareVectorOutputPort("state", 13, self._calc_state, prerequisites_of_calc=xc)
        self.DeclareVectorOutputPort("wind_axes", 6, self._calc_wind_axes,
                                     prerequisites_of_calc=ev)
        self.DeclareVectorOutputPort("flight_data", 3, self._calc_flight_data,
                                     prerequisites_of_calc=ev)

    def set_state(self, context, x) -> None:
        context.get_mutable_continuous_state_vector().SetFromVector(np.asarray(x, float))

    def _calc_model(self, context, value):
        x = context.get_continuous_state_vector().CopyToVector().tolist()
        u = self._u_port.Eval(context).tolist()
        w = self._w_port.Eval(context).tolist()
        xdot, ex = reference_evaluate(x, u, w, self.params)
        value.set_value((xdot, ex, x, w))

    def DoCalcTimeDerivatives(self, context, derivatives):
        derivatives.get_mutable_vector().SetFromVector(self._eval_cache.Eval(context)[0])

    def _calc_state(self, context, output):
        output.SetFromVector(context.get_continuous_state_vector().CopyToVector())

    def _calc_wind_axes(self, context, output):
        _xdot, ex, x, w = self._eval_cache.Eval(context)
        mu, gamma, chi = m.wind_axes(x, w, ex)
        output.SetFromVector([mu, gamma, chi, ex[0], ex[1], ex[2]])

    def _calc_flight_data(self, context, output):
        ex = self._eval_cache.Eval(context)[1]
        output.SetFromVector([ex[3], ex[4], ex[5]])


# ---------------------------------------------------------------------------
# Tests
# ---------------------------------------------------------------------------
def _bits(obj) -> np.ndarray:
    """Every float of a nested tuple/list, as raw 64-bit patterns (so -0.0 != 0.0)."""
    flat = []

    def walk(o):
        if isinstance(o, (list, tuple)):
            for v in o:
                walk(v)
        else:
            flat.append(float(o))
    walk(obj)
    return np.array(flat, float).view(np.uint64)


def _cases(rng, n):
    """States, controls and winds over every table's interior, nodes and extrapolation."""
    D = math.radians
    for k in range(n):
        pick = k % 4
        a_deg = (rng.integers(-3, 11) * 5.0 if pick == 0 else rng.uniform(-18.0, 52.0))
        b_deg = (rng.integers(-7, 8) * 5.0 if pick == 1 else rng.uniform(-35.0, 35.0))
        el_deg = (rng.integers(-3, 4) * 12.0 if pick == 2 else rng.uniform(-30.0, 30.0))
        h = (rng.uniform(-2.0, 12.0) if pick == 3 else rng.choice(
            [rng.uniform(0.0, 16000.0), 10668.0, 0.0, 3048.0 * rng.integers(0, 6)]))
        vt = (rng.choice([0.2, 0.4, 0.6]) * 330.0 if pick == 0 else rng.uniform(60.0, 400.0))
        x = [vt, D(a_deg), D(b_deg), rng.uniform(-1.2, 1.2), rng.uniform(-0.8, 0.8),
             rng.uniform(-3.2, 3.2), rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1),
             rng.uniform(-1e4, 1e4), rng.uniform(-1e4, 1e4), float(h), rng.uniform(0, 8e4)]
        dif = rng.uniform(-0.1, 0.1)
        thr = rng.choice([rng.uniform(0.0, 1.0), 0.77, 0.0, 1.0, rng.uniform(0.5, 0.77)])
        u = [float(thr), D(el_deg) + dif, D(el_deg) - dif, rng.uniform(-0.4, 0.4),
             rng.uniform(-0.4, 0.4), rng.uniform(-0.5, 0.5)]
        w = ([0.0, 0.0, 0.0] if k % 3 == 0 else rng.uniform(-15.0, 15.0, 3).tolist())
        yield x, u, w


@pytest.mark.parametrize("params", [
    m.F16Params(),
    m.F16Params(xcg=0.4, ground_effect=False, diff_elevator_roll_fraction=0.36),
    m.F16Params(ground_altitude_m=3.0, ground_effect_lift_gain=0.3, oswald_efficiency=0.6,
                engine_tau_s=2.0, engine_momentum=0.0)], ids=["default", "sl", "other"])
def test_evaluate_is_the_reference_bit_for_bit(params):
    rng = np.random.default_rng(7)
    n = 0
    for x, u, w in _cases(rng, 4000):
        got, ref = m.evaluate(x, u, w, params), reference_evaluate(x, u, w, params)
        np.testing.assert_array_equal(_bits(got), _bits(ref), err_msg=f"x={x} u={u} w={w}")
        n += 1
    assert n == 4000


def test_evaluate_follows_a_changed_parameter():
    """The per-parameter constants follow a field changed on the same object."""
    p = m.F16Params()
    x, u, w = next(_cases(np.random.default_rng(1), 1))
    u[1] += 0.05                              # differential elevator: the cl_diff term
    x[11] = 5.0                               # ground effect: the Oswald term
    before = m.evaluate(x, u, w, p)
    p.diff_elevator_roll_fraction = 0.4
    p.oswald_efficiency = 0.5
    after = m.evaluate(x, u, w, p)
    assert after[0][6] != before[0][6]
    np.testing.assert_array_equal(_bits(after), _bits(reference_evaluate(x, u, w, p)))


class _SampledInputs(LeafSystem):
    """Controls and wind held for 0.02 s and changed at every sample (as a controller's)."""

    def __init__(self, u0, period):
        super().__init__()
        self._u0 = np.asarray(u0, float)
        self._g = self.DeclareDiscreteState(np.concatenate([self._u0, np.zeros(3)]))
        self.DeclareStateOutputPort("controls", self._g)
        self.DeclarePeriodicDiscreteUpdateEvent(period, 0.0, self._update)

    def _update(self, context, ds):
        t = context.get_time()
        u = self._u0.copy()
        u[1:3] += math.radians(1.0) * math.sin(0.9 * t)
        u[3] += math.radians(2.0) * math.sin(1.7 * t)
        u[4] -= math.radians(1.5) * math.sin(1.3 * t)
        w = [3.0 * math.sin(0.7 * t), 2.0 * math.cos(1.1 * t), 0.5 * math.sin(3.1 * t)]
        ds.get_mutable_vector(0).SetFromVector(np.concatenate([u, w]))


def _run(plant_cls, sampled, T=20.0):
    from pydrake.systems.primitives import ConstantVectorSource, Demultiplexer, LogVectorOutput
    p = m.F16Params(diff_elevator_roll_fraction=0.36)
    r = tr.trim_level(83.0, 20.0, p)                 # low: the ground-effect band is crossed
    b = DiagramBuilder()
    plant = b.AddSystem(plant_cls(p, r.state))
    if sampled:
        src = b.AddSystem(_SampledInputs(r.controls, 0.02))
        split = b.AddSystem(Demultiplexer([6, 3]))
        b.Connect(src.get_output_port(), split.get_input_port())
        b.Connect(split.get_output_port(0), plant.GetInputPort("controls"))
        b.Connect(split.get_output_port(1), plant.GetInputPort("wind_ned"))
    else:
        u = r.controls.copy()
        u[1] += 0.01
        b.Connect(b.AddSystem(ConstantVectorSource(u)).get_output_port(),
                  plant.GetInputPort("controls"))
        b.Connect(b.AddSystem(ConstantVectorSource([2.0, -1.0, 0.5])).get_output_port(),
                  plant.GetInputPort("wind_ned"))
    logs = [LogVectorOutput(plant.GetOutputPort(n), b, 0.02)
            for n in ("state", "wind_axes", "flight_data")]
    d = b.Build()
    sim = Simulator(d)
    from pydrake.systems.analysis import ApplySimulatorConfig, SimulatorConfig
    ApplySimulatorConfig(SimulatorConfig(integration_scheme="runge_kutta3", max_step_size=0.02,
                                         use_error_control=False), sim)
    sim.AdvanceTo(T)
    ctx = sim.get_context()
    return [np.array(lg.FindLog(ctx).data()) for lg in logs]


@pytest.mark.parametrize("sampled", [True, False], ids=["sampled-inputs", "constant-inputs"])
def test_plant_run_is_the_reference_bit_for_bit(sampled):
    """A 20 s RK3 run (0.02 s steps, outputs logged at every step) of F16Plant equals
    the reference plant's run bit for bit: with inputs that change at every sample
    (the derivatives evaluate on their own) and with constant inputs (the first stage
    reuses the outputs' cached evaluation)."""
    new, ref = _run(F16Plant, sampled), _run(ReferencePlant, sampled)
    for a, b in zip(new, ref):
        assert a.shape == b.shape and a.shape[1] == 1001
        np.testing.assert_array_equal(a.view(np.uint64), b.view(np.uint64))
    assert np.ptp(new[0][11]) > 5.0                  # the run moved (height changed)


def test_derivatives_with_and_without_the_cached_evaluation():
    """The derivatives are the same whether the outputs were evaluated first or not."""
    from pydrake.systems.primitives import ConstantVectorSource
    p = m.F16Params()
    r = tr.trim_level(83.0, 5.0, p)
    b = DiagramBuilder()
    plant = b.AddSystem(F16Plant(p, r.state))
    b.Connect(b.AddSystem(ConstantVectorSource(r.controls)).get_output_port(),
              plant.GetInputPort("controls"))
    b.Connect(b.AddSystem(ConstantVectorSource([4.0, 1.0, -0.5])).get_output_port(),
              plant.GetInputPort("wind_ned"))
    d = b.Build()
    ref = reference_evaluate(r.state.tolist(), r.controls.tolist(), [4.0, 1.0, -0.5], p)
    for outputs_first in (False, True):
        ctx = d.CreateDefaultContext()
        pc = plant.GetMyContextFromRoot(ctx)
        if outputs_first:
            plant.GetOutputPort("flight_data").Eval(pc)
        xd = plant.EvalTimeDerivatives(pc).CopyToVector()
        np.testing.assert_array_equal(xd.view(np.uint64), _bits(ref[0]))
        fd = plant.GetOutputPort("flight_data").Eval(pc)
        np.testing.assert_array_equal(fd.view(np.uint64), _bits(ref[1][3:6]))
