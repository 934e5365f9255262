"""Crane plant (paper 004): own Lagrangian model vs the MultibodyPlant, friction, ports."""
import numpy as np
import pytest

from neuroadapt.plants.crane import (Coulomb, CraneLagrangian, CraneParams, CranePlant,
                                     PositionSign, coriolis_matrix, friction, gravity,
                                     lagrangian_terms, mass_matrix, mass_matrix_partials,
                                     multibody_terms, payload_position)

P = CraneParams()
RNG = np.random.default_rng(11)
SAMPLES = [(np.array([0.3, -0.2, 1.3, 0.4, -0.3]) + 0.3 * RNG.normal(size=5), RNG.normal(size=5))
           for _ in range(6)]


def test_lagrangian_matches_multibody_plant_to_1e_10():
    mbt = multibody_terms(P)
    for q, qd in SAMPLES:
        m, c, g = lagrangian_terms(P, q, qd)
        assert np.abs(m - mbt.mass_matrix(q)).max() < 1e-10
        assert np.abs(c @ qd - mbt.bias(q, qd)).max() < 1e-10
        assert np.abs(g - mbt.gravity(q)).max() < 1e-10
        assert np.abs(c - mbt.coriolis_matrix(q, qd)).max() < 1e-10


def test_mdot_minus_2c_is_skew_and_partials_match_finite_differences():
    for q, qd in SAMPLES:
        d = mass_matrix_partials(P, q)
        for k in range(5):
            e = np.zeros(5)
            e[k] = 1e-6
            fd = (mass_matrix(P, q + e) - mass_matrix(P, q - e)) / 2e-6
            assert np.abs(fd - d[k]).max() < 1e-8
        mdot = np.einsum("kij,k->ij", d, qd)
        s = mdot - 2 * coriolis_matrix(P, q, qd)
        assert np.abs(s + s.T).max() < 1e-12


def test_mass_roles_and_corrected_entries():
    q = np.array([0.0, 0.0, 2.0, 0.3, 0.2])
    m = mass_matrix(P, q)
    assert m[0, 0] == pytest.approx(P.m_b_kg + P.m_t_kg + P.m_c_kg)
    assert m[1, 1] == pytest.approx(P.m_t_kg + P.m_c_kg)
    assert m[2, 2] == pytest.approx(P.m_c_kg + P.m_l_kg)
    assert m[0, 2] == pytest.approx(P.m_c_kg * np.sin(0.3) * np.cos(0.2))
    assert m[0, 4] == pytest.approx(-P.m_c_kg * 2.0 * np.sin(0.3) * np.sin(0.2))
    assert m[3, 3] == pytest.approx(P.m_c_kg * 4.0 * np.cos(0.2) ** 2)
    # gravity = gradient of V = -m_c g z_payload... (payload height)
    v = lambda qq: P.m_c_kg * P.g_m_s2 * payload_position(qq)[2]
    fd = np.array([(v(q + e) - v(q - e)) / 2e-6 for e in 1e-6 * np.eye(5)])
    assert np.allclose(gravity(P, q), fd, atol=1e-7)


def test_kinetic_energy_of_the_payload_point_matches_m():
    q, qd = SAMPLES[0]
    jac = np.column_stack([(payload_position(q + e) - payload_position(q - e)) / 2e-7
                           for e in 1e-7 * np.eye(5)])
    pd = jac @ qd
    t = (0.5 * (P.m_b_kg + P.m_t_kg) * qd[0] ** 2 + 0.5 * P.m_t_kg * qd[1] ** 2
         + 0.5 * P.m_l_kg * qd[2] ** 2 + 0.5 * P.m_c_kg * pd @ pd)
    assert 0.5 * qd @ mass_matrix(P, q) @ qd == pytest.approx(t, rel=1e-7)


def test_plant_ports_derivatives_and_friction():
    for reading, fr in (("velocity", Coulomb()), ("position", PositionSign()), ("none", None)):
        plant = CranePlant(CraneParams(), fr)
        assert plant.GetInputPort("force").size() == 3
        assert plant.GetOutputPort("state").size() == 10
        assert plant.GetOutputPort("friction").size() == 3
        ctx = plant.CreateDefaultContext()
        x0 = np.array([0.4, 0.2, 1.2, 0.1, -0.05, -0.3, 0.2, 0.0, 0.1, 0.0])
        plant.set_state(ctx, x0)
        u = np.array([2.0, -1.0, -7.0])
        plant.GetInputPort("force").FixValue(ctx, u)
        assert np.allclose(plant.GetOutputPort("state").Eval(ctx), x0)
        d = friction(plant.friction, x0[:5], x0[5:])
        assert np.allclose(plant.GetOutputPort("friction").Eval(ctx), d)
        expect = {"velocity": [-3, 3, 0], "position": [3, 3, 3], "none": [0, 0, 0]}[reading]
        assert np.allclose(d, expect)
        m, c, g = lagrangian_terms(plant.params, x0[:5], x0[5:])
        qdd = np.linalg.solve(m, np.concatenate([u - d, [0, 0]]) - c @ x0[5:] - g)
        xdot = plant.EvalTimeDerivatives(ctx).CopyToVector()   # plant order x, y, phi, theta, l
        order = [0, 1, 4, 2, 3]
        assert np.allclose(xdot[5:][order], qdd, atol=1e-10)


def test_lagrangian_model_object_and_validation():
    q, qd = SAMPLES[1]
    m, c, g = CraneLagrangian(P).terms(q, qd)
    assert np.allclose(c, coriolis_matrix(P, q, qd) @ qd)
    with pytest.raises(ValueError, match="m_c_kg"):
        CranePlant(CraneParams(m_c_kg=-1.0))
    with pytest.raises(ValueError, match="force_N"):
        CranePlant(CraneParams(), Coulomb(force_N=-1.0))
    # the level scales D: F = 1.5 N gives half the default's friction
    assert np.allclose(friction(Coulomb(1.5), np.zeros(5), [0.2, -0.1, 0, 0, 0]), [1.5, -1.5, 0])
