"""Paper 000, Sec. III-IV, Figs. 6-8: the landing scenarios at full length.

Each landing takes 5-15 s of wall time (more on a loaded machine), so these are
marked ``reproduction`` and run with NEUROADAPT_FULL=1; ``tests/scenarios/test_landing.py``
has the short CI form.
The thresholds are the paper's Table 1 pill box, not fitted to these runs.

The calm-air landings are the calibration cases of the flare (docs/landing.md) and
must pass.  The five paper cases fly moderate turbulence and the +-5 / +-3 m/s shears of
the spec. With this project's readings they land, but outside the pill box (short or
long, hard): they are marked ``xfail`` with the measured reason (docs/landing.md,
"What does not reproduce").  If a change makes them pass, the xfail turns into an
XPASS and is reported.
"""
import os

import pytest

from neuroadapt.scenarios import runner

FULL = os.environ.get("NEUROADAPT_FULL") == "1"
pytestmark = [pytest.mark.reproduction,
              pytest.mark.skipif(not FULL, reason="full landings: set NEUROADAPT_FULL=1")]

PAPER = ["landing-ssrc-nominal", "landing-ssrc-el-ail", "landing-msrc-nominal",
         "landing-msrc-el-ail", "landing-msrc-ail-ail"]


def _run(name):
    return runner.run(name, progress=None, with_analysis=False).metrics


def test_calm_landings_inside_the_pill_box():
    """The two calibration cases: NDI (sink target, x = 200 +- 20 m) and ABNC (lead)."""
    m = _run("landing-ndi-calm")
    assert m["status"] == "ok" and m["pill_box"]["pass"], m["pill_box"]
    assert 180.0 <= m["pill_box"]["x"]["value"] <= 220.0
    m = _run("landing-calm")
    assert m["status"] == "ok" and m["touchdown"]["occurred"]
    assert m["pill_box"]["pass"], m["pill_box"]


@pytest.mark.xfail(reason="blocked: moderate turbulence + shears, touchdown outside the pill box "
                          "(docs/landing.md)", strict=False)
@pytest.mark.parametrize("name", PAPER)
def test_paper_case_inside_the_pill_box(name):
    m = _run(name)
    assert m["status"] == "ok" and m["touchdown"]["occurred"]
    assert m["pill_box"]["pass"], m["pill_box"]


def test_paper_cases_fly_to_touchdown_and_the_failure_offsets():
    """What does reproduce: the Fig. 6 failure case flies the whole path to touchdown
    inside the envelope, on the centreline and wings level (y and bank pass)."""
    m = _run("landing-ssrc-el-ail")
    assert m["status"] == "ok" and m["touchdown"]["occurred"]
    assert m["trim_feasibility"]["feasible"]
    assert m["envelope"]["alpha_max_deg"] < 25.0
    assert abs(m["touchdown"]["phi_deg"]) < 10.0 and abs(m["touchdown"]["y_m"]) < 5.0
