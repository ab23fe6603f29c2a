"""Process entry point shared by every node: arguments, rclpy start-up, spin loop, clean exit.

Each node module has ``main()`` calling :func:`run_node` with a factory; the process is started as
``python -m skijump.nodes.<kind> --scenario FILE --name NAME [--out DIR] [--ros-args ...]``.
Exit codes: 0 done, 1 error (reported on stderr without a traceback), 130 interrupted (SIGINT),
143 terminated (SIGTERM).
"""

from __future__ import annotations

import argparse
import faulthandler
import gc
import os
import resource
import signal
import sys
import threading
from collections.abc import Callable
from pathlib import Path
from typing import Any, NoReturn, Protocol

from skijump.errors import ConfigError, SkijumpError
from skijump.nodes.exit_timer import exit_later
from skijump.params import Config
from skijump.sim.scenario import load_scenario


class Completion:
    """A node's ``done`` flag as a future the spin loop waits on (:func:`run_node`): the executor
    then handles event after event in its own loop, without a return to Python between two (~9 us
    of the ~45 us of main-thread time an event costs), and still stops as soon as ``done`` is set."""

    _finished: Any = None

    @property
    def finished(self) -> Any:
        """An ``rclpy.task.Future`` done once ``done`` is set."""
        if self._finished is None:
            from rclpy.task import Future

            self._finished = Future()
        return self._finished

    @property
    def done(self) -> bool:
        return bool(self.finished.done())

    @done.setter
    def done(self, value: bool) -> None:
        if value and not self.finished.done():
            self.finished.set_result(True)


class ManagedNode(Protocol):
    done: bool
    exit_code: int

    @property
    def finished(self) -> Any: ...

    def start(self) -> None: ...

    def close(self, reason: str) -> None: ...


# the Fast DDS profile of a local run's nodes (each participant announces itself every 250 ms: the
# file says why); a profile the caller chose (the network one) is kept
LOCAL_PROFILE = Path(__file__).resolve().parents[3] / "setup" / "fastdds_local.xml"


def use_local_profile() -> None:
    """Make :data:`LOCAL_PROFILE` this process's Fast DDS profile unless the caller chose one
    (before rclpy starts): every node and console of a local run announces itself alike."""
    os.environ.setdefault("FASTRTPS_DEFAULT_PROFILES_FILE", str(LOCAL_PROFILE))

# wall time the ROS teardown (node, context) gets once the node has closed, s: then the process
# exits anyway with its code (the node's work, the bag included, is finished by then; a teardown
# that hangs would otherwise hold the launcher until its grace runs out: 5 s after an interrupt)
TEARDOWN_LIMIT_S = 3.0
# wall time after that limit before the backstop, s: a call blocked holding the GIL keeps the
# limit's timer from running; then faulthandler prints every thread's stack (where it hangs), and
# half of this later the C library's timer thread ends the process with its code (exit_timer)
TEARDOWN_BACKSTOP_S = 1.0


def process_cpu_s() -> float:
    """CPU time of this process so far (user and system, every thread), s."""
    usage = resource.getrusage(resource.RUSAGE_SELF)
    return usage.ru_utime + usage.ru_stime


def peak_rss_mb() -> float:
    """Peak resident set size of this process so far, MiB (Linux reports it in kB)."""
    return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0


def cpu_line(since: float) -> str:
    """The CPU part of a node's last line: the whole process's, and the part since ``since`` (its
    CPU when the run began for it), which ``./skijump bench run`` adds up over the nodes."""
    cpu = process_cpu_s()
    return f"process CPU {cpu:.2f} s ({cpu - since:.2f} s of it in the run)"


def freeze_heap() -> None:
    """Move everything the start-up created (modules, compiled code, the models) out of the garbage
    collector's reach: its full passes during the run then scan only what the run allocates (they
    were 12.5 % of a floor node's profile samples; measured A/B, the floor no faster, the default
    run 3.68 against 3.44x real time: docs/performance.md). Called once per process, at the end of
    the start-up, before the run's first step."""
    gc.collect()
    gc.freeze()


def parse_args(argv: list[str], description: str) -> tuple[argparse.Namespace, list[str]]:
    import rclpy.utilities

    ros_args = rclpy.utilities.remove_ros_args(argv)
    p = argparse.ArgumentParser(description=description)
    p.add_argument("--scenario", required=True, type=Path, help="scenario YAML file")
    p.add_argument("--name", required=True, help="node name (as in the scenario's nodes list)")
    p.add_argument("--out", type=Path, default=None, help="run output directory")
    return p.parse_args(ros_args[1:]), argv


def node_spec(scenario: Config, name: str) -> Config:
    """The scenario's ``nodes`` entry named ``name`` (a ConfigError naming the field if none is)."""
    spec = next((n for n in scenario.nodes if n.name == name), None)
    if spec is None:
        raise ConfigError("nodes", f"no node named {name!r} in the scenario")
    return spec


def run_node(factory: Callable[[argparse.Namespace, Config], ManagedNode], description: str) -> None:
    """Parse arguments, build the node, spin until it is done; never returns."""
    import rclpy
    from rclpy.executors import ExternalShutdownException
    from rclpy.experimental import EventsExecutor
    from rclpy.signals import SignalHandlerOptions

    try:
        args, argv = parse_args(sys.argv, description)
        scenario = load_scenario(args.scenario)
    except SkijumpError as exc:
        print(f"error: {exc}", file=sys.stderr)
        sys.exit(1)

    got_signal: list[int] = []

    def on_signal(signum: int, _frame: object) -> None:
        got_signal.append(signum)

    use_local_profile()
    rclpy.init(args=argv, signal_handler_options=SignalHandlerOptions.NO)
    signal.signal(signal.SIGINT, on_signal)
    signal.signal(signal.SIGTERM, on_signal)
    node: ManagedNode | None = None
    executor = None
    code = 0
    try:
        node = factory(args, scenario)
        executor = EventsExecutor()
        executor.add_node(node)  # type: ignore[arg-type]
        node.start()
        while not node.done and not got_signal:  # a signal is seen within 0.1 s
            executor.spin_until_future_complete(node.finished, timeout_sec=0.1)
        code = node.exit_code
        if got_signal:
            code = 128 + got_signal[0]
            node.close("interrupted by " + signal.Signals(got_signal[0]).name)
        else:
            node.close("done")
    except SkijumpError as exc:
        print(f"error: {exc}", file=sys.stderr)
        code = 1
        if node is not None:
            node.close(f"error: {exc}")
    except (KeyboardInterrupt, ExternalShutdownException):
        code = 130
        if node is not None:
            node.close("interrupted")
    finally:
        sys.stdout.flush()
        sys.stderr.flush()
    _teardown(rclpy, executor, node, code)


def _teardown(rclpy: Any, executor: Any, node: Any, code: int) -> NoReturn:
    """Shut the executor down, destroy the node and the ROS context (its DDS participant and
    shared-memory files) within :data:`TEARDOWN_LIMIT_S`, then end the process without the
    interpreter's finalization (the node's work is done and its output flushed; a hang while
    Python destroys what is left would hold the launcher). A call that blocks holding the GIL
    stops the limit's timer too: :data:`TEARDOWN_BACKSTOP_S` later the stacks are printed and the
    process ends with ``code`` all the same (:func:`skijump.nodes.exit_timer.exit_later`; where that
    is not available, faulthandler ends it with code 1)."""

    def overdue() -> None:
        print(f"warning: the ROS shutdown did not finish within {TEARDOWN_LIMIT_S:g} s; exiting", file=sys.stderr, flush=True)
        os._exit(code)

    timer = threading.Timer(TEARDOWN_LIMIT_S, overdue)
    timer.daemon = True
    timer.start()
    native = exit_later(TEARDOWN_LIMIT_S + 1.5 * TEARDOWN_BACKSTOP_S, code)
    faulthandler.dump_traceback_later(TEARDOWN_LIMIT_S + TEARDOWN_BACKSTOP_S, exit=not native)
    if executor is not None:
        executor.shutdown(timeout_sec=1.0)
    if node is not None:
        node.destroy_node()
    rclpy.try_shutdown()
    rclpy.utilities.get_default_context().destroy()
    sys.stdout.flush()
    sys.stderr.flush()
    os._exit(code)
