"""NASA winged-cone aerodynamic model in curve-fit form (spec rbv.md Section 2).

Source: Shaughnessy, Pinckney, McMinn et al., "Hypersonic Vehicle Simulation Model:
Winged-Cone Configuration", NASA TM-102610 (1990), in the polynomial form of
Keshmiri, Colgren & Mirmirani (AIAA 2005-6257, AIAA 2007-6626).  Numbers copied from
the spec's Section 2.4 (primary: GitHub shizhuozhang/winged-cone-HFV-model-YkZ,
commit 9debf736, funC_*.m); the variants of Section 2.6 are deliberately NOT used.

Arguments: ``M`` Mach, ``A`` = alpha in DEGREES, deflections ``d`` in DEGREES, ``b_``
= beta in RADIANS, rates p, q, r in rad/s (reading A12), V in m/s.  The increments are
evaluated also at zero deflection (A14).  Validity: 3 <= M <= 24, -1 <= A <= 12 deg;
``coefficients`` clamps M and A to that box (the state itself is never clamped) and
reports whether it had to (the "fit-range exceeded" flag of Section 2.5).

Plain-float Python: the plant calls this at every integrator stage.
"""
import math

# geometry (spec Table 2.2)
S_REF_M2 = 334.73
B_REF_M = 18.288
C_REF_M = 24.384

MACH_MIN, MACH_MAX = 3.0, 24.0
ALPHA_MIN_DEG, ALPHA_MAX_DEG = -1.0, 12.0


# ---------------------------------------------------------------- lift
def CLa(M, A):
    AM = A * M
    return (-8.19e-2 + 4.70e-2 * M + 1.86e-2 * A - 4.73e-4 * AM - 9.19e-3 * M**2
            - 1.52e-4 * A**2 + 5.99e-7 * AM**2 + 7.74e-4 * M**3 + 4.08e-6 * A**3
            - 2.93e-5 * M**4 - 3.91e-7 * A**4 + 4.12e-7 * M**5 + 1.30e-8 * A**5)


def CLde(M, A, d):
    return (-1.45e-5 + 1.01e-4 * A + 7.10e-6 * M + 4.70e-6 * A * M - 4.14e-4 * d
            - 3.51e-6 * A * d + 8.72e-6 * M * d - 1.70e-7 * A * M * d)


# ---------------------------------------------------------------- drag
def CDa(M, A):
    AM = A * M
    return (8.717e-2 - 3.307e-2 * M + 3.179e-3 * A - 1.250e-4 * AM + 5.036e-3 * M**2
            - 1.100e-3 * A**2 + 1.405e-7 * AM**2 - 3.658e-4 * M**3 + 3.175e-4 * A**3
            + 1.274e-5 * M**4 - 2.985e-5 * A**4 - 1.705e-7 * M**5 + 9.766e-7 * A**5)


def CDde(M, A, d):
    return (4.5548e-4 + 2.5411e-5 * A - 1.1436e-4 * M + 3.2187e-6 * A**2 + 3.0140e-6 * M**2
            - 3.6417e-5 * d - 5.3015e-7 * A * M * d + 6.9629e-6 * d**2
            + 2.1026e-12 * (A * M * d)**2)


def CDdr(M, A, d):
    return (7.50e-4 - 2.29e-5 * A - 9.69e-5 * M + 8.76e-7 * A**2 + 2.70e-6 * M**2
            - 1.83e-6 * d + 9.13e-9 * A * M * d + 1.97e-6 * d**2 - 1.77e-11 * (A * M * d)**2)


# ---------------------------------------------------------------- side force
def CYb(M, A):
    AM = A * M
    return (-2.9253e-1 * M + 2.8803e-3 * A - 2.8943e-4 * AM + 5.4822e-2 * M**2
            + 7.3535e-4 * A**2 - 4.6490e-9 * (A * M**2)**2 - 2.0675e-8 * (A**2 * M)**2
            + 4.6205e-6 * AM**2 + 2.6144e-11 * (A**2 * M**2)**2 - 4.3203e-3 * M**3
            - 3.7405e-4 * A**3 + 1.5495e-4 * M**4 + 2.8183e-5 * A**4 - 2.0829e-6 * M**5
            - 5.2083e-7 * A**5)


def CYde(M, A, d):
    return (-1.02e-6 - 1.12e-7 * A + 4.48e-7 * M + 2.82e-9 * A**2 - 2.36e-8 * M**2
            + 2.27e-7 * d + 4.11e-9 * A * M * d - 5.04e-8 * d**2 + 4.5e-14 * (A * M * d)**2)


def CYdr(M, A, d):
    return (-1.43e-18 + 4.86e-20 * A + 1.86e-19 * M + 3.84e-4 * d - 1.17e-5 * A * d
            - 1.07e-5 * M * d + 2.60e-7 * A * M * d)


# ---------------------------------------------------------------- rolling moment
def Clb(M, A):
    AM = A * M
    return (-1.402e-1 + 3.326e-2 * M - 7.590e-4 * A + 8.596e-6 * AM - 3.794e-3 * M**2
            + 2.354e-6 * A**2 - 1.044e-8 * AM**2 + 2.219e-4 * M**3 - 8.964e-18 * A**3
            - 6.462e-6 * M**4 + 3.803e-19 * A**4 + 7.419e-8 * M**5 - 3.353e-21 * A**5)


def Clde(M, A, d):
    return (3.570e-4 - 9.569e-5 * A - 3.598e-5 * M + 4.950e-6 * A**2 + 1.411e-6 * M**2
            + 1.170e-4 * d + 2.794e-8 * A * M * d - 1.160e-6 * d**2 - 4.641e-11 * (A * M * d)**2)


def Cldr(M, A, d):
    return (-5.0103e-19 + 6.2723e-20 * A + 2.3418e-20 * M - 3.4201e-21 * A * M
            + 1.1441e-4 * d - 2.6824e-6 * A * d - 3.5496e-6 * M * d + 5.5547e-8 * A * M * d)


def Clp(M, A):
    AM = A * M
    return (-2.99e-1 + 7.47e-2 * M + 1.38e-3 * A - 8.78e-5 * AM - 9.13e-3 * M**2
            - 2.04e-4 * A**2 - 1.52e-7 * AM**2 + 5.73e-4 * M**3 - 3.86e-5 * A**3
            - 1.79e-5 * M**4 + 4.21e-6 * A**4 + 2.20e-7 * M**5 - 1.15e-7 * A**5)


def Clr(M, A):
    AM = A * M
    return (3.82e-1 - 1.06e-1 * M + 1.94e-3 * A - 8.15e-5 * AM + 1.45e-2 * M**2
            - 9.76e-6 * A**2 + 4.49e-8 * AM**2 - 1.02e-3 * M**3 - 2.70e-7 * A**3
            + 3.56e-5 * M**4 + 3.19e-8 * A**4 - 4.81e-7 * M**5 - 1.06e-9 * A**5)


# ---------------------------------------------------------------- pitching moment
def Cma(M, A):
    AM = A * M
    return (-2.192e-2 + 7.739e-3 * M - 2.260e-3 * A + 1.808e-4 * AM - 8.849e-4 * M**2
            + 2.616e-4 * A**2 - 2.880e-7 * AM**2 + 4.617e-5 * M**3 - 7.887e-5 * A**3
            - 1.143e-6 * M**4 + 8.288e-6 * A**4 + 1.082e-8 * M**5 - 2.789e-7 * A**5)


def Cmde(M, A, d):
    return (-5.67e-5 - 6.59e-5 * A - 1.51e-6 * M - 4.46e-6 * A * M + 2.89e-4 * d
            + 4.48e-6 * A * d - 5.87e-6 * M * d + 9.72e-8 * A * M * d)


def Cmdr(M, A, d):
    return (-2.79e-5 * A - 5.89e-8 * A**2 + 1.58e-3 * M**2 + 6.42e-8 * A**3 - 6.69e-4 * M**3
            - 2.10e-8 * A**4 + 1.05e-4 * M**4 + 3.14e-9 * A**5 - 7.74e-6 * M**5
            - 2.18e-10 * A**6 + 2.70e-7 * M**6 + 5.74e-12 * A**7 - 3.58e-9 * M**7
            + 1.43e-7 * d**4 - 4.77e-22 * d**5 - 3.38e-10 * d**6 + 2.63e-24 * d**7)


def Cmq(M, A):
    AM = A * M
    return (-1.36 + 3.86e-1 * M + 7.85e-4 * A + 1.40e-4 * AM - 5.42e-2 * M**2
            + 2.36e-3 * A**2 - 1.95e-6 * AM**2 + 3.80e-3 * M**3 - 1.48e-3 * A**3
            - 1.30e-4 * M**4 + 1.69e-4 * A**4 + 1.71e-6 * M**5 - 5.93e-6 * A**5)


# ---------------------------------------------------------------- yawing moment
def Cnb(M, A):
    AM = A * M
    return (6.998e-4 * A + 5.9115e-2 * M - 7.525e-5 * AM + 2.516e-4 * A**2
            - 1.4824e-2 * M**2 - 2.1924e-7 * AM**2 - 1.0777e-4 * A**3 + 1.2692e-3 * M**3
            + 1.0707e-8 * AM**3 + 9.4989e-6 * A**4 - 4.7098e-5 * M**4 - 5.5472e-11 * AM**4
            - 2.5953e-7 * A**5 + 6.4284e-7 * M**5 + 8.5863e-14 * AM**5)


def Cnde(M, A, d):
    return (2.10e-4 + 1.83e-5 * A - 3.56e-5 * M - 6.39e-7 * A**2 + 8.16e-7 * M**2
            - 1.30e-5 * d - 8.93e-8 * A * M * d + 1.97e-6 * d**2 + 1.41e-11 * (A * M * d)**2)


def Cndr(M, A, d):
    return (2.85e-18 - 3.59e-19 * A - 1.26e-19 * M + 1.57e-20 * A * M - 5.28e-4 * d
            + 1.39e-5 * A * d + 1.65e-5 * M * d - 3.13e-7 * A * M * d)


def Cnp(M, A):
    return (3.68e-1 - 9.79e-2 * M + 7.61e-16 * A + 1.24e-2 * M**2 - 4.64e-16 * A**2
            - 8.05e-4 * M**3 + 1.01e-16 * A**3 + 2.57e-5 * M**4 - 9.18e-18 * A**4
            - 3.20e-7 * M**5 + 2.96e-19 * A**5)


def Cnr(M, A):
    AM = A * M
    return (-2.41 + 5.96e-1 * M - 2.74e-3 * A + 2.09e-4 * AM - 7.57e-2 * M**2
            + 1.15e-3 * A**2 - 6.53e-8 * AM**2 + 4.90e-3 * M**3 - 3.87e-4 * A**3
            - 1.57e-4 * M**4 + 3.60e-5 * A**4 + 1.96e-6 * M**5 - 1.18e-6 * A**5)


# ---------------------------------------------------------------- build-up (Section 2.3)
def coefficients(mach, alpha_rad, beta_rad, p, q, r, V, dR_deg=0.0, dL_deg=0.0, dr_deg=0.0,
                 clamp=True):
    """Total coefficients (CL, CD, CY, Cl, Cm, Cn) and the fit-range flag.

    Returns ``(CL, CD, CY, Cl, Cm, Cn, out_of_range)``; ``out_of_range`` is True when M
    or alpha had to be clamped into [3, 24] x [-1, 12] deg (only if ``clamp``).
    """
    M = mach
    A = math.degrees(alpha_rad)
    out = False
    if clamp:
        if M < MACH_MIN or M > MACH_MAX:
            M = min(max(M, MACH_MIN), MACH_MAX)
            out = True
        if A < ALPHA_MIN_DEG or A > ALPHA_MAX_DEG:
            A = min(max(A, ALPHA_MIN_DEG), ALPHA_MAX_DEG)
            out = True
    b_ = beta_rad
    kb = B_REF_M / (2.0 * V)
    kc = C_REF_M / (2.0 * V)
    CL = CLa(M, A) + CLde(M, A, dR_deg) + CLde(M, A, dL_deg)
    CD = CDa(M, A) + CDde(M, A, dR_deg) + CDde(M, A, dL_deg) + CDdr(M, A, dr_deg)
    CY = CYb(M, A) * b_ + CYde(M, A, dR_deg) - CYde(M, A, dL_deg) + CYdr(M, A, dr_deg)
    Cl = (Clb(M, A) * b_ + Clde(M, A, dR_deg) - Clde(M, A, dL_deg) + Cldr(M, A, dr_deg)
          + Clp(M, A) * p * kb + Clr(M, A) * r * kb)
    Cm = (Cma(M, A) + Cmde(M, A, dR_deg) + Cmde(M, A, dL_deg) + Cmdr(M, A, dr_deg)
          + Cmq(M, A) * q * kc)
    Cn = (Cnb(M, A) * b_ + Cnde(M, A, dR_deg) - Cnde(M, A, dL_deg) + Cndr(M, A, dr_deg)
          + Cnp(M, A) * p * kb + Cnr(M, A) * r * kb)
    return CL, CD, CY, Cl, Cm, Cn, out


def coefficients_zero_deflection(mach, alpha_rad, beta_rad, p, q, r, V):
    """Same as ``coefficients`` with all surfaces at 0 (the default set-up, spec 3.5);
    the antisymmetric increments cancel, the symmetric ones count twice.  The same
    polynomials with the powers computed once (about twice as fast; the tests check it
    against ``coefficients``)."""
    M = mach
    A = alpha_rad * 57.29577951308232
    out = False
    if M < MACH_MIN or M > MACH_MAX:
        M = min(max(M, MACH_MIN), MACH_MAX)
        out = True
    if A < ALPHA_MIN_DEG or A > ALPHA_MAX_DEG:
        A = min(max(A, ALPHA_MIN_DEG), ALPHA_MAX_DEG)
        out = True
    b_ = beta_rad
    M2 = M * M
    M3 = M2 * M
    M4 = M3 * M
    M5 = M4 * M
    A2 = A * A
    A3 = A2 * A
    A4 = A3 * A
    A5 = A4 * A
    AM = A * M
    AM2 = AM * AM
    kb = B_REF_M / (2.0 * V)
    kc = C_REF_M / (2.0 * V)
    CL = (-8.19e-2 + 4.70e-2 * M + 1.86e-2 * A - 4.73e-4 * AM - 9.19e-3 * M2
          - 1.52e-4 * A2 + 5.99e-7 * AM2 + 7.74e-4 * M3 + 4.08e-6 * A3
          - 2.93e-5 * M4 - 3.91e-7 * A4 + 4.12e-7 * M5 + 1.30e-8 * A5
          + 2.0 * (-1.45e-5 + 1.01e-4 * A + 7.10e-6 * M + 4.70e-6 * AM))
    CD = (8.717e-2 - 3.307e-2 * M + 3.179e-3 * A - 1.250e-4 * AM + 5.036e-3 * M2
          - 1.100e-3 * A2 + 1.405e-7 * AM2 - 3.658e-4 * M3 + 3.175e-4 * A3
          + 1.274e-5 * M4 - 2.985e-5 * A4 - 1.705e-7 * M5 + 9.766e-7 * A5
          + 2.0 * (4.5548e-4 + 2.5411e-5 * A - 1.1436e-4 * M + 3.2187e-6 * A2 + 3.0140e-6 * M2)
          + (7.50e-4 - 2.29e-5 * A - 9.69e-5 * M + 8.76e-7 * A2 + 2.70e-6 * M2))
    A2M = A2 * M
    AM_2 = A * M2
    CYb_ = (-2.9253e-1 * M + 2.8803e-3 * A - 2.8943e-4 * AM + 5.4822e-2 * M2
            + 7.3535e-4 * A2 - 4.6490e-9 * AM_2 * AM_2 - 2.0675e-8 * A2M * A2M
            + 4.6205e-6 * AM2 + 2.6144e-11 * AM2 * AM2 - 4.3203e-3 * M3
            - 3.7405e-4 * A3 + 1.5495e-4 * M4 + 2.8183e-5 * A4 - 2.0829e-6 * M5
            - 5.2083e-7 * A5)
    CY = CYb_ * b_ + (-1.43e-18 + 4.86e-20 * A + 1.86e-19 * M)
    Clb_ = (-1.402e-1 + 3.326e-2 * M - 7.590e-4 * A + 8.596e-6 * AM - 3.794e-3 * M2
            + 2.354e-6 * A2 - 1.044e-8 * AM2 + 2.219e-4 * M3 - 8.964e-18 * A3
            - 6.462e-6 * M4 + 3.803e-19 * A4 + 7.419e-8 * M5 - 3.353e-21 * A5)
    Clp_ = (-2.99e-1 + 7.47e-2 * M + 1.38e-3 * A - 8.78e-5 * AM - 9.13e-3 * M2
            - 2.04e-4 * A2 - 1.52e-7 * AM2 + 5.73e-4 * M3 - 3.86e-5 * A3
            - 1.79e-5 * M4 + 4.21e-6 * A4 + 2.20e-7 * M5 - 1.15e-7 * A5)
    Clr_ = (3.82e-1 - 1.06e-1 * M + 1.94e-3 * A - 8.15e-5 * AM + 1.45e-2 * M2
            - 9.76e-6 * A2 + 4.49e-8 * AM2 - 1.02e-3 * M3 - 2.70e-7 * A3
            + 3.56e-5 * M4 + 3.19e-8 * A4 - 4.81e-7 * M5 - 1.06e-9 * A5)
    Cl = (Clb_ * b_ + (-5.0103e-19 + 6.2723e-20 * A + 2.3418e-20 * M - 3.4201e-21 * AM)
          + (Clp_ * p + Clr_ * r) * kb)
    A6 = A5 * A
    A7 = A6 * A
    M6 = M5 * M
    M7 = M6 * M
    Cm = (-2.192e-2 + 7.739e-3 * M - 2.260e-3 * A + 1.808e-4 * AM - 8.849e-4 * M2
          + 2.616e-4 * A2 - 2.880e-7 * AM2 + 4.617e-5 * M3 - 7.887e-5 * A3
          - 1.143e-6 * M4 + 8.288e-6 * A4 + 1.082e-8 * M5 - 2.789e-7 * A5
          + 2.0 * (-5.67e-5 - 6.59e-5 * A - 1.51e-6 * M - 4.46e-6 * AM)
          + (-2.79e-5 * A - 5.89e-8 * A2 + 1.58e-3 * M2 + 6.42e-8 * A3 - 6.69e-4 * M3
             - 2.10e-8 * A4 + 1.05e-4 * M4 + 3.14e-9 * A5 - 7.74e-6 * M5
             - 2.18e-10 * A6 + 2.70e-7 * M6 + 5.74e-12 * A7 - 3.58e-9 * M7)
          + (-1.36 + 3.86e-1 * M + 7.85e-4 * A + 1.40e-4 * AM - 5.42e-2 * M2
             + 2.36e-3 * A2 - 1.95e-6 * AM2 + 3.80e-3 * M3 - 1.48e-3 * A3
             - 1.30e-4 * M4 + 1.69e-4 * A4 + 1.71e-6 * M5 - 5.93e-6 * A5) * q * kc)
    AM3 = AM2 * AM
    Cnb_ = (6.998e-4 * A + 5.9115e-2 * M - 7.525e-5 * AM + 2.516e-4 * A2
            - 1.4824e-2 * M2 - 2.1924e-7 * AM2 - 1.0777e-4 * A3 + 1.2692e-3 * M3
            + 1.0707e-8 * AM3 + 9.4989e-6 * A4 - 4.7098e-5 * M4 - 5.5472e-11 * AM3 * AM
            - 2.5953e-7 * A5 + 6.4284e-7 * M5 + 8.5863e-14 * AM3 * AM2)
    Cnp_ = (3.68e-1 - 9.79e-2 * M + 7.61e-16 * A + 1.24e-2 * M2 - 4.64e-16 * A2
            - 8.05e-4 * M3 + 1.01e-16 * A3 + 2.57e-5 * M4 - 9.18e-18 * A4
            - 3.20e-7 * M5 + 2.96e-19 * A5)
    Cnr_ = (-2.41 + 5.96e-1 * M - 2.74e-3 * A + 2.09e-4 * AM - 7.57e-2 * M2
            + 1.15e-3 * A2 - 6.53e-8 * AM2 + 4.90e-3 * M3 - 3.87e-4 * A3
            - 1.57e-4 * M4 + 3.60e-5 * A4 + 1.96e-6 * M5 - 1.18e-6 * A5)
    Cn = (Cnb_ * b_ + (2.85e-18 - 3.59e-19 * A - 1.26e-19 * M + 1.57e-20 * AM)
          + (Cnp_ * p + Cnr_ * r) * kb)
    return CL, CD, CY, Cl, Cm, Cn, out
