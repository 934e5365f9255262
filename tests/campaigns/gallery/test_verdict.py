"""campaigns/gallery/verdict.py: number references, rule evaluation, verdicts."""
import pytest

from neuroadapt.campaigns.gallery.claims import Claim, Rule, Why
from neuroadapt.campaigns.gallery.verdict import (RuleError, evaluate, fmt_value, holds, judge,
                                                  lookup, parse_ref, resolve, why_line)

RUNS = {
    "a": {"status": "ok", "reason": None,
          "metrics": {"x": 0.2, "v": [5.3, 2.6], "box": {"pass": False, "worst": "x"}, "n": None}},
    "b": {"status": "ok", "reason": None, "metrics": {"x": 0.8, "v": [1.0, 1.5], "box": {"pass": True}}},
    "d": {"status": "diverged", "reason": "bank left its envelope", "metrics": {"x": None}},
    "e": {"status": "error", "reason": "ScenarioError: bad key", "metrics": {}},
}
CAMPS = {"c": [{"controller": "k", "status": "ok", "success": True, "m": 1.0},
               {"controller": "k", "status": "ok", "success": False, "m": 3.0},
               {"controller": "k", "status": "diverged", "success": False, "m": None},
               {"controller": "j", "status": "ok", "success": True, "m": 2.0}]}


def test_references_parse_and_resolve():
    assert parse_ref("crane:swing_max_deg[0]") == {"kind": "run", "run": "crane", "key": "swing_max_deg[0]"}
    assert parse_ref("campaign/c/k:p50(m)")["stat"] == "p50"
    with pytest.raises(ValueError):
        parse_ref("no-colon")
    with pytest.raises(ValueError):
        parse_ref("campaign/c/k:mean")            # a statistic of a column needs the column
    assert resolve("a:v[1]", RUNS, CAMPS).value == 2.6
    assert resolve("a:box.worst", RUNS, CAMPS).value == "x"
    assert resolve("d:status", RUNS, CAMPS).value == "diverged"
    assert resolve("zz:x", RUNS, CAMPS).made is False
    assert resolve("e:x", RUNS, CAMPS).made is False          # failed before simulating
    v = resolve("a:missing", RUNS, CAMPS)
    assert v.made and v.value is None and "no key" in v.note
    # statistics over the samples with status ok: mean of 1 and 3, success 1 of 3
    assert resolve("campaign/c/k:mean(m)", RUNS, CAMPS).value == pytest.approx(2.0)
    assert resolve("campaign/c/k:success_rate", RUNS, CAMPS).value == pytest.approx(1 / 3)
    assert resolve("campaign/c/k:n_ok", RUNS, CAMPS).value == 2
    assert resolve("campaign/zz/k:n", RUNS, CAMPS).made is False
    assert lookup({"a": [{"b": 4}]}, "a[0].b") == 4


def test_rules():
    names = {"ours": [5.3, 2.6], "base": 0.5, "none": None, "s": "ok"}
    assert holds("max(ours) > 5 and s == 'ok'", names)
    assert not holds("max(ours) < 2", names)
    assert holds("base * 2 == 1.0", names)
    # a missing value makes every comparison it enters false, also under "not"
    assert not holds("none < 1", names) and not holds("not none < 1", names)
    assert evaluate("none + 1", names) is None
    assert holds("none < 1 or base < 1", names)
    for bad in ("__import__('os')", "ours.__class__", "open('x')", "lambda: 1", "unknown > 1"):
        with pytest.raises(RuleError):
            evaluate(bad, names)


def test_formatting():
    assert fmt_value(0.20665) == "0.207"
    assert fmt_value(True) == "yes" and fmt_value(None) == "-"
    assert fmt_value([5.3286, 2.578]) == "5.33, 2.58"
    assert fmt_value(1.3e-5) == "1.30e-05"
    assert why_line("{a} and {b:.0%}", {"a": 0.5, "b": 0.25}) == "0.5 and 25%"


def _claim(**kw):
    c = Claim(where="Fig. 1", claim="c", quote="q", reading="r", ours="a:x", baseline="b:x",
              rule=Rule(reproduced="ours <= 0.5 * baseline", parts={"lower": "ours < baseline"}),
              why=Why(reproduced="R {ours} {baseline}", partly="P", not_reproduced="N",
                      modified="M"))
    for k, v in kw.items():
        setattr(c, k, v)
    return c


def test_verdicts_follow_the_numbers():
    assert judge(_claim(), RUNS, CAMPS).verdict == "reproduced"        # 0.2 <= 0.4
    assert judge(_claim(), RUNS, CAMPS).why == "R 0.2 0.8"
    assert judge(_claim(ours="b:x", baseline="a:x"), RUNS, CAMPS).verdict == "not reproduced"
    v = judge(_claim(rule=Rule(reproduced="ours < 0.1", parts={"lower": "ours < baseline",
                                                               "tiny": "ours < 0.01"})), RUNS, CAMPS)
    assert v.verdict == "partly" and v.parts == {"lower": True, "tiny": False}
    assert "holds: lower" in v.why and "does not hold: tiny" in v.why
    # a diverged run gives no number: the rule does not hold, and the why says why
    v = judge(_claim(ours="d:x"), RUNS, CAMPS)
    assert v.verdict == "not reproduced" and "diverged" in v.why
    # a run that was not made, or failed before it simulated, gives no verdict
    assert judge(_claim(ours="zz:x"), RUNS, CAMPS).verdict == "not run"
    assert judge(_claim(baseline="e:x"), RUNS, CAMPS).verdict == "not run"
    # ... unless the rule does not read it
    assert judge(_claim(baseline="e:x", rule=Rule(reproduced="ours < 1")), RUNS, CAMPS).verdict == "reproduced"


def test_the_claimed_outcome_failing_is_not_reproduced_whatever_else_holds():
    """Flying to touchdown is not landing in the box: without parts, a failed outcome is
    'not reproduced' even when other numbers of the run are fine."""
    c = _claim(ours="a:box.pass", values={"status": "a:status"},
               rule=Rule(reproduced="ours == true"))
    assert judge(c, RUNS, CAMPS).verdict == "not reproduced"


def test_a_modification_is_named():
    c = _claim(rule=Rule(reproduced="ours < 0.1", modified="baseline < 1", modification="the prefilter"))
    v = judge(c, RUNS, CAMPS)
    assert v.verdict == "reproduced with a modification" and v.why.startswith("with the prefilter: M")


def test_wilson_interval_against_the_formula():
    from neuroadapt.campaigns.gallery.verdict import wilson
    # k = 18 of 20: p = 0.9, z = 1.96; Wilson (1927): (p + z^2/2n +- z sqrt(p(1-p)/n + z^2/4n^2)) / (1 + z^2/n)
    import math
    z, n, p = 1.959963984540054, 20, 0.9
    c = (p + z * z / (2 * n)) / (1 + z * z / n)
    h = z * math.sqrt(p * (1 - p) / n + z * z / (4 * n * n)) / (1 + z * z / n)
    lo, hi = wilson(18, 20)
    assert lo == pytest.approx(c - h) and hi == pytest.approx(c + h)
    assert lo == pytest.approx(0.699, abs=1e-3) and hi == pytest.approx(0.972, abs=1e-3)
    assert wilson(0, 5)[0] == 0.0 and wilson(5, 5)[1] == 1.0


def _seed_rows(ctrl, k, n):
    return [{"controller": ctrl, "status": "ok" if i < n - 1 else "diverged", "success": i < k}
            for i in range(n)]


def test_seed_claims_are_k_of_n_with_twenty_seeds_at_least():
    from neuroadapt.campaigns.gallery.claims import Seeds
    camps = {"s": _seed_rows("pub", 17, 20) + _seed_rows("plus", 19, 20) + _seed_rows("few", 3, 3)}
    c = _claim(ours="", seeds=Seeds(campaign="s", controller="pub"),
               modified_seeds=Seeds(campaign="s", controller="plus"),
               rule=Rule(modification="ABNC+"),
               why=Why(reproduced="{k}/{n}", modified="{mk}/{mn}", not_reproduced="{k} of {n}"))
    v = judge(c, RUNS, camps)
    assert v.verdict == "reproduced with a modification" and v.seeds["k"] == 17 and v.seeds["n"] == 20
    assert v.modified_seeds["k"] == 19 and not v.smoke
    c.modified_seeds = None
    assert judge(c, RUNS, camps).verdict == "not reproduced"          # 17/20 < 0.9
    c.seeds = Seeds(campaign="s", controller="few")
    v = judge(c, RUNS, camps)
    assert v.smoke and v.seeds["n"] == 3                                # fewer than 20: smoke
    c.seeds = Seeds(campaign="absent", controller="pub")
    v = judge(c, RUNS, camps)
    assert v.verdict == "not run" and "results/campaigns/absent" in v.why
