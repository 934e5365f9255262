"""Landing v3 (issue 21; docs/landing.md, "Landing v3"): the new keys' bad values are exit
2 naming the path, before anything runs; a short run (CI form) flies the feed-forward
block and the aim-point flare, and the feed-forward it logs is the law at the logged
state; the tuning campaigns expand and load."""
import math

import numpy as np
import pytest

from neuroadapt.campaigns import expand as ex
from neuroadapt.campaigns.spec import load_campaign
from neuroadapt.diagrams import landing as L
from neuroadapt.scenarios import runner
from neuroadapt.scenarios.loading import load_scenario
from neuroadapt.systems.landing.energy import GuidanceFeedForward, thrust_feedforward
from neuroadapt.systems.landing.guidance_plus import LandingGuidancePlus
from tests.scenarios.bad_input import case_ids, run_bad

AP = "landing-plus-ssrc-nominal"
NP = "landing-plus-ndi-nominal"
AIM = "config.trajectory.flare=!AimPointFlare {}"

CASES = [
    (AP, ["config.feedforward.thrust_lead_s=-1"],
     "config.feedforward.thrust_lead_s: must be in [0.0, 30.0] (got -1)"),
    (AP, ["config.feedforward.thrust=maybe"], "config.feedforward.thrust: expected true or false"),
    (AP, ["config.feedforward.gust_lift=2"], "config.feedforward.gust_lift: expected true or false"),
    (AP, ["config.feedforward.lead=1"], "config.feedforward.lead: unknown key"),
    (NP, ["config.feedforward.thrust=true"], "config.feedforward: must be off with controller !Ndi"),
    (NP, ["config.feedforward.gust_lift=true"], "config.feedforward: must be off with controller !Ndi"),
    (AP, ["config.feedforward.gamma_rate=true"],
     "config.feedforward.gamma_rate: needs trajectory.flare: !AimPointFlare"),
    (AP, [AIM, "config.feedforward.gamma_rate=1"],
     "config.feedforward.gamma_rate: expected true or false"),
    (AP, [AIM, "config.trajectory.flare.k_1_s=-1"],
     "config.trajectory.flare.k_1_s: must be in [0, 10] 1/s (got -1"),
    (AP, [AIM, "config.trajectory.flare.aim_x_m=5000"],
     "config.trajectory.flare.aim_x_m: must be in [-2000, 2000] m (got 5000"),
    (AP, [AIM, "config.trajectory.flare.sink_mps=0"],
     "config.trajectory.flare.sink_mps: must be in (0, 5) m/s (got 0"),
    (AP, [AIM, "config.trajectory.flare.lead_s=-1"],
     "config.trajectory.flare.lead_s: must be in [0, 10] s (got -1"),
    (AP, [AIM, "config.trajectory.flare.trigger_height_m=0"],
     "config.trajectory.flare.trigger_height_m: must be in (0, 100] m (got 0"),
]


@pytest.mark.parametrize("scenario,overrides,expected", CASES, ids=case_ids(CASES))
def test_bad_override(scenario, overrides, expected, capsys, tmp_path):
    run_bad(capsys, tmp_path, scenario, overrides, expected)


def test_short_run_flies_the_feedforward_and_the_aim_point_flare():
    sets = ["duration_s=4.0", "config.feedforward.thrust=true",
            "config.feedforward.gust_lift=true", AIM]
    sc = load_scenario(AP, sets)
    loop = L.build(sc.config, seed=0)
    assert isinstance(loop.systems["guidance"], LandingGuidancePlus)
    assert loop.systems["guidance"].aim
    res = runner.run(AP, sets, progress=None, with_analysis=False)
    assert res.metrics["status"] == "ok"
    d = res.data
    tc = L.feedforward_trim(L.start_trim(sc.config), sc.config.plant)
    # segment 1 is level and V_ref constant: the throttle feed-forward is zero there ...
    assert np.allclose(d.column("feedforward", "d_throttle")[5:], 0.0)
    assert thrust_feedforward(0.0, 0.0, tc.mass_kg, tc.g, tc.dthrust_dthrottle) == 0.0
    # ... and the alpha feed-forward is (E3) at the airspeed of the sample before
    da = d.column("feedforward", "d_alpha")
    va = d.column("wind_axes", "V_a")
    want = tc.cl0 / tc.cl_alpha * ((83.0 / va[:-1]) ** 2 - 1.0)
    assert np.max(np.abs(da[1:] - want)) < 1e-9
    assert np.max(np.abs(da)) > 1e-4                     # the gusts move it


def test_ndi_plus_builds_without_the_block():
    loop = L.build(load_scenario(NP, ["duration_s=1.0"]).config, seed=0)
    assert not any(isinstance(s, GuidanceFeedForward) for s in loop.systems.values())


@pytest.mark.parametrize("name, n", [("landing-v3-tune-0-baseline", 140),
                                     ("landing-v3-tune-b-energy", 100),
                                     ("landing-v3-tune-c-aim-flare", 140),
                                     ("landing-v3-tune-d-gust-lift", 100),
                                     ("landing-v3-tune-f-lateral", 100),
                                     ("landing-v3-tune-a-gamma-rate", 100),
                                     ("landing-v3-report", 200), ("landing-v3-calm", 7)])
def test_v3_campaigns_expand_and_load(name, n):
    c = load_campaign(f"campaigns/{name}.yaml")
    samples = ex.expand(c)
    assert len(samples) == n
    seeds = {s.drawn["turbulence_seed"] for s in samples}
    # tuning on 100-119 only, the report on 0-19 only
    assert seeds == (set(range(100, 120)) if "tune" in name else
                     set(range(20)) if "report" in name else {0})
    k = len(ex.controllers(c))
    ex.check_samples(c, samples[:k])
