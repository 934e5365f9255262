"""Landing family: every scenario loads and shows its tags, touchdown interpolation and
pill box on synthetic logs, the trim-with-failures analysis, and a short CI form of one
landing (the first seconds of landing-ssrc-el-ail through the runner)."""
import math

import numpy as np
import pytest

from neuroadapt.diagrams import landing as L
from neuroadapt.plants.f16 import model as m
from neuroadapt.scenarios import runner
from neuroadapt.scenarios.families import landing as F
from neuroadapt.scenarios.family import RunData
from neuroadapt.scenarios.loading import load_scenario

NAMES = ["landing-calm", "landing-ssrc-nominal", "landing-ssrc-el-ail", "landing-msrc-nominal",
         "landing-msrc-el-ail", "landing-msrc-ail-ail", "landing-ssrc-ail-ail",
         "landing-msrc-ail-ail-k017", "landing-ndi-calm", "landing-ndi-nominal",
         "landing-ndi-el-ail", "landing-ndi-msrc-ail-ail"]


@pytest.mark.parametrize("name", NAMES)
def test_scenarios_load_and_show_their_tags(name, capsys):
    """Every landing scenario loads; ``neuroadapt show`` prints the controller and the
    flare law as tags (no string switch)."""
    from neuroadapt import cli
    sc = load_scenario(name)
    assert cli.main(["show", name]) == 0
    out = capsys.readouterr().out
    tag = "!Ndi" if name.startswith("landing-ndi") else "!Abnc"
    assert f"controller: {tag}" in out and "flare: !TimeFlare" in out
    assert isinstance(sc.config.controller, L.Ndi if tag == "!Ndi" else L.Abnc)
    for ignored in ("speed_signal" if tag == "!Ndi" else "Gamma_k1", "structure", "kind"):
        assert ignored not in out


def _synthetic(h0=3.0, sink=0.8, V=80.0):
    """A straight, wings-level descent along north at ground speed V."""
    t = np.arange(0.0, 3.0, 0.02)
    X = np.zeros((t.size, 13))
    gam = -math.asin(sink / V)
    X[:, 0], X[:, 1], X[:, 4] = V, 0.1, 0.1 + gam        # theta = alpha + gamma
    X[:, 9] = 100.0 + V * math.cos(gam) * t
    X[:, 11] = h0 - sink * t
    wa = np.zeros((t.size, 6))
    wa[:, 3], wa[:, 4] = V, 0.1
    path = np.zeros((t.size, 8))
    path[:, 7] = 0.0                                     # flare started at t = 0
    labels = {"state": [f"{n} [-]" for n in m.STATE_NAMES],
              "path": ["segment [-]", "cross_track [m]", "h_ref [m]", "h_dot_ref [m/s]",
                       "chi_p [rad]", "V_ref [m/s]", "along_x [m]", "flare_time [s]"],
              "wind_axes": ["mu_a [rad]", "gamma_a [rad]", "chi_a [rad]", "V_a [m/s]",
                            "alpha_a [rad]", "beta_a [rad]"]}
    return RunData(scenario="synthetic", times={"state": t, "path": t, "wind_axes": t},
                   values={"state": X, "path": path, "wind_axes": wa}, signals=labels,
                   sim_time_s=float(t[-1]))


def test_touchdown_interpolates_and_pill_box_names_worst():
    data = _synthetic(h0=3.0, sink=0.8, V=80.0)
    td = F.touchdown(data, L.Config())
    t_td = (3.0 - 1.5) / 0.8                           # h crosses 1.5 m at 1.875 s
    assert td["occurred"] and td["t_s"] == pytest.approx(t_td, abs=1e-9)
    assert td["x_m"] == pytest.approx(100.0 + 80.0 * math.cos(math.asin(0.01)) * t_td, rel=1e-9)
    assert td["sink_rate_mps"] == pytest.approx(0.8, rel=1e-9)
    assert td["alpha_deg"] == pytest.approx(math.degrees(0.1))
    pb = F.pill_box(td)
    assert pb["pass"] and pb["worst"] == "sink_rate"    # margins: x 0.5, sink 0.2
    assert pb["sink_rate"]["margin"] == pytest.approx(0.2)
    assert pb["V_T"]["margin"] == pytest.approx(20.0 / 19.0)
    hard = F.pill_box(dict(td, sink_rate_mps=1.2))
    assert not hard["pass"] and hard["worst"] == "sink_rate"
    long = F.pill_box(dict(td, x_m=310.0))
    assert not long["pass"] and long["worst"] == "x" and long["x"]["margin"] == pytest.approx(-0.1)
    none = F.pill_box({"occurred": False})
    assert none["pass"] is False and none["x"]["pass"] is False


def test_no_touchdown_when_never_below_height():
    data = _synthetic(h0=30.0, sink=0.8)
    assert F.touchdown(data, L.Config()) == {"occurred": False}


def test_analysis_prints_the_trim_with_failures():
    """The trim with failed surfaces runs in ``analysis`` (once), not in the metrics; the
    numbers are the spec's table (plants/f16/trim tests them in full)."""
    text = F.analysis(load_scenario("landing-ssrc-el-ail").config)
    assert "feasible: True" in text and "- el_r: +5.22 deg" in text and "- ail_r: -6.03 deg" in text
    assert "feasible: False" in F.analysis(load_scenario("landing-ssrc-ail-ail").config)
    assert "no failures" in F.analysis(load_scenario("landing-ssrc-nominal").config)


def test_short_landing_run_through_the_runner():
    """CI form: the first 6 s of landing-ssrc-el-ail (winds on) with both failures moved
    into the window: the run is ok and metrics.json has the contract's keys."""
    res = runner.run("landing-ssrc-el-ail", overrides=["duration_s=6.0",
                                                        "config.failures[0].time_s=4.0",
                                                        "config.failures[1].time_s=3.0"],
                     progress=None, with_analysis=False)
    m = res.metrics
    assert m["status"] == "ok" and m["sim_time_s"] == pytest.approx(6.0)
    for key in ("touchdown", "pill_box", "surfaces_deg", "throttle", "envelope", "tracking",
                "segment_start_s", "neurons", "wind", "failures"):
        assert key in m, key
    assert "trim_feasibility" not in m                     # analysis only
    assert m["touchdown"]["occurred"] is False and m["touchdown"]["x_m"] is None
    assert m["pill_box"]["pass"] is False and m["pill_box"]["x"]["limits"] == [100.0, 300.0]
    assert m["surfaces_deg"]["max_abs"]["ail_l"] == pytest.approx(8.0, abs=1e-6)
    assert m["surfaces_deg"]["max_abs"]["el_l"] == pytest.approx(8.0, abs=1e-6)
    assert abs(m["envelope"]["phi_max_abs_deg"]) < 10.0
    assert m["wind"]["seed"] == 0
