"""Elman network kernel."""
import numpy as np

from neuroadapt.systems.networks.elman import elman_hidden, elman_law, elman_output
from neuroadapt.systems.networks.fixed_rbf import gaussian_features, rbf_centres


def test_hidden_blends_current_gaussian_with_context():
    c = rbf_centres([-2, -1, 0, 1, 2], 3)
    x = np.array([0.2, -0.1, 0.4])
    ctx = np.linspace(0.1, 0.5, 5)
    g = gaussian_features(x, c, 3.0)
    np.testing.assert_allclose(elman_hidden(x, ctx, c, 3.0, 0.0), g)
    np.testing.assert_allclose(elman_hidden(x, ctx, c, 3.0, 0.25), 0.75 * g + 0.25 * ctx)


def test_context_converges_to_static_output():
    c = rbf_centres([-1, 0, 1], 2)
    x = np.array([0.3, 0.1])
    h = np.zeros(3)
    for _ in range(200):
        h = elman_hidden(x, h, c, 1.0, 0.8)
    np.testing.assert_allclose(h, gaussian_features(x, c, 1.0), rtol=1e-12)


def test_output_and_law():
    w = np.arange(10.0).reshape(5, 2)
    h = np.array([0.1, 0.2, 0.3, 0.4, 0.5])
    np.testing.assert_allclose(elman_output(w, h), [h @ w[:, 0], h @ w[:, 1]])
    r = np.array([3.0, -4.0])
    np.testing.assert_allclose(elman_law(w, h, r, 20.0), 20.0 * np.outer(h, r))
    np.testing.assert_allclose(elman_law(w, h, r, 20.0, e_mod=0.001),
                               20.0 * np.outer(h, r) - 0.001 * 20.0 * 5.0 * w)
