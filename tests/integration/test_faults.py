"""Faults: a node SIGKILLed or frozen mid-run, damaged bags, leftovers of a crashed run, a full disk.

Each run is the default scenario with its six nodes (paper_sea_state_4, end time 20 s, so that the
kill always lands mid-run) started by the launcher alone (``python -m skijump.tools.launcher``,
``./skijump run`` without its analysis step).
"""

from __future__ import annotations

import os
import re
import shutil
import signal
import subprocess
import sys
import threading
import time
from pathlib import Path

import pytest
import yaml
from netns import bag_messages, launcher_cmd, paper_doc
from rosrun import env_for, probe_log, probe_scenario, write_scenario

from skijump.errors import BagError
from skijump.record.bag import open_bag, recover_bag
from skijump.sim.scenario import validate_scenario
from skijump.tools.inprocess import run_in_process

TIMEOUT_S = 10.0  # the scenario's clock.timeout_s
KINDS = ("clock", "carrier", "airwake", "aircraft", "pilot", "lso", "recorder")


@pytest.fixture(scope="module")
def reference(tmp_path_factory: pytest.TempPathFactory) -> list[tuple[str, int, bytes]]:
    """The in-process bag of the scenario cut at 2 s (equal to a distributed run's, message for
    message: tests/integration/test_distributed.py). Steps before the last two do not depend on
    the end time, so it is the expected prefix of any run of the scenario."""
    doc = paper_doc(2.0)
    path = tmp_path_factory.mktemp("ref") / "bag"
    run_in_process(validate_scenario(yaml.safe_load(yaml.safe_dump(doc))), path)
    return bag_messages(path)


class Run:
    """The launcher in a subprocess, its output collected by a thread."""

    def __init__(self, scenario: Path, out: Path, domain_id: int) -> None:
        self.out = out
        self.proc = subprocess.Popen(launcher_cmd(scenario, out, domain_id), env=env_for(domain_id), text=True,
                                     stdout=subprocess.PIPE, stderr=subprocess.PIPE, start_new_session=True)
        self.lines: list[str] = []
        self.err = ""
        self._t = threading.Thread(target=self._pump, daemon=True)
        self._t.start()

    def _pump(self) -> None:
        assert self.proc.stdout is not None
        for line in self.proc.stdout:
            self.lines.append(line)

    def wait_for_step(self, step: int, limit_s: float = 120.0) -> None:
        deadline = time.monotonic() + limit_s
        while time.monotonic() < deadline:
            steps = [int(m.group(1)) for line in self.lines for m in [re.search(r"progress: .* step (\d+)/", line)] if m]
            if steps and max(steps) >= step:
                return
            assert self.proc.poll() is None, "".join(self.lines)[-3000:]
            time.sleep(0.05)
        raise AssertionError(f"the run did not reach step {step}:\n" + "".join(self.lines)[-3000:])

    def pid_of(self, name: str) -> int:
        res = subprocess.run(["pgrep", "-f", "--", f"--name {name} --out {self.out}"], capture_output=True, text=True)
        return int(res.stdout.split()[0])

    def finish(self, timeout: float) -> int:
        try:
            self.proc.wait(timeout=timeout)
        finally:
            self.kill()
        self._t.join(timeout=5)  # the reader thread has every stdout line once the pipe closes
        assert self.proc.stderr is not None
        self.err = self.proc.stderr.read()
        return self.proc.returncode

    def kill(self) -> None:
        if self.proc.poll() is None:
            os.killpg(self.proc.pid, signal.SIGKILL)
            self.proc.wait()

    @property
    def text(self) -> str:
        return "".join(self.lines) + self.err


def alive(out: Path) -> list[str]:
    """Pids of the node processes (not the launcher) writing to ``out``."""
    res = subprocess.run(["pgrep", "-f", "--", f"--name [^ ]+ --out {out}"], capture_output=True, text=True)
    return res.stdout.split()


def shm_files_of(pid: int, since: float) -> set[str]:
    """The Fast DDS shared-memory files a process has mapped or open (segments, ports, locks) that
    were created since ``since`` (older ones, e.g. ports shared with other runs, are not the run's)."""
    maps = Path(f"/proc/{pid}/maps").read_text().split()
    links = [os.readlink(p) for p in Path(f"/proc/{pid}/fd").iterdir() if p.is_symlink()]
    return {f for f in maps + links if f.startswith("/dev/shm/fastrtps_") and os.stat(f).st_ctime >= since}


def steps_of(msgs: list[tuple[str, int, bytes]]) -> list[int]:
    return [t // 10_000_000 for topic, t, _ in msgs if topic == "/clock"]


def assert_prefix_of_reference(got: list[tuple[str, int, bytes]], reference: list[tuple[str, int, bytes]]) -> int:
    """The bag holds whole steps 0..K in order, equal to the reference's; returns K."""
    steps = steps_of(got)
    assert steps == list(range(len(steps))), steps[-5:]
    ref_steps = steps_of(reference)
    cut = min(steps[-1], ref_steps[-1] - 2) * 10_000_000  # steps below the last one held (and the reference's end)
    assert [m for m in got if m[1] < cut] == [m for m in reference if m[1] < cut]
    return steps[-1]


@pytest.mark.parametrize("kind", KINDS)
def test_sigkill_of_a_node_ends_the_run_naming_it_and_leaves_a_readable_incomplete_bag(
    kind: str, tmp_path: Path, domain_id: int, reference: list
) -> None:
    scenario = write_scenario(tmp_path / "s.yaml", paper_doc(20.0, timeout_s=TIMEOUT_S, progress_period_s=0.1))
    t_start = time.time()
    run = Run(scenario, tmp_path / "out", domain_id)
    try:
        run.wait_for_step(30)
        pid = run.pid_of(kind)
        shm = shm_files_of(pid, since=t_start)
        t_kill = time.monotonic()
        os.kill(pid, signal.SIGKILL)
        code = run.finish(timeout=60)
        elapsed = time.monotonic() - t_kill
    finally:
        run.kill()
    assert code == 1, run.text[-3000:]
    # the launcher removed what the killed node made, but for a file another live process (another
    # run on the machine: Fast DDS port files are shared) uses
    from skijump.tools.shm import in_use

    assert shm and sorted(f for f in shm if os.path.exists(f) and Path(f).name not in in_use()) == []
    who = "clock" if kind == "clock" else f"node {kind}"
    assert f"{who} was killed by SIGKILL" in run.err, run.err
    assert "Traceback" not in run.text
    # the launcher sees the death at once (it polls every 20 ms) and stops the others with SIGINT
    assert elapsed < TIMEOUT_S, elapsed
    assert alive(tmp_path / "out") == []  # nothing left running

    bag = open_bag(tmp_path / "out" / "bag")
    assert not bag.complete
    if kind == "recorder":  # it could not close its bag: the launcher recovered it
        assert "recorder recorder was killed by SIGKILL; bag recovered" in bag.end_reason
        assert "recovered" in run.text
    else:  # the recorder closed it on the launcher's SIGINT, or on the clock's report of it, whichever came first
        assert bag.end_reason in ("interrupted by SIGINT", "failed: the clock reports a failed run: interrupted by SIGINT"), bag.end_reason
    last = assert_prefix_of_reference(bag_messages(bag.path), reference)
    # the recorder writes step k before acknowledging it; a SIGKILLed one keeps its flushed chunks
    # (every 10 steps): at least steps up to 20 were on the file when step 30 was ticked
    assert last >= (20 if kind == "recorder" else 28), last


def test_an_unclosed_or_damaged_bag_gives_a_clear_bag_error_in_replay_and_analysis(tmp_path: Path, domain_id: int) -> None:
    from skijump.tools.analysis import load_run
    from skijump.tools.replay import replay

    doc = paper_doc(2.0)
    good = tmp_path / "good"
    run_in_process(validate_scenario(yaml.safe_load(yaml.safe_dump(doc))), good)

    # a recorder killed before it closed its bag: no metadata.yaml, an MCAP without its summary
    unclosed = tmp_path / "unclosed"
    unclosed.mkdir()
    shutil.copy(good / "scenario.yaml", unclosed)
    data = next(good.glob("*.mcap")).read_bytes()
    (unclosed / "unclosed.mcap").write_bytes(data[: len(data) * 3 // 4])
    for reader in (open_bag, load_run, lambda p: replay(p, rate=None, wait_s=0, delay_s=0, domain_id=domain_id)):
        with pytest.raises(BagError, match="was never closed .* recover what it holds with"):
            reader(unclosed)
    # the uncut bag is a single 1 MiB-or-less chunk (written in-process, without the recorder's
    # periodic flushes): three quarters of it hold no complete chunk, nothing can be recovered
    with pytest.raises(BagError, match="holds no readable MCAP records"):
        recover_bag(unclosed, "test")

    # damaged after closing: truncated, garbled, emptied
    for how in ("truncated", "garbled", "empty"):
        bad = tmp_path / how
        shutil.copytree(good, bad)
        f = next(bad.glob("*.mcap"))
        raw = bytearray(f.read_bytes())
        if how == "truncated":
            raw = raw[: len(raw) // 2]
        elif how == "garbled":
            raw[len(raw) // 3 : len(raw) // 3 + 4096] = b"\xa5" * 4096
        else:
            raw = bytearray()
        f.write_bytes(bytes(raw))
        for reader in (load_run, lambda p: replay(p, rate=None, wait_s=0, delay_s=0, domain_id=domain_id)):
            with pytest.raises(BagError, match=re.escape(str(bad))):
                reader(bad)
    with pytest.raises(BagError, match="no bag at"):
        load_run(tmp_path / "nothing")


def test_a_killed_launcher_takes_its_nodes_with_it(tmp_path: Path, domain_id: int) -> None:
    """SIGKILL of the launcher (no chance to clean up): its nodes get SIGTERM from the kernel
    (parent-death signal) and exit, so none lingers into the next run on the domain."""
    scenario = write_scenario(tmp_path / "s.yaml", probe_scenario(2, end_time_s=600.0, progress_period_s=0.1))
    run = Run(scenario, tmp_path / "out", domain_id)
    try:
        run.wait_for_step(50)
        assert len(alive(tmp_path / "out")) == 3  # clock and two probes
        os.killpg(run.proc.pid, signal.SIGKILL)  # the launcher's own group: its nodes have their own sessions
        run.proc.wait()
        deadline = time.monotonic() + 10  # SIGTERM ends a node within its 0.1 s spin period
        while alive(tmp_path / "out") and time.monotonic() < deadline:
            time.sleep(0.1)
        assert alive(tmp_path / "out") == []
        log = probe_log(tmp_path / "out", "probe_1")
        assert log and not log[-1]["final"]  # it really was mid-run
    finally:
        run.kill()
        for pid in alive(tmp_path / "out"):
            os.kill(int(pid), signal.SIGKILL)


def test_a_new_run_after_a_crash_is_not_affected_by_its_leftovers(tmp_path: Path, domain_id: int, reference: list) -> None:
    """Every process of a run SIGKILLed at once (as in a machine-level crash): Fast DDS's
    shared-memory segments and locks stay in /dev/shm; a new run on the same domain must still
    give exactly the expected bag."""
    scenario = write_scenario(tmp_path / "long.yaml", paper_doc(20.0, timeout_s=TIMEOUT_S, progress_period_s=0.1))
    shm_before = set(os.listdir("/dev/shm"))
    run = Run(scenario, tmp_path / "crashed", domain_id)
    try:
        run.wait_for_step(20)
        # all at once: every process is frozen first, so that none sees another die (the launcher
        # would recover the SIGKILLed recorder's bag, a node would close its bag on the SIGTERM
        # the launcher's death sends), then killed
        nodes = alive(tmp_path / "crashed")
        os.killpg(run.proc.pid, signal.SIGSTOP)  # the launcher's own group: its nodes have their own sessions
        for sig in (signal.SIGSTOP, signal.SIGKILL):
            for pid in nodes:
                os.kill(int(pid), sig)
        os.killpg(run.proc.pid, signal.SIGKILL)
        run.proc.wait()
    finally:
        run.kill()
    leftovers = sorted(set(os.listdir("/dev/shm")) - shm_before)
    assert any("fastrtps" in f for f in leftovers), leftovers  # the crash did leave segments behind
    deadline = time.monotonic() + 5.0  # a SIGKILLed process takes a moment to go (its memory is torn down)
    while alive(tmp_path / "crashed") and time.monotonic() < deadline:
        time.sleep(0.05)
    assert alive(tmp_path / "crashed") == []
    with pytest.raises(BagError, match="never closed"):
        open_bag(tmp_path / "crashed" / "bag")

    short = write_scenario(tmp_path / "short.yaml", paper_doc(2.0, timeout_s=TIMEOUT_S))
    res = subprocess.run(launcher_cmd(short, tmp_path / "again", domain_id), env=env_for(domain_id),
                         capture_output=True, text=True, timeout=150)
    assert res.returncode == 0, res.stdout[-3000:] + res.stderr
    bag = open_bag(tmp_path / "again" / "bag")
    assert bag.complete and bag_messages(bag.path) == reference
    print(f"\n{len(leftovers)} stale /dev/shm entries after the crash; the next run was exact")


def test_a_run_that_failed_closes_its_bag_incomplete_with_the_failure(tmp_path: Path, domain_id: int, reference: list) -> None:
    """A node frozen (SIGSTOP) past the clock's timeout: the clock fails the run naming it, and the
    recorder closes the bag as failed (never "complete (done)"), the failure in its metadata."""
    scenario = write_scenario(tmp_path / "s.yaml", paper_doc(20.0, timeout_s=2.0, progress_period_s=0.1))
    run = Run(scenario, tmp_path / "out", domain_id)
    try:
        run.wait_for_step(30)
        frozen = run.pid_of("lso")
        os.kill(frozen, signal.SIGSTOP)
        deadline = time.monotonic() + 60
        while "did not acknowledge" not in "".join(run.lines) and time.monotonic() < deadline:
            time.sleep(0.05)
        os.kill(frozen, signal.SIGCONT)  # so that it can be stopped like the others
        code = run.finish(timeout=60)
    finally:
        run.kill()
    assert code == 1, run.text[-3000:]
    assert "Traceback" not in run.text
    bag = open_bag(tmp_path / "out" / "bag")
    failure = bag.extra.get("skijump.failure", "")
    assert not bag.complete, bag.end_reason
    assert re.fullmatch(r"the clock reports a failed run: participant\(s\) [a-z, ]*\blso\b[a-z, ]* did not acknowledge step \d+ "
                        r"\(t = [0-9.]+ s\) within 2 s", failure), failure  # fmt: skip
    assert bag.end_reason == f"failed: {failure}"
    assert assert_prefix_of_reference(bag_messages(bag.path), reference) >= 29


@pytest.fixture
def small_disk(tmp_path: Path, request: pytest.FixtureRequest):
    """A small tmpfs: 1 MiB (the paper scenario's bag grows ~0.4 MB per simulated second), or the
    size the test names with ``@pytest.mark.parametrize("small_disk", [...], indirect=True)``."""
    size = getattr(request, "param", "1m")
    mnt = tmp_path / "small"
    mnt.mkdir()
    res = subprocess.run(["mount", "-t", "tmpfs", "-o", f"size={size}", "tmpfs", str(mnt)], capture_output=True, text=True)
    if res.returncode != 0:
        pytest.skip(f"cannot mount a tmpfs to fill (needs root and mount(8)): {res.stderr.strip()}")
    try:
        yield mnt
    finally:
        subprocess.run(["umount", "-l", str(mnt)], check=False)


def test_a_full_disk_ends_the_run_in_one_line_and_leaves_a_recoverable_bag(
    small_disk: Path, tmp_path: Path, domain_id: int, reference: list
) -> None:
    scenario = write_scenario(tmp_path / "s.yaml", paper_doc(20.0, timeout_s=TIMEOUT_S))
    out = small_disk / "out"
    res = subprocess.run(launcher_cmd(scenario, out, domain_id), env=env_for(domain_id), capture_output=True, text=True,
                         timeout=180)  # fmt: skip
    text = res.stdout + res.stderr
    assert res.returncode == 1, text[-3000:]
    assert "Traceback" not in text and "Exception ignored" not in text, text[-3000:]
    err = res.stderr.strip().splitlines()
    assert len(err) == 1 and err[0].startswith("launch: error: node recorder exited with code 1"), res.stderr
    assert "No space left on device" in err[0] and len(err[0]) < 500, err
    assert "could not recover the bag of recorder recorder (No space left on device); it is left as it was" in res.stdout
    with pytest.raises(BagError, match="was never closed"):
        open_bag(out / "bag")  # in place, as the recorder left it
    dest, n = recover_bag(out / "bag", "disk full", tmp_path / "recovered")  # somewhere with room
    assert n > 0 and assert_prefix_of_reference(bag_messages(dest), reference) >= 100  # 1 MiB holds > 1 s


@pytest.mark.parametrize("small_disk", ["1100k"], indirect=True)  # the 2 s bag takes 852 KiB, its figures 548 KiB
def test_a_disk_too_small_for_the_figures_gives_one_line_and_no_traceback(small_disk: Path, tmp_path: Path) -> None:
    scenario = write_scenario(tmp_path / "s.yaml", paper_doc(2.0))  # room for the bag, not for 9 figures
    out = small_disk / "run"
    res = subprocess.run([sys.executable, "-m", "skijump.cli", "run", str(scenario), "--in-process", "--out", str(out)],
                         capture_output=True, text=True, timeout=180)  # fmt: skip
    assert res.returncode == 1, res.stdout[-2000:] + res.stderr
    assert "Traceback" not in res.stderr and res.stderr.count("\n") == 1, res.stderr
    assert res.stderr.startswith("skijump: error: ") and "No space left on device" in res.stderr, res.stderr
    assert open_bag(out / "bag").complete  # what was written before the fault is intact
