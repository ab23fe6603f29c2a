"""skijump: a ROS 2 distributed simulation of carrier-based aircraft ski-jump takeoff.

Physics after Wang, Wang & Qu, "Multi-body dynamic system simulation of carrier-based aircraft
ski-jump takeoff", Chinese Journal of Aeronautics 26(1):104-111, 2013.

Sub-packages: ``models`` (pure numpy physics, no ROS), ``sim`` (scenario, schedule, runners,
lockstep protocol), ``nodes`` (thin rclpy adapters), ``tools`` (launcher, CLI, benchmarks).
"""

__version__ = "0.1.0"
