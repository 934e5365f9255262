"""campaigns/gallery/claims/NNN.yaml: every paper has a claims file that loads, whose
references name its own runs and shipped campaigns, and whose rules parse."""
import re

import pytest

from neuroadapt.campaigns.gallery import verdict
from neuroadapt.campaigns.gallery.claims import load_all, load_paper
from neuroadapt.campaigns.spec import CAMPAIGN_DIR
from neuroadapt.scenarios.loading import ScenarioError, list_scenarios

PAPERS = load_all()
SCENARIOS = {name for name, _, _ in list_scenarios()}


def test_one_claims_file_per_paper():
    assert [p.paper for p in PAPERS] == ["000", "001", "002", "003", "004"]
    assert all(p.claims for p in PAPERS)


@pytest.mark.parametrize("paper", PAPERS, ids=[p.paper for p in PAPERS])
def test_references_name_the_papers_runs(paper):
    runs = {r.name for r in paper.runs}
    assert runs <= SCENARIOS, runs - SCENARIOS
    camps = {c.name for c in paper.campaigns}
    for c in paper.claims:
        for ref in [c.ours, c.baseline, *c.values.values()]:
            if not ref:
                continue
            p = verdict.parse_ref(ref)
            if p["kind"] == "run":
                assert p["run"] in runs, (c.where, ref)
            else:
                assert p["campaign"] in camps or p["campaign"].endswith("-ablation"), (c.where, ref)
        names = {"ours", "baseline", *c.values}
        for expr in (c.rule.reproduced, c.rule.partly):
            assert verdict.rule_names(expr) <= names | {"true", "false", "max", "min", "abs", "all",
                                                        "any", "len"}, (c.where, expr)
        for line in (c.why.reproduced, c.why.partly, c.why.not_reproduced):
            for field in re.findall(r"\{(\w+)", line):
                assert field in names, (c.where, field)


def test_no_result_is_written_into_a_why_line():
    """The why lines take their numbers from the runs ({name}); a decimal number typed into
    one would be a hard-coded result (thresholds belong in the rule, stated in words)."""
    for p in PAPERS:
        for c in p.claims:
            for line in (c.why.reproduced, c.why.partly, c.why.not_reproduced):
                text = re.sub(r"\{[^}]*\}", "", line)
                assert not re.search(r"\d\.\d", text), (p.paper, c.where, line)


def test_shipped_campaigns_named_exist_or_are_the_landing_envelope():
    for p in PAPERS:
        for c in p.campaigns:
            assert (CAMPAIGN_DIR / f"{c.name}.yaml").exists() or c.name == "landing-wind-envelope", c.name


def test_bad_claims_file_names_the_field(tmp_path):
    bad = tmp_path / "999.yaml"
    bad.write_text('paper: "999"\nruns: [{name: crane}]\nclaims: [{where: x, claim: y, ours: "crane:a", '
                   'rule: {reproduced: "ours > 1"}, wrong: 1}]\n')
    with pytest.raises(ScenarioError, match="wrong: unknown key"):
        load_paper(bad)
    bad.write_text('paper: "999"\nruns: [{name: crane}]\nfigures: [!Images {runs: [other], file: a.png}]\n')
    with pytest.raises(ScenarioError, match="other"):
        load_paper(bad)
