"""Physics models (pure Python/numpy/scipy, no ROS).

Frames (after Wang et al. 2013, see ``docs/frames.md``):
- I: inertial, Earth-fixed; x along the carrier's mean course, y to starboard, z down; origin on the
  mean sea surface where the carrier's centre of motion was at t = 0.
- S: carrier; origin at the carrier's centre of motion S (its c.m.), x to the bow, y starboard, z down.
- B: aircraft body; origin at the aircraft's c.m., x forward, y right, z down.
- W: wind (air-path) frame of the aircraft.
- Di: deck-tyre contact frame of tyre i (1 nose, 2 right main, 3 left main).

Rotation matrices are named ``R_XY``: they take a vector's components in Y to components in X
(the paper's [T]_XY), so ``v_X = R_XY @ v_Y``.
"""
