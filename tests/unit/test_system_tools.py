"""setup/system-tools.sh (run by `make test` and so by .ci/run): names the system tools that are
missing and, when it may not install them, says the tests needing them will be skipped."""

from __future__ import annotations

import shutil
import subprocess
from pathlib import Path

SCRIPT = Path(__file__).resolve().parents[2] / "setup" / "system-tools.sh"
BASH = shutil.which("bash") or "/bin/bash"


def run(*args: str, path: str) -> subprocess.CompletedProcess[str]:
    return subprocess.run([BASH, str(SCRIPT), *args], env={"PATH": path}, capture_output=True, text=True, timeout=30)


def test_check_names_the_missing_packages_and_installs_nothing(tmp_path: Path) -> None:
    # an empty PATH: tmux is missing (ip and nft are also looked for in /usr/sbin and /sbin)
    res = run("--check", path=str(tmp_path))
    assert res.returncode == 0, res.stderr
    assert "missing system tools: tmux" in res.stderr and "will be skipped" in res.stderr
    assert "installing" not in res.stdout


def test_nothing_to_do_when_every_tool_is_there(tmp_path: Path) -> None:
    for tool in ("tmux", "ip", "nft"):
        fake = tmp_path / tool
        fake.write_text("#!/bin/sh\n")
        fake.chmod(0o755)
    res = run("--check", path=str(tmp_path))
    assert res.returncode == 0 and res.stdout == "" and res.stderr == ""


def test_an_unknown_option_is_refused_by_name(tmp_path: Path) -> None:
    res = run("--bogus", path=str(tmp_path))
    assert res.returncode == 2 and "unknown option --bogus (allowed: --check)" in res.stderr
