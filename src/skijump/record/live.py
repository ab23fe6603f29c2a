"""Live view: the run's topics served over the Foxglove WebSocket protocol (``--foxglove [PORT]``).

A :class:`LiveView` is a Foxglove SDK server (``foxglove-sdk``) with one channel per recorded topic
(CDR messages, ``ros2msg`` schemas: the definitions the bag embeds), fed the same serialized
messages the bag gets: by the recorder in a distributed run, by the in-process runner, by
``./skijump replay``. The Foxglove app connects to ``ws://HOST:PORT`` (subprotocol ``foxglove.sdk.v1``) and shows the
frames (/tf, /tf_static) and the scene (/scene/markers, /scene/trace) in a 3D panel (fixed frame
``world``).

Never slows the lockstep: :meth:`LiveView.log` hands the bytes to the SDK, which queues them per
viewer (at most :data:`BACKLOG` messages) and drops the oldest when a viewer falls behind; nothing
waits for a viewer. The server binds ``127.0.0.1`` unless given another host (``--foxglove-host``).
"""

from __future__ import annotations

from typing import Any

from skijump.errors import ConfigError
from skijump.record.bag import RECORDED_TOPICS, typestore

DEFAULT_PORT = 8765  # the Foxglove app's default for a WebSocket connection
DEFAULT_HOST = "127.0.0.1"
LIVE_ENV = "SKIJUMP_FOXGLOVE"  # HOST:PORT of the recorder's live view (set by the launcher)
BACKLOG = 1024  # messages queued per viewer before the oldest is dropped (~0.1 s of a run's messages)


def parse_endpoint(host: str, port: int) -> tuple[str, int]:
    """Validated (host, port) of ``--foxglove-host`` and ``--foxglove``."""
    if not 0 <= port <= 65535:
        raise ConfigError("--foxglove", f"port {port} is out of range; allowed 0..65535 (0: any free port)")
    if not host or any(c.isspace() for c in host):
        raise ConfigError("--foxglove-host", f"{host!r} is not a host name or address")
    return host, port


class LiveView:
    """A Foxglove WebSocket server with a channel per topic (``topics``: topic -> ROS type)."""

    def __init__(self, host: str = DEFAULT_HOST, port: int = DEFAULT_PORT, topics: dict[str, str] | None = None) -> None:
        import foxglove

        host, port = parse_endpoint(host, port)
        self._ctx = foxglove.Context()
        try:
            self._server = foxglove.start_server(name="skijump", host=host, port=port, context=self._ctx,
                                                 message_backlog_size=BACKLOG)
        except Exception as exc:  # the SDK raises its own error types (address in use, bad host)
            raise ConfigError("--foxglove", f"cannot serve on {host}:{port}: {exc}") from None
        store = typestore()
        self._channels: dict[str, Any] = {}
        for topic, msgtype in (topics or RECORDED_TOPICS).items():
            msgdef, _ = store.generate_msgdef(msgtype, ros_version=2)
            schema = foxglove.Schema(name=msgtype, encoding="ros2msg", data=msgdef.encode())
            self._channels[topic] = foxglove.Channel(topic, schema=schema, message_encoding="cdr", context=self._ctx)
        self.host, self.port = host, int(self._server.port)

    @property
    def url(self) -> str:
        return f"ws://{self.host}:{self.port}"

    def log(self, topic: str, time_ns: int, cdr: bytes) -> None:
        """Send one serialized message (CDR with its encapsulation header) to every viewer; never waits."""
        channel = self._channels.get(topic)
        if channel is not None:
            channel.log(cdr, log_time=time_ns)

    def log_many(self, records: list[tuple[str, int, bytes]]) -> None:
        """:meth:`log` each (topic, log time ns, CDR bytes) record in order (a step's, as the bag has them)."""
        for topic, time_ns, cdr in records:
            self.log(topic, time_ns, cdr)

    def close(self) -> None:
        self._server.stop()


def add_live_arguments(p: Any) -> None:
    """``--foxglove [PORT]`` and ``--foxglove-host HOST`` (run and replay)."""
    p.add_argument("--foxglove", type=int, nargs="?", const=DEFAULT_PORT, default=None, metavar="PORT",
                   help=f"serve the live 3-D view to the Foxglove app on ws://HOST:PORT (default port {DEFAULT_PORT})")
    p.add_argument("--foxglove-host", default=DEFAULT_HOST, metavar="HOST",
                   help=f"address the live view binds (default {DEFAULT_HOST}; 0.0.0.0: every interface)")
