"""Parameter schemas: values, ranges, units and unknown keys."""

from __future__ import annotations

import pytest

from skijump.errors import ConfigError
from skijump.params import Choice, Flag, ListOf, Number, Section, Vector

SPEC = Section(
    "test",
    {
        "mass_kg": Number("kg", 1000.0, 40000.0, doc="mass"),
        "n": Number("-", 1.0, 1.4, default=1.1),
        "count": Number("-", 1, 10, default=3, integer=True),
        "mode": Choice(("a", "b"), default="a"),
        "on": Flag(default=True),
        "pos": Vector(3, "m", default=(0.0, 0.0, 0.0)),
        "inner": Section("inner", {"k": Number("N/m", 0.0, 1e9, default=1e6)}),
        "times": ListOf(Number("s", 0.0, 10.0), max_len=3, default=()),
    },
)


def test_defaults_fill_in_and_values_are_typed() -> None:
    cfg = SPEC.validate({"mass_kg": 28000}, "aircraft")
    assert cfg.mass_kg == 28000.0 and isinstance(cfg.mass_kg, float)
    assert cfg.n == 1.1 and cfg.count == 3 and cfg.mode == "a" and cfg.on is True
    assert cfg.inner.k == 1e6 and cfg.times == ()


def test_number_with_unit_and_source_is_accepted_and_unit_checked() -> None:
    cfg = SPEC.validate({"mass_kg": {"value": 28000, "unit": "kg", "source": "datasheet 1.1", "tag": "EST"}}, "a")
    assert cfg.mass_kg == 28000.0
    with pytest.raises(ConfigError, match=r"a\.mass_kg: unit 'lb' differs from the declared unit 'kg'"):
        SPEC.validate({"mass_kg": {"value": 28000, "unit": "lb"}}, "a")
    with pytest.raises(ConfigError, match="tag 'GUESS' is not one of DOC, REC, EST"):
        SPEC.validate({"mass_kg": {"value": 28000, "tag": "GUESS"}}, "a")


@pytest.mark.parametrize(
    ("doc", "message"),
    [
        ({}, r"a\.mass_kg: is required; expected number in \[1000, 40000\] kg"),
        ({"mass_kg": -5}, r"a\.mass_kg: -5 is out of range; allowed number in \[1000, 40000\] kg"),
        ({"mass_kg": "heavy"}, r"a\.mass_kg: 'heavy' is not a number"),
        ({"mass_kg": True}, r"a\.mass_kg: True is not a number"),
        ({"mass_kg": float("nan")}, r"a\.mass_kg: nan is not finite"),
        ({"mass_kg": 2e4, "count": 2.5}, r"a\.count: 2\.5 is not a whole number"),
        ({"mass_kg": 2e4, "mode": "c"}, r"a\.mode: 'c' is not allowed; expected one of 'a', 'b'"),
        ({"mass_kg": 2e4, "on": "yes"}, r"a\.on: 'yes' is not a boolean"),
        ({"mass_kg": 2e4, "pos": [1, 2]}, r"a\.pos: \[1, 2\] is not a list of 3 numbers"),
        ({"mass_kg": 2e4, "inner": {"k": -1}}, r"a\.inner\.k: -1 is out of range"),
        ({"mass_kg": 2e4, "inner": {"kk": 1}}, r"a\.inner\.kk: unknown key; allowed keys here: k"),
        ({"mass_kg": 2e4, "times": [1, 2, 3, 4]}, r"a\.times: has 4 items; allowed 0 to 3"),
        ({"mass_kg": 2e4, "times": [1, 20]}, r"a\.times\[1\]: 20 is out of range"),
        ({"mass_kg": 2e4, "weight": 3}, r"a\.weight: unknown key; allowed keys here: count, inner, mass_kg"),
        ({"mass_kg": 2e4, "inner": [1]}, r"a\.inner: \[1\] is not a mapping"),
    ],
)
def test_bad_values_name_the_field_and_the_allowed_range(doc: dict, message: str) -> None:
    with pytest.raises(ConfigError, match=message):
        SPEC.validate(doc, "a")


def test_config_is_read_only() -> None:
    cfg = SPEC.validate({"mass_kg": 28000}, "a")
    with pytest.raises(AttributeError):
        cfg.mass_kg = 1.0  # type: ignore[misc]
    assert cfg.to_dict()["inner"] == {"k": 1e6}
