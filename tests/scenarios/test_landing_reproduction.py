"""Paper 000, Sec. III-IV, Figs. 6-8: the landing scenarios at full length.

Each landing takes 5-15 s of CPU (more on a loaded machine), so these are marked
``reproduction`` (run with NEUROADAPT_FULL=1); the short CI forms are in
tests/scenarios/test_landing.py and tests/diagrams/test_landing_diagram.py.
The thresholds are the paper's Table 1 pill box, not fitted to these runs.

1. Calm air: every paper case (the five of Figs. 6-8, with their failures) lands inside
   the pill box, and so does the NDI calibration case.  Measured (seed 0, no turbulence,
   no shear steps): x = 224 (nominal), 220, 228, 236, 188 m; sink <= 0.32 m/s.
2. The spec's wind (moderate turbulence and the +-5 / +-3 m/s shears, seed 0): every case
   flies the whole path and touches down near the centreline, wings level and fast enough
   (|y| <= 2.2 m, the two-aileron MSRC case 6.7 m, so |y| < 10 m; bank and V_T pass),
   but the touchdown point is scattered along the runway and the sink rate is high:
   measured x = -34, -21, 153, 992, 838 m, sink 1.3-2.1 m/s, so the pill box fails on
   x or sink rate.  The reason is measured (docs/landing.md, "What does
   not reproduce"): Table 2's 0.5 rad/s flight-path loop leaves about 1 deg of flight-path
   error in turbulence, which scatters the 12 m flare trigger by hundreds of metres.
"""
import pytest

from neuroadapt.scenarios import runner

pytestmark = pytest.mark.reproduction

PAPER = ["landing-ssrc-nominal", "landing-ssrc-el-ail", "landing-msrc-nominal",
         "landing-msrc-el-ail", "landing-msrc-ail-ail"]
CALM = ["config.wind.turbulence.enabled=false", "config.wind.east_steps_mps=[]",
        "config.wind.down_steps_mps=[]"]


def _run(name, overrides=()):
    return runner.run(name, list(overrides), progress=None, with_analysis=False).metrics


@pytest.mark.parametrize("name", PAPER + ["landing-ndi-calm"])
def test_calm_air_lands_inside_the_pill_box(name):
    m = _run(name, CALM)
    assert m["status"] == "ok" and m["touchdown"]["occurred"]
    assert m["pill_box"]["pass"], m["pill_box"]
    if name == "landing-ndi-calm":                # the sink target's calibration case
        assert 180.0 <= m["pill_box"]["x"]["value"] <= 220.0


@pytest.mark.parametrize("name", PAPER)
def test_spec_wind_outcome(name):
    """The measured outcome in the spec's wind (module docstring, item 2)."""
    m = _run(name)
    assert m["status"] == "ok" and m["touchdown"]["occurred"], m.get("reason")
    pb = m["pill_box"]
    assert abs(pb["y"]["value"]) < 10.0 and pb["bank"]["pass"] and pb["V_T"]["pass"], pb
    assert -400.0 <= pb["x"]["value"] <= 1100.0
    assert pb["sink_rate"]["value"] < 2.5
    assert pb["worst"] in ("x", "sink_rate")
    assert m["envelope"]["alpha_max_deg"] < 25.0 and m["envelope"]["phi_max_abs_deg"] < 60.0
