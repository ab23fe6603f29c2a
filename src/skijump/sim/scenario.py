"""Scenario files: schema, validation and loading.

A scenario is one YAML document (see ``scenarios/*.yaml`` and ``docs/scenarios.md``)::

    name: paper_sea_state_4          # required, a ROS-name-like identifier
    description: ...
    seed: 1                          # all random processes derive from it
    sim:   {dt_s: 0.01, end_time_s: 15}        # macro step (exchange period) and end time
    clock: {mode: asap | paced, rate: 1.0, timeout_s: 10, ...}
    nodes: [{name: carrier, kind: carrier}, ...]   # the lockstep participants (the clock is implicit)
    carrier: ...  deck: ...  airwake: ...  aircraft: ...  pilot: ...  lso: ...   (model sections)

Every section is validated against its schema; unknown keys, wrong types and out-of-range values
are refused with a :class:`~skijump.errors.ConfigError` naming the field, the value and the allowed
range. Model sections come from the model modules' ``SPEC`` (see :data:`MODEL_SECTIONS`).
"""

from __future__ import annotations

import importlib
import re
from collections.abc import Mapping, Sequence
from functools import cache
from pathlib import Path
from typing import Any

from skijump.errors import ConfigError
from skijump.params import Choice, Config, Flag, ListOf, Number, Section, Spec, Text, load_yaml
from skijump.yamlsafe import short

# scenario key -> "module:attribute" of the model section's schema
MODEL_SECTIONS = {
    "carrier": "skijump.models.carrier_motion:SPEC",
    "deck": "skijump.models.deck:SPEC",
    "airwake": "skijump.models.airwake:SPEC",
    "aircraft": "skijump.models.aircraft:SPEC",
    "pilot": "skijump.models.pilot:SPEC",
    "lso": "skijump.models.lso:SPEC",
}

# node kind -> module run as the node's process (python -m <module>)
NODE_KINDS = {
    "probe": "skijump.nodes.probe",
    "carrier": "skijump.nodes.carrier",
    "airwake": "skijump.nodes.airwake",
    "aircraft": "skijump.nodes.aircraft",
    "pilot": "skijump.nodes.pilot",
    "lso": "skijump.nodes.lso",
    "recorder": "skijump.nodes.recorder",
}

_ROS_NAME = re.compile(r"^[A-Za-z][A-Za-z0-9_]{0,62}$")


class NodeName(Text):
    """A ROS node name: a letter, then letters, digits or underscores (at most 63)."""

    def validate(self, value: Any, path: str) -> str:
        if not isinstance(value, str) or not _ROS_NAME.match(value):
            raise ConfigError(path, f"{short(repr(value))} is not a valid node name (a letter, then letters, digits, '_'; at most 63)")
        return value


NODE = Section(
    "a lockstep participant",
    {
        "name": NodeName(doc="unique node name"),
        "kind": Choice(tuple(sorted(NODE_KINDS)), doc="what the node runs"),
        "work_ms": Number("ms", 0.0, 1000.0, default=0.0, doc="probe only: busy time per step (benchmarks)"),
        "storage": Choice(("mcap", "sqlite3"), default="mcap", doc="recorder only: bag storage format"),
        "source": Choice(("automatic", "human"), default="automatic",
                         doc="pilot and lso only: the model decides, or a person at a console (./skijump console)"),
    },
)

SIM = Section(
    "time base",
    {
        "dt_s": Number("s", 1e-4, 0.1, default=0.01, doc="macro step: the exchange period between nodes"),
        "end_time_s": Number("s", 0.0, 3600.0, default=15.0, lo_open=True,
                             doc="sim time at which the run ends at the latest (a run waiting for a person: its maximum)"),
        "after_exit_s": Number("s", 0.0, 600.0, default=15.0, lo_open=True,
                               doc="the run ends this long after the ramp exit, if end_time_s comes later "
                               "(15 s holds the trough, 8-9 s after the exit in the paper's run)"),
    },
)

CLOCK = Section(
    "lockstep clock",
    {
        "mode": Choice(("asap", "paced"), default="asap", doc="as fast as possible, or paced at rate x real time"),
        "rate": Number("-", 0.01, 100.0, default=1.0, doc="pacing factor k (sim seconds per wall second)"),
        "timeout_s": Number("s", 0.1, 600.0, default=10.0, doc="a participant silent this long (wall) ends the run"),
        "discovery_timeout_s": Number("s", 1.0, 600.0, default=60.0,
                                      doc="wall time allowed for every participant to register, and for its first step"),
        "start_paused": Flag(default=False, doc="wait for the resume or step service before the first tick"),
        "progress_period_s": Number("s", 0.1, 60.0, default=1.0, doc="wall period of progress reports"),
        "realtime_priority": Number("-", 0, 49, default=1, integer=True,
                                    doc="SCHED_FIFO priority of the clock and of the participants on each step's "
                                    "critical path (skijump.nodes.priority; needs root or CAP_SYS_NICE), below the kernel's "
                                    "interrupt threads (50); 0: normal scheduling"),
    },
)


@cache
def _model_spec(key: str) -> Spec:
    module, attr = MODEL_SECTIONS[key].split(":")
    spec: Spec = getattr(importlib.import_module(module), attr)
    return spec


@cache
def scenario_spec() -> Section:
    """The whole scenario schema, model sections included."""
    fields: dict[str, Spec] = {
        "name": NodeName(doc="scenario identifier"),
        "description": Text(default="-", max_len=4000),
        "seed": Number("-", 0, 2**32 - 1, default=1, integer=True, doc="seed of every random process"),
        "sim": SIM,
        "clock": CLOCK,
        "nodes": ListOf(NODE, min_len=1, max_len=64, doc="lockstep participants"),
    }
    fields.update(model_spec().fields)
    return Section("scenario", fields, selects=SELECTS)


# the deck is the carrier's, the airframe the aircraft's: the two types select every data file
SELECTS = {"aircraft": ("aircraft", "type"), "carrier": ("carrier", "type")}


@cache
def model_spec() -> Section:
    """The model sections alone (the in-process runner's batch scenarios)."""
    return Section("model sections", {key: _model_spec(key) for key in MODEL_SECTIONS}, selects=SELECTS)


def validate_scenario(doc: Any, source: str = "scenario") -> Config:
    """Validate a parsed scenario document; returns the full Config (defaults filled in)."""
    if not isinstance(doc, Mapping):
        raise ConfigError("", f"{source} must be a YAML mapping of sections, not {type(doc).__name__}")
    cfg = scenario_spec().validate(doc, "")
    names = [n.name for n in cfg.nodes]
    dupes = sorted({n for n in names if names.count(n) > 1})
    if dupes:
        raise ConfigError("nodes", f"node name(s) {', '.join(dupes)} used more than once; names must be unique")
    if "clock" in names:
        raise ConfigError("nodes", "'clock' is reserved for the lockstep clock node")
    humans = [n.name for n in cfg.nodes if n.source == "human"]
    wrong = [n.name for n in cfg.nodes if n.source == "human" and n.kind not in ("pilot", "lso")]
    if wrong:
        raise ConfigError("nodes", f"source: human is only for pilot and lso nodes, not {', '.join(wrong)}")
    if humans and cfg.clock.mode != "paced":
        raise ConfigError(
            "clock.mode", f"{cfg.clock.mode!r} with a human at a console ({', '.join(humans)}); "
            "a person needs the clock paced: mode: paced, rate 1.0 (or a fraction, e.g. 0.5)"
        )
    if cfg.sim.end_time_s < cfg.sim.dt_s:
        raise ConfigError("sim.end_time_s", f"{cfg.sim.end_time_s} is shorter than one step (sim.dt_s = {cfg.sim.dt_s})")
    return cfg


def load_scenario(path: str | Path, sets: Sequence[tuple[str, Any]] = ()) -> Config:
    """Read and validate a scenario file (with its ``base:`` scenarios, see :func:`resolve_base`, and
    the command line's ``--set`` overrides, see :func:`apply_overrides`)."""
    return validate_scenario(scenario_document(path, sets), str(path))


def scenario_document(path: str | Path, sets: Sequence[tuple[str, Any]] = ()) -> Any:
    """The parsed scenario file with its ``base:`` scenarios merged in and ``sets`` applied, not yet
    validated (a document to edit, e.g. in tests, before :func:`validate_scenario`)."""
    p = Path(path)
    return apply_overrides(resolve_base(load_yaml(p, "scenario"), p), sets)


MAX_BASE_DEPTH = 8


def resolve_base(doc: Any, path: Path, chain: tuple[Path, ...] = ()) -> Any:
    """The document with its ``base:`` scenario (a file name relative to ``path``'s folder) merged in:
    the base's sections, overridden key by key by this file's (mappings merge recursively; a number,
    a number with provenance ``{value, unit, source, tag}``, a string or a list replaces the base's)."""
    if not isinstance(doc, Mapping) or "base" not in doc:
        return doc
    base = doc["base"]
    if not isinstance(base, str) or not base:
        raise ConfigError("base", f"{base!r} is not a scenario file name")
    here = path.resolve()
    target = (here.parent / base).resolve()
    if target in (*chain, here):
        raise ConfigError("base", f"{base!r} names a scenario that is already among its bases (a cycle)")
    if len(chain) >= MAX_BASE_DEPTH:
        raise ConfigError("base", f"more than {MAX_BASE_DEPTH} nested base scenarios")
    parent = resolve_base(load_yaml(target, "base scenario"), target, (*chain, here))
    if not isinstance(parent, Mapping):
        raise ConfigError("base", f"base scenario {target} must be a YAML mapping of sections")
    return _merge(parent, {k: v for k, v in doc.items() if k != "base"})


def _merge(base: Mapping[str, Any], over: Mapping[str, Any]) -> dict[str, Any]:
    out = dict(base)
    for key, value in over.items():
        old = out.get(key)
        if isinstance(value, Mapping) and isinstance(old, Mapping) and "value" not in value and "value" not in old:
            out[key] = _merge(old, value)
        else:
            out[key] = value
    return out


def scenario_text(cfg: Config) -> str:
    """The validated scenario, defaults filled in, as YAML (stored with every bag)."""
    import yaml

    return yaml.safe_dump(cfg.to_dict(), sort_keys=False)


# -- command-line overrides (--set KEY=VALUE) ----------------------------------------------------------
_KEY_PART = re.compile(r"^([A-Za-z_][A-Za-z0-9_]*)((?:\[[0-9]+\])*)$")
_FLOAT = re.compile(r"^[-+]?(\d+\.?\d*|\.\d+)[eE][-+]?\d+$")  # 1e-3: YAML 1.1 reads it as a string
OVERRIDE_SOURCE = "command-line override (--set {key}={value!r}; the file's value {old!r}: {source})"


def parse_set(text: str, option: str = "--set") -> tuple[str, Any]:
    """``"KEY=VALUE"`` -> (dotted key, value parsed as a YAML scalar, e.g. ``3``, ``0.5``, ``bow_up``)."""
    key, sep, raw = text.partition("=")
    key = key.strip()
    if not sep or not key:
        raise ConfigError(option, f"{text!r} is not KEY=VALUE (e.g. aircraft.mass_kg=34000)")
    return key, parse_value(raw, key)


def parse_value(raw: str, key: str) -> Any:
    """A command-line value as YAML reads it (``1e-3`` as a number, unlike YAML 1.1)."""
    import yaml

    try:
        value = yaml.safe_load(raw)
    except yaml.YAMLError:
        raise ConfigError(key, f"{raw!r} is not a YAML value") from None
    return float(value) if isinstance(value, str) and _FLOAT.match(value) else value


def key_parts(key: str) -> list[str | int]:
    """``"nodes[1].kind"`` -> ``["nodes", 1, "kind"]``; ConfigError for a malformed key."""
    parts: list[str | int] = []
    for part in key.split("."):
        m = _KEY_PART.match(part)
        if m is None:
            raise ConfigError(key, "is not a dotted key (names of letters, digits and '_', e.g. aircraft.mass_kg, nodes[0].kind)")
        parts.append(m.group(1))
        parts += [int(i) for i in re.findall(r"\[([0-9]+)\]", m.group(2))]
    return parts


def _path(parts: Sequence[str | int]) -> str:
    return "".join(f"[{p}]" if isinstance(p, int) else (f".{p}" if i else p) for i, p in enumerate(parts))


def _is_number_with_provenance(value: Any) -> bool:
    return isinstance(value, Mapping) and "value" in value


def _slot(node: Any, parts: Sequence[str | int], key: str) -> Any:
    """The current value at ``parts[-1]`` of ``node`` (None if absent), after checking that the key
    fits there (a name in a section, an index in range in a list)."""
    part, where = parts[-1], _path(parts[:-1]) or key
    if isinstance(node, list) and isinstance(part, int):
        if part >= len(node):
            raise ConfigError(_path(parts), f"index {part} is out of range; the list has {len(node)} item(s)")
        return node[part]
    if isinstance(node, dict) and isinstance(part, str) and not _is_number_with_provenance(node):
        return node.get(part)
    what = "a list (index it, e.g. nodes[0])" if isinstance(node, list) else "not a section" if isinstance(part, str) else "not a list"
    raise ConfigError(where, f"is {what}; cannot set {key}")


def apply_overrides(doc: Any, sets: Sequence[tuple[str, Any]]) -> Any:
    """A copy of the parsed scenario document ``doc`` with each (dotted key, value) of ``sets`` set, in
    order, before validation (which then names an unknown key or a bad value by its dotted path, as for
    the file). Missing sections along the key are created; a number written with provenance
    ``{value, unit, source, tag}`` keeps its unit, gets the new value and a source naming the override
    (its tag, which rated the file's source, is dropped)."""
    if not sets or not isinstance(doc, Mapping | None):
        return doc  # validate_scenario refuses a document that is not a mapping
    import copy

    out = copy.deepcopy(dict(doc or {}))
    for key, value in sets:
        parts = key_parts(key)
        node: Any = out
        for i in range(1, len(parts)):
            child = _slot(node, parts[:i], key)
            if child is None:  # a section the file leaves to its defaults
                child = node[parts[i - 1]] = {}
            node = child
        old = _slot(node, parts, key)
        if _is_number_with_provenance(old) and not isinstance(value, Mapping):
            source = OVERRIDE_SOURCE.format(key=key, value=value, old=old["value"], source=old.get("source", "-"))
            value = {**{k: v for k, v in old.items() if k != "tag"}, "value": value, "source": source}
        node[parts[-1]] = value
    return out
