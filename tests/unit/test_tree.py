"""The tree is self-contained: every document a file cites exists in the repository, the colcon
workspace's source link is part of the tree, and no file points outside the repository."""

from __future__ import annotations

import re
import subprocess
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
OUTSIDE = "/" + "work/shared/"  # the machine-local reference folder (split, so this file does not cite it)
CITED = re.compile(r"\bdocs/[A-Za-z0-9_.-]+\.md\b")


def tracked() -> list[str]:
    return subprocess.run(["git", "ls-files"], cwd=ROOT, capture_output=True, text=True, check=True).stdout.split()


def test_every_cited_document_is_in_the_repository() -> None:
    cited: dict[str, set[str]] = {}
    for name in tracked():
        path = ROOT / name
        if path.is_symlink() or not path.is_file() or path.suffix not in {".py", ".md", ".yaml", ".sh", ".txt", ""}:
            continue
        for doc in CITED.findall(path.read_text(encoding="utf-8", errors="replace")):
            cited.setdefault(doc, set()).add(name)
    assert "docs/physics-datasheet.md" in cited  # the data files cite it: the scan sees them
    missing = {doc: sorted(by) for doc, by in cited.items() if not (ROOT / doc).is_file()}
    assert not missing, missing


def test_no_file_cites_a_path_outside_the_repository() -> None:
    outside = [n for n in tracked() if (ROOT / n).is_file() and not (ROOT / n).is_symlink()
               and OUTSIDE in (ROOT / n).read_text(encoding="utf-8", errors="replace")]
    assert not outside, outside


def test_the_colcon_workspace_links_the_interface_package() -> None:
    link = ROOT / "ros2_ws" / "src" / "skijump_interfaces"
    assert "ros2_ws/src/skijump_interfaces" in tracked()
    assert link.is_symlink() and link.resolve() == (ROOT / "msgs" / "skijump_interfaces").resolve()
