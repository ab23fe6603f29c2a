"""Reading YAML that may be hostile: bounded size, time and memory, one-line errors.

:func:`read_yaml` reads a scenario, data or metadata file as a YAML 1.2 document under these rules:

- the path must name a regular file (a FIFO, device or directory is refused before it is read, so
  it cannot block) of at most :data:`MAX_BYTES`;
- the text must be UTF-8 (a byte-order mark, UTF-16 or latin-1 is refused with the byte offset);
- anchors and aliases (``&a``, ``*a``) are refused: no document can expand ("billion laughs");
- a mapping may not repeat a key (YAML forbids it; PyYAML would keep the last one silently);
- nesting is limited to :data:`MAX_DEPTH` levels (the scenario schema needs 6);
- plain scalars resolve by the YAML 1.2 core schema: ``1e-3`` is a number, ``yes``/``on`` are
  strings, ``010`` is ten, no dates or sexagesimals.

Every refusal is a :class:`YamlRefused` whose message is one line that never echoes more than
:data:`ECHO` characters of the input.
"""

from __future__ import annotations

import os
import re
import stat
from pathlib import Path
from typing import Any

import yaml
from yaml.composer import Composer
from yaml.constructor import SafeConstructor
from yaml.events import AliasEvent, CollectionStartEvent
from yaml.parser import Parser
from yaml.reader import Reader, ReaderError
from yaml.resolver import BaseResolver
from yaml.scanner import Scanner

MAX_BYTES = 64 * 1024  # scenarios are ~4 kB; the worst 64 KiB document loads in ~0.2 s (idle machine)
MAX_DEPTH = 16  # the scenario schema needs 7 levels (aircraft.gear.units.main.field.{value}: list)
MAX_DIGITS = 40  # an integer longer than this is no parameter (Python refuses > 4300 digits anyway)
ECHO = 60  # at most this many characters of input quoted in an error
_TAGS = frozenset(f"tag:yaml.org,2002:{t}" for t in ("str", "int", "float", "bool", "null", "seq", "map"))


class YamlRefused(ValueError):
    """The file was refused; ``str()`` is one line, a predicate of the file ("is not UTF-8 text ...")."""


def short(text: object, limit: int = ECHO) -> str:
    """``repr``-like text cut to ``limit`` characters, one line."""
    s = text if isinstance(text, str) else repr(text)
    s = s.replace("\n", "\\n").replace("\r", "\\r")
    return s if len(s) <= limit else s[: limit - 3] + "..."


def _where(mark: Any) -> str:
    return f"line {mark.line + 1}, column {mark.column + 1}" if mark is not None else "an unknown position"


class _Rules(Any):  # a mixin over PyYAML's composer and safe constructor
    """The refusals, on top of a parser, PyYAML's composer and its safe constructor."""

    _depth = 0

    def compose_node(self, parent: Any, index: Any) -> Any:
        event = self.peek_event()
        if isinstance(event, AliasEvent) or getattr(event, "anchor", None) is not None:
            raise YamlRefused(f"has an anchor or alias at {_where(event.start_mark)} (not allowed: they can expand without bound)")
        tag = getattr(event, "tag", None)
        if tag not in (None, "!") and tag not in _TAGS:
            raise YamlRefused(f"has the tag {short(tag)} at {_where(event.start_mark)} (not allowed)")
        if isinstance(event, CollectionStartEvent):
            self._depth += 1
            if self._depth > MAX_DEPTH:
                raise YamlRefused(f"is nested deeper than {MAX_DEPTH} levels at {_where(event.start_mark)}")
            try:
                return super().compose_node(parent, index)
            finally:
                self._depth -= 1
        return super().compose_node(parent, index)

    def construct_mapping(self, node: Any, deep: bool = False) -> Any:
        seen: set[Any] = set()
        for key_node, _ in node.value:
            key = self.construct_object(key_node, deep=True)
            try:
                if key in seen:
                    raise YamlRefused(f"repeats the key {short(repr(key))} at {_where(key_node.start_mark)}")
                seen.add(key)
            except TypeError:
                raise YamlRefused(f"has a mapping key that is not a scalar at {_where(key_node.start_mark)}") from None
        return super().construct_mapping(node, deep=deep)


def _int(loader: _Loader, node: Any) -> int:
    text = loader.construct_scalar(node)
    sign = -1 if text[0] == "-" else 1
    digits = text.lstrip("+-")
    base = 8 if digits.startswith("0o") else 16 if digits.startswith("0x") else 10
    if len(digits) > MAX_DIGITS:
        raise YamlRefused(f"has an integer of {len(digits)} digits at {_where(node.start_mark)} (at most {MAX_DIGITS})")
    return sign * int(digits[2:] if base != 10 else digits, base)


def _float(loader: _Loader, node: Any) -> float:
    text = loader.construct_scalar(node).lower()
    if text.endswith((".inf", ".nan")):
        value = float("nan") if text.endswith("nan") else float("inf")
        return -value if text.startswith("-") else value
    return float(text)


class _Core(BaseResolver):
    """Plain scalars by the YAML 1.2 core schema (https://yaml.org/spec/1.2.2/#1032-tag-resolution)."""


_CORE = (
    ("tag:yaml.org,2002:null", r"^(?:~|null|Null|NULL|)$", ["~", "n", "N", ""]),
    ("tag:yaml.org,2002:bool", r"^(?:true|True|TRUE|false|False|FALSE)$", list("tTfF")),
    ("tag:yaml.org,2002:int", r"^(?:[-+]?[0-9]+|0o[0-7]+|0x[0-9a-fA-F]+)$", list("-+0123456789")),
    ("tag:yaml.org,2002:float",
     r"^(?:[-+]?(?:\.[0-9]+|[0-9]+(?:\.[0-9]*)?)(?:[eE][-+]?[0-9]+)?|[-+]?\.(?:inf|Inf|INF)|\.(?:nan|NaN|NAN))$",
     list("-+.0123456789")),
)  # fmt: skip
for _tag, _regexp, _first in _CORE:
    _Core.add_implicit_resolver(_tag, re.compile(_regexp), _first)

if yaml.__with_libyaml__:  # libyaml's parser (C, ~10x faster), the rules above in Python
    from yaml._yaml import CParser

    class _Loader(_Rules, Composer, CParser, SafeConstructor, _Core):
        def __init__(self, stream: str) -> None:
            CParser.__init__(self, stream)
            Composer.__init__(self)
            SafeConstructor.__init__(self)
            _Core.__init__(self)

else:  # pragma: no cover - PyYAML without libyaml

    class _Loader(_Rules, Reader, Scanner, Parser, Composer, SafeConstructor, _Core):  # type: ignore[no-redef]
        def __init__(self, stream: str) -> None:
            Reader.__init__(self, stream)
            Scanner.__init__(self)
            Parser.__init__(self)
            Composer.__init__(self)
            SafeConstructor.__init__(self)
            _Core.__init__(self)


_Loader.add_constructor("tag:yaml.org,2002:int", _int)
_Loader.add_constructor("tag:yaml.org,2002:float", _float)


def read_text(path: Path, limit: int = MAX_BYTES) -> str:
    """The UTF-8 text of a regular file of at most ``limit`` bytes (OSError or YamlRefused)."""
    fd = os.open(path, os.O_RDONLY | os.O_NONBLOCK | getattr(os, "O_CLOEXEC", 0))  # a FIFO must not block
    try:
        mode = os.fstat(fd).st_mode
        if not stat.S_ISREG(mode):
            kind = "a directory" if stat.S_ISDIR(mode) else "a FIFO" if stat.S_ISFIFO(mode) else "a device or socket"
            raise YamlRefused(f"is {kind}, not a regular file")
        data = os.read(fd, limit + 1)
    finally:
        os.close(fd)
    if len(data) > limit:
        raise YamlRefused(f"is larger than {limit // 1024} KiB (the limit for this file)")
    try:
        text = data.decode("utf-8")
    except UnicodeDecodeError as exc:
        raise YamlRefused(f"is not UTF-8 text (byte 0x{data[exc.start]:02x} at offset {exc.start})") from None
    if text.startswith("\ufeff"):
        raise YamlRefused("starts with a byte-order mark; save it as UTF-8 without one")
    return text


def parse(text: str) -> Any:
    """Parse one YAML document with the rules above (YamlRefused on any error)."""
    loader = None
    try:
        loader = _Loader(text)
        return loader.get_single_data()
    except ReaderError as exc:
        raise YamlRefused(f"has the character #x{exc.character:04x} at position {exc.position} (not allowed in YAML)") from None
    except yaml.MarkedYAMLError as exc:
        problem = short(exc.problem or exc.context or "malformed", 160)
        raise YamlRefused(f"is not valid YAML at {_where(exc.problem_mark)}: {problem}") from None
    except yaml.YAMLError as exc:
        raise YamlRefused("is not valid YAML: " + short(str(exc), 160)) from None
    finally:
        if loader is not None:
            loader.dispose()


def read_yaml(path: Path, limit: int = MAX_BYTES) -> Any:
    """Read and parse a YAML file (OSError if it cannot be read, YamlRefused if it is refused)."""
    return parse(read_text(path, limit))
