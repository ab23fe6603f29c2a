"""Aircraft and carriers as data: the MiG-29K from INS Vikramaditya is selected by type, read from its
own data folders, and takes off."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest

from skijump.errors import ConfigError
from skijump.models.catalog import AIRCRAFT_TYPES, CARRIER_TYPES
from skijump.params import DATA_DIR
from skijump.sim.runner import run, scenario_from_sections
from skijump.sim.scenario import load_scenario
from skijump.sim.steppers import World
from skijump.tools.analysis import summary_from_result

ROOT = Path(__file__).resolve().parents[2]


def test_every_data_folder_is_a_type():
    assert {"su33", "mig29k"} <= set(AIRCRAFT_TYPES) and {"kuznetsov", "vikramaditya"} <= set(CARRIER_TYPES)
    for t in AIRCRAFT_TYPES:
        assert {p.name for p in (DATA_DIR / "aircraft" / t).iterdir()} >= {
            "airframe.yaml", "engine.yaml", "aero.yaml", "ground_effect.yaml", "gear.yaml"}


def test_the_types_select_the_data_files():
    sc = scenario_from_sections({"aircraft": {"type": "mig29k"}, "carrier": {"type": "vikramaditya"}})
    # values that exist only in the MiG-29K and Vikramaditya files (against the Su-33 / Kuznetsov defaults)
    assert (sc.aircraft.wing_area_m2, sc.aircraft.span_m) == (42.0, 11.99)
    assert sc.aircraft.gear.units.main.tyre_radius_m == 0.42 and sc.aircraft.engine.thrust_ab_n[0] == 176600.0
    assert sc.deck.exit_angle_deg == 14.0 and sc.carrier.hull.draft_m == 10.2
    default = scenario_from_sections({})
    assert (default.aircraft.type, default.aircraft.wing_area_m2, default.deck.exit_angle_deg) == ("su33", 62.0, 12.0)
    with pytest.raises(ConfigError, match=r"aircraft\.type"):
        scenario_from_sections({"aircraft": {"type": "f35c"}})


@pytest.fixture(scope="module")
def mig():
    sc = load_scenario(ROOT / "scenarios" / "mig29k_vikramaditya.yaml")
    return sc, run(sc)


def test_the_mig29k_takes_off_from_vikramaditya(mig):
    sc, r = mig
    kinds = [e.kind for e in r.events]
    assert kinds[:3] == ["release", "ramp_entry", "ramp_exit"] and "touchdown" not in kinds
    row = summary_from_result(r, sc)
    deck = World(sc).deck
    # the run is the forward stand's 100 m, 45 m of it on the ramp: the main axles reach the ramp entry
    # and the lip at the geometry's distances, at a mean acceleration near T/W g (0.9 g less drag and
    # rolling friction): 55 m / 100 m at constant acceleration means t_entry/t_exit = sqrt(0.55)
    assert deck.lip_x - deck.start_x("short") == pytest.approx(100.0)
    ratio = row["ramp_entry_time_s"] / row["ramp_exit_time_s"]
    assert ratio == pytest.approx(math.sqrt(0.55), abs=0.05)  # the ramp slows the run a little
    a_mean = 2 * 100.0 / row["ramp_exit_time_s"] ** 2
    assert 0.6 * 9.81 < a_mean < 0.95 * 9.81
    # flying after the lip: above the sea, below stall (the Su-33-class tables' CL max at ~30 deg)
    H = r.histories
    after = H["t"] > r.event("ramp_exit").t
    assert np.all(H["height"][after] > 10.0)
    assert row["max_aoa_deg"] < 30.0
    # the gear stays inside its strokes (bottoming would need more than the full stroke)
    assert row["max_stroke_main_m"] < sc.aircraft.gear.units.main.stroke_m
    assert row["max_stroke_nose_m"] < sc.aircraft.gear.units.nose.stroke_m
