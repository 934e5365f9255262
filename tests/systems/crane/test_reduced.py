"""reduced: the reduced model (5) of the crane's actuated coordinates."""
import numpy as np
import pytest

from neuroadapt.plants.crane import lagrangian_terms
from neuroadapt.systems.crane.reduced import reduce_model, unactuated_acceleration
from tests.systems.crane.helpers import P, terms


def test_reduced_model_reproduces_the_full_model_accelerations():
    m, c, g = terms()
    u = np.array([3.0, -2.0, -6.0])
    full = np.linalg.solve(m, np.concatenate([u, [0, 0]]) - c - g)
    mbar, cbar, gbar = reduce_model(m, c, g, 3)
    qdd_a = np.linalg.solve(mbar, u - cbar - gbar)
    assert np.allclose(qdd_a, full[:3], atol=1e-12)
    assert np.allclose(unactuated_acceleration(m, c, g, qdd_a, 3), full[3:], atol=1e-12)
    # generic path (solve) agrees with the 2 x 2 closed form
    mb1, cb1, gb1 = reduce_model(m, c, g, 2)
    full2 = np.linalg.solve(m, np.concatenate([u[:2], [0, 0, 0]]) - c - g)
    assert np.allclose(np.linalg.solve(mb1, u[:2] - cb1 - gb1), full2[:2], atol=1e-12)
    # printed (5) at rest: Mbar = [[m_b + m_t + m_c s^2 phi s^2 th, ...]] (zero swing -> diag)
    q0 = np.array([0, 0, 1.5, 0, 0.0])
    m0, c0, g0 = lagrangian_terms(P, q0, np.zeros(5))
    mb0, _, gb0 = reduce_model(m0, c0 @ np.zeros(5), g0, 3)
    assert np.allclose(mb0, np.diag([P.m_b_kg + P.m_t_kg, P.m_t_kg, P.m_c_kg + P.m_l_kg]))
    assert np.allclose(gb0, [0, 0, -P.m_c_kg * P.g_m_s2])
    with pytest.raises(ValueError, match="n_a"):
        reduce_model(m, c, g, 5)
