"""The launcher: starts a scenario's nodes as separate OS processes and supervises them.

What it does:
- starts the lockstep clock and every node of the scenario's ``nodes`` list (or a subset, so that
  the others can run on another machine), each as ``python -m <module> --scenario ... --name ...``
  in its own process group, with ``ROS_DOMAIN_ID`` set and discovery limited to the local host
  unless the network is asked for (``network``: the whole subnet; ``peers``: ``ROS_STATIC_PEERS``);
  network runs use the Fast DDS profile ``setup/fastdds_network.xml`` (UDP only, 20 ms
  heartbeats: see docs/multihost.md) unless ``FASTRTPS_DEFAULT_PROFILES_FILE`` is already set;
- ties every node to its life: a node gets SIGTERM when the launcher dies, even by SIGKILL (Linux
  parent-death signal), so no stale node of a crashed launcher lingers into the next run;
- prefixes every line a node prints with ``[name]``;
- waits for the clock: the clock starts the run only when every participant has registered, and
  reports progress (sim time, real-time factor);
- ends cleanly: on Ctrl-C or SIGTERM it interrupts every node (SIGINT, then SIGTERM, then SIGKILL
  after grace periods) and exits 130 / 143; when any node dies it stops the rest and exits 1 with a
  message naming the node. A recorder that died without closing its bag (SIGKILL) leaves a
  truncated MCAP file: the launcher keeps it as ``bag-unclosed`` and recovers it as ``bag``
  (:func:`skijump.record.bag.recover_bag`), marked incomplete with the reason;
- cleans up: once every node has exited, it removes the Fast DDS shared-memory files in
  ``/dev/shm`` created by the run that no live process uses (:mod:`skijump.tools.shm`).
"""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import threading
import time
from collections.abc import Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import IO

from skijump.errors import BagError, ConfigError, SkijumpError
from skijump.nodes.auth import KEY_ENV
from skijump.params import Config
from skijump.sim.scenario import NODE_KINDS

CLOCK_NAME = "clock"
CLOCK_MODULE = "skijump.nodes.clock"
FLOOR_MODULE = "skijump.nodes.floor"  # every participant as its floor (the exchange graph, no model compute)
GRACE_S = 5.0  # wall time a node gets to finish after SIGINT before SIGTERM
# wall time a node gets to exit once the run is complete (closing its bag, shutting rclpy down): on a
# loaded 2-core machine six nodes exiting at once took more than 5 s
END_GRACE_S = 15.0
ROOT = Path(__file__).resolve().parents[3]
NETWORK_PROFILE = ROOT / "setup" / "fastdds_network.xml"
PR_SET_PDEATHSIG = 1  # linux/prctl.h
# the highest domain id whose ports lie below Linux's ephemeral range (32768 and up: ROS 2's "About
# Domain ID"); above it another program's socket can take one of the domain's ports, and discovery
# then fails at random
SAFE_DOMAIN_MAX = 101


def domain_warning(domain_id: int) -> str | None:
    """What the launcher says of a domain id above :data:`SAFE_DOMAIN_MAX` (None for one at or below)."""
    if domain_id <= SAFE_DOMAIN_MAX:
        return None
    return (f"ROS_DOMAIN_ID {domain_id} is above {SAFE_DOMAIN_MAX}: its ports are in Linux's ephemeral range, where "
            "another socket can take one and a node or console then fails to meet the others at random; "
            f"choose one in [0, {SAFE_DOMAIN_MAX}]")




class LaunchError(SkijumpError):
    """The run failed: a node died, timed out or the run was interrupted."""

    def __init__(self, message: str, code: int = 1) -> None:
        super().__init__(message)
        self.code = code


@dataclass
class NodeProcess:
    name: str
    module: str
    proc: subprocess.Popen[bytes]
    reader: threading.Thread
    tail: list[str] = field(default_factory=list)  # last lines printed, for error reports

    @property
    def returncode(self) -> int | None:
        return self.proc.poll()


def node_env(domain_id: int, network: bool, peers: Sequence[str] = ()) -> dict[str, str]:
    """Environment of every node process: the caller's, plus domain id and discovery range.

    Discovery stays on this host (``LOCALHOST``) unless ``network`` (``SUBNET``: multicast on every
    interface) or ``peers`` (``ROS_STATIC_PEERS``: unicast to those addresses, which works with
    either range; a ``ROS_STATIC_PEERS`` the caller exported counts as ``peers``). Network runs get
    the Fast DDS network profile unless one is already chosen."""
    env = dict(os.environ)
    peers = tuple(peers) or static_peers()
    env["ROS_DOMAIN_ID"] = str(domain_id)
    env["ROS_AUTOMATIC_DISCOVERY_RANGE"] = "SUBNET" if network else "LOCALHOST"
    if peers:
        env["ROS_STATIC_PEERS"] = ";".join(peers)
    if (network or peers) and not env.get("FASTRTPS_DEFAULT_PROFILES_FILE"):
        env["FASTRTPS_DEFAULT_PROFILES_FILE"] = str(NETWORK_PROFILE)
    env["PYTHONUNBUFFERED"] = "1"
    env.setdefault("RCUTILS_CONSOLE_OUTPUT_FORMAT", "[{severity}] {message}")
    env.setdefault("RCUTILS_COLORIZED_OUTPUT", "0")
    return env


def static_peers() -> tuple[str, ...]:
    """The caller's ``ROS_STATIC_PEERS`` (semicolon-separated addresses), if any."""
    return tuple(p.strip() for p in os.environ.get("ROS_STATIC_PEERS", "").split(";") if p.strip())


def plan(scenario: Config, only: Sequence[str] | None, floor: bool = False) -> list[tuple[str, str]]:
    """(name, module) of the processes to start: the clock and the scenario's nodes, or ``only``;
    with ``floor`` every participant runs as its floor (:mod:`skijump.nodes.floor`)."""
    every = [(CLOCK_NAME, CLOCK_MODULE)] + [(n.name, FLOOR_MODULE if floor else NODE_KINDS[n.kind]) for n in scenario.nodes]
    if not only:
        return every
    names = [name for name, _ in every]
    unknown = [n for n in only if n not in names]
    if unknown:
        raise LaunchError(f"--only names unknown node(s) {', '.join(unknown)}; this scenario has {', '.join(names)}", 2)
    return [(name, mod) for name, mod in every if name in only]


class Launcher:
    def __init__(
        self,
        scenario_path: Path,
        scenario: Config,
        out: Path,
        domain_id: int,
        only: Sequence[str] | None = None,
        network: bool = False,
        stream: IO[str] | None = None,
        peers: Sequence[str] = (),
        key_file: Path | None = None,
        live: tuple[str, int] | None = None,
        floor: bool = False,
    ) -> None:
        self.scenario_path = scenario_path
        self.live = live  # (host, port) of the recorder's live view (./skijump run --foxglove)
        self.scenario = scenario
        self.out = out
        self.domain_id = domain_id
        self.network = network
        self.peers = tuple(peers) or static_peers()
        self.todo = plan(scenario, only, floor)
        self.whole = not only
        self.key_file = key_file
        self.stream = stream or sys.stdout
        self.procs: list[NodeProcess] = []
        self._lock = threading.Lock()
        self._signal: int | None = None

    # -- output -----------------------------------------------------------------------------------
    def say(self, text: str) -> None:
        with self._lock:
            self.stream.write(f"[launch] {text}\n")
            self.stream.flush()

    def _pump(self, name: str, pipe: IO[bytes], tail: list[str]) -> None:
        for raw in iter(pipe.readline, b""):
            line = raw.decode("utf-8", "replace").rstrip("\n")
            tail.append(line)
            del tail[:-20]
            with self._lock:
                self.stream.write(f"[{name}] {line}\n")
                self.stream.flush()
        pipe.close()

    # -- processes --------------------------------------------------------------------------------
    def _start(self, name: str, module: str, env: dict[str, str]) -> NodeProcess:
        if self.live is not None and module == NODE_KINDS["recorder"]:
            from skijump.record.live import LIVE_ENV

            env = {**env, LIVE_ENV: f"{self.live[0]}:{self.live[1]}"}
        cmd = [
            sys.executable, "-m", module,
            "--scenario", str(self.scenario_path), "--name", name, "--out", str(self.out),
            "--ros-args", "-r", f"__node:={name}",
        ]  # fmt: skip
        proc = subprocess.Popen(
            cmd, env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, stdin=subprocess.DEVNULL,
            start_new_session=True, preexec_fn=_die_with_parent,
        )  # fmt: skip
        tail: list[str] = []
        reader = threading.Thread(target=self._pump, args=(name, proc.stdout, tail), daemon=True)
        reader.start()
        return NodeProcess(name, module, proc, reader, tail)

    def _signal_all(self, sig: int, procs: Sequence[NodeProcess]) -> None:
        for p in procs:
            if p.returncode is None:
                try:
                    os.killpg(p.proc.pid, sig)
                except ProcessLookupError:
                    pass

    def _stop_all(self, first: int = signal.SIGINT) -> None:
        """Interrupt every live node, escalating to SIGTERM then SIGKILL after grace periods."""
        for sig in (first, signal.SIGTERM, signal.SIGKILL):
            live = [p for p in self.procs if p.returncode is None]
            if not live:
                break
            self._signal_all(sig, live)
            deadline = time.monotonic() + GRACE_S
            while time.monotonic() < deadline and any(p.returncode is None for p in live):
                time.sleep(0.02)
        for p in self.procs:
            p.proc.wait()
            p.reader.join(timeout=1.0)

    def _on_signal(self, signum: int, _frame: object) -> None:
        self._signal = signum

    @staticmethod
    def _describe_exit(code: int) -> str:
        if code < 0:
            return f"was killed by {signal.Signals(-code).name}"
        return f"exited with code {code}"

    def run(self) -> int:
        """Start the nodes, supervise them, return 0 on a complete run (raises LaunchError otherwise)."""
        self.out.mkdir(parents=True, exist_ok=True)
        env = node_env(self.domain_id, self.network, self.peers)
        key = self._run_key()
        if key is not None:
            env[KEY_ENV] = str(key)
        else:
            env.pop(KEY_ENV, None)
            self.say("no run key (a part of a run without --key FILE): messages are not authenticated")
        old = {s: signal.signal(s, self._on_signal) for s in (signal.SIGINT, signal.SIGTERM)}
        names = ", ".join(n for n, _ in self.todo)
        scope = "network (subnet)" if self.network else "local host"
        if self.peers:
            scope += " and static peers " + ", ".join(self.peers)
        profile = env.get("FASTRTPS_DEFAULT_PROFILES_FILE")
        warning = domain_warning(self.domain_id)
        if warning is not None:
            self.say("warning: " + warning)
        self.say(
            f"ROS_DOMAIN_ID={self.domain_id}, discovery on the {scope}"
            + (f", Fast DDS profile {profile}" if profile else "")
            + f"; starting {names}"
        )
        t_start = time.time()
        try:
            for name, module in self.todo:
                self.procs.append(self._start(name, module, env))
            try:
                return self._supervise()
            finally:
                self._recover_bags()
                self._clean_shm(t_start)
        finally:
            for s, h in old.items():
                signal.signal(s, h)

    def _clean_shm(self, since: float) -> None:
        """Every node has exited: remove the Fast DDS shared-memory files created since the run
        started that no live process uses any more (those of a killed node, stale port files)."""
        from skijump.tools.shm import clean_leftovers

        removed = clean_leftovers(since, wait_young=True)
        if removed:
            self.say(f"removed {len(removed)} Fast DDS shared-memory file(s) left by stopped nodes from /dev/shm")

    def _run_key(self) -> Path | None:
        """The run key file: ``--key FILE`` (checked), or a new one in the output directory when this
        launcher starts the whole run; None for a part of a run without ``--key``."""
        from skijump.nodes.auth import read_key, write_key

        if self.key_file is not None:
            read_key(self.key_file)  # a clear ConfigError now, not one per node
            return self.key_file.resolve()
        if not self.whole:
            return None
        path = self.out / "run.key"
        try:
            path.unlink(missing_ok=True)  # a previous attempt's (no bag was written with it)
            return write_key(path)
        except OSError as exc:
            path.unlink(missing_ok=True)
            raise LaunchError(f"cannot write the run key {path}: {exc.strerror or exc}") from None

    def _recover_bags(self) -> None:
        """A recorder that died without closing its bag (SIGKILL) left a truncated file: keep it as
        ``bag-unclosed`` and write every complete record of it as ``bag``, marked incomplete."""
        from skijump.record.bag import recover_bag

        kinds = {n.name: n.kind for n in self.scenario.nodes}
        for p in self.procs:
            if kinds.get(p.name) != "recorder" or p.returncode == 0:
                continue
            bag = self.out / "bag"
            if not bag.exists() or (bag / "metadata.yaml").exists():
                continue
            kept = self.out / "bag-unclosed"
            try:
                bag.rename(kept)
                _, n = recover_bag(kept, f"recorder {p.name} {self._describe_exit(p.returncode or 0)}; bag recovered", bag)
                self.say(f"recovered {n} message(s) of the bag the recorder {p.name} left open into {bag}, marked "
                         f"incomplete (the original is kept in {kept})")  # fmt: skip
            except (BagError, OSError) as exc:
                if kept.exists() and not bag.exists():
                    kept.rename(bag)  # left as it was, to be recovered later
                why = exc.strerror if isinstance(exc, OSError) and exc.strerror else str(exc).split(": ")[-1].split(";")[0]
                self.say(f"could not recover the bag of recorder {p.name} ({why}); it is left as it was in {bag}: "
                         f"recover it elsewhere with ./skijump bag recover {bag} --out DIR")  # fmt: skip

    def _supervise(self) -> int:
        clock = next((p for p in self.procs if p.name == CLOCK_NAME), None)
        t_done: float | None = None  # wall time the run was over (clock exited 0, or all exited 0)
        while True:
            if self._signal is not None:
                sig = self._signal
                self.say(f"{signal.Signals(sig).name} received: stopping all nodes")
                self._stop_all(signal.SIGINT)
                raise LaunchError(f"interrupted by {signal.Signals(sig).name}", 128 + sig)
            for p in self.procs:
                code = p.returncode
                if code is None or code == 0:
                    continue
                p.reader.join(timeout=1.0)
                others = [q for q in self.procs if q is not p]
                detail = f" (last words: {p.tail[-1].strip()})" if p.tail else ""
                self._stop_all(signal.SIGINT)
                if p is clock:
                    raise LaunchError(f"the run failed: clock {self._describe_exit(code)}{detail}")
                when = "after the clock ended the run" if t_done is not None else "before the run ended"
                raise LaunchError(
                    f"node {p.name} {self._describe_exit(code)} {when}{detail}; "
                    f"stopped {', '.join(q.name for q in others) or 'nothing else'}"
                )
            if clock is not None and clock.returncode == 0 and t_done is None:
                t_done = time.monotonic()
            if all(p.returncode == 0 for p in self.procs):
                for p in self.procs:
                    p.reader.join(timeout=1.0)
                self.say("all nodes finished")
                return 0
            if t_done is not None and time.monotonic() - t_done > END_GRACE_S:
                late = [p.name for p in self.procs if p.returncode is None]
                self._stop_all(signal.SIGINT)
                raise LaunchError(f"node(s) {', '.join(late)} did not exit within {END_GRACE_S:g} s of the end of the run")
            time.sleep(0.02)


def _die_with_parent() -> None:
    """In the child before exec: SIGTERM when the launcher dies (Linux; elsewhere a no-op)."""
    try:
        import ctypes

        libc = ctypes.CDLL(None, use_errno=True)
        libc.prctl(PR_SET_PDEATHSIG, signal.SIGTERM, 0, 0, 0)
    except (OSError, AttributeError):
        pass


def main(argv: Sequence[str] | None = None) -> int:
    """``python -m skijump.tools.launcher SCENARIO --out DIR [--domain-id N] [--only A,B]
    [--network] [--peers ADDR;ADDR] [--floor]``: the launcher alone (``./skijump run`` without its analysis
    step), e.g. for the hosts of a multi-host run (docs/multihost.md) and for tests."""
    import argparse

    from skijump.sim.scenario import load_scenario

    p = argparse.ArgumentParser(prog="python -m skijump.tools.launcher", description=main.__doc__)
    p.add_argument("scenario", type=Path)
    p.add_argument("--out", type=Path, required=True)
    p.add_argument("--domain-id", type=int, default=int(os.environ.get("ROS_DOMAIN_ID", "0") or 0))
    p.add_argument("--only", default=None, help="comma-separated subset of nodes to start here")
    p.add_argument("--network", action="store_true", help="discovery on the subnet (multicast)")
    p.add_argument("--peers", default="", help="semicolon-separated static peers (ROS_STATIC_PEERS)")
    p.add_argument("--key", type=Path, default=None, help="run key file shared by every host (mode 0600)")
    p.add_argument("--floor", action="store_true", help="run the exchange graph without model compute (no bag)")
    args = p.parse_args(argv)
    try:
        if not 0 <= args.domain_id <= 232:
            raise LaunchError(f"--domain-id {args.domain_id} is out of range; ROS_DOMAIN_ID must be in [0, 232]", 2)
        scenario = load_scenario(args.scenario)
        only = [n for n in args.only.split(",") if n] if args.only else None
        peers = [x for x in args.peers.split(";") if x.strip()]
        launcher = Launcher(args.scenario.resolve(), scenario, args.out.resolve(), args.domain_id, only, args.network, peers=peers,
                            key_file=args.key, floor=args.floor)  # fmt: skip
        return launcher.run()
    except LaunchError as exc:
        print(f"launch: error: {exc}", file=sys.stderr)
        return exc.code
    except SkijumpError as exc:
        print(f"launch: error: {exc}", file=sys.stderr)
        return 2 if isinstance(exc, ConfigError) else 1
    except OSError as exc:  # a full disk or another I/O fault of the launcher's own files
        print(f"launch: error: {exc.filename + ': ' if exc.filename else ''}{exc.strerror or exc}", file=sys.stderr)
        return 1


if __name__ == "__main__":
    sys.exit(main())
