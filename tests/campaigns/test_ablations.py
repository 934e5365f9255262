"""The shipped ablation campaigns (campaigns/*-ablation.yaml, docs/ablations.md): each expands
to the samples docs/ablations.md reports, has at least 5 variants, and every controller's
samples of the first and the last draw load (a renamed key fails here, before a campaign run)."""
import pytest

from neuroadapt.campaigns import expand as ex
from neuroadapt.campaigns.spec import CAMPAIGN_DIR, load_campaign

# name: (controllers, draws), as in the table of docs/ablations.md
EXPECTED = {
    "short-period-ablation": (4, 6),
    "helicopter-ablation": (6, 6),
    "rbv-ablation": (6, 5),
    "manipulator-ablation": (3, 8),
    "crane-ablation": (4, 6),
    "landing-ablation": (2, 10),
}


def test_every_ablation_campaign_is_listed():
    assert sorted(p.stem for p in CAMPAIGN_DIR.glob("*-ablation.yaml")) == sorted(EXPECTED)


@pytest.mark.parametrize("name", sorted(EXPECTED))
def test_ablation_expands_and_loads(name):
    c = load_campaign(name)
    n_ctrl, n_draws = EXPECTED[name]
    assert len(ex.controllers(c)) == n_ctrl and len(ex.draws(c)) == n_draws >= 5
    samples = ex.expand(c)
    assert len(samples) == n_ctrl * n_draws
    ex.check_samples(c, samples[:n_ctrl] + samples[-n_ctrl:])
    # every controller differs from the first one in what it runs
    defs = {(s.scenario, tuple(o for o in s.overrides)) for s in samples[:n_ctrl]}
    assert len(defs) == n_ctrl
