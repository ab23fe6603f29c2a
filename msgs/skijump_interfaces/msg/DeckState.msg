# Motion of the carrier frame S relative to the inertial frame I: everything eq. (1) of
# Wang et al. (2013) needs. Published by the carrier node every macro step.
# Frames: I inertial (x along the carrier's mean course, y starboard, z down, origin on the mean
# sea surface); S carrier (origin at its centre of motion, x bow, y starboard, z down).
# header.stamp: sim time the state is for; header.frame_id: "world" (frame I).
std_msgs/Header header
uint64 step                                  # macro step index k (t = k * dt)
geometry_msgs/Point position                 # s_SI: centre of motion S in I, m
geometry_msgs/Vector3 velocity               # d(s_SI)/dt in I, m/s
geometry_msgs/Vector3 acceleration           # d2(s_SI)/dt2 in I, m/s^2
geometry_msgs/Quaternion orientation         # attitude of S relative to I (takes S to I), unit quaternion
geometry_msgs/Vector3 euler                  # x roll, y pitch (bow up +), z yaw of S rel. I (z-y-x), rad
geometry_msgs/Vector3 euler_rate             # time derivatives of euler, rad/s
geometry_msgs/Vector3 angular_velocity       # omega_SI expressed in S, rad/s
geometry_msgs/Vector3 angular_acceleration   # d(omega_SI)/dt expressed in S, rad/s^2
string run_id                        # id of the run (from the clock); "" in a bag (the recorder strips it)
string auth                          # HMAC-SHA256 tag under the run key (skijump.nodes.auth); "" in a bag
