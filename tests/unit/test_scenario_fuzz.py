"""Property-based fuzzing of the scenario loader: every document is either valid or refused with a
ConfigError naming the field; nothing else (no traceback) ever escapes.

Four generators, 2,700 documents in all, derandomized (the same documents on every run, so CI is
deterministic) and without deadline (the loader's time depends on the machine):
- one-point mutations of the paper scenario (a value replaced by junk or by an out-of-range
  number, a key removed, an unknown key added): the error must name the mutated field or a field
  inside or around it;
- arbitrary nested documents;
- arbitrary YAML text read from a file;
- the paper scenario's text with hostile fragments and bytes inserted (aliases, tags, duplicate
  keys, deep nesting, control characters, invalid UTF-8).
Hostile files (alias bombs, other encodings, 1,000-deep nesting, 50 MB, FIFOs, devices) are each
refused with one line that quotes at most 60 characters of the input.
"""

from __future__ import annotations

import math
import os
import re
import subprocess
import sys
import tempfile
from functools import cache
from pathlib import Path
from typing import Any

import pytest
import yaml
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

import skijump.params as params
from skijump.errors import ConfigError
from skijump.params import Number, Section
from skijump.sim.scenario import load_scenario, scenario_spec, validate_scenario

ROOT = Path(__file__).resolve().parents[2]
BASE = yaml.safe_load((ROOT / "scenarios" / "paper_sea_state_4.yaml").read_text(encoding="utf-8"))

FUZZ = settings(derandomize=True, deadline=None, database=None, suppress_health_check=[HealthCheck.too_slow])


@pytest.fixture(autouse=True, scope="module")
def cached_data_files() -> Any:
    """Data files are read once (the loader re-reads them per document: ~0.1 s a scenario). Their
    validation is the same either way; what is fuzzed is the scenario document."""
    original = params.load_data_file
    cached = cache(lambda name, fields_id: original(name, _FIELDS[fields_id]))
    _FIELDS: dict[int, Any] = {}

    def load(name: str, fields: Any) -> dict[str, Any]:
        _FIELDS[id(fields)] = fields
        return dict(cached(name, id(fields)))

    params.load_data_file = load
    yield
    params.load_data_file = original


def check(doc: Any) -> ConfigError | None:
    """Validate; None if valid, the ConfigError otherwise. Any other exception fails the test."""
    try:
        validate_scenario(doc)
    except ConfigError as exc:
        assert str(exc) and "\n" not in str(exc) and len(str(exc)) < LINE_LIMIT, str(exc)
        return exc
    return None


# -- values ---------------------------------------------------------------------------------------------
junk = st.recursive(
    st.none() | st.booleans() | st.integers(-(2**70), 2**70) | st.floats(allow_nan=True, allow_infinity=True)
    | st.text(max_size=20),
    lambda inner: st.lists(inner, max_size=4) | st.dictionaries(st.text(max_size=8) | st.integers(), inner, max_size=4),
    max_leaves=8,
)


def _paths(doc: Any, prefix: tuple = ()) -> list[tuple]:
    """Every path (tuple of keys / indices) to a node of the document."""
    out = [prefix] if prefix else []
    if isinstance(doc, dict):
        for k, v in doc.items():
            out += _paths(v, (*prefix, k))
    elif isinstance(doc, list):
        for i, v in enumerate(doc):
            out += _paths(v, (*prefix, i))
    return out


PATHS = _paths(BASE)


def _dotted(path: tuple) -> str:
    text = ""
    for k in path:
        text += f"[{k}]" if isinstance(k, int) else (f".{k}" if text else str(k))
    return text


def _tokens(dotted: str) -> list[str]:
    return [t for t in re.split(r"[.\[\]]", dotted) if t]


def _spec_at(path: tuple) -> Any:
    spec: Any = scenario_spec()
    for k in path:
        if isinstance(spec, Section):
            spec = spec.fields.get(k) if isinstance(k, str) else None
        elif hasattr(spec, "item"):
            spec = spec.item
        else:
            return None
        if spec is None:
            return None
    return spec


def _copy(doc: Any) -> Any:
    return yaml.safe_load(yaml.safe_dump(doc))


def _set(doc: Any, path: tuple, value: Any) -> None:
    for k in path[:-1]:
        doc = doc[k]
    doc[path[-1]] = value


def _delete(doc: Any, path: tuple) -> None:
    for k in path[:-1]:
        doc = doc[k]
    del doc[path[-1]]


@st.composite
def mutated(draw: st.DrawFn) -> tuple[Any, tuple, str]:
    """(document, mutated path, what was done)."""
    doc = _copy(BASE)
    path = draw(st.sampled_from(PATHS))
    spec = _spec_at(path)
    how = draw(st.sampled_from(("junk", "range", "delete", "unknown")))
    if how == "range" and isinstance(spec, Number):
        span = max(1.0, abs(spec.hi - spec.lo) if math.isfinite(spec.hi - spec.lo) else 1.0)
        below = spec.lo - draw(st.floats(1e-6, 10.0)) * span if math.isfinite(spec.lo) else None
        above = spec.hi + draw(st.floats(1e-6, 10.0)) * span if math.isfinite(spec.hi) else None
        value = draw(st.sampled_from([v for v in (below, above) if v is not None] or [float("nan")]))
        _set(doc, path, value)
    elif how == "delete" and isinstance(path[-1], str):
        _delete(doc, path)
    elif how == "unknown":
        parent = doc
        for k in path[:-1]:
            parent = parent[k]
        if isinstance(parent, dict):
            key = "zz_" + draw(st.text("abcxyz_", min_size=1, max_size=6))
            parent[key] = draw(junk)
            path = (*path[:-1], key)
        else:
            how = "junk"
            _set(doc, path, draw(junk))
    else:
        how = "junk"
        _set(doc, path, draw(junk))
    return doc, path, how


def test_the_base_document_is_valid() -> None:
    assert check(_copy(BASE)) is None  # so every refusal below is caused by the mutation


@settings(FUZZ, max_examples=700)
@given(mutated())
def test_a_mutated_scenario_is_valid_or_refused_naming_the_field(case: tuple[Any, tuple, str]) -> None:
    doc, path, how = case
    err = check(doc)
    if err is None:
        assert how in ("junk", "delete")  # a junk value that happens to be allowed, or a defaulted key
        return
    got, want = _tokens(err.path), [str(k) for k in path]
    if how == "unknown":  # the base is valid, so the unknown key is the first error: named itself,
        # or inside a number written as {value, unit, source, tag}, by that number's field
        assert err.path in (_dotted(path), _dotted(path[:-1])) and "unknown key" in err.message, (str(err), path)
        return
    # the field named is the mutated one, one inside it (a junk mapping) or one around it (a junk
    # list item, a cross-field check such as end time vs step, or unique node names)
    assert got and got[0] == want[0], (str(err), path)
    n = min(len(got), len(want))
    assert got[:n] == want[:n] or err.path in ("nodes", "sim.end_time_s", "sim.dt_s"), (str(err), path)
    if how == "range":
        spec = _spec_at(path)
        assert any(w in err.message for w in ("out of range", "not finite", "not a whole number")), str(err)
        assert spec.describe() in err.message, str(err)  # the allowed range, with its unit


@settings(FUZZ, max_examples=300)
@given(junk | st.dictionaries(st.sampled_from(sorted(BASE)) | st.text(max_size=6), junk, max_size=6))
def test_an_arbitrary_document_never_raises_anything_but_a_config_error(doc: Any) -> None:
    check(doc)


@settings(FUZZ, max_examples=200)
@given(st.text(max_size=200) | st.builds(lambda d: yaml.safe_dump(d), st.dictionaries(st.sampled_from(sorted(BASE)), junk, max_size=4)))
def test_arbitrary_yaml_text_gives_a_config_error_or_a_scenario(text: str) -> None:
    with tempfile.TemporaryDirectory() as tmp:
        path = Path(tmp) / "s.yaml"
        path.write_text(text, encoding="utf-8")
        try:
            load_scenario(path)
        except ConfigError as exc:
            assert "Traceback" not in str(exc)


@pytest.mark.parametrize(
    "section, key, value, allowed",
    [
        ("aircraft", "mass_kg", -1000.0, "[15000, 40000] kg"),  # negative mass
        ("aircraft", "mass_kg", 0.0, "[15000, 40000] kg"),
        ("deck", "exit_angle_deg", 90.0, "[0.5, 30] deg"),  # a vertical ramp
        ("carrier", "sea_state", 9, "integer in [3, 6]"),  # no data for sea state 9
        ("carrier", "sea_state", 4.5, "integer in [3, 6]"),
        ("carrier", "speed_mps", -5.0, "[0, 20] m/s"),
        ("sim", "dt_s", 0.0, "[0.0001, 0.1] s"),
    ],
)
def test_physically_impossible_values_are_refused_with_the_allowed_range(section: str, key: str, value: Any, allowed: str) -> None:
    doc = _copy(BASE)
    doc[section][key] = value
    err = check(doc)
    assert err is not None and err.path == f"{section}.{key}", err
    assert allowed in err.message, err.message


def test_an_unknown_sea_state_name_is_refused() -> None:
    doc = _copy(BASE)
    doc["carrier"]["sea_state"] = "four"
    err = check(doc)
    assert err is not None and err.path == "carrier.sea_state" and "not a number" in err.message, err


# -- hostile files --------------------------------------------------------------------------------------
BASE_TEXT = (ROOT / "scenarios" / "paper_sea_state_4.yaml").read_text(encoding="utf-8")
LINE_LIMIT = 500 - len("skijump: error: ")  # the CLI prints "skijump: error: <message>" on one line
BOMB = 'a: &a ["lol","lol","lol","lol","lol","lol","lol","lol","lol"]\n' + "".join(
    f"{c}: &{c} [{', '.join([f'*{p}'] * 9)}]\n" for p, c in zip("abcdefgh", "bcdefghi")
)  # "billion laughs": 9**9 strings once expanded


def refusal(path: Path) -> str:
    """The one-line refusal of a file (it must be refused, as a ConfigError)."""
    with pytest.raises(ConfigError) as info:
        load_scenario(path)
    text = str(info.value)
    assert "\n" not in text and len(text) < LINE_LIMIT, text
    return text


HOSTILE = {
    "alias bomb": (BOMB.encode(), "has an anchor or alias at line 1, column 4"),
    "one alias": (BASE_TEXT.replace("seed: 1", "seed: &s 1\ndescription: *s").encode(), "has an anchor or alias"),
    "duplicate top-level key": ((BASE_TEXT + "\nseed: 2\n").encode(), "repeats the key 'seed' at line"),
    "duplicate nested key": (BASE_TEXT.replace("sim:\n", "sim:\n  dt_s: 0.02\n", 1).encode(), "repeats the key 'dt_s'"),
    "latin-1": (BASE_TEXT.replace("-", "\u00e9", 1).encode("latin-1", "replace"), "is not UTF-8 text (byte 0xe9 at offset"),
    "UTF-16": (BASE_TEXT.encode("utf-16"), "is not UTF-8 text (byte 0xff at offset 0)"),
    "UTF-8 with BOM": (b"\xef\xbb\xbf" + BASE_TEXT.encode(), "byte-order mark"),
    "binary": (bytes(range(256)) * 4, "is not UTF-8 text"),
    "NUL character": (b"name: a\x00b\n", "has the character #x0000"),
    "1000-deep flow nesting": (b"[" * 1000 + b"]" * 1000, "is nested deeper than 16 levels"),
    "100-deep block nesting": ("".join("  " * i + f"k{i}:\n" for i in range(100)).encode(), "is nested deeper than 16 levels"),
    "python tag": (b'name: !!python/object/apply:os.system ["true"]\n', "has the tag tag:yaml.org,2002:python/object/apply"),
    "set tag": (b"nodes: !!set {a, b}\n", "has the tag tag:yaml.org,2002:set"),
    "over the size limit": (b"nodes:\n" + b"  - 1\n" * 12_000, "is larger than 64 KiB"),
    "50 kB name": (("name: " + "x" * 50_000 + "\n").encode(), "is not a valid node name"),
    "50 kB key": (("x" * 50_000 + ": 1\n").encode(), "is not valid YAML at line 1"),
    "50 kB number": (BASE_TEXT.replace("seed: 1", "seed: " + "9" * 50_000).encode(), "has an integer of 50000 digits at line"),
}


@pytest.mark.parametrize("name", sorted(HOSTILE))
def test_a_hostile_file_is_refused_in_one_bounded_line(name: str, tmp_path: Path) -> None:
    data, expected = HOSTILE[name]
    path = tmp_path / "s.yaml"
    path.write_bytes(data)
    text = refusal(path)
    assert expected in text, text
    assert len(text) < 300, text  # never an echo of the input: at most 60 characters of it


def test_a_50_mb_file_is_refused_by_its_size_without_being_read(tmp_path: Path) -> None:
    path = tmp_path / "huge.yaml"
    with path.open("wb") as f:  # sparse: 50 MB long, nothing written (reading it all would take seconds)
        f.truncate(50 * 1024 * 1024)
    assert "is larger than 64 KiB" in refusal(path)


def test_fifos_devices_and_directories_are_refused_without_blocking(tmp_path: Path) -> None:
    fifo = tmp_path / "fifo.yaml"
    os.mkfifo(fifo)  # nobody writes it: opening it for reading would block forever
    assert "is a FIFO, not a regular file" in refusal(fifo)
    assert "is a device or socket, not a regular file" in refusal(Path("/dev/zero"))
    assert "is a directory, not a regular file" in refusal(tmp_path)


def test_scalars_follow_the_yaml_1_2_core_schema(tmp_path: Path) -> None:
    path = tmp_path / "s.yaml"
    text = BASE_TEXT.replace("seed: 1", "seed: 0x10")
    text = re.sub(r"dt_s: [0-9.]+", "dt_s: 1e-3", text, count=1)
    path.write_text(text, encoding="utf-8")
    cfg = load_scenario(path)
    assert cfg.sim.dt_s == 0.001 and cfg.seed == 16
    path.write_text(text.replace("mode: asap", "mode: asap\n  start_paused: yes"), encoding="utf-8")
    assert "clock.start_paused: 'yes' is not a boolean" in refusal(path)  # YAML 1.1's yes is a string in 1.2
    path.write_text(text.replace("seed: 0x10", "seed: 010"), encoding="utf-8")
    assert load_scenario(path).seed == 10  # not octal 8 (YAML 1.1)


def _depth(spec: Any) -> int:
    """Nesting levels a document of this spec needs (a number may be a {value: [...]} mapping)."""
    if isinstance(spec, Section):
        return 1 + max((_depth(s) for s in spec.fields.values()), default=0)
    if hasattr(spec, "item"):
        return 1 + _depth(spec.item)
    return 2 if hasattr(spec, "length") else 1  # a vector: a list, in a {value, unit} mapping at most


def test_the_depth_limit_leaves_room_for_the_deepest_valid_scenario() -> None:
    from skijump.yamlsafe import MAX_DEPTH

    assert _depth(scenario_spec()) + 1 <= MAX_DEPTH  # +1: the {value, unit} wrapper of a number


HOSTILE_FRAGMENTS = ("&a x", "*a", "!!python/name:os.system", "seed: 2", "[[[[[[[[[[[[[[[[[[", "{{{{{{{{{{{{{{{{{{",
                     "\x00", "\ufeff", "\x85", ": : :", "? [a]: 1", "\t", "%YAML 1.1", "---", "...", "'unclosed", '"\\x')  # fmt: skip


@settings(FUZZ, max_examples=1500)
@given(st.integers(0, len(BASE_TEXT)), st.lists(st.sampled_from(HOSTILE_FRAGMENTS) | st.text(max_size=8), min_size=1, max_size=4),
       st.binary(max_size=16), st.booleans())  # fmt: skip
def test_the_paper_scenario_with_hostile_insertions_is_valid_or_refused_in_one_line(
    at: int, fragments: list[str], raw: bytes, use_raw: bool
) -> None:
    data = (BASE_TEXT[:at] + "".join(fragments) + BASE_TEXT[at:]).encode("utf-8")
    if use_raw:
        data = data[: at] + raw + data[at:]
    with tempfile.TemporaryDirectory() as tmp:
        path = Path(tmp) / "s.yaml"
        path.write_bytes(data)
        try:
            load_scenario(path)
        except ConfigError as exc:
            assert "\n" not in str(exc) and len(str(exc)) < LINE_LIMIT, str(exc)


@pytest.mark.parametrize("name", ["alias bomb", "UTF-16", "1000-deep flow nesting", "duplicate top-level key"])
def test_check_exits_2_with_one_line_for_a_hostile_file(name: str, tmp_path: Path) -> None:
    path = tmp_path / "s.yaml"
    path.write_bytes(HOSTILE[name][0])
    res = subprocess.run([sys.executable, "-m", "skijump.cli", "check", str(path)], capture_output=True, text=True, timeout=60)
    assert res.returncode == 2 and res.stdout == "", res
    lines = res.stderr.splitlines()
    assert len(lines) == 1 and lines[0].startswith("skijump: error: scenario ") and len(lines[0]) < 500, res.stderr
    assert HOSTILE[name][1] in lines[0]
