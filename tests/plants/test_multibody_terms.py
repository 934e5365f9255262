"""The generic MultibodyPlant evaluator against textbook two-link and crane models."""
import numpy as np
import pytest
from pydrake.multibody.plant import MultibodyPlant
from pydrake.multibody.tree import (PrismaticJoint, RevoluteJoint, RotationalInertia,
                                    SpatialInertia, UnitInertia)

from neuroadapt.plants.multibody_terms import MultibodyTerms, joint_order


def cart_pole(m_c=2.0, m_p=0.5, length=0.7, g=9.81):
    """Cart (prismatic x) with a point-mass pendulum (revolute about y)."""
    plant = MultibodyPlant(0.0)
    zero = UnitInertia(0.0, 0.0, 0.0)
    cart = plant.AddRigidBody("cart", SpatialInertia(m_c, np.zeros(3), zero))
    pole = plant.AddRigidBody("pole", SpatialInertia.MakeFromCentralInertia(
        m_p, [0, 0, -length], RotationalInertia(0.0, 0.0, 0.0)))
    plant.AddJoint(PrismaticJoint("x", plant.world_frame(), cart.body_frame(), [1, 0, 0]))
    plant.AddJoint(RevoluteJoint("th", cart.body_frame(), pole.body_frame(), [0, -1, 0]))
    plant.mutable_gravity_field().set_gravity_vector([0, 0, -g])
    plant.Finalize()
    return plant


def cart_pole_analytic(q, qd, m_c=2.0, m_p=0.5, length=0.7, g=9.81):
    # pole point at x + L sin(th) (rotation about -y), z = -L cos(th)
    th, thd = q[1], qd[1]
    m = np.array([[m_c + m_p, m_p * length * np.cos(th)],
                  [m_p * length * np.cos(th), m_p * length ** 2]])
    c = np.array([[0.0, -m_p * length * np.sin(th) * thd], [0.0, 0.0]])
    gv = np.array([0.0, m_p * g * length * np.sin(th)])
    return m, c, gv


def test_cart_pole_terms_match_the_analytic_model():
    terms = MultibodyTerms(cart_pole())
    rng = np.random.default_rng(3)
    for _ in range(5):
        q, qd, w = rng.normal(size=2), rng.normal(size=2), rng.normal(size=2)
        m, c, g = cart_pole_analytic(q, qd)
        assert np.allclose(terms.mass_matrix(q), m, atol=1e-12)
        assert np.allclose(terms.bias(q, qd), c @ qd, atol=1e-12)
        assert np.allclose(terms.gravity(q), g, atol=1e-12)
        # the Christoffel C of a 2-dof cart-pole is the one above; check C w too
        assert np.allclose(terms.coriolis_times(q, qd, w), c @ w, atol=1e-12)
        mm, cc, gg = terms.terms(q, qd)
        assert np.allclose(mm, m, atol=1e-12) and np.allclose(cc, c @ qd, atol=1e-12)


def test_order_permutes_every_term_and_mdot_minus_2c_is_skew():
    plant = cart_pole()
    plain = MultibodyTerms(plant)
    swapped = MultibodyTerms(plant, joint_order(plant, ["th", "x"]))
    q, qd = np.array([0.3, -0.4]), np.array([0.7, 1.1])
    p = [1, 0]
    assert np.allclose(swapped.mass_matrix(q[p]), plain.mass_matrix(q)[np.ix_(p, p)])
    assert np.allclose(swapped.bias(q[p], qd[p]), plain.bias(q, qd)[p])
    assert np.allclose(swapped.gravity(q[p]), plain.gravity(q)[p])
    s = plain.mass_matrix_dot(q, qd) - 2 * plain.coriolis_matrix(q, qd)
    assert np.abs(s + s.T).max() < 1e-8


def test_bad_arguments_are_refused():
    plant = cart_pole()
    with pytest.raises(ValueError, match="order"):
        MultibodyTerms(plant, [0, 0])
    unfinished = MultibodyPlant(0.0)
    with pytest.raises(ValueError, match="finalized"):
        MultibodyTerms(unfinished)
