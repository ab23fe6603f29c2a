"""Topic and service names: the one place publishers, subscribers, the recorder and the analysis
read them. Plain strings, no rclpy (the QoS profiles, which need rclpy, are in
:mod:`skijump.nodes.topics`). The table in ``docs/topics.md`` lists every topic with its type,
publisher, subscribers and QoS.
"""

from __future__ import annotations

# lockstep protocol
TICK = "/lockstep/tick"
ACK = "/lockstep/ack"
STATUS = "/lockstep/status"
REGISTER = "/lockstep/register"
PAUSE = "/lockstep/pause"
RESUME = "/lockstep/resume"
STEP = "/lockstep/step"
CLOCK = "/clock"

# what a participant published, for the readers that take it in bundles (the recorder; the
# carrier's readers): one Bundle per acknowledgement, on its stage's topic
# (skijump.record.steptable.bundle_of, in_bundles)
BUNDLE_PREFIX = "/bundle/"

# simulation data (the streams of the step table, skijump.record.steptable)
DECK_STATE = "/carrier/deck_state"
WIND = "/airwake/wind"
AIRCRAFT_STATE = "/aircraft/state"
GEAR_STATE = "/aircraft/gear"
EVENTS = "/aircraft/events"
PILOT_INPUT = "/pilot/input"
LSO_STATUS = "/lso/status"
LAUNCH_COMMAND = "/lso/launch_command"
JOY = "/joy"

# the standard interfaces, derived after each step from its deck and aircraft states
# (skijump.nodes.standard_msgs; recorded after the streams: steptable.DERIVED)
TF = "/tf"  # tf2_msgs/TFMessage: world_ned -> carrier_frd, world_ned -> base_link_frd, every step
TF_STATIC = "/tf_static"  # tf2_msgs/TFMessage: world -> world_ned, base_link_frd -> base_link, once
CARRIER_ODOM = "/carrier/odom"  # nav_msgs/Odometry of frame S in world_ned
AIRCRAFT_ODOM = "/aircraft/odom"  # nav_msgs/Odometry of frame B in world_ned
SCENE = "/scene/markers"  # visualization_msgs/MarkerArray: deck, ramp, aircraft (once)
TRACE = "/scene/trace"  # visualization_msgs/MarkerArray: the aircraft's trajectory so far

# human consoles (not lockstep participants; ./skijump console pilot|lso)
PILOT_CONSOLE = "/pilot/console"  # PilotInput from the pilot console (STATUS_QOS)
LSO_CONSOLE = "/lso/console"  # LaunchCommand from the LSO console (COMMAND_QOS)
