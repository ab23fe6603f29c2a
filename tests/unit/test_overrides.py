"""``--set KEY=VALUE``: overrides applied to the scenario document before validation, refused by the
dotted key exactly as the same value in the file would be, provenance marked."""

from __future__ import annotations

from pathlib import Path

import pytest

from skijump import cli
from skijump.errors import ConfigError
from skijump.params import load_yaml
from skijump.sim.scenario import apply_overrides, load_scenario, parse_set, resolve_base

ROOT = Path(__file__).resolve().parents[2]
PAPER = ROOT / "scenarios" / "paper_sea_state_4.yaml"


@pytest.mark.parametrize(
    ("setting", "message"),
    [
        ("aircraft.mas_kg=30000", "aircraft.mas_kg: unknown key; allowed keys here: "),
        ("aircraft.mass_kg=1e9", r"aircraft.mass_kg: 1000000000.0 is out of range; allowed number in [15000, 40000] kg"),
        ("aircraft.engine.thrust_scale=5", "aircraft.engine.thrust_scale: 5 is out of range; allowed number in [0.5, 1.2]"),
        ("lso.policy=sideways", "lso.policy: 'sideways' is not allowed; expected one of 'bow_up', 'bow_down', 'safest', 'immediate'"),
        ("seed=-1", "seed: -1 is out of range"),
        ("seed.x=1", "seed: is not a section; cannot set seed.x"),
        ("nodes[9].kind=probe", "nodes[9]: index 9 is out of range; the list has 6 item(s)"),
        ("nodes[0].kind=robot", "nodes[0].kind: 'robot' is not allowed"),
        ("aircraft..mass_kg=1", "aircraft..mass_kg: is not a dotted key"),
        ("aircraft.mass_kg", "--set: 'aircraft.mass_kg' is not KEY=VALUE"),
    ],
)
def test_bad_settings_are_refused_by_name_in_one_line(setting, message, capsys):
    assert cli.main(["check", str(PAPER), "--set", setting]) == 2
    err = capsys.readouterr().err
    assert err.startswith(f"skijump: error: {message}") and err.count("\n") == 1, err


def test_a_setting_gives_the_error_of_the_same_value_in_the_file(tmp_path):
    (tmp_path / "v.yaml").write_text(f"base: {PAPER}\naircraft: {{mass_kg: 1.0e+9}}\n")
    with pytest.raises(ConfigError) as in_file:
        load_scenario(tmp_path / "v.yaml")
    with pytest.raises(ConfigError) as on_line:
        load_scenario(PAPER, [parse_set("aircraft.mass_kg=1e9")])
    assert str(on_line.value) == str(in_file.value)


def test_settings_reproduce_the_table1_files():
    # paper_b_plus.yaml is the paper's scenario with the policy and pull delay changed (and its name)
    want = load_scenario(ROOT / "scenarios" / "paper_b_plus.yaml").to_dict()
    got = load_scenario(PAPER, [parse_set(s) for s in ("lso.policy=bow_up", "pilot.pull_delay_s=1.0")]).to_dict()
    for key in want:
        if key not in ("name", "description"):
            assert got[key] == want[key], key


def test_values_are_yaml_scalars_and_later_settings_win():
    cfg = load_scenario(PAPER, [parse_set(s) for s in ("seed=7", "sim.end_time_s=1e1", "clock.start_paused=true",
                                                       "deck.lip_x_m=150", "seed=9")])  # fmt: skip
    assert (cfg.seed, cfg.sim.end_time_s, cfg.clock.start_paused, cfg.deck.lip_x_m) == (9, 10.0, True, 150.0)


def test_a_number_with_provenance_keeps_its_unit_and_names_the_override():
    doc = resolve_base(load_yaml(PAPER), PAPER)
    before = dict(doc["aircraft"]["mass_kg"])
    out = apply_overrides(doc, [("aircraft.mass_kg", 34000), ("lso.policy", "bow_down")])
    mass = out["aircraft"]["mass_kg"]
    assert mass["value"] == 34000 and mass["unit"] == "kg" and "tag" not in mass
    assert mass["source"].startswith("command-line override (--set aircraft.mass_kg=34000;")
    assert before["source"] in mass["source"]  # the file's source is kept in the note
    assert doc["aircraft"]["mass_kg"] == before  # the parsed document is not changed
    assert out["lso"]["policy"] == "bow_down"
