"""Scenario files: every file in scenarios/ is valid; bad documents are refused by field name."""

from __future__ import annotations

from pathlib import Path

import pytest
import yaml

from skijump.errors import ConfigError
from skijump.sim.scenario import load_scenario, scenario_text, validate_scenario

SCENARIOS = sorted((Path(__file__).parents[2] / "scenarios").glob("*.yaml"))
MINIMAL = {"name": "t", "nodes": [{"name": "p", "kind": "probe"}]}


@pytest.mark.parametrize("path", SCENARIOS, ids=[p.stem for p in SCENARIOS])
def test_shipped_scenarios_are_valid_and_round_trip(path: Path) -> None:
    cfg = load_scenario(path)
    again = validate_scenario(yaml.safe_load(scenario_text(cfg)))
    assert again.to_dict() == cfg.to_dict()  # the stored scenario reproduces the run's settings


def test_minimal_scenario_gets_defaults() -> None:
    cfg = validate_scenario(MINIMAL)
    assert cfg.sim.dt_s == 0.01 and cfg.clock.mode == "asap" and cfg.seed == 1


@pytest.mark.parametrize(
    ("patch", "message"),
    [
        ({"nodes": [{"name": "p", "kind": "probe"}, {"name": "p", "kind": "probe"}]}, r"nodes: node name\(s\) p used more than once"),
        ({"nodes": [{"name": "clock", "kind": "probe"}]}, r"nodes: 'clock' is reserved"),
        ({"nodes": [{"name": "9p", "kind": "probe"}]}, r"nodes\[0\]\.name: '9p' is not a valid node name"),
        ({"nodes": [{"name": "p", "kind": "robot"}]}, r"nodes\[0\]\.kind: 'robot' is not allowed"),
        ({"sim": {"dt_s": 0.01, "end_time_s": 0.001}}, r"sim\.end_time_s: 0\.001 is shorter than one step"),
        ({"clock": {"mode": "turbo"}}, r"clock\.mode: 'turbo' is not allowed; expected one of 'asap', 'paced'"),
        ({"seed": -1}, r"seed: -1 is out of range"),
        ({"clock": {"realtime_priority": 50}}, r"clock\.realtime_priority: 50 is out of range; allowed integer in \[0, 49\]"),
        ({"clock": {"realtime_priority": 1.5}}, r"clock\.realtime_priority: 1\.5 is not a whole number"),
        ({"extra": 1}, r"extra: unknown key"),
    ],
)
def test_bad_scenarios_are_refused_by_field(patch: dict, message: str) -> None:
    with pytest.raises(ConfigError, match=message):
        validate_scenario({**MINIMAL, **patch})


def test_unreadable_and_malformed_files(tmp_path: Path) -> None:
    with pytest.raises(ConfigError, match="cannot read scenario"):
        load_scenario(tmp_path / "missing.yaml")
    bad = tmp_path / "bad.yaml"
    bad.write_text("name: [unclosed\n")
    with pytest.raises(ConfigError, match=r"is not valid YAML at line \d+"):
        load_scenario(bad)
    bad.write_text("- just a list\n")
    with pytest.raises(ConfigError, match="must be a YAML mapping"):
        load_scenario(bad)


# -- base scenarios ------------------------------------------------------------------------------------


def test_a_variant_is_its_base_with_only_its_differences(tmp_path):
    base = Path(__file__).resolve().parents[2] / "scenarios" / "paper_sea_state_4.yaml"
    (tmp_path / "v.yaml").write_text(f"base: {base}\nname: v\naircraft: {{mass_kg: 30000}}\nlso: {{policy: bow_up}}\n")
    a, b = load_scenario(base).to_dict(), load_scenario(tmp_path / "v.yaml").to_dict()
    assert (b["name"], b["aircraft"]["mass_kg"], b["lso"]["policy"]) == ("v", 30000.0, "bow_up")
    # everything else is the base's, nested sections merged key by key (the base's thrust_scale stays)
    assert b["aircraft"]["engine"] == a["aircraft"]["engine"] and b["aircraft"]["position"] == a["aircraft"]["position"]
    for key in a:
        if key not in ("name", "aircraft", "lso"):
            assert b[key] == a[key], key


def test_base_cycles_and_bad_names_are_refused(tmp_path):
    (tmp_path / "a.yaml").write_text("base: b.yaml\nname: a\n")
    (tmp_path / "b.yaml").write_text("base: a.yaml\nname: b\n")
    with pytest.raises(ConfigError, match="cycle"):
        load_scenario(tmp_path / "a.yaml")
    (tmp_path / "c.yaml").write_text("base: 3\nname: c\n")
    with pytest.raises(ConfigError, match="base"):
        load_scenario(tmp_path / "c.yaml")
