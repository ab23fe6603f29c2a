"""The package layers: a module imports only from its own layer or those below it, so the bag and
topic code serves both nodes and tools, and the models never depend on ROS.

Layers, lowest first (a top-level module of skijump is the layer of its name):
    base      errors, units, yamlsafe, params, compiled
    models    the physics (no ROS)
    record    topic names, the step table, the bag (no rclpy)
    sim       steppers, schedule, in-process runner (no ROS)
    nodes     the ROS 2 nodes (rclpy)
    tools     launcher, analysis, replay, benchmarks, sweep
    consoles  the human consoles
    cli       the command line
"""

from __future__ import annotations

import ast
from pathlib import Path

SRC = Path(__file__).resolve().parents[2] / "src" / "skijump"
LAYERS = (("errors", "units", "yamlsafe", "params", "compiled"), ("models",), ("record",), ("sim",), ("nodes",), ("tools",),
          ("consoles",), ("cli",))
RANK = {name: i for i, names in enumerate(LAYERS) for name in names}
ROS = ("rclpy", "rosgraph_msgs", "skijump_interfaces", "builtin_interfaces", "geometry_msgs", "std_msgs")


def _layer(path: Path) -> str:
    part = path.relative_to(SRC).parts[0]
    return part.removesuffix(".py")


def _imports(path: Path) -> list[str]:
    """Every module ``path`` imports (at any depth: lazy imports inside functions count too)."""
    names: list[str] = []
    for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
        if isinstance(node, ast.Import):
            names += [a.name for a in node.names]
        elif isinstance(node, ast.ImportFrom) and node.module and node.level == 0:
            names.append(node.module)
    return names


def _modules() -> list[Path]:
    return [p for p in sorted(SRC.rglob("*.py")) if p.name != "__init__.py" or p.parent != SRC]


def test_every_module_has_a_layer() -> None:
    assert {_layer(p) for p in _modules()} <= set(RANK)


def test_no_module_imports_from_a_layer_above_its_own() -> None:
    upward = []
    for path in _modules():
        own = RANK[_layer(path)]
        for name in _imports(path):
            parts = name.split(".")
            if parts[0] == "skijump" and len(parts) > 1 and RANK.get(parts[1], -1) > own:
                upward.append(f"{path.relative_to(SRC)} imports {name}")
    assert not upward, upward


def test_models_record_and_sim_need_no_ros() -> None:
    ros = [f"{p.relative_to(SRC)} imports {n}" for p in _modules() if RANK[_layer(p)] <= RANK["sim"]
           for n in _imports(p) if n.split(".")[0] in ROS]
    assert not ros, ros


def test_the_check_sees_an_upward_import(tmp_path: Path) -> None:
    # the scan finds a lazy import inside a function (the kind that hid before)
    f = tmp_path / "m.py"
    f.write_text("def f():\n    from skijump.cli import main\n", encoding="utf-8")
    assert "skijump.cli" in _imports(f)
