"""``./skijump run SCENARIO --in-process``: the whole scenario in one process, no ROS graph, with
the same bag as a distributed run (same topics, same messages, same order).

The in-process runner (:func:`skijump.sim.runner.run`) drives the steppers; each step's data is
turned into the messages the nodes would publish (the clock's ``/clock`` and tick included) and the
standard messages the recorder derives from them (:class:`~skijump.nodes.standard_msgs.SceneStream`),
written with the recorder's order and log times: as the run makes them (:func:`run_in_process`,
which also serves a live view), or after the run by a child process while the caller analyses it
(:func:`start_in_process`, for ``./skijump run --in-process``).
"""

from __future__ import annotations

from pathlib import Path

from skijump.errors import SkijumpError
from skijump.nodes.convert import stream_messages
from skijump.nodes.standard_msgs import SceneStream, clock_records
from skijump.params import Config
from skijump.record.bag import BagWriter
from skijump.record.live import LiveView
from skijump.record.messages import stamp_ns, to_cdr
from skijump.record.steptable import STREAMS
from skijump.sim.lockstep import dt_to_ns
from skijump.sim.runner import RunResult, run
from skijump.sim.scenario import scenario_text
from skijump.sim.schedule import StepOutputs
from skijump.tools.forked import ChildFailed, Forked


def step_records(out: StepOutputs, dt_ns: int, dt_s: float, final: bool, scene: SceneStream) -> list[tuple[str, int, bytes]]:
    """(topic, log time ns, CDR bytes) of one step, in the recorder's order: /clock, the tick, then
    every stream of the step table in its order (log time: the message's stamp), then the derived
    standard messages (log time t_k)."""
    k = out.step
    t_ns = k * dt_ns
    data = out._asdict()
    records = [(topic, t_ns, cdr) for topic, cdr in clock_records(k, t_ns, dt_s, final)]
    streams = {stream.name: stream_messages(stream, data[stream.name], k, data) for stream in STREAMS}
    for stream in STREAMS:
        records += [(stream.topic, stamp_ns(m), to_cdr(m)) for m in streams[stream.name]]
    derived = scene.records(k, streams["carrier"][0], streams["aircraft"][0], final)
    return records + [(topic, t_ns, cdr) for topic, cdr in derived]


def run_in_process(scenario: Config, bag_path: Path, storage: str = "mcap", live: LiveView | None = None) -> RunResult:
    """Run ``scenario`` in this process and write its bag to ``bag_path`` (and serve every message
    to ``live``, a :class:`~skijump.record.live.LiveView`, as the run makes them)."""
    scene = SceneStream(scenario, dt_to_ns(scenario.sim.dt_s))
    with BagWriter(bag_path, scenario_text(scenario), storage) as bag:
        return run(scenario, observer=lambda k, out: _write_step(bag, out, scenario, scene, live))


def start_in_process(scenario: Config, bag_path: Path, storage: str = "mcap") -> tuple[RunResult, PendingBag]:
    """Run ``scenario`` in this process, then write its bag in a child process (fork: it inherits
    the run's data, nothing is copied), so that the caller can go on (analysis, figures) on the
    other core; :meth:`PendingBag.wait` returns once the bag is complete, or raises its error."""
    outs: list[StepOutputs] = []
    result = run(scenario, observer=lambda k, out: outs.append(out))

    def write() -> None:
        scene = SceneStream(scenario, dt_to_ns(scenario.sim.dt_s))
        with BagWriter(bag_path, scenario_text(scenario), storage) as bag:
            for out in outs:
                _write_step(bag, out, scenario, scene, None)

    return result, PendingBag(Forked(write), bag_path)


class PendingBag:
    """A bag being written by a child process (:func:`start_in_process`)."""

    def __init__(self, writer: Forked, path: Path) -> None:
        self.writer, self.path = writer, path

    def wait(self) -> None:
        """Return once the bag is written (at once when already waited for); raise the child's
        OSError (a full disk) or SkijumpError."""
        try:
            self.writer.wait()
        except ChildFailed as exc:
            raise SkijumpError(f"writing the bag {self.path} failed: {exc}") from None


def _write_step(bag: BagWriter, out: StepOutputs, scenario: Config, scene: SceneStream, live: LiveView | None) -> None:
    """Write (and serve) one step's messages."""
    records = step_records(out, scene.dt_ns, scenario.sim.dt_s, out.wind is None, scene)
    bag.write_many(records)
    if live is not None:
        live.log_many(records)
