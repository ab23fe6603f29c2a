"""Declarative parameter schemas, shared by scenario files and data files.

Every model declares its parameters once, as a :class:`Section` of typed fields with units and
allowed ranges; scenario files and data files are validated against it, so a bad value is always
reported with its dotted path, the value and the allowed range, and unknown keys are refused.

A number may be written plainly (``mass_kg: 28000``) or, in data files, with its unit and source::

    mass_kg: {value: 28000, unit: kg, source: "datasheet 1.1", tag: EST}

The unit, when given, must equal the field's declared unit (no silent conversion). ``tag`` is one
of DOC (read in a named source), REC (recalled literature value), EST (derived estimate).

A section may name a data file (``data_file``) that supplies defaults; values given in the
scenario override the file's. Data files live in ``skijump/data``. A data file name may hold
``{aircraft}`` or ``{carrier}``: the type the scenario selects (``aircraft.type``,
``carrier.type``; see :data:`DATA_CONTEXT` and ``Section.selects``), so that
``aircraft: {type: su33}`` reads ``data/aircraft/su33/...``.

Example::

    GEAR = Section("oleo strut", {
        "stroke_m": Number("m", 0.05, 2.0, doc="full stroke S"),
        "polytropic_n": Number("-", 1.0, 1.4, default=1.1),
    })
    cfg = GEAR.validate({"stroke_m": 0.45}, "aircraft.gear.units.main")
    cfg.stroke_m  # 0.45
"""

from __future__ import annotations

import math
from collections.abc import Collection, Iterator, Mapping
from contextvars import ContextVar
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from skijump.errors import ConfigError
from skijump.yamlsafe import YamlRefused, read_yaml, short

DATA_DIR = Path(__file__).resolve().parent / "data"
TAGS = ("DOC", "REC", "EST")

DATA_CONTEXT_DEFAULTS: dict[str, str] = {"aircraft": "su33", "carrier": "kuznetsov"}
"""Default of each data-file placeholder: the aircraft and carrier types a scenario gets when it
names none (folders of ``data/aircraft`` and ``data/carriers``; :mod:`skijump.models.catalog`)."""
DATA_CONTEXT: ContextVar[dict[str, str]] = ContextVar("skijump_data_context", default={})  # noqa: B039
"""The placeholders selected by the section being validated (set by ``Section.selects``)."""


class _Required:
    def __repr__(self) -> str:
        return "REQUIRED"


REQUIRED: Any = _Required()


def _join(path: str, key: str | int) -> str:
    if isinstance(key, int):
        return f"{path}[{key}]"
    return f"{path}.{key}" if path else key


class Config(Mapping[str, Any]):
    """A validated, read-only section: ``cfg.name`` and ``cfg["name"]`` both work."""

    __slots__ = ("_path", "_values")

    def __init__(self, values: dict[str, Any], path: str = "") -> None:
        object.__setattr__(self, "_values", dict(values))
        object.__setattr__(self, "_path", path)

    def __getitem__(self, key: str) -> Any:
        return self._values[key]

    def __getattr__(self, key: str) -> Any:
        try:
            return self._values[key]
        except KeyError:
            raise AttributeError(f"{self._path or 'config'} has no field {key!r}") from None

    def __setattr__(self, key: str, value: Any) -> None:
        raise AttributeError("Config is read-only")

    def __iter__(self) -> Iterator[str]:
        return iter(self._values)

    def __len__(self) -> int:
        return len(self._values)

    def __repr__(self) -> str:
        return f"Config({self._values!r})"

    def to_dict(self) -> dict[str, Any]:
        """Plain nested dicts and lists (for YAML dumps and ROS parameters)."""
        return {k: _plain(v) for k, v in self._values.items()}


def _plain(v: Any) -> Any:
    if isinstance(v, Config):
        return v.to_dict()
    if isinstance(v, tuple | list):
        return [_plain(x) for x in v]
    return v


_RESERVED = frozenset({"items", "keys", "values", "get", "to_dict"})


class Spec:
    """Base of all field specifications."""

    default: Any = REQUIRED
    doc: str = ""

    def validate(self, value: Any, path: str) -> Any:  # pragma: no cover - abstract
        raise NotImplementedError

    def describe(self) -> str:  # pragma: no cover - abstract
        raise NotImplementedError


def _unwrap_number(value: Any, unit: str, path: str) -> Any:
    """Accept ``{value, unit, source, tag}`` and check the unit; return the bare value."""
    if not isinstance(value, Mapping):
        return value
    unknown = set(value) - {"value", "unit", "source", "tag", "note"}
    if unknown:
        raise ConfigError(path, f"unknown key(s) {sorted(map(str, unknown))}; allowed: value, unit, source, tag, note")
    if "value" not in value:
        raise ConfigError(path, "a number written as a mapping needs a 'value'")
    if "unit" in value and str(value["unit"]) != unit:
        raise ConfigError(path, f"unit {_short(value['unit'])} differs from the declared unit {unit!r}")
    if "tag" in value and value["tag"] not in TAGS:
        raise ConfigError(path, f"tag {_short(value['tag'])} is not one of {', '.join(TAGS)}")
    return value["value"]


@dataclass(frozen=True)
class Number(Spec):
    """A real (or, with ``integer=True``, whole) number in ``[lo, hi]``, in ``unit``."""

    unit: str
    lo: float = -math.inf
    hi: float = math.inf
    default: Any = REQUIRED
    integer: bool = False
    doc: str = ""
    lo_open: bool = False

    def validate(self, value: Any, path: str) -> float | int:
        value = _unwrap_number(value, self.unit, path)
        if isinstance(value, bool) or not isinstance(value, int | float):
            raise ConfigError(path, f"{_short(value)} is not a number; expected {self.describe()}")
        if self.integer and not float(value).is_integer():
            raise ConfigError(path, f"{_short(value)} is not a whole number; expected {self.describe()}")
        if not math.isfinite(value):
            raise ConfigError(path, f"{_short(value)} is not finite; expected {self.describe()}")
        below = value <= self.lo if self.lo_open else value < self.lo
        if below or value > self.hi:
            raise ConfigError(path, f"{_short(value)} is out of range; allowed {self.describe()}")
        return int(value) if self.integer else float(value)

    def describe(self) -> str:
        left = "(" if self.lo_open else "["
        kind = "integer" if self.integer else "number"
        unit = "" if self.unit == "-" else f" {self.unit}"
        return f"{kind} in {left}{_fmt(self.lo)}, {_fmt(self.hi)}]{unit}"


def _fmt(x: float) -> str:
    if math.isinf(x):
        return "-inf" if x < 0 else "inf"
    return f"{x:g}"


@dataclass(frozen=True)
class Vector(Spec):
    """A list of numbers, each in ``[lo, hi]``, in ``unit``: of exactly ``length`` items, or, with
    ``length=None`` (a table column), of ``min_len`` to ``max_len`` items."""

    length: int | None
    unit: str
    lo: float = -math.inf
    hi: float = math.inf
    default: Any = REQUIRED
    doc: str = ""
    min_len: int = 2
    max_len: int = 1000

    def validate(self, value: Any, path: str) -> tuple[float, ...]:
        value = _unwrap_number(value, self.unit, path)
        if not isinstance(value, list | tuple) or not self._size_ok(len(value)):
            raise ConfigError(path, f"{_short(value)} is not a {self._size()}; expected {self.describe()}")
        item = Number(self.unit, self.lo, self.hi)
        return tuple(item.validate(v, _join(path, i)) for i, v in enumerate(value))

    def _size_ok(self, n: int) -> bool:
        return n == self.length if self.length is not None else self.min_len <= n <= self.max_len

    def _size(self) -> str:
        n = self.length if self.length is not None else f"{self.min_len} to {self.max_len}"
        return f"list of {n} numbers"

    def describe(self) -> str:
        return f"{self._size()} in [{_fmt(self.lo)}, {_fmt(self.hi)}] {self.unit}"


@dataclass(frozen=True)
class Choice(Spec):
    """One of a set of strings (a tuple, or a registry's live ``keys()`` view)."""

    choices: Collection[str]
    default: Any = REQUIRED
    doc: str = ""

    def validate(self, value: Any, path: str) -> str:
        if not isinstance(value, str) or value not in self.choices:
            raise ConfigError(path, f"{_short(value)} is not allowed; expected {self.describe()}")
        return value

    def describe(self) -> str:
        return "one of " + ", ".join(repr(c) for c in self.choices)


@dataclass(frozen=True)
class Flag(Spec):
    """A boolean (``true`` / ``false``)."""

    default: Any = REQUIRED
    doc: str = ""

    def validate(self, value: Any, path: str) -> bool:
        if not isinstance(value, bool):
            raise ConfigError(path, f"{_short(value)} is not a boolean; expected true or false")
        return value

    def describe(self) -> str:
        return "true or false"


@dataclass(frozen=True)
class Text(Spec):
    """A free string (names, file names)."""

    default: Any = REQUIRED
    doc: str = ""
    max_len: int = 256

    def validate(self, value: Any, path: str) -> str:
        if not isinstance(value, str) or not value or len(value) > self.max_len:
            raise ConfigError(path, f"{_short(value)} is not a non-empty string of at most {self.max_len} characters")
        return value

    def describe(self) -> str:
        return "a string"


@dataclass(frozen=True)
class MapOf(Spec):
    """A mapping of names (a letter, then letters, digits or ``_``) to items each validated by ``item``,
    with 1 to ``max_len`` entries; given in a scenario, it replaces the data file's mapping."""

    item: Spec
    max_len: int = 100
    default: Any = REQUIRED
    doc: str = ""

    def validate(self, value: Any, path: str) -> Config:
        if not isinstance(value, Mapping) or not 1 <= len(value) <= self.max_len:
            raise ConfigError(path, f"{_short(value)} is not a mapping of 1 to {self.max_len} names")
        out = {}
        for key, v in value.items():
            if not isinstance(key, str) or not key.isidentifier() or key in _RESERVED:
                raise ConfigError(path, f"{key!r} is not a valid name (a letter, then letters, digits, '_')")
            out[key] = self.item.validate(v, _join(path, key))
        return Config(out, path)

    def describe(self) -> str:
        return f"a mapping of names to {self.item.describe()}"


@dataclass(frozen=True)
class ListOf(Spec):
    """A list of items each validated by ``item``, with ``min_len <= len <= max_len``."""

    item: Spec
    min_len: int = 0
    max_len: int = 1000
    default: Any = REQUIRED
    doc: str = ""

    def validate(self, value: Any, path: str) -> tuple[Any, ...]:
        if not isinstance(value, list | tuple):
            raise ConfigError(path, f"{_short(value)} is not a list; expected {self.describe()}")
        if not self.min_len <= len(value) <= self.max_len:
            raise ConfigError(path, f"has {len(value)} items; allowed {self.min_len} to {self.max_len}")
        return tuple(self.item.validate(v, _join(path, i)) for i, v in enumerate(value))

    def describe(self) -> str:
        return f"a list of {self.min_len}..{self.max_len} items, each {self.item.describe()}"


@dataclass(frozen=True)
class Section(Spec):
    """A mapping with a fixed set of keys; unknown keys are errors.

    ``data_file`` (a name under ``skijump/data``) supplies default values, validated against the
    same fields; the section's own values override them. A field's ``default`` applies when neither
    gives it; a field without one is required.
    """

    doc: str
    fields: Mapping[str, Spec] = field(default_factory=dict)
    data_file: str | None = None
    default: Any = None  # sections default to their fields' defaults
    selects: Mapping[str, tuple[str, ...]] = field(default_factory=dict)
    """data-file placeholder -> path of the field (from this section) whose value selects it"""

    def __post_init__(self) -> None:
        clash = sorted(set(self.fields) & _RESERVED)
        if clash:  # a programming error in a schema, caught at import time
            raise TypeError(f"section {self.doc!r}: field name(s) {clash} clash with Config methods")

    def validate(self, value: Any, path: str) -> Config:
        if value is None:
            value = {}
        if not isinstance(value, Mapping):
            raise ConfigError(path, f"{_short(value)} is not a mapping; expected a section ({self.doc})")
        for key in value:
            if not isinstance(key, str):
                raise ConfigError(path, f"key {_short(key)} is not a string")
            if key not in self.fields:
                allowed = ", ".join(sorted(self.fields)) or "none"
                raise ConfigError(_join(path, short(key)), f"unknown key; allowed keys here: {allowed}")
        token = DATA_CONTEXT.set({**DATA_CONTEXT.get(), **self._selected(value, path)}) if self.selects else None
        try:
            return self._validate_fields(value, path)
        finally:
            if token is not None:
                DATA_CONTEXT.reset(token)

    def _selected(self, value: Mapping[str, Any], path: str) -> dict[str, str]:
        """The placeholders this section selects: each selecting field's value (validated) or default."""
        out = {}
        for name, keys in self.selects.items():
            spec: Spec = self
            raw: Any = value
            for key in keys:
                spec = spec.fields[key]  # type: ignore[attr-defined]
                raw = raw.get(key) if isinstance(raw, Mapping) else None
            out[name] = spec.validate(raw, _join(path, ".".join(keys))) if raw is not None else spec.default
        return out

    def _validate_fields(self, value: Mapping[str, Any], path: str) -> Config:
        merged: dict[str, Any] = {}
        if self.data_file is not None:
            name = data_name(self.data_file)
            merged.update(load_data_file(name, self.fields))
        out: dict[str, Any] = {}
        for key, spec in self.fields.items():
            p = _join(path, key)
            if key in value:
                out[key] = spec.validate(value[key], p)
            elif key in merged:
                out[key] = merged[key]
            elif isinstance(spec, Section):
                out[key] = spec.validate({}, p)
            elif spec.default is REQUIRED:
                raise ConfigError(p, f"is required; expected {spec.describe()}")
            else:
                out[key] = spec.default
        return Config(out, path)

    def describe(self) -> str:
        return f"a section ({self.doc})"


def data_name(template: str) -> str:
    """A data file name (under ``skijump/data``) with its placeholders filled in as the scenario selects."""
    return template.format_map({**DATA_CONTEXT_DEFAULTS, **DATA_CONTEXT.get()})


def data_path(name: str) -> Path:
    """The path of data file (or folder) ``name`` under ``skijump/data``."""
    return DATA_DIR / name


def _short(value: Any) -> str:
    """The value's repr, cut short: an error never echoes unbounded input."""
    return short(repr(value))


def load_yaml(path: Path, what: str = "file") -> Any:
    """Read a YAML file by the rules of :mod:`skijump.yamlsafe` (size limit, no aliases, no
    duplicate keys, UTF-8, bounded nesting, YAML 1.2 numbers); any refusal is one ConfigError line."""
    name = short(str(path), 120)
    try:
        return read_yaml(path)
    except OSError as exc:
        raise ConfigError("", f"cannot read {what} {name}: {exc.strerror or exc}") from None
    except YamlRefused as exc:
        raise ConfigError("", f"{what} {name} {exc}") from None


def load_data_file(name: str, fields: Mapping[str, Spec]) -> dict[str, Any]:
    """Load ``skijump/data/<name>`` and validate each entry present against ``fields``.

    Entries absent from the file are left to the caller's defaults; unknown entries are errors.
    """
    path = data_path(name)
    raw = load_yaml(path, "data file")
    if not isinstance(raw, Mapping):
        raise ConfigError(name, "a data file must be a mapping of parameter names to values")
    out: dict[str, Any] = {}
    for key, value in raw.items():
        if key in ("title", "sources", "notes"):
            continue
        if key not in fields:
            raise ConfigError(f"{name}:{key}", "unknown parameter; allowed: " + ", ".join(sorted(fields)))
        out[key] = fields[key].validate(value, f"{name}:{key}")
    return out
