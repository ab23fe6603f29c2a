"""What both consoles share: the ROS node spun in a background thread, the curses screen loop,
clean exit (status 0) on q, Ctrl-C or SIGTERM, also after the run has ended, the run's state
(waiting, running, paused, ended with its outcome) and the formatting of the common status lines.

Shutdown order: the screen loop ends, the ROS thread is told to stop and joined (it spins in short
slices), then the node is destroyed and rclpy shut down: no thread is left inside rclpy when the
interpreter exits (which aborted the process: "terminate called without an active exception")."""

from __future__ import annotations

import contextlib
import curses
import math
import os
import signal
import sys
import threading
import time
from collections.abc import Callable
from typing import Any

from skijump.errors import SkijumpError
from skijump.models.states import PHASES
from skijump.nodes.runtime import use_local_profile

CLOCK_STATES = {0: "waiting for participants", 1: "running", 2: "paused", 3: "finished", 4: "FAILED"}
STATE_FINISHED, STATE_FAILED = 3, 4  # ClockStatus.STATE_* (the message class needs rclpy: not imported here)
PHASE_NAMES = tuple(p.replace("_", " ") for p in PHASES)  # as shown: "deck run"
REFRESH_S = 0.05  # screen refresh and key poll period (20 Hz): smooth for a person, cheap
SPIN_SLICE_S = 0.05  # the ROS thread spins in slices this long, so that it stops within one on quit


def deg(x: float) -> float:
    return math.degrees(x)


def sim_time(msg: Any) -> float:
    return msg.header.stamp.sec + msg.header.stamp.nanosec * 1e-9


def wall_msg(ns: int):
    from builtin_interfaces.msg import Time

    return Time(sec=ns // 1_000_000_000, nanosec=ns % 1_000_000_000)


def clock_line(status: Any, t_sim: float | None) -> str:
    """Clock state, step and the sim time of the latest data (``t_sim = ... s``)."""
    t = "t_sim =   --   s" if t_sim is None else f"t_sim = {t_sim:7.2f} s"
    if status is None:
        return f"clock: (no status yet)   {t}"
    return (f"clock: {CLOCK_STATES.get(status.state, status.state)}  step {status.step}  {t}  "
            f"real-time factor {status.real_time_factor:.2f}  {status.message}").rstrip()


def cm_height(scenario_path: Any) -> float:
    """Height of the carrier frame's origin S above the waterline at rest, m: the scenario's
    ``deck.cm_height_wl_m`` (or the deck data's default without a scenario), so heave = -z_S - it."""
    if scenario_path is not None:
        from skijump.sim.scenario import load_scenario

        return float(load_scenario(scenario_path).deck.cm_height_wl_m)
    from skijump.models.deck import SPEC

    return float(SPEC.validate({}, "deck").cm_height_wl_m)


def deck_line(deck: Any, h_cm: float) -> str:
    """Deck pitch (bow up +), roll, heave (up +, about the waterline at rest) and heave rate of S."""
    if deck is None:
        return "DECK      (no deck state yet)"
    return (f"DECK      pitch {deg(deck.euler.y):+6.2f} deg   roll {deg(deck.euler.x):+6.2f} deg   "
            f"heave {-deck.position.z - h_cm:+6.2f} m   heave rate {-deck.velocity.z:+5.2f} m/s")


def run_outcome(events: dict[str, float]) -> str:
    """The takeoff's outcome from the first time (sim s) of each aircraft event kind seen."""
    if "release" not in events:
        return "no launch (the holdback was never released)"
    if "ramp_exit" not in events:
        return f"launched at t_sim {events['release']:.2f} s, no takeoff (the aircraft never left the ramp)"
    return f"took off: released at t_sim {events['release']:.2f} s, ramp exit at t_sim {events['ramp_exit']:.2f} s"


def run_line(status: Any, events: dict[str, float]) -> str:
    """The run's state for a person: waiting, running, paused, or ended with its outcome."""
    if status is None:
        return "RUN       waiting for the simulation (no clock heard yet)"
    if status.state == STATE_FINISHED:
        return f"RUN       ENDED: {run_outcome(events)}"  # the clock line above shows the clock's own message
    if status.state == STATE_FAILED:
        return f"RUN       FAILED: {status.message}"
    return f"RUN       {CLOCK_STATES.get(status.state, status.state)}"


def ended(status: Any) -> bool:
    return status is not None and status.state in (STATE_FINISHED, STATE_FAILED)


def link_line(what: str, publisher: Any, status: Any = None) -> str:
    n = publisher.get_subscription_count()
    if n:
        return f"link: {what} listening ({n})"
    if ended(status):
        return f"link: {what} gone (the run has ended)"
    return f"link: {what} NOT listening yet (is the run started, same domain?) (0)"


class Console:
    """A console: subclasses create their subscriptions and publishers on ``node`` in ``__init__``
    and implement :meth:`lines` and :meth:`on_key` (False: quit)."""

    title = "console"

    def __init__(self, node: Any, args: Any) -> None:
        from skijump_interfaces.msg import ClockStatus, Event

        from skijump.nodes import topics

        self.node = node
        self.args = args
        self.lock = threading.Lock()  # ROS callbacks (executor thread) vs keys (main thread)
        self.h_cm = cm_height(getattr(args, "scenario", None))
        self.status = None  # the clock's latest ClockStatus
        self.event = None  # the latest aircraft event
        self.events: dict[str, float] = {}  # event kind -> sim time of its first occurrence
        node.create_subscription(ClockStatus, topics.STATUS, self._on_status, topics.STATUS_QOS)
        # the aircraft's event history (transient local): a console started late still gets the run's events
        node.create_subscription(Event, topics.EVENTS, self._on_event, topics.DATA_QOS)

    def _on_status(self, msg: Any) -> None:
        if self.status is not None and msg.state == 0 and ended(self.status):
            self.events = {}  # a new run in the same domain: forget the last one's events
        self.status = msg

    def _on_event(self, msg: Any) -> None:
        self.event = msg
        self.events.setdefault(msg.kind, sim_time(msg))

    def tick(self) -> None:
        """Called at every screen refresh (main thread); subclasses may update time-driven inputs."""

    def lines(self) -> list[str]:
        raise NotImplementedError

    def on_key(self, key: int) -> bool:
        raise NotImplementedError


def run_console(name: str, make: Callable[[Any, Any], Console], args: Any) -> int:
    """Start rclpy in the console's domain, spin in a thread, run the screen until quit."""
    if not (sys.stdin.isatty() and sys.stdout.isatty()):
        raise SkijumpError("a console needs a terminal (run it in a terminal, tmux or ssh -t)")
    import rclpy
    from rclpy.executors import SingleThreadedExecutor
    from rclpy.signals import SignalHandlerOptions

    stop: list[int] = []

    def on_signal(signum: int, _frame: object) -> None:
        stop.append(signum)

    # the nodes' Fast DDS profile (unless the caller chose one, e.g. the network one): the console
    # announces itself every 250 ms, as they do, not every 3 s (Fast DDS's default). A node started
    # after the console may meet it only at its next announcement, and the node's reader of the
    # console's inputs (reliable, transient local, depth 1) then gets its latest input alone: a
    # key held and released in between is lost (setup/fastdds_local.xml)
    use_local_profile()
    rclpy.init(domain_id=args.domain_id, signal_handler_options=SignalHandlerOptions.NO)
    signal.signal(signal.SIGINT, on_signal)
    signal.signal(signal.SIGTERM, on_signal)
    node = rclpy.create_node(name)
    console = make(node, args)
    executor = SingleThreadedExecutor()
    executor.add_node(node)
    halt = threading.Event()

    def spin() -> None:
        with contextlib.suppress(Exception):  # rclpy raises here only while shutting down
            while not halt.is_set():
                executor.spin_once(timeout_sec=SPIN_SLICE_S)

    spinner = threading.Thread(target=spin, name="ros")
    spinner.start()

    def screen(stdscr: Any) -> None:
        with contextlib.suppress(curses.error):
            curses.curs_set(0)
        stdscr.keypad(True)
        while not stop:
            stdscr.timeout(int(REFRESH_S * 1000))
            key = stdscr.getch()
            stdscr.nodelay(True)
            while key != -1:  # take every key typed since the last refresh
                if not console.on_key(key):
                    return
                key = stdscr.getch()
            console.tick()
            draw(stdscr, console.lines())

    os.environ.setdefault("ESCDELAY", "25")  # a lone Esc is not a key here; do not wait 1 s on it
    try:
        curses.wrapper(screen)
    finally:
        halt.set()
        spinner.join()
        executor.shutdown(timeout_sec=1.0)
        node.destroy_node()
        rclpy.try_shutdown()
    return 0  # q, Ctrl-C and SIGTERM all mean "the person is done": a clean exit


def draw(stdscr: Any, lines: list[str]) -> None:
    rows, cols = stdscr.getmaxyx()
    stdscr.erase()
    for i, line in enumerate(lines[: max(rows - 1, 0)]):
        with contextlib.suppress(curses.error):  # the bottom-right cell cannot be written
            stdscr.addnstr(i, 0, line, max(cols - 1, 0))
    stdscr.refresh()


def now_ns() -> int:
    return time.time_ns()
