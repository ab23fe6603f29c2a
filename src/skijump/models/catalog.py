"""The aircraft types and carrier types the simulator knows: one data folder each.

``data/aircraft/<type>/`` holds an aircraft (``airframe.yaml``, ``engine.yaml``, ``aero.yaml``,
``ground_effect.yaml``, ``gear.yaml``: the gear legs, and a ``gear_<unit>.yaml`` per leg unit they name) and ``data/carriers/<type>/`` a
carrier (``deck.yaml``: deck and ski-jump geometry, takeoff positions; ``hull.yaml``: the hull data of
the ship-motion response; ``motion.yaml``: its speed and the sea it sails in by default). A scenario
picks them with ``aircraft: {type: ...}`` and ``carrier: {type: ...}``; a new folder is a new type,
no code changes (README: "Adding an aircraft or a carrier").
"""

from __future__ import annotations

from collections.abc import Collection, Iterator

from skijump.params import DATA_CONTEXT_DEFAULTS, Choice, data_path


class _Folders(Collection[str]):
    """The folder names of ``data/<kind>``, listed when asked (a folder added is a type at once)."""

    def __init__(self, kind: str) -> None:
        self.kind = kind

    def _names(self) -> tuple[str, ...]:
        return tuple(sorted(p.name for p in data_path(self.kind).iterdir() if p.is_dir()))

    def __contains__(self, name: object) -> bool:
        return name in self._names()

    def __iter__(self) -> Iterator[str]:
        return iter(self._names())

    def __len__(self) -> int:
        return len(self._names())


AIRCRAFT_TYPES = _Folders("aircraft")
CARRIER_TYPES = _Folders("carriers")

AIRCRAFT_TYPE = Choice(AIRCRAFT_TYPES, default=DATA_CONTEXT_DEFAULTS["aircraft"], doc="aircraft type: a folder of data/aircraft")
CARRIER_TYPE = Choice(CARRIER_TYPES, default=DATA_CONTEXT_DEFAULTS["carrier"], doc="carrier type: a folder of data/carriers")
