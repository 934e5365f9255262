"""Fixed-grid Gaussian RBF kernel."""
import numpy as np
import pytest

from neuroadapt.systems.networks.fixed_rbf import (gaussian_features, leakage, outer_law, rbf_centres,
                                        rbf_output)


def test_centre_layouts():
    v = [-1.0, 0.0, 1.0]
    d = rbf_centres(v, 2, "diagonal")
    np.testing.assert_array_equal(d, [[-1, -1], [0, 0], [1, 1]])
    g = rbf_centres(v, 2, "grid")
    assert g.shape == (9, 2) and {tuple(r) for r in g} == {(a, b) for a in v for b in v}
    assert rbf_centres(v, 4, "grid").shape == (81, 4)
    with pytest.raises(ValueError, match="^layout:"):
        rbf_centres(v, 2, "ring")


def test_gaussian_value_and_batch():
    c = np.array([[0.0, 0.0], [1.0, 2.0]])
    x = np.array([0.5, -0.5])
    b = 2.0
    expected = np.exp(-np.array([0.5, 0.25 + 6.25]) / (2 * b * b))
    np.testing.assert_allclose(gaussian_features(x, c, b), expected, rtol=1e-14)
    batch = gaussian_features(np.vstack([x, x, c[1]]), c, b)
    assert batch.shape == (3, 2)
    np.testing.assert_allclose(batch[2, 1], 1.0)


def test_output_and_outer_law_elementwise():
    rng = np.random.default_rng(1)
    phi = rng.random(7)
    w = rng.standard_normal((7, 4))
    np.testing.assert_allclose(rbf_output(w, phi), [phi @ w[:, k] for k in range(4)])
    r, a = np.array([0.3, -0.2]), np.array([1.5, 2.0])
    dw = outer_law(phi, 2.0, r, a)
    for k in range(2):
        for j in range(2):     # theta_kj' = Gamma xi a_j r_k, column k * 2 + j
            np.testing.assert_allclose(dw[:, 2 * k + j], 2.0 * phi * a[j] * r[k])
    np.testing.assert_allclose(outer_law(phi, 5.0, r, [1.0]), 5.0 * np.outer(phi, r))


def test_leakage_modes():
    w = np.ones((3, 2))
    np.testing.assert_array_equal(leakage(w, 2.0, "none", 0.1, 3.0), 0.0)
    np.testing.assert_allclose(leakage(w, 2.0, "sigma", 0.1, 3.0), -0.2)
    np.testing.assert_allclose(leakage(w, 2.0, "e", 0.1, 3.0), -0.6)
    with pytest.raises(ValueError, match="leakage mode"):
        leakage(w, 1.0, "x", 0.1, 1.0)

