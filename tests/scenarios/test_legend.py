"""scenarios/legend.py: every metric a family writes is explained; paper values name
their source and belong to scenarios that exist."""
import re

import pytest

from neuroadapt.scenarios import legend, loading, runner

SHORT_RUNS = [("short-period", 2), ("f16-trim", 2), ("rbv", 1), ("helicopter-ppc", 1),
              ("manipulator-rbf", 0.5), ("landing-ssrc-el-ail", 1)]


@pytest.mark.filterwarnings("ignore:.*after the end of the run")
@pytest.mark.parametrize("name,duration", SHORT_RUNS)
def test_every_top_level_metric_has_a_meaning(name, duration):
    res = runner.run(name, [f"duration_s={duration}"], with_analysis=False)
    fam = res.scenario.family_name
    missing = [k for k in res.metrics
               if k not in ("scenario", "status", "reason", "overrides")
               and legend.entry(fam, k) is None]
    assert not missing, f"{fam}: no legend entry for {missing}"


def test_paper_values_name_their_source_and_scenarios_exist():
    known = {row[0] for row in loading.list_scenarios()}
    for fam, table in legend.LEGEND.items():
        for key, e in table.items():
            assert e.meaning and not e.meaning.endswith("."), (fam, key)
            if e.paper is None:
                continue
            assert re.search(r"\((Sec\.|Table|Fig)", e.paper), (fam, key, e.paper)
            unknown = set(e.scenarios or ()) - known
            assert not unknown, (fam, key, unknown)
            for sc in e.scenarios or ():
                assert loading.load_scenario(sc).family_name == fam, (fam, key, sc)


def test_paper_value_is_given_only_for_its_scenarios():
    e = legend.entry("crane", "swing_max_deg")
    assert e.paper_for("crane") and e.paper_for("crane-far") is None


def test_every_family_has_a_legend():
    from neuroadapt.scenarios import families
    assert set(legend.LEGEND) == set(families.family_names())
