"""The aircraft and its landing gear on the moving carrier (Wang, Wang & Qu 2013, eqs. 1-3).

- :mod:`.dynamics`: the multi-body right-hand side (compiled), state vector and equations;
- :mod:`.integration`: RK4 inner steps over a macro step and the phase crossings (compiled);
- :mod:`.model`: the scenario section (``SPEC``) and :class:`Aircraft`, which builds the kernel's arrays;
- :mod:`.takeoff`: :class:`TakeoffDynamics`: phases, events and state records per macro step;
- :mod:`.records`: the ``AircraftState`` / ``GearState`` records.
"""

from skijump.models.aircraft.model import SPEC, Aircraft, Controls, Diagnostics, LegDiagnostics, stage_at
from skijump.models.aircraft.takeoff import TakeoffDynamics

__all__ = ["SPEC", "Aircraft", "Controls", "Diagnostics", "LegDiagnostics", "TakeoffDynamics", "stage_at"]
