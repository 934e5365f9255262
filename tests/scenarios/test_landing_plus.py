"""ABNC+ / NDI+ landing scenarios and the issue-16 campaigns (docs/landing.md, "Landing v2").

CI forms: every landing-plus scenario loads with the sink-rate flare and the published
scenarios keep the paper's flare; a short run flies LandingGuidancePlus; the two
campaigns expand and their samples load.  The full-length runs (5-15 s CPU each) are
``reproduction`` tests (NEUROADAPT_FULL=1): ABNC+ in calm air lands inside the pill box
in all five paper cases (measured numbers in docs/landing.md)."""
import pytest

from neuroadapt.campaigns import expand as ex
from neuroadapt.campaigns.spec import load_campaign
from neuroadapt.diagrams import landing as L
from neuroadapt.scenarios import runner
from neuroadapt.scenarios.loading import load_scenario
from neuroadapt.systems.landing.flare import SinkRateFlare
from neuroadapt.systems.landing.guidance import TimeFlare
from neuroadapt.systems.landing.guidance_plus import LandingGuidancePlus

PLUS = ["landing-plus-ssrc-nominal", "landing-plus-ssrc-el-ail", "landing-plus-msrc-nominal",
        "landing-plus-msrc-el-ail", "landing-plus-msrc-ail-ail"]
CALM = ["config.wind.turbulence.enabled=false", "config.wind.east_steps_mps=[]",
        "config.wind.down_steps_mps=[]"]


@pytest.mark.parametrize("name", PLUS + ["landing-plus-calm", "landing-plus-ndi-nominal",
                                         "landing-plus-ndi-el-ail"])
def test_plus_scenarios_load_with_the_sink_rate_flare(name):
    c = load_scenario(name).config
    assert isinstance(c.trajectory.flare, SinkRateFlare)
    assert c.outer.Gamma_h == 0.4
    assert isinstance(c.controller, L.Ndi if "-ndi-" in name else L.Abnc)
    if isinstance(c.controller, L.Abnc):
        assert c.controller.nn3.Lambda[1][1] == 32.0 and c.integral_gain.nn3[1] == 0.3


@pytest.mark.parametrize("name", ["landing-ssrc-nominal", "landing-msrc-ail-ail",
                                  "landing-ndi-el-ail"])
def test_paper_scenarios_keep_the_paper_flare_and_wind(name):
    c = load_scenario(name).config
    assert isinstance(c.trajectory.flare, TimeFlare) and c.outer.Gamma_h == 0.2
    assert c.wind.shear_scale == 1.0 and c.wind.turbulence.w20_kt == 30.0


def test_short_plus_run_uses_the_plus_guidance():
    sc = load_scenario("landing-plus-ssrc-el-ail", ["duration_s=4.0"])
    loop = L.build(sc.config, seed=0)
    assert isinstance(loop.systems["guidance"], LandingGuidancePlus)
    res = runner.run("landing-plus-ssrc-el-ail", ["duration_s=4.0"], progress=None,
                     with_analysis=False)
    assert res.metrics["status"] == "ok"


@pytest.mark.parametrize("name, n", [("landing-wind-envelope", 1344),
                                     ("landing-plus-monte-carlo", 120)])
def test_campaigns_expand_and_load(name, n):
    c = load_campaign(name)
    samples = ex.expand(c)
    assert len(samples) == n
    k = len(ex.controllers(c))
    ex.check_samples(c, samples[:2 * k])
    ex.check_samples(c, samples[-k:])


@pytest.mark.reproduction
@pytest.mark.parametrize("name", PLUS)
def test_plus_calm_air_lands_inside_the_pill_box(name):
    m = runner.run(name, CALM, progress=None, with_analysis=False).metrics
    assert m["status"] == "ok" and m["pill_box"]["pass"], m["pill_box"]
