"""Stevens & Lewis air-data computer (subroutine ADC, Appendix A), SI interface.

The book's ADC (feet, slugs, Rankine) is::

    TFAC = 1 - 0.703e-5 * ALT
    T    = 519 * TFAC            (T = 390 above 35 000 ft)
    RHO  = 2.377e-3 * TFAC**4.14
    MACH = VT / sqrt(1.4 * 1716.3 * T)
    QBAR = 0.5 * RHO * VT**2
    PS   = 1715 * RHO * T

This module evaluates exactly that model and converts to SI at the boundary, so
the F-16 trim numbers of the book are reproduced to the printed digits.  It is
an approximation of the 1976 standard atmosphere below 35 000 ft (density within
about 0.5 %), not the standard atmosphere itself.
"""
from __future__ import annotations

import math

import numpy as np

from neuroadapt.compiled import njit
from neuroadapt.plants.f16 import data as d

_FT = d.FT
_RHO_SI = d.ADC_RHO0_SLUGFT3 * d.SLUG_FT3
_A_SI = math.sqrt(d.ADC_GAMMA_R) * _FT        # m/s per sqrt(Rankine)
_PS_SI = d.ADC_PS_R * d.PSF / d.SLUG_FT3      # Pa per (kg/m^3 * Rankine)
_STRAT_M = d.ADC_STRAT_FT * _FT
_TFAC_PER_M = d.ADC_TFAC_PER_FT / _FT

#: The ADC's constants in SI, in the order ``air_data`` unpacks them: TFAC per m,
#: sea-level density kg/m^3, density exponent, speed of sound m/s per sqrt(R),
#: T0 R, stratosphere T R, stratosphere altitude m, static pressure Pa per (kg/m^3 R).
#: An argument of the compiled law, not a global it reads: numba freezes globals when
#: it compiles and keys its disk cache on this file, so a number changed in data.py
#: must arrive as an argument.
CONSTANTS = np.array([_TFAC_PER_M, _RHO_SI, d.ADC_RHO_EXP, _A_SI, d.ADC_T0_R,
                      d.ADC_T_STRAT_R, _STRAT_M, _PS_SI])


@njit
def air_data(altitude_m, airspeed_mps, k):
    """(rho kg/m^3, Mach, qbar Pa, ps Pa) of the S&L ADC (module docstring); ``k`` is
    ``CONSTANTS``."""
    tfac_per_m, rho0, rho_exp, a_per_sqrt_r, t0_r, t_strat_r, h_strat_m, ps_per = k
    tfac = 1.0 - tfac_per_m * altitude_m
    t_r = t_strat_r if altitude_m >= h_strat_m else t0_r * tfac
    rho = rho0 * tfac ** rho_exp
    mach = airspeed_mps / (a_per_sqrt_r * math.sqrt(t_r))
    qbar = 0.5 * rho * airspeed_mps * airspeed_mps
    ps = ps_per * rho * t_r
    return rho, mach, qbar, ps


def adc(altitude_m: float, airspeed_mps: float) -> tuple[float, float, float, float]:
    """Air data from altitude and true airspeed (S&L Appendix A, ADC).

    Parameters
    ----------
    altitude_m : float
        Geometric altitude above sea level [m].  Valid for 0 .. 15 240 m (50 000 ft);
        the formula is applied outside that range as well (no clamping, as the book).
    airspeed_mps : float
        True airspeed [m/s].

    Returns
    -------
    rho : float
        Air density [kg/m^3].
    mach : float
        Mach number [-].
    qbar : float
        Dynamic pressure [Pa].
    ps : float
        Static pressure [Pa].
    """
    return air_data(float(altitude_m), float(airspeed_mps), CONSTANTS)
