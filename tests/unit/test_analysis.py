"""Analysis of run bags: the bag's histories and summary equal the in-process runner's, the summary
agrees with the events and with the carrier and deck models evaluated independently, damaged bags
give BagError, and an independent MCAP reader (mcap + mcap_ros2) decodes the bag with every topic at
its expected count.

One short run is shared by the module: the paper's scenario with an immediate launch after 0.5 s,
so the deck exit (~8.7 s) and ~1.3 s of flight fit in 10 s of sim time.
"""

from __future__ import annotations

import csv
import math
import shutil
from pathlib import Path

import numpy as np
import pytest
import yaml

from skijump.errors import BagError
from skijump.record.bag import RECORDED_TOPICS, open_bag
from skijump.sim.scenario import validate_scenario
from skijump.sim.steppers import CarrierStepper, build_deck
from skijump.tools.analysis import (
    ALL_COLUMNS,
    COLUMNS,
    QUANTITIES,
    analyze,
    deck_under_cm,
    histories_from_bag,
    quantity,
    summary_from_result,
    summary_preview,
)
from skijump.tools.inprocess import run_in_process

ROOT = Path(__file__).resolve().parents[2]
REQUIRED = ("run", "release_time_s", "ramp_entry_time_s", "ramp_exit_time_s", "exit_speed_deck_mps",
            "exit_airspeed_mps", "exit_pitch_deg", "exit_flight_path_deg", "exit_deck_pitch_deg",
            "exit_deck_pitch_rate_dps", "max_aoa_deg", "min_height_sea_m", "sink_below_lip_m",
            "trough_height_sea_m", "trough_time_s", "sink_below_exit_m", "max_stroke_nose_m", "max_stroke_main_m",
            "max_load_nose_kN", "max_load_main_kN")


@pytest.fixture(scope="module")
def run(tmp_path_factory):
    doc = yaml.safe_load((ROOT / "scenarios" / "paper_sea_state_4.yaml").read_text())
    doc["sim"]["end_time_s"] = 10.0
    doc["lso"].update(policy="immediate", min_hold_s=0.5)
    cfg = validate_scenario(doc)
    base = tmp_path_factory.mktemp("analysis")
    result = run_in_process(cfg, base / "run" / "bag")
    assert result.event("ramp_exit") is not None, "the shared run must leave the deck"
    rows = analyze(
        [base / "run" / "bag", base / "run" / "bag"],
        base / "out",
        labels=["first", "second"],
    )
    return cfg, result, base / "run" / "bag", base / "out", rows


def same(a, b) -> bool:
    return a == b or (isinstance(a, float) and isinstance(b, float) and math.isnan(a) and math.isnan(b))


def test_columns_start_with_the_required_ones_in_order():
    assert COLUMNS == REQUIRED
    assert ALL_COLUMNS[: len(REQUIRED)] == REQUIRED


def test_bag_histories_equal_the_runner_histories(run):
    _cfg, result, bag, _, _ = run
    H, events = histories_from_bag(open_bag(bag))
    for key, want in result.histories.items():
        if key == "t":
            # header stamps carry integer nanoseconds: at most half a nanosecond of rounding
            np.testing.assert_allclose(H[key], want, rtol=0, atol=0.5e-9)
        else:
            # float64 fields go through CDR unchanged: bit-for-bit
            np.testing.assert_array_equal(H[key], want, err_msg=key)
    assert [(e.kind, e.detail) for e in events] == [(e.kind, e.detail) for e in result.events]
    for got, want in zip(events, result.events, strict=True):
        assert got.t == pytest.approx(want.t, abs=0.5e-9)  # ns stamps again
        assert same(got.value, want.value)


def test_summary_of_the_bag_equals_the_in_process_summary(run):
    cfg, result, _, out, rows = run
    want = summary_from_result(result, cfg, run="first")
    # the fixed columns, then three per leg by name, in the aircraft's order
    columns = [*ALL_COLUMNS, *(f"leg_{g}_max_{q}" for g in ("nose", "right_main", "left_main")
                               for q in ("stroke_m", "load_kN", "strut_kN"))]
    assert list(rows[0]) == columns
    for c in columns:
        assert same(rows[0][c], want[c]), (c, rows[0][c], want[c])
    # the same bag under another label gives the same figures
    assert all(same(rows[1][c], want[c]) for c in columns if c != "run")
    # summary.csv holds the rows at full precision, columns in order
    with (out / "summary.csv").open() as f:
        table = list(csv.DictReader(f))
    assert list(table[0]) == columns
    assert [r["run"] for r in table] == ["first", "second"]
    for c in columns:
        if isinstance(want[c], float):
            assert same(float(table[0][c]), want[c]), c
    # summary.md: one line per quantity (name, a value per run side by side, unit), every column but "run"
    md = (out / "summary.md").read_text()
    table = [line for line in md.splitlines() if line.startswith("|")]
    assert table[0] == "| quantity | first | second | unit |"
    body = [[cell.strip() for cell in line.strip("|").split("|")] for line in table[2:]]
    assert [b[0] for b in body] == [quantity(c)[0] for c in columns if c != "run"]
    assert [b[-1] for b in body] == [quantity(c)[1] for c in columns if c != "run"]
    assert body[-1][0] == "largest strut force, leg left_main"
    exit_line = body[[c for c in ALL_COLUMNS if c != "run"].index("exit_speed_deck_mps")]
    assert exit_line[1] == exit_line[2] == f"{want['exit_speed_deck_mps']:.3f}"


def test_summary_agrees_with_the_events(run):
    cfg, result, _, _, rows = run
    row = rows[0]
    rel, ent, ext = (
        result.event("release"),
        result.event("ramp_entry"),
        result.event("ramp_exit"),
    )
    # times come from the events; rounding to the stamps' nanoseconds moves each by <= 0.5 ns
    assert row["release_time_s"] == pytest.approx(rel.t, abs=1e-9)
    assert row["ramp_entry_time_s"] == pytest.approx(ent.t - rel.t, abs=1e-9)
    assert row["ramp_exit_time_s"] == pytest.approx(ext.t - rel.t, abs=1e-9)
    # the ramp_exit event's value is the model's deck speed at the exact crossing (inner step); the
    # summary interpolates the macro-step history: the difference is below a tenth of the speed
    # change over one macro step (|dv| = a dt, a <= 10 m/s^2 on the ramp)
    dv = 10.0 * cfg.sim.dt_s
    assert row["exit_speed_deck_mps"] == pytest.approx(ext.value, abs=0.1 * dv)
    # extremes after the exit: the max_aoa event is the first maximum after the exit, at a step
    H, t = result.histories, result.t
    after = t > ext.t
    ev = result.event("max_aoa")
    assert ev is not None and ev.t > ext.t
    assert row["max_aoa_deg"] >= math.degrees(ev.value)
    # (the summary takes t_exit at the stamps' ns: <= 0.5 ns x |rate| < 50 m/s or deg/s -> < 1e-7)
    a_exit, h_exit = np.interp(ext.t, t, H["alpha"]), np.interp(ext.t, t, H["height"])
    assert row["max_aoa_deg"] == pytest.approx(math.degrees(max(np.max(H["alpha"][after]), a_exit)), abs=1e-7)
    assert row["min_height_sea_m"] == pytest.approx(min(np.min(H["height"][after]), h_exit), abs=1e-7)
    low = result.event("lowest_point")
    if low is not None:  # the model tracks the lowest point at macro steps too
        assert row["min_height_sea_m"] <= low.value + 1e-9
    assert row["sink_below_exit_m"] >= 0.0
    # exit values lie between the two macro steps that bracket the exit (linear interpolation)
    k = int(np.searchsorted(t, ext.t))
    for col, key, scale in (
        ("exit_pitch_deg", "pitch", math.degrees(1)),
        ("exit_airspeed_mps", "airspeed", 1.0),
        ("exit_flight_path_deg", "flight_path", math.degrees(1)),
    ):
        lo, hi = sorted((H[key][k - 1] * scale, H[key][k] * scale))
        assert lo - 1e-12 <= row[col] <= hi + 1e-12, col
    # whole-run maxima: strokes and tyre loads of the runner's histories
    assert row["max_stroke_nose_m"] == np.max(H["stroke_nose"])
    assert row["max_load_main_kN"] == max(np.max(H["normal_right_main"]), np.max(H["normal_left_main"])) / 1e3
    for g in ("nose", "right_main", "left_main"):  # and each leg by name
        assert row[f"leg_{g}_max_stroke_m"] == np.max(H[f"stroke_{g}"])
        assert row[f"leg_{g}_max_load_kN"] == np.max(H[f"normal_{g}"]) / 1e3
    assert row["complete"] is True and row["end_reason"] == "end time"
    # one time base: the run's end counts from the release too (the end event at the final step)
    assert row["end_after_release_s"] == pytest.approx(result.event("end").t - rel.t, abs=1e-9)
    assert row["max_aoa_time_s"] > row["ramp_exit_time_s"] > row["ramp_entry_time_s"] > 0.0


def test_every_column_has_a_quantity_and_unit_and_the_preview_says_the_time_base(run):
    assert set(QUANTITIES) == set(ALL_COLUMNS)
    for c, (_name, unit) in QUANTITIES.items():  # the unit agrees with the column name's suffix
        suffix = {"_s": "s", "_mps": "m/s", "_deg": "deg", "_dps": "deg/s", "_m": "m", "_kN": "kN"}
        want = next((u for sfx, u in suffix.items() if c.endswith(sfx)), "")
        assert unit == want, c
    line = summary_preview(run[4][0])
    assert f"holdback release at sim time {run[4][0]['release_time_s']:.3f} s; times after it: ramp entry" in line


def test_deck_figures_at_the_exit_match_the_carrier_model(run):
    """Deck pitch, rate and lip height at the exit, against the carrier motion evaluated at the exit
    time itself and the lip placed with the full rotation R_IS and position s_SI (yaw included)."""
    cfg, result, _, _, rows = run
    row = rows[0]
    t_exit = result.event("ramp_exit").t
    c = CarrierStepper(cfg).step(t_exit)
    deck = build_deck(cfg)
    lip_I = c.position_I + c.R_IS @ np.array([deck.lip_x, 0.0, deck.lip_z])
    # linear interpolation over one 10 ms step of a ~10 s wave: error <= dt^2/8 * max|f''|, far below
    # these tolerances (pitch ~0.5 deg amplitude, heave ~1 m, omega ~0.6 rad/s)
    assert row["exit_deck_pitch_deg"] == pytest.approx(math.degrees(c.euler[1]), abs=1e-4)
    assert row["exit_deck_pitch_rate_dps"] == pytest.approx(math.degrees(c.euler_rate[1]), abs=1e-3)
    assert row["lip_height_sea_m"] == pytest.approx(-lip_I[2], abs=1e-3)
    assert row["sink_below_lip_m"] == pytest.approx(row["lip_height_sea_m"] - row["min_height_sea_m"], abs=1e-12)
    # the lip is the deck's highest point: above the flat deck's height over the sea, within the ramp rise
    assert 0.0 < row["lip_height_sea_m"] - (cfg.deck.deck_height_wl_m) < deck.profile.lip_height + 2.0


def test_deck_under_the_cm_matches_the_carrier_model(run):
    """The deck surface under the c.m. (Fig. 7's deck and ramp), against the carrier motion evaluated
    at the sample's time and the deck point (x_S of the c.m., 0, z_S of the surface there) placed with
    the full rotation R_IS and position (yaw included): the same to float round-off (1e-9 m)."""
    cfg, result, _, _, _ = run
    H = result.histories
    deck = build_deck(cfg)
    under = deck_under_cm(H, deck)
    carrier = CarrierStepper(cfg)
    on = np.flatnonzero(np.isfinite(under))
    assert H["x_S"][on].max() > deck.ramp_entry_x  # the ramp is in it
    for k in on[:: max(1, len(on) // 25)]:
        c = carrier.step(float(H["t"][k]))
        x = float(H["x_S"][k])
        p = c.position_I + c.R_IS @ np.array([x, 0.0, deck.surface_z(x)])
        assert under[k] == pytest.approx(-p[2], abs=1e-9)
    # the c.m. rides above it: ~2 m on the struts, never below the surface
    assert np.all(H["height"][on] - under[on] > 1.0)
    past = H["x_S"] > deck.lip_x
    assert past.any() and np.isnan(under[past]).all()  # ahead of the lip: no deck


def test_trajectory_starts_at_the_release(run):
    from skijump.tools.figures import trajectory_xy

    _, result, _, _, _ = run
    keep, x, _ = trajectory_xy(result.histories, result.events)
    rel = result.event("release").t
    t = result.histories["t"]
    assert t[keep][0] >= rel and t[keep][0] - rel < 0.01 + 1e-9  # the first sample at or after it (dt 10 ms)
    assert abs(x[keep][0]) < 0.01 * 40.0  # c.m. within one step's travel (< 40 m/s) of the release position
    assert np.all(np.diff(x[keep]) > 0.0)  # moving forward along x_I from there


@pytest.mark.parametrize(("fmt", "magic"), [("pdf", b"%PDF"), ("svg", b"<?xml")])
def test_figures_in_another_format_and_the_resolution_of_rasters(run, tmp_path, fmt, magic):
    _, _, bag, _, _ = run
    analyze([bag], tmp_path / fmt, fmt=fmt)
    files = sorted((tmp_path / fmt / "figures").iterdir())
    assert len(files) == 9 and all(p.suffix == f".{fmt}" and p.read_bytes()[:len(magic)] == magic for p in files)
    if fmt == "pdf":  # and a PNG at 80 dpi: Fig. 5 is 8 x 4.5 in -> 640 x 360 pixels (IHDR width, height)
        analyze([bag], tmp_path / "png80", dpi=80)
        head = (tmp_path / "png80" / "figures" / "fig05_carrier_pitch.png").read_bytes()[16:24]
        assert (int.from_bytes(head[:4], "big"), int.from_bytes(head[4:], "big")) == (640, 360)


def test_bad_format_or_dpi_is_refused_naming_the_option(run, tmp_path):
    from skijump.errors import ConfigError

    with pytest.raises(ConfigError, match=r"--format.*'gif'.*png, pdf, svg"):
        analyze([run[2]], tmp_path, fmt="gif")
    with pytest.raises(ConfigError, match=r"--dpi.*5000.*\[20, 1200\]"):
        analyze([run[2]], tmp_path, dpi=5000)


def test_figures_are_written(run):
    _, _, _, out, _ = run
    per_run = sorted(p.name for p in (out / "figures" / "first").glob("*.png"))
    assert per_run == ["fig05_carrier_pitch.png", "fig06_carrier_roll.png", "fig07_trajectory.png",
                       "fig08_velocity.png", "fig09_aoa.png", "fig10_pitch.png", "fig11_flight_path.png",
                       "fig12_gear_strokes.png", "fig13_tyre_compressions.png"]
    compare = sorted(p.name for p in (out / "figures" / "compare").glob("*.png"))
    assert compare == ["fig14_trajectories.png", "fig15_airspeeds.png", "fig16_aoa.png", "fig17_pitch.png",
                       "fig18_flight_path.png"]
    for p in [
        *(out / "figures" / "first").glob("*.png"),
        *(out / "figures" / "compare").glob("*.png"),
    ]:
        data = p.read_bytes()
        assert data[:8] == b"\x89PNG\r\n\x1a\n" and len(data) > 10_000, p  # a drawn plot, not an empty canvas


def _damaged(run, tmp_path: Path, how: str) -> Path:
    bag = tmp_path / how
    shutil.copytree(run[2], bag)
    f = next(bag.glob("*.mcap"))
    data = bytearray(f.read_bytes())
    if how == "truncated":
        data = data[: len(data) // 2]
    elif how == "garbled":  # 4 KiB in the middle: spans several records' opcode/length fields
        n = len(data) // 2
        data[n : n + 4096] = b"\xa5" * 4096
    elif how == "no_magic":
        data[:8] = bytes(8)
    f.write_bytes(bytes(data))
    return bag


@pytest.mark.parametrize("how", ["truncated", "garbled", "no_magic"])
def test_a_damaged_bag_gives_a_clear_bag_error(run, tmp_path, how):
    bag = _damaged(run, tmp_path, how)
    with pytest.raises(BagError) as err:
        analyze([bag], tmp_path / "out", figures=False)
    msg = str(err.value)
    assert str(bag) in msg and ("corrupt" in msg or "not a readable" in msg), msg
    assert "Traceback" not in msg


def test_a_missing_bag_gives_a_bag_error(tmp_path):
    with pytest.raises(BagError, match="no bag at"):
        analyze([tmp_path / "nothing"], tmp_path / "out")


def test_cmd_analyze_raises_bag_error_for_a_damaged_bag(run, tmp_path):
    import argparse

    from skijump.tools.analysis import add_analyze_arguments, cmd_analyze

    p = argparse.ArgumentParser()
    add_analyze_arguments(p)
    args = p.parse_args([str(_damaged(run, tmp_path, "truncated")), "--out", str(tmp_path / "o")])
    with pytest.raises(BagError, match="not a readable rosbag2 bag"):
        cmd_analyze(args)  # skijump.cli.main prints a SkijumpError as one line (exit code 1)


def test_an_independent_reader_decodes_the_bag_with_the_expected_counts(run):
    from mcap.reader import make_reader
    from mcap_ros2.decoder import DecoderFactory

    from skijump.nodes.standard_msgs import TRACE_PERIOD_S

    _cfg, result, bag, _, _ = run
    n = len(result.t) - 1  # the final step N: steps 0..N
    want = {
        t: n + 1
        for t in (
            "/clock",
            "/lockstep/tick",
            "/carrier/deck_state",
            "/aircraft/state",
            "/aircraft/gear",
        )
    }
    want |= {t: n for t in ("/airwake/wind", "/pilot/input", "/lso/launch_command", "/lso/status")}
    want["/aircraft/events"] = len(result.events)
    # the standard topics: /tf and the odometries every step, the fixed ones once, the trace every
    # TRACE_PERIOD_S of sim time and at the final step
    want |= {t: n + 1 for t in ("/tf", "/carrier/odom", "/aircraft/odom")} | {"/tf_static": 1, "/scene/markers": 1}
    every = round(TRACE_PERIOD_S / _cfg.sim.dt_s)
    want["/scene/trace"] = len({k for k in range(n + 1) if k % every == 0} | {n})
    assert set(want) == set(RECORDED_TOPICS)

    counts = dict.fromkeys(want, 0)
    alpha, kinds = [], []
    with next(bag.glob("*.mcap")).open("rb") as f:
        for schema, channel, _, msg in make_reader(f, decoder_factories=[DecoderFactory()]).iter_decoded_messages():
            assert schema.name == RECORDED_TOPICS[channel.topic]
            counts[channel.topic] += 1
            if channel.topic == "/aircraft/state":
                alpha.append(msg.alpha)
            elif channel.topic == "/aircraft/events":
                kinds.append(msg.kind)
    assert counts == want
    np.testing.assert_array_equal(alpha, result.histories["alpha"])  # decoded values, bit for bit
    assert kinds == [e.kind for e in result.events]

    b = open_bag(bag)  # and with rosbags (the project's reader)
    assert b.complete and b.counts == want
    seen = dict.fromkeys(want, 0)
    for m in b.messages():
        seen[m.topic] += 1
    assert seen == want


def test_figures_drawn_in_two_processes_are_those_drawn_in_one(run, tmp_path, monkeypatch):
    # draw_split draws every other figure in a forked child: the same files, in the same order, as
    # one process draws them, written by either process or held in memory and written later
    from skijump.tools import figures

    H, events = run[1].histories, run[1].events
    one = tmp_path / "one"
    paths_one = figures.plot_run(H, events, "x", one, out=figures.Output(processes=1))
    forks: list[int] = []
    real_fork = figures.os.fork
    monkeypatch.setattr(figures.os, "fork", lambda: forks.append(1) or real_fork())
    two, held = tmp_path / "two", figures.Output(held=[])
    paths_two = figures.plot_run(H, events, "x", two)
    paths_held = figures.plot_run(H, events, "x", tmp_path / "held", out=held)
    assert forks == [1, 1]  # both drawn in two processes
    assert [p.name for p in paths_one] == [p.name for p in paths_two] == [p.name for p in paths_held]
    assert [p.name for p, _ in held.held or ()] == [p.name for p in paths_one]  # held in the figures' order
    for p, (_, data) in zip(paths_one, held.held or (), strict=True):
        assert p.read_bytes() == (two / p.name).read_bytes() == data, p.name
    assert not list((tmp_path / "held").glob("*.png"))  # held: nothing written yet


def test_a_figure_that_fails_in_the_second_process_is_named(tmp_path):
    from functools import partial

    from skijump.errors import SkijumpError
    from skijump.tools import figures

    def draw(path: Path, fail: bool = False) -> Path:
        if fail:
            raise ValueError("no such series")
        path.write_bytes(b"drawn")
        return path

    draws = [partial(draw, tmp_path / "a"), partial(draw, tmp_path / "b", True), partial(draw, tmp_path / "c")]
    with pytest.raises(SkijumpError, match="second process failed: ValueError: no such series"):
        figures.draw_split(draws, figures.Output())
    assert (tmp_path / "a").read_bytes() == (tmp_path / "c").read_bytes() == b"drawn"  # this process's are drawn
