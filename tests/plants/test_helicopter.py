"""Helicopter attitude plant of paper 003, (59)-(61)."""
import math

import numpy as np
import pytest
from pydrake.systems.framework import DiagramBuilder

from neuroadapt.plants import helicopter as heli


def test_ports_and_sizes():
    plant = heli.HelicopterPlant()
    assert plant.GetInputPort("v_c").size() == 3
    assert plant.GetInputPort("delayed_rates").size() == 6
    for name, n in (("state", 6), ("attitude", 3), ("rates", 3), ("lumped_disturbance", 3)):
        assert plant.GetOutputPort(name).size() == n
    assert plant.num_continuous_states() == 6


def test_A_invertible_and_hover_trim_by_hand():
    p = heli.HelicopterParams()
    A, B = heli.rotor_matrices(p)
    T_R = 8.2 * 9.81
    G_R = 0.004452 * T_R ** 1.5 + 0.6304
    K = 52.0 + 0.235 * T_R
    assert abs(np.linalg.det(A) - 0.91 * (-G_R ** 2 - K ** 2)) < 1e-9
    v = heli.hover_trim(p)
    # yaw row: -x_T T_T - G_R = 0 -> T_T = G_R / 0.91 ; pitch row: K a + G_R b = 0
    assert abs(v[2] - G_R / 0.91) < 1e-12
    assert abs(K * v[0] + G_R * v[1]) < 1e-12
    assert 3.0 < v[2] < 8.0 and abs(v[0]) < 0.01 and abs(v[1]) < 0.01


def _rot(att):
    phi, th, psi = att
    cx, sx, cy, sy, cz, sz = (math.cos(phi), math.sin(phi), math.cos(th), math.sin(th),
                              math.cos(psi), math.sin(psi))
    Rx = np.array([[1, 0, 0], [0, cx, -sx], [0, sx, cx]])
    Ry = np.array([[cy, 0, sy], [0, 1, 0], [-sy, 0, cy]])
    Rz = np.array([[cz, -sz, 0], [sz, cz, 0], [0, 0, 1]])
    return Rz @ Ry @ Rx


def test_euler_rates_match_rotation_matrix_derivative():
    """R_wb^T d/dt R_wb = skew(Omega) for Theta_dot = R(Theta) Omega (independent check of (60))."""
    att = np.array([0.4, -0.3, 1.1])
    om = np.array([0.7, -0.2, 0.5])
    att_dot = heli.euler_rate_matrix(att) @ om
    h = 1e-6
    Rdot = (_rot(att + h * att_dot) - _rot(att - h * att_dot)) / (2 * h)
    S = _rot(att).T @ Rdot
    assert np.allclose([S[2, 1], S[0, 2], S[1, 0]], om, atol=1e-7)


def test_leaf_system_matches_pure_derivatives_and_rest_at_trim():
    p = heli.HelicopterParams()
    plant = heli.HelicopterPlant(p)
    ctx = plant.CreateDefaultContext()
    x = np.array([0.2, -0.1, 0.3, 0.5, -0.4, 0.2])
    u = np.array([0.01, -0.02, 5.0])
    dr = np.array([0.1, 0.2, -0.3, 0.4, -0.5, 0.6])
    ctx.SetTime(1.3)
    plant.set_state(ctx, x)
    plant.GetInputPort("v_c").FixValue(ctx, u)
    plant.GetInputPort("delayed_rates").FixValue(ctx, dr)
    xdot = plant.EvalTimeDerivatives(ctx).CopyToVector()
    assert np.allclose(xdot, heli.derivatives(x, u, 1.3, dr, p), atol=1e-12)
    lumped = plant.GetOutputPort("lumped_disturbance").Eval(ctx)
    assert np.allclose(lumped, dr[:3] ** 2 + np.sin(0.1 * dr[3:]) + 2 * math.sin(2 * 1.3 + 0.6))
    # at rest, trim input, no disturbance: no motion
    q = heli.HelicopterParams(disturbance_amplitude_N_m=0.0)
    assert np.allclose(heli.derivatives(np.zeros(6), heli.hover_trim(q), 0.0, np.zeros(6), q), 0,
                       atol=1e-12)


def test_bad_parameters_name_the_field():
    with pytest.raises(ValueError, match="inertia_kg_m2"):
        heli.HelicopterPlant(heli.HelicopterParams(inertia_kg_m2=[0.18, -1.0, 0.28]))
    with pytest.raises(ValueError, match="x_T_m"):
        heli.HelicopterPlant(heli.HelicopterParams(x_T_m=0.0))
