"""neuroadapt/params.py: the generic checks by field name and the tree walk."""
from dataclasses import dataclass, field

import pytest

from neuroadapt.params import check_by_name, validate, validated


@dataclass
class Inner:
    sample_period_s: float = 0.02
    delay_s: float = 0.1
    gains: list = field(default_factory=lambda: [1.0, 2.0])

    def check(self) -> None:
        pass


@dataclass
class Outer:
    inner: Inner = field(default_factory=Inner)
    items: list = field(default_factory=lambda: [Inner(), Inner()])
    never_s: float = float("inf")        # an infinity may mean "never"


@pytest.mark.parametrize("name,value,message", [
    ("log_period_s", 0.0, "log_period_s: must be > 0 (got 0)"),
    ("log_period_s", -1.0, "log_period_s: must be > 0 (got -1)"),
    ("delay_s", -0.5, "delay_s: must be >= 0 (got -0.5)"),
    ("segments_s", [1.0, -2.0], "segments_s: must be >= 0 (got [1, -2])"),
    ("rate_hz", 0, "rate_hz: must be > 0 (got 0)"),
    ("gain", float("nan"), "gain: must be finite (got nan)"),
    ("gains", [1.0, float("nan")], "gains: must be finite (got [1, nan])"),
])
def test_suffix_rules_reject(name, value, message):
    with pytest.raises(ValueError) as exc:
        check_by_name(name, value)
    assert str(exc.value) == message


@pytest.mark.parametrize("name,value", [
    ("log_period_s", 0.01), ("delay_s", 0.0), ("never_s", float("inf")), ("gain", -3.0),
    ("label", "text"), ("flag", True), ("nothing", None), ("empty", []),
])
def test_suffix_rules_accept(name, value):
    check_by_name(name, value)


def test_validate_names_the_full_path():
    o = Outer()
    o.items[1].sample_period_s = -0.01
    with pytest.raises(ValueError, match=r"^config\.items\[1\]\.sample_period_s: must be > 0"):
        validate(o, "config")


def test_class_check_runs_before_the_generic_rule():
    @dataclass
    class Lag:
        tau_s: float = 0.05

        def check(self) -> None:
            if not self.tau_s > 0:
                raise ValueError(f"tau_s: must be > 0 (got {self.tau_s:g})")

    with pytest.raises(ValueError, match=r"^Lag\.tau_s: must be > 0 \(got -1\)"):
        validated(Lag(tau_s=-1.0))


def test_validated_is_a_checked_copy():
    o = Outer()
    c = validated(o)
    o.inner.delay_s = 5.0
    assert c.inner.delay_s == 0.1
