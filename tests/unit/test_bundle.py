"""Bundles: what goes in comes out, byte for byte and decodable; a bundle that does not add up is
refused; no reader takes in bundles a stream whose producer waits for that reader (a deadlock)."""

from __future__ import annotations

import pytest
from rclpy.serialization import serialize_message

from skijump.record.bag import typestore
from skijump.record.bundle import MalformedBundle, pack, unpack
from skijump.record.steptable import BUNDLE_TYPE, PRODUCER, STAGES, STREAMS, bundle_of, in_bundles, message_class


def test_a_bundle_carries_each_message_byte_for_byte_through_the_wire_format() -> None:
    # one message of every stream, each with its own step, as a participant would publish them
    sent = [(s.topic, serialize_message(message_class(s.msgtype)(step=k))) for k, s in enumerate(STREAMS)]
    wire = serialize_message(message_class(BUNDLE_TYPE)(**pack(sent)))  # as a node publishes it
    store = typestore()
    got = store.deserialize_cdr(wire, BUNDLE_TYPE)  # as its readers decode it
    parts = unpack(got.topics, got.sizes.tolist(), got.data.tobytes())
    assert parts == sent
    for (topic, data), (k, s) in zip(parts, enumerate(STREAMS), strict=True):
        assert store.deserialize_cdr(data, s.msgtype).step == k, topic
    assert unpack(**pack([])) == []


@pytest.mark.parametrize(("topics", "sizes", "data", "why"), [
    (["/a", "/b"], [2], b"xy", "2 topics, 1 sizes adding up to 2 bytes, 2 bytes of data"),
    (["/a"], [3], b"xy", "1 topics, 1 sizes adding up to 3 bytes, 2 bytes of data"),
    (["/a"], [1], b"xy", "1 topics, 1 sizes adding up to 1 bytes, 2 bytes of data"),
])  # fmt: skip
def test_a_bundle_whose_sizes_do_not_fit_its_data_is_refused(topics: list[str], sizes: list[int], data: bytes, why: str) -> None:
    with pytest.raises(MalformedBundle, match=why):
        unpack(topics, sizes, data)


def _waits_for(stage: str) -> set[str]:
    """Every stage whose outputs ``stage`` needs, directly or through others (its inputs' producers)."""
    seen: set[str] = set()
    todo = [stage]
    while todo:
        for name in next(st for st in STAGES if st.node == todo.pop()).inputs:
            producer = PRODUCER[name].node
            if producer not in seen:
                seen.add(producer)
                todo.append(producer)
    return seen


def test_no_reader_takes_in_bundles_what_its_producer_waits_for_it_to_make() -> None:
    # A bundle goes out with an acknowledgement, up to 8 steps after its messages: a producer that
    # needs, even through others, what its bundled reader makes from them would wait for ever.
    bundled = [(name, st.node) for st in STAGES for name in st.inputs if in_bundles(name, recorder=False)]
    assert bundled, "the carrier's readers take its stream in bundles"
    for name, reader in bundled:
        assert reader not in _waits_for(PRODUCER[name].node), (name, reader)
    # the recorder takes every stream in bundles, one topic per producing stage
    assert all(in_bundles(s.name, recorder=True) for s in STREAMS)
    topics = {PRODUCER[s.name].node: bundle_of(s.topic) for s in STREAMS}
    assert len(set(topics.values())) == len(topics) == len(STAGES)
