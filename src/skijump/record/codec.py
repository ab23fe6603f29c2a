"""A run's messages as flat tuples, and their CDR bytes without message objects.

A message of a type the store holds (:func:`skijump.record.bag.typestore`) is a *flat tuple*: an
instance of a named tuple generated from the type's definition (:func:`flat_type`), whose fields are
the message's primitive and string fields in definition order, a nested message's fields inlined
under its name joined with ``_`` (``header_stamp_sec``, ``header_stamp_nanosec``,
``header_frame_id``, ``step``, ``position_x``, ...). A sequence of messages is one field holding a
tuple of the element type's flat tuples; a sequence or array of numbers one holding a tuple of
them (``uint8``/``char`` sequences: ``bytes``); a sequence of strings, a tuple of ``str``. The
class carries ``__msgtype__`` ("package/msg/Name"), as rosbags' dataclasses do.

:func:`encode` gives exactly the bytes rosbags' encoder gives for the same message (little-endian
CDR, padding zeroed: ``tests/unit/test_codec.py`` checks it for every type of the step table), and
:func:`decode` reads little- or big-endian CDR, ignoring the padding the transport may add at the
end. Each type's encoding is a short list of steps compiled once from its definition: runs of
primitives as one ``struct`` each (their alignment padding inside the run is fixed once the run's
start is aligned), strings, sequences (of a type that is one such run, a Point, as one struct
for the whole sequence), written as Python source and compiled. That is what the
nodes exchange on every data topic: about a third of the time of building rosbags' nested
dataclasses and encoding or decoding them (``docs/performance.md``), which the figures and the
tests still use.

Bytes that are not a message of the type raise :class:`MalformedMessage`.
"""

from __future__ import annotations

import struct
from collections import namedtuple
from collections.abc import Callable
from functools import cache
from itertools import chain
from typing import Any

from skijump.errors import SkijumpError
from skijump.record.bag import typestore

# rosbags' node types of a field definition (rosbags.interfaces.Nodetype), by value
BASE, NAME, ARRAY, SEQUENCE = 1, 2, 3, 4
# struct format character and size (= CDR alignment) of each primitive type
_PRIMITIVES = {"bool": "?", "byte": "B", "char": "B", "int8": "b", "uint8": "B", "int16": "h", "uint16": "H",
               "int32": "i", "uint32": "I", "int64": "q", "uint64": "Q", "float32": "f", "float64": "d"}  # fmt: skip
_STRINGS = ("string",)  # wstring (UTF-16 in CDR) is not supported
_HEADER_LE = b"\x00\x01\x00\x00"  # CDR encapsulation: little endian, no options

# the steps of an encoding (_compile)
_RUN, _STR, _SEQ_MSG, _SEQ_NUM, _SEQ_BYTES, _SEQ_STR, _ARRAY = range(7)


def _zero(char: str) -> Any:
    """The default value of a primitive of struct format ``char``: False, 0.0 or 0."""
    return False if char == "?" else 0.0 if char in "fd" else 0


class MalformedMessage(SkijumpError):
    """Bytes that are not the CDR encoding of a message of the given type."""


class _Layout:
    """One message type's flat fields and the steps that encode and decode them."""

    def __init__(self, msgtype: str) -> None:
        self.msgtype = msgtype
        self.fields: list[str] = []
        self.defaults: list[Any] = []
        self.steps: list[tuple[Any, ...]] = []
        self._run: list[tuple[str, int]] = []  # (format character, size) of the pending run of primitives
        self._add(msgtype, "")
        self._close_run()
        if len(set(self.fields)) != len(self.fields):
            raise SkijumpError(f"{msgtype}: two fields flatten to the same name ({self.fields})")
        self.packed = _packed(self.steps)
        self.cls: Any = namedtuple(msgtype.rsplit("/", 1)[-1], self.fields)  # type: ignore[misc]
        setattr(self.cls, "__msgtype__", msgtype)  # noqa: B010  as rosbags' classes (messages.msgtype_of)
        # compiled (Python source generated from the steps): for a message, and for an element of a sequence
        self.encoder: Callable[[Any, bytearray], None] = _compile(self, _encoder_source, "<", True)
        self.element_encoder: Callable[[Any, bytearray], None] = _compile(self, _encoder_source, "<", False)
        self.decoders: dict[str, Callable[[bytes, int], tuple[Any, int]]] = {
            order: _compile(self, _decoder_source, order, True) for order in "<>"}
        self.element_decoders: dict[str, Callable[[bytes, int], tuple[Any, int]]] = {
            order: _compile(self, _decoder_source, order, False) for order in "<>"}

    def _add(self, msgtype: str, prefix: str) -> None:
        for name, (node, desc) in typestore().fielddefs[msgtype][1]:
            flat = prefix + name
            if node == NAME:
                self._add(desc, flat + "_")
                continue
            if node == BASE and desc[0] in _PRIMITIVES:
                char = _PRIMITIVES[desc[0]]
                self._run.append((char, struct.calcsize(char)))
                self.defaults.append(_zero(char))
            elif node == BASE and desc[0] in _STRINGS:
                self._step(_STR)
                self.defaults.append("")
            elif node in (ARRAY, SEQUENCE):
                self._sequence(node, desc, flat)
            else:
                raise SkijumpError(f"{msgtype}.{flat}: field kind {node} {desc} is not supported")
            self.fields.append(flat)

    def _sequence(self, node: int, desc: Any, flat: str) -> None:
        (sub, subdesc), length = desc
        if sub == NAME:
            if node == ARRAY:
                raise SkijumpError(f"{self.msgtype}.{flat}: fixed arrays of messages are not supported")
            self._step(_SEQ_MSG, layout(subdesc))
            self.defaults.append(())
        elif sub == BASE and subdesc[0] in _STRINGS:
            self._step(_SEQ_STR, length if node == ARRAY else -1)
            self.defaults.append(("",) * length if node == ARRAY else ())
        elif sub == BASE and subdesc[0] in _PRIMITIVES:
            char = _PRIMITIVES[subdesc[0]]
            size = struct.calcsize(char)
            if node == ARRAY:
                self._step(_ARRAY, char, size, length)
                self.defaults.append((_zero(char),) * length)
            elif char == "B":
                self._step(_SEQ_BYTES)
                self.defaults.append(b"")
            else:
                self._step(_SEQ_NUM, char, size)
                self.defaults.append(())
        else:
            raise SkijumpError(f"{self.msgtype}.{flat}: sequences of {subdesc} are not supported")

    def _step(self, kind: int, *args: Any) -> None:
        self._close_run()
        self.steps.append((kind, *args))

    def _close_run(self) -> None:
        """End the pending run of primitives: one struct, aligned to its first element's size, with
        the padding inside it written as pad bytes (a larger alignment later starts a new run)."""
        run, self._run = self._run, []
        while run:
            align, fmt, size, i = run[0][1], "", 0, 0
            while i < len(run) and run[i][1] <= align:
                char, n = run[i]
                pad = -size % n
                fmt += "x" * pad + char
                size += pad + n
                i += 1
            self.steps.append((_RUN, fmt, align, i))
            run = run[i:]


def _packed(steps: list[tuple[Any, ...]]) -> tuple[str, int, int] | None:
    """(struct format, alignment, field count) of a type whose encoding is one run of primitives
    with no padding after its last (a Point, a ColorRGBA): a sequence of it, once aligned, is that
    run repeated, packed in one struct (a trace of 300 points: one call instead of 300)."""
    if len(steps) != 1 or steps[0][0] != _RUN:
        return None
    _, fmt, align, n = steps[0]
    return (fmt, align, n) if struct.calcsize("<" + fmt) % align == 0 else None


@cache
def layout(msgtype: str) -> _Layout:
    """The flat layout of ``msgtype`` (KeyError for a type the store does not hold)."""
    return _Layout(msgtype)


def flat_type(msgtype: str) -> Any:
    """The flat-tuple class of ``msgtype``: a named tuple (module docstring)."""
    return layout(msgtype).cls


def field_index(msgtype: str, field: str) -> int:
    """Position of a flat field in the tuples of ``msgtype`` (ValueError if it has none of that name)."""
    return layout(msgtype).fields.index(field)


def field_span(msgtype: str, first: str, last: str) -> slice:
    """The positions of the flat fields ``first`` to ``last`` of ``msgtype``, both included."""
    return slice(field_index(msgtype, first), field_index(msgtype, last) + 1)


def default(msgtype: str) -> Any:
    """The flat tuple of ``msgtype`` with every field zero, false, "" or empty."""
    lay = layout(msgtype)
    return lay.cls._make(lay.defaults)


# -- the compiled steps --------------------------------------------------------------------------------
# Each type's encoder and decoder is Python source generated from its steps and compiled once: the
# steps in order, a run's struct called with constant offsets while the position is known when the
# function is written (up to the first string), with the position computed from there on.
_ZEROS = tuple(bytes(n) for n in range(8))  # alignment padding of n bytes


class _Source:
    """The lines of one generated function and the names they use."""

    def __init__(self, args: str, order: str, top: bool) -> None:
        self.lines = [f"def f({args}):"]
        self.names: dict[str, Any] = {"U": struct.Struct(order + "I"), "Z": _ZEROS, "struct": struct,
                                      "chain": chain.from_iterable}
        # the position while it is known here: a message's start (after the encapsulation header),
        # not an element's of a sequence
        self.pos: int | None = 4 if top else None

    def add(self, *lines: str) -> None:
        self.lines += ["    " + line for line in lines]

    def name(self, prefix: str, value: Any) -> str:
        key = f"{prefix}{len(self.names)}"
        self.names[key] = value
        return key


def _compile(lay: _Layout, source: Callable[[_Layout, str, bool], _Source], order: str, top: bool) -> Any:
    src = source(lay, order, top)
    namespace = dict(src.names)
    exec(compile("\n".join(src.lines), f"<codec {lay.msgtype} {source.__name__} {order}>", "exec"), namespace)
    return namespace["f"]


def _write_string(expr: str) -> list[str]:
    """Lines that append string ``expr`` at an aligned position: length with the NUL, bytes, NUL."""
    return [f"b = {expr}.encode()", "out += U.pack(len(b) + 1)", "out += b", "out += Z[1]"]


def _encoder_source(lay: _Layout, order: str, top: bool) -> _Source:
    """``f(msg, out)``: append the CDR of flat tuple ``msg`` to ``out`` (a bytearray that holds the
    encapsulation header and anything before it)."""
    src = _Source("m, out", order, top)

    def align(n: int) -> None:
        if src.pos is None:
            src.add(f"out += Z[-(len(out) - 4) % {n}]")
        elif -(src.pos - 4) % n:
            src.add(f"out += Z[{-(src.pos - 4) % n}]")
            src.pos += -(src.pos - 4) % n

    def string(expr: str) -> None:
        align(4)
        src.add(*_write_string(expr))
        src.pos = None

    i = 0
    for step in lay.steps:
        kind = step[0]
        if kind == _RUN:
            _, fmt, n_align, n = step
            st = struct.Struct(order + fmt)
            align(n_align)
            src.add(f"out += {src.name('S', st)}.pack(*m[{i}:{i + n}])")
            src.pos = None if src.pos is None else src.pos + st.size
            i += n
            continue
        if kind == _STR:
            string(f"m[{i}]")
        elif kind == _SEQ_MSG and step[1].packed:
            align(4)
            fmt, n_align, _ = step[1].packed
            src.add(f"out += U.pack(len(m[{i}]))", f"if m[{i}]:", f"    out += Z[-(len(out) - 4) % {n_align}]",
                    f"    out += struct.pack({_repeated(src, order, fmt, f'len(m[{i}])')}, *chain(m[{i}]))")
        elif kind == _SEQ_MSG:
            align(4)
            src.add(f"out += U.pack(len(m[{i}]))", f"for e in m[{i}]:", f"    {src.name('E', step[1].element_encoder)}(e, out)")
        elif kind == _SEQ_BYTES:
            align(4)
            src.add(f"out += U.pack(len(m[{i}]))", f"out += m[{i}]")
        elif kind == _SEQ_NUM:
            align(4)
            fmt = src.name("F", order + "%d" + step[1])
            src.add(f"out += U.pack(len(m[{i}]))", f"if m[{i}]:", f"    out += Z[-(len(out) - 4) % {step[2]}]",
                    f"    out += struct.pack({fmt} % len(m[{i}]), *m[{i}])")
        elif kind == _SEQ_STR:
            if step[1] < 0:
                align(4)
                src.add(f"out += U.pack(len(m[{i}]))")
            src.add(f"for t in m[{i}]:", "    out += Z[-(len(out) - 4) % 4]", *("    " + line for line in _write_string("t")))
        else:  # _ARRAY
            align(step[2])
            src.add(f"out += {src.name('S', struct.Struct(order + step[1] * step[3]))}.pack(*m[{i}])")
        src.pos = None
        i += 1
    src.add("return None")
    return src


def _repeated(src: _Source, order: str, fmt: str, count: str) -> str:
    """An expression: the struct format of ``fmt`` repeated ``count`` (an expression) times."""
    if fmt == fmt[0] * len(fmt):  # one kind of primitive: a count ("<300d" for 100 points)
        return f"{src.name('F', order + '%d' + fmt[0])} % ({count} * {len(fmt)})"
    return f"{src.name('F', order)} + {src.name('F', fmt)} * {count}"


def _read_string(before: str, after: str = "", n: str = "n") -> list[str]:
    """Lines that read the string at ``pos`` (aligned) into ``before`` + its text + ``after``."""
    return [f"{n} = U.unpack_from(data, pos)[0]", f"end = pos + 4 + {n}",
            f"if {n} < 1 or end > len(data) or data[end - 1]:",
            f"    raise ValueError(f'a string of {{{n}}} bytes at {{pos}} in {{len(data)}}')",
            f"{before}data[pos + 4:end - 1].decode(){after}", "pos = end"]


def _decoder_source(lay: _Layout, order: str, top: bool) -> _Source:
    """``f(data, pos)``: (the flat tuple at ``pos`` in ``data``, the position after it)."""
    src = _Source("data, pos", order, top)
    src.names["cls"] = lay.cls
    parts: list[str] = []

    def at() -> str:
        return "pos" if src.pos is None else str(src.pos)

    def align(n: int) -> None:
        if src.pos is None:
            src.add(f"pos += -(pos - 4) % {n}")
        else:
            src.pos += -(src.pos - 4) % n

    def dynamic() -> None:
        if src.pos is not None:
            src.add(f"pos = {src.pos}")
            src.pos = None

    def fixed(target: str, st: struct.Struct, n_align: int) -> None:
        align(n_align)
        src.add(f"{target} = {src.name('S', st)}.unpack_from(data, {at()})")
        if src.pos is None:
            src.add(f"pos += {st.size}")
        else:
            src.pos += st.size

    def string(target: str) -> None:
        align(4)
        dynamic()
        src.add(*_read_string(f"{target} = "))

    def count() -> None:
        align(4)
        dynamic()
        src.add("n = U.unpack_from(data, pos)[0]", "if n > len(data):",
                "    raise ValueError(f'a sequence of {n} elements in {len(data)} bytes')", "pos += 4")

    for k, step in enumerate(lay.steps):
        kind = step[0]
        if kind == _RUN:
            fixed(f"r{k}", struct.Struct(order + step[1]), step[2])
            parts.append(f"r{k}")
            continue
        if kind == _STR:
            string(f"s{k}")
            parts.append(f"(s{k},)")
        elif kind == _SEQ_MSG and step[1].packed:
            count()
            fmt, n_align, n_fields = step[1].packed
            make = src.name("M", step[1].cls._make)
            src.add("if n:", f"    pos += -(pos - 4) % {n_align}",
                    f"    w = struct.unpack_from({_repeated(src, order, fmt, 'n')}, data, pos)",
                    f"    pos += n * {struct.calcsize('<' + fmt)}", f"    v{k} = tuple(map({make}, zip(*[iter(w)] * {n_fields})))",
                    "else:", f"    v{k} = ()")
            parts.append(f"(v{k},)")
        elif kind == _SEQ_MSG:
            count()
            sub = src.name("D", step[1].element_decoders[order])
            src.add(f"v{k} = []", "for _ in range(n):", f"    e, pos = {sub}(data, pos)", f"    v{k}.append(e)")
            parts.append(f"(tuple(v{k}),)")
        elif kind == _SEQ_BYTES:
            count()
            src.add("if pos + n > len(data):", "    raise ValueError(f'{n} bytes at {pos} in {len(data)}')",
                    f"v{k} = data[pos:pos + n]", "pos += n")
            parts.append(f"(v{k},)")
        elif kind == _SEQ_NUM:
            count()
            fmt = src.name("F", order + "%d" + step[1])
            src.add("if n:", f"    pos += -(pos - 4) % {step[2]}", f"    v{k} = struct.unpack_from({fmt} % n, data, pos)",
                    f"    pos += n * {step[2]}", "else:", f"    v{k} = ()")
            parts.append(f"(v{k},)")
        elif kind == _SEQ_STR:
            if step[1] < 0:
                count()
            else:
                dynamic()
                src.add(f"n = {step[1]}")
            src.add(f"v{k} = []", "for _ in range(n):", "    pos += -(pos - 4) % 4",
                    *("    " + line for line in _read_string(f"v{k}.append(", ")", "c")))
            parts.append(f"(tuple(v{k}),)")
        else:  # _ARRAY
            fixed(f"v{k}", struct.Struct(order + step[1] * step[3]), step[2])
            parts.append(f"(v{k},)")
    dynamic()
    src.add(f"return tuple.__new__(cls, {' + '.join(parts) or '()'}), pos")
    return src


# -- encoding and decoding ---------------------------------------------------------------------------------
def encode(msg: Any) -> bytes:
    """The CDR bytes of a flat tuple (little endian, padding zeroed: rosbags' encoding)."""
    out = bytearray(_HEADER_LE)
    layout(msg.__msgtype__).encoder(msg, out)
    return bytes(out)


def decode(data: bytes | bytearray | memoryview, msgtype: str) -> Any:
    """The flat tuple of ``msgtype`` that CDR bytes hold (MalformedMessage if they do not hold one)."""
    lay = layout(msgtype)
    if not isinstance(data, bytes):
        data = bytes(data)
    if len(data) < 4 or data[0] != 0 or data[1] > 1:
        raise MalformedMessage(f"not a {msgtype}: no CDR encapsulation header")
    try:
        return lay.decoders["<" if data[1] else ">"](data, 4)[0]
    except (struct.error, UnicodeDecodeError, ValueError) as exc:
        raise MalformedMessage(f"not a {msgtype}: {exc}") from None


class Template:
    """The CDR bytes of messages of one type whose strings and sequences are the same in every
    message (frame ids, an empty run id, zero covariances): the layout is then fixed, and a
    message's bytes are one ``struct`` call over its numbers (the fixed parts, padding included,
    are constants of the format) instead of the general encoder's run-by-run steps.

    ``fixed``: every string and sequence field of ``msgtype`` by flat name (numbers may be fixed
    too: their runs then go out with the fixed parts); the others, the *values*, are given to
    :meth:`encode` and :meth:`message` in the type's field order (:attr:`fields`).
    ``encode(*values) == encode(message(*values))`` (``tests/unit/test_codec.py``).

    ``element_at``: the bytes of the message as an element of a sequence that starts at that
    offset of its message's CDR (after the encapsulation header, which these bytes do not hold):
    the alignment of its numbers depends on it. Such elements' bytes, one after the other, after
    the bytes before them (:func:`element_templates`), are the message with the sequence."""

    def __init__(self, msgtype: str, element_at: int | None = None, **fixed: Any) -> None:
        lay = layout(msgtype)
        unknown = sorted(set(fixed) - set(lay.fields))
        if unknown:
            raise SkijumpError(f"{msgtype} has no field(s) {', '.join(unknown)}")
        self.msgtype = msgtype
        self._sample = lay.cls._make(lay.defaults)._replace(**fixed)
        if element_at is None:
            data, pos = encode(self._sample), 0  # pos: in the message (after the encapsulation header)
        else:
            out = bytearray(_HEADER_LE) + bytes(element_at)
            lay.element_encoder(self._sample, out)
            data, pos = bytes(out), element_at
        # done: bytes of ``data`` in the format so far (the bytes given start at start_at)
        done = start_at = 0 if element_at is None else 4 + element_at
        self.fields = tuple(f for f in lay.fields if f not in fixed)
        self._at = tuple(lay.fields.index(f) for f in self.fields)
        # the whole message's format, its constant parts, the arguments of its one call in order
        fmt: list[str] = ["<"]
        consts: list[bytes] = []
        args: list[str] = []
        i = 0
        for step in lay.steps:
            kind, names = step[0], lay.fields[i:i + (step[3] if step[0] == _RUN else 1)]
            size = _fixed_size(step, [getattr(self._sample, n) for n in names], pos)
            if kind == _RUN and not set(names) & set(fixed):  # a run of values: the constant bytes before it, then its format
                start = pos + -pos % step[2]
                if start + 4 > done:
                    fmt.append(f"{start + 4 - done}s")
                    args.append(f"C{len(consts)}")
                    consts.append(data[done:start + 4])
                fmt.append(step[1])
                args += [f"v{self.fields.index(n)}" for n in names]
                pos = start + struct.calcsize("<" + step[1])
                done = pos + 4
            elif kind == _RUN and not set(names) <= set(fixed):
                raise SkijumpError(f"{msgtype}: a Template fixes all or none of the numbers {', '.join(names)}")
            elif kind != _RUN and names[0] not in fixed:
                raise SkijumpError(f"{msgtype}.{names[0]}: a Template's strings and sequences are fixed (give its value)")
            else:
                pos += size
            i += len(names)
        if len(data) > done:
            fmt.append(f"{len(data) - done}s")
            args.append(f"C{len(consts)}")
            consts.append(data[done:])
        self._struct = struct.Struct("".join(fmt))
        self.size = self._struct.size  # bytes of every message (or element) it gives
        namespace: dict[str, Any] = {"S": self._struct.pack, **{f"C{k}": c for k, c in enumerate(consts)}}
        values = ", ".join(f"v{k}" for k in range(len(self.fields)))
        exec(compile(f"def f({values}):\n    return S({', '.join(args)})", f"<codec template {msgtype}>", "exec"), namespace)
        self.encode: Callable[..., bytes] = namespace["f"]
        if self.encode(*(getattr(self._sample, f) for f in self.fields)) != data[start_at:]:
            raise SkijumpError(f"{msgtype}: the template's bytes differ from the encoder's")  # a layout not handled here

    def message(self, *values: Any) -> Any:
        """The flat tuple of ``values`` with the fixed fields."""
        merged = list(self._sample)
        for k, v in zip(self._at, values, strict=True):
            merged[k] = v
        return tuple.__new__(type(self._sample), merged)


def element_templates(msgtype: str, *elements: dict[str, Any]) -> tuple[bytes, tuple[Template, ...]]:
    """For messages of ``msgtype``, whose one field is a sequence of messages, with
    ``len(elements)`` of them, element i fixing the strings and sequences ``elements[i]``: (the
    bytes before the elements, the encapsulation header and their count; a :class:`Template` of
    each element at its place). A message's bytes are ``head + b"".join(templates[i].encode(*values_i))``
    (``tests/unit/test_codec.py``)."""
    lay = layout(msgtype)
    if len(lay.steps) != 1 or lay.steps[0][0] != _SEQ_MSG:
        raise SkijumpError(f"{msgtype}: element templates need a message whose one field is a sequence of messages")
    sub, templates, at = lay.steps[0][1].msgtype, [], 4  # the first element after the count
    for fixed in elements:
        templates.append(Template(sub, element_at=at, **fixed))
        at += templates[-1].size
    return _HEADER_LE + struct.pack("<I", len(elements)), tuple(templates)


def _fixed_size(step: tuple[Any, ...], values: list[Any], pos: int) -> int:
    """Bytes a fixed step takes at ``pos`` (from the message's start, after the encapsulation
    header), its alignment padding included."""
    kind = step[0]
    if kind == _RUN:
        return -pos % step[2] + struct.calcsize("<" + step[1])
    pad4 = -pos % 4
    if kind == _STR:
        return pad4 + 4 + len(values[0].encode()) + 1
    if kind == _ARRAY:
        return -pos % step[2] + step[2] * step[3]
    if kind == _SEQ_BYTES:
        return pad4 + 4 + len(values[0])
    if kind == _SEQ_NUM:
        at = pos + pad4 + 4
        return at - pos + ((-at % step[2]) + step[2] * len(values[0]) if values[0] else 0)
    raise SkijumpError("a Template cannot hold a sequence of strings or of messages")
