"""The code base passes the project's lint rules (pyproject.toml [tool.ruff]): unused names,
import order, likely bugs (bugbear), modernisations; and the type checker over src/ ([tool.mypy])."""

from __future__ import annotations

import shutil
import subprocess
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]


def test_ruff_check_is_clean() -> None:
    ruff = shutil.which("ruff")  # installed by setup/bootstrap.sh (setup/requirements.lock)
    assert ruff is not None, "ruff is missing: run setup/bootstrap.sh"
    res = subprocess.run([ruff, "check", "--no-cache", "src", "tests"], cwd=ROOT, capture_output=True, text=True)
    assert res.returncode == 0, res.stdout + res.stderr


def test_mypy_is_clean() -> None:
    mypy = shutil.which("mypy")  # installed by setup/bootstrap.sh (setup/requirements.lock)
    assert mypy is not None, "mypy is missing: run setup/bootstrap.sh"
    res = subprocess.run([mypy, "--no-incremental"], cwd=ROOT, capture_output=True, text=True)
    assert res.returncode == 0, res.stdout + res.stderr
