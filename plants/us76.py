"""US Standard Atmosphere 1976, 0-86 km (spec rbv.md Section 2.7).

Geopotential layers with base heights 0/11/20/32/47/51/71/84.852 km and lapse rates
-6.5/0/+1.0/+2.8/0/-2.8/-2.0 K/km; T0 = 288.15 K, p0 = 101 325 Pa,
R = 287.05287 J/(kg K), gamma = 1.4, r0 = 6 356 766 m for the geopotential height
H = r0 h / (r0 + h).  rho = p / (R T), a = sqrt(gamma R T),
g = 9.80665 (r0 / (r0 + h))^2.  Above 86 km the last layer is extended (not used by
the scenarios).

Pure functions of the geometric altitude h [m]; plain floats (called at every
integrator stage).
"""
import math

G0_M_S2 = 9.80665
R_AIR_J_KGK = 287.05287
GAMMA_AIR = 1.4
R0_M = 6356766.0
T0_K = 288.15
P0_PA = 101325.0

_BASE_H_M = (0.0, 11000.0, 20000.0, 32000.0, 47000.0, 51000.0, 71000.0, 84852.0)
_LAPSE_K_M = (-6.5e-3, 0.0, 1.0e-3, 2.8e-3, 0.0, -2.8e-3, -2.0e-3)


def _layer_bases():
    T, p = T0_K, P0_PA
    bases = []
    for i, L in enumerate(_LAPSE_K_M):
        bases.append((_BASE_H_M[i], T, p, L))
        dH = _BASE_H_M[i + 1] - _BASE_H_M[i]
        if L == 0.0:
            p = p * math.exp(-G0_M_S2 * dH / (R_AIR_J_KGK * T))
        else:
            T1 = T + L * dH
            p = p * (T1 / T) ** (-G0_M_S2 / (R_AIR_J_KGK * L))
            T = T1
    return tuple(bases)


_BASES = _layer_bases()


def temperature_pressure(h_m: float):
    """(T [K], p [Pa]) at geometric altitude h [m] (h below 0 uses the first layer)."""
    H = R0_M * h_m / (R0_M + h_m)            # geopotential height [m]
    base = _BASES[0]
    for b in _BASES:
        if H >= b[0]:
            base = b
        else:
            break
    Hb, Tb, pb, L = base
    dH = H - Hb
    if L == 0.0:
        return Tb, pb * math.exp(-G0_M_S2 * dH / (R_AIR_J_KGK * Tb))
    T = Tb + L * dH
    return T, pb * (T / Tb) ** (-G0_M_S2 / (R_AIR_J_KGK * L))


def air_data(h_m: float):
    """(rho [kg/m^3], speed of sound a [m/s], gravity g [m/s^2]) at altitude h [m]."""
    T, p = temperature_pressure(h_m)
    r = R0_M / (R0_M + h_m)
    return p / (R_AIR_J_KGK * T), math.sqrt(GAMMA_AIR * R_AIR_J_KGK * T), G0_M_S2 * r * r


def density(h_m: float) -> float:
    return air_data(h_m)[0]


def speed_of_sound(h_m: float) -> float:
    return air_data(h_m)[1]


def gravity(h_m: float) -> float:
    return air_data(h_m)[2]
