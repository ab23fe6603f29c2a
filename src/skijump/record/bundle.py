"""Bundles: the messages one participant published between two acknowledgements, as one message.

A ``skijump_interfaces/msg/Bundle`` (msgs/skijump_interfaces/msg/Bundle.msg) holds the topic of each
message, the size of its CDR bytes and the bytes one after another, in publication order. Which
readers take which streams in bundles: :func:`skijump.record.steptable.in_bundles`; the nodes'
side (sending one with each acknowledgement, handing each message to its input):
:class:`skijump.nodes.participant.LockstepNode`. Plain data, no rclpy.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any


class MalformedBundle(ValueError):
    """A bundle whose topics, sizes and data do not fit together (it is not a participant's)."""


def pack(messages: Sequence[tuple[str, bytes]]) -> dict[str, Any]:
    """The fields (``topics``, ``sizes``, ``data``) of the bundle of ``messages``: (topic, CDR bytes)."""
    return {"topics": [t for t, _ in messages], "sizes": [len(d) for _, d in messages],
            "data": b"".join(d for _, d in messages)}  # fmt: skip


def unpack(topics: Sequence[str], sizes: Sequence[int], data: bytes) -> list[tuple[str, bytes]]:
    """The (topic, CDR bytes) of a bundle's messages, in order (:exc:`MalformedBundle` when its
    sizes do not match its topics or do not add up to its data)."""
    if len(sizes) != len(topics) or sum(sizes) != len(data):
        raise MalformedBundle(f"{len(topics)} topics, {len(sizes)} sizes adding up to {sum(sizes)} bytes, "
                              f"{len(data)} bytes of data")  # fmt: skip
    out, start = [], 0
    for topic, size in zip(topics, sizes, strict=True):
        out.append((topic, data[start : start + size]))
        start += size
    return out
