"""scenarios/tagged_yaml.py: tags written out, and the dump reads back to an equal object."""
import dataclasses
import typing

import pytest
from pydrake.common.yaml import yaml_load_typed

from neuroadapt.scenarios import tagged_yaml
from neuroadapt.scenarios.loading import list_scenarios, load_scenario


@dataclasses.dataclass
class Fast:
    gain: float = 1.0
    limits: list[float] = dataclasses.field(default_factory=lambda: [-1.0, 2.5])


@dataclasses.dataclass
class Slow:
    pass


@dataclasses.dataclass
class Item:
    t_s: float = 0.0
    name: str = "a \"quoted\" name"


@dataclasses.dataclass
class Top:
    mode: typing.Union[Fast, Slow] = dataclasses.field(default_factory=Fast)
    other: typing.Union[Fast, Slow] = dataclasses.field(default_factory=Slow)
    extra: typing.Optional[Fast] = None
    items: list[Item] = dataclasses.field(default_factory=lambda: [Item(), Item(2.0, "b")])
    never_s: float = float("inf")
    flag: bool = True
    n: int = 3


def test_first_alternative_and_absent_part_are_written():
    text = tagged_yaml.dump(Top())
    assert "mode: !Fast\n" in text
    assert "other: !Slow {}\n" in text
    assert "extra: null\n" in text
    assert text.index("mode:") < text.index("items:")       # declared order kept


def test_round_trip_of_a_hand_made_tree():
    top = Top(extra=Fast(gain=-3.0))
    assert yaml_load_typed(schema=Top, data=tagged_yaml.dump(top)) == top


NAMES = [n for n, _, _ in list_scenarios()]


@pytest.mark.parametrize("name", NAMES)
def test_every_scenario_reads_back_equal(name):
    spec = load_scenario(name).spec
    back = yaml_load_typed(schema=type(spec), data=tagged_yaml.dump(spec))
    assert tagged_yaml.dump(back) == tagged_yaml.dump(spec)
