"""Linear models of the F-16 about a trim: full 13-state and short period.

``derivatives`` is a compiled float function (fast, not AutoDiff-convertible), so the
Jacobians are central differences of ``model.derivatives`` with per-variable
steps ``h_i = rel_step * max(|x_i|, floor_i)``.  The short-period model is the
(alpha, q) block of A and the (alpha, q) x (el_left, el_right) block of B,
the form of the paper's Sec. II.E linear model.

``coefficient_derivatives`` are the non-dimensional stability and control derivatives
of ``model.coefficients`` at a trim (central differences), and ``nn1_terms`` the nine
fixed factors of the landing NN1's linear-inversion inputs built from them (paper 000,
spec R2).
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from neuroadapt.plants.f16 import data as d
from neuroadapt.plants.f16 import model as m
from neuroadapt.plants.f16.atmosphere import adc
from neuroadapt.plants.f16.trim import TrimResult

# absolute step floors per state / control (units of each variable)
_X_FLOOR = np.array([1.0, 1e-2, 1e-2, 1e-2, 1e-2, 1e-2, 1e-2, 1e-2, 1e-2, 1.0, 1.0, 1.0, 100.0])
_U_FLOOR = np.array([1e-2, 1e-2, 1e-2, 1e-2, 1e-2, 1e-2])
SP_STATES = (1, 7)       # alpha, q
SP_INPUTS = (1, 2)       # elevator_left, elevator_right


@dataclass(frozen=True)
class LinearModel:
    """xdot ~= A (x - x0) + B (u - u0) (+ E (w - w0) for the wind)."""

    A: np.ndarray      # (13, 13)
    B: np.ndarray      # (13, 6)
    E: np.ndarray      # (13, 3) wind
    x0: np.ndarray
    u0: np.ndarray

    def short_period(self) -> tuple[np.ndarray, np.ndarray]:
        """(A_sp 2x2, B_sp 2x2): states (alpha rad, q rad/s), inputs (el_left, el_right) rad."""
        i = np.array(SP_STATES)
        return self.A[np.ix_(i, i)].copy(), self.B[np.ix_(i, np.array(SP_INPUTS))].copy()


def jacobians(x0, u0, w0, params: m.F16Params, rel_step: float = 1e-6):
    """Central-difference Jacobians of ``derivatives`` w.r.t. x, u and wind."""
    x0 = np.asarray(x0, float)
    u0 = np.asarray(u0, float)
    w0 = np.asarray(w0, float)

    def jac(f, z0, floor):
        cols = []
        for i in range(z0.size):
            h = rel_step * max(abs(z0[i]), floor[i])
            zp = z0.copy()
            zm = z0.copy()
            zp[i] += h
            zm[i] -= h
            cols.append((f(zp) - f(zm)) / (2.0 * h))
        return np.column_stack(cols)

    A = jac(lambda z: m.derivatives(z, u0, w0, params), x0, _X_FLOOR)
    B = jac(lambda z: m.derivatives(x0, z, w0, params), u0, _U_FLOOR)
    E = jac(lambda z: m.derivatives(x0, u0, z, params), w0, np.ones(3))
    return A, B, E


def linearize(trim: TrimResult, params: m.F16Params, rel_step: float = 1e-6) -> LinearModel:
    """Linear model about a trim (zero wind)."""
    A, B, E = jacobians(trim.state, trim.controls, np.zeros(3), params, rel_step)
    return LinearModel(A=A, B=B, E=E, x0=trim.state.copy(), u0=trim.controls.copy())


#: The paper's short-period model (Sec. II.E): states alpha [rad], q [rad/s];
#: inputs left/right elevator [rad].
PAPER_A = np.array([[-0.6485, 0.8883], [0.8122, -0.6491]])
PAPER_B = np.array([[-0.0470, -0.0470], [-1.7134, -1.7134]])


def coefficient_derivatives(trim: TrimResult, params: m.F16Params, step: float = 1e-5) -> dict:
    """Central differences of ``model.coefficients`` at ``trim`` (zero wind): per rad,
    rate derivatives non-dimensional (times 2V/cbar or 2V/b), the surfaces as the
    symmetric S&L equivalents (aileron: ail_r = -ail_l; elevator: both panels).

    Keys Clda, Cmde, Cndr, Cma, Cmq, Clp, Cnr, Clb, Cnb, and the trim's ``qbar`` [Pa]
    and ``V`` [m/s].
    """
    x0 = np.array(trim.state, float)
    u0 = np.array(trim.controls, float)
    w0 = [0.0, 0.0, 0.0]
    V = x0[0]
    h = step

    def coef(dx=None, du=None):
        x = x0.copy()
        u = u0.copy()
        if dx:
            for i, v in dx.items():
                x[i] += v
        if du:
            for i, v in du.items():
                u[i] += v
        return np.array(m.coefficients(x, u, w0, params))

    def dd(fx, idx):
        return (fx(h)[idx] - fx(-h)[idx]) / (2 * h)

    CL, CM, CN = 3, 4, 5
    out = {
        "Clda": dd(lambda s: coef(du={3: -s, 4: s}), CL),
        "Cmde": dd(lambda s: coef(du={1: s, 2: s}), CM),
        "Cndr": dd(lambda s: coef(du={5: s}), CN),
        "Cma": dd(lambda s: coef(dx={1: s}), CM),
        "Cmq": dd(lambda s: coef(dx={7: s}), CM) * 2 * V / d.CBAR_M,
        "Clp": dd(lambda s: coef(dx={6: s}), CL) * 2 * V / d.B_M,
        "Cnr": dd(lambda s: coef(dx={8: s}), CN) * 2 * V / d.B_M,
        "Clb": dd(lambda s: coef(dx={2: s}), CL),
        "Cnb": dd(lambda s: coef(dx={2: s}), CN),
    }
    out["qbar"] = adc(x0[11], V)[2]
    out["V"] = V
    return out


def nn1_terms(dv: dict) -> list:
    """The nine fixed factors of NN1's inputs (paper 000 eq. (9), spec R2) from the
    derivatives ``dv`` of ``coefficient_derivatives``:

    [I_xx/(S b C_lda), I_yy/(S cbar C_mde), I_zz/(S b C_ndr), -C_ma/C_mde,
     -C_mq cbar/(2 C_mde), -C_lp b/(2 C_lda), -C_nr b/(2 C_ndr), -C_lb/C_lda, -C_nb/C_ndr].
    """
    S, b, c = d.S_M2, d.B_M, d.CBAR_M
    return [d.IXX / (S * b * dv["Clda"]), d.IYY / (S * c * dv["Cmde"]),
            d.IZZ / (S * b * dv["Cndr"]), -dv["Cma"] / dv["Cmde"],
            -dv["Cmq"] * c / (2 * dv["Cmde"]), -dv["Clp"] * b / (2 * dv["Clda"]),
            -dv["Cnr"] * b / (2 * dv["Cndr"]), -dv["Clb"] / dv["Clda"],
            -dv["Cnb"] / dv["Cndr"]]
