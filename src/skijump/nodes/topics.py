"""Topic and service names and their QoS: the single place both publishers and subscribers read.

The table in ``docs/topics.md`` lists every topic with its type, publisher, subscribers and QoS.
"""

from __future__ import annotations

from rclpy.qos import DurabilityPolicy, HistoryPolicy, QoSProfile, ReliabilityPolicy

# lockstep protocol
TICK = "/lockstep/tick"
ACK = "/lockstep/ack"
STATUS = "/lockstep/status"
REGISTER = "/lockstep/register"
PAUSE = "/lockstep/pause"
RESUME = "/lockstep/resume"
STEP = "/lockstep/step"
CLOCK = "/clock"

# simulation data
DECK_STATE = "/carrier/deck_state"
WIND = "/airwake/wind"
AIRCRAFT_STATE = "/aircraft/state"
GEAR_STATE = "/aircraft/gear"
EVENTS = "/aircraft/events"
PILOT_INPUT = "/pilot/input"
LSO_STATUS = "/lso/status"
LAUNCH_COMMAND = "/lso/launch_command"
JOY = "/joy"

# human consoles (not lockstep participants; ./skijump console pilot|lso)
PILOT_CONSOLE = "/pilot/console"  # PilotInput from the pilot console (STATUS_QOS)
LSO_CONSOLE = "/lso/console"  # LaunchCommand from the LSO console (COMMAND_QOS)

# Lockstep control and simulation data: reliable, and transient-local so that a reader matched a
# little after a writer's first sample still gets it (discovery is per endpoint and asynchronous).
# One tick is outstanding at a time, so these depths are never reached in a correct run.
PROTOCOL_QOS = QoSProfile(
    history=HistoryPolicy.KEEP_LAST,
    depth=16,
    reliability=ReliabilityPolicy.RELIABLE,
    durability=DurabilityPolicy.TRANSIENT_LOCAL,
)
DATA_QOS = QoSProfile(
    history=HistoryPolicy.KEEP_LAST,
    depth=64,
    reliability=ReliabilityPolicy.RELIABLE,
    durability=DurabilityPolicy.TRANSIENT_LOCAL,
)
# /clock as rclpy's time source expects it (its subscription is best effort, depth 1).
CLOCK_QOS = QoSProfile(
    history=HistoryPolicy.KEEP_LAST,
    depth=1,
    reliability=ReliabilityPolicy.RELIABLE,
    durability=DurabilityPolicy.VOLATILE,
)
# Human inputs and status for displays: latest value wins.
STATUS_QOS = QoSProfile(
    history=HistoryPolicy.KEEP_LAST,
    depth=1,
    reliability=ReliabilityPolicy.RELIABLE,
    durability=DurabilityPolicy.TRANSIENT_LOCAL,
)
# A person's command (LSO console): reliable, latest wins, and volatile, so that a LAUNCH given in
# one run is never replayed into the next run's LSO node by a console still running.
COMMAND_QOS = QoSProfile(
    history=HistoryPolicy.KEEP_LAST,
    depth=1,
    reliability=ReliabilityPolicy.RELIABLE,
    durability=DurabilityPolicy.VOLATILE,
)
