"""Command-line values outside their range are refused by the option's name and the allowed range,
in one line with exit code 2 (argparse's usage error), before anything runs."""

from __future__ import annotations

from pathlib import Path

import pytest

from skijump import cli

ROOT = Path(__file__).resolve().parents[2]


@pytest.mark.parametrize(
    ("argv", "message"),
    [
        (["bench", "run", "--pairs", "0"], "argument --pairs: 0 is out of range; it must be in [1, 20]"),
        (["bench", "run", "--pairs", "21"], "argument --pairs: 21 is out of range; it must be in [1, 20]"),
        (["bench", "run", "--pairs", "two"], "argument --pairs: 'two' is not an integer"),
        (["bench", "run", "--domain-id", "233"], "argument --domain-id: 233 is out of range; ROS_DOMAIN_ID must be in [0, 232]"),
        (["console", "pilot", "--key-repeat-gap", "0.01"], "argument --key-repeat-gap: 0.01 is out of range (0.02, 1.0]"),
        (["console", "pilot", "--key-repeat-gap", "soon"], "argument --key-repeat-gap: 'soon' is not a number"),
    ],
)
def test_an_out_of_range_option_is_refused_by_name(argv, message, capsys):
    with pytest.raises(SystemExit) as exit_info:
        cli.main(argv)
    assert exit_info.value.code == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert err[-1].endswith(f"error: {message}"), err


def test_the_in_process_run_never_loads_ros(tmp_path: Path) -> None:
    # `./skijump run --in-process` needs no ROS graph: rclpy and its C extension (~0.1 s of its
    # start-up, issue 10's <= 5 s target) stay unloaded through the run, the bag and the figures
    import subprocess
    import sys

    code = ("import sys\nfrom skijump import cli\ncode = cli.main(['run', 'scenarios/calm.yaml', '--in-process', "
            f"'--set', 'sim.end_time_s=1.0', '--out', {str(tmp_path / 'run')!r}])\n"
            "print('LOADED', code, *sorted(m for m in sys.modules if m.split('.')[0] in ('rclpy', 'rosgraph_msgs')))")
    res = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=300, cwd=ROOT)
    assert res.returncode == 0, res.stderr
    assert res.stdout.strip().splitlines()[-1] in ("LOADED 0", f"LOADED {cli.NO_TAKEOFF_EXIT}"), res.stdout
    assert (tmp_path / "run" / "bag").is_dir() and any((tmp_path / "run" / "figures").iterdir())


def test_the_top_level_help_lists_every_command_without_loading_the_models() -> None:
    # a fresh interpreter: what `./skijump --help` imports (numpy, numba and rosbags take ~0.6 s to
    # load: the help must stay under a second, issue 10's start-up target)
    import subprocess
    import sys

    code = ("import sys\nfrom skijump import cli\ntry:\n    cli.main(['--help'])\nexcept SystemExit as e:\n    code = e.code\n"
            "print('LOADED', code, *sorted({m.split('.')[0] for m in sys.modules} & {'numpy', 'numba', 'rosbags', 'rclpy'}))")
    res = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=60)
    assert res.returncode == 0, res.stderr
    *help_text, loaded = res.stdout.strip().splitlines()
    assert loaded == "LOADED 0"  # exit code 0, none of the heavy packages
    listed = "\n".join(help_text)
    for name in [n for n, *_ in cli.TOOL_COMMANDS] + ["run", "bag", "key", "env-plot", "check", "clock", "bench"]:
        assert f"    {name} " in listed or f"    {name}\n" in listed, name


def test_a_domain_id_whose_ports_reach_the_ephemeral_range_is_warned_of() -> None:
    # RTPS ports of domain d (PB 7400, DG 250, PG 2): discovery multicast 7400 + 250 d, unicast
    # 7400 + 250 d + 10 + 2 p and + 11 + 2 p for participant p; Linux hands out ports from 32768 up
    # (ip_local_port_range's default) to sockets bound to port 0. A domain is safe when its ports
    # for 50 participants (a run, its consoles and tools) stay below that; the launcher warns of the others.
    from skijump.tools.launcher import domain_warning

    for d in range(233):
        highest = 7400 + 250 * d + 11 + 2 * 49
        warning = domain_warning(d)
        assert (warning is None) == (highest < 32768), d
        if warning is not None:
            assert f"ROS_DOMAIN_ID {d} is above 101" in warning and "[0, 101]" in warning
