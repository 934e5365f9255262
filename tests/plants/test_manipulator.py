"""Two-link arm MultibodyPlant: cross-check against the analytic formulas."""
import numpy as np
import pytest

from neuroadapt.plants.manipulator import (ArmModel, ArmParams, ManipulatorPlant, analytic_terms,
                                build_arm_plant)

RNG = np.random.default_rng(0)
STATES = [(RNG.uniform(-3, 3, 2), RNG.uniform(-4, 4, 2)) for _ in range(6)]


def test_lumped_parameters_match_textbook_example():
    np.testing.assert_allclose(ArmParams().lumped(), [2.90, 0.76, 0.87, 3.04, 0.87], atol=1e-12)


@pytest.mark.parametrize("q,qd", STATES)
def test_mass_coriolis_gravity_match_analytic(q, qd):
    p = ArmParams()
    model = ArmModel(p)
    m, c, g = analytic_terms(p, q, qd)
    np.testing.assert_allclose(model.mass_matrix(q), m, atol=1e-12)
    np.testing.assert_allclose(model.coriolis_matrix(q, qd), c, atol=1e-12)
    np.testing.assert_allclose(model.gravity(q), g, atol=1e-12)
    np.testing.assert_allclose(model.bias(q, qd), c @ qd, atol=1e-12)
    m2, c2, g2 = model.terms(q, qd)
    np.testing.assert_allclose(m2, m, atol=1e-12)
    np.testing.assert_allclose(c2, c, atol=1e-12)
    np.testing.assert_allclose(g2, g, atol=1e-12)
    w = np.array([0.3, -1.1])
    np.testing.assert_allclose(model.coriolis_times(q, qd, w), c @ w, atol=1e-12)


def test_nominal_model_is_forty_percent_of_the_arm():
    p = ArmParams()
    true, nominal = ArmModel(p), ArmModel(p, scale=0.4)
    q, qd = np.array([0.7, -0.4]), np.array([1.0, 0.5])
    for a, b in zip(nominal.terms(q, qd), true.terms(q, qd)):
        np.testing.assert_allclose(a, 0.4 * b, atol=1e-12)
    qr_d, qr_dd = np.array([0.2, 0.1]), np.array([-1.0, 2.0])
    m, c, g = true.terms(q, qd)
    np.testing.assert_allclose(nominal.nominal_torque(q, qd, qr_d, qr_dd),
                               0.4 * (m @ qr_dd + c @ qr_d + g), atol=1e-12)


def test_mdot_minus_2c_is_skew_symmetric():
    model = ArmModel()
    q, qd = np.array([0.4, 1.1]), np.array([0.8, -1.3])
    h = 1e-6
    mdot = (model.mass_matrix(q + h * qd) - model.mass_matrix(q - h * qd)) / (2 * h)
    s = mdot - 2 * model.coriolis_matrix(q, qd)
    np.testing.assert_allclose(s + s.T, 0.0, atol=1e-7)


def test_plant_ports_and_dynamics():
    p = ArmParams()
    arm = ManipulatorPlant(p)
    assert arm.GetInputPort("torque").size() == 2
    assert arm.GetInputPort("disturbance").size() == 2
    assert arm.GetOutputPort("state").size() == 4
    ctx = arm.CreateDefaultContext()
    q, qd = np.array([0.6, 0.3]), np.array([0.5, -0.2])
    arm.set_state(ctx, np.r_[q, qd])
    tau, d = np.array([10.0, -3.0]), np.array([2.0, 1.0])
    arm.GetInputPort("torque").FixValue(ctx, tau)
    arm.GetInputPort("disturbance").FixValue(ctx, d)
    xdot = arm.EvalTimeDerivatives(ctx).CopyToVector()
    m, c, g = analytic_terms(p, q, qd)
    qdd = np.linalg.solve(m, tau - d - c @ qd - g)       # M qdd + C qd + G = tau - d
    np.testing.assert_allclose(xdot, np.r_[qd, qdd], atol=1e-10)
    np.testing.assert_allclose(arm.GetOutputPort("state").Eval(ctx), np.r_[q, qd])


def test_plant_is_continuous_and_validation_names_field():
    plant = build_arm_plant(ArmParams())
    assert plant.time_step() == 0.0 and plant.num_positions() == 2
    with pytest.raises(ValueError, match="^m1:"):
        ArmParams(m1=-1.0).check()
    with pytest.raises(ValueError, match="^scale:"):
        build_arm_plant(ArmParams(), scale=0.0)
