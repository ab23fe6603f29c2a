"""``./skijump export BAG [--format csv|parquet] [--out FILE]``: a run's time series as a table.

One row per macro step, one column per history of :func:`skijump.tools.analysis.histories_from_bag`
(the same arrays the figures and the summary use; ``carrier_pitch_rate`` included), named
``<name> [<unit>]`` (units: :func:`skijump.sim.histories.unit`, a gear column per leg by name; SI, angles in rad, times in s of
sim time). CSV: a header line, then the values at full precision (``repr``, NaN as ``nan``).
Parquet: float64 columns with the same names, each field's unit also in its metadata (``unit``),
and the scenario name in the file metadata.
"""

from __future__ import annotations

import argparse
import csv
from pathlib import Path

import numpy as np

from skijump.errors import ConfigError
from skijump.sim.histories import unit

FORMATS = ("csv", "parquet")


def columns(H: dict[str, np.ndarray]) -> list[tuple[str, str, np.ndarray]]:
    """(name, unit, values) of every history in H, in its order (the histories', the legs' columns
    after the others)."""
    units = {n: unit(n) for n in H}
    missing = [n for n, u in units.items() if u is None]
    if missing:  # every exported number carries its unit
        raise ConfigError("histories", f"no unit known for {', '.join(missing)}")
    return [(n, str(units[n]), np.asarray(H[n], dtype=float)) for n in H]


def header(name: str, unit: str) -> str:
    return f"{name} [{unit}]"


def write_csv(H: dict[str, np.ndarray], path: Path) -> Path:
    cols = columns(H)
    with path.open("w", newline="", encoding="utf-8") as f:
        w = csv.writer(f)
        w.writerow([header(n, u) for n, u, _ in cols])
        for row in zip(*(v for _, _, v in cols), strict=True):
            w.writerow([repr(float(x)) for x in row])
    return path


def write_parquet(H: dict[str, np.ndarray], path: Path, scenario_name: str) -> Path:
    try:
        import pyarrow as pa
        import pyarrow.parquet as pq
    except ImportError:  # pragma: no cover - pyarrow is in setup/requirements.lock
        raise ConfigError("--format", "parquet needs pyarrow (setup/bootstrap.sh installs it)") from None
    cols = columns(H)
    fields = [pa.field(header(n, u), pa.float64(), metadata={"unit": u, "name": n}) for n, u, _ in cols]
    schema = pa.schema(fields, metadata={"skijump.scenario": scenario_name})
    table = pa.Table.from_arrays([pa.array(v) for _, _, v in cols], schema=schema)
    pq.write_table(table, path)
    return path


def export(bag: Path, fmt: str = "csv", out: Path | None = None) -> Path:
    """Write the time series of ``bag`` as ``fmt`` to ``out`` (default: ``timeseries.<fmt>`` beside
    the bag folder); returns the file's path."""
    from skijump.tools.analysis import load_run

    if fmt not in FORMATS:
        raise ConfigError("--format", f"{fmt!r} is not allowed; expected one of {', '.join(FORMATS)}")
    scenario, H, _events, b = load_run(Path(bag))
    path = Path(out) if out is not None else b.path.resolve().parent / f"timeseries.{fmt}"
    path.parent.mkdir(parents=True, exist_ok=True)
    return write_csv(H, path) if fmt == "csv" else write_parquet(H, path, str(scenario.name))


def add_export_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("bag", type=Path, help="bag folder (e.g. runs/<run>/bag)")
    p.add_argument("--format", choices=FORMATS, default="csv", help="file format (default csv)")
    p.add_argument("--out", type=Path, help="output file (default: timeseries.<format> beside the bag folder)")


def cmd_export(args: argparse.Namespace) -> int:
    print(export(args.bag, args.format, args.out))
    return 0
