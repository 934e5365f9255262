"""Stevens & Lewis F-16 six-degree-of-freedom model, SI interface, split surfaces.

Equations: B. L. Stevens and F. L. Lewis, *Aircraft Control and Simulation*,
2nd ed. (2003), Sec. 3.5 and Appendix A, subroutine F16 (force equations in
(VT, alpha, beta) form, Euler kinematics, moment equations with the engine
angular momentum HX, navigation equations).  The numbers are in
``plants/f16/data.py``; the air data in ``plants/f16/atmosphere.py``.

State ``x`` (13)::

    0 V      speed of the aircraft relative to the ground (inertial), m/s
    1 alpha  angle of attack of the inertial velocity, rad
    2 beta   sideslip of the inertial velocity, rad
    3 phi, 4 theta, 5 psi      Euler angles (3-2-1), rad
    6 p, 7 q, 8 r              body rates, rad/s
    9 north, 10 east, 11 h     position (h = altitude, up positive), m
    12 thrust                  engine thrust (lag state), N

With zero wind V, alpha, beta are the airspeed and aerodynamic angles of the
book.  With wind the aerodynamics use the air-relative velocity
``v_air_body = v_body - C_bn wind_ned`` (see docs/f16.md, "Wind"); the force
equations stay Newton's law in the inertial velocity, which is why no wind-rate
term is needed and a wind step changes the aerodynamic angles, not the flight path.

Controls ``u`` (6)::

    0 throttle 0..1 (no clamping; the book's TGEAR is applied as printed)
    1 elevator_left, 2 elevator_right   rad, trailing edge down positive (S&L el)
    3 aileron_left, 4 aileron_right     rad, each surface trailing edge down positive
    5 rudder                            rad, S&L sign (trailing edge left positive)

Split-surface mapping (docs/f16.md, "Split surfaces")::

    el_S&L  = (el_left + el_right) / 2            -> CX, CZ, CM tables
    ail_S&L = (ail_right - ail_left) / 2          -> CY, DLDA, DNDA
    delta_Cl += k * |dCZ/del| / 2 * (el_left - el_right)   (differential tail)

``k = F16Params.diff_elevator_roll_fraction`` is the spanwise arm of one tail
panel's lift divided by the span b.
"""

import math
from dataclasses import dataclass

import numpy as np

from neuroadapt.plants.f16 import data as d
from neuroadapt.params import check_nonnegative, check_positive, check_range, fmt

# ---------------------------------------------------------------------------
# Indices
# ---------------------------------------------------------------------------
STATE_NAMES = ("V", "alpha", "beta", "phi", "theta", "psi", "p", "q", "r",
               "north", "east", "h", "thrust")
STATE_UNITS = ("m/s", "rad", "rad", "rad", "rad", "rad", "rad/s", "rad/s", "rad/s",
               "m", "m", "m", "N")
CONTROL_NAMES = ("throttle", "elevator_left", "elevator_right", "aileron_left",
                 "aileron_right", "rudder")
CONTROL_UNITS = ("-", "rad", "rad", "rad", "rad", "rad")
N_STATE = 13
N_CONTROL = 6

_R2D = 180.0 / math.pi
_D2R = math.pi / 180.0


@dataclass
class F16Params:
    """Parameters of the F-16 plant.

    Attributes
    ----------
    xcg : float
        Longitudinal c.g. position, fraction of the mean aerodynamic chord
        (S&L XCG; reference XCGR = 0.35).  Default 0.335: at the approach condition
        (83 m/s, 600 m, level) the short-period pair splits into one unstable real
        root (+0.20 1/s in the (alpha, q) model, as the paper's linear model); see docs/f16.md.
        Allowed [0.05, 0.60].
    ground_effect : bool
        Apply the ground-effect model below one wingspan (default True).
    ground_altitude_m : float
        Height of the ground (runway) above the altitude datum, m (default 0).
    ground_effect_lift_gain : float
        Lift increase at zero height: CL *= 1 + gain (1 - h/b)^2 (default 0.10),
        allowed [0, 0.5].
    oswald_efficiency : float
        Span efficiency used for the induced drag that ground effect removes
        (default 0.8), allowed (0, 1].
    diff_elevator_roll_fraction : float
        Spanwise arm of one horizontal-tail panel's lift over the wingspan b
        (default 0.17: panel centroid about 1.55 m from the centreline, F-16
        horizontal-tail span 5.58 m).  Allowed [0, 0.5].
    engine_tau_s : float
        Engine lag time constant, s (paper Sec. III: 5 s).  Must be > 0.
    engine_momentum : float
        Engine angular momentum along body x, kg m^2/s (S&L HX = 160 slug ft^2/s).
        Allowed >= 0.
    """

    xcg: float = 0.335
    ground_effect: bool = True
    ground_altitude_m: float = 0.0
    ground_effect_lift_gain: float = 0.10
    oswald_efficiency: float = 0.8
    diff_elevator_roll_fraction: float = 0.17
    engine_tau_s: float = 5.0
    engine_momentum: float = d.HX_SI

    def check(self) -> None:
        check_range("xcg", self.xcg, 0.05, 0.60)
        if not isinstance(self.ground_effect, (bool, np.bool_)):
            raise ValueError(f"ground_effect: must be true or false (got {fmt(self.ground_effect)})")
        check_range("ground_altitude_m", self.ground_altitude_m, -500.0, 5000.0)
        check_range("ground_effect_lift_gain", self.ground_effect_lift_gain, 0.0, 0.5)
        check_range("oswald_efficiency", self.oswald_efficiency, 0.0, 1.0, lo_open=True)
        check_range("diff_elevator_roll_fraction", self.diff_elevator_roll_fraction, 0.0, 0.5)
        check_positive("engine_tau_s", self.engine_tau_s)
        check_nonnegative("engine_momentum", self.engine_momentum)

    @property
    def _c(self) -> tuple:
        """The inner loop's per-parameter constants, recomputed when a field they
        depend on changes (the model reads them at every evaluation)."""
        key = (self.diff_elevator_roll_fraction, self.oswald_efficiency)
        cached = self.__dict__.get("_c_cache")
        if cached is None or cached[0] != key:
            cached = (key, _constants(self))
            self.__dict__["_c_cache"] = cached
        return cached[1]


def _constants(p: F16Params) -> tuple:
    """Per-parameter constants of the inner loop (S&L F16 subroutine names)."""
    axx, ayy, azz, axz = d.IXX, d.IYY, d.IZZ, d.IXZ
    xpq = axz * (axx - ayy + azz)
    gam = axx * azz - axz * axz
    xqr = azz * (azz - ayy) + axz * axz
    zpq = (axx - ayy) * axx + axz * axz
    ypr = azz - axx
    # differential-elevator rolling moment per rad of (el_left - el_right)
    cl_diff = p.diff_elevator_roll_fraction * 0.5 * (-d.CZ_EL_PER_DEG) * _R2D
    sigma_b = _mccormick(1.0)
    ar = d.B_M ** 2 / d.S_M2
    return (xpq, gam, xqr, zpq, ypr, cl_diff, sigma_b,
            1.0 / (math.pi * ar * p.oswald_efficiency))


def _mccormick(h_over_b: float) -> float:
    """Induced-drag factor in ground effect (McCormick 1979): (16h/b)^2/(1+(16h/b)^2)."""
    s = (16.0 * h_over_b) ** 2
    return s / (1.0 + s)


# ---------------------------------------------------------------------------
# Table lookups: uniform-grid linear interpolation with linear extrapolation
# from the end intervals, which is what the book's index arithmetic
# (K = INT(S), clamped, L = K + SIGN(1.1, DA)) computes.
# ---------------------------------------------------------------------------
def _tl(table) -> list:
    return np.asarray(table, dtype=float).tolist()


_DAMP = _tl(d.DAMP.T)          # 9 lists of 12
_CX, _CM = _tl(d.CX), _tl(d.CM)
_CZ0 = _tl(d.CZ0)
_CL, _CN = _tl(d.CL), _tl(d.CN)
_DLDA, _DLDR, _DNDA, _DNDR = _tl(d.DLDA), _tl(d.DLDR), _tl(d.DNDA), _tl(d.DNDR)
_TIDL, _TMIL, _TMAX = _tl(d.THRUST_IDLE_LBF), _tl(d.THRUST_MIL_LBF), _tl(d.THRUST_MAX_LBF)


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


def lookup(name: str, *args: float) -> float:
    """One S&L table by name, breakpoints in the book's units (deg, ft, Mach).

    ``lookup("CX", alpha_deg, el_deg)``, ``lookup("CZ0", alpha_deg)``,
    ``lookup("CL", alpha_deg, beta_deg)`` (odd in beta, as the book),
    ``lookup("DLDA", alpha_deg, beta_deg)``, ``lookup("DAMP", alpha_deg, k)``
    (k = 0..8, order of ``data.DAMP_NAMES``),
    ``lookup("THRUST_MIL", alt_ft, mach)``.
    """
    if name == "DAMP":
        i, f = _ia(args[0])
        return _lin(_DAMP[int(args[1])], i, f)
    if name == "CZ0":
        i, f = _ia(args[0])
        return _lin(_CZ0, i, f)
    if name in ("CX", "CM"):
        i, f = _ia(args[0])
        j, g = _i1((args[1] + 24.0) / 12.0, 5)
        return _bil(_CX if name == "CX" else _CM, i, f, j, g)
    if name in ("CL", "CN"):
        i, f = _ia(args[0])
        b = args[1]
        j, g = _i1(abs(b) / 5.0, 7)
        v = _bil(_CL if name == "CL" else _CN, i, f, j, g)
        return v if b >= 0.0 else -v
    if name in ("DLDA", "DLDR", "DNDA", "DNDR"):
        i, f = _ia(args[0])
        j, g = _i1((args[1] + 30.0) / 10.0, 7)
        return _bil({"DLDA": _DLDA, "DLDR": _DLDR, "DNDA": _DNDA, "DNDR": _DNDR}[name],
                    i, f, j, g)
    if name in ("THRUST_IDLE", "THRUST_MIL", "THRUST_MAX"):
        i, f = _i1(args[0] / 10000.0, 6)
        j, g = _i1(args[1] / 0.2, 6)
        t = {"THRUST_IDLE": _TIDL, "THRUST_MIL": _TMIL, "THRUST_MAX": _TMAX}[name]
        return _bil(t, i, f, j, g)
    raise KeyError(name)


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


_LBF = d.LBF
_FT = d.FT


def thrust_command(throttle: float, altitude_m: float, mach: float) -> float:
    """Thrust the engine lag converges to [N]: S&L THRUST(TGEAR(throttle), h, M)."""
    return table_thrust_lbf(tgear(throttle), altitude_m / _FT, mach) * _LBF


# ---------------------------------------------------------------------------
# The model
# ---------------------------------------------------------------------------
from neuroadapt.plants.f16 import atmosphere as _atm  # noqa: E402

_adc = _atm.adc

_MASS = d.MASS_KG
_G = d.G_MPS2
_S, _B, _CBAR = d.S_M2, d.B_M, d.CBAR_M
_IXX, _IYY, _IZZ, _IXZ = d.IXX, d.IYY, d.IZZ, d.IXZ
_XCGR = d.XCG_REF
_CZ_EL = d.CZ_EL_PER_DEG
_CZB = d.CZ_BETA_DEG_SCALE

# Fused rows for ``evaluate``: the same numbers as the tables above, grouped so that
# one index fetches every table that shares the breakpoints.
_CXM = [[(a, b) for a, b in zip(ra, rb)] for ra, rb in zip(_CX, _CM)]
_CLN = [[(a, b) for a, b in zip(ra, rb)] for ra, rb in zip(_CL, _CN)]
_LAT = [[t for t in zip(*rows)] for rows in zip(_DLDA, _DLDR, _DNDA, _DNDR)]
_AROW = [(z,) + tuple(dr) for z, dr in zip(_CZ0, np.asarray(d.DAMP, float).tolist())]
_THR = [[t for t in zip(*rows)] for rows in zip(_TIDL, _TMIL, _TMAX)]
_TG_BREAK, _TG_LOW = d.TGEAR_BREAK, d.TGEAR_LOW_SLOPE
_TG_HIGH, _TG_OFF = d.TGEAR_HIGH_SLOPE, d.TGEAR_HIGH_OFFSET

_ADC_TFAC, _ADC_RHO, _ADC_EXP = _atm._TFAC_PER_M, _atm._RHO_SI, d.ADC_RHO_EXP
_ADC_A, _ADC_STRAT = _atm._A_SI, _atm._STRAT_M
_ADC_T0, _ADC_TSTRAT = d.ADC_T0_R, d.ADC_T_STRAT_R


def evaluate(x, u, wind_ned, params: F16Params):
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
    # One pass, written for speed: every table lookup of the helpers above
    # (``_ia``, ``_i1``, ``_lin``, ``_bil``), ``tgear``, ``table_thrust_lbf`` and
    # ``atmosphere.adc`` is inlined with the same operations in the same order, so the
    # numbers are those of the straightforward code bit for bit
    # (tests/plants/test_f16_speed.py keeps that code as the reference and compares
    # with ==).  Tables that share breakpoints are read through fused rows.
    (vt, alpha, beta, phi, theta, psi, p, q, r, _n, _e, h, thrust) = x
    thtl, el_l, el_r, ail_l, ail_r, rdr = u
    wn, we, wd = wind_ned
    c = params._c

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

    # --- air data (atmosphere.adc)
    tfac = 1.0 - _ADC_TFAC * h
    rho = _ADC_RHO * tfac ** _ADC_EXP
    mach = vta / (_ADC_A * math.sqrt(_ADC_TSTRAT if h >= _ADC_STRAT else _ADC_T0 * tfac))
    qbar = 0.5 * rho * vta * vta

    # --- aerodynamic coefficients (S&L F16 + CX..DNDR, DAMP), degrees inside
    a_deg = alfa * _R2D
    b_deg = bta * _R2D
    el_deg = 0.5 * (el_l + el_r) * _R2D
    ail_deg = 0.5 * (ail_r - ail_l) * _R2D
    rdr_deg = rdr * _R2D

    # indices and fractions (_ia, _i1)
    sx = (a_deg + 10.0) / 5.0
    ia = math.floor(sx + 1e-12)
    if sx - ia < 1e-12:
        sx = float(ia)
    if ia < 0:
        ia = 0
    elif ia > 10:
        ia = 10
    fa = sx - ia
    sx = (el_deg + 24.0) / 12.0
    je = math.floor(sx + 1e-12)
    if sx - je < 1e-12:
        sx = float(je)
    if je < 0:
        je = 0
    elif je > 3:
        je = 3
    ge = sx - je
    sx = abs(b_deg) / 5.0
    jb = math.floor(sx + 1e-12)
    if sx - jb < 1e-12:
        sx = float(jb)
    if jb < 0:
        jb = 0
    elif jb > 5:
        jb = 5
    gb = sx - jb
    sx = (b_deg + 30.0) / 10.0
    jd = math.floor(sx + 1e-12)
    if sx - jd < 1e-12:
        sx = float(jd)
    if jd < 0:
        jd = 0
    elif jd > 5:
        jd = 5
    gd = sx - jd
    ga = 1.0 - fa

    # CX, CM (alpha, el): _bil
    r0, r1 = _CXM[ia], _CXM[ia + 1]
    (x00, m00), (x01, m01) = r0[je], r0[je + 1]
    (x10, m10), (x11, m11) = r1[je], r1[je + 1]
    g1 = 1.0 - ge
    cxt = g1 * (ga * x00 + fa * x10) + ge * (ga * x01 + fa * x11)
    cmt = g1 * (ga * m00 + fa * m10) + ge * (ga * m01 + fa * m11)
    # CL, CN (alpha, |beta|), odd in beta
    r0, r1 = _CLN[ia], _CLN[ia + 1]
    (l00, n00), (l01, n01) = r0[jb], r0[jb + 1]
    (l10, n10), (l11, n11) = r1[jb], r1[jb + 1]
    g1 = 1.0 - gb
    clb = g1 * (ga * l00 + fa * l10) + gb * (ga * l01 + fa * l11)
    cnb = g1 * (ga * n00 + fa * n10) + gb * (ga * n01 + fa * n11)
    # DLDA, DLDR, DNDA, DNDR (alpha, beta)
    r0, r1 = _LAT[ia], _LAT[ia + 1]
    (la00, lr00, na00, nr00), (la01, lr01, na01, nr01) = r0[jd], r0[jd + 1]
    (la10, lr10, na10, nr10), (la11, lr11, na11, nr11) = r1[jd], r1[jd + 1]
    g1 = 1.0 - gd
    dlda = g1 * (ga * la00 + fa * la10) + gd * (ga * la01 + fa * la11)
    dldr = g1 * (ga * lr00 + fa * lr10) + gd * (ga * lr01 + fa * lr11)
    dnda = g1 * (ga * na00 + fa * na10) + gd * (ga * na01 + fa * na11)
    dndr = g1 * (ga * nr00 + fa * nr10) + gd * (ga * nr01 + fa * nr11)
    # CZ0 and the damping derivatives (alpha): _lin
    (z0, dxq0, dyr0, dyp0, dzq0, dlr0, dlp0, dmq0, dnr0, dnp0) = _AROW[ia]
    (z1, dxq1, dyr1, dyp1, dzq1, dlr1, dlp1, dmq1, dnr1, dnp1) = _AROW[ia + 1]

    cyt = -0.02 * b_deg + 0.021 * (ail_deg / 20.0) + 0.086 * (rdr_deg / 30.0)
    czt = (ga * z0 + fa * z1) * (1.0 - (b_deg / _CZB) ** 2) + _CZ_EL * el_deg
    dail = ail_deg / 20.0
    drdr = rdr_deg / 30.0
    sgn = 1.0 if b_deg >= 0.0 else -1.0
    clt = sgn * clb + dlda * dail + dldr * drdr
    cnt = sgn * cnb + dnda * dail + dndr * drdr

    tvt = 0.5 / vta
    b2v = _B * tvt
    cq = _CBAR * q * tvt
    cxt += cq * (ga * dxq0 + fa * dxq1)
    cyt += b2v * ((ga * dyr0 + fa * dyr1) * r + (ga * dyp0 + fa * dyp1) * p)
    czt += cq * (ga * dzq0 + fa * dzq1)
    clt += b2v * ((ga * dlr0 + fa * dlr1) * r + (ga * dlp0 + fa * dlp1) * p)
    dx = _XCGR - params.xcg
    cmt += cq * (ga * dmq0 + fa * dmq1) + czt * dx
    cnt += b2v * ((ga * dnr0 + fa * dnr1) * r + (ga * dnp0 + fa * dnp1) * p) - cyt * dx * _CBAR / _B

    # --- split-surface extension: differential elevator rolling moment
    clt += c[5] * (el_l - el_r)

    # --- ground effect (below one span; no pitching-moment change)
    if params.ground_effect:
        hagl = h - params.ground_altitude_m
        if hagl < _B:
            hb = hagl / _B if hagl > 0.0 else 0.0
            cl_w = -czt * caa + cxt * saa
            dcl = params.ground_effect_lift_gain * (1.0 - hb) ** 2 * cl_w
            dcd = -(c[6] - _mccormick(hb)) * cl_w * cl_w * c[7]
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
    # (tgear, then table_thrust_lbf at (h / FT, mach))
    power = (_TG_LOW * thtl if thtl <= _TG_BREAK else _TG_HIGH * thtl + _TG_OFF)
    sx = (h / _FT) / 10000.0
    i = math.floor(sx + 1e-12)
    if sx - i < 1e-12:
        sx = float(i)
    if i < 0:
        i = 0
    elif i > 4:
        i = 4
    f = sx - i
    sx = mach / 0.2
    j = math.floor(sx + 1e-12)
    if sx - j < 1e-12:
        sx = float(j)
    if j < 0:
        j = 0
    elif j > 4:
        j = 4
    g = sx - j
    r0, r1 = _THR[i], _THR[i + 1]
    (i00, m00, x00), (i01, m01, x01) = r0[j], r0[j + 1]
    (i10, m10, x10), (i11, m11, x11) = r1[j], r1[j + 1]
    gf = 1.0 - f
    g1 = 1.0 - g
    tmil = g1 * (gf * m00 + f * m10) + g * (gf * m01 + f * m11)
    if power < 50.0:
        tidl = g1 * (gf * i00 + f * i10) + g * (gf * i01 + f * i11)
        tcmd = (tidl + (tmil - tidl) * power * 0.02) * _LBF
    else:
        tmax = g1 * (gf * x00 + f * x10) + g * (gf * x01 + f * x11)
        tcmd = (tmil + (tmax - tmil) * (power - 50.0) * 0.02) * _LBF
    thrustdot = (tcmd - thrust) / params.engine_tau_s

    xdot = [vtdot, alphadot, betadot, phidot, thetadot, psidot, pdot, qdot, rdot,
            ndot, edot, hdot, thrustdot]
    nz = -az / _G
    extras = (vta, alfa, bta, qbar, mach, nz, (s1, s2, -sth, s3, s4, s5, s6, s7, s8),
              (uu, vv, ww), (cxt, cyt, czt, clt, cmt, cnt))
    return xdot, extras


def derivatives(x, u, wind_ned, params: F16Params) -> np.ndarray:
    """Time derivative of the F-16 state (S&L Appendix A, F16 subroutine, SI).

    Parameters
    ----------
    x : array (13,)
        State [V m/s, alpha rad, beta rad, phi, theta, psi rad, p, q, r rad/s,
        north m, east m, h m, thrust N].
    u : array (6,)
        Controls [throttle, el_left, el_right, ail_left, ail_right, rudder] (rad).
    wind_ned : array (3,)
        Wind velocity in north-east-down axes [m/s].
    params : F16Params

    Returns
    -------
    xdot : ndarray (13,)
    """
    if isinstance(x, np.ndarray):
        x = x.tolist()
    if isinstance(u, np.ndarray):
        u = u.tolist()
    if isinstance(wind_ned, np.ndarray):
        wind_ned = wind_ned.tolist()
    return np.array(evaluate(x, u, wind_ned, params)[0])


def coefficients(x, u, wind_ned, params: F16Params) -> tuple:
    """Total body-axis coefficients (CX, CY, CZ, Cl, Cm, Cn) at (x, u, wind) [-]."""
    return evaluate(list(map(float, x)), list(map(float, u)),
                    list(map(float, wind_ned)), params)[1][8]


def wind_axes(x, wind_ned, extras) -> tuple:
    """Aerodynamic (air-relative) wind-axes angles (mu, gamma, chi) [rad].

    Wind-axes angles from the body attitude (S&L Sec. 2.4, wind-axes relations;
    Etkin & Reid) for the air-relative velocity with angles (alpha_a, beta_a) and
    the Euler angles (phi, theta)::

        sin g = ca cb sth - sb sph cth - sa cb cph cth
        sin m cos g = sth ca sb + sph cth cb - sa sb cph cth
        cos m cos g = sth sa + ca cph cth

    chi is the heading of the air-relative velocity in NED.
    """
    vta, alfa, bta = extras[0], extras[1], extras[2]
    phi, theta = x[3], x[4]
    ca, sa = math.cos(alfa), math.sin(alfa)
    cb, sb = math.cos(bta), math.sin(bta)
    cph, sph = math.cos(phi), math.sin(phi)
    cth, sth = math.cos(theta), math.sin(theta)
    sg = ca * cb * sth - sb * sph * cth - sa * cb * cph * cth
    gamma = math.asin(max(-1.0, min(1.0, sg)))
    smcg = sth * ca * sb + sph * cth * cb - sa * sb * cph * cth
    cmcg = sth * sa + ca * cph * cth
    mu = math.atan2(smcg, cmcg)
    # air-relative velocity in NED = C_bn^T v_air_body
    (s1, s2, ms, s3, s4, s5, s6, s7, s8) = extras[6]
    uu, vv, ww = extras[7]
    wn, we, wd = wind_ned
    vn = s1 * uu + s3 * vv + s6 * ww - wn
    ve = s2 * uu + s4 * vv + s7 * ww - we
    chi = math.atan2(ve, vn)
    return mu, gamma, chi
