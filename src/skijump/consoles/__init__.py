"""Human-in-the-loop consoles: terminal programs (curses) that are ROS 2 nodes of their own.

- ``./skijump console pilot``: stick and throttle from the keyboard or a joystick driver
  (``sensor_msgs/Joy`` on ``/joy``) to ``/pilot/console``; shows the aircraft and deck live.
- ``./skijump console lso``: the deck, the LSO model's prediction and advice, the aircraft's ready
  status; LAUNCH, HOLD, ABORT to ``/lso/console``.

A console is not a lockstep participant: it only publishes the person's latest input; the pilot or
LSO node of a scenario with ``source: human`` holds it and uses it at every step
(:mod:`skijump.sim.human`). Consoles can start before, during or after a run, on any machine of the
ROS domain.
"""
