"""Gear legs as data: an aircraft with another number of legs (here a Su-33 with a tandem main gear, five
legs) is a data folder only; it trims, takes off in-process, and every record, history, summary column
and figure carries each of its legs by name. Bad leg lists are refused naming the field."""

from __future__ import annotations

import math
import shutil
from pathlib import Path

import numpy as np
import pytest
import yaml

from skijump import params
from skijump.errors import ConfigError
from skijump.models import aircraft as ac
from skijump.models import gear
from skijump.models.states import CarrierState
from skijump.models.trim import trim_holdback
from skijump.sim.runner import run
from skijump.sim.scenario import validate_scenario
from skijump.sim.steppers import World
from skijump.tools import figures
from skijump.tools.analysis import summary_from_result

ROOT = Path(__file__).resolve().parents[2]
TANDEM = """\
title: "test aircraft: the Su-33 with a tandem main gear, two pairs 0.6 m apart about its main axle (five legs)"
legs:
  - {name: nose, unit: nose, role: nose}
  - {name: main, unit: main, role: main, side: pair, axle_x_m: -0.284}
  - {name: aft_main, unit: main, role: main, side: pair, axle_x_m: -0.884}
"""
LEGS = ("nose", "right_main", "left_main", "right_aft_main", "left_aft_main")


@pytest.fixture(scope="module")
def data_dir(tmp_path_factory):
    """A data folder like the package's, with one aircraft more, ``tandem`` (the Su-33's files but
    gear.yaml), made the data folder for the tests of this module."""
    root = tmp_path_factory.mktemp("data")
    for p in params.DATA_DIR.iterdir():
        if p.name != "aircraft":
            (root / p.name).symlink_to(p)
    (root / "aircraft").mkdir()
    for p in (params.DATA_DIR / "aircraft").iterdir():
        (root / "aircraft" / p.name).symlink_to(p)
    shutil.copytree(params.DATA_DIR / "aircraft" / "su33", root / "aircraft" / "tandem")
    (root / "aircraft" / "tandem" / "gear.yaml").write_text(TANDEM)
    mp = pytest.MonkeyPatch()
    mp.setattr(params, "DATA_DIR", root)
    yield root
    mp.undo()


def _scenario(aircraft: dict):
    doc = yaml.safe_load((ROOT / "scenarios" / "paper_sea_state_4.yaml").read_text())
    doc["aircraft"].update(aircraft)
    return validate_scenario(doc)


@pytest.fixture(scope="module")
def tandem(data_dir):
    sc = _scenario({"type": "tandem"})
    return sc, run(sc)


def test_the_legs_come_from_the_data_folder(tandem):
    sc, _ = tandem
    cfg = sc.aircraft.gear
    assert gear.leg_names(cfg) == LEGS
    model = ac.Aircraft(sc.aircraft, World(sc).deck)
    rows = model.gear.rows
    # the pairs mirrored in y, the aft pair at its own x, the same strut and tyre as the first pair
    assert rows[1, gear.L_GY] == -rows[2, gear.L_GY] == cfg.units.main.axle_y_m
    assert (rows[1, gear.L_GX], rows[3, gear.L_GX], rows[4, gear.L_GX]) == (-0.284, -0.884, -0.884)
    np.testing.assert_array_equal(rows[3, gear.L_GZ:], rows[1, gear.L_GZ:])
    assert model.main_legs == [1, 2, 3, 4]


def test_the_static_strokes_carry_the_weight(tandem):
    """At rest on the level deck (no thrust, no wind, holdback slack): the deck's normal reactions sum to
    the weight M g (the gear's masses are inside M) and their moment about the c.m. vanishes; each
    pair's legs are alike, the two pairs at strokes of their own."""
    sc, _ = tandem
    deck = World(sc).deck
    model = ac.Aircraft(sc.aircraft, deck)
    z = np.zeros(3)
    calm = CarrierState(0.0, z, z, z, z, z, z, z, np.eye(3))
    y0, _ = trim_holdback(model, deck.start_x(sc.aircraft.position), calm, (0.0, 0.0, 0.0), 0.0, 0.0)
    _, out = model.evaluate(y0, ac.stage_at(calm), (0.0, 0.0, 0.0), ac.Controls(0.0, 0.0, 0.0, False))
    W = model.M * sc.aircraft.gravity_m_s2
    N = np.array([leg.normal for leg in out.legs])
    assert all(leg.contact for leg in out.legs)
    # residual accelerations below trim.RESIDUAL_TOL = 1e-6 m/s^2: force error < M 1e-6 ~ 0.03 N
    assert N.sum() == pytest.approx(W, abs=0.1)
    x = np.array([leg.contact_x for leg in out.legs]) - y0[0]
    assert float(N @ x) == pytest.approx(0.0, abs=0.1 * 10.0)  # moment arms < 10 m
    assert max(abs(a) for a in out.sdd) < 1e-6  # every leg's stroke at rest, not only each group's first
    s = y0[13:18]
    assert s[1] == s[2] and s[3] == s[4] and s[3] != s[1]
    assert N[1] == pytest.approx(N[2], rel=1e-9) and N[3] == pytest.approx(N[4], rel=1e-9)


def test_the_tandem_takes_off_and_every_leg_is_recorded_by_name(tandem, tmp_path, monkeypatch):
    sc, r = tandem
    kinds = [e.kind for e in r.events]
    assert kinds[:3] == ["release", "ramp_entry", "ramp_exit"] and "touchdown" not in kinds
    H = r.histories
    for g in LEGS:
        for q in ("stroke", "tyre", "normal", "strut"):
            assert np.all(np.isfinite(H[f"{q}_{g}"])), (q, g)
        assert np.max(H[f"normal_{g}"]) > 0.0  # every leg carried load on the deck
    row = summary_from_result(r, sc)
    for g in LEGS:
        assert row[f"leg_{g}_max_stroke_m"] == np.max(H[f"stroke_{g}"])
        assert row[f"leg_{g}_max_load_kN"] == np.max(H[f"normal_{g}"]) / 1e3
    # the role columns: nose over the nose leg, main over all four main legs
    assert row["max_stroke_nose_m"] == row["leg_nose_max_stroke_m"]
    assert row["max_load_main_kN"] == max(row[f"leg_{g}_max_load_kN"] for g in LEGS[1:])
    # Figs. 12 and 13 draw one curve per leg, labelled by its name
    drawn = {}
    real = figures._time_figure

    def record(path, out, title, ylabel, t, series, events, t0):
        drawn[path.stem] = [label for label, _ in series]
        return real(path, out, title, ylabel, t, series, events, t0)

    monkeypatch.setattr(figures, "_time_figure", record)
    figures.plot_run(H, r.events, "tandem", tmp_path, out=figures.Output(processes=1))  # all drawn here, seen
    labels = [g.replace("_", " ") + " gear" for g in LEGS]
    assert drawn["fig12_gear_strokes"] == drawn["fig13_tyre_compressions"] == labels


@pytest.mark.parametrize(("legs", "field", "words"), [
    ([], r"aircraft\.gear\.legs", "allowed 1 to"),
    ([{"name": "nose", "unit": "nose", "role": "nose"}, {"name": "nose", "unit": "main", "role": "main"}],
     r"aircraft\.gear\.legs\[1\]\.name", "given twice"),
    ([{"name": "nose", "unit": "nose", "role": "nose"}, {"name": "right_main", "unit": "main", "role": "main"},
      {"name": "main", "unit": "main", "role": "main", "side": "pair"}],
     r"aircraft\.gear\.legs\[2\]\.name", "'right_main' is given twice"),
    ([{"name": "nose", "unit": "nose", "role": "nose"}, {"name": "main", "unit": "tandem", "role": "main", "side": "pair"}],
     r"aircraft\.gear\.legs\[1\]\.unit", "no data file aircraft/su33/gear_tandem.yaml; units of this aircraft: main, nose"),
    ([{"name": "nose", "unit": "nose"}, {"name": "main", "unit": "main", "role": "main", "side": "pair"}],
     r"aircraft\.gear\.legs\[0\]\.role", "is required"),
    ([{"name": "nose", "unit": "nose", "role": "nose"}, {"name": "main", "unit": "main", "role": "nose", "side": "pair"}],
     r"aircraft\.gear\.legs", "at least one main leg"),
    ([{"name": "nose", "unit": "nose", "role": "nose"}, {"name": "main", "unit": "main", "role": "main"}],
     r"aircraft\.gear\.legs\[1\]\.side", "on the centreline"),
    ([{"name": "nose", "unit": "../x", "role": "nose"}, {"name": "main", "unit": "main", "role": "main", "side": "pair"}],
     r"aircraft\.gear\.legs\[0\]\.unit", "is not a name"),
])
def test_bad_legs_are_refused_naming_the_field(legs, field, words):
    with pytest.raises(ConfigError, match=field) as err:
        gear.SPEC.validate({"legs": legs}, "aircraft.gear")
    assert words in str(err.value)


def test_unit_overrides_name_a_unit_the_legs_use():
    cfg = gear.SPEC.validate({"units": {"main": {"stroke_m": 0.5}}}, "aircraft.gear")
    assert cfg.units.main.stroke_m == 0.5 and cfg.units.nose.stroke_m == 0.45
    with pytest.raises(ConfigError, match=r"aircraft\.gear\.units\.tail"):
        gear.SPEC.validate({"units": {"tail": {"stroke_m": 0.5}}}, "aircraft.gear")
    # a validated gear section validates again to itself (scenarios travel to the nodes as YAML dumps)
    again = gear.SPEC.validate(yaml.safe_load(yaml.safe_dump(cfg.to_dict())), "aircraft.gear")
    assert again.to_dict() == cfg.to_dict()
    assert math.isfinite(again.units.main.axle_x_m)
