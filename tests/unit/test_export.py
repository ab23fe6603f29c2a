"""./skijump export: the bag's time series, read back from CSV and Parquet, equal the histories the
analysis builds from the bag bit for bit, every column named with its unit."""

from __future__ import annotations

import csv
import math
from pathlib import Path

import numpy as np
import pytest
import yaml

from skijump.errors import ConfigError
from skijump.record.bag import open_bag
from skijump.sim.histories import NAMES, UNITS, leg_columns, unit
from skijump.sim.scenario import validate_scenario
from skijump.tools.analysis import histories_from_bag
from skijump.tools.export import export
from skijump.tools.inprocess import run_in_process

ROOT = Path(__file__).resolve().parents[2]


@pytest.fixture(scope="module")
def bag(tmp_path_factory) -> Path:
    doc = yaml.safe_load((ROOT / "scenarios" / "paper_sea_state_4.yaml").read_text())
    doc["sim"]["end_time_s"] = 2.0
    path = tmp_path_factory.mktemp("export") / "run" / "bag"
    run_in_process(validate_scenario(doc), path)
    return path


def test_every_history_has_a_unit() -> None:
    assert set(NAMES) <= set(UNITS)
    assert UNITS["t"] == "s" and UNITS["alpha"] == "rad" and unit("normal_nose") == "N"
    # a gear column of any leg name has its quantity's unit; an unknown name has none
    assert [unit(c) for c in leg_columns(["tail_wheel"])] == ["m", "m", "N", "N"]
    assert unit("speed_of_light") is None and unit("stroke_") is None


def test_csv_holds_the_histories_at_full_precision_with_units_in_the_header(bag: Path) -> None:
    H, _ = histories_from_bag(open_bag(bag))
    path = export(bag, "csv")
    assert path == bag.parent / "timeseries.csv"
    with path.open() as f:
        rows = list(csv.reader(f))
    names = list(H)  # histories order, carrier_pitch_rate included
    assert rows[0] == [f"{n} [{unit(n)}]" for n in names]
    assert len(rows) == 1 + len(H["t"])
    got = np.array([[float(x) for x in r] for r in rows[1:]])
    for j, n in enumerate(names):
        np.testing.assert_array_equal(got[:, j], H[n], err_msg=n)  # repr round-trips float64 (NaN too)


def test_parquet_holds_the_same_columns_with_their_units(bag: Path, tmp_path: Path) -> None:
    import pyarrow.parquet as pq

    H, _ = histories_from_bag(open_bag(bag))
    table = pq.read_table(export(bag, "parquet", tmp_path / "ts.parquet"))
    assert table.num_rows == len(H["t"])
    assert table.schema.metadata[b"skijump.scenario"] == b"paper_sea_state_4"
    for field, (n, values) in zip(table.schema, H.items(), strict=True):
        assert field.name == f"{n} [{unit(n)}]" and field.metadata[b"unit"] == str(unit(n)).encode()
        np.testing.assert_array_equal(table.column(field.name).to_numpy(), values, err_msg=n)
    assert not math.isnan(table.column("t [s]").to_numpy()[-1])


def test_an_unknown_format_is_refused_naming_the_option(bag: Path) -> None:
    with pytest.raises(ConfigError, match=r"--format: 'xlsx' is not allowed; expected one of csv, parquet"):
        export(bag, "xlsx")
